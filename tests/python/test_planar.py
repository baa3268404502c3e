"""Python tests of the planar 3-RRR robot (PlanarDesign) and of the elastic platform, against the
command line's JSON (the same library: equal to the last bit) and the identities of the model."""
import itertools
import json
import os
import subprocess

import numpy as np
import pytest

import msa_stiffness as msa
from msa_stiffness import plot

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


def test_batch_equals_stiffness_pose_by_pose_and_the_command_line(tmp_path):
    design = planar()
    poses = np.array([[0.01, -0.005, 5.0], [0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [-0.03, 0.02, -12.0]])
    result, arrays = msa.batch(design, poses, wrench=(5.0, -3.0, 2.0, 0.1, -0.2, 0.3))
    assert list(result["status"]) == ["ok", "ok", "unreachable", "ok"]
    assert np.array_equal(result[["x", "y", "phi"]].to_numpy(), poses)
    for k in (0, 1, 3):
        # The same library path: equal to the last bit.
        assert np.array_equal(arrays["K"][k], msa.stiffness(design, tuple(poses[k])))
        dt = msa.deflection(design, tuple(poses[k]), (5.0, -3.0, 2.0, 0.1, -0.2, 0.3))
        assert result["deflection"][k] == pytest.approx(np.linalg.norm(dt[:3]), rel=1e-12)
    assert np.isnan(arrays["K"][2]).all() and np.isnan(arrays["theta"][2]).all()
    assert arrays["theta"].shape == (4, 3)
    # The command line's batch over the same poses.
    path = tmp_path / "poses.csv"
    path.write_text("x,y,phi\n" + "\n".join(",".join(repr(v) for v in row) for row in poses) + "\n")
    out = tmp_path / "out.csv"
    subprocess.run([CLI, "batch", PLANAR, "--poses", str(path), "--out", str(out), "--quiet"],
                   check=True)
    rows = [line.split(",") for line in out.read_text().splitlines()[1:]]
    for k in (0, 1, 3):
        K = np.array([float(v) for v in rows[k][7:43]]).reshape(6, 6)
        assert np.array_equal(K, arrays["K"][k])
    # Threads change nothing.
    _, one = msa.batch(design, poses, threads=1)
    assert np.array_equal(one["K"], arrays["K"], equal_nan=True)
    with pytest.raises(ValueError, match="point"):
        msa.batch(design, poses, point="tool")
    with pytest.raises(ValueError, match="X, Y in m and PHI in deg"):
        msa.batch(design, np.zeros((2, 2)))


def test_map_over_the_plane_is_batch_over_the_grid():
    design = planar()
    data = msa.map(design, "y:-0.05:0.05:5,x:-0.04:0.04:3", at=(0.0, 0.0, 5.0),
                   index=("effective-trans-stiffness", "conditioning"))
    assert [name for name, _ in data["axes"]] == ["y", "x"]
    assert data["effective-trans-stiffness"].shape == (5, 3)
    assert "zyx" not in data
    # Cell (1, 2): y = -0.025, x = 0.04, phi = 5 (the first axis slowest).
    assert tuple(data["cells"][1 * 3 + 2]) == (0.04, -0.025, 5.0)
    single, _ = msa.batch(design, np.array([[0.04, -0.025, 5.0]]))
    assert data["effective-trans-stiffness"][1, 2] == single["effective-trans-stiffness"][0]
    assert 0 < data["conditioning"].min() <= data["conditioning"].max() <= 1
    # The planar axes only; the spherical robot keeps its Euler angles and presets.
    assert [a for a, _ in msa.parse_grid("phi:-10:10:3", design)] == ["phi"]
    with pytest.raises(ValueError, match="AXIS x, y or phi"):
        msa.map(design, "z:-10:10:3")
    assert [a for a, _ in msa.parse_grid("wrist")] == ["y", "x"]


def test_the_map_picture_of_the_plane_has_its_units(tmp_path):
    """`msa-stiffness map` on the planar robot: axes in mm and deg, the fixed coordinate in the
    title, equal scales on a workspace map, K at P."""
    prefix = str(tmp_path / "plane")
    subprocess.run([CLI, "map", PLANAR, "--grid", "y:-0.1:0.1:21,x:-0.1:0.1:21", "--at", "0,0,10",
                    "--index", "effective-trans-stiffness", "--format", "svg", "--out", prefix,
                    "--quiet"], check=True)
    with open(prefix + ".svg", encoding="utf-8") as f:
        svg = f.read()
    # At phi = 10 deg the grid's origin is not home: no marker (issue 27, item 15).
    assert "home (all coordinates 0)" not in svg
    for expected in ("x (mm)", "y (mm)", "phi = 10 deg", "translational stiffness (N/mm)"):
        assert expected in svg, expected
    meta = json.load(open(prefix + ".json", encoding="utf-8"))
    axes, values, status, _ = plot.read_map(meta, prefix + ".csv")
    assert [(name, unit) for name, _, unit in axes] == [("y", "m"), ("x", "m")]
    assert values["effective-trans-stiffness"].shape == (21, 21)
    figure = plot.plot_map(axes, values, status, "t", str(tmp_path / "again.png"))
    panel = figure.axes[0]
    assert panel.get_xlim() == pytest.approx((-105.0, 105.0))  # mm, half a cell beyond the grid
    assert panel.get_aspect() == 1.0
    curve = str(tmp_path / "phi")
    subprocess.run([CLI, "map", PLANAR, "--grid", "phi:-30:30:13", "--at", "0.02,0,0", "--index",
                    "effective-trans-stiffness", "--format", "svg", "--out", curve, "--quiet"],
                   check=True)
    with open(curve + ".svg", encoding="utf-8") as f:
        svg = f.read()
    assert "home (0 deg)" not in svg  # phi = 0 at x = 20 mm is not home
    for expected in ("phi (deg)", "x = 20 mm, y = 0 mm"):
        assert expected in svg, expected


def test_a_design_file_read_by_the_other_robots_reader_names_the_robot():
    with pytest.raises(msa.DesignError, match="key 'robot': expected spherical-3rrr"):
        msa.Design.from_yaml(PLANAR)
    with pytest.raises(msa.DesignError, match="key 'robot': missing required key"):
        msa.PlanarDesign.from_yaml(os.path.join(EXAMPLES, "wrist-rehab.yaml"))


def test_the_home_marker_is_drawn_only_where_the_grid_holds_home(tmp_path, monkeypatch):
    """Issue 27, item 15: a planar map over x, y at phi = 10 deg marked its origin 'home (all
    coordinates 0)', a pose that is not home; the marker needs the fixed coordinates at 0."""
    figures = []
    monkeypatch.setattr(plot, "save", lambda figure, out: figures.append(figure))

    def home_labels(at):
        prefix = str(tmp_path / ("map-" + at.replace(",", "_")))
        subprocess.run([CLI, "map", PLANAR, "--grid", "x:-0.02:0.02:5,y:-0.02:0.02:5", "--at",
                        at, "--index", "effective-trans-stiffness", "--out", prefix],
                       check=True, capture_output=True)
        with open(prefix + ".json", encoding="utf-8") as f:
            assert plot.fixed_coordinates(json.load(f)) == (float(at.split(",")[2]),)
        assert plot.main(["plot", prefix + ".json"]) == 0
        figure = figures.pop()
        labels = [t.get_text() for legend in figure.legends for t in legend.get_texts()]
        crosses = [line for panel in figure.axes for line in panel.get_lines()
                   if line.get_marker() == "+"]
        return [label for label in labels if label.startswith("home")], crosses

    labels, crosses = home_labels("0,0,10")
    assert labels == [] and crosses == []
    labels, crosses = home_labels("0,0,0")
    assert labels == ["home (all coordinates 0)"] and len(crosses) == 1
    assert list(crosses[0].get_xdata()) == [0] and list(crosses[0].get_ydata()) == [0]


def test_pose_coordinates_name_each_robots_batch_columns():
    # One binding per design class (the robot's PoseCoordinates): batch's pose columns follow it.
    design = planar()
    spherical = msa.Design.from_yaml(os.path.join(EXAMPLES, "wrist-rehab.yaml"))
    assert msa._core.pose_coordinates(spherical) == [("z", "deg"), ("y", "deg"), ("x", "deg")]
    assert msa._core.pose_coordinates(design) == [("x", "m"), ("y", "m"), ("phi", "deg")]
    frame, _ = msa.batch(design, [[0.0, 0.0, 0.0], [0.01, -0.02, 5.0]], fields=["theta"])
    assert list(frame.columns[:4]) == ["x", "y", "phi", "status"]
    assert frame["phi"].tolist() == [0.0, 5.0]
    frame, _ = msa.batch(spherical, [[0.0, 10.0, -5.0]], fields=["theta"])
    assert list(frame.columns[:4]) == ["z", "y", "x", "status"]
    assert frame["x"].tolist() == [-5.0]
