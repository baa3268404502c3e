"""Tests of the pictures (msa_stiffness.plot and .draw), read back from the files they write: a
PNG that decodes, SVG text (kept as text) with the labels, units and title, PDF magic bytes; and
the numbers behind them (axis limits, colour scales, drawn ellipsoid radii). The map fixtures are
written here, as `msa-stiffness map` writes them, so that plot.py is tested on its own."""
import html
import importlib.util
import itertools
import json
import math
import os
import re
import subprocess
import warnings

import matplotlib.image
import matplotlib.pyplot
import numpy as np
import pytest

import msa_stiffness as msa
from msa_stiffness import draw, plot

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "examples")
CLI = os.environ.get("MSA_CLI", os.path.join(ROOT, "build", "bin", "msa-stiffness"))
SI_UNITS = {name: unit for name, (_, _, unit) in plot.INDICES.items()}


def write_map(directory, grid, indices, cell, **meta):
    """PREFIX.json and PREFIX.csv of a map: grid [(axis, from, to, count)], cell(z, y, x) ->
    (status, {index: SI value}). Returns the JSON's path."""
    axes = [(axis, np.linspace(low, high, count)) for axis, low, high, count in grid]
    mesh = np.meshgrid(*[values for _, values in axes], indexing="ij")
    lines = ["z (deg),y (deg),x (deg),status," +
             ",".join(f"{name} ({SI_UNITS[name]})" for name in indices)]
    for k in range(mesh[0].size):
        zyx = dict(z=0.0, y=0.0, x=0.0)
        for (axis, _), values in zip(axes, mesh):
            zyx[axis] = float(values.ravel()[k])
        status, values = cell(zyx["z"], zyx["y"], zyx["x"])
        # the values given: every index at ok cells, the load limits at limit-point ones too
        numbers = [repr(values[name]) if name in values else "" for name in indices]
        lines.append(",".join([repr(zyx["z"]), repr(zyx["y"]), repr(zyx["x"]), status] + numbers))
    prefix = os.path.join(str(directory), "map")
    with open(prefix + ".csv", "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    content = dict(design="wrist-rehab", mode="+++", at_deg=[0, 0, 0],
                   grid=[dict(axis=a, **{"from": lo, "to": hi, "count": n})
                         for a, lo, hi, n in grid],
                   indices=list(indices), units=SI_UNITS, preset=None)
    content.update(meta)
    with open(prefix + ".json", "w", encoding="utf-8") as f:
        json.dump(content, f)
    return prefix + ".json"


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def plot_quietly(meta_path, out):
    """plot.main with every warning an error: a picture must come without matplotlib's
    complaints (identical limits, empty contours, incompatible layouts)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert plot.main(["plot", meta_path, meta_path[:-5] + ".csv", str(out)]) == 0
    return str(out)


def wrist_cell(z, y, x):
    """A wrist map with every kind of cell: out of reach beyond |Y| = 50, singular along X = 30,
    below the 12 N m/rad cut in a band; stiffness in N m/rad and compliance in m/N."""
    if abs(y) > 50:
        return "unreachable", {}
    if x >= 30:
        return "singular", {}
    stiffness = 16.1 - 5 * math.exp(-((abs(y) - 25) ** 2) / 50.0) + 0.2 * x
    if stiffness < 12:
        return "below-cut", {}
    return "ok", {"min-rot-stiffness": stiffness,
                  "worst-force-deflection": 1e-3 * (1 + y * y / 2e3),
                  "effective-rot-stiffness": stiffness, "deflection": 2e-5 * (1 + abs(x) / 30)}


WRIST = [("y", -70, 80, 31), ("x", -20, 30, 11)]
CUT = {"index": "min-rot-stiffness", "min": 12.0, "unit": "N m/rad"}


def svg_text(path):
    """The SVG's texts (svg.fonttype 'none': real text elements), joined by spaces so that a
    wrapped title reads as one line."""
    with open(path, encoding="utf-8") as f:
        content = f.read()
    pieces = re.findall(r"<text[^>]*>(.*?)</text>", content, flags=re.S)
    return " ".join(html.unescape(re.sub(r"<[^>]+>", "", piece)).strip() for piece in pieces)


def test_a_wrist_map_in_three_formats_says_units_anatomy_load_and_masks(tmp_path):
    meta = write_map(tmp_path, WRIST, ["min-rot-stiffness", "worst-force-deflection",
                                       "deflection"], wrist_cell, preset="wrist", cut=CUT,
                     wrench=[0, 0, -10, 0, 0, 0], plot={"contours": 4})
    png = plot_quietly(meta, tmp_path / "map.png")
    image = matplotlib.image.imread(png)
    assert image.ndim == 3 and image.shape[0] > 300 and image.shape[1] > 1000
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    text = svg_text(plot_quietly(meta, tmp_path / "map.svg"))
    for expected in ("wrist-rehab: working mode +++", "load F = (0, 0, -10) N, M = (0, 0, 0) N m",
                     "Y (deg): extension", "flexion", "X (deg): radial", "ulnar",
                     "smallest rotational stiffness, translations blocked",
                     "rotational stiffness (N m/rad)", "(mm/N)", "(\u00b5m)",
                     "unreachable in this working mode", "singular",
                     "below 12 N m/rad smallest rotational stiffness", "home"):
        assert expected in text, expected
    with open(plot_quietly(meta, tmp_path / "map.pdf"), "rb") as f:
        assert f.read(5) == b"%PDF-"


def test_a_constant_curve_has_no_offset_and_a_readable_flat_range(tmp_path):
    value = 16.10757453

    def cell(z, y, x):
        noise = 1e-11 * math.sin(z)
        return "ok", {"min-rot-stiffness": value + noise,
                      "worst-moment-deflection": 1 / (value + noise)}

    meta = write_map(tmp_path, [("z", -80, 80, 161)], ["min-rot-stiffness",
                                                      "worst-moment-deflection"], cell,
                     preset="pronation-supination")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        axes, values, status, units = plot.read_map(read_json(meta), meta[:-5] + ".csv")
        figure = plot.plot_map(axes, values, status, "constant", str(tmp_path / "ps.svg"),
                               units=units, preset="pronation-supination")
    stiffness, compliance = figure.axes[:2]
    for panel, shown in ((stiffness, value), (compliance, math.degrees(1 / value))):
        low, high = panel.get_ylim()
        assert low < shown < high
        assert 0.05 * shown < high - low < 0.3 * shown  # +-5 %, not +-1e-11 nor 0 .. 2 x
        assert panel.yaxis.get_offset_text().get_text() == ""
        labels = [t.get_text() for t in panel.get_yticklabels() if t.get_text()]
        assert len(labels) >= 3 and not any("e" in t or "\u00d7" in t for t in labels)
    text = svg_text(tmp_path / "ps.svg")
    assert "Z (deg): supination" in text and "pronation" in text and "deg/(N m)" in text


@pytest.mark.parametrize("kinds", [("singular",), ("unreachable",), ("unreachable", "singular")])
@pytest.mark.parametrize("grid", [WRIST, [("z", -80, 80, 9)]])
def test_an_all_masked_grid_says_so_without_warnings(tmp_path, kinds, grid):
    counter = itertools.count()

    def cell(z, y, x):
        return kinds[next(counter) % len(kinds)], {}

    meta = write_map(tmp_path, grid, ["min-rot-stiffness"], cell, preset="wrist",
                     plot={"log": True, "contours": 3})
    text = svg_text(plot_quietly(meta, tmp_path / "masked.svg"))
    assert ("no cell is reachable in working mode +++" if kinds == ("unreachable",)
            else "no usable cell") in text
    assert matplotlib.image.imread(plot_quietly(meta, tmp_path / "masked.png")).shape[0] > 300


@pytest.mark.parametrize("grid", [[("y", 10, 10, 1), ("x", 5, 5, 1)], [("y", -30, 30, 5),
                                                                      ("x", 0, 0, 1)],
                                  [("z", 20, 20, 1)]])
def test_a_one_cell_axis_draws_a_cell_without_warnings(tmp_path, grid):
    meta = write_map(tmp_path, grid, ["min-rot-stiffness", "worst-force-deflection"], wrist_cell,
                     plot={"contours": 5})
    assert matplotlib.image.imread(plot_quietly(meta, tmp_path / "one.png")).shape[1] > 600


def test_plot_options_log_ranges_and_colour_map(tmp_path):
    meta = write_map(tmp_path, WRIST, ["min-rot-stiffness", "worst-force-deflection"], wrist_cell,
                     plot={"log": True, "cmap": "magma",
                           "ranges": {"min-rot-stiffness": [5, None],
                                      "worst-force-deflection": [None, 4e-3]}})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        axes, values, status, units = plot.read_map(read_json(meta), meta[:-5] + ".csv")
        content = read_json(meta)
        figure = plot.plot_map(axes, values, status, "options", str(tmp_path / "o.png"),
                               units=units, options=content["plot"])
    images = [image for panel in figure.axes for image in panel.get_images()]
    assert len(images) == 2 and all(image.get_cmap().name == "magma" for image in images)
    stiffness, compliance = (image.norm for image in images)
    assert stiffness.vmin == pytest.approx(5) and compliance.vmax == pytest.approx(4)  # mm/N
    bars = [panel for panel in figure.axes if not panel.get_images() and panel.get_label() ==
            "<colorbar>"]
    assert len(bars) == 2 and all(bar.get_yscale() == "log" for bar in bars)
    bad = write_map(tmp_path, WRIST, ["min-rot-stiffness"], wrist_cell, plot={"cmap": "nope"})
    with pytest.raises(ValueError, match="plot.cmap"):
        plot.main(["plot", bad, bad[:-5] + ".csv", str(tmp_path / "bad.png")])


def test_units_follow_one_rule():
    assert plot.display_unit("N/m") == ("N/mm", 1e-3)
    assert plot.display_unit("N m/rad") == ("N m/rad", 1.0)
    assert plot.display_unit("m/N", [1.09e-3]) == ("mm/N", 1e3)
    assert plot.display_unit("m/N", [5e-6, np.nan]) == ("\u00b5m/N", 1e6)
    assert plot.display_unit("rad/(N m)")[0] == "deg/(N m)"
    assert plot.axis_label("y", "flexion-extension") == "Y (deg): extension \u2190  \u2192 flexion"
    assert plot.axis_label("y", None) == "Y (deg)"


def stiffer(factor):
    """wrist-rehab with every stiffness (E, hence G, and the actuator) times `factor`: K scales
    by exactly `factor`."""
    with open(os.path.join(EXAMPLES, "wrist-rehab.yaml"), encoding="utf-8") as f:
        text = f.read()
    design = msa.Design.from_yaml(os.path.join(EXAMPLES, "wrist-rehab.yaml"))
    K = msa.stiffness(design, (0, 20, 10))
    assert text.count("E: 2 GPa") == 2 and text.count("stiffness: 50 N m/rad") == 1
    replaced = text.replace("E: 2 GPa", f"E: {2.0 * factor!r} GPa").replace(
        "stiffness: 50 N m/rad", f"stiffness: {50.0 * factor!r} N m/rad")
    other = msa.Design.from_text(replaced, "stiffer")
    assert np.allclose(msa.stiffness(other, (0, 20, 10)), factor * K, rtol=1e-9, atol=1e-6)
    return design, other


def test_the_ellipsoids_are_true_to_a_stated_scale(tmp_path):
    design, other = stiffer(60.0)
    automatic = draw.drawn_radii(design, (0, 20, 10))
    automatic60 = draw.drawn_radii(other, (0, 20, 10))
    # The automatic scale is a round 1-2-5 value and follows the design: 60 times stiffer, a
    # 20 to 100 times smaller scale (the drawn size stays within a factor 1.6 of R1/3).
    for scale in ("force_scale", "moment_scale"):
        for value in (automatic[scale], automatic60[scale]):
            mantissa = value / 10 ** math.floor(math.log10(value) + 1e-9)
            assert min(abs(mantissa - m) for m in (1, 2, 5)) < 1e-9
        assert 20 <= automatic[scale] / automatic60[scale] <= 100
    for radii in (automatic, automatic60):
        assert 150 / 3 / 1.6 <= radii["translational"].max() <= 150 / 3 * 1.6
    fixed = dict(force_scale=automatic["force_scale"], moment_scale=automatic["moment_scale"])
    same = draw.drawn_radii(other, (0, 20, 10), **fixed)
    for kind in ("translational", "rotational"):
        assert np.allclose(same[kind] * 60, automatic[kind], rtol=1e-8)
    # Semi-axes are the compliance eigenvalues: 1 mm in the drawing = force_scale m/N.
    C = np.linalg.inv(msa.stiffness(design, (0, 20, 10)))
    assert np.allclose(automatic["translational"] * automatic["force_scale"],
                       np.linalg.eigvalsh(C[:3, :3]), rtol=1e-9)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        draw.draw(other, (0, 20, 10), str(tmp_path / "robot.svg"), **fixed)
        draw.draw(design, (0, 20, 10), str(tmp_path / "robot.pdf"))
    text = svg_text(tmp_path / "robot.svg")
    unit, factor = plot.display_unit("m/N", [fixed["force_scale"]])
    assert f"1 mm in the drawing = {plot.number(fixed['force_scale'] * factor)} {unit}" in text
    for expected in ("base joint axis u", "middle joint axis w", "platform joint axis v",
                     "working mode +++", "x_B (mm)", "deg/(N m)"):
        assert expected in text, expected
    with open(tmp_path / "robot.pdf", "rb") as f:
        assert f.read(5) == b"%PDF-"


def test_the_tool_point_is_drawn_when_the_design_has_one(tmp_path):
    with open(os.path.join(EXAMPLES, "wrist-rehab.yaml"), encoding="utf-8") as f:
        text = f.read()
    assert text.count("point: [0, 0, 80 mm]") == 1
    design = msa.Design.from_text(text.replace("point: [0, 0, 80 mm]", "point: [0, 0, 0.06]"),
                                  "with-tool")
    draw.draw(design, (0, 20, 10), str(tmp_path / "tool.svg"))
    assert "tool point (0, 0, 60) mm" in svg_text(tmp_path / "tool.svg")


def test_compare_takes_a_log_scale_when_designs_differ_by_orders_of_magnitude(tmp_path):
    design, other = stiffer(60.0)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        wide = draw.compare([design, other], ["soft", "stiff"], "y:-60:60:9,x:-20:30:6",
                            "min-rot-stiffness", str(tmp_path / "wide.svg"))
        close = draw.compare([design, design], ["a", "b"], "y:-60:60:9,x:-20:30:6",
                             "worst-force-deflection", str(tmp_path / "close.png"))
        draw.compare([design, other], ["soft", "stiff"], "z:-80:80:5", "min-rot-stiffness",
                     str(tmp_path / "curve.png"))
    assert wide["log"] and not close["log"] and close["unit"] == "mm/N"
    text = svg_text(tmp_path / "wide.svg")
    assert "(log scale)" in text and "unreachable in this working mode" in text
    assert matplotlib.image.imread(str(tmp_path / "close.png")).shape[1] > 600


def run_cli(*arguments):
    return subprocess.run([CLI, *arguments], capture_output=True, text=True)


@pytest.mark.skipif(not os.path.exists(CLI), reason="no msa-stiffness program")
def test_draw_writes_the_format_of_the_extension_and_takes_fixed_scales(tmp_path):
    design = os.path.join(EXAMPLES, "wrist-rehab.yaml")
    help_text = run_cli("draw", "--help").stdout
    if "--force-scale" not in help_text:
        pytest.skip("this msa-stiffness has no --force-scale yet")
    out = str(tmp_path / "robot.pdf")
    r = run_cli("draw", design, "--orientation", "0,20,10", "--out", out)
    assert r.returncode == 0, r.stderr
    with open(out, "rb") as f:
        assert f.read(5) == b"%PDF-"
    out = str(tmp_path / "robot.svg")
    r = run_cli("draw", design, "--orientation", "0,20,10", "--force-scale", "1e-5",
                "--moment-scale", "0.2", "--out", out)
    assert r.returncode == 0, r.stderr
    text = svg_text(out)
    assert "1 mm in the drawing = 10 \u00b5m/N" in text
    assert "1 mm in the drawing = 0.2 deg/(N m)" in text
    r = run_cli("draw", design, "--orientation", "0,20,10", "--force-scale", "-1", "--out", out)
    assert r.returncode == 2 and "--force-scale" in r.stderr


def test_large_deflection_plot_reads_back(tmp_path):
    """tools/plot_large_deflection.py (docs/validation.md): the PNG decodes at the figure's size,
    each panel's y axis covers its largest difference from 0, the x axis the loads; a bad table
    is exit 2 and no picture."""
    script = os.path.join(ROOT, "tools", "plot_large_deflection.py")
    spec = importlib.util.spec_from_file_location("plot_large_deflection", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    table = tmp_path / "table.csv"
    table.write_text(
        "case,load_percent_of_radius,nonlinear_translation,nonlinear_rotation,"
        "linear_translation,linear_rotation\n"
        "a (x),1,1.0,1.1,1.2,1.3\na (x),20,1.1,1.2,11.0,10.0\n"
        "b (y),1,2.0,2.1,3.0,4.0\nb (y),20,2.5,3.0,28.5,56.5\n")
    out = tmp_path / "plot.png"
    done = subprocess.run(["/usr/bin/python3", script, str(table), str(out)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert matplotlib.image.imread(str(out)).shape[:2] == (550, 1100)  # 10 x 5 in, 110 dpi
    cases = module.read_table(str(table))
    assert list(cases) == ["a (x)", "b (y)"]
    figure = module.plot(cases, str(tmp_path / "again.png"))
    translation, rotation = figure.axes[:2]
    assert translation.get_ylim()[0] == 0 and translation.get_ylim()[1] >= 28.5
    assert rotation.get_ylim()[0] == 0 and rotation.get_ylim()[1] >= 56.5
    assert translation.get_xlim()[0] == 0 and translation.get_xlim()[1] >= 20
    assert "% of the link radius" in translation.get_xlabel()
    assert translation.get_ylabel().startswith("direction and size:")  # named, as in the table
    matplotlib.pyplot.close(figure)
    bad = tmp_path / "bad.csv"
    bad.write_text("case,load_percent_of_radius\na,not-a-number\n")
    missing = tmp_path / "none.png"
    done = subprocess.run(["/usr/bin/python3", script, str(bad), str(missing)],
                          capture_output=True, text=True)
    assert done.returncode == 2 and "bad.csv" in done.stderr
    assert not missing.exists()
    short = tmp_path / "short.csv"
    short.write_text(",".join(module.COLUMNS) + "\na (x),1,1.0\n")
    done = subprocess.run(["/usr/bin/python3", script, str(short), str(missing)],
                          capture_output=True, text=True)
    assert done.returncode == 2 and "short row" in done.stderr
    assert not missing.exists()


def test_a_linear_error_map_says_its_load(tmp_path):
    """linear-error (docs/model.md, M49) depends on the wrench: the title gives it, as for
    deflection, and the colour bar is the relative error (dimensionless)."""
    def cell(z, y, x):
        return "ok", {"linear-error": 0.04 + 1e-3 * y / 30.0}
    meta = write_map(tmp_path, [("y", -30, 30, 5), ("x", -30, 30, 5)], ["linear-error"], cell,
                     wrench=[3, 0, 0, 0, 0, 0])
    text = svg_text(plot_quietly(meta, tmp_path / "map.svg"))
    for expected in ("load F = (3, 0, 0) N, M = (0, 0, 0) N m", "linear model's error under the load",
                     "relative error"):
        assert expected in text, expected


def legend_boxes(figure):
    """The window extents of the figure's legends and its own box (pixels), after drawing."""
    renderer = figure.canvas.get_renderer()
    return [legend.get_window_extent(renderer) for legend in figure.legends], figure.bbox


