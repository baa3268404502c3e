"""Tests of the design studies' pictures (msa_stiffness.study_plot): sweep, convergence, pareto and
compare, each from small inputs written here as `msa-stiffness sweep`, `optimize` and `compare`
write them (designs.csv, sweep.json, report.json, evaluations.csv, pareto.csv, compare's JSON),
so that study_plot.py is tested on its own. The PNGs are read back; the figures' axes, scales,
labels and artists are checked through the *_figure functions."""
import csv
import json
import os
import subprocess
import sys
import warnings

import matplotlib.image
import matplotlib.text
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.collections import PathCollection, PolyCollection

from msa_stiffness import study_plot

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
STIFFNESS = {"name": "effective-rot-stiffness:min", "sense": "maximize", "unit": "N m/rad"}
MASS = {"name": "mass", "sense": "minimize", "unit": "kg"}
MASS_LIMIT = {"name": "mass", "max": 0.2, "unit": "kg"}
REACH_LIMIT = {"name": "reachable", "min": 1.0, "unit": "-"}
ALPHA = {"key": "angles.alpha1", "unit": "deg", "lower": 40.0, "upper": 80.0}
RADIAL = {"key": "proximal.section.radial", "unit": "m", "lower": 0.006, "upper": 0.02}
BETA = {"key": "angles.beta2", "unit": "deg", "lower": 60.0, "upper": 110.0}


# ------------------------------------------------------------------------------------------------
# Inputs as the program writes them


def model(values, combo=()):
    """A made-up design: (measures {name: SI value or None}, error text). Stiffness falls by
    decades as alpha1 grows (near-singular designs), mass grows with alpha1 and the section;
    alpha1 above 78 deg is an invalid design; 'middle' actuation reaches less."""
    alpha = values.get("angles.alpha1", 60.0)
    radial = values.get("proximal.section.radial", 0.01)
    beta = values.get("angles.beta2", 90.0)
    if alpha > 78:
        return {}, "angles.alpha1: expected a closed chain, got 79 deg"
    middle = "middle" in combo
    stiffness = 8.0 * (radial / 0.02) ** 2 * 10 ** (-(alpha - 40) / 8) * (0.5 if middle else 1)
    mass = 0.05 + 0.004 * (alpha - 30) * radial / 0.01 + 0.0005 * abs(beta - 90)
    reachable = 0.8 if middle and alpha > 70 else 1.0
    return {"effective-rot-stiffness:min": stiffness, "mass": mass, "reachable": reachable}, ""


