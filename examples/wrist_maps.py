"""The demo's maps from Python, in a few lines: stiffness over the wrist's range of motion, with
the cells below a stiffness one would accept masked, contour lines and anatomical axis labels.
    PYTHONPATH=build/python /usr/bin/python3 examples/wrist_maps.py [OUT.png|.svg|.pdf]
"""
import os
import sys

import numpy as np

import msa_stiffness as msa
from msa_stiffness.plot import plot_map

here = os.path.dirname(os.path.abspath(__file__))
design = msa.Design.from_yaml(os.path.join(here, "wrist-rehab.yaml"))
print("K_C at home (N/m, N/rad, N m/rad):\n", np.array2string(msa.stiffness(design, (0, 0, 0)),
                                                          precision=4))
indices = ("effective-rot-stiffness", "worst-force-deflection")
data = msa.map(design, "wrist", index=indices)
weakest = np.nanargmin(data["effective-rot-stiffness"])
print("weakest rotational stiffness %.3g N m/rad at Z,Y,X =" % np.nanmin(data["effective-rot-stiffness"]),
      data["zyx"][weakest], "deg")
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "wrist-map-python.png")
os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
# An assumed requirement: at least 3 N m/rad felt against the patient's moments (SI, as the map).
plot_map(data["axes"], {name: data[name] for name in indices}, data["status"],
         design.name + ": working mode +++ (from Python)", out, preset="wrist",
         options={"contours": 5}, cut={"index": "effective-rot-stiffness", "min": 3.0,
                                       "unit": "N m/rad"}, mode="+++")
print("wrote", out)
