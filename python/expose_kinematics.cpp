// Bindings, kinematics of the spherical robot: ik, fk, leg_geometry (the other robots' overloads
// are in <robot>_bindings.cpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::python {
namespace {

std::vector<double> wrapped_degrees_of(const std::vector<double>& radians) {
  std::vector<double> out;
  for (double a : radians) {
    out.push_back(spm::wrap_angle(a) / kDegree + 0.0);
  }
  return out;
}

}  // namespace

void expose_kinematics(py::module_& m) {
  m.def(
      "ik",
      [](const spm::Design& d, const py::object& zyx, const py::object& mode) {
        return wrapped_degrees_of(spm::checked_inverse_kinematics(d, orientation(zyx_of(zyx)),
                                                                  mode_of(d, mode), 0.0, false)
                                      .theta);
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "",
      "Actuated angles (deg, wrapped to (-180, 180]) for the orientation Z, Y, X (deg) in the "
      "working mode ('+' per leg by default). Raises UnreachableError.");
  m.def(
      "fk",
      [](const spm::Design& d, const py::object& theta_arg) {
        const char* const what = "finite angles in deg, each within +-1e5";
        const std::vector<double> theta_deg = numbers_arg("theta", theta_arg, 0, what);
        require_finite_within("theta", theta_deg.data(), theta_deg.size(), io::kMaxAngleDegrees,
                              what);
        std::vector<double> theta;
        for (double t : theta_deg) {
          theta.push_back(t * kDegree);
        }
        py::list out;
        for (const spm::AssemblyMode& s : spm::forward_kinematics(d, theta)) {
          const Vector3d zyx = spm::zyx_from_orientation(s.Q);
          out.append(
              py::make_tuple(wrapped_degrees_of({zyx(0), zyx(1), zyx(2)}), spm::to_string(s.mode)));
        }
        return out;
      },
      py::arg("design"), py::arg("theta"),
      "All assembly modes for the actuated angles (deg): a list of (orientation Z, Y, X in deg, "
      "working mode).");
  m.def(
      "leg_geometry",
      [](const spm::Design& d, const py::object& zyx, const py::object& mode) {
        const Matrix3d Q = orientation(zyx_of(zyx));
        const spm::InverseKinematics ik =
            spm::checked_inverse_kinematics(d, Q, mode_of(d, mode), 0.0, false);
        py::list legs;
        for (int i = 0; i < d.legs; ++i) {
          const spm::LegGeometry g = spm::leg_geometry(d, i, Q, ik.theta[i]);
          const auto vec = [](const Vector3d& x) { return std::vector<double>{x(0), x(1), x(2)}; };
          py::dict leg;
          leg["u"] = vec(g.u);
          leg["w"] = vec(g.w);
          leg["v"] = vec(g.v);
          leg["actuation"] = spm::to_string(d.actuation[i]);
          legs.append(leg);
        }
        return legs;
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "",
      "Per leg the unit axes u (motor), w (intermediate), v (platform) in the base frame at the "
      "pose, and its actuation.");
}

}  // namespace msa::python
