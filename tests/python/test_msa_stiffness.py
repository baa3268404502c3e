"""Python tests of msa_stiffness, mirroring the C++ ones on the same numbers (run by `make test`)."""
import json
import os
import subprocess

import numpy as np
import pytest

import msa_stiffness as msa

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "examples")
CLI = os.environ.get("MSA_CLI", os.path.join(ROOT, "build", "bin", "msa-stiffness"))


def example(name):
    return msa.Design.from_yaml(os.path.join(EXAMPLES, name + ".yaml"))


def test_convention_check_value():
    # spm-convention.md: Agile Eye at home, mode +++ -> theta = (-90, -90, -90) deg.
    assert np.allclose(msa.ik(example("agile-eye"), (0, 0, 0), "+++"), [-90, -90, -90], atol=1e-6)


def test_stiffness_matches_the_command_line_json():
    design = example("middle-actuated")
    K = msa.stiffness(design, (10, 5, -5))
    out = subprocess.run([CLI, "stiffness", os.path.join(EXAMPLES, "middle-actuated.yaml"),
                          "--orientation", "10,5,-5", "--json"], capture_output=True, text=True,
                         check=True)
    # Same library, same numbers (JSON keeps 17 digits).
    assert np.array_equal(K, np.array(json.loads(out.stdout)["K"]))


def test_stiffness_identities():
    design = example("wrist-rehab")
    K = msa.stiffness(design, (5, -10, 8))
    assert np.allclose(K, K.T, rtol=0, atol=1e-9 * abs(K).max())
    assert np.linalg.eigvalsh(K).min() > 0
    legs = msa.leg_stiffness(design, (5, -10, 8))
    assert len(legs) == 3
    for K_leg, rank in legs:
        assert rank == 4
    # fast and vjm agree with dense (1e-10 and 1e-9 relative, as in the C++ tests).
    for solver, tolerance in (("fast", 1e-10), ("vjm", 1e-9)):
        other = msa.stiffness(design, (5, -10, 8), solver=solver)
        assert abs(other - K).max() <= tolerance * abs(K).max()


def test_deflection_is_the_inverse_stiffness_times_the_wrench():
    design = example("agile-eye")
    wrench = np.array([10, -5, 20, 0.5, -1, 2.0])
    K = msa.stiffness(design, (-20, 10, 15))
    assert np.allclose(msa.deflection(design, (-20, 10, 15), wrench), np.linalg.solve(K, wrench),
                       rtol=1e-10, atol=0)


def test_nonlinear_deflection_limits_and_the_command_line():
    design = example("wrist-rehab")
    # At a tiny load the loaded tangent is K_C and the deflection the linear one (the
    # nonlinear part is 1e-6 of it).
    tiny = msa.nonlinear_deflection(design, (0, 0, 0), [0.001, 0, 0, 0, 0, 0])
    assert tiny["status"] == "converged"
    K = msa.stiffness(design, (0, 0, 0))
    assert abs(tiny["tangent_stiffness"] - K).max() <= 1e-4 * abs(K).max()
    difference = np.linalg.norm(tiny["deflection"] - tiny["linear_deflection"])
    assert difference <= 1e-4 * np.linalg.norm(tiny["linear_deflection"])
    # 10 N sideways at a handle 0.12 m above O: the same numbers as the program's JSON.
    pushed = msa.nonlinear_deflection(design, (0, 0, 0), [10, 0, 0, 0, 1.2, 0], steps=8,
                                      link_segments=2)
    out = subprocess.run(
        [CLI, "deflection", os.path.join(EXAMPLES, "wrist-rehab.yaml"), "--orientation", "0,0,0", "--wrench",
         "10,0,0,0,1.2,0", "--nonlinear", "--steps", "8", "--link-segments", "2", "--json"],
        check=True, capture_output=True, text=True)
    program = json.loads(out.stdout)
    assert np.linalg.norm(pushed["deflection"] - program["deflection"]) <= 1e-12 * np.linalg.norm(
        pushed["deflection"])
    assert len(pushed["steps"]) == 8 and pushed["critical_load_factor"] is None
    with pytest.raises(ValueError, match="steps"):
        msa.nonlinear_deflection(design, (0, 0, 0), [1, 0, 0, 0, 0, 0], steps=0)


