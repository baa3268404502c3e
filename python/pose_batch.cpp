// The batch bindings' shared body (python/pose_batch.hpp).
#include "pose_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>

#include "bindings_support.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/robot/pose_indices.hpp"
#include "msa/spatial.hpp"
#include "msa/sys/text.hpp"

namespace msa::python {

namespace {

using PoseArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The poses argument as an (N, coordinates) array of doubles: anything numpy converts (lists,
// arrays of any number type), TypeError for what it cannot, ValueError for another shape.
PoseArray pose_array(py::handle value, int coordinates, const char* description) {
  const std::string expected =
      "an (N, " + std::to_string(coordinates) + ") array of " + std::string(description);
  PoseArray poses = PoseArray::ensure(value);  // a null array, the Python error cleared
  if (!poses) {
    throw_type_error("poses", expected, value);
  }
  if (poses.ndim() != 2 || poses.shape(1) != coordinates) {
    std::string shape;
    for (py::ssize_t a = 0; a < poses.ndim(); ++a) {
      shape += (a > 0 ? ", " : "") + std::to_string(poses.shape(a));
    }
    throw InvalidInput("poses", expected,
                       "an array of shape (" + shape + (poses.ndim() == 1 ? ",)" : ")"));
  }
  return poses;
}

}  // namespace

robot::BatchRequest batch_request(engine::Solver solver, py::handle indices, py::handle wrench,
                                  py::handle threshold, py::handle frame,
                                  py::handle linear_tolerance) {
  robot::BatchRequest request;
  request.solver = solver;
  if (linear_tolerance) {
    // linear-valid-load's limit on linear-error (M51), as --linear-tolerance.
    const char* const fraction = "a fraction in [1e-6, 1]";
    request.linear_tolerance = number_arg("linear_tolerance", linear_tolerance, fraction);
    if (!(request.linear_tolerance >= 1e-6 && request.linear_tolerance <= 1.0)) {
      throw InvalidInput("linear_tolerance", fraction, format_value(request.linear_tolerance));
    }
  }
  request.indices = flag_arg("indices", indices);
  request.singularity_threshold = threshold_of(threshold);
  if (!wrench.is_none()) {
    request.deflection = true;
    request.wrench = wrench_of(wrench);
  }
  request.wrench_frame = wrench_frame_of(frame);
  return request;
}

py::dict evaluate_pose_batch(
    py::handle poses_arg, int coordinates, const char* description, const char* values, int legs,
    robot::BatchRequest request, int threads, py::handle fields_arg,
    const std::function<void(const std::vector<robot::Pose>& poses,
                             const robot::BatchRequest& request,
                             std::vector<robot::PoseResult>& results)>& evaluate,
    const BatchColumns& robot_columns) {
  const PoseArray poses = pose_array(poses_arg, coordinates, description);
  const std::optional<std::vector<std::string>> fields =
      fields_arg.is_none() ? std::nullopt
                           : std::optional(texts_arg("fields", fields_arg,
                                                     "a sequence of names: K, theta, indices"));
  const py::ssize_t workers =
      threads > 0 ? threads
                  : static_cast<py::ssize_t>(std::max(1u, std::thread::hardware_concurrency()));
  const py::ssize_t n = poses.shape(0);
  // The outputs are numpy arrays filled without the GIL. `fields` limits them: less memory.
  const std::vector<robot::PoseIndex>& table = robot::pose_indices();
  const auto named = [&](const std::string& name) {
    return std::find(fields->begin(), fields->end(), name) != fields->end();
  };
  // A critical load comes with its flag (robot::companion_index), asked or not.
  const auto wanted = [&](const std::string& name) {
    if (!fields || named(name)) {
      return true;
    }
    const robot::PoseIndex* index = robot::find_pose_index(name);
    return index != nullptr && std::any_of(fields->begin(), fields->end(), [&](const auto& f) {
             const robot::PoseIndex* asked = robot::find_pose_index(f);
             return asked != nullptr && robot::companion_index(*asked) == index;
           });
  };
  if (fields) {
    for (const std::string& name : *fields) {
      if (name != "K" && name != "theta" && robot::find_pose_index(name) == nullptr) {
        throw InvalidInput("fields", "some of K, theta, " + robot::pose_index_names(),
                           sys::quoted(name));
      }
    }
  }
  // Without `fields`, the indices the robot does not compute are left out.
  const auto not_computed = [&](const std::string& name) {
    const std::vector<std::string>& names = robot_columns.not_computed;
    return !fields && std::find(names.begin(), names.end(), name) != names.end();
  };
  request.conditioning = request.indices && wanted("conditioning") && !not_computed("conditioning");
  // The large-displacement indices cost a Newton path per pose (the load limits a path to 100
  // times the wrench): only when `fields` names them.
  for (const std::string& name : fields ? *fields : std::vector<std::string>{}) {
    const robot::PoseIndex* index = robot::find_pose_index(name);
    if (index != nullptr && robot::needs_large_displacement(*index)) {
      robot::request_index(request, *index);
      if (request.wrench.isZero()) {
        throw InvalidInput("wrench", "a nonzero wrench for " + name, "none");
      }
    }
  }
  request.deflection = request.deflection || request.large_displacement;
  const py::ssize_t k_rows = wanted("K") ? n : 0, theta_rows = wanted("theta") ? n : 0;
  py::array_t<double> K({k_rows, py::ssize_t(6), py::ssize_t(6)});
  py::array_t<double> theta({theta_rows, py::ssize_t(legs)});
  py::array_t<std::int8_t> status(n);
  std::vector<py::array_t<double>> columns;
  std::vector<double*> column_data;
  std::vector<char> computed;  // the index is computed by this request (else NaN)
  for (const robot::PoseIndex& index : table) {
    computed.push_back(robot::computes_index(request, index));
    // Without `fields`, the indices this request computes: no all-NaN column (deflection
    // without a wrench, the large-displacement ones).
    const bool column = fields ? wanted(index.name) : bool(computed.back());
    columns.emplace_back(column ? n : 0);
    column_data.push_back(column ? columns.back().mutable_data() : nullptr);
  }
  double* k_data = k_rows > 0 ? K.mutable_data() : nullptr;
  double* theta_data = theta_rows > 0 ? theta.mutable_data() : nullptr;
  std::vector<char> in_metres(static_cast<std::size_t>(legs), 0);
  const std::vector<std::string>& units = robot_columns.actuator_units;
  for (std::size_t leg = 0; leg < units.size() && leg < in_metres.size(); ++leg) {
    in_metres[leg] = units[leg] == "m";
  }
  std::int8_t* status_data = status.mutable_data();
  const double* in = poses.data();
  {
    py::gil_scoped_release release;
    // Chunks bound the memory of the PoseResults whatever n is.
    constexpr py::ssize_t kChunk = 1 << 16;
    std::vector<robot::Pose> chunk;
    std::vector<robot::PoseResult> results;
    const double nan = std::nan("");
    for (py::ssize_t first = 0; first < n; first += kChunk) {
      const py::ssize_t last = std::min(n, first + kChunk);
      chunk.clear();
      for (py::ssize_t k = first; k < last; ++k) {
        const double* row = in + coordinates * k;
        for (int a = 0; a < coordinates; ++a) {
          if (!std::isfinite(row[a]) || std::abs(row[a]) > io::kMaxAngleDegrees) {
            throw InvalidInput("poses[" + std::to_string(k) + "]",
                               std::string(values) + ", each within +-1e5", format_value(row[a]));
          }
        }
        chunk.emplace_back(Eigen::Map<const robot::Pose>(row, coordinates));
      }
      evaluate(chunk, request, results);
      // The chunk's results into the numpy arrays, on all threads too (memory-bound copying, as
      // long as a fifth of the spherical kernel on one thread).
      const auto fill = [&](py::ssize_t begin, py::ssize_t end) {
        for (py::ssize_t k = begin; k < end; ++k) {
          const robot::PoseResult& r = results[static_cast<std::size_t>(k - first)];
          const bool ok = r.status == robot::PoseStatus::ok;
          status_data[k] = static_cast<std::int8_t>(r.status);
          if (k_data != nullptr) {
            for (int e = 0; e < 36; ++e) {
              k_data[36 * k + e] = ok ? r.K(e / 6, e % 6) : nan;
            }
          }
          if (theta_data != nullptr) {
            for (int leg = 0; leg < legs; ++leg) {
              const double value = r.theta[static_cast<std::size_t>(leg)];
              theta_data[legs * k + leg] = !ok ? nan
                                           : in_metres[static_cast<std::size_t>(leg)]
                                               ? value + 0.0
                                               : wrap_angle(value) / kDegree + 0.0;
            }
          }
          for (std::size_t c = 0; c < table.size(); ++c) {
            if (column_data[c] != nullptr) {
              column_data[c][k] =
                  computed[c] && robot::index_defined(table[c], r.status) ? table[c].value(r) : nan;
            }
          }
        }
      };
      const py::ssize_t per = (last - first + workers - 1) / workers;
      std::vector<std::thread> pool;
      for (py::ssize_t t = 1; t < workers; ++t) {
        const py::ssize_t begin = std::min(last, first + t * per);
        pool.emplace_back(fill, begin, std::min(last, begin + per));
      }
      fill(first, std::min(last, first + per));
      for (std::thread& thread : pool) {
        thread.join();
      }
    }
  }
  py::dict out;
  out["status_code"] = status;
  if (wanted("K")) {
    out["K"] = K;
  }
  if (wanted("theta")) {
    out["theta"] = theta;
  }
  for (std::size_t c = 0; c < table.size(); ++c) {
    if (column_data[c] != nullptr) {
      out[py::str(table[c].name)] = columns[c];
    }
  }
  return out;
}

}  // namespace msa::python
