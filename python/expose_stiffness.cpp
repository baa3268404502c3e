// Bindings, stiffness of the spherical robot: stiffness, leg_stiffness, deflection and
// nonlinear_deflection (the other robots' overloads are in <robot>_bindings.cpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/errors.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/spm/vjm.hpp"
#include "msa/sys/text.hpp"

namespace msa::python {
namespace {

// K_C and the legs' stiffness at a pose; `solver` and `threshold` the Python arguments, or
// their defaults (fast, 1e-6) where the function has none.
spm::RobotStiffness spherical_stiffness(const spm::Design& d, const std::array<double, 3>& zyx,
                                        py::handle mode, py::handle solver_arg = py::str("fast"),
                                        py::handle threshold = py::float_(1e-6)) {
  const std::string solver = text_arg("solver", solver_arg, "dense, fast or vjm");
  if (solver == "vjm") {
    return spm::robot_stiffness_vjm(d, orientation(zyx), mode_of(d, mode), threshold_of(threshold));
  }
  const std::optional<engine::Solver> parsed = spm::parse_solver(solver);
  if (!parsed) {
    throw InvalidInput("solver", "dense, fast or vjm", sys::quoted(solver));
  }
  return spm::robot_stiffness(d, orientation(zyx), mode_of(d, mode), *parsed,
                              threshold_of(threshold));
}

}  // namespace

void expose_stiffness(py::module_& m) {
  m.def(
      "stiffness",
      [](const spm::Design& d, const py::object& orientation_arg, const py::object& mode,
         const py::object& solver, const py::object& threshold, const py::object& point) {
        const std::array<double, 3> zyx = zyx_of(orientation_arg);
        const Matrix6d K = spherical_stiffness(d, zyx, mode, solver, threshold).K;
        return matrix(transport_stiffness(K, orientation(zyx) * point_of(d, point)));
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "", py::arg("solver") = "fast",
      py::arg("singularity_threshold") = 1e-6, py::arg("point") = "centre",
      "K_C (6x6 numpy array) at O in the base frame (point='tool': at the design's tool point): "
      "rows (dp_x, dp_y, dp_z, dphi_x, dphi_y, dphi_z), columns (F_x, F_y, F_z, M_x, M_y, M_z), "
      "N/m, N/rad, N m/rad. solver: fast (default), dense (the paper's system) or vjm.");
  m.def(
      "leg_stiffness",
      [](const spm::Design& d, const py::object& zyx, const py::object& mode) {
        py::list out;
        for (const spm::LegStiffness& leg : spherical_stiffness(d, zyx_of(zyx), mode).legs) {
          out.append(py::make_tuple(matrix(leg.K), leg.rank));
        }
        return out;
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "",
      "Each leg's K_Ci at O (6x6) with its rank.");
  m.def(
      "deflection",
      [](const spm::Design& d, const py::object& orientation_arg, const py::object& w,
         const py::object& mode, const py::object& point, const py::object& frame) {
        const std::array<double, 3> zyx = zyx_of(orientation_arg);
        const Matrix3d Q = orientation(zyx);
        const Vector6d wrench = robot::wrench_in_base(wrench_of(w), wrench_frame_of(frame), Q);
        const Matrix6d K = spherical_stiffness(d, zyx, mode).K;
        const Vector6d dt =
            spm::platform_deflection(transport_stiffness(K, Q * point_of(d, point)), wrench);
        return std::vector<double>(dt.data(), dt.data() + 6);
      },
      py::arg("design"), py::arg("orientation"), py::arg("wrench"), py::arg("mode") = "",
      py::arg("point") = "centre", py::arg("wrench_frame") = "base",
      "Deflection (dp in m of the point, dphi in rad, base axes) under the wrench (F in N, M in "
      "N m) applied at O, or at the tool point with point='tool'; the wrench in base axes, or "
      "in the platform's (turning with the pose) with wrench_frame='platform'.");
  m.def(
      "nonlinear_deflection",
      [](const spm::Design& d, const py::object& orientation_arg, const py::object& w,
         const py::object& mode, const py::object& point, const py::object& steps_arg,
         const py::object& segments_arg, const py::object& frame) {
        const int steps = static_cast<int>(whole_arg("steps", steps_arg, 1, engine::kMaxLoadSteps));
        const int link_segments =
            static_cast<int>(whole_arg("link_segments", segments_arg, 1, engine::kMaxLinkSegments));
        const std::array<double, 3> zyx = zyx_of(orientation_arg);
        const Matrix3d Q = orientation(zyx);
        const Vector6d wrench = robot::wrench_in_base(wrench_of(w), wrench_frame_of(frame), Q);
        const spm::RobotStiffness linear = spherical_stiffness(d, zyx, mode);
        spm::RobotStructureOptions options;
        options.link_segments = link_segments;
        options.output_point = point_of(d, point);
        engine::NonlinearOptions solver;
        solver.load_steps = steps;
        const engine::NonlinearSolution s = engine::solve_nonlinear(
            spm::robot_structure(d, Q, linear.theta, options), wrench, solver);
        const auto six = [](const Vector6d& v) {
          return std::vector<double>(v.data(), v.data() + 6);
        };
        static const char* const kStatus[] = {"converged", "limit_point", "diverged"};
        py::dict out;
        out["status"] = kStatus[static_cast<int>(s.status)];
        out["message"] = s.message;
        out["load_factor"] = s.load_factor;
        out["deflection"] = six(s.output_deflection);
        out["linear_deflection"] = six(spm::platform_deflection(
            transport_stiffness(linear.K, Q * point_of(d, point)), wrench));
        out["wrench_base"] = six(wrench);
        out["tangent_stiffness"] =
            s.tangent_stiffness ? py::object(matrix(*s.tangent_stiffness)) : py::object(py::none());
        out["tangent_compliance"] = matrix(s.tangent_compliance);
        out["critical_load_factor"] = s.critical_load_factor
                                          ? py::object(py::float_(*s.critical_load_factor))
                                          : py::object(py::none());
        py::list load_steps;
        for (const engine::LoadStep& step : s.steps) {
          py::dict entry;
          entry["load_factor"] = step.load_factor;
          entry["iterations"] = step.iterations;
          entry["residual"] = step.residual;
          load_steps.append(entry);
        }
        out["steps"] = load_steps;
        return out;
      },
      py::arg("design"), py::arg("orientation"), py::arg("wrench"), py::arg("mode") = "",
      py::arg("point") = "centre", py::arg("steps") = 10, py::arg("link_segments") = 4,
      py::arg("wrench_frame") = "base",
      "Large displacements (docs/model.md, section 8): the wrench (N, N m, a dead load at O or at "
      "the tool point with point='tool'; in base axes, or in the platform's at the pose with "
      "wrench_frame='platform', then fixed in space as the path goes) followed from zero in load "
      "steps of at most 1/`steps` of "
      "it (halved where the path bends), each curved "
      "link in `link_segments` arcs. A dict: status ('converged', 'limit_point' where the "
      "tangent stops being positive definite, or 'diverged'), message, load_factor (of the last "
      "equilibrium), deflection (the point's displacement in m and the rotation vector in rad "
      "there), linear_deflection (as deflection()), tangent_stiffness (6x6 at the point in the "
      "loaded state, None if infinite), tangent_compliance, critical_load_factor (or None), steps "
      "(load_factor, iterations, residual each), wrench_base (the wrench in base axes).");
}

}  // namespace msa::python
