// Bindings, many poses: grids of poses (parse_grid, WRIST_PRESETS, grid), the spherical robot's
// batch, STATUS_NAMES and the table of indices (the other robots' batch overloads are in
// <robot>_bindings.cpp; every batch goes through pose_batch.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/parallel/design.hpp"
#include "msa/planar/batch.hpp"
#include "msa/robot/pose_indices.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/map.hpp"
#include "msa/sys/text.hpp"
#include "pose_batch.hpp"

namespace msa::python {
namespace {

// A grid's robot: `planar` False (the spherical robot's Euler angles, with the wrist presets),
// True (the planar robot's x, y, phi) or a ParallelDesign (its file's coordinates); nullopt for
// the spherical robot.
std::optional<robot::PoseCoordinates> grid_coordinates(py::handle robot_arg) {
  if (py::isinstance<parallel::Design>(robot_arg)) {
    return parallel::pose_coordinates(robot_arg.cast<const parallel::Design&>().pose);
  }
  if (flag_arg("planar", robot_arg)) {
    return planar::pose_coordinates();
  }
  return std::nullopt;
}

// A grid argument: the library's parse_grid of the robot's coordinates (grid_coordinates), its
// errors under the argument's name (the library names the flag --grid).
std::vector<robot::GridAxis> grid_of(const std::string& name, py::handle spec_arg,
                                     const std::optional<robot::PoseCoordinates>& coordinates) {
  const std::string spec =
      text_arg(name.c_str(), spec_arg, "a grid AXIS:FROM:TO:COUNT[,...] or a preset name");
  try {
    return coordinates ? robot::parse_grid(spec, *coordinates, {}) : spm::parse_grid(spec);
  } catch (const InvalidInput& error) {
    throw InvalidInput(name, error.expected(), error.got());
  }
}

engine::Solver batch_solver(py::handle value) {
  const std::string solver = text_arg("solver", value, "dense or fast");
  if (const std::optional<engine::Solver> parsed = spm::parse_solver(solver)) {
    return *parsed;
  }
  throw InvalidInput("solver", "dense or fast", sys::quoted(solver));
}

}  // namespace

// Grids of poses: parse_grid, WRIST_PRESETS, grid.
void expose_grids(py::module_& m) {
  m.def(
      "parse_grid",
      [](const py::object& spec) {
        py::list out;
        for (const robot::GridAxis& g : grid_of("spec", spec, std::nullopt)) {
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
        // robot's Euler angles with the wrist presets, the planar robot's x, y, phi, or a
        // parallel robot's coordinates (as many numbers in `at`).
        const std::string name = text_arg("name", name_arg);
        const std::optional<robot::PoseCoordinates> coordinates = grid_coordinates(planar_arg);
        robot::Pose fixed;
        if (coordinates && py::isinstance<parallel::Design>(planar_arg)) {
          const auto count = static_cast<std::size_t>(coordinates->count);
          const std::string what = std::string(robot::count_word(coordinates->count)) +
                                   " finite numbers " + coordinates->joined(", ") +
                                   ", each within +-1e5";
          const std::vector<double> at = numbers_arg("at", at_arg, count, what);
          require_finite_within("at", at.data(), count, io::kMaxAngleDegrees, what.c_str());
          fixed = Eigen::Map<const robot::Pose>(at.data(), static_cast<Eigen::Index>(count));
        } else {
          const char* const what = "three finite numbers, each within +-1e5";
          const std::array<double, 3> at = three_numbers("at", at_arg, what);
          require_finite_within("at", at.data(), 3, io::kMaxAngleDegrees, what);
          fixed = Eigen::Map<const Vector3d>(at.data());
        }
        const std::vector<robot::GridAxis> grid = grid_of(name, spec_arg, coordinates);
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
      "(axes [(name, values)], cells (N, C)) of a grid 'AXIS:FROM:TO:COUNT[,...]' (or a preset), "
      "the first axis slowest, the coordinates off the grid from `at`: Z, Y, X in deg, x, y "
      "(m), phi (deg) with planar=True, or a ParallelDesign's C coordinates (m, deg) with "
      "planar=that design; errors name the argument `name`.");
}

// Many poses (batch) and the table of indices.
void expose_batch(py::module_& m) {
  m.def(
      "batch",
      [](const spm::Design& d, const py::object& poses, const py::object& mode,
         const py::object& solver, const py::object& threads_arg_, const py::object& indices,
         const py::object& wrench, const py::object& threshold, const py::object& point,
         const py::object& fields, const py::object& linear_tolerance, const py::object& frame) {
        robot::BatchRequest request = batch_request(batch_solver(solver), indices, wrench,
                                                    threshold, frame, linear_tolerance);
        request.point = point_of(d, point);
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

}  // namespace msa::python
