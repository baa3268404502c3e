"""The generic parallel robot from Python (robot: parallel, docs/parallel-robot.md): ParallelDesign
and the overloads of ik, fk, stiffness, deflection, mechanism, batch and map on it give what the
command line gives (a separate program: its own reading of the file and its own report of the
structure), and the library's errors."""
import json
import os
import subprocess

import numpy as np
import pytest

import msa_stiffness as msa
from msa_stiffness import _core

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "examples")
CLI = os.environ.get("MSA_CLI", os.path.join(ROOT, "build", "bin", "msa-stiffness"))
HEXAPOD = os.path.join(EXAMPLES, "parallel", "hexapod.yaml")
DELTA = os.path.join(EXAMPLES, "parallel", "delta.yaml")
# One pose off the reference assembly of each (reachable; m and deg, the files' coordinates).
HEXAPOD_POSE = (0.02, 0.01, 0.55, 3.0, -2.0, 5.0)
DELTA_POSE = (0.05, -0.03, -0.5)


def cli(*arguments, check=True):
    return subprocess.run([CLI, *arguments], capture_output=True, text=True, check=check)


def cli_json(*arguments):
    return json.loads(cli(*arguments, "--json").stdout)


def pose_flag(pose):
    return [] if pose is None else ["--pose", ",".join(repr(float(v)) for v in pose)]


def close(actual, expected):
    # The same library computation reached two ways (Python, the program's JSON printed with 17
    # digits): equal to rounding, 1e-12 of the largest entry.
    expected = np.asarray(expected, dtype=float)
    assert np.allclose(actual, expected, rtol=0, atol=1e-12 * np.abs(expected).max())


def test_load_design_dispatches_on_the_robot_key():
    assert isinstance(msa.load_design(HEXAPOD), msa.ParallelDesign)
    assert isinstance(msa.load_design(os.path.join(EXAMPLES, "planar-3rrr.yaml")),
                      msa.PlanarDesign)
    assert isinstance(msa.load_design(os.path.join(EXAMPLES, "wrist-rehab.yaml")), msa.Design)
    assert msa.load_parallel_design(DELTA).name == msa.load_design(DELTA).name


def test_load_design_refuses_an_unknown_robot_located(tmp_path):
    path = tmp_path / "x.yaml"
    path.write_text("name: x\nrobot: scara\n")
    with pytest.raises(msa.DesignError, match=r"x\.yaml:2:8: key 'robot': expected one of "
                                              r"spherical-3rrr, planar-3rrr, parallel, got 'scara'"):
        msa.load_design(path)


def test_the_design_describes_its_coordinates_reference_and_actuators():
    hexapod, delta = msa.load_design(HEXAPOD), msa.load_design(DELTA)
    assert hexapod.coordinates == [("x", "m"), ("y", "m"), ("z", "m"), ("roll", "deg"),
                                   ("pitch", "deg"), ("yaw", "deg")]
    assert _core.pose_coordinates(hexapod) == hexapod.coordinates
    assert hexapod.reference_pose == [0.0, 0.0, 0.5, 0.0, 0.0, 0.0]
    assert len(hexapod.actuators) == 6 and {unit for _, _, unit in hexapod.actuators} == {"m"}
    assert delta.coordinates == [("x", "m"), ("y", "m"), ("z", "m")]
    assert [unit for _, _, unit in delta.actuators] == ["deg"] * 3
    assert delta.mode == "+++" and hexapod.mode == "++++++"
    assert delta.wrench == [10.0, 0.0, -20.0, 0.0, 0.0, 0.0]


@pytest.mark.parametrize("path, pose", [(HEXAPOD, None), (HEXAPOD, HEXAPOD_POSE), (DELTA, None),
                                        (DELTA, DELTA_POSE)])
def test_stiffness_and_ik_equal_the_command_line(path, pose):
    design = msa.load_design(path)
    close(msa.stiffness(design, pose), cli_json("stiffness", path, *pose_flag(pose))["K"])
    assembly = msa.ik(design, pose)
    expected = cli_json("ik", path, *pose_flag(pose))
    assert assembly["actuators"] == expected["actuators"]
    assert assembly["pose"] == expected["pose"] and assembly["mode"] == expected["mode"]
    assert list(assembly["theta"]) == [a["value"] for a in expected["actuators"]]


