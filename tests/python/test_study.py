"""Design studies from Python: Study, sweep (serially and on a Dask cluster), optimize."""
import os
import pickle
import subprocess

import numpy as np
import pandas as pd
import pytest

import msa_stiffness as msa

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")
CLI = os.environ.get("MSA_CLI", os.path.join(os.path.dirname(__file__), "..", "..", "build", "bin",
                                             "msa-stiffness"))

STUDY = """design: wrist-rehab.yaml
workspace: {grid: "y:-30:30:5,x:-20:20:3"}
mode: any
variables:
  angles.alpha1: [40, 80]
  proximal.section.radial: [6 mm, 20 mm]
choices:
  actuation: [base, middle]
objectives:
  - {maximize: effective-rot-stiffness, over: min}
  - {minimize: mass}
constraints:
  - {index: parallel-singularity, over: min, min: 0.05}
sweep: {method: lhs, samples: 23, seed: 5}
optimize: {evaluations: 200, population: 20, seed: 2}
"""


@pytest.fixture(scope="module")
def study():
    return msa.Study.from_text(STUDY, "study.yaml", EXAMPLES)


def test_sweep_is_the_command_lines_designs_csv(study, tmp_path):
    frame = msa.sweep(study)
    assert list(frame.columns) == study.columns
    assert len(frame) == study.sweep_size == 2 * 23
    assert set(frame["actuation"]) == {"base", "middle"}
    path = tmp_path / "s.yaml"
    path.write_text(STUDY.replace("wrist-rehab.yaml", os.path.join(EXAMPLES, "wrist-rehab.yaml")))
    cli = os.environ.get("MSA_CLI")
    if cli:
        subprocess.run([cli, "sweep", str(path), "--out", str(tmp_path / "out"), "--quiet"],
                       check=True, capture_output=True)
        from_file = pd.read_csv(tmp_path / "out" / "designs.csv", float_precision="round_trip",
                                keep_default_na=False, na_values=[""])
        pd.testing.assert_frame_equal(frame, from_file)


def test_a_dask_cluster_gives_the_serial_result_bit_for_bit(study):
    distributed = pytest.importorskip("distributed")
    serial = msa.sweep(study)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        parallel = msa.sweep(study, client=client, chunk=5)  # 10 tasks over 2 processes
        default_chunks = msa.sweep(study, client=client)
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)
    pd.testing.assert_frame_equal(serial, default_chunks, check_exact=True)
    objective = "effective-rot-stiffness:min"
    assert (serial[objective].fillna(-1).values == parallel[objective].fillna(-1).values).all()


def test_studies_pickle_as_their_self_contained_text(study):
    again = pickle.loads(pickle.dumps(study))
    assert again.to_yaml() == study.to_yaml()
    assert again.sweep_size == study.sweep_size
    pd.testing.assert_frame_equal(msa.sweep(again), msa.sweep(study), check_exact=True)


def test_optimize_is_deterministic_and_reports_its_front(study):
    a = msa.optimize(study, threads=1)
    b = msa.optimize(study, threads=2)
    for key in ("variables", "choices", "mode", "objectives", "constraints", "feasible",
                "evaluations", "seed"):
        assert key in a
        assert a[key] == b[key]
    assert a["feasible"]
    assert isinstance(a["best_design"], msa.Design)
    assert len(a["pareto"]) >= 1
    assert (a["pareto"]["feasible"] == 1).all()
    pd.testing.assert_frame_equal(a["evaluations_table"], b["evaluations_table"], check_exact=True)
    other = msa.optimize(study, seed=7)
    assert other["seed"] == 7
    # The best design is the study's base with the optimum's values.
    d = a["best_design"]
    assert d.angles_deg["alpha1"] == pytest.approx(a["variables"]["angles.alpha1"], rel=1e-12)


