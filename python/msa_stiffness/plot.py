"""Pictures for msa-stiffness: maps of stiffness indices over the wrist's range of motion, and the
helpers the drawings and comparisons of msa_stiffness.draw share with them.

    python3 -m msa_stiffness.plot PREFIX.json [CSV OUT]   (run by `msa-stiffness map`)

draws OUT (by default PREFIX.png; the format follows OUT's extension: .png, .svg or .pdf, any
other is PNG): one panel per index, a heat map over two grid axes or a curve over one, masked
cells hatched by kind (unreachable, singular, limit-point, diverged, below the cut), the home pose
marked. The load limits (critical-load, linear-valid-load) are given at limit-point and diverged
cells too: there the hatch is drawn over the colour; their values at the search's cap (the JSON's
load_limits, 100 x the wrench) are lower bounds, hatched apart and left out of the colour scale.

Units (one rule for every picture of this package). The files stay in SI; a picture shows what
a designer measures and compares, so that ticks read as plain numbers without exponents:

- what moves, a deflection or a compliance, is shown as a length in mm, or in um when the largest
  magnitude shown is below 0.1 mm (m -> mm or um, m/N -> mm/N or um/N), and as an angle in deg
  (rad/(N m) -> deg/(N m));
- what resists, a stiffness, is shown per mm for translations (N/m -> N/mm) and per radian for
  rotations (N m/rad stays: the unit of actuator data sheets and of the wrist-stiffness
  literature, and the one the command line prints);
- singularity measures and the kinematic conditioning are dimensionless (0 singular .. 1).

The map's JSON (written by `msa-stiffness map`) is read for: design, mode, at_deg, grid, indices,
units, preset (null or a wrist preset: anatomical axis labels), wrench (the load, in the title),
point and tool_point (where the indices are evaluated), cut ({index, min, unit}: cells below it
are masked as below-cut) and plot ({ranges: {INDEX: [vmin, vmax]} in the CSV's SI unit, null for
automatic; log: bool; contours: number of labelled contour lines; cmap: a matplotlib colour map}).
Every key but grid and indices is optional; absent keys keep the defaults.
"""
import csv
import json
import math
import os
import sys
import textwrap

import matplotlib
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import colors as mcolors  # noqa: E402
from matplotlib import ticker  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from . import _checks, _core  # noqa: E402

# name -> (what the panel title says, what the colour bar or y axis says, SI unit of the files):
# the library's one table of indices (msa/spm/indices.hpp), not a copy.
INDICES = {row["name"]: (row["title"], row["quantity"], row["unit"])
           for row in _core.pose_index_table()}
# Kept for callers of the former interface: name -> (label, SI unit).
UNITS = {name: (label, unit) for name, (label, _, unit) in INDICES.items()}

# The wrist presets' anatomy (forearm along the platform's z axis): axis -> (negative, positive).
ANATOMY = {"y": ("extension", "flexion"), "x": ("radial", "ulnar"),
           "z": ("supination", "pronation")}
WRIST_PRESETS = tuple(name for name, _ in _core.WRIST_PRESETS)

# Masked cells by kind: distinct greys and hatches, none of them in the colour maps' range.
MASKS = {
    "unreachable": dict(face="0.82", hatch="//", label="unreachable in this working mode"),
    "singular": dict(face="0.55", hatch="xx", label="singular"),
    "limit-point": dict(face="0.7", hatch="\\\\", label="limit point before the load"),
    "diverged": dict(face="0.65", hatch="--", label="path not followed to the load (diverged)"),
    "below-cut": dict(face="0.97", hatch="..", label="below the cut"),
    "masked": dict(face="0.82", hatch="//", label="unreachable or singular"),
}
# The statuses of reachable poses whose structure does not carry the wrench: a cell there keeps
# the load limits' values, drawn under the hatch (no face).
LOAD_NOT_CARRIED = ("limit-point", "diverged")
# Cells whose load limit is the search's cap (a lower bound: no limit point below it).
AT_CAP = dict(face="white", hatch="++",
              label="a lower bound: no limit point up to {cap} x the load (or the path stopped)")
# The indices of the load path's limits, in N or N m (M50, M51).
LOAD_LIMITS = ("critical-load", "linear-valid-load")
HATCH_COLOUR = "0.3"
MICRO = "\u00b5"
FLAT = 1e-6      # a relative spread below this is a constant drawn as a flat line ...
FLAT_RANGE = 0.05  # ... within +-5 % of its value
CURVE_MARGIN = 0.05  # a curve's automatic y range leaves this fraction of it above and below


