#pragma once
// One conversion of many poses' results into numpy arrays for every robot's `batch` binding
// (expose_batch.cpp and the <robot>_bindings.cpp): the poses checked, evaluated in chunks without
// the GIL by the robot's evaluator, and the engine's PoseResults copied out on all threads.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "msa/engine/structure.hpp"
#include "msa/robot/pose.hpp"
#include "msa/robot/pose_result.hpp"

namespace msa::python {

namespace py = pybind11;

/// Evaluates poses given as written (the robot's coordinates per row, checked finite within
/// +-1e5) into SI arrays.
using PoseEvaluator = std::function<void(const std::vector<robot::Pose>& poses,
                                         std::vector<robot::PoseResult>& results)>;

/// The batch bindings' request from their arguments, checked as batch's flags: `indices`,
/// `wrench` (None: no deflection), `singularity_threshold`, `wrench_frame` and, unless it is a
/// null handle (a robot without the large-displacement indices), `linear_tolerance`.
robot::BatchRequest batch_request(engine::Solver solver, py::handle indices, py::handle wrench,
                                  py::handle threshold, py::handle frame,
                                  py::handle linear_tolerance = py::handle());

/// What a robot's batch gives otherwise than the spherical robot's.
struct BatchColumns {
  /// Per actuated joint, "m" for a prismatic one (its theta column in m, as batch --out's); the
  /// others, and all when empty, in deg wrapped to (-180, 180].
  std::vector<std::string> actuator_units;
  /// Indices the robot does not compute (e.g. conditioning): left out unless `fields` names them
  /// (the robot's evaluation then refuses them with its message).
  std::vector<std::string> not_computed;
};

/// The batch binding's body: `poses` anything numpy makes an (N, C) array of, C = `coordinates`
/// (1 to 6) (TypeError or ValueError "an (N, C) array of DESCRIPTION" otherwise, e.g. "Z, Y, X in
/// deg"; a value not finite or beyond +-1e5: "expected VALUES, each within +-1e5", e.g. "three
/// finite angles Z, Y, X in deg"); returns the dict of numpy arrays 'status_code' (int8: 0 ok, 1
/// unreachable, 2 singular), 'K' (N, 6, 6), 'theta' (N, legs, deg) and one column (N,) per index of
/// robot::pose_indices(), NaN where not ok or not computed by `request`; `fields`, None or a
/// sequence of names (K, theta, index names; not a str), limits the outputs to those. `threads` is
/// checked by the caller (threads_arg). `request.conditioning` is set when asked for.
/// `columns` says what differs for the robot (BatchColumns).
py::dict evaluate_pose_batch(
    py::handle poses, int coordinates, const char* description, const char* values, int legs,
    robot::BatchRequest request, int threads, py::handle fields,
    const std::function<void(const std::vector<robot::Pose>& poses,
                             const robot::BatchRequest& request,
                             std::vector<robot::PoseResult>& results)>& evaluate,
    const BatchColumns& columns = {});

}  // namespace msa::python
