"""wrench_frame='platform' in every Python function taking a wrench (deflection,
nonlinear_deflection, batch, map; the planar robot's deflection and batch; draw.compare through
map): the wrench given in the platform's axes at a rotated pose is the base-frame wrench rotated
by hand, (Q F; Q M) with Q = Rz(z) Ry(y) Rx(x) built here with numpy (docs/model.md, M22), and
an independent code path computes the reference (the one-pose functions for batch and map)."""
import os

import numpy as np
import pytest

import msa_stiffness as msa
from msa_stiffness import draw

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")
WRIST = msa.Design.from_yaml(os.path.join(EXAMPLES, "wrist-rehab.yaml"))
PLANE = msa.PlanarDesign.from_yaml(os.path.join(EXAMPLES, "planar-3rrr.yaml"))
# A push along the forearm with a twist: force and moment both turn with the platform.
WRENCH = np.array([1.0, -2.0, -10.0, 0.3, 0.5, -0.2])
POSES = [(20.0, -15.0, 10.0), (-30.0, 25.0, 5.0), (10.0, 30.0, -20.0)]


def rotation(z, y, x):
    """Q = Rz(z) Ry(y) Rx(x), angles in deg (the intrinsic Z-Y-X convention of the package)."""
    def about(axis, deg):
        c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        r = np.eye(3)
        r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
        return r
    return about(2, z) @ about(1, y) @ about(0, x)


def in_base(wrench, q):
    return np.concatenate([q @ wrench[:3], q @ wrench[3:]])


# The same numbers in another order of operations (numpy's rotation and the library's): the
# solves are well conditioned (K_C's condition number ~1e4 here), so 1e-10 relative is rounding.
RTOL = 1e-10


def test_deflection_in_platform_axes_is_the_rotated_base_wrench():
    for pose in POSES:
        base = in_base(WRENCH, rotation(*pose))
        platform = msa.deflection(WRIST, pose, WRENCH, point="tool", wrench_frame="platform")
        expected = msa.deflection(WRIST, pose, base, point="tool")
        np.testing.assert_allclose(platform, expected, rtol=RTOL, atol=0)
        # The frame matters at these poses: the base-frame reading of the same numbers differs.
        given = msa.deflection(WRIST, pose, WRENCH, point="tool")
        assert np.linalg.norm(given - expected) > 0.05 * np.linalg.norm(expected)
    # The default is the base's axes, as before.
    np.testing.assert_array_equal(msa.deflection(WRIST, POSES[0], WRENCH, wrench_frame="base"),
                                  msa.deflection(WRIST, POSES[0], WRENCH))


def test_nonlinear_deflection_in_platform_axes_is_the_rotated_base_wrench():
    pose = POSES[0]
    base = in_base(WRENCH, rotation(*pose))
    platform = msa.nonlinear_deflection(WRIST, pose, WRENCH, point="tool", steps=2,
                                        link_segments=2, wrench_frame="platform")
    expected = msa.nonlinear_deflection(WRIST, pose, base, point="tool", steps=2,
                                        link_segments=2)
    assert platform["status"] == expected["status"] == "converged"
    np.testing.assert_allclose(platform["wrench_base"], base, rtol=1e-14, atol=1e-14)
    np.testing.assert_array_equal(expected["wrench_base"], base)
    # Newton stops within its tolerance (1e-10 of the load's residual, M45): the two paths'
    # equilibria agree to that, 1e-8 of the deflection leaves a margin.
    for key in ("deflection", "linear_deflection"):
        np.testing.assert_allclose(platform[key], expected[key], rtol=1e-8,
                                   atol=1e-8 * np.abs(expected[key]).max())


def test_batch_and_map_in_platform_axes_match_each_poses_deflection():
    # Reference: the one-pose deflection (expose_stiffness.cpp's own solve, not the batch kernel) of the
    # wrench rotated by hand with each pose's Q.
    expected = [np.linalg.norm(msa.deflection(WRIST, pose, in_base(WRENCH, rotation(*pose)),
                                              point="tool")[:3]) for pose in POSES]
    frame, _ = msa.batch(WRIST, POSES, wrench=WRENCH, point="tool", fields=("deflection",),
                         threads=1, wrench_frame="platform")
    assert list(frame.status) == ["ok"] * len(POSES)
    np.testing.assert_allclose(frame["deflection"], expected, rtol=RTOL)
    base_frame, _ = msa.batch(WRIST, POSES, wrench=WRENCH, point="tool", fields=("deflection",),
                              threads=1)
    assert not np.allclose(base_frame["deflection"], expected, rtol=0.01)
    # map over a grid through the same point: each cell against its own rotated wrench.
    cells = msa.map(WRIST, "y:-20:20:3", at=(20.0, 0.0, 10.0), index=("deflection",),
                    wrench=WRENCH, point="tool", threads=1, wrench_frame="platform")
    for cell, value in zip(cells["cells"], cells["deflection"].ravel()):
        dp = msa.deflection(WRIST, tuple(cell), in_base(WRENCH, rotation(*cell)), point="tool")
        assert value == pytest.approx(np.linalg.norm(dp[:3]), rel=RTOL)