def test_forward_kinematics_contains_the_pose():
    design = example("non-symmetric")
    theta = msa.ik(design, (12, -7, 4), "+-+")
    solutions = msa.fk(design, theta)
    assert 1 <= len(solutions) <= 8
    assert any(np.allclose(zyx, (12, -7, 4), atol=1e-7) and mode == "+-+"
               for zyx, mode in solutions)


def test_batch_rows_equal_single_poses():
    design = example("wrist-rehab")
    poses = np.array([[0, 0, 0], [10, 5, -5], [0, 80, 0], [-15, 20, 10]], dtype=float)
    result, arrays = msa.batch(design, poses, threads=2)
    assert list(result["status"]) == ["ok", "ok", "unreachable", "ok"]
    # Status a Categorical comparing with strings, whose codes are the int8 codes of
    # STATUS_NAMES (those of batch --out FILE.npy).
    assert result["status"].cat.codes.dtype == np.int8
    assert list(result["status"].cat.codes) == [0, 0, 1, 0]
    assert list(result["status"] == "ok") == [True, True, False, True]
    assert list(result["status"].cat.categories) == list(msa.STATUS_NAMES)
    assert msa.STATUS_NAMES[:3] == ("ok", "unreachable", "singular")
    # The poses are the frame's first columns; K and theta arrays beside it.
    assert np.array_equal(result[["z", "y", "x"]].to_numpy(), poses)
    assert np.isnan(arrays["K"][2]).all()
    assert np.array_equal(arrays["theta"], result[["theta1", "theta2", "theta3"]].to_numpy(),
                          equal_nan=True)
    for k in (0, 1, 3):
        K = msa.stiffness(design, tuple(poses[k]))
        assert abs(arrays["K"][k] - K).max() <= 1e-10 * abs(K).max()
        assert np.isclose(result["min-rot-stiffness"][k],
                          np.linalg.eigvalsh(K[3:, 3:]).min(), rtol=1e-10)
        # The effective rotational stiffness: under a pure moment, the inverse of the largest
        # eigenvalue of the compliance's rotational block (computed here from K by numpy).
        C = np.linalg.inv(K)
        assert np.isclose(result["effective-rot-stiffness"][k],
                          1 / np.linalg.eigvalsh(C[3:, 3:]).max(), rtol=1e-9)


