"""Pictures of the design studies (run by `msa-stiffness sweep`, `optimize` and `compare`):

    python3 -m msa_stiffness.study_plot sweep DESIGNS_CSV SWEEP_JSON OUT
    python3 -m msa_stiffness.study_plot convergence REPORT_JSON OUT
    python3 -m msa_stiffness.study_plot pareto REPORT_JSON EVALUATIONS_CSV PARETO_CSV OUT
    python3 -m msa_stiffness.study_plot compare COMPARE_JSON OUT

Each writes a PNG to OUT, whatever its name (the program passes a temporary name without
extension), and exits 0; on failure it prints one line to stderr and exits non-zero (2 for a
wrong command line).

- sweep: the first objective over the first variable (a curve or scatter per combination of the
  choices) or over the first two (a heat map for a grid of two variables, infeasible cells hatched
  like the maps' masked cells; else a scatter coloured by the objective); infeasible designs grey
  and hollow. With two objectives or more, a second panel: objective 1 against objective 2, the
  non-dominated feasible designs highlighted. Without objectives the designs are coloured by
  feasibility.
- convergence: the optimizer's history (best feasible objective, or the size of the Pareto front,
  against the evaluations) as a step plot, with the base design's value for one objective.
- pareto: the first two objectives of every evaluation, the Pareto front as a line, the chosen
  compromise starred and the base design marked; a zoom on the front when it is small beside the
  cloud of evaluations.
- compare: one panel per index, a bar per design x mode x actuation from the index's min to its
  max over the usable poses (reachable and not singular), with the mean and the quantile marked.

Units follow msa_stiffness.plot (files in SI; pictures in mm, deg, N/mm, N m/rad, kg); a
stiffness or compliance spanning more than 30 x is drawn on a logarithmic axis.

The functions *_figure return an open matplotlib Figure (for inspection); main saves and closes.
"""
import collections
import csv
import json
import math
import sys

import matplotlib
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import colors as mcolors  # noqa: E402
from matplotlib import ticker  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from . import _checks, plot  # noqa: E402

LOG_SPAN = 30.0  # a positive stiffness or compliance spanning more than this is drawn in log
# A stiffness (compliance) more than CLIP_RATIO times below (above) the best value drawn sets no
# scale: near-singular designs (1e-9 N m/rad beside 10 N m/rad) would squash the usable ones
# into a corner of a log axis. They are left off the scale and counted in the legend.
CLIP_RATIO = 1e4
DPI = 110
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "<", ">", "h")
COLOURS = plt.get_cmap("tab10").colors
GREY = "0.55"
FRONT_COLOUR = "tab:red"
STAR_COLOUR = "gold"

# Cells of a sweep's heat map without a colour: hatched greys as the maps' masked cells.
CELLS = {
    "infeasible": dict(face="0.82", hatch="//"),
    "undefined": dict(face="0.55", hatch="xx"),
    "missing": dict(face="white", hatch=".."),
}

# Measures of a study that are not pose indices (msa::study design properties and clearance).
PROPERTIES = {
    "mass": "mass of the links",
    "proximal-mass": "mass of the proximal links",
    "distal-mass": "mass of the distal links",
    "reachable": "reachable fraction of the workspace",
    "clearance": "clearance between the links of different legs",
}

# A design variable's SI unit (sweep.json "variables") -> (unit shown, factor).
VARIABLE_UNITS = {
    "m": ("mm", 1e3),
    "m^2": ("mm\u00b2", 1e6),
    "m^4": ("mm\u2074", 1e12),
    "Pa": ("GPa", 1e-9),
    "deg": ("deg", 1.0),
    "-": ("", 1.0),
    "": ("", 1.0),
}


# ---------------------------------------------------------------------------------------------
# Reading the files


def read_json(path):
    # open(5) would read file descriptor 5: a file name is checked first
    with open(_checks.path("path", path), encoding="utf-8") as f:
        return json.load(f)


class Table:
    """A CSV written by the program: a header, then rows; empty cells are undefined values.

    With `keep` (a function of the row's number and its cells), only the rows it accepts are
    kept, so that what a picture reads stays bounded (a sweep may have 1e6 designs:
    docs/reliability.md); `total` is the file's row count either way."""

    def __init__(self, path, keep=None):
        self.path = _checks.path("path", path)
        with open(self.path, encoding="utf-8", newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise ValueError(f"{self.path}: empty file, expected a header line")
            self.header = header
            self.columns = {name: k for k, name in enumerate(header)}
            self.rows, self.total = [], 0
            for row in reader:
                if row:
                    if keep is None or keep(self.total, row):
                        self.rows.append(row)
                    self.total += 1
        self.thinned = len(self.rows) < self.total

    def __len__(self):
        return len(self.rows)

    def has(self, name):
        return name in self.columns

    def require(self, name, what):
        if name not in self.columns:
            raise ValueError(f"{self.path}: no column '{name}' ({what})")

    def text(self, name):
        """The column's cells as strings ('' where absent)."""
        k = self.columns.get(name)
        if k is None:
            return np.full(len(self.rows), "", dtype=object)
        return np.array([row[k].strip() if k < len(row) else "" for row in self.rows],
                        dtype=object)

    def numbers(self, name):
        """The column as floats, NaN where empty or not a number (and all NaN when absent)."""
        def value(cell):
            try:
                return float(cell) if cell else math.nan
            except ValueError:
                return math.nan
        return np.array([value(cell) for cell in self.text(name)], dtype=float)


class Designs:
    """The designs of a sweep or an optimization (designs.csv, evaluations.csv, pareto.csv)."""

    def __init__(self, table, choices=()):
        self.table = table
        self.count = len(table)
        self.invalid = np.array([bool(e) for e in table.text("error")], dtype=bool)
        self.feasible = (table.numbers("feasible") == 1) & ~self.invalid
        self.violated = table.text("violated")
        self.choice_keys = [c["key"] for c in choices]
        for key in self.choice_keys:
            table.require(key, "a choice of the study")
        columns = [table.text(key) for key in self.choice_keys]
        self.combos = [tuple(str(c[k]) for c in columns) for k in range(self.count)]
        self.combo_list = sorted(set(self.combos), key=self._combo_order(choices))

    @staticmethod
    def _combo_order(choices):
        order = [{str(v): n for n, v in enumerate(c.get("values") or [])} for c in choices]
        return lambda combo: tuple(o.get(v, len(o)) for o, v in zip(order, combo))

    def combo_label(self, combo):
        return ", ".join(f"{k} = {v}" for k, v in zip(self.choice_keys, combo))

    def combo_index(self):
        lookup = {combo: n for n, combo in enumerate(self.combo_list)}
        return np.array([lookup[c] for c in self.combos], dtype=int)

    def values(self, name):
        self.table.require(name, "a measure of the study")
        return self.table.numbers(name)

    def variable(self, key):
        self.table.require(key, "a variable of the study")
        return self.table.numbers(key)

    def infeasible_label(self, mask=None):
        """'infeasible (N), violated: reachable 12, mass 3' for the infeasible designs among
        `mask` (all by default)."""
        mask = np.ones(self.count, dtype=bool) if mask is None else mask
        bad = mask & ~self.feasible
        count = int(bad.sum())
        # `violated` lists every unmet constraint, separated by ';': each counts on its own.
        reasons = collections.Counter(
            name for k in np.flatnonzero(bad)
            for name in (["invalid"] if self.invalid[k] else
                         [n for n in str(self.violated[k] or "").split(";") if n] or ["?"]))
        shown = ", ".join(f"{name} {n}" for name, n in reasons.most_common(3))
        if len(reasons) > 3:
            shown += ", ..."
        return f"infeasible ({count})" + (f", violated: {shown}" if shown else "")


# ---------------------------------------------------------------------------------------------
# Quantities, units and axes


def measure_text(name):
    """'effective rotational stiffness, min over the workspace' for
    'effective-rot-stiffness:min'."""
    base, _, over = name.partition(":")
    if base in plot.INDICES:
        what = plot.INDICES[base][0].split(" (")[0]
    else:
        what = PROPERTIES.get(base, base)
    if over in ("min", "max", "mean"):
        what += f", {over} over the workspace"
    elif over.startswith("q"):
        what += f", {over[1:]} % quantile over the workspace"
    elif over:
        what += f" ({over})"
    return what


def is_logable(name):
    """A stiffness, deflection or compliance (a pose index with a physical unit): drawn in log
    when it spans more than LOG_SPAN."""
    base = name.partition(":")[0]
    return base in plot.INDICES and plot.INDICES[base][2] not in ("-", "")


def spans(values, factor=LOG_SPAN):
    """True when the finite values are all positive and max / min exceeds `factor`."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    return values.size > 1 and values.min() > 0 and values.max() / values.min() > factor


class Quantity:
    """A plotted quantity: its label, the unit shown and the factor from the files' SI unit."""

    def __init__(self, text, unit, factor, name="", sense=None):
        self.text, self.unit, self.factor, self.name, self.sense = text, unit, factor, name, sense

    @classmethod
    def measure(cls, spec, values=()):
        """An objective or constraint (sweep.json objectives_spec: name, unit, sense)."""
        name = spec["name"]
        si_unit = spec.get("unit")
        if si_unit is None:
            base = name.partition(":")[0]
            si_unit = plot.INDICES.get(base, ("", "", "kg" if "mass" in base else "-"))[2]
        unit, factor = plot.display_unit(si_unit, np.asarray(values, dtype=float))
        return cls(measure_text(name), unit, factor, name, spec.get("sense"))

    @classmethod
    def variable(cls, spec):
        unit, factor = VARIABLE_UNITS.get(spec.get("unit", ""), (spec.get("unit", ""), 1.0))
        return cls(spec["key"], unit, factor, spec["key"])

    def __call__(self, values):
        return np.asarray(values, dtype=float) * self.factor

    def label(self, width=46, sense=False):
        text = plot.with_unit(self.text, self.unit)
        if sense and self.sense:
            text += f", {self.sense}d"
        return plot.wrapped(text, width)

    def format(self, value):
        return f"{plot.number(value * self.factor)} {self.unit}".strip()


def log_tick(value, _=None):
    """A logarithmic axis' tick: a plain number from 0.001 to 1e5, else a power of ten."""
    if value <= 0:
        return ""
    if 1e-3 <= value < 1e5:
        return f"{value:g}"
    exponent = math.floor(math.log10(value) + 1e-9)
    mantissa = value / 10 ** exponent
    if abs(mantissa - 1) < 1e-6:
        return f"$10^{{{exponent}}}$"
    return f"${mantissa:.0f}\\times10^{{{exponent}}}$"


def style_log(axis, low, high):
    """Ticks of a logarithmic axis from `low` to `high`: 1-2-5 over up to 3 decades, decades
    only beyond (thinned so that about 8 labels stay)."""
    decades = math.log10(high / low) if low > 0 and high > low else 1.0
    subs = (1.0, 2.0, 5.0) if decades <= 3 else (1.0,)
    axis.set_major_locator(ticker.LogLocator(subs=subs, numticks=9 if decades > 3 else 30))
    axis.set_major_formatter(ticker.FuncFormatter(log_tick))
    axis.set_minor_locator(ticker.LogLocator(subs=np.arange(2, 10) * 0.1 * 10, numticks=30)
                           if decades <= 8 else ticker.NullLocator())
    axis.set_minor_formatter(ticker.NullFormatter())


def usable(values, larger_is_better, ratio=CLIP_RATIO):
    """The mask of the values within `ratio` of the best finite positive one: at least
    best / ratio when larger is better (a stiffness), at most best x ratio when smaller is (a
    compliance); every finite value when `larger_is_better` is None or nothing is positive."""
    values = np.asarray(values, dtype=float)
    finite = np.isfinite(values)
    positive = values[finite & (values > 0)]
    if larger_is_better is None or not positive.size:
        return finite
    if larger_is_better:
        return finite & (values >= positive.max() / ratio)
    return finite & (values > 0) & (values <= positive.min() * ratio)


def off_scale_label(count, what, total=None):
    """The legend's line for what usable() left out."""
    of = f" of {total}" if total is not None else ""
    return (f"{count}{of} {what} more than {CLIP_RATIO:g} x worse than the best: off the "
            "scale (near-singular)")


def limits(values, log=False, margin=0.06):
    """(low, high) for the finite values (positive ones on a log axis), widened by `margin` of
    their range (in ratio on a log axis); a constant widened by +-5 %."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values) & ((values > 0) if log else True)]
    return plot.value_range(values, log, margin=margin)


def set_axis(panel, which, quantity, values, log=None, margin=0.06, width=46, sense=False,
             ticks=7):
    """Labels, limits and ticks of one axis of a panel for the plotted (display) values; log
    None: by the quantity (a stiffness spanning more than LOG_SPAN). Returns whether log."""
    values = np.asarray(values, dtype=float)
    if log is None:
        log = is_logable(quantity.name) and spans(values)
    low, high = limits(values, log, margin)
    axis = panel.xaxis if which == "x" else panel.yaxis
    if which == "x":
        panel.set_xscale("log" if log else "linear")
        panel.set_xlim(low, high)
        panel.set_xlabel(quantity.label(width, sense) + (" (log scale)" if log else ""))
    else:
        panel.set_yscale("log" if log else "linear")
        panel.set_ylim(low, high)
        panel.set_ylabel(quantity.label(width, sense) + (" (log scale)" if log else ""))
    if log:
        style_log(axis, low, high)
    else:
        axis.set_major_formatter(plot.plain_formatter())
        axis.set_major_locator(ticker.MaxNLocator(ticks))
    return log


def message(panel, text):
    """A boxed message in the middle of a panel (nothing to draw, nothing feasible)."""
    panel.text(0.5, 0.5, text, transform=panel.transAxes, ha="center", va="center", fontsize=10,
               zorder=10, bbox=dict(facecolor="white", edgecolor="0.3", boxstyle="round"))


def note(panel, text, where="lower right"):
    """A small grey note in a corner of a panel."""
    x, ha = (0.98, "right") if "right" in where else (0.02, "left")
    y, va = (0.02, "bottom") if "lower" in where else (0.98, "top")
    panel.text(x, y, text, transform=panel.transAxes, ha=ha, va=va, fontsize=7.5, color="0.3",
               zorder=10, bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1.5))


def legend_below(panel, handles, columns=None):
    """The panel's legend under its x axis label."""
    if not handles:
        return None
    columns = columns or (1 if len(handles) > 4 or any(len(h.get_label()) > 40 for h in handles)
                          else 2)
    return panel.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.16),
                        ncol=columns, fontsize=8, frameon=False, borderaxespad=0.0)


