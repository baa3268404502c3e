"""pip install . --no-build-isolation  (Debian: python3-pip, python3-setuptools, python3-pybind11,
libeigen3-dev, libyaml-cpp-dev): builds the msa_stiffness package, its C++ core compiled from
src/ with the bindings of python/bindings.cpp. `make build` is the other way (build/python)."""
import glob
import os

from pybind11.setup_helpers import Pybind11Extension, build_ext
from setuptools import setup

here = os.path.dirname(os.path.abspath(__file__))
sources = sorted(glob.glob(os.path.join("src", "**", "*.cpp"), recursive=True))
sources.append(os.path.join("python", "bindings.cpp"))

setup(
    name="msa_stiffness",
    version="0.1.0",
    description="MSA stiffness models of parallel manipulators (3-RRR spherical first)",
    packages=["msa_stiffness"],
    package_dir={"msa_stiffness": os.path.join("python", "msa_stiffness")},
    ext_modules=[
        Pybind11Extension(
            "msa_stiffness._core",
            sources,
            include_dirs=["include", "/usr/include/eigen3"],
            libraries=["yaml-cpp"],
            cxx_std=17,
            extra_compile_args=["-O2"],
        )
    ],
    cmdclass={"build_ext": build_ext},
    install_requires=["numpy", "matplotlib"],
    python_requires=">=3.9",
)