@pytest.mark.parametrize("indices", [["min-rot-stiffness"],
                                     ["min-rot-stiffness", "worst-force-deflection",
                                      "effective-rot-stiffness"]])
@pytest.mark.parametrize("grid", [WRIST, [("z", -80, 80, 9)]])
def test_no_legend_text_is_cut_in_one_panel_or_many(tmp_path, indices, grid):
    """Every legend entry inside the figure (issue 27: a one-panel best-map.png read
    "singular (28 of 7701 c"): the legend's extent, as drawn, within the figure's box, and below
    the panels' axes labels, for one and three panels, heat maps and curves, with every kind of
    mask and long labels (a cut, counts of thousands of cells)."""
    kinds = ["ok", "unreachable", "singular", "limit-point", "diverged", "below-cut"]
    counter = itertools.count()

    def cell(z, y, x):
        kind = kinds[next(counter) % len(kinds)]
        return (kind, wrist_cell(0, 0, 0)[1]) if kind == "ok" else (kind, {})

    meta = write_map(tmp_path, grid, indices, cell, preset="wrist", cut=CUT)
    axes, values, status, units = plot.read_map(read_json(meta), meta[:-5] + ".csv")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        figure = plot.plot_map(axes, values, status, "legend", str(tmp_path / "m.png"),
                               units=units, preset="wrist", cut=CUT)
    boxes, frame = legend_boxes(figure)
    assert boxes
    renderer = figure.canvas.get_renderer()
    lowest_axis = min(panel.get_tightbbox(renderer).y0 for panel in figure.axes)
    texts = [t.get_text() for legend in figure.legends for t in legend.get_texts()]
    assert any("limit point before the load" in t for t in texts)
    for box in boxes:
        assert box.x0 >= frame.x0 - 0.5 and box.x1 <= frame.x1 + 0.5, (box, frame)
        assert box.y0 >= frame.y0 - 0.5 and box.y1 <= lowest_axis + 0.5, (box, lowest_axis)


