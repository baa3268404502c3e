// The Python module _core (pybind11): the library's names in snake_case; degrees at this boundary
// like the command line; C++ validation errors become ValueError with the same message,
// unreachable and singular poses RuntimeError subclasses. The bindings are by area in
// expose_*.cpp and by robot family in <robot>_bindings.cpp (expose.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/parallel/design.hpp"
#include "msa/planar/design.hpp"
#include "msa/robot/pose.hpp"
#include "msa/spm/design.hpp"

namespace msa::python {
namespace {

// A design function called with something else than the designs it has overloads for: one
// TypeError naming `design` (pybind11 would list every overload's signature over many lines).
// Registered after the overloads, so it is tried last; a design it accepts reaching it means the
// other arguments do not fit (missing, unknown keywords).
// Which designs a function has overloads for.
enum class Designs { spherical, spherical_planar, all, parallel };

bool accepts(Designs designs, py::handle design) {
  const bool spherical = py::isinstance<spm::Design>(design);
  const bool planar = py::isinstance<planar::Design>(design);
  const bool other = py::isinstance<parallel::Design>(design);
  switch (designs) {
    case Designs::spherical:
      return spherical;
    case Designs::spherical_planar:
      return spherical || planar;
    case Designs::all:
      return spherical || planar || other;
    case Designs::parallel:
      return other;
  }
  return false;
}

const char* expected_designs(Designs designs) {
  switch (designs) {
    case Designs::spherical:
      return "a Design (the spherical robot's)";
    case Designs::spherical_planar:
      return "a Design or a PlanarDesign";
    case Designs::all:
      return "a Design, a PlanarDesign or a ParallelDesign";
    case Designs::parallel:
      return "a ParallelDesign";
  }
  return "";
}

void refuse_other_designs(py::module_& m, const char* function, Designs designs) {
  const std::string name = function;
  m.def(
      function,
      [name, designs](py::object design, const py::args& args, const py::kwargs& kwargs) {
        if (accepts(designs, design)) {
          throw py::type_error(name + "(): the arguments do not fit, got " +
                               given(py::make_tuple(args, kwargs), false) +
                               "; see help(msa_stiffness." + name + ")");
        }
        throw_type_error("design", expected_designs(designs), design);
      },
      py::arg("design"));
}

}  // namespace
}  // namespace msa::python

PYBIND11_MODULE(_core, m) {
  using namespace msa;
  using namespace msa::python;
  m.doc() = "MSA stiffness models of the 3-RRR spherical parallel manipulator (C++ core).";
  py::register_exception<io::DesignFileError>(m, "DesignError", PyExc_ValueError);
  py::register_exception<InvalidInput>(m, "InvalidInputError", PyExc_ValueError);
  py::register_exception<robot::Unreachable>(m, "UnreachableError", PyExc_RuntimeError);
  py::register_exception<SingularConfiguration>(m, "SingularError", PyExc_RuntimeError);

  // The spherical robot's overloads first (expose.hpp: the order is the overloads' order).
  expose_design(m);
  expose_grids(m);
  expose_kinematics(m);
  expose_stiffness(m);
  expose_batch(m);
  expose_studies(m);

  // The planar 3-RRR robot: PlanarDesign and overloads of ik, fk, stiffness, leg_stiffness,
  // deflection and batch on it (planar_bindings.cpp); the generic parallel robot: ParallelDesign,
  // load_design and overloads of ik, fk, stiffness, deflection, mechanism and batch
  // (parallel_bindings.cpp).
  bind_planar(m);
  bind_parallel(m);
  for (const char* function : {"ik", "fk", "stiffness", "deflection", "batch"}) {
    refuse_other_designs(m, function, Designs::all);
  }
  refuse_other_designs(m, "leg_stiffness", Designs::spherical_planar);
  for (const char* function : {"leg_geometry", "nonlinear_deflection"}) {
    refuse_other_designs(m, function, Designs::spherical);
  }
  refuse_other_designs(m, "mechanism", Designs::parallel);
}