def test_the_large_displacement_indices_take_the_frame():
    pose = POSES[0]
    frame, _ = msa.batch(WRIST, [pose], wrench=WRENCH, point="tool", threads=1,
                         fields=("loaded-deflection",), wrench_frame="platform")
    path = msa.nonlinear_deflection(WRIST, pose, in_base(WRENCH, rotation(*pose)), point="tool",
                                    steps=2)
    # One Newton path against another with other load steps (batch: 1, here 2): equal to the
    # solver's tolerance (M45), 1e-8 with a margin.
    assert frame["loaded-deflection"][0] == pytest.approx(
        np.linalg.norm(path["deflection"][:3]), rel=1e-8)


def test_planar_deflection_and_batch_turn_the_wrench_by_phi():
    poses = [(0.01, -0.005, 5.0), (0.0, 0.01, -20.0)]
    for pose in poses:
        base = in_base(WRENCH, rotation(pose[2], 0.0, 0.0))
        np.testing.assert_allclose(msa.deflection(PLANE, pose, WRENCH, wrench_frame="platform"),
                                   msa.deflection(PLANE, pose, base), rtol=RTOL, atol=1e-18)
    frame, _ = msa.batch(PLANE, poses, wrench=WRENCH, fields=("deflection",), threads=1,
                         wrench_frame="platform")
    expected = [np.linalg.norm(msa.deflection(PLANE, p, in_base(WRENCH, rotation(p[2], 0, 0)))[:3])
                for p in poses]
    np.testing.assert_allclose(frame["deflection"], expected, rtol=RTOL)


def test_draw_compare_passes_the_frame_to_map_and_says_it(tmp_path, monkeypatch):
    seen, titles = [], []
    original_map, original_save = msa.map, draw.save

    def spy(*args, **kwargs):
        seen.append(kwargs.get("wrench_frame"))
        return original_map(*args, **kwargs)

    def saved(figure, out):
        titles.append(figure._suptitle.get_text())
        return original_save(figure, out)
    monkeypatch.setattr(msa, "map", spy)
    monkeypatch.setattr(draw, "save", saved)
    draw.compare([WRIST], ["a"], "y:-10:10:2", "deflection", str(tmp_path / "c.png"),
                 wrench=(0, 0, -10, 0, 0.5, 0), wrench_frame="platform")
    assert seen == ["platform"]
    # The title names the load and its axes, as the map picture's does (plot.load_text).
    assert titles[0].endswith("\nload F = (0, 0, -10) N, M = (0, 0.5, 0) N m in platform axes")
    draw.compare([WRIST], ["a"], "y:-10:10:2", "effective-rot-stiffness", str(tmp_path / "s.png"))
    assert "load" not in titles[1]


@pytest.mark.parametrize("value", ["tool", "Platform", ""])
def test_another_frame_is_a_value_error_naming_the_argument(value):
    with pytest.raises(ValueError, match=r"^wrench_frame: expected base or platform, got '%s'$"
                       % value):
        msa.batch(WRIST, POSES, wrench=WRENCH, wrench_frame=value)


def test_the_study_key_reads_the_same_names():
    # The study file's wrench_frame and the Python argument share one reader of the names
    # (robot::wrench_frame_named); the study's error is located at the value.
    text = ("design: wrist-rehab.yaml\nworkspace: {grid: \"y:-10:10:3\"}\n"
            "variables: {angles.alpha1: [40, 80]}\n"
            "objectives: [{maximize: effective-rot-stiffness, over: min}]\n"
            "wrench: [0, 0, -10, 0, 0, 0]\nwrench_frame: %s\n")
    assert "wrench_frame: platform" in msa.Study.from_text(text % "platform", "s.yaml",
                                                           EXAMPLES).to_yaml()
    with pytest.raises(msa.DesignError, match=r"^s\.yaml:6:15: key 'wrench_frame': expected base "
                       r"or platform \(the axes of wrench\), got 'hand'$"):
        msa.Study.from_text(text % "hand", "s.yaml", EXAMPLES)