def test_limit_point_cells_keep_their_load_limits_under_the_hatch(tmp_path):
    """critical-load (M50) at limit-point cells is drawn in colour under the limit point's hatch
    (no face); the cells at the search's cap (100 x the 20 N load: 2000 N) are lower bounds,
    hatched apart and out of the colour scale; the legend counts both."""
    def cell(z, y, x):
        if abs(y) > 50:
            return "unreachable", {}
        if y > 40:
            return "ok", {"critical-load": 2000.0}
        load = 15.0 + 0.2 * y
        return ("limit-point" if load < 20 else "ok"), {"critical-load": load}

    meta = write_map(tmp_path, WRIST, ["critical-load"], cell, wrench=[0, 0, -20, 0, 0, 0],
                     load_limits={"cap": 100.0, "tolerance": 1e-3, "linear_tolerance": 0.05})
    png = plot_quietly(meta, tmp_path / "critical.png")
    assert matplotlib.image.imread(png).shape[0] > 300
    content = read_json(meta)
    axes, values, status, units = plot.read_map(content, meta[:-5] + ".csv")
    figure = plot.plot_map(axes, values, status, "critical", str(tmp_path / "c.png"), units=units,
                           load_limits=dict(content["load_limits"], load=20.0))
    panel = figure.axes[0]
    shown = panel.images[0].get_array()
    limit = status == "limit-point"
    assert limit.any() and not np.ma.getmaskarray(shown)[limit].any()  # coloured there
    assert np.ma.getmaskarray(shown)[np.asarray(values["critical-load"]) >= 2000].all()
    low, high = panel.images[0].norm.vmin, panel.images[0].norm.vmax
    assert 4.0 < low and high < 30.0  # the cap's 2000 N left out of the scale
    hatches = {collection.get_hatch() for collection in panel.collections}
    assert "++" in hatches and "\\\\" in hatches
    texts = [t.get_text() for legend in figure.legends for t in legend.get_texts()]
    assert any(t.startswith("a lower bound: no limit point up to 100 x the load") for t in texts)
    assert any(t.startswith("limit point before the load (") for t in texts)


