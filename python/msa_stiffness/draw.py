"""Drawings: the manipulator at a pose with its compliance ellipsoids, and design comparisons.

    python3 -m msa_stiffness.draw DESIGN Z,Y,X MODE OUT [--force-scale S] [--moment-scale S]

(run by `msa-stiffness draw`; MODE 'default' is '+' per leg; OUT's extension chooses the format:
.png, .svg, .pdf, any other PNG). Units follow msa_stiffness.plot's rule; the drawing's
coordinates are in mm.

The ellipsoids are true to scale, so that a stiffer design looks smaller: the translational one is
{C_tt f : |f| = 1 N}, the displacements of O under every unit force (semi-axes: the eigenvalues of
the translational block of C = K^-1, m/N), the rotational one {C_rr m : |m| = 1 N m} (deg/(N m)).
Each is magnified by a stated scale, "1 mm in the drawing = S": the force scale S in m/N, the
moment scale S in deg/(N m). By default S is the round 1-2-5 value nearest to the one drawing the
largest semi-axis at R1/3 (translational) or R1/4 (rotational); give the scales to draw several
designs alike.
"""
import argparse
import math
import sys

import matplotlib
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import ticker  # noqa: E402
from matplotlib.gridspec import GridSpec  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

import msa_stiffness as msa  # noqa: E402

from . import _checks  # noqa: E402
from .plot import (CURVE_MARGIN, INDICES, WRIST_PRESETS, curve, display_unit,  # noqa: E402
                   figure_legend, heat_map, load_text, make_norm, mark_home, mask_legend, number,
                   save, style_axis, value_range, with_unit, wrapped)

COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
# Joint axes through O: base u, middle w, platform v.
AXIS_STYLES = (("u", "--", "base joint axis u"), ("w", ":", "middle joint axis w"),
               ("v", "-.", "platform joint axis v"))
LOG_RATIO = 30  # compare: a logarithmic colour scale when the finite values span more than this


def round_125(value):
    """The 1, 2 or 5 x 10^k nearest to `value` (> 0) on a log scale: a scale one can read and
    reuse, within a factor 1.6 of `value`."""
    exponent = math.floor(math.log10(value))
    candidates = [m * 10.0 ** e for e in (exponent, exponent + 1) for m in (1, 2, 5)]
    best = min(candidates, key=lambda c: abs(math.log(c / value)))
    return float(f"{best:.0e}")


def rotation(orientation):
    """Q = Rz(z) Ry(y) Rx(x) from intrinsic Z-Y-X Euler angles in deg."""
    z, y, x = np.radians(orientation)
    cz, sz, cy, sy, cx, sx = np.cos(z), np.sin(z), np.cos(y), np.sin(y), np.cos(x), np.sin(x)
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    return Rz @ Ry @ Rx


def drawn_radii(design, orientation, mode="", force_scale=None, moment_scale=None):
    """The compliance ellipsoids as drawn (the drawing's mm): a dict with 'translational' and
    'rotational' (semi-axes, mm, ascending), their 'directions' (3x3, columns), 'compliance'
    (the block eigenvalues: m/N and rad/(N m)) and the scales used: 'force_scale' (m/N per mm),
    'moment_scale' (deg/(N m) per mm), automatic (round_125) where None."""
    _checks.instance("design", design, msa.Design, "a Design (the spherical robot's)")
    force_scale = None if force_scale is None else _checks.positive("force_scale", force_scale)
    moment_scale = None if moment_scale is None else _checks.positive("moment_scale", moment_scale)
    C = np.linalg.inv(msa.stiffness(design, orientation, mode))
    r1 = design.radii[0] * 1e3
    out = {"compliance": {}, "directions": {}}
    for kind, block, to_unit, target, given in (
            ("translational", C[:3, :3], 1.0, r1 / 3, force_scale),
            ("rotational", C[3:, 3:], 180 / math.pi, r1 / 4, moment_scale)):
        values, vectors = np.linalg.eigh(0.5 * (block + block.T))
        values = np.clip(values, 0, None)
        scale = given if given is not None else round_125(values.max() * to_unit / target)
        out[kind] = values * to_unit / scale
        out["compliance"][kind] = values
        out["directions"][kind] = vectors
        out["force_scale" if kind == "translational" else "moment_scale"] = scale
    return out


