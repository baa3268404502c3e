"""The Python API's argument errors (docs/reliability.md, "Python"): every public callable, every
argument, a set of hostile values. The outcome must be a success, or a TypeError or ValueError
whose one-line message names the argument (or the key) and says what was expected and what was
given; never a RuntimeError, SystemError, KeyError, AttributeError, IndexError, a crash, nor
pybind11's multi-line "incompatible function arguments".

A new function is one row of CASES: its name, the callable, and keyword arguments that succeed.
"""
import math
import os
import re

import numpy as np
import pytest

import msa_stiffness as msa
from msa_stiffness import _core, draw

EXAMPLES = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
WRIST = os.path.join(EXAMPLES, "wrist-rehab.yaml")
PLANAR = os.path.join(EXAMPLES, "planar-3rrr.yaml")
SPHERE = msa.Design.from_yaml(WRIST)
PLANE = msa.PlanarDesign.from_yaml(PLANAR)
POSE = (0.01, -0.005, 5.0)  # the planar robot's, reachable (tests/python/test_planar.py)
DELTA = os.path.join(EXAMPLES, "parallel", "delta.yaml")
PARALLEL = msa.load_design(DELTA)
DELTA_POSE = (0.05, -0.03, -0.5)  # reachable (tests/python/test_parallel.py)
WRENCH = (1.0, 0.0, 2.0, 0.0, 0.1, 0.0)
# The smallest studies that run: 2 designs of 3 poses; 10 evaluations (the least --evaluations).
STUDY = msa.Study.from_text("""design: wrist-rehab.yaml
workspace: {grid: "y:-10:10:3"}
variables: {angles.alpha1: [40, 80]}
objectives: [{maximize: effective-rot-stiffness, over: min}]
sweep: {points: 2}
optimize: {evaluations: 10}
""", "tiny.yaml", EXAMPLES)

NAN, INF = float("nan"), float("inf")
# Wrong types, a str where a sequence is expected, negative, fractional, non-finite and huge
# numbers, None, bools, sequences of the wrong length or with a bad element, odd text, odd dicts.
HOSTILE = [object(), "abc", "", "\0", "\ud800", "x" * 5000, b"abc", -1, 0, 2.5, NAN, INF, -INF,
           2**64, -2**64, 10**400, None, True, False, np.bool_(True), np.float64(NAN),
           np.int64(-1), [], ["abc"], ("x", "y", "z"), (0.0, 0.0), (0.0, 0.0, NAN),
           (0.0, 0.0, "1"), (0.0, 0.0, None), (0.0,) * 7, np.zeros((1, 3)), {"a": 1}, {1: 2},
           {"": 1}, {"name.x": 1}, {"angles.alpha1": object()}, {"angles.alpha1": NAN}, {"x"}]


class Case:
    def __init__(self, name, function, kwargs, located=(), aliases=None):
        """`located`: arguments a file or text is read from; their content errors are
        DesignErrors named by the file or the source (FILE:LINE:COLUMN: key 'a.b': ...).
        `aliases`: another name an argument goes by in messages."""
        self.name, self.function, self.kwargs, self.located = name, function, kwargs, located
        self.aliases = aliases or {}