def test_studies_from_keywords_and_their_errors():
    s = msa.Study.from_keys(folder=EXAMPLES, design="wrist-rehab.yaml",
                            workspace={"preset": "flexion-extension"},
                            variables={"angles.alpha1": [40, 80]},
                            objectives=[{"maximize": "effective-rot-stiffness", "over": "min"}],
                            sweep={"points": 3})
    frame = msa.sweep(s)
    assert list(frame["angles.alpha1"]) == [40, 60, 80]
    inline = msa.Study.from_keys(design=msa.Design.from_yaml(os.path.join(EXAMPLES,
                                                                          "wrist-rehab.yaml")),
                                 workspace={"grid": "y:-10:10:3"}, sweep={"points": 1})
    assert inline.sweep_size == 1
    with pytest.raises(ValueError, match=r"key 'variables.angles.gamma'"):
        msa.Study.from_keys(folder=EXAMPLES, design="wrist-rehab.yaml",
                            workspace={"preset": "wrist"}, variables={"angles.gamma": [1, 2]})
    with pytest.raises(ValueError, match="chunk"):
        msa.sweep(s, client=object(), chunk=0) if False else msa.study.sweep(s, client=_Fake(),
                                                                             chunk=0)


class _Fake:
    """Stands in for a Client in the argument checks (no task is ever submitted)."""

    def nthreads(self):
        return {"w": 1}

    def map(self, *args, **kwargs):
        raise AssertionError("no task may be submitted")

    def gather(self, *args, **kwargs):
        raise AssertionError("no task may be submitted")


def test_a_planar_study_is_the_command_lines_and_its_optimum_gives_its_objective(tmp_path):
    """The planar 3-RRR's study (examples/planar-study.yaml) from Python: the sweep's rows are
    the command line's designs.csv bit for bit; the optimum is a PlanarDesign in the optimum's
    working mode whose K_C at the weakest pose (x, y in m, phi in deg), solved densely, gives the
    optimum's objective."""
    path = os.path.join(EXAMPLES, "planar-study.yaml")
    planar_study = msa.Study.from_yaml(path)
    rows = msa.sweep(planar_study, threads=2)
    subprocess.run([CLI, "sweep", path, "--out", str(tmp_path / "sweep"), "--quiet"], check=True,
                   capture_output=True)
    expected = pd.read_csv(tmp_path / "sweep" / "designs.csv", float_precision="round_trip",
                           keep_default_na=False, na_values=[""])
    pd.testing.assert_frame_equal(rows, expected, check_exact=True)
    assert {"worst_x", "worst_y", "worst_phi"} <= set(rows.columns)
    assert "worst_z" not in rows.columns
    assert pickle.loads(pickle.dumps(planar_study)).to_yaml() == planar_study.to_yaml()

    # The same study from keywords, its base design given as a PlanarDesign.
    base = msa.PlanarDesign.from_yaml(os.path.join(EXAMPLES, "planar-3rrr.yaml"))
    assert msa.PlanarDesign.from_text(base.to_yaml()).to_dict() == base.to_dict()
    keyed = msa.Study.from_keys(design=base, workspace={"grid": "y:-0.1:0.1:3,x:-0.1:0.1:3"},
                                variables={"proximal.length": ["300 mm", "500 mm"]},
                                objectives=[{"minimize": "mass"}])
    assert keyed.sweep_size == 5

    result = msa.optimize(planar_study, evaluations=300)
    best = result["best_design"]
    assert isinstance(best, msa.PlanarDesign)
    assert best.working_mode == result["mode"]
    assert "worst_pose_zyx_deg" not in result
    K = msa.stiffness(best, result["worst_pose"], solver="dense")
    felt = 1.0 / np.linalg.eigvalsh(np.linalg.inv(K)[:3, :3]).max()
    objective = result["objectives"][0]["value"]
    # The fast kernel of the study and the dense solve agree to ~1e-12 (tests/planar).
    assert felt == pytest.approx(objective, rel=1e-9)
