// Python bindings of the generic parallel robot (`robot: parallel`, docs/parallel-robot.md):
// ParallelDesign, load_parallel_design, load_design (any robot's file by its `robot:` key), and
// ik, fk, stiffness, deflection, mechanism, pose_coordinates and batch overloaded on it. Poses
// are the file's chosen coordinates (m and deg, the order of `pose.coordinates`) as --pose gives
// them, the reference assembly when None; K is at the platform point P in base axes. Everything
// is the library's (msa/parallel/kinematics.hpp, batch.hpp): nothing is computed here.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/constants.hpp"
#include "msa/engine/stiffness_matrix.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/io/parallel_design_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/io/structure_writer.hpp"
#include "msa/parallel/batch.hpp"
#include "msa/parallel/kinematics.hpp"
#include "msa/study/robot.hpp"
#include "msa/sys/text.hpp"
#include "pose_batch.hpp"

namespace msa::python {
namespace {

// The chosen coordinates of the reference assembly (SI).
parallel::Pose parallel_reference_pose(const parallel::PoseSpecification& spec) {
  parallel::Pose pose(static_cast<Eigen::Index>(spec.chosen.size()));
  for (std::size_t k = 0; k < spec.chosen.size(); ++k) {
    pose(static_cast<Eigen::Index>(k)) = spec.reference(static_cast<int>(spec.chosen[k]));
  }
  return pose;
}

std::string parallel_pose_description(const parallel::Design& d) {
  const robot::PoseCoordinates columns = parallel::pose_coordinates(d.pose);
  return std::string(robot::count_word(columns.count)) + " finite numbers " + columns.joined(", ") +
         " (m for x, y, z; deg for roll, pitch, yaw)";
}

// The pose argument as --pose checks it (finite, lengths within +-1000 m, angles within +-1e5
// deg), in SI; None: the reference assembly.
parallel::Pose parallel_pose_of(const parallel::Design& d, py::handle value) {
  if (value.is_none()) {
    return parallel_reference_pose(d.pose);
  }
  const robot::PoseCoordinates columns = parallel::pose_coordinates(d.pose);
  const std::string what = parallel_pose_description(d);
  const std::vector<double> written =
      numbers_arg("pose", value, static_cast<std::size_t>(columns.count), what);
  for (std::size_t k = 0; k < written.size(); ++k) {
    const double limit = parallel::is_angle(d.pose.chosen[k]) ? io::kMaxAngleDegrees : 1000.0;
    require_finite_within("pose", &written[k], 1, limit,
                          (what + ", lengths within +-1000 m, angles within +-1e5 deg").c_str());
  }
  return study::pose_in_si(columns, Eigen::Map<const robot::Pose>(
                                        written.data(), static_cast<Eigen::Index>(written.size())));
}

std::string parallel_reference_mode(const parallel::Design& d) {
  return std::string(d.legs.size(), '+');
}

// "mode": empty or the reference assembly's ("+" per leg), the only one of this first version.
void require_reference_mode(const parallel::Design& d, py::handle value) {
  const std::string mode = text_arg("mode", value, "one + per leg");
  if (!mode.empty() && mode != parallel_reference_mode(d)) {
    throw InvalidInput("mode",
                       "the reference assembly's working mode " + parallel_reference_mode(d) +
                           " (the only one of a parallel design)",
                       sys::quoted(mode));
  }
}

void require_parallel_centre(py::handle value) {
  const std::string point = text_arg("point", value, "centre");
  if (point != "centre" && point != "center") {
    throw InvalidInput("point", "centre (a parallel design has no tool point; loads act at P)",
                       sys::quoted(point));
  }
}

engine::Solver parallel_solver_of(py::handle value) {
  const std::string solver = text_arg("solver", value, "fast");
  if (solver != "fast") {
    throw InvalidInput("solver",
                       "fast (a parallel design's stiffness is the general structure model's)",
                       sys::quoted(solver));
  }
  return engine::Solver::fast;
}

// A value as written: m for lengths, deg for angles; + 0.0: no "-0".
double parallel_as_written(double si, bool angle) {
  return (angle ? si / kDegree : si) + 0.0;
}

// The robot at a pose: the inverse kinematics from the reference assembly (Unreachable).
struct ParallelAt {
  parallel::KinematicModel model;
  parallel::Assembly assembly;
};

ParallelAt parallel_at(const parallel::Design& d, py::handle pose, py::handle mode) {
  require_reference_mode(d, mode);
  const parallel::Pose at = parallel_pose_of(d, pose);
  ParallelAt out{parallel::kinematic_model(d), {}};
  parallel::KinematicsWork work;
  out.assembly = parallel::inverse_kinematics(d, out.model, at, work);
  return out;
}

Matrix6d parallel_stiffness(const parallel::Design& d, const ParallelAt& at) {
  engine::StructureData data;
  return parallel::stiffness_at(d, at.model, at.assembly, data);
}

// The assembly as `ik --json` reports it: the full pose (x_m .. yaw_deg), the working mode and
// each actuator (name, leg, value, unit), with the values also as one array `theta`.
py::dict parallel_assembly_dict(const parallel::Design& d, const parallel::Assembly& a) {
  py::dict pose;
  for (int c = 0; c < parallel::kCoordinateCount; ++c) {
    const auto coordinate = static_cast<parallel::Coordinate>(c);
    const bool angle = parallel::is_angle(coordinate);
    pose[py::str(parallel::to_string(coordinate) + (angle ? "_deg" : "_m"))] =
        parallel_as_written(a.pose(c), angle);
  }
  py::list actuators;
  py::array_t<double> theta(static_cast<py::ssize_t>(d.actuators.size()));
  for (std::size_t k = 0; k < d.actuators.size(); ++k) {
    const parallel::Actuator& actuator = d.actuators[k];
    const double value =
        parallel_as_written(a.actuators(static_cast<Eigen::Index>(k)), !actuator.prismatic);
    py::dict entry;
    entry["name"] = actuator.name;
    entry["leg"] = d.legs[static_cast<std::size_t>(actuator.leg)].name;
    entry["value"] = value;
    entry["unit"] = actuator.prismatic ? "m" : "deg";
    actuators.append(entry);
    theta.mutable_data()[k] = value;
  }
  py::dict out;
  out["pose"] = pose;
  out["mode"] = parallel_reference_mode(d);
  out["actuators"] = actuators;
  out["theta"] = theta;
  return out;
}

std::vector<std::string> parallel_actuator_units(const parallel::Design& d) {
  std::vector<std::string> units;
  for (const parallel::Actuator& actuator : d.actuators) {
    units.emplace_back(actuator.prismatic ? "m" : "deg");
  }
  return units;
}

void bind_parallel_design(py::module_& m) {
  py::class_<parallel::Design>(m, "ParallelDesign",
                               "A validated generic parallel robot (robot: parallel; "
                               "docs/parallel-robot.md; SI inside).")
      .def_static(
          "from_yaml",
          [](const py::object& path) { return io::load_parallel_design(path_arg("path", path)); },
          py::arg("path"), "Reads and validates a parallel design file (docs/parallel-robot.md).")
      .def_static(
          "from_text",
          [](const py::object& text, const py::object& source) {
            return io::parse_parallel_design(text_arg("text", text), text_arg("source", source));
          },
          py::arg("text"), py::arg("source") = "<text>",
          "Parses parallel design text (YAML or JSON); `source` names it in error messages.")
      .def_property_readonly("name", [](const parallel::Design& d) { return d.name; })
      .def_property_readonly("source", [](const parallel::Design& d) { return d.source; })
      .def_property_readonly(
          "coordinates",
          [](const parallel::Design& d) {
            return coordinates_list(parallel::pose_coordinates(d.pose));
          },
          "[(name, unit)] of the pose coordinates (the file's pose.coordinates, m and deg).")
      .def_property_readonly(
          "reference_pose",
          [](const parallel::Design& d) {
            std::vector<double> out;
            const parallel::Pose pose = parallel_reference_pose(d.pose);
            for (std::size_t k = 0; k < d.pose.chosen.size(); ++k) {
              out.push_back(parallel_as_written(pose(static_cast<Eigen::Index>(k)),
                                                parallel::is_angle(d.pose.chosen[k])));
            }
            return out;
          },
          "The pose coordinates of the reference assembly (m and deg): the pose when none is "
          "given.")
      .def_property_readonly(
          "legs",
          [](const parallel::Design& d) {
            std::vector<std::string> names;
            for (const parallel::Leg& leg : d.legs) {
              names.push_back(leg.name);
            }
            return names;
          },
          "The legs' names, in the file's order (copies expanded).")
      .def_property_readonly(
          "actuators",
          [](const parallel::Design& d) {
            py::list out;
            for (const parallel::Actuator& a : d.actuators) {
              out.append(py::make_tuple(a.name, d.legs[static_cast<std::size_t>(a.leg)].name,
                                        a.prismatic ? "m" : "deg"));
            }
            return out;
          },
          "[(name, leg, unit)] of the actuated joints, the order of theta (m for prismatic ones).")
      .def_property_readonly("mode", &parallel_reference_mode,
                             "The working mode: the reference assembly's, '+' per leg.")
      .def_property_readonly(
          "wrench",
          [](const parallel::Design& d) {
            return d.wrench ? py::object(py::cast(
                                  std::vector<double>(d.wrench->data(), d.wrench->data() + 6)))
                            : py::object(py::none());
          },
          "The file's wrench at P (deflection's default load; N, N m), None without one.");
  m.def(
      "load_parallel_design",
      [](const py::object& path) { return io::load_parallel_design(path_arg("path", path)); },
      py::arg("path"), "Reads and validates a parallel design file: a ParallelDesign.");
  m.def(
      "load_design",
      [](const py::object& path_object) -> py::object {
        // The file's `robot:` routes it to its reader, as the command line does; the file is
        // read once.
        const std::string path = path_arg("path", path_object);
        std::string text;
        try {
          text = io::read_text_file(path, "the design file");
        } catch (const io::InputFileError& error) {  // a ValueError, as every reader's
          throw io::DesignFileError(error.what());
        }
        const io::DocumentScalar robot_key = io::document_scalar(text, "robot");
        const std::string robot_name = robot_key.present ? robot_key.value : "spherical-3rrr";
        if (robot_name == io::kParallelRobotName) {
          return py::cast(io::parse_parallel_design(text, path));
        }
        if (robot_name == io::kPlanarRobotName) {
          return py::cast(io::parse_planar_design(text, path));
        }
        if (robot_name == "spherical-3rrr") {
          return py::cast(io::parse_design(text, path));
        }
        throw io::DesignFileError(sys::escaped(path, 200) + ":" + std::to_string(robot_key.line) +
                                  ":" + std::to_string(robot_key.column) +
                                  ": key 'robot': expected one of spherical-3rrr, planar-3rrr, " +
                                  io::kParallelRobotName + ", got " + sys::quoted(robot_name));
      },
      py::arg("path"),
      "Reads any robot's design file by its `robot:` key: a Design (spherical-3rrr, the "
      "default), a PlanarDesign (planar-3rrr) or a ParallelDesign (parallel).");
}

}  // namespace

void bind_parallel(py::module_& m) {
  bind_parallel_design(m);
  m.def(
      "pose_coordinates",
      [](const parallel::Design& d) {
        return coordinates_list(parallel::pose_coordinates(d.pose));
      },
      py::arg("design"));
  m.def(
      "ik",
      [](const parallel::Design& d, const py::object& pose, const py::object& mode) {
        return parallel_assembly_dict(d, parallel_at(d, pose, mode).assembly);
      },
      py::arg("design"), py::arg("pose") = py::none(), py::arg("mode") = "",
      "Parallel: the assembly at the pose (the file's coordinates, m and deg; None: the "
      "reference assembly) reached from the reference assembly: a dict 'pose' (all six "
      "coordinates x_m .. yaw_deg, the free ones found), 'mode', 'actuators' (name, leg, value, "
      "unit each) and 'theta' (their values, deg or m). Raises UnreachableError.");
  m.def(
      "fk",
      [](const parallel::Design& d, const py::object& theta_arg) {
        const std::size_t count = d.actuators.size();
        const std::string what = std::to_string(count) +
                                 " finite actuator values in the file's order (deg, or m for "
                                 "prismatic ones), each within +-1e5";
        const std::vector<double> values = numbers_arg("theta", theta_arg, count, what);
        require_finite_within("theta", values.data(), count, io::kMaxAngleDegrees, what.c_str());
        VectorXd actuators(static_cast<Eigen::Index>(count));
        for (std::size_t k = 0; k < count; ++k) {
          actuators(static_cast<Eigen::Index>(k)) =
              d.actuators[k].prismatic ? values[k] : values[k] * kDegree;
        }
        const parallel::KinematicModel model = parallel::kinematic_model(d);
        parallel::KinematicsWork work;
        const parallel::Assembly a = parallel::forward_kinematics(d, model, actuators, work);
        std::vector<double> pose;
        for (const parallel::Coordinate c : d.pose.chosen) {
          pose.push_back(parallel_as_written(a.pose(static_cast<int>(c)), parallel::is_angle(c)));
        }
        py::list out;
        out.append(py::make_tuple(pose, parallel_reference_mode(d)));
        return out;
      },
      py::arg("design"), py::arg("theta"),
      "Parallel: the assembly reached from the reference one for the actuator values (deg, or m "
      "for prismatic ones): a list of one (pose (the file's coordinates, m and deg), working "
      "mode). Raises UnreachableError.");
  m.def(
      "stiffness",
      [](const parallel::Design& d, const py::object& pose, const py::object& mode,
         const py::object& solver, const py::object& point) {
        parallel_solver_of(solver);
        require_parallel_centre(point);
        return matrix(parallel_stiffness(d, parallel_at(d, pose, mode)));
      },
      py::arg("design"), py::arg("pose") = py::none(), py::arg("mode") = "",
      py::arg("solver") = "fast", py::arg("point") = "centre",
      "Parallel: K (6x6) at the platform point P in base axes, rows (dp; dphi), columns (F; M), "
      "N/m, N/rad, N m/rad, at the pose (the file's coordinates, m and deg; None: the reference "
      "assembly). Raises UnreachableError, SingularError.");
  m.def(
      "deflection",
      [](const parallel::Design& d, const py::object& pose, const py::object& w,
         const py::object& mode, const py::object& point, const py::object& frame) {
        require_parallel_centre(point);
        const ParallelAt at = parallel_at(d, pose, mode);
        if (w.is_none() && !d.wrench) {
          throw InvalidInput("wrench", "a wrench (the design file gives none)", "None");
        }
        const parallel::FullPose& p = at.assembly.pose;
        // A platform-frame wrench turns with the platform: (Q F; Q M) in base axes.
        const Vector6d wrench =
            robot::wrench_in_base(w.is_none() ? *d.wrench : wrench_of(w), wrench_frame_of(frame),
                                  parallel::orientation(p(3), p(4), p(5)));
        const Vector6d dt = engine::output_deflection(parallel_stiffness(d, at), wrench);
        return std::vector<double>(dt.data(), dt.data() + 6);
      },
      py::arg("design"), py::arg("pose") = py::none(), py::arg("wrench") = py::none(),
      py::arg("mode") = "", py::arg("point") = "centre", py::arg("wrench_frame") = "base",
      "Parallel: the linear deflection of P (dp in m, dphi in rad, base axes) under the wrench "
      "(F in N, M in N m; None: the file's) at P, in base axes or, with "
      "wrench_frame='platform', the platform's.");
  m.def(
      "mechanism",
      [](const parallel::Design& d, const py::object& pose) {
        const ParallelAt at = parallel_at(d, pose, py::str(""));
        std::vector<std::string> names;
        for (const parallel::ElementInfo& info : d.elements) {
          names.push_back(info.name);
        }
        return io::structure_to_mechanism_yaml(
            parallel::structure_at(d, at.model, at.assembly), d.name, names, d.wrench,
            "written by msa-stiffness: the parallel robot at pose " +
                parallel::describe_pose(d.pose, parallel_pose_of(d, pose)) +
                " as a mechanism file (SI)");
      },
      py::arg("design"), py::arg("pose") = py::none(),
      "Parallel: the robot at the pose as a mechanism file (YAML text, SI), as the command "
      "line's `mechanism`.");
  m.def(
      "batch",
      [](const parallel::Design& d, const py::object& poses, const py::object& mode,
         const py::object& solver, const py::object& threads_arg_, const py::object& indices,
         const py::object& wrench, const py::object& threshold, const py::object& point,
         const py::object& fields, const py::object& linear_tolerance, const py::object& frame) {
        require_parallel_centre(point);
        require_reference_mode(d, mode);
        const robot::BatchRequest request = batch_request(
            parallel_solver_of(solver), indices, wrench, threshold, frame, linear_tolerance);
        const int threads = threads_arg(threads_arg_);
        const parallel::BatchPlan plan = parallel::make_batch_plan(d);
        const robot::PoseCoordinates columns = parallel::pose_coordinates(d.pose);
        const std::string description = columns.joined(", ") + " in m and deg";
        const std::string values = parallel_pose_description(d);
        return evaluate_pose_batch(
            poses, columns.count, description.c_str(), values.c_str(),
            static_cast<int>(d.actuators.size()), request, threads, fields,
            [&](const std::vector<robot::Pose>& written, const robot::BatchRequest& r,
                std::vector<robot::PoseResult>& results) {
              std::vector<robot::Pose> si;
              si.reserve(written.size());
              for (const robot::Pose& pose : written) {
                si.push_back(study::pose_in_si(columns, pose));
              }
              parallel::evaluate_batch(plan, si, r, threads, results);
            },
            BatchColumns{parallel_actuator_units(d), {"conditioning"}});
      },
      py::arg("design"), py::arg("poses"), py::arg("mode") = "", py::arg("solver") = "fast",
      py::arg("threads") = 0, py::arg("indices") = true, py::arg("wrench") = py::none(),
      py::arg("singularity_threshold") = 1e-6, py::arg("point") = "centre",
      py::arg("fields") = py::none(), py::arg("linear_tolerance") = 0.05,
      py::arg("wrench_frame") = "base",
      "Parallel: K at P and indices for many poses (an (N, C) array of the file's C pose "
      "coordinates, m and deg), computed without the GIL on all threads: the dict of the "
      "spherical robot's batch, 'theta' (N, actuators) in deg, or m for prismatic actuators.");
}

}  // namespace msa::python