ORIENTED = dict(design=SPHERE, orientation=(5.0, -10.0, 8.0))
PLACED = dict(design=PLANE, pose=POSE)
CASES = [
    Case("Design.from_yaml", msa.Design.from_yaml, dict(path=WRIST), located=("path",)),
    Case("Design.from_text", msa.Design.from_text, dict(text=SPHERE.to_yaml(), source="d.yaml"),
         located=("text",)),
    Case("Design.from_dict", msa.Design.from_dict, dict(keys=SPHERE.to_dict(), source="<d>"),
         located=("keys",)),
    Case("Design.replace", SPHERE.replace, dict(changes={"angles.alpha1": 60}),
         located=("changes",)),
    Case("Design.replace keywords", SPHERE.replace, dict(name="variant"), located=("name",)),
    Case("design", msa.design, SPHERE.to_dict(), located=tuple(SPHERE.to_dict())),
    Case("PlanarDesign.from_yaml", msa.PlanarDesign.from_yaml, dict(path=PLANAR),
         located=("path",)),
    Case("PlanarDesign.from_text", msa.PlanarDesign.from_text,
         dict(text=PLANE.to_yaml(), source="p.yaml"), located=("text",)),
    Case("parse_grid", msa.parse_grid, dict(spec="y:-10:10:3", design=SPHERE)),
    Case("_core.parse_grid", _core.parse_grid, dict(spec="y:-10:10:3")),
    Case("_core.grid", _core.grid, dict(spec="x:-0.01:0.01:2", at=POSE, planar=True)),
    Case("ik", msa.ik, dict(ORIENTED, mode="+++")),
    Case("_core.ik", _core.ik, dict(ORIENTED, mode="+++")),
    # msa.ik's `orientation` is the planar robot's pose, and named so (its docstring).
    Case("ik planar", msa.ik, dict(design=PLANE, orientation=POSE, mode=""),
         aliases={"orientation": "pose"}),
    Case("_core.ik planar", _core.ik, dict(PLACED, mode="")),
    Case("fk", msa.fk, dict(design=SPHERE, theta=list(msa.ik(SPHERE, (5, -10, 8))))),
    Case("fk planar", msa.fk, dict(design=PLANE, theta=list(msa.ik(PLANE, POSE)))),
    Case("stiffness", msa.stiffness, dict(ORIENTED, mode="", solver="vjm",
                                          singularity_threshold=1e-6, point="tool")),
    Case("stiffness planar", msa.stiffness, dict(PLACED, mode="", solver="dense",
                                                 singularity_threshold=1e-6, point="centre")),
    Case("leg_stiffness", msa.leg_stiffness, dict(ORIENTED, mode="")),
    Case("leg_stiffness planar", msa.leg_stiffness, dict(PLACED, mode="")),
    Case("leg_geometry", msa.leg_geometry, dict(ORIENTED, mode="")),
    Case("deflection", msa.deflection, dict(ORIENTED, wrench=WRENCH, mode="", point="centre",
                                            wrench_frame="platform")),
    Case("_core.deflection planar", _core.deflection, dict(PLACED, wrench=WRENCH, mode="",
                                                           wrench_frame="platform")),
    Case("nonlinear_deflection", msa.nonlinear_deflection,
         dict(ORIENTED, wrench=WRENCH, mode="", point="centre", steps=2, link_segments=1,
              wrench_frame="platform")),
    Case("batch", msa.batch, dict(design=SPHERE, poses=[(0.0, 5.0, -5.0)], mode="", solver="fast",
                                  threads=1, indices=True, wrench=WRENCH,
                                  singularity_threshold=1e-6, point="centre",
                                  fields=("K", "theta", "deflection"), wrench_frame="platform")),
    Case("batch planar", msa.batch, dict(design=PLANE, poses=[POSE], mode="", solver="dense",
                                         threads=1, indices=False, wrench=None,
                                         singularity_threshold=1e-6, point="centre",
                                         fields=None, wrench_frame="platform")),
    Case("map", msa.map, dict(design=SPHERE, grid="y:-10:10:2", at=(1.0, 0.0, 0.0),
                              index=("effective-rot-stiffness",), wrench=None, mode="",
                              threads=1, solver="fast", point="centre",
                              wrench_frame="base")),
    Case("map planar", msa.map, dict(design=PLANE, grid="x:-0.01:0.01:2", at=POSE,
                                     index=("deflection",), wrench=WRENCH, threads=1,
                                     wrench_frame="platform")),
    # The generic parallel robot (tests/python/test_parallel.py); msa.ik's and msa.deflection's
    # `orientation` is its pose.
    Case("ParallelDesign.from_yaml", msa.ParallelDesign.from_yaml, dict(path=DELTA),
         located=("path",)),
    Case("ParallelDesign.from_text", msa.ParallelDesign.from_text,
         dict(text=open(DELTA).read(), source="delta.yaml"), located=("text",)),
    Case("load_design", msa.load_design, dict(path=DELTA), located=("path",)),
    Case("load_parallel_design", msa.load_parallel_design, dict(path=DELTA), located=("path",)),
    Case("ik parallel", msa.ik, dict(design=PARALLEL, orientation=DELTA_POSE, mode=""),
         aliases={"orientation": "pose"}),
    Case("fk parallel", msa.fk,
         dict(design=PARALLEL, theta=list(msa.ik(PARALLEL, DELTA_POSE)["theta"]))),
    Case("stiffness parallel", msa.stiffness, dict(design=PARALLEL, pose=DELTA_POSE, mode="",
                                                   solver="fast", point="centre")),
    Case("deflection parallel", msa.deflection,
         dict(design=PARALLEL, orientation=DELTA_POSE, wrench=WRENCH, mode="", point="centre",
              wrench_frame="platform"), aliases={"orientation": "pose"}),
    Case("mechanism", msa.mechanism, dict(design=PARALLEL, pose=DELTA_POSE)),
    Case("batch parallel", msa.batch,
         dict(design=PARALLEL, poses=[DELTA_POSE], mode="", solver="fast", threads=1,
              indices=True, wrench=WRENCH, singularity_threshold=1e-6, point="centre",
              fields=("K", "theta", "deflection"), linear_tolerance=0.05,
              wrench_frame="platform")),
    Case("map parallel", msa.map, dict(design=PARALLEL, grid="x:-0.01:0.01:2", at=DELTA_POSE,
                                       index=("deflection",), wrench=WRENCH, threads=1,
                                       wrench_frame="platform")),
    Case("_core.grid parallel", _core.grid,
         dict(spec="x:-0.01:0.01:2", at=DELTA_POSE, planar=PARALLEL)),
    Case("status_categorical", msa.status_categorical, dict(codes=[0, 1, 2])),
    Case("Study.from_yaml", msa.Study.from_yaml,
         dict(path=os.path.join(EXAMPLES, "planar-study.yaml")), located=("path",)),
    Case("Study.from_text", msa.Study.from_text,
         dict(text=STUDY.to_yaml(), source="s.yaml", folder=EXAMPLES),
         located=("text", "folder")),
    Case("Study.from_keys", msa.Study.from_keys,
         dict(folder=EXAMPLES, design="wrist-rehab.yaml", workspace={"grid": "y:-10:10:2"},
              sweep={"points": 1}),
         located=("folder", "design", "workspace", "sweep")),
    Case("sweep", msa.sweep, dict(study=STUDY, client=None, threads=1, chunk=None)),
    Case("_core.sweep_csv", _core.sweep_csv, dict(study=STUDY, first=0, last=1, threads=1,
                                                  header=True)),
    Case("optimize", msa.optimize, dict(study=STUDY, threads=1, seed=3, evaluations=10)),
    Case("draw.drawn_radii", draw.drawn_radii, dict(ORIENTED, mode="", force_scale=1e-5,
                                                    moment_scale=None)),
    Case("draw.draw", draw.draw, dict(ORIENTED, out="d.png", mode="", force_scale=None,
                                      moment_scale=0.1)),
    Case("draw.compare", draw.compare, dict(designs=[SPHERE], labels=["a"], grid="y:-10:10:2",
                                            index="effective-rot-stiffness", out="c.png",
                                            at=(0.0, 0.0, 0.0), mode="", log=None, wrench=None,
                                            cmap="viridis", contours=0, wrench_frame="base")),
]
PAIRS = [(case, argument) for case in CASES for argument in case.kwargs]


