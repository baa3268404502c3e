// The generic parallel robot's pose coordinates and design checks (msa/parallel/design.hpp).

#include "msa/parallel/design.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <variant>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/parallel/kinematics.hpp"
#include "msa/spatial.hpp"

namespace msa::parallel {

std::string to_string(Coordinate coordinate) {
  static const char* const names[kCoordinateCount] = {"x", "y", "z", "roll", "pitch", "yaw"};
  return names[static_cast<int>(coordinate)];
}

bool is_angle(Coordinate coordinate) {
  return static_cast<int>(coordinate) >= 3;
}

robot::PoseCoordinates pose_coordinates(const PoseSpecification& specification) {
  static const std::array<const char*, kCoordinateCount> kNames = {"x",    "y",     "z",
                                                                   "roll", "pitch", "yaw"};
  robot::PoseCoordinates coordinates{};
  coordinates.meaning = "the platform's pose coordinates (m and deg)";
  coordinates.in_units = "in m and deg";
  coordinates.axis_units = "lengths in m, angles in deg";
  coordinates.count = static_cast<int>(specification.chosen.size());
  for (std::size_t k = 0; k < specification.chosen.size(); ++k) {
    const auto c = static_cast<std::size_t>(specification.chosen[k]);
    coordinates.names[k] = kNames[c];
    coordinates.units[k] = is_angle(specification.chosen[k]) ? "deg" : "m";
  }
  return coordinates;
}

Matrix3d orientation(double roll, double pitch, double yaw) {
  return rotation_z(yaw) * rotation_y(pitch) * rotation_x(roll);
}

Vector3d euler_angles(const Matrix3d& Q) {
  // ZYX (design.hpp): yaw = atan2(Q10, Q00), pitch = -asin(Q20), roll = atan2(Q21, Q22); the
  // clamp keeps asin defined when rounding puts |Q20| a hair above 1.
  return {std::atan2(Q(2, 1), Q(2, 2)), -std::asin(std::clamp(Q(2, 0), -1.0, 1.0)),
          std::atan2(Q(1, 0), Q(0, 0))};
}

FullPose full_pose(const PoseSpecification& specification, const Pose& chosen) {
  if (chosen.size() != static_cast<Eigen::Index>(specification.chosen.size())) {
    throw InvalidInput("pose", std::to_string(specification.chosen.size()) + " coordinates",
                       std::to_string(chosen.size()));
  }
  FullPose pose = specification.reference;
  for (std::size_t k = 0; k < specification.chosen.size(); ++k) {
    const double value = chosen(static_cast<Eigen::Index>(k));
    if (!std::isfinite(value)) {
      throw InvalidInput("pose " + to_string(specification.chosen[k]), "a finite value",
                         format_value(value));
    }
    pose(static_cast<int>(specification.chosen[k])) = value;
  }
  return pose;
}

std::string describe_pose(const PoseSpecification& specification, const Pose& chosen) {
  std::ostringstream names;
  std::ostringstream values;
  values.precision(6);
  for (std::size_t k = 0; k < specification.chosen.size(); ++k) {
    const Coordinate c = specification.chosen[k];
    const double value =
        k < static_cast<std::size_t>(chosen.size()) ? chosen(static_cast<Eigen::Index>(k)) : 0.0;
    names << (k > 0 ? ", " : "") << to_string(c);
    values << (k > 0 ? ", " : "");
    if (is_angle(c)) {
      values << value / kDegree << " deg";
    } else {
      values << value * 1e3 << " mm";
    }
  }
  return "(" + names.str() + ") = (" + values.str() + ")";
}

namespace {

void validate_pose(const PoseSpecification& pose) {
  if (pose.chosen.empty() || pose.chosen.size() > static_cast<std::size_t>(kCoordinateCount)) {
    throw InvalidInput("pose.coordinates", "one to six of x, y, z, roll, pitch, yaw",
                       std::to_string(pose.chosen.size()) + " coordinates");
  }
  std::array<int, kCoordinateCount> seen{};
  for (const Coordinate c : pose.chosen) {
    const int k = static_cast<int>(c);
    if (k < 0 || k >= kCoordinateCount) {
      throw InvalidInput("pose.coordinates", "x, y, z, roll, pitch or yaw",
                         "coordinate " + std::to_string(k));
    }
    if (++seen[k] > 1) {
      throw InvalidInput("pose.coordinates", "each coordinate once", to_string(c) + " twice");
    }
  }
  for (int k = 0; k < kCoordinateCount; ++k) {
    const bool chosen = seen[k] > 0;
    if (chosen != (pose.role[k] == CoordinateRole::chosen)) {
      throw InvalidInput("pose.kept", "the coordinates not in pose.coordinates",
                         to_string(static_cast<Coordinate>(k)) +
                             (chosen ? " both chosen and kept or free" : " marked chosen"));
    }
  }
  if (!pose.reference.allFinite()) {
    throw InvalidInput("pose.reference", "finite values", "a non-finite one");
  }
  // Euler angles (ZYX) are defined away from pitch = +-90 deg (gimbal lock).
  if (std::abs(pose.reference(4)) >= 0.5 * kPi) {
    throw InvalidInput("pose.reference.pitch", "a pitch within (-90, 90) deg",
                       format_value(pose.reference(4) / kDegree) + " deg");
  }
}

}  // namespace

void validate(const Design& design) {
  validate_pose(design.pose);
  const engine::Structure& s = design.reference;
  if (s.output_nodes().size() != 1) {
    throw InvalidInput("platform.point", "one output node (P)",
                       std::to_string(s.output_nodes().size()));
  }
  if (!design.elements.empty() &&
      design.elements.size() != static_cast<std::size_t>(s.element_count())) {
    throw InvalidInput("elements", std::to_string(s.element_count()) + " element descriptions",
                       std::to_string(design.elements.size()));
  }
  for (std::size_t l = 0; l < design.legs.size(); ++l) {
    for (const int e : design.legs[l].elements) {
      if (e < 0 || e >= s.element_count()) {
        throw InvalidInput("legs", "element indices of the reference structure",
                           "leg '" + design.legs[l].name + "' element " + std::to_string(e));
      }
    }
  }
  for (const Actuator& a : design.actuators) {
    if (a.element < 0 || a.element >= s.element_count()) {
      throw InvalidInput("actuators", "element indices of the reference structure",
                         "'" + a.name + "' element " + std::to_string(a.element));
    }
    const auto* joint = std::get_if<engine::JointElement>(&s.element(a.element).kind);
    const JointKind wanted = a.prismatic ? JointKind::prismatic : JointKind::revolute;
    if (joint == nullptr || joint->kind != wanted) {
      throw InvalidInput(
          "actuated", "a revolute or prismatic joint",
          "'" + a.name + "', " + (joint == nullptr ? "not a joint" : to_string(joint->kind)));
    }
    if (!std::isfinite(a.reference_value)) {
      throw InvalidInput("reference", "a finite actuator value", "'" + a.name + "'");
    }
    if (a.leg < -1 || a.leg >= static_cast<int>(design.legs.size())) {
      throw InvalidInput("actuators", "a leg index", std::to_string(a.leg));
    }
  }
}

}  // namespace msa::parallel