@pytest.mark.parametrize("path, pose", [(HEXAPOD, HEXAPOD_POSE), (DELTA, None)])
def test_deflection_equals_the_command_lines_structure_solution(path, pose):
    # The program solves the loaded structure (its element forces); Python solves K d = w.
    design = msa.load_design(path)
    expected = cli_json("deflection", path, *pose_flag(pose))["deflection"]
    actual = msa.deflection(design, pose)  # the file's wrench
    assert np.allclose(actual, expected, rtol=0, atol=1e-9 * np.abs(expected).max())
    wrench = [1.0, -2.0, 3.0, 0.1, 0.0, -0.2]
    expected = cli_json("deflection", path, *pose_flag(pose), "--wrench",
                        ",".join(map(str, wrench)), "--wrench-frame", "platform")["deflection"]
    actual = msa.deflection(design, pose, wrench, wrench_frame="platform")
    assert np.allclose(actual, expected, rtol=0, atol=1e-9 * np.abs(expected).max())


def test_the_mechanism_at_a_pose_reads_back_to_the_same_stiffness(tmp_path):
    # An independent path: the mechanism file reader and the structure built from it.
    design = msa.load_design(HEXAPOD)
    text = msa.mechanism(design, HEXAPOD_POSE)
    assert text.startswith("# written by msa-stiffness: the parallel robot at pose (x, y, z, roll")
    path = tmp_path / "at.yaml"
    path.write_text(text)
    K = msa.stiffness(design, HEXAPOD_POSE)
    assert np.allclose(cli_json("stiffness", str(path))["K"], K, rtol=0,
                       atol=1e-9 * np.abs(K).max())


def test_fk_returns_to_the_pose_of_ik():
    design = msa.load_design(HEXAPOD)
    [(pose, mode)] = msa.fk(design, msa.ik(design, HEXAPOD_POSE)["theta"])
    # Newton's tolerance (1e-12 of the size) on lengths, and its angles in deg.
    assert np.allclose(pose, HEXAPOD_POSE, rtol=0, atol=1e-9) and mode == "++++++"


@pytest.mark.parametrize("path, pose, columns, unit", [
    (HEXAPOD, HEXAPOD_POSE, ["x", "y", "z", "roll", "pitch", "yaw"], "m"),
    (DELTA, DELTA_POSE, ["x", "y", "z"], "deg")])
def test_batch_gives_the_files_coordinates_and_the_single_pose_results(path, pose, columns, unit):
    design = msa.load_design(path)
    poses = [design.reference_pose, list(pose)]
    frame, arrays = msa.batch(design, poses, threads=2)
    assert list(frame.columns[:len(columns) + 1]) == columns + ["status"]
    assert list(frame.status) == ["ok", "ok"]
    assert arrays["K"].shape == (2, 6, 6) and arrays["theta"].shape == (2, len(design.actuators))
    assert "conditioning" not in frame.columns  # not computed for this robot (the library's)
    for k, at in enumerate(poses):
        # Another code path: the batch plan and evaluate_batch against the one-pose functions.
        K = msa.stiffness(design, at)
        assert np.allclose(arrays["K"][k], K, rtol=0, atol=1e-10 * np.abs(K).max())
        theta = msa.ik(design, at)["theta"]  # m for the hexapod's prismatic actuators
        assert np.allclose(arrays["theta"][k], theta, rtol=0, atol=1e-12)
        assert [frame["theta%d" % (j + 1)][k] for j in range(len(theta))] == list(arrays["theta"][k])
    assert all(u == unit for _, _, u in design.actuators)


def test_batch_marks_unreachable_poses():
    design = msa.load_design(DELTA)
    frame, arrays = msa.batch(design, [design.reference_pose, (0.0, 0.0, -0.1)], threads=1)
    assert list(frame.status) == ["ok", "unreachable"]
    assert np.isnan(arrays["K"][1]).all() and np.isnan(frame["effective-trans-stiffness"][1])