def save_png(figure, path, dpi=DPI):
    """The figure as PNG at exactly `path` (a temporary name may have no extension)."""
    figure.savefig(path, format="png", dpi=dpi)
    plt.close(figure)


def non_dominated(points, senses):
    """A boolean mask of the rows of `points` (n x k, finite) that no other row dominates, each
    column maximized or minimized as `senses` says."""
    points = np.asarray(points, dtype=float)
    if points.size == 0:
        return np.zeros(len(points), dtype=bool)
    signs = np.array([-1.0 if s == "maximize" else 1.0 for s in senses])
    costs = points * signs
    keep = np.ones(len(costs), dtype=bool)
    for k, cost in enumerate(costs):
        dominated = np.all(costs <= cost, axis=1) & np.any(costs < cost, axis=1)
        keep[k] = not dominated.any()
    return keep


def best_index(values, feasible, sense):
    """The index of the best feasible finite value (None when there is none)."""
    usable = feasible & np.isfinite(values)
    if not usable.any():
        return None
    candidates = np.flatnonzero(usable)
    pick = np.argmin if sense == "minimize" else np.argmax
    return int(candidates[pick(values[candidates])])


def title_width(figure, fontsize=10):
    """How many characters of a title at `fontsize` fit across the figure (a character is about
    0.56 of the font size wide), so that no title runs off a narrow figure."""
    return max(40, int(figure.get_figwidth() * 72 / (0.56 * fontsize)))


def off_grid(workspace):
    """' at phi = 15 deg': a grid workspace's coordinates off the grid, as written ('' for the
    others)."""
    coordinates = workspace.get("coordinates") or []
    at = workspace.get("at")
    spec = workspace.get("spec") or ""
    if workspace.get("kind") != "grid" or not at or len(coordinates) != len(at):
        return ""
    on_grid = {part.split(":")[0] for part in spec.split(",")}
    rest = [f"{c['name']} = {plot.number(value)}{' ' + c['unit'] if c.get('unit') else ''}"
            for c, value in zip(coordinates, at) if c["name"] not in on_grid]
    return " at " + ", ".join(rest) if rest else ""


def study_where(meta, mode=True):
    """'workspace y:-40:40:9,x:-20:20:5 (45 poses), indices at the centre O, working mode +++'
    (mode False: a report's "mode" is its optimum's, not the study's)."""
    parts = []
    workspace = meta.get("workspace") or {}
    if isinstance(workspace, dict) and (workspace.get("spec") or workspace.get("kind")):
        spec = workspace.get("spec") or workspace.get("kind")
        poses = workspace.get("poses")
        parts.append(f"workspace {spec}" + (f" ({poses} poses)" if poses else "")
                     + off_grid(workspace))
    point = meta.get("point")
    if point:
        parts.append("indices at the tool point" if point == "tool"
                     else "indices at " + meta.get("output_point", "the centre O"))
    if mode and meta.get("mode"):
        mode = meta["mode"]
        parts.append("best working mode of each design" if mode == "any"
                     else f"working mode {mode}")
    return ", ".join(parts)


# ---------------------------------------------------------------------------------------------
# sweep


# The most designs a sweep's picture reads (and draws): a larger sweep is thinned.
MAX_DRAWN_DESIGNS = 100_000