def display_unit(si_unit, values=()):
    """(unit shown, factor from the SI unit) by the module's rule; lengths in mm, or um when the
    largest finite magnitude of `values` (SI) is below 0.1 mm."""
    finite = np.abs(np.asarray(values, dtype=float))
    finite = finite[np.isfinite(finite)]
    small = finite.size > 0 and finite.max() < 1e-4
    length = (MICRO + "m", 1e6) if small else ("mm", 1e3)
    table = {
        "N/m": ("N/mm", 1e-3),
        "N m/rad": ("N m/rad", 1.0),
        "m": length,
        "m/N": (length[0] + "/N", length[1]),
        "rad": ("deg", 180 / math.pi),
        "rad/(N m)": ("deg/(N m)", 180 / math.pi),
        "-": ("", 1.0),
        "": ("", 1.0),
    }
    return table.get(si_unit, (si_unit, 1.0))


def with_unit(text, unit):
    """'text (unit)', or the text alone for a dimensionless quantity."""
    return f"{text} ({unit})" if unit else text


def number(value):
    """A value as a designer reads it: 3 significant digits, no exponent between 1e-3 and 1e5."""
    if value == 0 or 1e-3 <= abs(value) < 1e5:
        return f"{value:.3g}" if abs(value) < 1e3 else f"{value:.0f}"
    return f"{value:.2e}"


def axis_label(axis, preset=None, unit="deg"):
    """'Y (deg)' for an Euler angle, 'x (mm)' or 'phi (deg)' for a planar robot's coordinates,
    or with a wrist preset the anatomy: 'Y (deg): extension <- -> flexion'."""
    name = axis.upper() if len(axis) == 1 and unit == "deg" else axis
    label = f"{name} ({unit})"
    if preset in WRIST_PRESETS and axis in ANATOMY:
        negative, positive = ANATOMY[axis]
        label += f": {negative} \u2190  \u2192 {positive}"
    return label


def is_flat(values):
    """True when the finite values are one constant up to rounding (relative spread < FLAT)."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    return values.size > 0 and np.ptp(values) <= FLAT * np.abs(values).max()


def value_range(values, log=False, requested=(None, None), margin=0.0):
    """(vmin, vmax) for the finite `values`: the requested bounds where given; a constant (is_flat)
    widened to +-FLAT_RANGE so that it shows as a flat line or colour with readable ticks instead
    of rounding noise; else the data's range widened by `margin` of it (a curve clear of the
    frame; log scales in ratio); (0, 1) when nothing is finite."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values) & ((values > 0) if log else True)]
    low, high = (float(values.min()), float(values.max())) if values.size else (None, None)
    if is_flat(values):
        centre = 0.5 * (low + high)
        half = FLAT_RANGE * abs(centre) if centre != 0 else 1.0
        low, high = centre - half, centre + half
    elif values.size and margin:
        if log:
            ratio = (high / low) ** margin
            low, high = low / ratio, high * ratio
        else:
            low, high = low - margin * (high - low), high + margin * (high - low)
    low = requested[0] if requested[0] is not None else low
    high = requested[1] if requested[1] is not None else high
    if low is None or high is None or not low < high:
        if low is None:
            low, high = (0.1, 1.0) if log else (0.0, 1.0)
        else:
            high = low * 10 if log else low + max(1.0, abs(low))
    return low, high


def plain_formatter():
    """Tick labels as plain numbers: never an offset ('1e-11 + 1.61e1') nor a multiplier."""
    formatter = ticker.ScalarFormatter(useOffset=False)
    formatter.set_scientific(False)
    return formatter


def style_axis(axis, log=False):
    """Plain tick labels on a linear axis; 1-2-5 labels on a logarithmic one."""
    if log:
        axis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
        axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(ticker.NullFormatter())
    else:
        axis.set_major_formatter(plain_formatter())


def cell_edges(centres):
    """Edges of the cells centred on the grid values (a single value: a cell 1 deg wide)."""
    centres = np.asarray(centres, dtype=float)
    if centres.size == 1:
        return np.array([centres[0] - 0.5, centres[0] + 0.5])
    middle = 0.5 * (centres[1:] + centres[:-1])
    return np.concatenate([[2 * centres[0] - middle[0]], middle, [2 * centres[-1] - middle[-1]]])


def _runs(flags):
    """(start, stop) of the runs of True in a 1-D boolean array."""
    padded = np.concatenate([[False], flags, [False]]).astype(int)
    changes = np.flatnonzero(np.diff(padded))
    return zip(changes[::2], changes[1::2])


