"""Two designs over the wrist's range of motion: the default (alpha1 = 50 deg) against a variant
with longer proximal arcs (alpha1 = 60 deg), side by side on one
colour scale: the effective rotational stiffness felt under a pure moment
(logarithmic by itself when the designs differ by orders of magnitude), masked cells
hatched by kind. Then both drawn at one pose with one fixed ellipsoid scale, so that the softer
design's ellipsoids are visibly larger. (Middle actuation is no alternative for this design: with
coaxial motors its three passive base joints share the z axis and the platform turns freely about
it, so every pose is singular; `msa-stiffness map` shows it all masked.) Run after `make build`:
    PYTHONPATH=build/python /usr/bin/python3 examples/compare_designs.py out/comparison.png
writes out/comparison.png and, beside it, comparison-alpha1-50.png and comparison-alpha1-60.png.
"""
import json
import os
import sys

import msa_stiffness as msa
from msa_stiffness.draw import compare, draw, drawn_radii

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "wrist-rehab.yaml"), encoding="utf-8") as f:
    text = f.read()
default = msa.Design.from_yaml(os.path.join(here, "wrist-rehab.yaml"))
longer = msa.Design.from_text(text.replace("alpha1: 50", "alpha1: 60").replace(
    "name: wrist-rehab", "name: wrist-rehab-alpha1-60"), "alpha1-60")
out = sys.argv[1] if len(sys.argv) > 1 else "design-comparison.png"
scale = compare([default, longer], ["wrist-rehab (alpha1 = 50 deg)", "variant (alpha1 = 60 deg)"],
                "wrist", "effective-rot-stiffness", out)
# One scale for both drawings: the automatic one of the softer design at this pose.
pose = (0, 20, 10)
softer = max((default, longer),
             key=lambda d: drawn_radii(d, pose)["compliance"]["rotational"].max())
fixed = drawn_radii(softer, pose)
stem, extension = os.path.splitext(out)
drawings = []
for design, tag in ((default, "alpha1-50"), (longer, "alpha1-60")):
    drawings.append(f"{stem}-{tag}{extension or '.png'}")
    draw(design, pose, drawings[-1], force_scale=fixed["force_scale"],
         moment_scale=fixed["moment_scale"])
print(json.dumps({"wrote": [out] + drawings, "log_scale": bool(scale["log"]),
                  "unit": scale["unit"]}))