def _arc(a, b, radius, steps=40):
    """Points of the great-circle arc of `radius` from direction a to direction b."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    angle = np.arccos(np.clip(a @ b, -1, 1))
    if angle < 1e-9:
        return np.array([radius * a, radius * b])
    t = np.linspace(0, 1, steps)[:, None]
    return radius * (np.sin((1 - t) * angle) * a + np.sin(t * angle) * b) / np.sin(angle)


def _ellipsoid(panel, radii, directions, colour, centre):
    """The surface with semi-axes `radii` along the columns of `directions` around `centre`."""
    u, v = np.mgrid[0:2 * np.pi:30j, 0:np.pi:15j]
    sphere = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)], axis=-1)
    points = (sphere * radii) @ directions.T + centre
    panel.plot_surface(points[..., 0], points[..., 1], points[..., 2], color=colour, alpha=0.3,
                       linewidth=0)


def draw(design, orientation, out, mode="", force_scale=None, moment_scale=None):
    """The legs as arcs on their spheres (proximal radius R1, distal R2), the joint axes through O
    (line style per joint), the platform triangle, the tool point when the design has one, and
    the compliance ellipsoids true to a stated scale (module docstring): the translational one at
    O, the rotational one (the same for every point of the platform) in a panel beside.
    Returns drawn_radii(...)."""
    _checks.instance("design", design, msa.Design, "a Design (the spherical robot's)")
    out = _checks.path("out", out)
    legs = msa.leg_geometry(design, orientation, mode)
    r1, r2 = (1e3 * r for r in design.radii)
    radii = drawn_radii(design, orientation, mode, force_scale, moment_scale)
    figure = plt.figure(figsize=(12, 7.5))
    panel = figure.add_axes((0.0, 0.02, 0.56, 0.86), projection="3d")
    # The rotations under a pure moment are the same at every point of the platform, so the
    # rotational ellipsoid has a panel of its own instead of hiding inside the translational one.
    inset = figure.add_axes((0.6, 0.5, 0.34, 0.38), projection="3d")
    handles = []
    for i, leg in enumerate(legs):
        colour = COLOURS[i % len(COLOURS)]
        u, w, v = (np.array(leg[k]) for k in ("u", "w", "v"))
        line, = panel.plot(*_arc(u, w, r1).T, color=colour, lw=3,
                           label=f"leg {i + 1} ({leg['actuation']} actuated)")
        handles.append(line)
        panel.plot(*_arc(w, v, r2).T, color=colour, lw=3)
        if r1 != r2:
            panel.plot(*np.array([r1 * w, r2 * w]).T, color=colour, lw=3)
        for (key, style, _), axis in zip(AXIS_STYLES, (u, w, v)):
            radius = {"u": r1, "w": max(r1, r2), "v": r2}[key]
            panel.plot(*np.array([np.zeros(3), 1.15 * radius * axis]).T, color=colour, lw=0.9,
                       ls=style)
        motor = r1 * (w if leg["actuation"] == "middle" else u)
        panel.scatter(*motor, color="k", s=30, marker="s")
    handles += [Line2D([], [], color="k", lw=0.9, ls=style, label=label)
                for _, style, label in AXIS_STYLES]
    handles.append(Line2D([], [], color="k", ls="none", marker="s", ms=5, label="actuated joint"))
    platform = np.array([r2 * np.array(leg["v"]) for leg in legs] + [r2 * np.array(legs[0]["v"])])
    handles.append(panel.plot(*platform.T, color="k", lw=1.5, label="platform")[0])
    tool = getattr(design, "tool_point", None)
    if tool is not None and np.linalg.norm(tool) > 0:
        point = rotation(orientation) @ (1e3 * np.asarray(tool, dtype=float))
        panel.plot(*np.array([np.zeros(3), point]).T, color="k", lw=1, ls="-")
        handles.append(panel.scatter(*point, color="k", marker="*", s=120, zorder=5,
                                     label="tool point (" + ", ".join(
                                         number(1e3 * c) for c in tool) + ") mm, platform frame"))
    for kind, colour, load, where in (("translational", "tab:blue", "f : |f| = 1 N", panel),
                                      ("rotational", "tab:red", "m : |m| = 1 N m", inset)):
        _ellipsoid(where, radii[kind], radii["directions"][kind], colour, np.zeros(3))
        handles.append(Patch(color=colour, alpha=0.35, label=_ellipsoid_label(kind, load, radii)))
    # Its own limits, fixed for a fixed scale unless the ellipsoid outgrows them.
    inset_limit = max(0.4 * r1, 1.1 * radii["rotational"].max())
    for set_limits in (inset.set_xlim, inset.set_ylim, inset.set_zlim):
        set_limits(-inset_limit, inset_limit)
    inset.set_box_aspect((1, 1, 1))
    inset.set_title("rotational compliance ellipsoid", fontsize=9)
    inset.tick_params(labelsize=7)
    # The inset's coordinates are the drawing's mm of a rotation compliance: its ticks read in
    # deg/(N m), the drawing's mm times the moment scale (not mm, which no rotation has).
    in_compliance = ticker.FuncFormatter(lambda v, _: number(v * radii["moment_scale"]))
    for axis in (inset.xaxis, inset.yaxis, inset.zaxis):
        axis.set_major_formatter(in_compliance)
    for set_label, name in zip((inset.set_xlabel, inset.set_ylabel, inset.set_zlabel), "xyz"):
        set_label(f"{name}_B (deg/(N m))", fontsize=7, labelpad=2)
    panel.set_xlabel("x_B (mm)")
    panel.set_ylabel("y_B (mm)")
    panel.set_zlabel("z_B (mm)")
    limit = 1.2 * max(r1, r2)
    for set_limits in (panel.set_xlim, panel.set_ylim, panel.set_zlim):
        set_limits(-limit, limit)
    panel.set_box_aspect((1, 1, 1))
    shown_mode = mode or "+" * design.legs
    angles = ", ".join(number(a) for a in orientation)
    figure.suptitle(f"{design.name}: working mode {shown_mode}, Z, Y, X = ({angles}) deg\n"
                    "compliance ellipsoids true to the stated scales", fontsize=11)
    figure.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.57, 0.47), fontsize=8,
                  frameon=False, ncol=2, labelspacing=0.8)
    save(figure, out)
    return radii


def _ellipsoid_label(kind, load, radii):
    """'translational compliance {C_tt f : |f| = 1 N}: worst 1.09 mm/N; 1 mm in the drawing =
    20 um/N' (rotational: deg/(N m))."""
    block = "C_tt" if kind == "translational" else "C_rr"
    worst = radii["compliance"][kind].max()
    if kind == "translational":
        scale = radii["force_scale"]
        unit, factor = display_unit("m/N", [worst])
        scale_unit, scale_factor = display_unit("m/N", [scale])
    else:
        scale = radii["moment_scale"]
        unit, factor = display_unit("rad/(N m)")
        scale_unit, scale_factor = unit, 1.0
    where = "at O" if kind == "translational" else "(panel above)"
    return (f"{kind} compliance\n{{{block} {load}}} {where}\n"
            f"worst {number(worst * factor)} {unit}\n"
            f"1 mm in the drawing = {number(scale * scale_factor)} {scale_unit}")


