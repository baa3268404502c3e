"""The README's install route (issue 27, item 13): `pip install . --no-build-isolation` builds
the package through the project's CMake build (setup.py's build_ext runs the `_core` target) and
the installed package imports and computes what the build tree's does.

The test reuses the build tree whose package it runs on (MSA_CMAKE_BUILD_DIR: the tree of
PYTHONPATH's msa_stiffness), so that it costs seconds, not the minutes of a fresh CMake build;
a fresh tree is the same CMake build, configured by setup.py with the program and the tests off.
"""
import os
import subprocess
import sys

import numpy as np

import msa_stiffness as msa

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_pip_installs_the_package_built_by_cmake(tmp_path):
    tree = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(msa.__file__))))
    assert os.path.exists(os.path.join(tree, "CMakeCache.txt")), tree  # a CMake tree's package
    target = tmp_path / "site"
    environment = dict(os.environ, MSA_CMAKE_BUILD_DIR=tree)
    result = subprocess.run([sys.executable, "-m", "pip", "install", SOURCE,
                             "--no-build-isolation", "--no-deps", "--no-index", "--quiet",
                             "--target", str(target)], capture_output=True, text=True,
                            env=environment, timeout=600)
    assert result.returncode == 0, result.stderr
    installed = sorted(os.listdir(target / "msa_stiffness"))
    for name in ("__init__.py", "plot.py", "draw.py", "study.py", "study_plot.py"):
        assert name in installed
    assert any(name.startswith("_core") and name.endswith(".so") for name in installed)
    # The installed package, alone on the path (not the build tree's), gives K_C of the
    # spherical robot and of the planar one (its bindings were once left out of setup.py).
    code = ("import sys, msa_stiffness as m\n"
            "assert m.__file__.startswith(sys.argv[1]), m.__file__\n"
            "d = m.Design.from_yaml(sys.argv[2] + '/examples/wrist-rehab.yaml')\n"
            "p = m.PlanarDesign.from_yaml(sys.argv[2] + '/examples/planar-3rrr.yaml')\n"
            "print(repr(m.stiffness(d, (0, 0, 0))[5, 5]), repr(m.stiffness(p, (0, 0, 0))[0, 0]))\n")
    run = subprocess.run([sys.executable, "-c", code, str(target), SOURCE], capture_output=True,
                         text=True, env=dict(os.environ, PYTHONPATH=str(target)), timeout=120,
                         cwd=str(tmp_path))
    assert run.returncode == 0, run.stderr
    spherical, planar = (float(v) for v in run.stdout.split())
    # The same library built once: equal to the last bit.
    assert spherical == msa.stiffness(msa.Design.from_yaml(
        os.path.join(SOURCE, "examples", "wrist-rehab.yaml")), (0, 0, 0))[5, 5]
    assert planar == msa.stiffness(msa.PlanarDesign.from_yaml(
        os.path.join(SOURCE, "examples", "planar-3rrr.yaml")), (0.0, 0.0, 0.0))[0, 0]
    assert np.isfinite(spherical) and spherical > 0
