"""pip install . --no-build-isolation, with Debian's /usr/bin/python3 (the module is built for
the Python that runs this; Debian packages: python3-pip, python3-setuptools, python3-wheel,
python3-pybind11, cmake, ninja-build and the libraries `make deps` installs).

The C++ core is built by the project's own CMake build, the one `make build` runs: its `_core`
target (python/CMakeLists.txt) has every binding source and finds SuiteSparse's headers where
Debian puts them (/usr/include/suitesparse), so this file lists no source and no include path
that could drift from it. The built module is then copied into the package beside the Python
files of python/msa_stiffness.

MSA_CMAKE_BUILD_DIR=DIR reuses a configured build tree (build/ after `make build`): only `_core`
is brought up to date there (seconds when it already is). Without it, a tree of its own under
build-pip/ (Release, without the program and the tests: a few minutes on two cores the first
time, then incremental).
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    """Builds the `_core` target with CMake and copies the module where setuptools wants it."""

    def run(self):
        for ext in self.extensions:
            self.build_with_cmake(ext)

    def build_with_cmake(self, ext):
        tree = os.environ.get("MSA_CMAKE_BUILD_DIR") or os.path.join(HERE, "build-pip")
        tree = os.path.abspath(tree)
        if not os.path.exists(os.path.join(tree, "CMakeCache.txt")):
            subprocess.run(["cmake", "-S", HERE, "-B", tree, "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release", "-DMSA_BUILD_APPS=OFF",
                            "-DMSA_BUILD_TESTS=OFF", "-DMSA_BUILD_PYTHON=ON",
                            "-DPYTHON_EXECUTABLE=" + sys.executable], check=True)
        subprocess.run(["cmake", "--build", tree, "--target", "_core"], check=True)
        built = glob.glob(os.path.join(tree, "python", "msa_stiffness", "_core*.so"))
        if len(built) != 1:
            raise RuntimeError("expected one _core module in %s/python/msa_stiffness, found %d"
                               % (tree, len(built)))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    name="msa_stiffness",
    version="0.1.0",
    description="MSA stiffness models of parallel manipulators (3-RRR spherical and planar)",
    packages=["msa_stiffness"],
    package_dir={"msa_stiffness": os.path.join("python", "msa_stiffness")},
    ext_modules=[Extension("msa_stiffness._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own staging out of build/, which is `make build`'s CMake tree.
    options={"build": {"build_base": os.path.join("build-pip", "setuptools")}},
    install_requires=["numpy", "matplotlib", "pandas"],
    python_requires=">=3.9",
)
