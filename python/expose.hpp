#pragma once
// The bindings by area (as Pinocchio's expose-*.cpp): python/module.cpp defines the module _core
// and calls each expose_* function below, in an order that matters for overloaded names (pybind11
// tries a function's overloads in the order they were registered: the spherical robot's, then the
// planar robot's, then the parallel robot's, then the one-line TypeError of refuse_other_designs).
// Also the spherical robot's argument conversions that several areas share.

#include <pybind11/pybind11.h>

#include <array>

#include "msa/spm/design.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/types.hpp"

namespace msa::python {

namespace py = pybind11;

void expose_design(py::module_& m);      // expose_design.cpp: Design, load_design
void expose_grids(py::module_& m);       // expose_batch.cpp: parse_grid, WRIST_PRESETS, grid
void expose_kinematics(py::module_& m);  // expose_kinematics.cpp: ik, fk, leg_geometry
void expose_stiffness(py::module_& m);   // expose_stiffness.cpp: stiffness, leg_stiffness,
                                         // deflection, nonlinear_deflection
void expose_batch(py::module_& m);       // expose_batch.cpp: batch, STATUS_NAMES, the index table
void expose_studies(py::module_& m);     // expose_studies.cpp: Study, sweep_csv, optimize
void bind_planar(py::module_& m);        // planar_bindings.cpp: PlanarDesign and its overloads
void bind_parallel(py::module_& m);      // parallel_bindings.cpp: ParallelDesign and its overloads

// The spherical robot's arguments (spherical_arguments.cpp).

/// The orientation argument: Z, Y, X in deg, checked as --orientation is.
std::array<double, 3> zyx_of(py::handle value);

/// Q from Z, Y, X in deg.
Matrix3d orientation(const std::array<double, 3>& zyx_deg);

/// "point": centre (O) or tool (the design's tool point), in the platform frame.
Vector3d point_of(const spm::Design& design, py::handle value);

/// "mode": one + or - per leg, the design's mode when empty.
spm::WorkingMode mode_of(const spm::Design& design, py::handle value);

}  // namespace msa::python
