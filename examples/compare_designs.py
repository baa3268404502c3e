"""Two designs over the wrist's range of motion: the default (alpha1 = 50 deg) against a variant
with longer proximal arcs (alpha1 = 60 deg), smallest rotational stiffness side by side on one
colour scale. (Middle actuation is no alternative for this design: with coaxial motors its three
passive base joints share the z axis and the platform turns freely about it, so every pose is
singular; `msa-stiffness map` shows it all masked.) Run after `make build`:
    PYTHONPATH=build/python /usr/bin/python3 examples/compare_designs.py out/comparison.png
"""
import json
import os
import sys

import msa_stiffness as msa
from msa_stiffness.draw import compare

here = os.path.dirname(os.path.abspath(__file__))
text = open(os.path.join(here, "wrist-rehab.yaml")).read()
default = msa.Design.from_yaml(os.path.join(here, "wrist-rehab.yaml"))
longer = msa.Design.from_text(text.replace("alpha1: 50", "alpha1: 60"), "alpha1-60")
out = sys.argv[1] if len(sys.argv) > 1 else "design-comparison.png"
compare([default, longer], ["wrist-rehab (alpha1 = 50 deg)", "variant (alpha1 = 60 deg)"],
        "wrist", "min-rot-stiffness", out)
print(json.dumps({"wrote": out}))