def _thinning(meta, designs_csv):
    """The rows a sweep's picture keeps when the sweep has more than MAX_DRAWN_DESIGNS designs
    (None: all). A grid keeps every k-th value of each variable (its heat maps stay whole grids),
    another sweep every k-th design and the best feasible design of the first objective (a first
    pass finds it), so that the picture's star is sweep.json's best (a grid's star is the best
    of the values drawn, one grid step at most from it)."""
    total = int(meta.get("designs", 0))
    if total <= MAX_DRAWN_DESIGNS:
        return None
    variables = meta.get("variables") or []
    points = int(meta.get("points", 0)) if meta.get("method") == "grid" else 0
    if points > 1 and variables:
        per = points ** len(variables)
        combinations = max(1, total // per)
        stride = 1
        while combinations * (-(-points // stride)) ** len(variables) > MAX_DRAWN_DESIGNS:
            stride += 1

        def on_thinned_grid(k, row):
            k %= per
            for _ in variables:
                k, digit = divmod(k, points)
                if digit % stride:
                    return False
            return True
        return on_thinned_grid  # whole grids: a design off them would break the heat maps
    stride = -(-total // MAX_DRAWN_DESIGNS)
    best = _best_row(meta, designs_csv)
    return lambda k, row: k == best or k % stride == 0


def _best_row(meta, designs_csv):
    """The number of the best feasible row of the first objective (None without one)."""
    objectives = meta.get("objectives_spec") or []
    if not objectives:
        return None
    maximize = objectives[0].get("sense") != "minimize"
    best, best_value = None, None
    with open(_checks.path("designs_csv", designs_csv), encoding="utf-8", newline="") as f:
        reader = csv.reader(f)
        header = next(reader, [])
        columns = {name: k for k, name in enumerate(header)}
        value_at, feasible_at = columns.get(objectives[0]["name"]), columns.get("feasible")
        if value_at is None or feasible_at is None:
            return None
        for k, row in enumerate(r for r in reader if r):
            try:
                value = float(row[value_at])
            except (ValueError, IndexError):
                continue
            if row[feasible_at] == "1" and math.isfinite(value) and (
                    best_value is None or (value > best_value if maximize else value < best_value)):
                best, best_value = k, value
    return best


def sweep_figure(designs_csv, sweep_json):
    """The sweep's picture (see the module's description); returns the Figure."""
    meta = read_json(sweep_json) if not isinstance(sweep_json, dict) else sweep_json
    table = Table(designs_csv, keep=_thinning(meta, designs_csv))
    designs = Designs(table, meta.get("choices") or [])
    variables = meta.get("variables") or []
    objectives = meta.get("objectives_spec") or []
    for spec in objectives:
        designs.table.require(spec["name"], "an objective of the study")
    several = len(objectives) >= 2
    grid_map = (meta.get("method") == "grid" and len(variables) == 2 and designs.count > 0
                and len(designs.combo_list) <= 4)
    maps = len(designs.combo_list) if grid_map else 1
    count = maps + (1 if several else 0)
    width = (5.4 if grid_map else 6.4) * count + (1.2 if grid_map else 0.6)
    figure, panels = plt.subplots(1, count, figsize=(max(7.0, width), 6.2), squeeze=False,
                                  layout="constrained")
    figure.get_layout_engine().set(w_pad=0.06, wspace=0.06)
    panels = list(panels[0])
    objective = None
    if objectives:
        values = designs.values(objectives[0]["name"])
        objective = (Quantity.measure(objectives[0], values), values, objectives[0].get("sense"))
    if designs.count == 0:
        for panel in panels:
            message(panel, "no design was evaluated")
            panel.set_xticks([])
            panel.set_yticks([])
    elif not variables:
        _by_choice(panels[0], designs, objective)
    elif len(variables) == 1:
        _over_one(panels[0], designs, Quantity.variable(variables[0]), objective,
                  meta.get("method") == "grid")
    elif grid_map:
        _heat_maps(figure, panels[:maps], designs, [Quantity.variable(v) for v in variables],
                   objective)
    else:
        _scatter(figure, panels[0], designs, [Quantity.variable(v) for v in variables[:2]],
                 [(v.get("lower"), v.get("upper")) for v in variables[:2]], objective)
    if several and designs.count > 0:
        _objective_plane(panels[-1], designs, objectives)
    feasible = int(designs.feasible.sum())
    if table.thinned:  # the counts of the whole sweep, from its JSON
        feasible = int(meta.get("feasible", feasible))
    title = [f"sweep '{meta.get('study', '')}' of {meta.get('design', 'the design')}: "
             f"{table.total} designs ({_method(meta)}), {feasible} feasible"
             + (f"; {len(table)} drawn" if table.thinned else "")]
    where = study_where(meta)
    if where:
        title.append(where)
    if designs.count and feasible == 0:
        reasons = designs.infeasible_label().partition(", ")[2]
        title.append("no design is feasible" + (f" ({reasons})" if reasons else ""))
    title_chars = title_width(figure)
    figure.suptitle("\n".join(plot.wrapped(line, title_chars) for line in title), fontsize=10)
    return figure


def _method(meta):
    method = meta.get("method", "")
    if method == "lhs":
        return f"Latin hypercube, seed {meta.get('seed')}"
    if method == "grid":
        return f"grid of {meta.get('points')} values per variable" if meta.get("points") \
            else "grid"
    return method or "sweep"


def _marker(designs, combo_index):
    return MARKERS[combo_index % len(MARKERS)] if len(designs.combo_list) > 1 else "o"


def _combo_handles(designs):
    """Legend entries for the marker of each choice combination (when there are several)."""
    if len(designs.combo_list) < 2:
        return []
    return [Line2D([], [], ls="none", marker=_marker(designs, n), color="0.25", mfc="none",
                   label=designs.combo_label(combo)) for n, combo in enumerate(designs.combo_list)]


def _over_one(panel, designs, variable, objective, grid):
    """The first objective over the only variable, a curve (grid) or scatter per combination."""
    x = variable(designs.variable(variable.name))
    combos = designs.combo_index()
    handles = []
    if objective is None:
        # Feasibility over the variable, one row per combination of the choices.
        for n, combo in enumerate(designs.combo_list):
            rows = combos == n
            good, bad = rows & designs.feasible, rows & ~designs.feasible
            panel.scatter(x[good], np.full(good.sum(), n), color="tab:green", s=28, zorder=3)
            panel.scatter(x[bad], np.full(bad.sum(), n), facecolors="none", edgecolors=GREY,
                          s=28, zorder=2)
        panel.set_yticks(range(len(designs.combo_list)))
        panel.set_yticklabels([designs.combo_label(c) or "all designs"
                               for c in designs.combo_list])
        panel.set_ylim(-0.7, len(designs.combo_list) - 0.3)
        set_axis(panel, "x", variable, x, log=False, margin=0.04)
        handles = [Line2D([], [], ls="none", marker="o", color="tab:green",
                          label=f"feasible ({int(designs.feasible.sum())})"),
                   Line2D([], [], ls="none", marker="o", mfc="none", color=GREY,
                          label=designs.infeasible_label())]
        panel.set_title("feasibility over the variable (no objective)", fontsize=10)
        legend_below(panel, handles)
        return
    quantity, si_values, sense = objective
    y = quantity(si_values)
    defined = np.isfinite(y)
    for n, combo in enumerate(designs.combo_list):
        rows = combos == n
        colour = COLOURS[n % len(COLOURS)] if len(designs.combo_list) > 1 else "tab:blue"
        order = np.argsort(x[rows & defined], kind="stable")
        if grid and (rows & defined).sum() > 1:
            panel.plot(x[rows & defined][order], y[rows & defined][order], color=colour, lw=1.2,
                       alpha=0.7, zorder=2)
        good = rows & defined & designs.feasible
        panel.scatter(x[good], y[good], color=colour, s=26, zorder=3,
                      marker=_marker(designs, n))
        handles.append(Line2D([], [], color=colour, marker=_marker(designs, n), lw=1.2 if grid
                              else 0, label=(designs.combo_label(combo) or "feasible") +
                              f" ({int(good.sum())} feasible)"))
    bad = defined & ~designs.feasible
    panel.scatter(x[bad], y[bad], facecolors="none", edgecolors=GREY, s=26, zorder=2.5)
    handles.append(Line2D([], [], ls="none", marker="o", mfc="none", color=GREY,
                          label=designs.infeasible_label(defined)))
    best = best_index(si_values, designs.feasible, sense)
    if best is not None:
        panel.plot(x[best], y[best], marker="*", ms=16, color=STAR_COLOUR, mec="black", ls="none",
                   zorder=5)
        handles.append(Line2D([], [], ls="none", marker="*", ms=12, color=STAR_COLOUR,
                              mec="black",
                              label=f"best feasible: {quantity.format(si_values[best])} at "
                                    f"{plot.number(x[best])} {variable.unit}".rstrip()))
    set_axis(panel, "x", variable, x, log=False, margin=0.04)
    if defined.any():
        set_axis(panel, "y", quantity, y[defined])
    else:
        message(panel, f"no design has a value of\n{quantity.text}")
        panel.set_ylabel(quantity.label())
    _undefined_note(panel, designs, defined)
    panel.grid(alpha=0.3)
    panel.set_title(_objective_title(quantity, sense), fontsize=10)
    legend_below(panel, handles)


def _by_choice(panel, designs, objective):
    """No variable, only choices: one column per combination."""
    combos = designs.combo_index()
    labels = [designs.combo_label(c) or "the design" for c in designs.combo_list]
    if objective is None:
        values = designs.feasible.astype(float)
        panel.set_ylim(-0.5, 1.5)
        panel.set_yticks([0, 1])
        panel.set_yticklabels(["infeasible", "feasible"])
        quantity = None
    else:
        quantity, si_values, sense = objective
        values = quantity(si_values)
    good, bad = designs.feasible & np.isfinite(values), ~designs.feasible & np.isfinite(values)
    panel.scatter(combos[good], values[good], color="tab:blue", s=40, zorder=3)
    panel.scatter(combos[bad], values[bad], facecolors="none", edgecolors=GREY, s=40, zorder=2)
    panel.set_xticks(range(len(labels)))
    panel.set_xticklabels([plot.wrapped(label, 18) for label in labels], fontsize=8)
    panel.set_xlim(-0.6, len(labels) - 0.4)
    if quantity is not None and np.isfinite(values).any():
        set_axis(panel, "y", quantity, values[np.isfinite(values)])
        panel.set_title(_objective_title(quantity, objective[2]), fontsize=10)
    handles = [Line2D([], [], ls="none", marker="o", color="tab:blue",
                      label=f"feasible ({int(good.sum())})"),
               Line2D([], [], ls="none", marker="o", mfc="none", color=GREY,
                      label=designs.infeasible_label(np.isfinite(values)))]
    panel.grid(alpha=0.3, axis="y")
    legend_below(panel, handles)


def _objective_title(quantity, sense):
    verb = {"maximize": "maximized", "minimize": "minimized"}.get(sense, "")
    return plot.wrapped(f"objective: {quantity.text}" + (f" ({verb})" if verb else ""), 60)


def _undefined_note(panel, designs, defined):
    undefined = int((~defined).sum())
    if undefined:
        note(panel, f"{undefined} of {designs.count} designs without a value\n"
                    "(invalid, or no pose reachable) not drawn", "upper right")


def _grid_values(values):
    """The sorted distinct values of a grid axis (tolerant to the last digit) and each design's
    position on it."""
    rounded = np.array([float(f"{v:.9g}") if np.isfinite(v) else np.nan for v in values])
    axis = np.unique(rounded[np.isfinite(rounded)])
    position = np.searchsorted(axis, rounded)
    return axis, np.where(np.isfinite(rounded), position, -1)


def _heat_maps(figure, panels, designs, variables, objective):
    """A grid sweep of two variables: one heat map per combination of the choices, the first
    variable across and the second up; infeasible and undefined cells hatched."""
    (vx, vy) = variables[:2]
    x_si, y_si = designs.variable(vx.name), designs.variable(vy.name)
    gx, ix = _grid_values(vx(x_si))
    gy, iy = _grid_values(vy(y_si))
    combos = designs.combo_index()
    if objective is not None:
        quantity, si_values, sense = objective
        shown = quantity(si_values)
        usable = designs.feasible & np.isfinite(shown)
        log = is_logable(quantity.name) and spans(shown[usable])
        low, high = limits(shown[usable], log, margin=0.0)
        norm = plot.make_norm(low, high, log)
        cmap = plt.get_cmap("viridis")
    else:
        shown = designs.feasible.astype(float)
        usable = designs.feasible.copy()
        norm = mcolors.Normalize(0, 1)
        cmap = mcolors.ListedColormap(["tab:green"])
        log = False
    image = None
    best = best_index(si_values, designs.feasible, sense) if objective is not None else None
    x_edges, y_edges = plot.cell_edges(gx), plot.cell_edges(gy)
    kinds_seen = collections.Counter()
    for n, panel in enumerate(panels):
        data = np.full((len(gy), len(gx)), np.nan)
        status = np.full((len(gy), len(gx)), "missing", dtype=object)
        for k in np.flatnonzero((combos == n) & (ix >= 0) & (iy >= 0)):
            cell = (iy[k], ix[k])
            if usable[k]:
                data[cell], status[cell] = shown[k], "ok"
            elif designs.feasible[k] or not np.isfinite(shown[k]) and objective is not None:
                status[cell] = "undefined"
            else:
                status[cell] = "infeasible"
        kinds_seen.update(status.ravel().tolist())
        if np.isfinite(data).any():
            image = panel.pcolormesh(x_edges, y_edges, np.ma.masked_invalid(data), cmap=cmap,
                                     norm=norm, shading="flat", zorder=1)
        _hatch(panel, status, x_edges, y_edges)
        if best is not None and combos[best] == n:
            panel.plot(vx(x_si[best]), vy(y_si[best]), marker="*", ms=17, color=STAR_COLOUR,
                       mec="black", ls="none", zorder=5)
        panel.set_xlim(x_edges[0], x_edges[-1])
        panel.set_ylim(y_edges[0], y_edges[-1])
        panel.set_xlabel(vx.label())
        panel.set_ylabel(vy.label())
        panel.xaxis.set_major_formatter(plot.plain_formatter())
        panel.yaxis.set_major_formatter(plot.plain_formatter())
        if not (status == "ok").any():
            message(panel, "no feasible design" + (" here" if len(panels) > 1 else ""))
        label = designs.combo_label(designs.combo_list[n])
        if label:
            panel.set_title(label, fontsize=10)
    if image is not None and objective is not None:
        bar = figure.colorbar(image, ax=panels, fraction=0.05, pad=0.03)
        if log:
            style_log(bar.ax.yaxis, norm.vmin, norm.vmax)
        else:
            bar.ax.yaxis.set_major_formatter(plot.plain_formatter())
        bar.set_label(quantity.label(40) + (" (log scale)" if log else ""))
    if objective is not None and len(panels) == 1:
        panels[0].set_title(_objective_title(quantity, sense), fontsize=10)
    handles = []
    if objective is None and kinds_seen["ok"]:
        handles.append(Patch(facecolor="tab:green", label=f"feasible ({kinds_seen['ok']})"))
    if kinds_seen["infeasible"]:
        mask = ~designs.feasible & (np.isfinite(shown) if objective is not None else True)
        handles.append(_cell_patch("infeasible", designs.infeasible_label(mask)))
    if kinds_seen["undefined"]:
        handles.append(_cell_patch("undefined", f"no value ({kinds_seen['undefined']}): invalid "
                                                "design or no pose reachable"))
    if kinds_seen["missing"]:
        handles.append(_cell_patch("missing", f"not evaluated ({kinds_seen['missing']})"))
    if best is not None:
        handles.append(Line2D([], [], ls="none", marker="*", ms=12, color=STAR_COLOUR, mec="black",
                              label=f"best feasible: {quantity.format(si_values[best])} at "
                                    f"{plot.number(vx(x_si[best]))} {vx.unit}, "
                                    f"{plot.number(vy(y_si[best]))} {vy.unit}"))
    legend_below(panels[0], handles, columns=1 if len(panels) == 1 else 2)


def _cell_patch(kind, label):
    style = CELLS[kind]
    return Patch(facecolor=style["face"], edgecolor=plot.HATCH_COLOUR, hatch=style["hatch"], lw=0,
                 label=label)


def _hatch(panel, status, x_edges, y_edges):
    """Hatched grey rectangles over the cells without a colour, one per run along a row."""
    for kind, style in CELLS.items():
        boxes = []
        for r, row in enumerate(status):
            flags = np.concatenate([[False], row == kind, [False]]).astype(int)
            changes = np.flatnonzero(np.diff(flags))
            for a, b in zip(changes[::2], changes[1::2]):
                x0, x1, y0, y1 = x_edges[a], x_edges[b], y_edges[r], y_edges[r + 1]
                boxes.append([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])
        if boxes:
            panel.add_collection(PolyCollection(boxes, facecolors=style["face"],
                                                edgecolors=plot.HATCH_COLOUR,
                                                hatch=style["hatch"], linewidths=0, zorder=0.5))


def _scatter(figure, panel, designs, variables, bounds, objective):
    """The first two variables, the feasible designs coloured by the first objective (or green
    without objectives), the infeasible ones grey and hollow; a marker per choice combination."""
    vx, vy = variables
    x, y = vx(designs.variable(vx.name)), vy(designs.variable(vy.name))
    combos = designs.combo_index()
    handles = []
    image = None
    if objective is not None:
        quantity, si_values, sense = objective
        shown = quantity(si_values)
        usable = designs.feasible & np.isfinite(shown)
        log = is_logable(quantity.name) and spans(shown[usable])
        norm = plot.make_norm(*limits(shown[usable], log, margin=0.0), log) if usable.any() \
            else None
    else:
        usable = designs.feasible
    small = 14 if designs.count > 500 else 26
    for n in range(len(designs.combo_list)):
        rows = combos == n
        marker = _marker(designs, n)
        bad = rows & ~usable
        panel.scatter(x[bad], y[bad], facecolors="none", edgecolors=GREY, s=small, marker=marker,
                      linewidths=0.7, zorder=2)
        good = rows & usable
        if not good.any():
            continue
        if objective is not None:
            image = panel.scatter(x[good], y[good], c=shown[good], cmap="viridis", norm=norm,
                                  s=small + 8, marker=marker, edgecolors="0.2", linewidths=0.3,
                                  zorder=3)
        else:
            panel.scatter(x[good], y[good], color="tab:green", s=small + 8, marker=marker,
                          zorder=3)
    feasible = int(usable.sum())
    if objective is None:
        handles.append(Line2D([], [], ls="none", marker="o", color="tab:green",
                              label=f"feasible ({feasible})"))
    elif feasible:
        handles.append(Line2D([], [], ls="none", marker="o", color=plt.get_cmap("viridis")(0.7),
                              mec="0.2", mew=0.3, label=f"feasible ({feasible}), coloured by "
                                                         "the objective"))
    handles.append(Line2D([], [], ls="none", marker="o", mfc="none", color=GREY,
                          label=designs.infeasible_label(~usable)))
    if objective is not None:
        best = best_index(si_values, designs.feasible, sense)
        if best is not None:
            panel.plot(x[best], y[best], marker="*", ms=17, color=STAR_COLOUR, mec="black",
                       ls="none", zorder=5)
            handles.append(Line2D([], [], ls="none", marker="*", ms=12, color=STAR_COLOUR,
                                  mec="black", label=f"best feasible: "
                                                     f"{quantity.format(si_values[best])}"))
        if image is not None:
            bar = figure.colorbar(image, ax=panel, fraction=0.06, pad=0.03)
            if log:
                style_log(bar.ax.yaxis, norm.vmin, norm.vmax)
            else:
                bar.ax.yaxis.set_major_formatter(plot.plain_formatter())
            bar.set_label(quantity.label(40) + (" (log scale)" if log else ""))
            panel.set_title(_objective_title(quantity, sense), fontsize=10)
        else:
            panel.set_title(_objective_title(quantity, sense) + "\n(no feasible design to colour)",
                            fontsize=10)
    handles += _combo_handles(designs)
    for quantity_axis, values, (lower, upper), which in ((vx, x, bounds[0], "x"),
                                                         (vy, y, bounds[1], "y")):
        given = [quantity_axis(b) for b in (lower, upper) if b is not None]
        set_axis(panel, which, quantity_axis, np.concatenate([values, given]), log=False,
                 margin=0.03)
    panel.grid(alpha=0.3)
    legend_below(panel, handles, columns=1)


def _objective_plane(panel, designs, objectives):
    """Objective 1 against objective 2 for every design with both, the non-dominated feasible
    ones highlighted and joined."""
    first, second = (designs.values(spec["name"]) for spec in objectives[:2])
    qx, qy = (Quantity.measure(spec, v) for spec, v in zip(objectives[:2], (first, second)))
    x, y = qx(first), qy(second)
    defined = np.isfinite(x) & np.isfinite(y)
    good, bad = defined & designs.feasible, defined & ~designs.feasible
    small = 10 if designs.count > 500 else 22
    combos = designs.combo_index()
    for n in range(len(designs.combo_list)):
        rows = combos == n
        marker = _marker(designs, n)
        panel.scatter(x[rows & bad], y[rows & bad], facecolors="none", edgecolors=GREY, s=small,
                      marker=marker, linewidths=0.6, zorder=2)
        panel.scatter(x[rows & good], y[rows & good], color="tab:blue", alpha=0.6, s=small + 6,
                      marker=marker, linewidths=0, zorder=3)
    handles = [Line2D([], [], ls="none", marker="o", color="tab:blue", alpha=0.6,
                      label=f"feasible ({int(good.sum())})")] if good.any() else []
    handles.append(Line2D([], [], ls="none", marker="o", mfc="none", color=GREY,
                          label=designs.infeasible_label(defined)))
    if good.any():
        points = np.column_stack([first[good], second[good]])
        front = np.flatnonzero(good)[non_dominated(points, [o.get("sense") for o in
                                                            objectives[:2]])]
        front = front[np.argsort(x[front], kind="stable")]
        panel.plot(x[front], y[front], color=FRONT_COLOUR, lw=1.4, marker="o", ms=6, mfc="white",
                   mec=FRONT_COLOUR, mew=1.5, zorder=4)
        what = "non-dominated" + (" in these two objectives" if len(objectives) > 2 else "")
        handles.append(Line2D([], [], color=FRONT_COLOUR, marker="o", mfc="white", mew=1.5,
                              label=f"{what} ({len(front)})"))
    else:
        message(panel, "no feasible design:\nno trade-off to show")
    if defined.any():
        set_axis(panel, "x", qx, x[defined], width=44, sense=True)
        set_axis(panel, "y", qy, y[defined], width=44, sense=True)
    else:
        panel.set_xlabel(qx.label(44, True))
        panel.set_ylabel(qy.label(44, True))
    handles += _combo_handles(designs)
    _undefined_note(panel, designs, defined)
    panel.set_title("the first two objectives", fontsize=10)
    panel.grid(alpha=0.3)
    legend_below(panel, handles, columns=1)


# ---------------------------------------------------------------------------------------------
# convergence


def history_meaning(report):
    """(x meaning, y meaning) from 'history_meaning': '[evaluations, best feasible objective]'."""
    text = str(report.get("history_meaning") or "[evaluations, value]").strip().strip("[]")
    x, _, y = text.partition(",")
    return x.strip() or "evaluations", y.strip() or "value"


def convergence_figure(report_json):
    """The optimizer's history as a step plot; returns the Figure. With several objectives and
    a history that has them (report.json since issue 27: [evaluations, front size,
    hypervolume, best of each objective]), the hypervolume and each objective's best instead of
    the front's size (see _front_convergence_figure)."""
    report = read_json(report_json) if not isinstance(report_json, dict) else report_json
    history = report.get("history") or []
    objectives = report.get("objectives_spec") or []
    if len(objectives) >= 2 and history and all(len(e) >= 3 + len(objectives) for e in history):
        return _front_convergence_figure(report, history, objectives)
    points = np.array([[math.nan if v is None else float(v) for v in entry[:2]]
                       for entry in history], dtype=float).reshape(-1, 2)
    evaluations, values = points[:, 0], points[:, 1]
    objectives = report.get("objectives_spec") or []
    x_meaning, y_meaning = history_meaning(report)
    front = len(objectives) >= 2 or "pareto" in y_meaning.lower()
    figure, panel = plt.subplots(figsize=(8.0, 5.2))
    baseline = _baseline_value(report, 0)
    if front:
        quantity = Quantity(y_meaning, "", 1.0)
    else:
        spec = objectives[0] if objectives else {"name": "objective", "unit": "-"}
        scale_values = np.concatenate([values, [baseline] if baseline is not None else []])
        quantity = Quantity.measure(spec, scale_values)
        quantity.text = f"{y_meaning}: {quantity.text}"
    shown = quantity(values)
    # Before the first feasible design: no value (one objective) or an empty front.
    found = np.isfinite(shown) & ((shown > 0) if front else True)
    handles = []
    if found.any():
        panel.step(evaluations, shown, where="post", color="tab:blue", lw=1.8, zorder=3,
                   label=y_meaning)
        first = np.flatnonzero(found)[0]
        if first > 0:
            panel.axvspan(min(0.0, evaluations[0]), evaluations[first], color="0.88", lw=0,
                          zorder=0)
            handles.append(Patch(color="0.88", label="no feasible design yet"))
    elif len(values):
        message(panel, "no feasible design was found")
    else:
        message(panel, "no history recorded")
    reference = []
    if baseline is not None and not front:
        base = report.get("baseline") or {}
        shown_base = baseline * quantity.factor
        panel.axhline(shown_base, color="0.3", ls="--", lw=1.2, zorder=2)
        state = _baseline_state(report)
        state = f" ({state})" if state else ""
        handles.append(Line2D([], [], color="0.3", ls="--", lw=1.2,
                              label=f"base design: {plot.number(shown_base)} {quantity.unit}"
                                    f"{state}".replace("  ", " ")))
        reference = [shown_base]
    if len(evaluations):
        panel.set_xlim(0, max(1.0, np.nanmax(evaluations)) * 1.03)
    panel.set_xlabel(Quantity(x_meaning, "", 1.0).label())
    panel.xaxis.set_major_formatter(plot.plain_formatter())
    finite = np.isfinite(shown)
    if front:
        panel.yaxis.set_major_locator(ticker.MaxNLocator(integer=True))
        top = np.nanmax(shown) if finite.any() else 1.0
        panel.set_ylim(0, max(1.0, top) * 1.12)
        panel.set_ylabel(plot.wrapped(y_meaning, 50))
    elif finite.any() or reference:
        set_axis(panel, "y", quantity, np.concatenate([shown[finite], reference]), margin=0.08,
                 width=50)
    else:
        panel.set_ylabel(quantity.label(50))
    if found.any():
        last = np.flatnonzero(finite)[-1]
        panel.plot(evaluations[last], shown[last], "o", color="tab:blue", ms=6, zorder=4)
        text = (f"{int(round(shown[last]))} designs" if front
                else f"{plot.number(shown[last])} {quantity.unit}".strip())
        high = panel.transAxes.inverted().transform(
            panel.transData.transform((evaluations[last], shown[last])))[1] > 0.75
        panel.annotate(text, (evaluations[last], shown[last]), xytext=(-8, -10 if high else 8),
                       textcoords="offset points", ha="right", va="top" if high else "bottom",
                       fontsize=9, color="tab:blue", zorder=6)
    panel.grid(alpha=0.3)
    if handles:
        line = [Line2D([], [], color="tab:blue", lw=1.8, label=y_meaning)] if found.any() else []
        panel.legend(handles=line + handles, loc="best",
                     fontsize=8.5, framealpha=0.9)
    _optimize_title(figure, report, objectives)
    figure.tight_layout()
    return figure


def _step(panel, evaluations, values, colour="tab:blue"):
    """A step plot of the finite values with the last one marked; whether anything was drawn."""
    found = np.isfinite(values)
    if not found.any():
        return False
    panel.step(evaluations[found], values[found], where="post", color=colour, lw=1.8, zorder=3)
    last = np.flatnonzero(found)[-1]
    panel.plot(evaluations[last], values[last], "o", color=colour, ms=6, zorder=4)
    return True


def _front_convergence_figure(report, history, objectives):
    """Several objectives: the Pareto front's hypervolume against the evaluations (it never
    falls: the archive's front only improves, whereas its size falls and jumps), then one panel
    per objective with its best feasible value so far and the base design's. The hypervolume
    is that of report.json's hypervolume_reference: each objective normalised to 0 at the final
    front's best and 1 at its worst, the reference point 1.1 in each."""
    m = len(objectives)
    table = np.array([[math.nan if v is None else float(v) for v in entry[:3 + m]]
                      for entry in history], dtype=float)
    evaluations, volume = table[:, 0], table[:, 2]
    figure, panels = plt.subplots(1 + m, 1, figsize=(8.0, 2.6 + 2.15 * m), sharex=True,
                                  squeeze=False)
    panels = list(panels[:, 0])
    reference = report.get("hypervolume_reference") or {}
    ref = reference.get("reference", 1.1)
    first = np.flatnonzero(np.isfinite(volume) & (volume > 0))
    if _step(panels[0], evaluations, volume):
        last = np.flatnonzero(np.isfinite(volume))[-1]
        panels[0].annotate(f"{plot.number(volume[last])} (at most {plot.number(ref ** m)})",
                           (evaluations[last], volume[last]), xytext=(-8, 3),
                           textcoords="offset points", ha="right", va="bottom", fontsize=9,
                           color="tab:blue", zorder=6)
        top = max(float(np.nanmax(volume)), 1e-12)
        panels[0].set_ylim(0, top * 1.3)
    elif report.get("feasible", True) and m > 3:
        message(panels[0], f"hypervolume not computed for {m} objectives")
    else:
        message(panels[0], "no feasible design was found")
    panels[0].set_ylabel("hypervolume", fontsize=9)
    panels[0].set_title(plot.wrapped(
        "hypervolume of the Pareto front (each objective normalised to 0 at the final front's "
        f"best, 1 at its worst; reference point {ref:g} in each)", 90), fontsize=9)
    panels[0].yaxis.set_major_formatter(plot.plain_formatter())
    handles = [Line2D([], [], color="tab:blue", lw=1.8, label="the front's hypervolume, and "
                      "each objective's best feasible value so far")]
    for k, spec in enumerate(objectives):
        panel = panels[1 + k]
        raw = table[:, 3 + k]
        base = _baseline_value(report, k)
        quantity = Quantity.measure(spec, np.concatenate([raw, [base] if base is not None
                                                          else []]))
        shown = quantity(raw)
        _step(panel, evaluations, shown)
        scale = list(shown[np.isfinite(shown)])
        if base is not None:
            panel.axhline(quantity(base), color="0.3", ls="--", lw=1.2, zorder=2)
            scale.append(float(quantity(base)))
        log = set_axis(panel, "y", quantity, scale, margin=0.08) if scale else False
        # The panel's title names the objective: the axis says only what and in which unit.
        panel.set_ylabel(plot.with_unit("best so far", quantity.unit) +
                         ("\n(log scale)" if log else ""), fontsize=9)
        panel.set_title(_objective_title(quantity, spec.get("sense")), fontsize=9)
    base_state = _baseline_state(report)
    if any(_baseline_value(report, k) is not None for k in range(m)):
        handles.append(Line2D([], [], color="0.3", ls="--", lw=1.2, label="base design" + (
            f" ({base_state})" if base_state else "")))
    for panel in panels:
        panel.grid(alpha=0.3)
        if len(first) and first[0] > 0:
            panel.axvspan(min(0.0, evaluations[0]), evaluations[first[0]], color="0.88", lw=0,
                          zorder=0)
    if len(first) and first[0] > 0:
        handles.append(Patch(color="0.88", label="no feasible design yet"))
    if len(evaluations):
        panels[-1].set_xlim(0, max(1.0, np.nanmax(evaluations)) * 1.03)
    panels[-1].set_xlabel("evaluations")
    panels[-1].xaxis.set_major_formatter(plot.plain_formatter())
    columns = 1
    figure.legend(handles=handles, loc="lower center", ncol=columns, fontsize=8.5, frameon=False,
                  bbox_to_anchor=(0.5, 0.005))
    legend_height = (0.2 + 0.21 * len(handles)) / figure.get_figheight()
    _optimize_title(figure, report, objectives)
    figure.tight_layout(rect=(0, legend_height, 1, 1))
    return figure


def _baseline_state(report):
    """'feasible' for a feasible base design, else 'infeasible: reachable 0.656 (min 0.7)' from
    its `violations` (every unmet constraint, value and limit), or its first `violated`; '' for
    a report without the base design's state."""
    base = report.get("baseline") or {}
    if "feasible" not in base:
        return ""
    if base["feasible"]:
        return "feasible"
    shown = []
    for v in base.get("violations") or []:
        unit = "" if v.get("unit") in (None, "", "-") else f" {v['unit']}"
        value = v.get("value")
        value = "undefined" if value is None else f"{plot.number(float(value))}{unit}"
        shown.append(f"{v.get('constraint')} {value} ({v.get('bound', 'limit')} "
                     f"{plot.number(float(v.get('limit')))}{unit})")
    return "infeasible: " + (", ".join(shown) or base.get("violated") or "a constraint")


def _optimize_title(figure, report, objectives):
    """The optimisation pictures' title: the study, its method and seed, the outcome, where."""
    title = [f"optimize '{report.get('study', '')}' of {report.get('design', 'the design')}: "
             f"{report.get('method', '')}, seed {report.get('seed')}",
             _outcome(report, objectives)]
    where = study_where(report, mode=False)
    if where:
        title.append(where)
    title_chars = title_width(figure)
    figure.suptitle("\n".join(plot.wrapped(line, title_chars) for line in title if line),
                    fontsize=10)


def _baseline_value(report, k):
    base = report.get("baseline") or {}
    objectives = base.get("objectives") or []
    if k < len(objectives) and objectives[k].get("value") is not None:
        value = float(objectives[k]["value"])
        return value if math.isfinite(value) else None
    return None


def _outcome(report, objectives):
    """'209 evaluations; best feasible 7.94 N m/rad' / '...; Pareto front of 22 designs'."""
    evaluations = report.get("evaluations")
    text = f"{evaluations} evaluations" if evaluations is not None else ""
    if not report.get("feasible", True):
        unmet = report.get("unmet_constraint")
        return text + "; no feasible design found" + (f" (unmet: {unmet})" if unmet else "")
    if len(objectives) >= 2:
        if report.get("pareto") is not None:
            text += f"; Pareto front of {report['pareto']} designs"
        return text
    found = report.get("objectives") or []
    if found and found[0].get("value") is not None:
        spec = objectives[0] if objectives else found[0]
        quantity = Quantity.measure(spec, [found[0]["value"]])
        text += f"; best feasible {quantity.format(found[0]['value'])}"
        if report.get("mode"):
            text += f" in working mode {report['mode']}"
    return text


# ---------------------------------------------------------------------------------------------
# pareto


def pareto_figure(report_json, evaluations_csv, pareto_csv):
    """All evaluations in the plane of the first two objectives, the Pareto front, the chosen
    compromise and the base design; returns the Figure."""
    report = read_json(report_json) if not isinstance(report_json, dict) else report_json
    objectives = report.get("objectives_spec") or []
    if len(objectives) < 2:
        raise ValueError("a Pareto front needs two objectives; the report has "
                         f"{len(objectives)}")
    choices = [{"key": key} for key in (report.get("choices") or {})]
    evaluations = Designs(Table(evaluations_csv), choices)
    front_table = Designs(Table(pareto_csv), choices)
    names = [spec["name"] for spec in objectives[:2]]
    all_x, all_y = (evaluations.values(name) for name in names)
    front_x, front_y = ((front_table.values(name) if front_table.count else np.array([]))
                        for name in names)
    keep = np.isfinite(front_x) & np.isfinite(front_y)
    front_x, front_y = front_x[keep], front_y[keep]
    order = np.argsort(front_x, kind="stable")
    front_x, front_y = front_x[order], front_y[order]
    base = [_baseline_value(report, k) for k in range(2)]
    has_base = all(v is not None for v in base)
    chosen, chosen_row = _compromise(report, front_table, names)
    qx = Quantity.measure(objectives[0], np.concatenate([all_x, front_x, base[:1] if has_base
                                                         else []]))
    qy = Quantity.measure(objectives[1], np.concatenate([all_y, front_y, base[1:] if has_base
                                                         else []]))
    x, y = qx(all_x), qy(all_y)
    fx, fy = qx(front_x), qy(front_y)
    defined = np.isfinite(x) & np.isfinite(y)
    # Near-singular designs set no scale (CLIP_RATIO of the best feasible value or the front's).
    larger = [None if not is_logable(q.name) else q.sense == "maximize" for q in (qx, qy)]
    chosen_rows = defined & evaluations.feasible if (defined & evaluations.feasible).any() \
        else defined
    best_x = np.concatenate([x[chosen_rows], fx])
    best_y = np.concatenate([y[chosen_rows], fy])
    on_scale = defined.copy()
    front_on = np.ones(len(fx), dtype=bool)
    for values, best, front_values, sense in ((x, best_x, fx, larger[0]),
                                              (y, best_y, fy, larger[1])):
        if sense is None or not len(best):
            continue
        kept = usable(np.concatenate([best, values, front_values]), sense)
        on_scale &= kept[len(best):len(best) + len(values)]
        front_on &= kept[len(best) + len(values):]
    off = int((defined & ~on_scale).sum())
    scale_x = np.concatenate([x[on_scale], fx[front_on], [qx(base[0])] if has_base else []])
    scale_y = np.concatenate([y[on_scale], fy[front_on], [qy(base[1])] if has_base else []])
    log_x = is_logable(qx.name) and spans(scale_x)
    log_y = is_logable(qy.name) and spans(scale_y)
    zoom = front_on.sum() >= 2 and _front_is_small(fx[front_on], fy[front_on], scale_x, scale_y,
                                                   log_x, log_y)
    figure, panels = plt.subplots(1, 2 if zoom else 1, figsize=(14.0 if zoom else 8.2, 6.6),
                                  squeeze=False)
    panels = list(panels[0])
    panel = panels[0]
    good, bad = defined & evaluations.feasible, defined & ~evaluations.feasible
    panel.scatter(x[bad], y[bad], color="0.7", s=7, linewidths=0, zorder=1)
    panel.scatter(x[good], y[good], color="#9ecae1", s=14, linewidths=0, zorder=2)
    handles = [Line2D([], [], ls="none", marker="o", color="#9ecae1",
                      label=f"feasible evaluation ({int(good.sum())})"),
               Line2D([], [], ls="none", marker="o", ms=4, color="0.7",
                      label=evaluations.infeasible_label(defined))]
    for target in panels:
        _draw_front(target, fx, fy, qx, qy, chosen, base if has_base else None)
    if len(fx):
        handles.append(Line2D([], [], color=FRONT_COLOUR, marker="o", mfc="white", mew=1.5,
                              label=f"Pareto front ({len(fx)} designs)"))
    else:
        message(panel, "no feasible design: no Pareto front")
    if chosen is not None:
        handles.append(Line2D([], [], ls="none", marker="*", ms=14, color=STAR_COLOUR,
                              mec="black", label="chosen compromise" +
                              ("" if chosen_row is not None else " (not found in the front file)")))
    if has_base:
        state = _baseline_state(report)
        state = f", {state}" if state else ""
        handles.append(Line2D([], [], ls="none", marker="D", ms=7, color="black", mfc="white",
                              mew=1.5, label=f"base design ({qx.format(base[0])}, "
                                             f"{qy.format(base[1])}{state})"))
    if off:
        on_front = int((~front_on).sum())
        handles.append(Line2D([], [], ls="none", label=off_scale_label(
            off, "evaluations" + (f" ({on_front} on the front)" if on_front else ""),
            total=int(defined.sum()))))
    if len(scale_x):
        set_axis(panel, "x", qx, scale_x, log=log_x, sense=True)
        set_axis(panel, "y", qy, scale_y, log=log_y, sense=True)
    else:
        panel.set_xlabel(qx.label(46, True))
        panel.set_ylabel(qy.label(46, True))
    panel.grid(alpha=0.3, which="major")
    panel.set_title("all evaluations", fontsize=10)
    if zoom:
        _zoom(panels[1], panel, x, y, good, fx[front_on], fy[front_on], qx, qy, chosen,
              base if has_base else None)
    target = panels[-1]
    if chosen is not None:
        _annotate_compromise(target, qx, qy, chosen, report)
    _undefined_note(panel, evaluations, defined)
    columns = 2 if zoom else 1
    figure.legend(handles=handles, loc="lower center", ncol=columns, fontsize=8.5, frameon=False,
                  bbox_to_anchor=(0.5, 0.005))
    legend_height = (0.2 + 0.21 * math.ceil(len(handles) / columns)) / figure.get_figheight()
    title = [f"optimize '{report.get('study', '')}' of {report.get('design', 'the design')}: "
             f"{report.get('method', '')}, seed {report.get('seed')}",
             f"{evaluations.count} evaluations, {int(evaluations.feasible.sum())} feasible; "
             + (f"Pareto front of {len(fx)} designs" if len(fx) else "no feasible design")]
    where = study_where(report, mode=False)
    if where:
        title.append(where)
    title_chars = title_width(figure)
    figure.suptitle("\n".join(plot.wrapped(line, title_chars) for line in title), fontsize=10)
    figure.tight_layout(rect=(0, legend_height, 1, 1))
    return figure


def _compromise(report, front_table, names):
    """(the compromise's SI objective values, its row in the front file or None): the front's
    row whose objectives equal the report's, else the report's values themselves."""
    found = report.get("objectives") or []
    if not report.get("feasible", True) or len(found) < 2:
        return None, None
    wanted = [found[k].get("value") for k in range(2)]
    if any(v is None for v in wanted):
        return None, None
    if front_table.count:
        columns = [front_table.values(name) for name in names]
        match = np.ones(front_table.count, dtype=bool)
        for column, value in zip(columns, wanted):
            match &= np.isclose(column, float(value), rtol=1e-9, atol=0.0)
        if match.any():
            row = int(np.flatnonzero(match)[0])
            return [float(columns[0][row]), float(columns[1][row])], row
    return [float(v) for v in wanted], None


def _front_is_small(fx, fy, scale_x, scale_y, log_x, log_y):
    """True when the front covers less than a quarter of the cloud in both directions."""
    def fraction(front, cloud, log):
        if log:
            front, cloud = np.log10(front[front > 0]), np.log10(cloud[cloud > 0])
        if not len(front) or not len(cloud) or np.ptp(cloud) == 0:
            return 1.0
        return np.ptp(front) / np.ptp(cloud)
    return fraction(fx, scale_x, log_x) < 0.25 and fraction(fy, scale_y, log_y) < 0.25


def _draw_front(panel, fx, fy, qx, qy, chosen, base):
    if len(fx):
        panel.plot(fx, fy, color=FRONT_COLOUR, lw=1.5, marker="o", ms=6, mfc="white",
                   mec=FRONT_COLOUR, mew=1.5, zorder=4)
    if chosen is not None:
        panel.plot(qx(chosen[0]), qy(chosen[1]), marker="*", ms=20, color=STAR_COLOUR,
                   mec="black", mew=1.0, ls="none", zorder=6)
    if base is not None:
        panel.plot(qx(base[0]), qy(base[1]), marker="D", ms=8, color="black", mfc="white",
                   mew=1.5, ls="none", zorder=5)


def _zoom(panel, overview, x, y, good, fx, fy, qx, qy, chosen, base):
    """The front's neighbourhood, linear unless the front itself spans more than LOG_SPAN; the
    zoomed window is outlined on the overview."""
    log_x = is_logable(qx.name) and spans(fx)
    log_y = is_logable(qy.name) and spans(fy)
    low_x, high_x = limits(fx, log_x, margin=0.12)
    low_y, high_y = limits(fy, log_y, margin=0.12)
    inside = good & (x >= low_x) & (x <= high_x) & (y >= low_y) & (y <= high_y)
    panel.scatter(x[inside], y[inside], color="#9ecae1", s=18, linewidths=0, zorder=2)
    set_axis(panel, "x", qx, [low_x, high_x], log=log_x, margin=0.0, sense=True, ticks=5)
    set_axis(panel, "y", qy, [low_y, high_y], log=log_y, margin=0.0, sense=True, ticks=6)
    panel.grid(alpha=0.3)
    panel.set_title("the Pareto front, zoomed (the box on the left)", fontsize=10)
    overview.add_patch(matplotlib.patches.Rectangle(
        (low_x, low_y), high_x - low_x, high_y - low_y, fill=False, edgecolor="0.2", lw=1.0,
        ls=":", zorder=7))
    if base is not None and not (low_x <= qx(base[0]) <= high_x and low_y <= qy(base[1]) <= high_y):
        note(panel, "the base design lies outside this window", "upper left")


def _annotate_compromise(panel, qx, qy, chosen, report):
    """The compromise's values, working mode and choices beside its star."""
    lines = ["chosen compromise", f"{qx.format(chosen[0])}, {qy.format(chosen[1])}"]
    extra = []
    if report.get("mode"):
        extra.append(f"mode {report['mode']}")
    extra += [f"{k} {v}" for k, v in (report.get("choices") or {}).items()]
    if extra:
        lines.append(", ".join(extra))
    px, py = qx(chosen[0]), qy(chosen[1])
    # The text towards the panel's middle, away from the frame.
    fx, fy = panel.transAxes.inverted().transform(panel.transData.transform((px, py)))
    dx = -60 if fx > 0.5 else 60
    dy = -50 if fy > 0.5 else 50
    panel.annotate("\n".join(lines), (px, py), xytext=(dx, dy), textcoords="offset points",
                   ha="right" if dx < 0 else "left", va="top" if dy < 0 else "bottom", fontsize=8.5,
                   zorder=8, bbox=dict(facecolor="white", edgecolor="0.4", boxstyle="round"),
                   arrowprops=dict(arrowstyle="->", color="0.2", lw=1.0))


# ---------------------------------------------------------------------------------------------
# compare


def quantile_key(meta, summary):
    """The key of the quantile in an index's summary: 'q5' for quantile 5 (else any 'qNN')."""
    quantile = meta.get("quantile")
    if quantile is not None:
        key = f"q{float(quantile):g}"
        if key in summary:
            return key
    return next((k for k in summary if k.startswith("q") and k[1:2].isdigit()), None)


def no_value_text(row, poses):
    """Why a compare row has no bar: 'no pose reachable', 'no usable pose (N reachable, all
    singular)' (singular for the row's actuation), or the load not carried."""
    if row.get("limit_point") or row.get("diverged"):
        return "no usable pose (the load not carried)"
    unreachable = row.get("unreachable")
    if unreachable is None or poses is None:  # a file of an earlier version
        return "no usable pose"
    reachable = round((1.0 - float(unreachable)) * int(poses))
    if reachable < 1:
        return "no pose reachable"
    return f"no usable pose ({reachable} reachable, all singular)"


def compare_figure(compare_json):
    """One panel per index, a bar per row from min to max with the mean and the quantile;
    returns the Figure."""
    meta = read_json(compare_json) if not isinstance(compare_json, dict) else compare_json
    rows = meta.get("rows") or []
    indices = meta.get("indices") or []
    if not indices:
        raise ValueError("the comparison has no index")
    count = max(1, len(rows))
    labels = [_row_label(row) for row in rows]
    label_width = max([len(label) for label in labels] + [10])
    height = 1.9 + 0.3 * count
    width = 0.075 * label_width + 1.0 + 4.6 * len(indices)
    figure, panels = plt.subplots(1, len(indices), figsize=(max(8.0, width), max(4.2, height)),
                                  sharey=True, squeeze=False)
    panels = list(panels[0])
    designs = list(dict.fromkeys(row.get("design", "") for row in rows))
    positions = np.arange(len(rows))[::-1]
    quantile = meta.get("quantile")
    q_text = f"{float(quantile):g} % quantile" if quantile is not None else "quantile"
    off_scale = []  # a legend line per index whose scale left rows out
    for panel, index in zip(panels, indices):
        name = index["name"]
        summaries = [row.get(name) if isinstance(row.get(name), dict) else None for row in rows]
        si_unit = index.get("unit") or next((s.get("unit") for s in summaries if s), "")
        every = [s[k] for s in summaries if s for k in ("min", "max") if s.get(k) is not None]
        unit, factor = plot.display_unit(si_unit, np.asarray(every, dtype=float))
        quantity = Quantity(measure_text(name), unit, factor, name)
        values = np.asarray(every, dtype=float) * factor
        # Near-singular rows (a minimum 1e-9 N m/rad) set no scale: CLIP_RATIO of the best.
        better = index.get("larger_is_better") if is_logable(name) else None
        kept = usable(values, better)
        log = spans(values[kept])
        low, high = _bar_limits(values[kept], log)
        clipped = 0
        for position, summary, row in zip(positions, summaries, rows):
            colour = COLOURS[designs.index(row.get("design", "")) % len(COLOURS)]
            if summary is None or summary.get("min") is None or summary.get("max") is None:
                panel.text(0.02, position, no_value_text(row, meta.get("poses")), va="center",
                           ha="left",
                           transform=panel.get_yaxis_transform(), fontsize=8, color="0.35",
                           style="italic")
                continue
            start, end = summary["min"] * factor, summary["max"] * factor
            # A bar beyond the scale ends at the axis with an arrow head pointing on.
            beyond = [(low, "<")] if start < low else []
            beyond += [(high, ">")] if end > high else []
            clipped += 1 if beyond and better is not None else 0
            start, end = max(start, low), min(end, high)
            panel.barh(position, max(end - start, 0.0), left=start, height=0.62, color=colour,
                       alpha=0.55, edgecolor=colour, linewidth=0.8, zorder=2)
            for edge, marker in beyond:
                panel.plot(edge, position, marker=marker, ms=7, color=colour, mec="black",
                           mew=0.6, ls="none", zorder=4, clip_on=False)
            if summary.get("mean") is not None:
                panel.plot(summary["mean"] * factor, position, "o", ms=5.5, mfc="white",
                           mec="black", mew=1.0, zorder=4)
            key = quantile_key(meta, summary)
            if key is not None and summary.get(key) is not None:
                panel.plot(summary[key] * factor, position, "|", ms=11, mew=2.2,
                           color="black", zorder=5)
        panel.set_xscale("log" if log else "linear")
        panel.set_xlim(low, high)
        if log:
            style_log(panel.xaxis, low, high)
        else:
            panel.xaxis.set_major_formatter(plot.plain_formatter())
            panel.xaxis.set_major_locator(ticker.MaxNLocator(6))
        panel.set_xlabel(quantity.label(50) + (" (log scale)" if log else ""))
        if clipped:
            off_scale.append(Line2D([], [], ls="none", marker="<", ms=7, color="0.6",
                                    mec="black", mew=0.6, label=off_scale_label(
                                        clipped, f"rows ({quantity.text})", len(rows))))
        better = index.get("larger_is_better")
        verdict = "" if better is None else (" (larger is better)" if better else
                                             " (smaller is better)")
        panel.set_title(plot.wrapped(quantity.text + verdict, 50), fontsize=10)
        panel.grid(alpha=0.3, axis="x", which="major")
        _separate_designs(panel, rows, positions)
        if not rows:
            message(panel, "no design to compare")
    first = panels[0]
    first.set_yticks(positions)
    first.set_yticklabels(labels, fontsize=8.5, family="monospace")
    first.set_ylim(-0.7, count - 0.3)
    handles = [Patch(facecolor="0.6", alpha=0.6, label="min .. max over the usable poses"),
               Line2D([], [], ls="none", marker="o", mfc="white", mec="black", label="mean"),
               Line2D([], [], ls="none", marker="|", ms=11, mew=2.2, color="black", label=q_text)]
    handles += [Patch(facecolor=COLOURS[n % len(COLOURS)], alpha=0.55, label=design)
                for n, design in enumerate(designs) if len(designs) > 1]
    columns = min(len(handles), 3 + (len(designs) if len(designs) > 1 else 0), 6)
    legend_height = 0.0
    if off_scale:  # long lines, one a line, under the other legend
        figure.legend(handles=off_scale, loc="lower center", ncol=1, fontsize=8.5,
                      frameon=False, bbox_to_anchor=(0.5, 0.003))
        legend_height = (0.1 + 0.22 * len(off_scale)) / figure.get_figheight()
    figure.legend(handles=handles, loc="lower center", ncol=columns, fontsize=8.5, frameon=False,
                  bbox_to_anchor=(0.5, 0.003 + legend_height))
    legend_height += (0.25 + 0.22 * math.ceil(len(handles) / columns)) / figure.get_figheight()
    title = [f"compare: {len(rows)} rows (design, working mode, actuator placement; "
             "reach = share of the workspace's poses)"]
    where = []
    if meta.get("workspace"):
        where.append(f"workspace {meta['workspace']}" +
                     (f" ({meta['poses']} poses)" if meta.get("poses") else ""))
    if meta.get("point"):
        where.append("indices at the tool point" if meta["point"] == "tool"
                     else "indices at " + meta.get("output_point", "the centre O"))
    if where:
        title.append(", ".join(where))
    title_chars = title_width(figure)
    figure.suptitle("\n".join(plot.wrapped(line, title_chars) for line in title), fontsize=10)
    figure.tight_layout(rect=(0, legend_height, 1, 1))
    return figure


def _row_label(row):
    reach = row.get("reachable")
    reach_text = "" if reach is None else f" ({100 * float(reach):.0f} %)"
    parts = [str(row.get(k)) for k in ("design", "mode", "actuation") if row.get(k) is not None]
    return " ".join(parts) + reach_text


def _bar_limits(values, log):
    values = values[np.isfinite(values)]
    if not values.size:
        return (0.1, 1.0) if log else (0.0, 1.0)
    if log:
        positive = values[values > 0]
        return positive.min() / 1.6, positive.max() * 1.6
    low, high = min(0.0, values.min()), values.max()
    if high <= low:
        high = low + (abs(low) if low else 1.0)
    return low - 0.02 * (high - low) if low < 0 else low, high + 0.05 * (high - low)


def _separate_designs(panel, rows, positions):
    """A thin line between the rows of different designs."""
    for k in range(1, len(rows)):
        if rows[k].get("design") != rows[k - 1].get("design"):
            panel.axhline(positions[k] + 0.5, color="0.4", lw=0.8, zorder=1)


# ---------------------------------------------------------------------------------------------
# Command line

KINDS = {
    "sweep": (("DESIGNS_CSV", "SWEEP_JSON"), sweep_figure),
    "convergence": (("REPORT_JSON",), convergence_figure),
    "pareto": (("REPORT_JSON", "EVALUATIONS_CSV", "PARETO_CSV"), pareto_figure),
    "compare": (("COMPARE_JSON",), compare_figure),
}


def usage():
    return "usage: python3 -m msa_stiffness.study_plot " + " | ".join(
        f"{kind} {' '.join(names)} OUT" for kind, (names, _) in KINDS.items())


def main(argv):
    """python3 -m msa_stiffness.study_plot KIND INPUTS... OUT; 0 on success, 1 when a picture
    cannot be drawn (one line on stderr), 2 for a wrong command line."""
    matplotlib.use("Agg")  # the program's drawing: files, no display (never at import)
    if len(argv) < 2 or argv[1] not in KINDS:
        print(usage(), file=sys.stderr)
        return 2
    kind = argv[1]
    names, build = KINDS[kind]
    if len(argv) != len(names) + 3:
        print(f"{kind}: expected {' '.join(names)} OUT; " + usage(), file=sys.stderr)
        return 2
    inputs, out = argv[2:-1], argv[-1]
    try:
        figure = build(*inputs)
        save_png(figure, out)
    except Exception as error:  # one line for the program's message, whatever went wrong
        what = str(error).splitlines()[0] if str(error) else type(error).__name__
        if isinstance(error, KeyError):
            what = f"missing key {error} in the input"
        elif not isinstance(error, (OSError, ValueError)):
            what = f"{type(error).__name__}: {what}"
        print(f"msa_stiffness.study_plot {kind}: {what}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
