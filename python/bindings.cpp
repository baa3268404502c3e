// Python bindings (pybind11): the library's names in snake_case; degrees at this boundary like the
// command line; C++ validation errors become ValueError with the same message, unreachable and
// singular poses RuntimeError subclasses.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <thread>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings_support.hpp"
#include "msa/constants.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/planar/batch.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/map.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/vjm.hpp"
#include "msa/study/report.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"
#include "msa/sys/text.hpp"
#include "pose_batch.hpp"

namespace py = pybind11;
using namespace msa;
using namespace msa::python;

namespace {

// The ranges of the study file's optimize.seed and of optimize --evaluations (one definition:
// include/msa/study/study.hpp).
constexpr auto kMaxSeed = static_cast<std::int64_t>(study::kMaxSeed);
constexpr auto kMinEvaluations = static_cast<std::int64_t>(study::kMinEvaluations);
constexpr auto kMaxEvaluations = static_cast<std::int64_t>(study::kMaxEvaluations);

// A grid argument: the library's parse_grid of the spherical robot's Euler angles (with the wrist
// presets) or of the planar robot's x, y, phi, its errors under the argument's name (the
// library names the flag --grid).
std::vector<robot::GridAxis> grid_of(const std::string& name, py::handle spec_arg,
                                     bool planar_robot) {
  const std::string spec =
      text_arg(name.c_str(), spec_arg, "a grid AXIS:FROM:TO:COUNT[,...] or a preset name");
  try {
    return planar_robot ? robot::parse_grid(spec, planar::pose_coordinates(), {})
                        : spm::parse_grid(spec);
  } catch (const InvalidInput& error) {
    throw InvalidInput(name, error.expected(), error.got());
  }
}

// The orientation argument: Z, Y, X in deg, checked as --orientation is.
std::array<double, 3> zyx_of(py::handle value) {
  const char* const what = "three finite angles Z, Y, X in deg, each within +-1e5";
  const std::array<double, 3> zyx = three_numbers("orientation", value, what);
  require_finite_within("orientation", zyx.data(), 3, io::kMaxAngleDegrees, what);
  return zyx;
}

Matrix3d orientation(const std::array<double, 3>& zyx_deg) {
  return spm::orientation_from_zyx(zyx_deg[0] * kDegree, zyx_deg[1] * kDegree,
                                   zyx_deg[2] * kDegree);
}

engine::Solver batch_solver(py::handle value) {
  const std::string solver = text_arg("solver", value, "dense or fast");
  if (const std::optional<engine::Solver> parsed = spm::parse_solver(solver)) {
    return *parsed;
  }
  throw InvalidInput("solver", "dense or fast", sys::quoted(solver));
}

Vector3d point_of(const spm::Design& design, py::handle value) {
  const std::string point = text_arg("point", value, "centre or tool");
  if (point != "centre" && point != "center" && point != "tool") {
    throw InvalidInput("point", "centre or tool", sys::quoted(point));
  }
  return point == "tool" ? design.tool_point : Vector3d::Zero();
}

spm::WorkingMode mode_of(const spm::Design& design, py::handle value) {
  return spm::working_mode_for(design, text_arg("mode", value, "one + or - per leg"));
}

std::vector<double> degrees(const std::vector<double>& radians) {
  std::vector<double> out;
  for (double a : radians) {
    out.push_back(spm::wrap_angle(a) / kDegree + 0.0);
  }
  return out;
}

// K_C and the legs' stiffness at a pose; `solver` and `threshold` the Python arguments, or
// their defaults (fast, 1e-6) where the function has none.
spm::RobotStiffness robot(const spm::Design& d, const std::array<double, 3>& zyx, py::handle mode,
                          py::handle solver_arg = py::str("fast"),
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

// A design function called with something else than the designs it has overloads for: one
// TypeError naming `design` (pybind11 would list every overload's signature over many lines).
// Registered after the overloads, so it is tried last; a design it accepts reaching it means the
// other arguments do not fit (missing, unknown keywords).
void refuse_other_designs(py::module_& m, const char* function, bool planar_too) {
  const std::string name = function;
  const char* const expected =
      planar_too ? "a Design or a PlanarDesign" : "a Design (the spherical robot's)";
  m.def(
      function,
      [name, expected, planar_too](py::object design, const py::args& args,
                                   const py::kwargs& kwargs) {
        if (py::isinstance<spm::Design>(design) ||
            (planar_too && py::isinstance<planar::Design>(design))) {
          throw py::type_error(name + "(): the arguments do not fit, got " +
                               given(py::make_tuple(args, kwargs), false) +
                               "; see help(msa_stiffness." + name + ")");
        }
        throw_type_error("design", expected, design);
      },
      py::arg("design"));
}

}  // namespace

namespace msa::python {
void bind_planar(py::module_& m);  // planar_bindings.cpp
}  // namespace msa::python

namespace {

// Design: the spherical robot's design class.
void bind_spherical_design(py::module_& m) {
  py::class_<spm::Design>(m, "Design", "A validated design (SI inside; see interface.md).")
      .def_static(
          "from_yaml",
          [](const py::object& path) { return io::load_design(path_arg("path", path)); },
          py::arg("path"), "Reads and validates a design file (YAML, SI, angles in deg).")
      .def_static(
          "from_text",
          [](const py::object& text, const py::object& source) {
            return io::parse_design(text_arg("text", text), text_arg("source", source));
          },
          py::arg("text"), py::arg("source") = "<text>",
          "Parses design text (YAML or JSON); `source` names it in error messages.")
      .def_property_readonly("name", [](const spm::Design& d) { return d.name; })
      .def_property_readonly("legs", [](const spm::Design& d) { return d.legs; })
      .def_property_readonly(
          "mode", [](const spm::Design& d) { return spm::to_string(spm::default_mode(d)); },
          "The design's working mode (design key `mode`, else all '+'): the default `mode`.")
      .def_property_readonly("angles_deg",
                             [](const spm::Design& d) {
                               return std::map<std::string, double>{{"alpha1", d.alpha1 / kDegree},
                                                                    {"alpha2", d.alpha2 / kDegree},
                                                                    {"beta1", d.beta1 / kDegree},
                                                                    {"beta2", d.beta2 / kDegree}};
                             })
      .def_property_readonly("radii",
                             [](const spm::Design& d) {
                               return std::pair<double, double>(d.proximal.radius, d.distal.radius);
                             })
      .def_property_readonly(
          "tool_point",
          [](const spm::Design& d) {
            return std::array<double, 3>{d.tool_point(0), d.tool_point(1), d.tool_point(2)};
          },
          "The tool point in the platform frame, m (design key tool.point; O by default).")
      .def(
          "to_yaml", [](const spm::Design& d) { return io::design_to_yaml(d); },
          "The design as a design file (YAML) that reads back to the same design, exactly.")
      .def(
          "_to_json", [](const spm::Design& d) { return io::design_to_json(d); },
          "The design's keys as JSON text (Design.to_dict parses it).");
}

// Grids of poses: parse_grid, WRIST_PRESETS, grid.
void bind_grids(py::module_& m) {
  m.def(
      "parse_grid",
      [](const py::object& spec) {
        py::list out;
        for (const robot::GridAxis& g : grid_of("spec", spec, false)) {
          out.append(py::make_tuple(g.name, g.from, g.to, g.count));
        }
        return out;
      },
      py::arg("spec"),
      "[(axis, from, to, count)] from 'AXIS:FROM:TO:COUNT[,...]' (deg) or a wrist preset name.");
  m.attr("WRIST_PRESETS") = spm::wrist_presets();
  m.def(
      "grid",
      [](const py::object& spec_arg, const py::object& at_arg, const py::object& planar_arg,
         const py::object& name_arg) {
        // The one grid expansion (robot::grid_cell), as map and compare run it: the spherical
        // robot's Euler angles with the wrist presets, or the planar robot's x, y, phi.
        const std::string name = text_arg("name", name_arg);
        const char* const what = "three finite numbers, each within +-1e5";
        const std::array<double, 3> at = three_numbers("at", at_arg, what);
        require_finite_within("at", at.data(), 3, io::kMaxAngleDegrees, what);
        const std::vector<robot::GridAxis> grid =
            grid_of(name, spec_arg, flag_arg("planar", planar_arg));
        const robot::Pose fixed = Eigen::Map<const Vector3d>(at.data());
        py::list axes;
        for (const robot::GridAxis& g : grid) {
          const std::vector<double> values = robot::grid_values(g);
          py::array_t<double> array(static_cast<py::ssize_t>(values.size()));
          std::copy(values.begin(), values.end(), array.mutable_data());
          axes.append(py::make_tuple(g.name, array));
        }
        const std::size_t count = robot::grid_cells(grid);
        const auto columns = static_cast<std::size_t>(fixed.size());
        py::array_t<double> cells({static_cast<py::ssize_t>(count), fixed.size()});
        double* out = cells.mutable_data();
        for (std::size_t k = 0; k < count; ++k) {
          const robot::Pose cell = robot::grid_cell(grid, fixed, k);
          std::copy(cell.data(), cell.data() + cell.size(), out + columns * k);
        }
        return py::make_tuple(axes, cells);
      },
      py::arg("spec"), py::arg("at"), py::arg("planar") = false, py::arg("name") = "spec",
      "(axes [(name, values)], cells (N, 3)) of a grid 'AXIS:FROM:TO:COUNT[,...]' (or a preset), "
      "the first axis slowest, the coordinates off the grid from `at`: Z, Y, X in deg, or x, y "
      "(m), phi (deg) with planar=True; errors name the argument `name`.");
}

// The functions of one pose of the spherical robot.
void bind_spherical_poses(py::module_& m) {
  m.def(
      "ik",
      [](const spm::Design& d, const py::object& zyx, const py::object& mode) {
        return degrees(spm::checked_inverse_kinematics(d, orientation(zyx_of(zyx)),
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
          out.append(py::make_tuple(degrees({zyx(0), zyx(1), zyx(2)}), spm::to_string(s.mode)));
        }
        return out;
      },
      py::arg("design"), py::arg("theta"),
      "All assembly modes for the actuated angles (deg): a list of (orientation Z, Y, X in deg, "
      "working mode).");
  m.def(
      "stiffness",
      [](const spm::Design& d, const py::object& orientation_arg, const py::object& mode,
         const py::object& solver, const py::object& threshold, const py::object& point) {
        const std::array<double, 3> zyx = zyx_of(orientation_arg);
        const Matrix6d K = robot(d, zyx, mode, solver, threshold).K;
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
        for (const spm::LegStiffness& leg : robot(d, zyx_of(zyx), mode).legs) {
          out.append(py::make_tuple(matrix(leg.K), leg.rank));
        }
        return out;
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "",
      "Each leg's K_Ci at O (6x6) with its rank.");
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
  m.def(
      "deflection",
      [](const spm::Design& d, const py::object& orientation_arg, const py::object& w,
         const py::object& mode, const py::object& point, const py::object& frame) {
        const std::array<double, 3> zyx = zyx_of(orientation_arg);
        const Matrix3d Q = orientation(zyx);
        const Vector6d wrench = robot::wrench_in_base(wrench_of(w), wrench_frame_of(frame), Q);
        const Matrix6d K = robot(d, zyx, mode).K;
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
        const spm::RobotStiffness linear = robot(d, zyx, mode);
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

// Many poses (batch) and the table of indices.
void bind_spherical_batch(py::module_& m) {
  m.def(
      "batch",
      [](const spm::Design& d, const py::object& poses, const py::object& mode,
         const py::object& solver, const py::object& threads_arg_, const py::object& indices,
         const py::object& wrench, const py::object& threshold, const py::object& point,
         const py::object& fields, const py::object& linear_tolerance, const py::object& frame) {
        robot::BatchRequest request;
        request.solver = batch_solver(solver);
        // linear-valid-load's limit on linear-error (M51), as --linear-tolerance.
        const char* const fraction = "a fraction in [1e-6, 1]";
        request.linear_tolerance = number_arg("linear_tolerance", linear_tolerance, fraction);
        if (!(request.linear_tolerance >= 1e-6 && request.linear_tolerance <= 1.0)) {
          throw InvalidInput("linear_tolerance", fraction, format_value(request.linear_tolerance));
        }
        request.indices = flag_arg("indices", indices);
        request.singularity_threshold = threshold_of(threshold);
        request.point = point_of(d, point);
        if (!wrench.is_none()) {
          request.deflection = true;
          request.wrench = wrench_of(wrench);
        }
        request.wrench_frame = wrench_frame_of(frame);
        const int threads = threads_arg(threads_arg_);
        const spm::BatchPlan plan = spm::make_batch_plan(d);
        const spm::WorkingMode working_mode = mode_of(d, mode);
        return evaluate_pose_batch(
            poses, 3, "Z, Y, X in deg", "three finite angles Z, Y, X in deg", d.legs, request,
            threads, fields,
            [&](const std::vector<robot::Pose>& zyx_degrees, const robot::BatchRequest& r,
                std::vector<robot::PoseResult>& results) {
              std::vector<Vector3d> zyx(zyx_degrees.size());
              for (std::size_t k = 0; k < zyx.size(); ++k) {
                zyx[k] = zyx_degrees[k] * kDegree;
              }
              spm::evaluate_batch(plan, zyx, working_mode, r, threads, results);
            });
      },
      py::arg("design"), py::arg("poses"), py::arg("mode") = "", py::arg("solver") = "fast",
      py::arg("threads") = 0, py::arg("indices") = true, py::arg("wrench") = py::none(),
      py::arg("singularity_threshold") = 1e-6, py::arg("point") = "centre",
      py::arg("fields") = py::none(), py::arg("linear_tolerance") = 0.05,
      py::arg("wrench_frame") = "base",
      "K_C and indices for many poses (an (N, 3) array of Z, Y, X in deg), computed without the "
      "GIL on all threads: a dict of numpy arrays, 'status_code' (int8: the codes of "
      "STATUS_NAMES, 0 ok, 1 unreachable, 2 singular, 4 limit-point, 5 diverged), 'K' (N, 6, 6), "
      "'theta' (N, legs, deg) and the index columns of `map` (N,), NaN where not given (every "
      "index at ok poses, the load limits also at limit-point and diverged ones). SI units; "
      "indices at the tool point with point='tool'. The large-displacement indices "
      "(loaded-deflection, linear-error, critical-load, critical-load-bounded, "
      "linear-valid-load: a Newton path per pose under `wrench`; linear-valid-load within "
      "`linear_tolerance`) only when `fields` names them. `wrench` in base axes, or in each "
      "pose's platform axes with wrench_frame='platform'.");
  // The status names by code (robot::status_code_names): the Categorical's categories, "" for a
  // code no status has.
  {
    py::list names;
    for (const std::string& name : robot::status_code_names()) {
      names.append(name);
    }
    m.attr("STATUS_NAMES") = py::tuple(names);
  }
  m.def(
      "pose_indices",
      [] {
        py::list out;
        for (const robot::PoseIndex& index : robot::pose_indices()) {
          out.append(py::make_tuple(index.name, index.unit, index.meaning));
        }
        return out;
      },
      "[(name, unit, meaning)] of every index of map, batch and studies.");
  m.def(
      "pose_coordinates",
      [](const spm::Design&) { return coordinates_list(io::euler_pose_columns()); },
      py::arg("design"),
      "[(name, unit)] of the design's pose coordinates, the order of batch's pose columns.");
  m.def(
      "pose_index_table",
      [] {
        py::list out;
        for (const robot::PoseIndex& index : robot::pose_indices()) {
          py::dict row;
          row["name"] = index.name;
          row["unit"] = index.unit;
          row["meaning"] = index.meaning;
          row["title"] = index.title;
          row["quantity"] = index.quantity;
          row["larger_is_better"] = robot::larger_is_better(index);
          out.append(row);
        }
        return out;
      },
      "Every index of map, batch and studies as a dict: name, unit (SI), meaning, title and "
      "quantity (the pictures' labels), larger_is_better (msa/robot/pose_indices.hpp).");
}

// Design studies: Study, sweep_csv, optimize.
void bind_studies(py::module_& m) {
  // Design studies (docs/design-studies.md). A Study pickles as its self-contained text, so
  // that Dask can send it to workers that do not see the study's files.
  py::class_<study::Study>(m, "Study", "A validated design study (docs/design-studies.md).")
      .def_static(
          "from_yaml",
          [](const py::object& path) { return study::load_study(path_arg("path", path)); },
          py::arg("path"),
          "Reads and validates a study file; its paths are relative to its folder.")
      .def_static(
          "from_text",
          [](const py::object& text, const py::object& source, const py::object& folder) {
            return study::parse_study(text_arg("text", text), text_arg("source", source),
                                      path_arg("folder", folder));
          },
          py::arg("text"), py::arg("source") = "<text>", py::arg("folder") = ".",
          "Parses study text (YAML or JSON); relative paths from `folder`.")
      .def("to_yaml", &study::study_to_yaml,
           "The study as one self-contained study file (design and poses inline).")
      .def_property_readonly("name", [](const study::Study& s) { return s.name; })
      .def_property_readonly("sweep_size", &study::sweep_size,
                             "The number of designs of the study's sweep.")
      .def_property_readonly("columns", &study::record_columns, "The columns of designs.csv.")
      .def_property_readonly(
          "variables",
          [](const study::Study& s) {
            py::list out;
            for (const study::Variable& v : s.variables) {
              out.append(py::make_tuple(v.key->key, v.lower, v.upper));
            }
            return out;
          },
          "[(key, lower, upper)] in the design file's units (deg for angles, SI otherwise).")
      .def_property_readonly(
          "objectives",
          [](const study::Study& s) {
            py::list out;
            for (const study::Objective& o : s.objectives) {
              out.append(py::make_tuple(o.measure.name(), o.maximize ? "maximize" : "minimize",
                                        o.measure.unit()));
            }
            return out;
          })
      .def_property_readonly(
          "bases", [](const study::Study& s) { return s.bases; },
          "The base design of each combination of the choices.")
      .def(py::pickle([](const study::Study& s) { return study::study_to_yaml(s); },
                      [](const std::string& text) {
                        return study::parse_study(text, "<pickled study>", ".");
                      }));
  m.def(
      "sweep_csv",
      [](const py::object& study_arg, const py::object& first_arg, const py::object& last_arg,
         const py::object& threads_arg_, const py::object& header_arg) {
        const study::Study& s = instance_arg<study::Study>("study", study_arg, "a Study");
        const auto size = static_cast<std::int64_t>(study::sweep_size(s));
        const auto first = static_cast<std::size_t>(whole_arg("first", first_arg, 0, size));
        const auto last = static_cast<std::size_t>(whole_arg("last", last_arg, 0, size));
        const int threads = threads_arg(threads_arg_);
        const bool header = flag_arg("header", header_arg);
        std::vector<study::DesignRecord> records;
        {
          py::gil_scoped_release release;
          records = study::sweep(s, first, last, threads);
        }
        return study::records_csv(s, records, header);
      },
      py::arg("study"), py::arg("first"), py::arg("last"), py::arg("threads") = 0,
      py::arg("header") = true,
      "Sweep designs [first, last) as the rows of designs.csv (text), without the GIL.");
  m.def(
      "optimize",
      [](const py::object& study_arg, const py::object& threads_arg_, const py::object& seed,
         const py::object& evaluations) {
        // A copy: the seed and the budget given here do not change the caller's study.
        study::Study s = instance_arg<study::Study>("study", study_arg, "a Study");
        const int threads = threads_arg(threads_arg_);
        if (!seed.is_none()) {  // the study file's range (optimize.seed)
          s.optimize.seed = static_cast<std::uint64_t>(whole_arg("seed", seed, 0, kMaxSeed));
        }
        if (!evaluations.is_none()) {  // optimize --evaluations' range
          s.optimize.evaluations = static_cast<std::size_t>(
              whole_arg("evaluations", evaluations, kMinEvaluations, kMaxEvaluations));
        }
        if (s.objectives.empty()) {
          throw InvalidInput("objectives", "at least one objective", "none");
        }
        study::OptimizeResult result;
        {
          py::gil_scoped_release release;
          result = study::optimize(s, threads);
        }
        nlohmann::json report = study::study_json(s, "python: msa_stiffness.optimize");
        const nlohmann::json best = study::record_json(s, result.best);
        for (const char* key : {"variables", "choices", "mode", "objectives", "constraints",
                                "reachable", "worst_pose", "worst_pose_zyx_deg"}) {
          if (best.contains(key)) {  // worst_pose_zyx_deg: the spherical robot's only
            report[key] = best[key];
          }
        }
        report["feasible"] = result.feasible;
        report["evaluations"] = result.evaluations;
        report["method"] = result.method;
        report["seed"] = s.optimize.seed;
        report.update(study::history_json(s, result));
        py::dict out;
        out["report"] = report.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
        out["best_design"] = result.feasible ? py::cast(result.best_design) : py::none();
        out["evaluations"] = study::records_csv(s, result.all, true);
        out["pareto"] = study::records_csv(s, result.pareto, true);
        return out;
      },
      py::arg("study"), py::arg("threads") = 0, py::arg("seed") = py::none(),
      py::arg("evaluations") = py::none(),
      "The study's optimum (one objective) or Pareto front (several), without the GIL.");
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "MSA stiffness models of the 3-RRR spherical parallel manipulator (C++ core).";
  py::register_exception<io::DesignFileError>(m, "DesignError", PyExc_ValueError);
  py::register_exception<InvalidInput>(m, "InvalidInputError", PyExc_ValueError);
  py::register_exception<robot::Unreachable>(m, "UnreachableError", PyExc_RuntimeError);
  py::register_exception<SingularConfiguration>(m, "SingularError", PyExc_RuntimeError);

  bind_spherical_design(m);
  bind_grids(m);
  bind_spherical_poses(m);
  bind_spherical_batch(m);
  bind_studies(m);

  // The planar 3-RRR robot: PlanarDesign and overloads of ik, fk, stiffness, leg_stiffness and
  // deflection on it (planar_bindings.cpp).
  bind_planar(m);
  for (const char* function : {"ik", "fk", "stiffness", "leg_stiffness", "deflection", "batch"}) {
    refuse_other_designs(m, function, true);
  }
  for (const char* function : {"leg_geometry", "nonlinear_deflection"}) {
    refuse_other_designs(m, function, false);
  }
}