@pytest.fixture(autouse=True)
def _in_a_scratch_folder(tmp_path, monkeypatch):
    # A hostile `out` such as "abc" is a valid file name: it is written here.
    monkeypatch.chdir(tmp_path)


def complaint(case, argument, value):
    """None if calling case with `argument` = value succeeds or fails as the rule says, else
    what is wrong."""
    try:
        case.function(**dict(case.kwargs, **{argument: value}))
        return None
    except (TypeError, ValueError) as error:
        message = str(error)
        if "\n" in message or len(message) > 600:
            return "not one short line: %r" % message[:300]
        if argument in case.located and isinstance(error, msa.DesignError):
            return None  # named by the file or the source and located there
        names = [argument] + ([case.aliases[argument]] if argument in case.aliases else [])
        if not any(re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(n), message) for n in names):
            return "does not name %r: %r" % (argument, message)
        if "expected" not in message or "got" not in message:
            return "does not say what was expected and given: %r" % message
        return None
    except Exception as error:  # noqa: BLE001: any other type is the failure looked for
        return "%s: %s" % (type(error).__name__, str(error)[:300])


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_the_tables_arguments_succeed(case):
    """The table's own arguments work: a hostile value is the one thing wrong in each call."""
    case.function(**case.kwargs)


@pytest.mark.parametrize("case,argument", PAIRS, ids=["%s-%s" % (c.name, a) for c, a in PAIRS])
def test_hostile_arguments_are_named_errors(case, argument):
    problems = []
    for value in HOSTILE:
        problem = complaint(case, argument, value)
        if problem:
            problems.append("%s=%.40r: %s" % (argument, value, problem))
    assert not problems, "\n".join(problems)


