"""The demo's maps from Python, in a few lines: stiffness over the wrist's range of motion.
    PYTHONPATH=build/python /usr/bin/python3 examples/wrist_maps.py
"""
import os

import numpy as np

import msa_stiffness as msa
from msa_stiffness.plot import plot_map

here = os.path.dirname(os.path.abspath(__file__))
design = msa.Design.from_yaml(os.path.join(here, "wrist-rehab.yaml"))
print("K_C at home (N/m, N/rad, N m/rad):\n", np.array2string(msa.stiffness(design, (0, 0, 0)),
                                                          precision=4))
indices = ("min-rot-stiffness", "worst-force-deflection")
data = msa.map(design, "wrist", index=indices)
weakest = np.nanargmin(data["min-rot-stiffness"])
print("weakest rotational stiffness %.3g N m/rad at Z,Y,X =" % np.nanmin(data["min-rot-stiffness"]),
      data["zyx"][weakest], "deg")
os.makedirs("out", exist_ok=True)
plot_map(data["axes"], {name: data[name] for name in indices}, data["status"],
         design.name + " (from Python)", "out/wrist-map-python.png")
print("wrote out/wrist-map-python.png")
