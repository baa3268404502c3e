// Python bindings of the planar 3-RRR robot (docs/planar-3rrr.md): PlanarDesign, and ik, fk,
// stiffness, leg_stiffness and deflection overloaded on it. Poses are (x, y, phi) in m, m, deg
// as on the command line (--pose X,Y,PHI); K_C is at the platform centre P in the base frame.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bindings_support.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/batch.hpp"
#include "msa/planar/kinematics.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/sys/text.hpp"
#include "pose_batch.hpp"

namespace msa::python {
namespace {

planar::Pose planar_pose_of(py::handle value) {
  const std::array<double, 3> pose =
      three_numbers("pose", value, "three numbers X, Y in m and PHI in deg");
  require_finite_within("pose", pose.data(), 2, planar::kMaxLength,
                        "X, Y finite in m, each within +-1000, and PHI in deg");
  require_finite_within("pose", pose.data() + 2, 1, 1e5,
                        "a finite rotation PHI in deg, within +-1e5");
  return planar::Pose(pose[0], pose[1], pose[2] * kDegree);
}

planar::WorkingMode planar_mode_of(const planar::Design& design, py::handle value) {
  const std::string text = text_arg("mode", value, "three signs + or -, one per leg");
  try {
    return text.empty() ? design.working_mode : planar::parse_working_mode(text);
  } catch (const InvalidInput& error) {  // the library echoes the text as it is: cut it here
    throw InvalidInput("mode", error.expected(), sys::quoted(text));
  }
}

engine::Solver planar_solver_of(py::handle value) {
  const std::string solver = text_arg("solver", value, "dense or fast");
  if (solver == "fast") {
    return engine::Solver::fast;
  }
  if (solver == "dense") {
    return engine::Solver::dense;
  }
  throw InvalidInput("solver", "dense or fast (the planar robot has no VJM model)",
                     sys::quoted(solver));
}

void require_centre(py::handle value) {
  const std::string point = text_arg("point", value, "centre");
  if (point != "centre" && point != "center") {
    throw InvalidInput("point", "centre (a planar-3rrr design has no tool point; loads act at P)",
                       sys::quoted(point));
  }
}

double wrapped_degrees(double radians) {
  return planar::wrap_angle(radians) / kDegree + 0.0;  // + 0.0: no "-0"
}

}  // namespace

void bind_planar(py::module_& m) {
  // planar::Unreachable is robot::Unreachable: module.cpp's UnreachableError already.
  py::class_<planar::Design>(m, "PlanarDesign",
                             "A validated planar 3-RRR design (robot: planar-3rrr; SI inside).")
      .def_static(
          "from_yaml",
          [](const py::object& path) { return io::load_planar_design(path_arg("path", path)); },
          py::arg("path"), "Reads and validates a planar design file (docs/planar-3rrr.md).")
      .def_static(
          "from_text",
          [](const py::object& text, const py::object& source) {
            return io::parse_planar_design(text_arg("text", text), text_arg("source", source));
          },
          py::arg("text"), py::arg("source") = "<text>",
          "Parses planar design text (YAML or JSON); `source` names it in error messages.")
      .def(
          "to_yaml", [](const planar::Design& d) { return io::planar_design_to_yaml(d); },
          "The design as a planar design file that from_text reads back to the same design.")
      .def(
          "_to_json", [](const planar::Design& d) { return io::planar_design_to_json(d); },
          "The design's keys as JSON text (PlanarDesign.to_dict parses it).")
      .def_property_readonly("name", [](const planar::Design& d) { return d.name; })
      .def_property_readonly(
          "working_mode", [](const planar::Design& d) { return planar::to_string(d.working_mode); })
      .def_property_readonly("actuation", [](const planar::Design& d) {
        std::vector<std::string> out;
        for (const planar::Actuation a : d.actuation) {
          out.push_back(planar::to_string(a));
        }
        return out;
      });

  m.def(
      "pose_coordinates",
      [](const planar::Design&) { return coordinates_list(planar::pose_coordinates()); },
      py::arg("design"));
  m.def(
      "ik",
      [](const planar::Design& d, const py::object& pose, const py::object& mode) {
        const planar::InverseKinematics ik =
            planar::checked_inverse_kinematics(d, planar_pose_of(pose), planar_mode_of(d, mode));
        const Vector3d actuated = planar::actuated_angles(d, ik);
        return std::vector<double>{wrapped_degrees(actuated(0)), wrapped_degrees(actuated(1)),
                                   wrapped_degrees(actuated(2))};
      },
      py::arg("design"), py::arg("pose"), py::arg("mode") = "",
      "Planar: the actuated angles (deg, wrapped to (-180, 180]; joint A with base actuation, B "
      "with middle) for the pose (x m, y m, phi deg) in the working mode (the design's by "
      "default). Raises UnreachableError.");
  m.def(
      "fk",
      [](const planar::Design& d, const py::object& theta_arg) {
        const char* const what = "three finite actuated angles in deg, each within +-1e5";
        const std::vector<double> theta_deg = numbers_arg("theta", theta_arg, 3, what);
        require_finite_within("theta", theta_deg.data(), 3, 1e5, what);
        const Vector3d actuated(theta_deg[0] * kDegree, theta_deg[1] * kDegree,
                                theta_deg[2] * kDegree);
        py::list out;
        for (const planar::AssemblyMode& a : planar::forward_kinematics(d, actuated)) {
          out.append(py::make_tuple(
              std::vector<double>{a.pose.x() + 0.0, a.pose.y() + 0.0, wrapped_degrees(a.pose.z())},
              planar::to_string(a.mode)));
        }
        return out;
      },
      py::arg("design"), py::arg("theta"),
      "Planar: every assembly mode for the actuated angles (deg): a list of (pose (x m, y m, phi "
      "deg), working mode).");
  m.def(
      "stiffness",
      [](const planar::Design& d, const py::object& pose, const py::object& mode,
         const py::object& solver, const py::object& threshold, const py::object& point) {
        require_centre(point);
        return matrix(planar::robot_stiffness(d, planar_pose_of(pose), planar_mode_of(d, mode),
                                              planar_solver_of(solver), threshold_of(threshold))
                          .K);
      },
      py::arg("design"), py::arg("pose"), py::arg("mode") = "", py::arg("solver") = "fast",
      py::arg("singularity_threshold") = 1e-6, py::arg("point") = "centre",
      "Planar: K_C (6x6) at the platform centre P in the base frame, rows (dp; dphi), columns "
      "(F; M), N/m, N/rad, N m/rad, for the pose (x m, y m, phi deg).");
  m.def(
      "leg_stiffness",
      [](const planar::Design& d, const py::object& pose, const py::object& mode) {
        py::list out;
        for (const planar::LegStiffness& leg :
             planar::robot_stiffness(d, planar_pose_of(pose), planar_mode_of(d, mode),
                                     engine::Solver::fast, 1e-6)
                 .legs) {
          out.append(py::make_tuple(matrix(leg.K), leg.rank));
        }
        return out;
      },
      py::arg("design"), py::arg("pose"), py::arg("mode") = "",
      "Planar: each leg's K_Ci at P (6x6) with its rank (4 with free passive joints).");
  m.def(
      "deflection",
      [](const planar::Design& d, const py::object& pose, const py::object& w,
         const py::object& mode, const py::object& point, const py::object& frame) {
        require_centre(point);
        const planar::Pose at = planar_pose_of(pose);
        // The platform turns by phi about z: a platform-frame wrench is (Rz F; Rz M) in base axes.
        const Vector6d wrench = robot::wrench_in_base(wrench_of(w), wrench_frame_of(frame),
                                                      planar::platform_rotation(at));
        const Matrix6d K =
            planar::robot_stiffness(d, at, planar_mode_of(d, mode), engine::Solver::fast, 1e-6).K;
        const Vector6d dt = engine::output_deflection(K, wrench);
        return std::vector<double>(dt.data(), dt.data() + 6);
      },
      py::arg("design"), py::arg("pose"), py::arg("wrench"), py::arg("mode") = "",
      py::arg("point") = "centre", py::arg("wrench_frame") = "base",
      "Planar: the deflection of P (dp in m, dphi in rad, base frame) under the wrench (F in N, "
      "M in N m) at P, in base axes or, with wrench_frame='platform', the platform's.");
  m.def(
      "batch",
      [](const planar::Design& d, const py::object& poses, const py::object& mode,
         const py::object& solver, const py::object& threads_arg_, const py::object& indices,
         const py::object& wrench, const py::object& threshold, const py::object& point,
         const py::object& fields, const py::object& frame) {
        require_centre(point);
        const robot::BatchRequest request =
            batch_request(planar_solver_of(solver), indices, wrench, threshold, frame);
        const int threads = threads_arg(threads_arg_);
        const planar::WorkingMode working_mode = planar_mode_of(d, mode);
        return evaluate_pose_batch(
            poses, 3, "X, Y in m and PHI in deg", "three finite numbers X, Y in m and PHI in deg",
            planar::kLegs, request, threads, fields,
            [&](const std::vector<robot::Pose>& written, const robot::BatchRequest& r,
                std::vector<robot::PoseResult>& results) {
              std::vector<planar::Pose> si(written.size());
              for (std::size_t k = 0; k < si.size(); ++k) {
                si[k] = planar::Pose(written[k](0), written[k](1), written[k](2) * kDegree);
              }
              planar::evaluate_batch(d, si, working_mode, r, threads, results);
            });
      },
      py::arg("design"), py::arg("poses"), py::arg("mode") = "", py::arg("solver") = "fast",
      py::arg("threads") = 0, py::arg("indices") = true, py::arg("wrench") = py::none(),
      py::arg("singularity_threshold") = 1e-6, py::arg("point") = "centre",
      py::arg("fields") = py::none(), py::arg("wrench_frame") = "base",
      "Planar: K_C at P and indices for many poses (an (N, 3) array of x m, y m, phi deg), "
      "computed without the GIL on all threads: the dict of the spherical robot's batch.");
}

}  // namespace msa::python