def write_designs(path, variables, choices, objectives, constraints, designs):
    """designs.csv (or evaluations.csv, pareto.csv): designs [(variables {key: SI or deg},
    combo tuple)] evaluated by `model`."""
    measures = list(dict.fromkeys([o["name"] for o in objectives] +
                                  [c["name"] for c in constraints]))
    header = ([v["key"] for v in variables] + [c["key"] for c in choices] + ["mode"] + measures +
              [f"margin:{c['name']}" for c in constraints] +
              ["feasible", "violated", "worst_z", "worst_y", "worst_x", "error"])
    feasible_rows = []
    with open(path, "w", encoding="utf-8", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(header)
        for values, combo in designs:
            measured, error = model(values, combo)
            margins, violated = [], ""
            for c in constraints:
                value = measured.get(c["name"])
                margin = None if value is None else (
                    c["max"] - value if "max" in c else value - c["min"])
                margins.append(margin)
                if not violated and (margin is None or margin < 0):
                    violated = c["name"]
            feasible = not error and not violated
            feasible_rows.append(feasible)
            cell = (lambda v: "" if v is None else repr(float(v)))
            writer.writerow([repr(float(values[v["key"]])) for v in variables] + list(combo) +
                            ["+++"] + [cell(measured.get(m)) for m in measures] +
                            [cell(m) for m in margins] +
                            ["1" if feasible else "0", "" if error else violated] +
                            (["", "", ""] if error else ["0", "30", "-20"]) + [error])
    return feasible_rows


def grid_designs(variables, points, combos=((),)):
    axes = [np.linspace(v["lower"], v["upper"], points) for v in variables]
    mesh = np.meshgrid(*axes, indexing="ij")
    return [({v["key"]: float(m.ravel()[k]) for v, m in zip(variables, mesh)}, combo)
            for combo in combos for k in range(mesh[0].size)]


def random_designs(variables, count, combos=((),), seed=3):
    rng = np.random.default_rng(seed)
    samples = [{v["key"]: float(rng.uniform(v["lower"], v["upper"])) for v in variables}
               for _ in range(count)]
    return [(sample, combo) for combo in combos for sample in samples]


def write_sweep(directory, variables, designs, objectives=(STIFFNESS,), constraints=(MASS_LIMIT,),
                choices=(), method="grid", points=None, study="toy"):
    """designs.csv and sweep.json of a sweep; returns (csv path, json path, feasible flags)."""
    designs_csv = os.path.join(str(directory), "designs.csv")
    feasible = write_designs(designs_csv, variables, choices, objectives, constraints, designs)
    meta = {"study": study, "design": "wrist-rehab", "method": method, "points": points,
            "samples": len(designs), "seed": 1, "mode": "+++", "point": "centre",
            "designs": len(designs), "feasible": int(sum(feasible)),
            "variables": list(variables), "choices": list(choices),
            "objectives_spec": list(objectives), "constraints_spec": list(constraints),
            "workspace": {"kind": "grid", "spec": "y:-40:40:9,x:-20:20:5", "poses": 45},
            "best": []}
    sweep_json = os.path.join(str(directory), "sweep.json")
    with open(sweep_json, "w", encoding="utf-8") as f:
        json.dump(meta, f)
    return designs_csv, sweep_json, np.array(feasible)


def record(values, combo=(), choice_keys=(), objectives=(STIFFNESS, MASS)):
    """A design's record in report.json (baseline, or the optimum's fields)."""
    measured, _ = model(values, combo)
    return {"variables": values, "choices": dict(zip(choice_keys, combo)), "mode": "+++",
            "objectives": [dict(o, value=measured[o["name"]], over=None) for o in objectives],
            "feasible": measured["mass"] <= 0.2, "violated": None if measured["mass"] <= 0.2
            else "mass", "reachable": measured["reachable"]}


def write_report(directory, history, objectives, optimum, baseline, meaning, feasible=True,
                 method="NSGA-II (pagmo2)", pareto=None):
    report = {"study": "toy", "design": "wrist-rehab", "method": method, "seed": 7,
              "evaluations": int(history[-1][0]) if history else 0, "history": history,
              "history_meaning": meaning, "objectives_spec": list(objectives),
              "constraints_spec": [MASS_LIMIT], "feasible": feasible, "mode": "+++",
              "point": "tool", "baseline": baseline,
              "workspace": {"kind": "grid", "spec": "y:-70:80:31,x:-20:30:11", "poses": 341}}
    if optimum is not None:
        report.update({k: optimum[k] for k in ("variables", "choices", "mode", "objectives")})
    if pareto is not None:
        report["pareto"] = pareto
    path = os.path.join(str(directory), "report.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(report, f)
    return path


def quietly(build, *arguments):
    """A figure built with every warning an error: no matplotlib complaints (incompatible
    layouts, singular limits, log axes of non-positive values)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return build(*arguments)


def run_main(*arguments):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return study_plot.main(["study_plot", *[str(a) for a in arguments]])


def read_png(path, min_height=300, min_width=500):
    with open(path, "rb") as f:
        assert f.read(8) == PNG_MAGIC
    image = matplotlib.image.imread(path, format="png")
    assert image.ndim == 3 and image.shape[0] >= min_height and image.shape[1] >= min_width
    assert np.ptp(image[..., :3]) > 0.5  # not a blank canvas
    return image


def texts(figure):
    """Every text of the figure (titles, labels, legends, annotations, tick labels), one string."""
    figure.canvas.draw()
    return " ".join(t.get_text() for t in figure.findobj(matplotlib.text.Text) if t.get_text())


def legend_labels(figure):
    labels = []
    for legend in figure.legends + [a.get_legend() for a in figure.axes if a.get_legend()]:
        labels += [t.get_text() for t in legend.get_texts()]
    return labels


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


# ------------------------------------------------------------------------------------------------
# sweep


def test_a_grid_of_two_variables_is_a_heat_map_with_the_infeasible_cells_hatched(tmp_path):
    designs_csv, sweep_json, feasible = write_sweep(tmp_path, [ALPHA, RADIAL],
                                                    grid_designs([ALPHA, RADIAL], 9), points=9)
    assert 0 < feasible.sum() < len(feasible)
    out = tmp_path / "sweep-temporary"  # no extension: PNG all the same
    assert run_main("sweep", designs_csv, sweep_json, out) == 0
    read_png(out)
    figure = quietly(study_plot.sweep_figure, designs_csv, sweep_json)
    panel = figure.axes[0]
    assert panel.get_xlabel() == "angles.alpha1 (deg)"
    assert panel.get_ylabel() == "proximal.section.radial (mm)"  # m -> mm
    assert panel.get_ylim() == pytest.approx((5.125, 20.875))  # cells around 6 .. 20 mm
    colour_bar = figure.axes[1]
    assert "N m/rad" in colour_bar.get_ylabel() and "log scale" in colour_bar.get_ylabel()
    hatches = {c.get_hatch() for c in panel.collections if isinstance(c, PolyCollection)
               and c.get_hatch()}
    assert {"//", "xx"} <= hatches  # infeasible (mass) and invalid (no value) cells
    invalid = sum(1 for v, _ in grid_designs([ALPHA, RADIAL], 9) if v["angles.alpha1"] > 78)
    labels = legend_labels(figure)
    assert any(label.startswith(f"infeasible ({len(feasible) - feasible.sum() - invalid})") and
               "mass" in label for label in labels), labels
    assert any(label.startswith(f"no value ({invalid})") for label in labels), labels
    assert any(label.startswith("best feasible: ") and "N m/rad" in label for label in labels)
    title = figure._suptitle.get_text()
    assert "sweep 'toy' of wrist-rehab" in title
    assert f"{len(feasible)} designs" in title and f"{feasible.sum()} feasible" in title


def test_a_latin_hypercube_with_two_objectives_and_a_choice_says_nothing_is_feasible(tmp_path):
    choices = [{"key": "actuation", "values": ["base", "middle"]}]
    tight = {"name": "mass", "max": 0.05, "unit": "kg"}  # no design is that light
    designs_csv, sweep_json, feasible = write_sweep(
        tmp_path, [ALPHA, RADIAL, BETA], random_designs([ALPHA, RADIAL, BETA], 60,
                                                        [("base",), ("middle",)]),
        objectives=[STIFFNESS, MASS], constraints=[REACH_LIMIT, tight], choices=choices,
        method="lhs")
    assert feasible.sum() == 0
    assert run_main("sweep", designs_csv, sweep_json, tmp_path / "sweep.png") == 0
    read_png(tmp_path / "sweep.png", min_width=1000)
    figure = quietly(study_plot.sweep_figure, designs_csv, sweep_json)
    variables = figure.axes[0]
    objectives, = [panel for panel in figure.axes
                   if panel.get_title() == "the first two objectives"]
    assert "no design is feasible" in figure._suptitle.get_text()
    assert variables.get_xlabel() == "angles.alpha1 (deg)"
    assert variables.get_ylabel() == "proximal.section.radial (mm)"
    # The design space's bounds are in view (6 .. 20 mm).
    assert variables.get_ylim()[0] <= 6 and variables.get_ylim()[1] >= 20
    assert objectives.get_xscale() == "log"  # the stiffness spans decades
    assert "maximized" in objectives.get_xlabel() and "(kg)" in objectives.get_ylabel()
    text = texts(figure)
    assert "no feasible design" in text
    assert "actuation = base" in text and "actuation = middle" in text
    assert not any("non-dominated" in label for label in legend_labels(figure))
    # Every drawn design is hollow: no face colour.
    for collection in variables.collections:
        if isinstance(collection, PathCollection) and len(collection.get_offsets()):
            assert len(collection.get_facecolors()) == 0 or \
                np.all(collection.get_facecolors()[:, 3] == 0)


def test_the_objective_plane_highlights_the_non_dominated_feasible_designs(tmp_path):
    designs = random_designs([ALPHA, RADIAL], 80)
    designs_csv, sweep_json, feasible = write_sweep(tmp_path, [ALPHA, RADIAL], designs,
                                                    objectives=[STIFFNESS, MASS], method="lhs")
    figure = quietly(study_plot.sweep_figure, designs_csv, sweep_json)
    plane, = [panel for panel in figure.axes if panel.get_title() == "the first two objectives"]
    points = [(model(v)[0]["effective-rot-stiffness:min"], model(v)[0]["mass"])
              for (v, _), ok in zip(designs, feasible) if ok]
    front = [p for p in points if not any(q[0] >= p[0] and q[1] <= p[1] and q != p
                                          for q in points)]
    lines = [line for line in plane.get_lines() if line.get_color() == study_plot.FRONT_COLOUR]
    assert len(lines) == 1 and len(lines[0].get_xdata()) == len(front) >= 2
    assert np.all(np.diff(lines[0].get_xdata()) >= 0)  # joined along the first objective
    assert any(label.startswith(f"non-dominated ({len(front)})")
               for label in legend_labels(figure))
    assert plane.get_xscale() == "log" and plane.get_yscale() == "linear"  # mass never in log
    read_png(_save(figure, tmp_path / "plane.png"), min_width=1000)


def test_one_variable_is_a_curve_per_choice_with_the_infeasible_designs_hollow(tmp_path):
    choices = [{"key": "actuation", "values": ["base", "middle"]}]
    designs = grid_designs([ALPHA], 11, [("base",), ("middle",)])
    designs_csv, sweep_json, feasible = write_sweep(tmp_path, [ALPHA], designs, choices=choices,
                                                    constraints=[REACH_LIMIT], points=11)
    assert 0 < feasible.sum() < len(feasible)
    assert run_main("sweep", designs_csv, sweep_json, tmp_path / "one.png") == 0
    read_png(tmp_path / "one.png")
    figure = quietly(study_plot.sweep_figure, designs_csv, sweep_json)
    panel = figure.axes[0]
    assert panel.get_xlabel() == "angles.alpha1 (deg)"
    assert "N m/rad" in panel.get_ylabel() and panel.get_yscale() == "log"
    curves = [line for line in panel.get_lines() if len(line.get_xdata()) > 1]
    assert len(curves) == 2  # one per actuation
    labels = legend_labels(figure)
    assert any(label.startswith("actuation = base (") for label in labels)
    assert any(label.startswith("actuation = middle (") for label in labels)
    assert any(label.startswith("infeasible (") and "reachable" in label for label in labels)


def test_without_objectives_the_designs_are_coloured_by_feasibility(tmp_path):
    designs_csv, sweep_json, feasible = write_sweep(tmp_path, [ALPHA, RADIAL],
                                                    grid_designs([ALPHA, RADIAL], 6),
                                                    objectives=[], points=6)
    assert run_main("sweep", designs_csv, sweep_json, tmp_path / "feasibility.png") == 0
    read_png(tmp_path / "feasibility.png")
    figure = quietly(study_plot.sweep_figure, designs_csv, sweep_json)
    assert any(label == f"feasible ({feasible.sum()})" for label in legend_labels(figure))
    assert len(figure.axes) == 1  # no colour bar without an objective


def test_an_empty_sweep_draws_a_message(tmp_path):
    designs_csv, sweep_json, _ = write_sweep(tmp_path, [ALPHA, RADIAL], [], points=5)
    assert run_main("sweep", designs_csv, sweep_json, tmp_path / "empty.png") == 0
    assert "no design was evaluated" in texts(quietly(study_plot.sweep_figure, designs_csv,
                                                      sweep_json))


# ------------------------------------------------------------------------------------------------
# convergence


def test_the_convergence_of_one_objective_is_a_step_plot_with_the_base_design(tmp_path):
    history = [[1, None], [2, None], [3, 0.85], [10, 4.3], [40, 7.5], [209, 7.94]]
    baseline = {"objectives": [dict(STIFFNESS, value=2.77)], "feasible": True}
    optimum = {"variables": {}, "choices": {}, "mode": "+++",
               "objectives": [dict(STIFFNESS, value=7.94)]}
    report = write_report(tmp_path, history, [STIFFNESS], optimum, baseline,
                          "[evaluations, best feasible objective]",
                          method="DIRECT-L + COBYLA (NLopt 2.7)")
    assert run_main("convergence", report, tmp_path / "convergence") == 0
    read_png(tmp_path / "convergence")
    figure = quietly(study_plot.convergence_figure, report)
    panel = figure.axes[0]
    assert panel.get_xlabel() == "evaluations"
    assert panel.get_ylabel().replace("\n", " ") == \
        "best feasible objective: effective rotational stiffness, min over the workspace (N m/rad)"
    dashed = [line for line in panel.get_lines() if line.get_linestyle() == "--"]
    assert len(dashed) == 1 and list(dashed[0].get_ydata()) == [2.77, 2.77]
    steps = [line for line in panel.get_lines() if line.get_drawstyle() == "steps-post"]
    assert len(steps) == 1 and steps[0].get_ydata()[-1] == pytest.approx(7.94)
    title = figure._suptitle.get_text()
    assert "DIRECT-L + COBYLA (NLopt 2.7), seed 7" in title and "7.94 N m/rad" in title
    assert "no feasible design yet" in legend_labels(figure)
    assert panel.yaxis.get_offset_text().get_text() == ""


def test_the_convergence_of_two_objectives_counts_the_pareto_front(tmp_path):
    history = [[80, 0], [120, 0], [160, 1], [200, 4], [240, 2], [280, 9]]
    report = write_report(tmp_path, history, [STIFFNESS, MASS], None, None,
                          "[evaluations, designs on the Pareto front]", pareto=9)
    assert run_main("convergence", report, tmp_path / "convergence.png") == 0
    read_png(tmp_path / "convergence.png")
    figure = quietly(study_plot.convergence_figure, report)
    panel = figure.axes[0]
    assert panel.get_ylabel() == "designs on the Pareto front"
    assert not [line for line in panel.get_lines() if line.get_linestyle() == "--"]
    ticks = [t for t in panel.get_yticks() if panel.get_ylim()[0] <= t <= panel.get_ylim()[1]]
    assert all(float(t).is_integer() for t in ticks)
    assert "NSGA-II (pagmo2), seed 7" in figure._suptitle.get_text()
    assert "Pareto front of 9 designs" in figure._suptitle.get_text()


def test_two_objectives_converge_by_the_hypervolume_and_each_objectives_best(tmp_path):
    # Issue 27, item 12: report.json's history [evaluations, front size, hypervolume, best of
    # each objective] is drawn as the hypervolume (which never falls) and a panel per objective,
    # not the front's size (which falls from 9 to 7 here).
    history = [[80, 0, None, None, None], [120, 9, 0.08, 0.077, 0.087],
               [160, 7, 0.086, 0.094, 0.086], [280, 9, 0.10, 0.134, 0.084],
               [400, 12, 0.418, 3.37, 0.064]]
    baseline = {"objectives": [dict(STIFFNESS, value=2.75), dict(MASS, value=0.136)],
                "feasible": False, "violated": "reachable"}
    report = write_report(tmp_path, history, [STIFFNESS, MASS], None, baseline,
                          "[evaluations, designs on the Pareto front, hypervolume, best "
                          "effective-rot-stiffness:min, best mass]", pareto=12)
    assert run_main("convergence", report, tmp_path / "convergence.png") == 0
    read_png(tmp_path / "convergence.png")
    figure = quietly(study_plot.convergence_figure, report)
    volume, stiffness, mass = figure.axes
    steps = [line for line in volume.get_lines() if line.get_drawstyle() == "steps-post"]
    assert len(steps) == 1
    assert list(steps[0].get_ydata()) == [0.08, 0.086, 0.10, 0.418]  # no value before 120
    assert volume.get_ylim()[0] == 0 and volume.get_ylim()[1] >= 0.418
    assert "hypervolume" in volume.get_title() and "reference point 1.1" in volume.get_title()
    assert "front" not in volume.get_ylabel()  # not the front's size
    best = [line for line in stiffness.get_lines() if line.get_drawstyle() == "steps-post"][0]
    assert best.get_ydata()[-1] == pytest.approx(3.37)
    assert stiffness.get_yscale() == "log"  # 0.077 .. 3.37 N m/rad
    low, high = stiffness.get_ylim()
    assert low <= 0.077 and high >= 3.37
    dashed = [line for line in mass.get_lines() if line.get_linestyle() == "--"]
    assert len(dashed) == 1 and dashed[0].get_ydata()[0] == pytest.approx(0.136)
    assert mass.get_ylim()[1] >= 0.136  # the base design's line is inside
    assert "best so far (kg)" in mass.get_ylabel()
    assert "no feasible design yet" in legend_labels(figure)
    assert "base design (infeasible: reachable)" in legend_labels(figure)


def test_a_convergence_without_feasible_design_says_so(tmp_path):
    report = write_report(tmp_path, [[10, None], [20, None]], [STIFFNESS], None,
                          {"objectives": [dict(STIFFNESS, value=2.0)], "feasible": False,
                           "violated": "mass"},
                          "[evaluations, best feasible objective]", feasible=False)
    assert run_main("convergence", report, tmp_path / "none.png") == 0
    figure = quietly(study_plot.convergence_figure, report)
    text = texts(figure)
    assert "no feasible design was found" in text and "no feasible design found" in text
    assert "base design: 2 N m/rad (infeasible: mass)" in legend_labels(figure)


def test_the_base_design_legend_names_every_constraint_it_misses(tmp_path):
    # Issue 27, item 8: report.json's baseline.violations (value and limit of each unmet
    # constraint) reach the legend, in the measures' units.
    baseline = {"objectives": [dict(STIFFNESS, value=2.7501)], "feasible": False,
                "violated": "reachable",
                "violations": [{"constraint": "reachable", "value": 0.6556, "limit": 0.7,
                                "bound": "min", "unit": "-"},
                               {"constraint": "mass", "value": 0.65, "limit": 0.6,
                                "bound": "max", "unit": "kg"}]}
    report = write_report(tmp_path, [[10, 1.0], [20, 1.3]], [STIFFNESS], None, baseline,
                          "[evaluations, best feasible objective]")
    figure = quietly(study_plot.convergence_figure, report)
    assert ("base design: 2.75 N m/rad (infeasible: reachable 0.656 (min 0.7), "
            "mass 0.65 kg (max 0.6 kg))") in legend_labels(figure)


def test_designs_violating_several_constraints_count_for_each(tmp_path):
    # Issue 27, item 9: `violated` lists every unmet constraint, separated by ';'.
    path = tmp_path / "designs.csv"
    with open(path, "w", encoding="utf-8") as f:
        f.write("angles.alpha1,feasible,violated,error\n50,0,mass;reachable,\n"
                "60,0,mass,\n70,1,,\n")
    designs = study_plot.Designs(study_plot.Table(str(path)))
    assert designs.infeasible_label() == "infeasible (2), violated: mass 2, reachable 1"


# ------------------------------------------------------------------------------------------------
# pareto


def write_optimization(directory, with_front=True):
    """report.json, evaluations.csv and pareto.csv of a two-objective optimization; returns the
    paths and the compromise's objective values."""
    choices = [{"key": "actuation", "values": ["base", "middle"]}]
    evaluations = random_designs([ALPHA, RADIAL], 150, [("base",), ("middle",)], seed=5)
    evaluations_csv = os.path.join(str(directory), "evaluations.csv")
    feasible = write_designs(evaluations_csv, [ALPHA, RADIAL], choices, [STIFFNESS, MASS],
                             [MASS_LIMIT], evaluations)
    points = [(model(v, c)[0]["effective-rot-stiffness:min"], model(v, c)[0]["mass"], (v, c))
              for (v, c), ok in zip(evaluations, feasible) if ok]
    front = [p for p in points if not any(q[0] >= p[0] and q[1] <= p[1] and q[:2] != p[:2]
                                          for q in points)] if with_front else []
    pareto_csv = os.path.join(str(directory), "pareto.csv")
    write_designs(pareto_csv, [ALPHA, RADIAL], choices, [STIFFNESS, MASS], [MASS_LIMIT],
                  [p[2] for p in front])
    compromise = front[len(front) // 2] if front else None
    optimum = record(*compromise[2], choice_keys=["actuation"]) if compromise else None
    baseline = record({"angles.alpha1": 50.0, "proximal.section.radial": 0.01}, ("base",),
                      ["actuation"])
    report = write_report(directory, [[150, 0], [300, len(front)]], [STIFFNESS, MASS], optimum,
                          baseline, "[evaluations, designs on the Pareto front]",
                          feasible=bool(front), pareto=len(front))
    return report, evaluations_csv, pareto_csv, front, compromise


def test_the_pareto_front_is_joined_with_the_compromise_starred_and_the_base_marked(tmp_path):
    report, evaluations_csv, pareto_csv, front, compromise = write_optimization(tmp_path)
    assert len(front) >= 3
    out = tmp_path / "pareto-temporary"
    assert run_main("pareto", report, evaluations_csv, pareto_csv, out) == 0
    read_png(out)
    figure = quietly(study_plot.pareto_figure, report, evaluations_csv, pareto_csv)
    overview = figure.axes[0]
    assert overview.get_xscale() == "log"  # the stiffness spans decades
    assert overview.get_yscale() == "linear"
    assert "(N m/rad)" in overview.get_xlabel() and "(kg)" in overview.get_ylabel()
    for panel in figure.axes:
        lines = [line for line in panel.get_lines() if line.get_color() == study_plot.FRONT_COLOUR]
        assert len(lines) == 1 and len(lines[0].get_xdata()) == len(front)
        assert np.all(np.diff(lines[0].get_xdata()) > 0)
        stars = [line for line in panel.get_lines() if line.get_marker() == "*"]
        assert len(stars) == 1
        assert stars[0].get_xdata()[0] == pytest.approx(compromise[0])
        assert stars[0].get_ydata()[0] == pytest.approx(compromise[1])
        assert len([line for line in panel.get_lines() if line.get_marker() == "D"]) == 1
    labels = legend_labels(figure)
    assert f"Pareto front ({len(front)} designs)" in labels
    assert "chosen compromise" in labels
    assert any(label.startswith("base design (") for label in labels)
    assert "chosen compromise" in texts(figure) and "actuation base" in texts(figure) or \
        "actuation middle" in texts(figure)


def test_near_singular_evaluations_set_no_scale_and_are_counted(tmp_path):
    # Issue 27, item 12: designs more than CLIP_RATIO (1e4) times less stiff than the best
    # feasible one (here 1e-9 N m/rad beside about 8) are left off the log axis and counted.
    report, evaluations_csv, pareto_csv, front, _ = write_optimization(tmp_path)
    with open(evaluations_csv, encoding="utf-8") as f:
        lines = f.read().splitlines()
    header = lines[0].split(",")
    column = header.index("effective-rot-stiffness:min")
    singular = []
    for k in (1, 2, 3):  # three evaluations made near-singular
        cells = lines[k].split(",")
        cells[column] = "1e-09"
        singular.append(",".join(cells))
    with open(evaluations_csv, "w", encoding="utf-8") as f:
        f.write("\n".join([lines[0]] + singular + lines[4:]) + "\n")
    figure = quietly(study_plot.pareto_figure, report, evaluations_csv, pareto_csv)
    overview = figure.axes[0]
    best = max(p[0] for p in front)
    low, high = overview.get_xlim()
    # The axis keeps the usable designs (down to best / 1e4, less a log margin) only.
    assert low >= best / study_plot.CLIP_RATIO / 2 and high >= best
    table = study_plot.Designs(study_plot.Table(evaluations_csv), [{"key": "actuation"}])
    stiffness = table.values("effective-rot-stiffness:min")
    defined = np.isfinite(stiffness) & np.isfinite(table.values("mass"))
    off = int((defined & (stiffness < best / study_plot.CLIP_RATIO)).sum())
    assert off >= 3
    assert f"{off} of {int(defined.sum())} evaluations more than 10000 x worse than the best: " \
        "off the scale (near-singular)" in legend_labels(figure)


def test_a_pareto_picture_without_feasible_design_says_so(tmp_path):
    report, evaluations_csv, pareto_csv, front, _ = write_optimization(tmp_path, with_front=False)
    assert front == []
    assert run_main("pareto", report, evaluations_csv, pareto_csv, tmp_path / "none.png") == 0
    read_png(tmp_path / "none.png")
    figure = quietly(study_plot.pareto_figure, report, evaluations_csv, pareto_csv)
    assert "no feasible design: no Pareto front" in texts(figure)
    assert not [line for panel in figure.axes for line in panel.get_lines()
                if line.get_marker() == "*"]


# ------------------------------------------------------------------------------------------------
# compare


def compare_json(directory, designs=("wrist-rehab", "middle-actuated"),
                 modes=("+++", "++-", "+-+", "+--", "-++", "-+-", "--+", "---"),
                 actuations=("base", "middle")):
    """A comparison's JSON: a row per design x mode x actuation; 'middle' actuation of the first
    design reaches no pose (null indices); the rotational stiffness spans decades."""
    rows = []
    for d, design in enumerate(designs):
        for a, actuation in enumerate(actuations):
            for m, mode in enumerate(modes):
                row = {"design": design, "mode": mode, "actuation": actuation,
                       "reachable": 0.0 if d == 0 and a == 1 else 0.6 + 0.1 * d}
                for name, unit, scale in (("effective-rot-stiffness", "N m/rad", 1.0),
                                          ("effective-trans-stiffness", "N/m", 1e3)):
                    low = scale * 10 ** (-(m % 4)) * (100 if d else 1)
                    row[name] = None if row["reachable"] == 0 else {
                        "min": low, "q5": 2 * low, "mean": 5 * scale * (1 + d),
                        "max": 8 * scale * (1 + d), "unit": unit,
                        "worst_pose_zyx_deg": [0.0, 30.0, 25.0]}
                if row["reachable"] == 0:  # issue 27, item 10: out of reach, or all singular
                    row.update(unreachable=1.0 if m % 2 == 0 else 0.6,
                               singular=0.0 if m % 2 == 0 else 0.4)
                rows.append(row)
    meta = {"rows": rows, "quantile": 5.0, "point": "tool", "poses": 341,
            "workspace": "y:-70:80:31,x:-20:30:11",
            "indices": [{"name": "effective-rot-stiffness", "unit": "N m/rad",
                         "larger_is_better": True},
                        {"name": "effective-trans-stiffness", "unit": "N/m",
                         "larger_is_better": True}]}
    path = os.path.join(str(directory), f"compare-{len(rows)}.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(meta, f)
    return path, rows


def test_compare_draws_a_bar_per_row_and_stays_readable_with_32_rows(tmp_path):
    path, rows = compare_json(tmp_path)
    assert len(rows) == 32
    out = tmp_path / "compare-temporary"
    assert run_main("compare", path, out) == 0
    image = read_png(out, min_height=900, min_width=900)
    figure = quietly(study_plot.compare_figure, path)
    rotation, translation = figure.axes
    labels = [t.get_text() for t in rotation.get_yticklabels()]
    assert len(labels) == 32 and labels[0] == "wrist-rehab +++ base (60 %)"
    assert "middle-actuated --- middle (70 %)" in labels
    assert rotation.get_xscale() == "log"  # 1e-3 .. 16 N m/rad
    assert "(N m/rad)" in rotation.get_xlabel() and "(N/mm)" in translation.get_xlabel()
    assert "larger is better" in rotation.get_title()
    null_rows = sum(1 for row in rows if row["effective-rot-stiffness"] is None)
    shown = [t.get_text() for t in rotation.texts]
    assert null_rows == 8 and shown.count("no pose reachable") == 4
    # 0.4 of 341 poses reachable, every one singular (round(136.4)).
    assert shown.count("no usable pose (136 reachable, all singular)") == 4
    assert len(rotation.patches) == 32 - null_rows  # a bar per reachable row
    legend = legend_labels(figure)
    assert "mean" in legend and "5 % quantile" in legend
    # Sized by the row count: the labels do not overlap (at least 12 px a row at 110 dpi).
    rows_height = rotation.get_window_extent().height
    assert rows_height / 32 >= 12
    small, _ = compare_json(tmp_path, designs=("wrist-rehab",), modes=("+++", "---"),
                            actuations=("base",))
    assert quietly(study_plot.compare_figure, small).get_figheight() < figure.get_figheight()
    assert image.shape[0] > 1000


def test_compare_takes_a_linear_scale_for_a_narrow_range(tmp_path):
    path, _ = compare_json(tmp_path, designs=("wrist-rehab",), modes=("+++",),
                           actuations=("base",))
    figure = quietly(study_plot.compare_figure, path)
    assert [panel.get_xscale() for panel in figure.axes] == ["linear", "linear"]
    assert figure.axes[0].get_xlim()[0] == 0.0  # bars from zero on a linear scale
    assert all("e" not in t.get_text() for t in figure.axes[1].get_xticklabels())


def test_compare_clips_a_near_singular_row_and_says_so(tmp_path):
    # Issue 27, item 12: a row whose minimum is 1e-9 N m/rad no longer stretches the log axis
    # over nine decades; its bar ends at the axis with an arrow head, and the legend counts it.
    path, rows = compare_json(tmp_path, modes=("+++", "---"))
    with open(path, encoding="utf-8") as f:
        meta = json.load(f)
    row = next(r for r in meta["rows"] if r["effective-rot-stiffness"] is not None)
    row["effective-rot-stiffness"].update({"min": 1e-9, "q5": 2e-9})
    with open(path, "w", encoding="utf-8") as f:
        json.dump(meta, f)
    figure = quietly(study_plot.compare_figure, path)
    rotation, translation = figure.axes
    best = max(r["effective-rot-stiffness"]["max"] for r in meta["rows"]
               if r["effective-rot-stiffness"] is not None)
    low, _ = rotation.get_xlim()
    assert low >= best / study_plot.CLIP_RATIO / 1.6  # _bar_limits' margin on a log axis
    arrows = [line for line in rotation.get_lines() if line.get_marker() == "<"]
    assert len(arrows) == 1 and arrows[0].get_xdata()[0] == pytest.approx(low)
    assert "1 of 8 rows (effective rotational stiffness) more than 10000 x worse than the " \
        "best: off the scale (near-singular)" in legend_labels(figure)
    # The other index keeps its full range.
    assert not [line for line in translation.get_lines() if line.get_marker() == "<"]
    assert translation.get_xlim()[0] <= 0.1


# ------------------------------------------------------------------------------------------------
# helpers and the command line


def test_units_and_names_follow_the_pictures_rule():
    radial = study_plot.Quantity.variable(RADIAL)
    assert (radial.unit, radial.factor) == ("mm", 1e3)
    assert radial.label() == "proximal.section.radial (mm)"
    assert study_plot.Quantity.variable(ALPHA).label() == "angles.alpha1 (deg)"
    modulus = study_plot.Quantity.variable({"key": "distal.material.E", "unit": "Pa"})
    assert (modulus.unit, modulus.factor) == ("GPa", 1e-9)
    trans = study_plot.Quantity.measure({"name": "effective-trans-stiffness:q5", "unit": "N/m"},
                                        [1e5])
    assert trans.unit == "N/mm" and trans.format(87523.7) == "87.5 N/mm"
    assert trans.text == "effective translational stiffness, 5 % quantile over the workspace"
    clearance = study_plot.Quantity.measure({"name": "clearance:min", "unit": "m"}, [0.004])
    assert clearance.unit == "mm" and clearance.label(width=200) == \
        "clearance between the links of different legs, min over the workspace (mm)"
    assert study_plot.Quantity.measure(MASS).label() == "mass of the links (kg)"
    assert study_plot.Quantity.measure(REACH_LIMIT).label() == \
        "reachable fraction of the workspace"
    assert study_plot.is_logable("effective-rot-stiffness:min")
    assert not study_plot.is_logable("mass") and not study_plot.is_logable("conditioning:min")
    assert study_plot.spans([0.01, 1.0]) and not study_plot.spans([1.0, 20.0])
    assert not study_plot.spans([0.0, 1.0])  # not on a log axis


def test_non_dominated_designs():
    points = np.array([[1.0, 1.0], [2.0, 2.0], [2.0, 1.5], [3.0, 3.0], [0.5, 0.5], [2.0, 1.5]])
    mask = study_plot.non_dominated(points, ["maximize", "minimize"])
    assert list(mask) == [True, False, True, True, True, True]  # ties both stay
    assert list(study_plot.non_dominated(points, ["minimize", "minimize"])) == \
        [False, False, False, False, True, False]


def test_a_failure_is_one_line_on_stderr_and_a_non_zero_status(tmp_path, capsys):
    assert study_plot.main(["study_plot", "sweep", str(tmp_path / "missing.csv"),
                            str(tmp_path / "missing.json"), str(tmp_path / "out.png")]) == 1
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and error.startswith("msa_stiffness.study_plot sweep: ")
    assert not os.path.exists(tmp_path / "out.png")
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"rows": [], "indices": []}))
    assert study_plot.main(["study_plot", "compare", str(bad), str(tmp_path / "out.png")]) == 1
    assert "no index" in capsys.readouterr().err
    assert study_plot.main(["study_plot", "histogram", "x"]) == 2
    assert study_plot.main(["study_plot", "compare", str(bad)]) == 2
    assert "usage" in capsys.readouterr().err


def test_the_module_runs_as_the_program_calls_it(tmp_path):
    """python3 -m msa_stiffness.study_plot with MPLBACKEND=Agg, as `msa-stiffness` runs it, on
    the package found here."""
    path, _ = compare_json(tmp_path, designs=("wrist-rehab",), modes=("+++", "---"))
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(study_plot.__file__)))
    environment = dict(os.environ, PYTHONPATH=package_parent, MPLBACKEND="Agg")
    out = tmp_path / "msa-png-XXXXXX"
    result = subprocess.run([sys.executable, "-m", "msa_stiffness.study_plot", "compare", path,
                             str(out)], capture_output=True, text=True, env=environment,
                            timeout=120)
    assert result.returncode == 0, result.stderr
    read_png(out)
    result = subprocess.run([sys.executable, "-m", "msa_stiffness.study_plot", "compare",
                             str(tmp_path / "missing.json"), str(out)], capture_output=True,
                            text=True, env=environment, timeout=120)
    assert result.returncode == 1
    assert result.stderr.strip().count("\n") == 0 and "missing.json" in result.stderr


def _save(figure, path):
    study_plot.save_png(figure, str(path))
    return str(path)