def mask_legend(status, cut=None, counts=True, valued=()):
    """Legend handles (hatched grey patches) for each kind of masked cell present in `status`,
    with how many cells of the grid it covers when `counts`; a kind in `valued` (drawn over the
    colour of a load limit) has no face."""
    kinds = [kind for kind in MASKS if np.any(np.asarray(status) == kind)]
    handles = []
    for kind in kinds:
        style = MASKS[kind]
        label = cut_label(cut) if kind == "below-cut" and cut else style["label"]
        if counts:
            label += f" ({int(np.sum(np.asarray(status) == kind))} of {np.asarray(status).size}" \
                     " cells)"
        face = "none" if kind in valued else style["face"]
        handles.append(Patch(facecolor=face, edgecolor=HATCH_COLOUR, hatch=style["hatch"],
                             lw=0, label=label))
    return handles


def cut_label(cut):
    """'below 5 N m/rad effective rotational stiffness' for the JSON's cut."""
    name = cut.get("index", "")
    si_unit = cut.get("unit") or INDICES.get(name, ("", "", ""))[2]
    unit, factor = display_unit(si_unit, [cut["min"]])
    what = INDICES.get(name, (name,))[0].split(",")[0].split(" (")[0]
    return f"below {number(cut['min'] * factor)} {unit} {what}".replace("  ", " ")