def test_map_over_the_delta_keeps_the_reference_height():
    design = msa.load_design(DELTA)
    result = msa.map(design, "x:-0.05:0.05:3,y:-0.05:0.05:2", index=("effective-trans-stiffness",),
                     threads=1)
    assert [name for name, _ in result["axes"]] == ["x", "y"] and "zyx" not in result
    assert result["cells"].shape == (6, 3)
    assert np.all(result["cells"][:, 2] == design.reference_pose[2])
    values = result["effective-trans-stiffness"]
    assert values.shape == (3, 2) and np.isfinite(values).all()
    frame, _ = msa.batch(design, result["cells"], fields=("effective-trans-stiffness",))
    assert np.array_equal(values.ravel(), frame["effective-trans-stiffness"].to_numpy())
    assert [axis for axis, _ in msa.parse_grid("z:-0.5:-0.4:3", design)] == ["z"]


def test_unreachable_pose_raises_the_librarys_message():
    design = msa.load_design(DELTA)
    pose = (0.0, 0.0, -0.1)
    message = cli("ik", DELTA, *pose_flag(pose), check=False).stderr.strip()
    assert message.startswith("msa-stiffness: error: the pose (x, y, z) = ")
    for call in (lambda: msa.ik(design, pose), lambda: msa.stiffness(design, pose),
                 lambda: msa.deflection(design, pose), lambda: msa.mechanism(design, pose)):
        with pytest.raises(msa.UnreachableError) as error:
            call()
        assert "msa-stiffness: error: " + str(error.value) == message


@pytest.mark.parametrize("call, pattern", [
    (lambda d: msa.stiffness(d, (0.0, 0.0)),
     r"^pose: expected three finite numbers x, y, z \(m for x, y, z; deg for roll, pitch, yaw\), "
     r"got "),
    (lambda d: msa.stiffness(d, (0.0, 0.0, 2000.0)), r"^pose: expected .*within \+-1000 m.*got 2000"),
    (lambda d: msa.stiffness(d, mode="-++"), r"^mode: expected the reference assembly's working "
                                             r"mode \+\+\+ .*got '-\+\+'$"),
    (lambda d: msa.stiffness(d, point="tool"), r"^point: expected centre \(a parallel design has "
                                               r"no tool point"),
    (lambda d: msa.stiffness(d, solver="dense"), r"^solver: expected fast"),
    (lambda d: msa.fk(d, (1.0, 2.0)), r"^theta: expected 3 finite actuator values"),
    (lambda d: msa.batch(d, [(0.0, 0.0)]), r"^poses: expected an \(N, 3\) array of x, y, z in m "
                                           r"and deg, got an array of shape \(1, 2\)$"),
    (lambda d: msa.batch(d, [(0.0, 0.0, -0.4)], fields=("conditioning",)),
     r"^index: expected an index a parallel design computes \(not conditioning yet\)"),
    (lambda d: msa.map(d, "roll:0:1:2"), r"^grid: expected "),
])
def test_bad_arguments_are_value_errors_naming_them(call, pattern):
    with pytest.raises(ValueError, match=pattern):
        call(msa.load_design(DELTA))


def test_a_design_file_without_a_wrench_needs_one_for_deflection():
    with open(DELTA) as file:
        text = "".join(line for line in file if not line.startswith("wrench:"))
    design = msa.ParallelDesign.from_text(text, "delta without a wrench")
    assert design.wrench is None
    with pytest.raises(ValueError, match=r"^wrench: expected a wrench \(the design file gives "
                                         r"none\), got None$"):
        msa.deflection(design)


def test_other_designs_are_refused_by_the_parallel_functions():
    with pytest.raises(TypeError, match=r"^design: expected a ParallelDesign, got "):
        msa.mechanism(msa.load_design(os.path.join(EXAMPLES, "wrist-rehab.yaml")))
    with pytest.raises(TypeError, match=r"^design: expected a Design, a PlanarDesign or a "
                                        r"ParallelDesign, got 'x' \(str\)$"):
        msa.stiffness("x", (0.0, 0.0, 0.0))


def test_a_parallel_study_gives_its_designs_as_parallel_designs():
    # Before: "TypeError: Unregistered type : msa::study::ParallelStudyDesign" from optimize and
    # Study.bases.
    study = msa.Study.from_yaml(os.path.join(EXAMPLES, "parallel", "delta-study.yaml"))
    [base] = study.bases
    assert isinstance(base, msa.ParallelDesign) and base.name == msa.load_design(DELTA).name
    result = msa.optimize(study, threads=2, evaluations=10)
    best = result["best_design"]
    assert isinstance(best, msa.ParallelDesign) and best.coordinates == base.coordinates
    assert np.all(np.linalg.eigvalsh(msa.stiffness(best)) > 0)
