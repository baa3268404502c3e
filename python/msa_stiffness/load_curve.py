"""The load-deflection path of `msa-stiffness deflection --nonlinear --curve FILE.png`.

    python3 -m msa_stiffness.load_curve CURVE.csv OUT TITLE   (run by `msa-stiffness deflection`)

reads the path's CSV (the columns docs/commands.md lists for `--curve FILE.csv`: SI, the unit in
each header) and draws OUT (.png, .svg or .pdf by its extension): the point's displacement |dp|
(mm) and the platform's rotation |dphi| (deg) against the load, the large-displacement solution
solid with its converged steps marked, the linear model dashed, and the last stable equilibrium
before a limit point marked and labelled with its load.
"""
import csv
import math
import sys

import matplotlib
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .plot import number, save  # noqa: E402


def read_curve(path):
    """{column name without its unit: numpy array} from the curve's CSV."""
    with open(path, encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    names = [column.split(" (")[0] for column in rows[0]]
    data = np.array([[float(x) for x in row] for row in rows[1:]], dtype=float)
    return {name: data[:, k] for k, name in enumerate(names)}


def load_axis(curve):
    """(load values, axis label, unit): the force in N, or the moment in N m when no force acts."""
    if np.any(curve["force"] > 0):
        moment = np.any(curve["moment"] > 0)
        return curve["force"], "force |F| (N)" + (", with its moment" if moment else ""), "N"
    return curve["moment"], "moment |M| (N m)", "N m"


def plot_curve(curve, title, out):
    load, label, unit = load_axis(curve)
    limit = np.flatnonzero(curve["limit_point"] > 0)
    figure, panels = plt.subplots(1, 2, figsize=(10, 4.4))
    quantities = (("dp", "displacement |dp| of the point (mm)", 1e3),
                  ("dphi", "rotation |dphi| of the platform (deg)", 180 / math.pi))
    for panel, (name, ylabel, factor) in zip(panels, quantities):
        panel.plot(load, factor * curve[name], "-o", color="C0", markersize=3,
                   label="large displacements (converged steps)")
        panel.plot(load, factor * curve["linear_" + name], "--", color="C1",
                   label="linear model")
        if limit.size:
            k = limit[0]
            panel.plot(load[k], factor * curve[name][k], "X", color="C3", markersize=10,
                       label="limit point (last stable equilibrium)")
            panel.annotate(f"limit point\n{number(load[k])} {unit}",
                           (load[k], factor * curve[name][k]), textcoords="offset points",
                           xytext=(-12, -4), ha="right", va="top", fontsize=8, color="C3")
        panel.set_xlabel(label)
        panel.set_ylabel(ylabel)
        panel.set_xlim(left=0)
        panel.set_ylim(0, 1.08 * max(np.nanmax(factor * curve[name]),
                                     np.nanmax(factor * curve["linear_" + name]), 1e-12))
        panel.grid(True, alpha=0.3)
    panels[0].legend(fontsize=8, loc="upper left")
    figure.suptitle(title, fontsize=9)
    figure.tight_layout()
    save(figure, out)


def main(argv):
    matplotlib.use("Agg")  # the program's drawing: files, no display (never at import)
    if len(argv) != 4:
        print("usage: python3 -m msa_stiffness.load_curve CURVE.csv OUT TITLE", file=sys.stderr)
        return 2
    plot_curve(read_curve(argv[1]), argv[3], argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
