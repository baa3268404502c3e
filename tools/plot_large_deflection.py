"""The plot of docs/validation.md, "Large deflections": how far the large-displacement and the
linear MSA models are from CalculiX NLGEOM as the load grows.

Usage: plot_large_deflection.py TABLE.csv OUT.png (the table msa_validate writes with
--large-deflection-csv; `make validate` runs both).
"""
import csv
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402


COLUMNS = ("case", "load_percent_of_radius", "nonlinear_translation", "nonlinear_rotation",
           "linear_translation", "linear_rotation")


def read_table(path):
    """{case: {column: [values]}}; ValueError naming what is missing or not a number."""
    cases = {}
    with open(path, newline="") as table:
        reader = csv.DictReader(table)
        missing = [name for name in COLUMNS if name not in (reader.fieldnames or ())]
        if missing:
            raise ValueError("missing columns " + ", ".join(missing))
        for row in reader:
            if any(row.get(name) is None for name in COLUMNS):
                raise ValueError(f"line {reader.line_num}: a short row")
            case = cases.setdefault(row["case"], {key: [] for key in COLUMNS[1:]})
            for key in COLUMNS[1:]:
                case[key].append(float(row[key]))
    return cases


def plot(cases, out):
    figure, panels = plt.subplots(1, 2, figsize=(10, 5.0), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for panel, part, title in zip(panels, ("translation", "rotation"),
                                  ("displacement of the point", "rotation of the platform")):
        for colour, (name, case) in zip(colours, cases.items()):
            load = case["load_percent_of_radius"]
            panel.plot(load, case["nonlinear_" + part], "-o", color=colour, markersize=4)
            panel.plot(load, case["linear_" + part], "--s", color=colour, markersize=4)
        panel.set_title(title)
        panel.set_xlabel("load: linear deflection of the point (% of the link radius)")
        # The difference of the vectors (direction and size), the table's first number; the
        # table's second, of the magnitudes only, is smaller (docs/validation.md).
        panel.set_ylabel("direction and size:\n|MSA - CalculiX| / |CalculiX| (%)")
        panel.set_xlim(0, None)
        panel.set_ylim(0, None)
        panel.grid(True, alpha=0.3)
    handles = [Line2D([], [], color=colour, label=name)
               for colour, name in zip(colours, cases)]
    handles += [Line2D([], [], color="black", marker="o", label="large-displacement MSA"),
                Line2D([], [], color="black", linestyle="--", marker="s", label="linear MSA")]
    figure.suptitle("Large deflections: MSA against CalculiX NLGEOM (solid links)")
    figure.subplots_adjust(left=0.07, right=0.98, top=0.86, bottom=0.26, wspace=0.22)
    figure.legend(handles=handles, loc="lower center", ncol=3, frameon=False)
    # Atomically: a failed run leaves the previous picture, never half of one.
    directory = os.path.dirname(os.path.abspath(out))
    handle, temporary = tempfile.mkstemp(suffix=".png", dir=directory)
    os.close(handle)
    try:
        figure.savefig(temporary, dpi=110)
        os.replace(temporary, out)
    except BaseException:
        os.unlink(temporary)
        raise
    return figure


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        cases = read_table(argv[1])
    except (OSError, KeyError, ValueError) as error:
        print(f"plot_large_deflection: {argv[1]}: {error}", file=sys.stderr)
        return 2
    if not cases:
        print(f"plot_large_deflection: {argv[1]}: no rows", file=sys.stderr)
        return 2
    plt.close(plot(cases, argv[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