def test_tool_point_in_python_matches_transport_by_hand():
    design = msa.design(name="tool", angles=dict(alpha1=50, alpha2=90, beta1=0, beta2=90),
                        proximal=dict(radius="150 mm", section=dict(shape="rectangle",
                                      radial="8 mm", normal="20 mm"), material="aluminium-6061"),
                        distal=dict(radius=0.15, section=dict(shape="rectangle", radial=0.008,
                                    normal=0.02), material="aluminium-6061"),
                        actuator=dict(stiffness="50 N m/rad"), tool=dict(point=[0, 0, "80 mm"]))
    assert np.allclose(design.tool_point, (0, 0, 0.08), rtol=1e-15)
    zyx = (10, 20, 5)
    K = msa.stiffness(design, zyx)
    K_tool = msa.stiffness(design, zyx, point="tool")
    # Transport by hand: the point p = Q p_P moves by dp + dphi x p; K_tool = A^-T K A^-1.
    z, y, x = np.radians(zyx)
    rz = np.array([[np.cos(z), -np.sin(z), 0], [np.sin(z), np.cos(z), 0], [0, 0, 1]])
    ry = np.array([[np.cos(y), 0, np.sin(y)], [0, 1, 0], [-np.sin(y), 0, np.cos(y)]])
    rx = np.array([[1, 0, 0], [0, np.cos(x), -np.sin(x)], [0, np.sin(x), np.cos(x)]])
    p = rz @ ry @ rx @ np.array(design.tool_point)
    skew = np.array([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
    A = np.block([[np.eye(3), -skew], [np.zeros((3, 3)), np.eye(3)]])
    Ai = np.linalg.inv(A)
    assert np.allclose(K_tool, Ai.T @ K @ Ai, rtol=1e-10, atol=1e-10 * abs(K).max())
    w = np.array([1.0, -2.0, 0.5, 0.1, 0.0, -0.2])
    assert np.allclose(msa.deflection(design, zyx, w, point="tool"), np.linalg.solve(K_tool, w),
                       rtol=1e-9, atol=1e-15)
    batch, _ = msa.batch(design, np.array([zyx], dtype=float), point="tool")
    C = np.linalg.inv(K_tool)
    assert np.isclose(batch["effective-trans-stiffness"][0],
                      1 / np.linalg.eigvalsh(C[:3, :3]).max(), rtol=1e-9)


def test_map_shape_and_mask():
    design = example("wrist-rehab")
    data = msa.map(design, "y:-60:60:13,x:-20:30:6", index=("min-rot-stiffness",))
    values = data["min-rot-stiffness"]
    assert values.shape == (13, 6)
    assert np.isnan(values[data["status"] != "ok"]).all()
    assert (data["status"] == "ok").sum() > 20  # an empty selection would pass the next line
    assert np.isfinite(values[data["status"] == "ok"]).all()
    assert (data["status"] == "unreachable").any()  # |Y| > 50 deg is out of reach
    assert "wrist" in msa.WRIST_PRESETS


def test_bad_input_raises_value_error_with_the_cli_message(tmp_path):
    path = tmp_path / "bad.yaml"
    text = open(os.path.join(EXAMPLES, "agile-eye.yaml")).read().replace("alpha1: 90", "alpha1: 0")
    path.write_text(text)
    with pytest.raises(ValueError) as error:
        msa.Design.from_yaml(str(path))
    cli = subprocess.run([CLI, "ik", str(path), "--orientation", "0,0,0"], capture_output=True,
                         text=True)
    assert cli.returncode == 2
    assert cli.stderr.strip() == str(error.value)
    assert ":" in str(error.value) and "angles.alpha1" in str(error.value)
    with pytest.raises(ValueError):
        msa.ik(example("agile-eye"), (0, 0, 0), "++")
    with pytest.raises(msa.UnreachableError):
        msa.ik(example("wrist-rehab"), (0, 80, 0))


def test_design_from_keywords_equals_the_file():
    keywords = dict(
        name="kw", legs=3, angles=dict(alpha1=50, alpha2=90, beta1=0, beta2=90),
        proximal=dict(radius=0.15, section=dict(shape="rectangle", radial=0.01, normal=0.01),
                      material=dict(E=2.0e9, nu=0.37)),
        distal=dict(radius=0.15, section=dict(shape="rectangle", radial=0.01, normal=0.01),
                    material=dict(E=2.0e9, nu=0.37)),
        actuator=dict(stiffness=50.0), actuation="base", beam_theory="timoshenko")
    assert np.array_equal(msa.stiffness(msa.design(**keywords), (3, 4, 5)),
                          msa.stiffness(example("wrist-rehab"), (3, 4, 5)))
    with pytest.raises(ValueError, match="<keywords>"):
        msa.design(**{**keywords, "angels": {}})


def test_pictures(tmp_path):
    from msa_stiffness.draw import compare, draw
    design = example("wrist-rehab")
    draw(design, (0, 20, 10), str(tmp_path / "robot.png"))
    compare([design, example("agile-eye")], ["wrist-rehab", "agile-eye"], "y:-30:30:7,x:-10:10:5",
            "min-rot-stiffness", str(tmp_path / "compare.png"))
    for name in ("robot.png", "compare.png"):
        data = (tmp_path / name).read_bytes()
        assert data[1:4] == b"PNG" and len(data) > 10000


def test_leg_geometry_matches_the_convention():
    legs = msa.leg_geometry(example("agile-eye"), (0, 0, 0))
    assert len(legs) == 3
    for leg in legs:
        u, w, v = (np.array(leg[k]) for k in ("u", "w", "v"))
        # Agile Eye: alpha1 = alpha2 = 90 deg, so w is perpendicular to u and to v.
        assert abs(u @ w) < 1e-12 and abs(w @ v) < 1e-12


# Issue 9 (12): bad numbers are ValueError with the command line's message, never a result.
@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf"), 1e300])
def test_non_finite_or_huge_inputs_raise_value_error(bad):
    design = example("wrist-rehab")
    with pytest.raises(ValueError, match="orientation"):
        msa.stiffness(design, (bad, 0, 0))
    with pytest.raises(ValueError, match="orientation"):
        msa.ik(design, (0, bad, 0))
    with pytest.raises(ValueError, match="wrench"):
        msa.deflection(design, (0, 0, 0), (bad, 0, 0, 0, 0, 0))
    with pytest.raises(ValueError, match=r"poses\[1\]"):
        msa.batch(design, np.array([[0.0, 0.0, 0.0], [0.0, bad, 0.0]]))
    with pytest.raises(ValueError, match="wrench"):
        msa.batch(design, np.zeros((2, 3)), wrench=(0, 0, bad, 0, 0, 0))
    with pytest.raises(ValueError, match="theta"):
        msa.fk(design, [bad, 0, 0])
    with pytest.raises(ValueError, match="singularity_threshold"):
        msa.stiffness(design, (0, 0, 0), singularity_threshold=bad)


def test_solver_names_are_checked():
    design = example("wrist-rehab")
    for call in (lambda: msa.batch(design, np.zeros((1, 3)), solver="dnse"),
                 lambda: msa.map(design, "y:-10:10:3", solver="vjm"),
                 lambda: msa.stiffness(design, (0, 0, 0), solver="fastest")):
        with pytest.raises(ValueError, match="solver"):
            call()
    # Both batch solvers give the same statuses and the same K.
    poses = np.array([[0.0, 0.0, 0.0], [10.0, 5.0, -5.0], [0.0, 80.0, 0.0]])
    fast, fast_arrays = msa.batch(design, poses, solver="fast")
    dense, dense_arrays = msa.batch(design, poses, solver="dense")
    assert list(fast["status"]) == list(dense["status"]) == ["ok", "ok", "unreachable"]
    assert np.allclose(fast_arrays["K"][:2], dense_arrays["K"][:2], rtol=0,
                       atol=1e-9 * abs(dense_arrays["K"][0]).max())


def test_statuses_agree_with_the_command_line_at_a_singular_home():
    design = example("middle-actuated")
    result, _ = msa.batch(design, np.zeros((1, 3)))
    assert list(result["status"]) == ["singular"]
    with pytest.raises(RuntimeError):
        msa.stiffness(design, (0, 0, 0))


def test_design_editing_without_text_replacement_round_trips_exactly(tmp_path):
    design = example("non-symmetric")
    tree = design.to_dict()
    again = msa.Design.from_dict(tree)
    assert again.to_dict() == tree
    assert np.array_equal(msa.stiffness(again, (5, 10, -5)), msa.stiffness(design, (5, 10, -5)))
    path = tmp_path / "written.yaml"
    path.write_text(design.to_yaml())
    from_file = msa.Design.from_yaml(str(path))
    assert from_file.to_dict() == tree
    assert np.array_equal(msa.stiffness(from_file, (5, 10, -5)),
                          msa.stiffness(design, (5, 10, -5)))
    # Dotted keys, values with units; the original is unchanged; unknown keys are errors.
    variant = design.replace({"angles.alpha1": 60, "proximal.radius": "160 mm"}, name="variant")
    assert variant.name == "variant" and variant.radii[0] == 0.16
    assert np.isclose(variant.angles_deg["alpha1"], 60, rtol=1e-15)
    assert design.to_dict() == tree
    with pytest.raises(ValueError, match="angles.alpha9"):
        design.replace({"angles.alpha9": 3})
    with pytest.raises(ValueError, match="proximal.radius"):
        design.replace({"proximal.radius": "1 furlong"})


def test_batch_npy_output_is_numpys_structured_array_with_the_csv_columns(tmp_path):
    poses = tmp_path / "poses.csv"
    poses.write_text("id,z,y,x\n7,0,0,0\n8,10,5,-5\n9,0,80,0\n10,-15,20,10\n")
    common = [CLI, "batch", os.path.join(EXAMPLES, "wrist-rehab.yaml"), "--poses", str(poses),
              "--fields", "theta,K,effective-rot-stiffness", "--quiet"]
    subprocess.run(common + ["--out", str(tmp_path / "k.npy")], check=True)
    subprocess.run(common + ["--out", str(tmp_path / "k.csv")], check=True)
    array = np.load(tmp_path / "k.npy")  # numpy alone reads it
    with open(tmp_path / "k.csv") as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f]
    assert list(array.dtype.names) == header
    assert array.shape == (4,)
    assert array["status"].dtype == np.int8
    assert list(array["status"]) == [0, 0, 1, 0]
    assert [msa.STATUS_NAMES[c] for c in array["status"]] == [row[3] for row in rows]
    for record, row in zip(array, rows):
        for name, text in zip(header, row):
            if name == "status":
                continue
            # The CSV holds the shortest exact decimal of each double: equal bit for bit.
            assert (np.isnan(record[name]) and text == "") or record[name] == float(text), name
    bad = tmp_path / "bad.csv"
    bad.write_text("id,z,y,x\nabc,0,0,0\n")
    result = subprocess.run([CLI, "batch", os.path.join(EXAMPLES, "wrist-rehab.yaml"), "--poses",
                             str(bad), "--out", str(tmp_path / "bad.npy")],
                            capture_output=True, text=True)
    assert result.returncode == 2 and "bad.csv:2: column 'id'" in result.stderr, result.stderr
    assert not (tmp_path / "bad.npy").exists()


def test_map_npz_is_read_by_numpy_alone_and_matches_the_csv(tmp_path):
    prefix = str(tmp_path / "m")
    subprocess.run([CLI, "map", os.path.join(EXAMPLES, "wrist-rehab.yaml"), "--grid",
                    "y:-60:60:13,x:-20:30:6", "--index", "effective-rot-stiffness",
                    "--cut", "effective-rot-stiffness:3", "--npz", "--quiet", "--out", prefix],
                   check=True)
    archive = np.load(prefix + ".npz")
    assert sorted(archive.files) == ["at_deg", "effective-rot-stiffness", "status", "x", "y"]
    assert archive["status"].shape == archive["effective-rot-stiffness"].shape == (13, 6)
    assert np.array_equal(archive["y"], np.linspace(-60, 60, 13))
    names = ("ok", "unreachable", "singular", "below-cut")
    with open(prefix + ".csv") as f:
        rows = [line.strip().split(",") for line in f][1:]
    values = archive["effective-rot-stiffness"].ravel()
    for k, row in enumerate(rows):
        assert names[archive["status"].ravel()[k]] == row[3]
        assert (row[4] == "" and np.isnan(values[k])) or values[k] == float(row[4])
    assert {names[c] for c in archive["status"].ravel()} >= {"ok", "unreachable", "below-cut"}


def test_batch_fields_return_only_those_with_the_same_values():
    design = example("wrist-rehab")
    poses = np.array([[0, 0, 0], [10, 5, -5], [0, 80, 0]], dtype=float)
    full, full_arrays = msa.batch(design, poses)
    one, one_arrays = msa.batch(design, poses, fields=("effective-rot-stiffness",))
    assert list(one.columns) == ["z", "y", "x", "status", "effective-rot-stiffness"]
    assert one_arrays == {}
    assert np.array_equal(one["effective-rot-stiffness"], full["effective-rot-stiffness"],
                          equal_nan=True)
    assert list(one["status"]) == list(full["status"])
    # By default: K, theta and the indices computed, no all-NaN column for what was not asked
    # (issue 27, item 14): no deflection without a wrench, none of the large-displacement
    # indices unless named.
    assert set(full_arrays) == {"K", "theta"}
    assert "deflection" not in full.columns and "linear-error" not in full.columns
    for name in full.columns[7:]:
        assert np.isfinite(full[name][0]), name  # the home pose is ok: every column has a value
    loaded, _ = msa.batch(design, poses, wrench=(0, 0, -20, 0, 0, 0))
    assert "deflection" in loaded.columns and "loaded-deflection" not in loaded.columns
    bare, bare_arrays = msa.batch(design, poses, indices=False)
    # indices=False: the stiffness indices are not computed, the singularity measures still are.
    assert list(bare.columns) == ["z", "y", "x", "status", "theta1", "theta2", "theta3",
                                  "serial-singularity", "parallel-singularity"]
    assert set(bare_arrays) == {"K", "theta"}
    with pytest.raises(ValueError, match="fields"):
        msa.batch(design, poses, fields=("stiffnes",))


def test_linear_error_index_is_the_nonlinear_deflections_difference():
    """map(index=('linear-error', 'loaded-deflection')) (docs/model.md, M49): each cell as
    nonlinear_deflection computes it, 1e-12; refused without a nonzero wrench."""
    design = example("wrist-rehab")
    wrench = [3, 0, 0, 0, 0, 0]
    out = msa.map(design, "z:-20:20:2", index=("linear-error", "loaded-deflection"),
                  wrench=wrench, point="tool")
    radius = 0.15  # the design's distal radius
    for k, z in enumerate((-20.0, 20.0)):
        solution = msa.nonlinear_deflection(design, (z, 0, 0), wrench, point="tool")
        d = np.array(solution["deflection"])
        lin = np.array(solution["linear_deflection"])
        d[3:] *= radius
        lin[3:] *= radius
        assert out["linear-error"][k] == pytest.approx(np.linalg.norm(lin - d) / np.linalg.norm(d),
                                                       rel=1e-12)
        assert out["loaded-deflection"][k] == pytest.approx(np.linalg.norm(d[:3]), rel=1e-12)
    with pytest.raises(Exception, match="nonzero"):
        msa.batch(design, [[0, 0, 0]], wrench=[0] * 6, fields=["linear-error"])


def test_a_pose_past_its_limit_point_is_limit_point_with_its_load_limits():
    """20 N down at the default design's handle (issue 27): at 20 deg of extension the structure
    buckles before the load, a limit-point pose (code 4 of STATUS_NAMES, from the library), not
    singular; critical-load and linear-valid-load (docs/model.md, M50, M51) are given there and
    at home, and nonlinear_deflection (ten load steps: another path) carries 1 % below the
    critical load and meets the limit 1 % above it (the map path's bisection: 1e-3 of the
    wrench, 0.02 N)."""
    design = example("wrist-rehab")
    assert msa.STATUS_NAMES[4] == "limit-point" and msa.STATUS_NAMES[5] == "diverged"
    wrench = np.array([0, 0, -20.0, 0, 0, 0])
    poses = [[0, -20, 0], [0, 0, 0]]
    frame, _ = msa.batch(design, poses, wrench=wrench, point="tool",
                         fields=["critical-load", "linear-valid-load", "loaded-deflection"])
    assert list(frame.status) == ["limit-point", "ok"]
    assert frame.status.cat.codes.tolist() == [4, 0]
    assert np.isnan(frame["loaded-deflection"][0]) and frame["loaded-deflection"][1] > 0
    # The flag comes with critical-load though not asked: both limits located, not bounds.
    assert frame["critical-load-bounded"].tolist() == [0, 0]
    for k, zyx in enumerate(poses):
        critical = frame["critical-load"][k]
        assert 0 < frame["linear-valid-load"][k] < critical
        s = critical / 20.0
        below = msa.nonlinear_deflection(design, zyx, 0.99 * s * wrench, point="tool")
        above = msa.nonlinear_deflection(design, zyx, 1.01 * s * wrench, point="tool")
        assert below["critical_load_factor"] is None
        assert above["critical_load_factor"] is not None
    # A wider tolerance trusts the linear model further; a tolerance out of range is refused.
    wider, _ = msa.batch(design, poses[:1], wrench=wrench, point="tool",
                         fields=["linear-valid-load"], linear_tolerance=0.1)
    assert wider["linear-valid-load"][0] > frame["linear-valid-load"][0]
    with pytest.raises(ValueError, match="linear_tolerance"):
        msa.batch(design, poses[:1], wrench=wrench, fields=["linear-valid-load"],
                  linear_tolerance=0.0)


def test_importing_the_package_and_its_pictures_leaves_matplotlibs_backend_alone():
    """Issue 27, item 14: no matplotlib.use("Agg") at import (a user's notebook or GUI keeps its
    backend); the program's drawing entry points (main) choose Agg themselves."""
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(msa.__file__)))
    code = ("import matplotlib, msa_stiffness, msa_stiffness.plot, msa_stiffness.draw, "
            "msa_stiffness.study_plot, msa_stiffness.load_curve\n"
            "print(matplotlib.get_backend())\n"
            "msa_stiffness.study_plot.main(['study_plot'])\n"
            "print(matplotlib.get_backend())\n")
    # svg: a backend that needs no display and is not the Agg a module would force.
    environment = dict(os.environ, PYTHONPATH=package_parent, MPLBACKEND="svg")
    result = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True,
                            env=environment, timeout=120, check=True)
    assert result.stdout.split() == ["svg", "agg"]