def compare(designs, labels, grid, index, out, at=(0.0, 0.0, 0.0), mode="", log=None,
            wrench=None, cmap="viridis", contours=0, wrench_frame="base"):
    """One index of several designs over the same grid, side by side on one scale (a colour bar
    for heat maps, a y range for curves) in one display unit, masked cells hatched by kind.
    log None: a logarithmic scale when the finite values span more than LOG_RATIO (the designs
    differ by orders of magnitude, which a linear scale would show as one flat colour).
    wrench_frame: the axes of `wrench`, as map()'s."""
    designs = _checks.instances("designs", designs, msa.Design, "a non-empty sequence of Designs")
    labels = _checks.texts("labels", labels, "one label (str) per design")
    if len(labels) != len(designs):
        raise _checks.value_error("labels", "%d labels, one per design" % len(designs), labels)
    index = _checks.text("index", index, "an index name (pose_indices())")
    out = _checks.path("out", out)
    _checks.flag_or_none("log", log)
    if _checks.text("cmap", cmap, "a matplotlib colour map name") not in matplotlib.colormaps:
        raise _checks.value_error("cmap", "a matplotlib colour map name", cmap)
    _checks.whole("contours", contours, 0, 100)
    at = (0.0, 0.0, 0.0) if at is None else at  # as map()'s default
    maps = [msa.map(d, grid, at=at, index=(index,), wrench=wrench, mode=mode,
                    wrench_frame=wrench_frame) for d in designs]
    label, short, si_unit = INDICES.get(index, (index, index, ""))
    pooled = np.concatenate([m[index].ravel() for m in maps])
    unit, factor = display_unit(si_unit, pooled)
    finite = pooled[np.isfinite(pooled)] * factor
    positive = finite[finite > 0]
    if log is None:
        log = positive.size > 0 and positive.max() > LOG_RATIO * positive.min()
    log = bool(log) and positive.size > 0
    axes = maps[0]["axes"]
    limits = value_range(finite, log)
    norm = make_norm(*limits, log)
    if len(axes) == 1:
        limits = value_range(finite, log, margin=CURVE_MARGIN)
    preset = grid if grid in WRIST_PRESETS else None
    two_d = len(axes) == 2
    figure = plt.figure(figsize=(5.0 * len(maps) + (0.9 if two_d else 0), 5.0))
    spec = GridSpec(1, len(maps) + (1 if two_d else 0), figure=figure,
                    width_ratios=[1] * len(maps) + ([0.04] if two_d else []))
    image, status_all = None, []
    grid_axes = {name for name, _ in axes}
    fixed = [value for name, value in zip("zyx", at) if name not in grid_axes]
    for k, (m, name) in enumerate(zip(maps, labels)):
        panel = figure.add_subplot(spec[0, k])
        data = m[index] * factor
        status = np.asarray(m["status"]).astype(str)
        status_all.append(status.ravel())
        if two_d:
            image = heat_map(panel, axes, data, status, norm, cmap, contours, preset) or image
            home = mark_home(panel, axes[1][1], axes[0][1], fixed=fixed)
        else:
            curve(panel, axes[0][0], axes[0][1], data, status, limits, log, preset, unit=unit)
            panel.set_ylabel(with_unit(short, unit))
            home = mark_home(panel, axes[0][1], fixed=fixed)
        panel.set_title(wrapped(name, 40), fontsize=10)
    if image is not None:
        bar = figure.colorbar(image, cax=figure.add_subplot(spec[0, -1]))
        style_axis(bar.ax.yaxis, log)
        bar.set_label(with_unit(short, unit))
    handles = [home] if home is not None else []
    handles += mask_legend(np.concatenate(status_all), counts=False)
    scale = " (log scale)" if log else ""
    where = f"the {grid} preset" if preset else grid
    fixed = ", ".join(f"{axis.upper()} = {number(value)}" for axis, value in zip("zyx", at)
                      if axis not in {name for name, _ in axes})
    # The load (when given) in the axes it was given in, as the map picture's title says it.
    load = "\n" + load_text(wrench, wrench_frame) if wrench is not None else ""
    figure.suptitle(f"{label}{scale}\nover {where}, working mode {mode or 'default (+ per leg)'}"
                    + (f", {fixed} deg" if fixed else "") + load, fontsize=11)
    figure.tight_layout(rect=(0, figure_legend(figure, handles), 1, 1))
    save(figure, out)
    return {"log": log, "limits": limits, "unit": unit}


def main(argv):
    """The command line of `msa-stiffness draw` (module docstring)."""
    matplotlib.use("Agg")  # the program's drawing: files, no display (never at import)
    parser = argparse.ArgumentParser(prog="python3 -m msa_stiffness.draw")
    parser.add_argument("design")
    parser.add_argument("orientation", help="Z,Y,X in deg")
    parser.add_argument("mode", help="working mode, or 'default'")
    parser.add_argument("out")
    parser.add_argument("--force-scale", type=float, default=None,
                        help="m/N drawn as 1 mm (default: automatic)")
    parser.add_argument("--moment-scale", type=float, default=None,
                        help="deg/(N m) drawn as 1 mm (default: automatic)")
    args = parser.parse_args(argv[1:])
    for name in ("force_scale", "moment_scale"):
        value = getattr(args, name)
        if value is not None and not (math.isfinite(value) and value > 0):
            parser.error(f"--{name.replace('_', '-')}: expected a positive number, got {value}")
    design = msa.Design.from_yaml(args.design)
    orientation = tuple(float(x) for x in args.orientation.split(","))
    draw(design, orientation, args.out, "" if args.mode == "default" else args.mode,
         args.force_scale, args.moment_scale)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