def test_a_panel_whose_every_load_limit_is_a_lower_bound_says_so(tmp_path):
    """A stiff robot (the Delta under 2 kN) meets no limit point up to the search's cap at any
    cell: every critical-load is a lower bound, hatched and out of the colour scale. The panel
    said "no usable cell ... 121 ok"; it says what the hatch means."""
    meta = write_map(tmp_path, WRIST, ["critical-load", "critical-load-bounded"],
                     lambda z, y, x: ("ok", {"critical-load": 2000.0,
                                             "critical-load-bounded": 1.0}),
                     wrench=[0, 0, -20, 0, 0, 0],
                     load_limits={"cap": 100.0, "tolerance": 1e-3, "linear_tolerance": 0.05})
    text = svg_text(plot_quietly(meta, tmp_path / "bounds.svg"))
    assert "every value a lower bound" in text and "no usable cell" not in text


def test_the_rotational_ellipsoid_is_labelled_in_deg_per_n_m(tmp_path, monkeypatch):
    """Issue 27, item 15: the rotational compliance ellipsoid's axes were labelled mm; they read
    in deg/(N m), each tick the drawing's coordinate times the moment scale."""
    figures = []
    monkeypatch.setattr(draw, "save", lambda figure, out: figures.append(figure))
    design = msa.Design.from_yaml(os.path.join(EXAMPLES, "wrist-rehab.yaml"))
    radii = draw.draw(design, (0, 20, 10), str(tmp_path / "robot.png"), moment_scale=0.5)
    assert radii["moment_scale"] == 0.5
    figure = figures[0]
    figure.canvas.draw()
    inset = next(a for a in figure.axes if a.get_title() == "rotational compliance ellipsoid")
    assert inset.get_xlabel() == "x_B (deg/(N m))" and inset.get_zlabel() == "z_B (deg/(N m))"
    ticks = inset.get_xticks()
    labels = [t.get_text() for t in inset.get_xticklabels()]
    assert len(ticks) >= 2
    for tick, label in zip(ticks, labels):
        assert float(label.replace("\u2212", "-")) == pytest.approx(0.5 * tick, rel=1e-2,
                                                                    abs=1e-9)
    main = next(a for a in figure.axes if a.get_xlabel() == "x_B (mm)")  # the robot stays in mm
    assert main is not inset
    matplotlib.pyplot.close(figure)
