"""Python tests of the planar 3-RRR robot (PlanarDesign) and of the elastic platform, against the
command line's JSON (the same library: equal to the last bit) and the identities of the model."""
import itertools
import json
import os
import subprocess

import numpy as np
import pytest

import msa_stiffness as msa

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "examples")
CLI = os.environ.get("MSA_CLI", os.path.join(ROOT, "build", "bin", "msa-stiffness"))
PLANAR = os.path.join(EXAMPLES, "planar-3rrr.yaml")
POSE = (0.01, -0.005, 5.0)  # m, m, deg


def planar():
    return msa.PlanarDesign.from_yaml(PLANAR)


def cli_json(*arguments):
    out = subprocess.run([CLI, *arguments, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def test_stiffness_equals_the_command_line():
    K = msa.stiffness(planar(), POSE)
    expected = cli_json("stiffness", PLANAR, "--pose", "0.01,-0.005,5")["K"]
    assert np.array_equal(K, np.array(expected))
    dense = msa.stiffness(planar(), POSE, solver="dense")
    # Two solvers, one model: agreement to rounding (the C++ tests bound it by 1e-10).
    assert np.abs(dense - K).max() <= 1e-10 * np.abs(K).max()


def test_stiffness_is_symmetric_positive_definite_with_rank_four_legs():
    K = msa.stiffness(planar(), POSE)
    assert np.allclose(K, K.T, rtol=0, atol=1e-9 * np.abs(K).max())
    assert np.linalg.eigvalsh(K).min() > 0
    legs = msa.leg_stiffness(planar(), POSE)
    assert [rank for _, rank in legs] == [4, 4, 4]
    assert np.allclose(sum(k for k, _ in legs), K, rtol=0, atol=1e-9 * np.abs(K).max())


def test_deflection_solves_the_stiffness_equation():
    wrench = (5.0, -3.0, 2.0, 0.1, -0.2, 0.3)
    dt = msa.deflection(planar(), POSE, wrench)
    K = msa.stiffness(planar(), POSE)
    assert np.allclose(K @ dt, wrench, rtol=0, atol=1e-9 * np.abs(wrench).max())
    expected = cli_json("deflection", PLANAR, "--pose", "0.01,-0.005,5",
                        "--wrench", "5,-3,2,0.1,-0.2,0.3")["deflection"]
    assert np.array_equal(dt, np.array(expected))


def test_ik_and_fk_round_trip_in_every_working_mode():
    design = planar()
    for signs in itertools.product("+-", repeat=3):
        mode = "".join(signs)
        try:
            theta = msa.ik(design, POSE, mode)
        except msa.UnreachableError:
            continue
        solutions = msa.fk(design, theta)
        # The pose is one of the assembly modes, in this working mode (1e-9 m, 1e-7 deg: the
        # forward solver's Newton polish).
        assert any(m == mode and np.allclose(p[:2], POSE[:2], atol=1e-9)
                   and abs(p[2] - POSE[2]) < 1e-7 for p, m in solutions), (mode, solutions)
    assert np.allclose(msa.ik(design, POSE), cli_json("ik", PLANAR, "--pose", "0.01,-0.005,5")["theta_deg"],
                       rtol=0, atol=1e-12)


def test_bad_input_raises_value_errors_and_unreachable_poses_unreachable_error():
    design = planar()
    with pytest.raises(msa.UnreachableError, match="out of reach of leg"):
        msa.stiffness(design, (5.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="pose"):
        msa.stiffness(design, (float("nan"), 0.0, 0.0))
    with pytest.raises(ValueError, match="solver"):
        msa.stiffness(design, POSE, solver="vjm")
    with pytest.raises(ValueError, match="no tool point"):
        msa.deflection(design, POSE, (1, 0, 0, 0, 0, 0), point="tool")
    with pytest.raises(ValueError, match="mode"):
        msa.ik(design, POSE, "+x+")
    with pytest.raises(ValueError):
        msa.PlanarDesign.from_text("robot: planar-3rrr\nname: x\n", "mine.yaml")


def test_the_spherical_functions_still_take_spherical_designs():
    design = msa.Design.from_yaml(os.path.join(EXAMPLES, "wrist-rehab.yaml"))
    assert msa.stiffness(design, (0, 0, 0)).shape == (6, 6)
    with pytest.raises(TypeError):
        msa.leg_geometry(planar(), POSE)


def test_elastic_platform_design_equals_the_command_line():
    path = os.path.join(EXAMPLES, "wrist-rehab-elastic-platform.yaml")
    design = msa.Design.from_yaml(path)
    assert design.to_dict()["platform"]["type"] == "elastic"
    K = msa.stiffness(design, (10, 5, -5))
    assert np.array_equal(K, np.array(cli_json("stiffness", path, "--orientation", "10,5,-5")["K"]))
    # Stiffening the platform's material moves K towards the rigid platform's (M34).
    rigid = msa.stiffness(msa.Design.from_yaml(os.path.join(EXAMPLES, "wrist-rehab.yaml")), (10, 5, -5))
    stiff = design.replace({"platform.material.E": 2e12})
    gap = np.abs(msa.stiffness(stiff, (10, 5, -5)) - rigid).max()
    assert gap < 1e-2 * np.abs(np.abs(K - rigid).max())
