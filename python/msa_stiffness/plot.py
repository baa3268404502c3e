"""Pictures for msa-stiffness: heat maps of stiffness indices over the wrist's range of motion.

python3 -m msa_stiffness.plot PREFIX.json  (written by `msa-stiffness map`) draws PREFIX.png:
one panel per index, colour bar with units, unreachable/singular cells hatched grey, home marked.
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

UNITS = {
    "min-trans-stiffness": ("smallest translational stiffness", "N/m"),
    "max-trans-stiffness": ("largest translational stiffness", "N/m"),
    "min-rot-stiffness": ("smallest rotational stiffness", "N m/rad"),
    "max-rot-stiffness": ("largest rotational stiffness", "N m/rad"),
    "deflection": ("deflection under the wrench", "m"),
    "worst-force-deflection": ("worst deflection per unit force", "m/N"),
    "worst-moment-deflection": ("worst rotation per unit moment", "rad/(N m)"),
    "serial-singularity": ("serial singularity measure", "0 singular .. 1"),
    "parallel-singularity": ("parallel singularity measure", "0 singular .. 1"),
}
AXIS_NAMES = {"z": "Z (deg)", "y": "Y (deg)", "x": "X (deg)"}


def heat_map(figure, panel, axes, data, label, unit, vmin=None, vmax=None, hatch=False):
    """One 2-D index map on `panel`: masked (non-finite) cells show the grey background (hatched
    when `hatch`), a colour bar with the unit, the home pose marked when inside the grid."""
    (a0, g0), (a1, g1) = axes
    panel.set_facecolor("0.85")
    extent = [g1.min(), g1.max(), g0.min(), g0.max()]
    image = panel.imshow(np.ma.masked_invalid(np.asarray(data, dtype=float)), origin="lower",
                         extent=extent, aspect="auto", cmap="viridis", interpolation="nearest",
                         vmin=vmin, vmax=vmax, zorder=1)
    if hatch:
        panel.add_patch(plt.Rectangle((extent[0], extent[2]), extent[1] - extent[0],
                                      extent[3] - extent[2], fill=False, hatch="//", color="0.6",
                                      zorder=0.5))
    figure.colorbar(image, ax=panel).set_label(f"{label} ({unit})")
    panel.set_xlabel(AXIS_NAMES[a1])
    panel.set_ylabel(AXIS_NAMES[a0])
    if g0.min() <= 0 <= g0.max() and g1.min() <= 0 <= g1.max():
        panel.plot([0], [0], marker="+", color="red", ms=12, mew=2, label="home", zorder=2)
        panel.legend(loc="upper right", fontsize=8)


def plot_map(axes, values, status, title, png):
    """axes: [(name, 1-D values)]; values: {index: array shaped like the grid}; status likewise."""
    names = list(values)
    figure, panels = plt.subplots(1, len(names), figsize=(max(7.5, 5.2 * len(names)), 4.4),
                                  squeeze=False)
    for panel, name in zip(panels[0], names):
        label, unit = UNITS.get(name, (name, ""))
        data = np.asarray(values[name], dtype=float)
        masked = np.ma.masked_invalid(data)
        if len(axes) == 1:
            (axis, grid), = axes
            panel.plot(grid, masked, color="tab:blue")
            bad = ~np.isfinite(data)
            if bad.any():
                panel.fill_between(grid, 0, 1, where=bad, color="0.8", hatch="//",
                                   transform=panel.get_xaxis_transform(), label="unreachable or singular")
                panel.legend(loc="best", fontsize=8)
            panel.set_xlabel(AXIS_NAMES[axis])
            panel.set_ylabel(f"{label} ({unit})")
            if grid.min() <= 0 <= grid.max():
                panel.axvline(0, color="k", lw=0.8, ls=":")
        else:
            heat_map(figure, panel, axes, data, label, unit, hatch=True)
        panel.set_title(label, fontsize=10)
    figure.suptitle(title + "   (grey hatched: unreachable or singular)", fontsize=10)
    figure.tight_layout()
    figure.savefig(png, dpi=110)
    plt.close(figure)


def main(argv):
    """python3 -m msa_stiffness.plot PREFIX.json [CSV PNG]: the map's files (by default
    PREFIX.csv and PREFIX.png beside the JSON; `msa-stiffness map` passes its temporary files)."""
    if len(argv) not in (2, 4):
        print("usage: python3 -m msa_stiffness.plot PREFIX.json [CSV PNG]", file=sys.stderr)
        return 2
    meta_path = argv[1]
    prefix = meta_path[:-5] if meta_path.endswith(".json") else meta_path
    csv_path, png_path = (argv[2], argv[3]) if len(argv) == 4 else (prefix + ".csv", prefix + ".png")
    with open(meta_path, encoding="utf-8") as f:
        meta = json.load(f)
    axes = [(g["axis"], np.linspace(g["from"], g["to"], g["count"])) for g in meta["grid"]]
    shape = tuple(len(values) for _, values in axes)
    indices = meta["indices"]
    values = {name: np.full(shape, np.nan) for name in indices}
    with open(csv_path, encoding="utf-8") as f:
        reader = csv.reader(f)
        header = next(reader)
        columns = {name: next(k for k, c in enumerate(header) if c.startswith(name + " ("))
                   for name in indices}
        for k, row in enumerate(reader):
            cell = np.unravel_index(k, shape)
            for name in indices:
                text = row[columns[name]]
                values[name][cell] = float(text) if text else np.nan
    plot_map(axes, values, None, f"{meta['design']}: mode {meta['mode']}, at {meta['at_deg']}",
             png_path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