def draw_masks(panel, status, x_edges, y_edges=None, shown=None, at_cap=None):
    """Hatched grey rectangles over the masked cells, one per run of equal kind along a row (so a
    4000 x 4000 grid stays a few thousand polygons). Without y_edges (a curve) they span the
    panel's height. `shown`: the cells whose value is drawn (a load limit at a limit-point or
    diverged cell): there the hatch is drawn over the colour, without a face. `at_cap`: the cells
    whose load limit is the search's cap (AT_CAP)."""
    status = np.asarray(status)
    shown = np.zeros(status.shape, bool) if shown is None else np.asarray(shown, bool)
    layers = []
    for kind, style in MASKS.items():
        layers.append(((status == kind) & ~shown, style["face"], style["hatch"], 0.5))
        if kind in LOAD_NOT_CARRIED:
            layers.append(((status == kind) & shown, "none", style["hatch"], 1.5))
    if at_cap is not None:
        layers.append((np.asarray(at_cap, bool), AT_CAP["face"], AT_CAP["hatch"], 1.5))
    for cells, face, hatch, order in layers:
        rows = cells[None, :] if y_edges is None else cells
        boxes = []
        for r, row in enumerate(rows):
            if y_edges is None:
                y0, y1 = 0.0, 1.0
            else:
                y0, y1 = y_edges[r], y_edges[r + 1]
            for a, b in _runs(row):
                x0, x1 = x_edges[a], x_edges[b]
                boxes.append([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        if boxes:
            panel.add_collection(PolyCollection(
                boxes, facecolors=face, edgecolors=HATCH_COLOUR, hatch=hatch,
                linewidths=0, zorder=order,
                transform=panel.get_xaxis_transform() if y_edges is None else panel.transData))


def no_cell_text(panel, status, mode=None, at_cap=None):
    """The message in a panel without a single usable cell, above the masks and markers; a load
    limit's panel whose every value is a lower bound (at_cap, hatched) says so instead."""
    kinds, counts = np.unique(np.asarray(status), return_counts=True)
    where = f" in working mode {mode}" if mode else ""
    bounds = int(np.count_nonzero(at_cap)) if at_cap is not None else 0
    if bounds:
        text = (f"every value a lower bound{where}:\n{bounds} cells without a limit point "
                "within the search")
    elif list(kinds) == ["unreachable"]:
        text = "no cell is reachable" + where
    else:
        text = f"no usable cell{where}:\n" + ", ".join(f"{n} {k}" for k, n in zip(kinds, counts))
    panel.text(0.5, 0.5, text, transform=panel.transAxes, ha="center", va="center", fontsize=11,
               zorder=10, bbox=dict(facecolor="white", edgecolor="0.3", boxstyle="round"))


def mark_home(panel, x_range, y_range=None, unit="deg", fixed=()):
    """The home pose (all coordinates 0) as a red cross, when inside the grid; returns its
    handle. `unit`: of the grid's axis (a curve's label) or "" when not all angles. `fixed`: the
    values of the coordinates the grid holds fixed (a map's `at`): unless all are 0, the grid's
    origin is not home (x = y = 0 at phi = 10 deg) and nothing is marked."""
    inside = min(x_range) <= 0 <= max(x_range) and (y_range is None or
                                                      min(y_range) <= 0 <= max(y_range))
    if not inside or any(value != 0 for value in fixed):
        return None
    if y_range is None:
        return panel.axvline(0, color="red", lw=1, ls=":", zorder=3, label=f"home (0 {unit})")
    return panel.plot([0], [0], ls="none", marker="+", color="red", ms=12, mew=2, zorder=3,
                      label="home (all angles 0)" if unit == "deg" else
                      "home (all coordinates 0)")[0]


def heat_map(panel, axes, data, status, norm, cmap="viridis", contours=0, preset=None, mode=None,
             axis_units=("deg", "deg"), at_cap=None):
    """One index over two grid axes on `panel` (data in display units, first axis vertical):
    masked cells hatched by kind (over the colour where a limit-point or diverged cell has a
    value), optional labelled contour lines; `at_cap` cells hatched as lower bounds. Returns the
    image, or None when no cell is usable."""
    (a0, g0), (a1, g1) = axes
    x_edges, y_edges = cell_edges(g1), cell_edges(g0)
    data = np.asarray(data, dtype=float)
    usable = np.isfinite(data)
    if norm is not None and isinstance(norm, mcolors.LogNorm):
        usable &= data > 0
    image = None
    if usable.any():
        image = panel.imshow(np.ma.masked_where(~usable, data), origin="lower",
                             extent=[x_edges[0], x_edges[-1], y_edges[0], y_edges[-1]],
                             aspect="auto", cmap=cmap, norm=norm, interpolation="nearest", zorder=1)
        if contours > 0 and data.shape[0] > 1 and data.shape[1] > 1:
            _contours(panel, g1, g0, np.ma.masked_where(~usable, data), norm, contours)
    else:
        no_cell_text(panel, status, mode, at_cap)
    draw_masks(panel, status, x_edges, y_edges, shown=usable, at_cap=at_cap)
    panel.set_xlim(x_edges[0], x_edges[-1])
    panel.set_ylim(y_edges[0], y_edges[-1])
    panel.set_xlabel(axis_label(a1, preset, axis_units[1]))
    panel.set_ylabel(axis_label(a0, preset, axis_units[0]))
    if axis_units[0] == axis_units[1] == "mm":
        panel.set_aspect("equal")  # a workspace in the plane: lengths to scale
    return image


def _contours(panel, x, y, data, norm, count):
    """About `count` labelled contour lines at round values inside the data's range (1-2-5
    decades on a log scale), black over light colours and white over dark ones."""
    low, high = max(norm.vmin, data.min()), min(norm.vmax, data.max())
    if not low < high:
        return
    if isinstance(norm, mcolors.LogNorm):
        levels = ticker.LogLocator(subs=(1.0, 2.0, 5.0)).tick_values(low, high)
    else:
        levels = ticker.MaxNLocator(count + 1).tick_values(low, high)
    levels = [level for level in levels if low < level < high]
    if not levels:
        return
    shades = ["white" if norm(level) < 0.45 else "black" for level in levels]
    lines = panel.contour(x, y, data, levels=levels, colors=shades, linewidths=0.8, zorder=2)
    panel.clabel(lines, fmt=number, fontsize=7, inline=True)


def curve(panel, axis, grid, data, status, limits, log=False, preset=None, mode=None, cut=None,
          unit="", axis_unit="deg", at_cap=None):
    """One index over one grid axis (data in display units): masked cells hatched by kind, the
    y axis without offset notation, a constant shown as a flat line within +-5 %."""
    data = np.asarray(data, dtype=float)
    usable = np.isfinite(data) & ((data > 0) if log else True)
    edges = cell_edges(grid)
    if usable.any():
        marker = "o" if usable.sum() < 40 else None
        panel.plot(grid, np.where(usable, data, np.nan), color="tab:blue", lw=1.8, marker=marker,
                   ms=4, zorder=2)
        if is_flat(data[usable]) and usable.sum() > 1:
            constant = number(float(np.mean(data[usable])))
            panel.text(0.5, 0.9, f"constant over the grid: {constant} {unit}".strip(),
                       transform=panel.transAxes, ha="center", fontsize=9, zorder=10,
                       bbox=dict(facecolor="white", edgecolor="none", alpha=0.8))
    else:
        no_cell_text(panel, status, mode)
        panel.set_yticks([])
    if log:
        panel.set_yscale("log")
    style_axis(panel.yaxis, log)
    panel.set_ylim(*limits)
    if cut is not None and limits[0] < cut < limits[1]:
        panel.axhline(cut, color="0.3", ls="--", lw=1, zorder=1.5)
    draw_masks(panel, status, edges, shown=usable, at_cap=at_cap)
    panel.set_xlim(edges[0], edges[-1])
    panel.set_xlabel(axis_label(axis, preset, axis_unit))
    panel.grid(alpha=0.3)


def colour_bar(figure, mappable, panels, label, log=False):
    """A colour bar with plain (or 1-2-5 logarithmic) tick labels and the quantity's unit."""
    bar = figure.colorbar(mappable, ax=panels, fraction=0.06, pad=0.03)
    style_axis(bar.ax.yaxis, log)
    bar.set_label(label)
    return bar


def make_norm(low, high, log):
    return mcolors.LogNorm(low, high) if log else mcolors.Normalize(low, high)


def save(figure, path, dpi=110):
    """Writes the figure in the format of the path's extension (.png, .svg, .pdf; any other name,
    e.g. a temporary without extension, gets PNG), with text kept as text in SVG and PDF (it stays
    searchable and editable in a report)."""
    extension = os.path.splitext(path)[1].lower().lstrip(".")
    supported = figure.canvas.get_supported_filetypes()
    file_format = extension if extension in supported else "png"
    with matplotlib.rc_context({"svg.fonttype": "none", "pdf.fonttype": 42}):
        figure.savefig(path, format=file_format, dpi=dpi)
    plt.close(figure)


def figure_legend(figure, handles):
    """The legend under the panels, inside the figure whatever its width: as many columns (up to
    three) as fit in the figure's width, measured once drawn, and in one column labels wrapped
    to fit; returns the fraction of the figure's height it takes, for tight_layout's rect."""
    if not handles:
        return 0.0
    renderer = figure.canvas.get_renderer()
    room = 0.96 * figure.bbox.width
    for columns in range(min(3, len(handles)), 0, -1):
        legend = figure.legend(handles=handles, loc="lower center", ncol=columns, fontsize=8,
                               frameon=False, bbox_to_anchor=(0.5, 0.005))
        box = legend.get_window_extent(renderer)
        if box.width <= room:
            break
        legend.remove()
        if columns == 1:
            # One entry wider than the figure: its label wrapped to the room left.
            for handle in handles:
                label = handle.get_label()
                width = max(20, int(len(label) * room / box.width) - 4)
                handle.set_label("\n".join(textwrap.wrap(label, width)))
            legend = figure.legend(handles=handles, loc="lower center", ncol=1, fontsize=8,
                                   frameon=False, bbox_to_anchor=(0.5, 0.005))
            box = legend.get_window_extent(renderer)
    return (box.height + 0.1 * figure.dpi) / figure.bbox.height


def wrapped(text, width):
    return "\n".join(textwrap.wrap(text, width))


def derived_status(values, status):
    """The status grid: given, or (former callers) 'masked' wherever the first index is NaN."""
    if status is not None:
        return np.asarray(status).astype(str)
    first = np.asarray(next(iter(values.values())), dtype=float)
    return np.where(np.isfinite(first), "ok", "masked")


def apply_cut(values, status, cut):
    """Marks ok cells whose cut index is below the cut's minimum as below-cut (the command line
    already did so; Python callers pass raw maps) and blanks their values."""
    if not cut or cut.get("index") not in values:
        return values, status
    data = np.asarray(values[cut["index"]], dtype=float)
    below = (status == "ok") & np.isfinite(data) & (data < cut["min"])
    status = np.where(below, "below-cut", status)
    values = {name: np.where(status == "ok", np.asarray(v, dtype=float), np.nan)
              for name, v in values.items()}
    return values, status


def load_cap_cells(name, values, load_limits):
    """The cells whose load limit (critical-load, linear-valid-load) is the search's cap, cap x
    the wrench's magnitude: lower bounds (`load_limits`: the map JSON's, with the wrench's
    magnitude added as "load"; None: none)."""
    values = np.asarray(values, dtype=float)
    if name not in LOAD_LIMITS or not load_limits or not load_limits.get("load"):
        return np.zeros(values.shape, bool)
    cap = load_limits["cap"] * load_limits["load"]
    with np.errstate(invalid="ignore"):
        return np.isfinite(values) & (values >= cap * (1 - 1e-9))


def load_text(wrench, frame):
    """'load F = (..) N, M = (..) N m in FRAME axes': a title's line for a wrench given in the
    axes of `frame` (base or platform: the outputs' wrench_frame)."""
    force = ", ".join(number(v) for v in wrench[:3])
    moment = ", ".join(number(v) for v in wrench[3:])
    return f"load F = ({force}) N, M = ({moment}) N m in {frame} axes"


def wrench_load(wrench):
    """The load's magnitude along the wrench (robot::load_magnitude): its force's, or its
    moment's for a pure moment."""
    wrench = np.asarray(wrench, dtype=float)
    force = float(np.linalg.norm(wrench[:3]))
    return force if force > 0 else float(np.linalg.norm(wrench[3:]))


def plot_map(axes, values, status, title, out, units=None, preset=None, options=None, cut=None,
             mode=None, load_limits=None, fixed=()):
    """Draws a map into `out` (format by extension).

    axes: [(name, 1-D values in deg)] or [(name, values, unit)] (unit "deg" or "m", shown in
    mm), one or two; values: {index: SI array shaped like the grid};
    status: an array of ok / unreachable / singular / below-cut like the grid (None: NaN cells
    are 'unreachable or singular'; limit-point and diverged cells keep the load limits'
    values); title: one or more lines; units: {index: SI unit} (default:
    INDICES); preset: a wrist preset (anatomical axis labels); options: the JSON's "plot"
    (ranges in SI, log, contours, cmap); cut: the JSON's "cut"; mode: the working mode (named
    when no cell is reachable); load_limits: the JSON's "load_limits" with "load", the wrench's
    magnitude (wrench_load): the load limits at the cap are hatched as lower bounds; fixed: the
    values of the coordinates the grid does not vary (fixed_coordinates: the home pose is marked
    only when they are all 0). Returns the (closed) figure, for inspection."""
    options = options or {}
    # Each axis in display units: angles in deg, lengths (m in the files) in mm.
    axis_units = []
    shown = []
    for axis in axes:
        name, grid = axis[0], np.asarray(axis[1], dtype=float)
        unit = axis[2] if len(axis) > 2 else "deg"
        if unit == "m":
            grid, unit = grid * 1e3, "mm"
        shown.append((name, grid))
        axis_units.append(unit)
    axes = shown
    home_unit = axis_units[0] if all(u == "deg" for u in axis_units) or len(axes) == 1 else ""
    # critical-load-bounded (written with critical-load, M50) is drawn as critical-load's hatch
    # over the bounded cells, not as a panel of its own beside it.
    bounded = values.get("critical-load-bounded")
    names = [n for n in values if not (n == "critical-load-bounded" and "critical-load" in values)]
    status = derived_status(values, status)
    values, status = apply_cut(values, status, cut)
    cmap = options.get("cmap") or "viridis"
    if cmap not in plt.colormaps():
        raise ValueError(f"plot.cmap: unknown colour map '{cmap}'")
    log = bool(options.get("log", False))
    contours = int(options.get("contours") or 0)
    ranges = options.get("ranges") or {}
    two_d = len(axes) == 2
    title_lines = title.count("\n") + 1
    width = max(6.5, (5.6 if two_d else 5.0) * len(names))
    height = 4.6 + 0.2 * title_lines
    figure, panels = plt.subplots(1, len(names), figsize=(width, height), squeeze=False)
    handles = []
    caps = np.zeros(status.shape, bool)
    masked_kinds = set()  # kinds drawn with their face in some panel
    for panel, name in zip(panels[0], names):
        label, short, si_default = INDICES.get(name, (name, name, ""))
        si_unit = (units or {}).get(name, si_default)
        raw = np.asarray(values[name], dtype=float)
        at_cap = load_cap_cells(name, raw, load_limits)
        if name == "critical-load" and bounded is not None:
            at_cap = np.isfinite(raw) & (np.asarray(bounded, dtype=float) == 1)
        caps |= at_cap
        raw = np.where(at_cap, np.nan, raw)  # lower bounds: out of the colour scale
        masked_kinds |= set(np.unique(status[~np.isfinite(raw) & ~at_cap]))
        unit, factor = display_unit(si_unit, raw)
        data = raw * factor
        requested = [None if v is None else v * factor for v in ranges.get(name, [None, None])]
        index_log = log and bool(np.any(data[np.isfinite(data)] > 0))
        limits = value_range(data, index_log, requested, margin=0.0 if two_d else CURVE_MARGIN)
        cut_value = cut["min"] * factor if cut and cut.get("index") == name else None
        if two_d:
            image = heat_map(panel, axes, data, status, make_norm(*limits, index_log), cmap,
                             contours, preset, mode, axis_units, at_cap)
            if image is not None:
                colour_bar(figure, image, panel, with_unit(short, unit), index_log)
            home = mark_home(panel, axes[1][1], axes[0][1], home_unit, fixed)
        else:
            (axis, grid), = axes
            curve(panel, axis, grid, data, status, limits, index_log, preset, mode, cut_value,
                  unit, axis_units[0], at_cap)
            panel.set_ylabel(with_unit(short, unit))
            home = mark_home(panel, grid, unit=home_unit, fixed=fixed)
        panel.set_title(wrapped(label + (" (log scale)" if index_log else ""), 42), fontsize=10)
    if home is not None:
        handles.append(home)
    if cut and not two_d and cut.get("index") in names:
        handles.append(Line2D([], [], color="0.3", ls="--", lw=1, label="cut: " + cut_label(cut)))
    handles += mask_legend(status, cut, valued=set(LOAD_NOT_CARRIED) - masked_kinds)
    if caps.any():
        handles.append(Patch(facecolor=AT_CAP["face"], edgecolor=HATCH_COLOUR,
                             hatch=AT_CAP["hatch"], lw=0,
                             label=AT_CAP["label"].format(cap=number(load_limits["cap"])) +
                             f" ({int(caps.sum())} of {caps.size} cells)"))
    # Each line wrapped to the figure's width (about 12 characters an inch at 10 pt): a one-panel
    # map of a six-coordinate robot names five fixed coordinates, wider than its panel.
    width = max(40, int(12 * figure.get_figwidth()))
    figure.suptitle("\n".join(wrapped(line, width) for line in title.split("\n")), fontsize=10)
    bottom = figure_legend(figure, handles)
    figure.tight_layout(rect=(0, bottom, 1, 1))
    save(figure, out)
    return figure


def fixed_coordinates(meta):
    """The values of the coordinates a map's grid does not vary (the JSON's `at`, in its files'
    units; at_deg for maps before `at`), in the robot's coordinate order."""
    grid_axes = {g["axis"] for g in meta["grid"]}
    coordinates = meta.get("coordinates")
    names = [c["name"] for c in coordinates] if coordinates else ["z", "y", "x"]
    at = meta.get("at", meta.get("at_deg", (0, 0, 0)))
    return tuple(float(value) for name, value in zip(names, at) if name not in grid_axes)


def map_title(meta):
    """The title lines: design, working mode, fixed angles; where the indices are evaluated; the
    load when an index depends on it."""
    grid_axes = {g["axis"] for g in meta["grid"]}
    coordinates = meta.get("coordinates")
    if coordinates is None:  # the spherical robot's Euler angles (maps before "coordinates")
        fixed = ", ".join(f"{axis.upper()} = {number(value)}" for axis, value in
                          zip("zyx", meta.get("at_deg", (0, 0, 0))) if axis not in grid_axes)
        fixed = f"{fixed} deg" if fixed else ""
    else:
        parts = []
        for coordinate, value in zip(coordinates, meta.get("at", (0, 0, 0))):
            name, unit = coordinate["name"], coordinate["unit"]
            if name in grid_axes:
                continue
            if unit == "m":
                value, unit = value * 1e3, "mm"
            shown = name.upper() if len(name) == 1 and unit == "deg" else name
            parts.append(f"{shown} = {number(value)} {unit}")
        fixed = ", ".join(parts)
    lines = [f"{meta.get('design', '')}: working mode {meta.get('mode', 'default')}"
             + (f", {fixed}" if fixed else "")]
    where = "at " + meta.get("output_point", "the centre O")
    tool = meta.get("tool_point")
    if meta.get("point") == "tool" and tool is not None:
        where = "at the tool point (" + ", ".join(number(1e3 * c) for c in tool) + \
                ") mm of the platform"
    wrench = meta.get("wrench")
    # the indices under the load
    loaded = ("deflection", "loaded-deflection", "linear-error", "critical-load-bounded") + \
        LOAD_LIMITS
    if wrench is not None and any(name in meta["indices"] for name in loaded):
        # The wrench's axes as the map's JSON says (wrench_frame; maps before it: base).
        lines.append(load_text(wrench, meta.get("wrench_frame", "base")))
        lines.append(where)
    elif meta.get("point") == "tool":
        lines.append("indices " + where)
    return "\n".join(lines)


# The most cells a map's picture reads per axis: a larger grid (up to 4000 x 4000 cells, 1.6e7
# rows) is drawn from every k-th value of each axis, above the picture's pixels anyway, so that
# the picture's time and memory stay bounded (docs/reliability.md, "Bounds").
MAX_DRAWN_PER_AXIS = 1000


def _grid_cell(k, shape):
    """Row k of a grid in row-major order (the first axis slowest) as a cell (cheaper than
    np.unravel_index, called once a row)."""
    cell = []
    for n in reversed(shape):
        k, c = divmod(k, n)
        cell.append(c)
    return tuple(reversed(cell))


def read_map(meta, csv_path, max_per_axis=None):
    """(axes, values {index: SI array}, status array, units {index: SI unit}) from the map's CSV,
    whose header is `z (deg),y (deg),x (deg),status,NAME (UNIT),...` and rows run over the grid
    with the first axis slowest; numbers are empty unless the status is ok. With `max_per_axis`,
    an axis longer than that keeps every k-th value (the first kept), k the smallest that fits."""
    # The values the command wrote (its one grid expansion); older maps give only the ends.
    full = [(g["axis"], np.asarray(g["values"], dtype=float) if "values" in g else
             np.linspace(g["from"], g["to"], g["count"]), g.get("unit", "deg"))
            for g in meta["grid"]]
    full_shape = tuple(len(axis[1]) for axis in full)
    strides = tuple(max(1, -(-n // max_per_axis)) if max_per_axis else 1 for n in full_shape)
    axes = [(name, values[::k], unit) for (name, values, unit), k in zip(full, strides)]
    shape = tuple(len(axis[1]) for axis in axes)
    indices = meta["indices"]
    values = {name: np.full(shape, np.nan) for name in indices}
    status = np.full(shape, "unreachable", dtype=object)
    units = dict(meta.get("units") or {})
    thinned = any(k > 1 for k in strides)
    with open(_checks.path("csv_path", csv_path), encoding="utf-8", newline="") as f:
        header = next(csv.reader([f.readline()]))
        columns = {}
        for name in indices:
            k, column = next((k, c) for k, c in enumerate(header) if c.startswith(name + " ("))
            columns[name] = k
            units[name] = column[len(name) + 2:-1]
        status_column = header.index("status") if "status" in header else None
        for k, line in enumerate(f):
            full_cell = _grid_cell(k, full_shape)
            if thinned and any(c % s for c, s in zip(full_cell, strides)):
                continue  # a row the picture does not draw: not even parsed
            cell = tuple(c // s for c, s in zip(full_cell, strides))
            row = next(csv.reader([line]))
            for name in indices:
                text = row[columns[name]]
                values[name][cell] = float(text) if text else np.nan
            if status_column is not None:
                status[cell] = sys.intern(row[status_column])
            else:
                status[cell] = "ok" if all(row[columns[n]] for n in indices) else "masked"
    return axes, values, status.astype(str), units


def main(argv):
    """python3 -m msa_stiffness.plot PREFIX.json [CSV OUT]: the map's files (by default
    PREFIX.csv and PREFIX.png beside the JSON; `msa-stiffness map` passes its temporary files)."""
    matplotlib.use("Agg")  # the program's drawing: files, no display (never at import)
    if len(argv) not in (2, 4):
        print("usage: python3 -m msa_stiffness.plot PREFIX.json [CSV OUT]", file=sys.stderr)
        return 2
    meta_path = argv[1]
    prefix = meta_path[:-5] if meta_path.endswith(".json") else meta_path
    csv_path, out = (argv[2], argv[3]) if len(argv) == 4 else (prefix + ".csv", prefix + ".png")
    with open(meta_path, encoding="utf-8") as f:
        meta = json.load(f)
    axes, values, status, units = read_map(meta, csv_path, MAX_DRAWN_PER_AXIS)
    title = map_title(meta)
    kept = [len(axis[1]) for axis in axes]
    counts = [g.get("count", len(g.get("values", ()))) for g in meta["grid"]]
    if kept != counts:
        title += "\n(drawn from " + " x ".join(map(str, kept)) + " of the " + \
            " x ".join(map(str, counts)) + " cells: every k-th value of each axis)"
    load_limits = meta.get("load_limits")
    if load_limits and meta.get("wrench") is not None:
        load_limits = dict(load_limits, load=wrench_load(meta["wrench"]))
    plot_map(axes, values, status, title, out, units=units, preset=meta.get("preset"),
             options=meta.get("plot"), cut=meta.get("cut"), mode=meta.get("mode"),
             load_limits=load_limits, fixed=fixed_coordinates(meta))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