def test_the_guard_fails_on_the_errors_it_is_for():
    """complaint() itself: a KeyError, a RuntimeError, a message not naming the argument or over
    several lines are each found."""
    def raising(error):
        def function(value):
            raise error
        return Case("raising", function, dict(value=0))
    for error in (KeyError("x"), RuntimeError("Unable to cast"), ValueError("got 't'"),
                  TypeError("value: expected\nmany lines, got 1")):
        assert complaint(raising(error), "value", 1) is not None
    assert complaint(raising(ValueError("value: expected one, got 2")), "value", 1) is None


# The audit's cases (issue 26, item 20).

def test_replace_names_a_key_below_a_value():
    with pytest.raises(ValueError, match=r"^changes: .*'name\.x'.*'name' is a value"):
        SPHERE.replace({"name.x": 1})
    with pytest.raises(TypeError, match=r"^changes: .*got 1 \(int\)"):
        SPHERE.replace({1: 1})
    assert SPHERE.replace({"angles.alpha1": 60}).angles_deg["alpha1"] == pytest.approx(60)


def test_fields_given_as_one_string_is_a_type_error_naming_it():
    with pytest.raises(TypeError, match=r"^fields: expected a sequence .*got 'theta' \(str\)$"):
        msa.batch(SPHERE, [(0, 0, 0)], fields="theta")
    frame, arrays = msa.batch(SPHERE, [(0, 0, 0)], fields=("theta",))
    assert list(frame.columns) == ["z", "y", "x", "status", "theta1", "theta2", "theta3"]
    assert set(arrays) == {"theta"}


@pytest.mark.parametrize("keyword,value,error,pattern", [
    ("seed", -1, ValueError, r"^seed: expected a whole number from 0 to 4294967295, got -1$"),
    ("seed", 2**32, ValueError, r"^seed: .*got 4294967296$"),
    ("seed", 2.5, TypeError, r"^seed: .*got 2\.5 \(float\)$"),
    ("seed", True, TypeError, r"^seed: .*got True \(bool\)$"),
    ("evaluations", -1, ValueError, r"^evaluations: expected a whole number from 10 to 100000"),
    ("evaluations", 9, ValueError, r"^evaluations: .*got 9$"),
    ("evaluations", 2.5, TypeError, r"^evaluations: .*got 2\.5 \(float\)$"),
    ("evaluations", math.nan, TypeError, r"^evaluations: .*got nan \(float\)$"),
    ("threads", -1, ValueError, r"^threads: expected a whole number from 0 to 1024, got -1$"),
])
def test_optimize_refuses_seeds_and_budgets_out_of_the_command_lines_range(keyword, value, error,
                                                                           pattern):
    with pytest.raises(error, match=pattern):
        msa.optimize(STUDY, **{keyword: value})


def test_the_ends_of_the_ranges_are_accepted():
    assert msa.optimize(STUDY, seed=4294967295, evaluations=10)["seed"] == 4294967295
    assert msa.optimize(STUDY, seed=np.int64(0), evaluations=np.int64(10))["seed"] == 0


def test_a_path_with_a_nul_is_refused_not_cut():
    # The operating system would see "…wrist-rehab.yaml" and read it.
    with pytest.raises(ValueError, match=r"^path: .*without NUL"):
        msa.Design.from_yaml(WRIST + "\0.bak")


@pytest.mark.parametrize("reader", ["study_plot.read_json", "study_plot.Table",
                                    "plot.read_map"])
@pytest.mark.parametrize("value", [3, None, "", "a\0b"])
def test_the_pictures_readers_take_file_names_only(reader, value):
    # open(3) would read whatever file descriptor 3 is.
    from msa_stiffness import plot, study_plot
    read = {"study_plot.read_json": study_plot.read_json, "study_plot.Table": study_plot.Table,
            "plot.read_map": lambda path: plot.read_map({"grid": [], "indices": []}, path)}[reader]
    with pytest.raises((TypeError, ValueError), match=r"^(path|csv_path): expected a file name"):
        read(value)
