// The registration of the robots a study can vary (include/msa/study/robot.hpp): one StudyRobot
// per alternative of RobotDesign, in the same order.
#include "msa/study/robot.hpp"

#include <cstdio>
#include <cstdlib>

#include "msa/constants.hpp"

namespace msa::study {

namespace {

bool is_angle_coordinate(const robot::PoseCoordinates& coordinates, int j) {
  return std::string(coordinates.units[static_cast<std::size_t>(j)]) == "deg";
}

// An angle back in degrees, rounded to 12 significant digits: a workspace's 15 deg is
// 15 * kDegree inside, and the division gives 14.999999999999998 (one ulp off), which designs.csv
// and report.json would print. 12 digits resolve 1e-7 deg at the largest accepted angle (1e5
// deg), far below any pose a file or a grid gives, and read back as the value written.
double degrees_as_written(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", radians / kDegree);
  return std::strtod(text, nullptr);
}

}  // namespace

robot::Pose pose_as_written(const robot::PoseCoordinates& coordinates, const robot::Pose& si) {
  robot::Pose written = si;
  for (int j = 0; j < si.size(); ++j) {
    written(j) = is_angle_coordinate(coordinates, j) ? degrees_as_written(si(j)) : si(j);
  }
  return written;
}

robot::Pose pose_in_si(const robot::PoseCoordinates& coordinates, const robot::Pose& written) {
  robot::Pose si = written;
  for (int j = 0; j < written.size(); ++j) {
    si(j) = is_angle_coordinate(coordinates, j) ? written(j) * kDegree : written(j);
  }
  return si;
}

std::string to_string(const WorkingMode& mode) {
  std::string text;
  for (const int sign : mode) {
    text += sign < 0 ? '-' : '+';
  }
  return text;
}

const std::vector<StudyRobot>& study_robots() {
  static const std::vector<StudyRobot> robots{spherical_study_robot(), planar_study_robot(),
                                              parallel_study_robot()};
  static_assert(std::variant_size_v<RobotDesign> == 3, "one StudyRobot per robot design");
  return robots;
}

const StudyRobot& study_robot(const RobotDesign& design) {
  return study_robots()[design.index()];
}

const StudyRobot* find_study_robot(const std::string& name) {
  for (const StudyRobot& robot : study_robots()) {
    if (robot.name == name) {
      return &robot;
    }
  }
  return nullptr;
}

std::string design_name(const RobotDesign& design) {
  return std::visit([](const auto& d) { return d.name; }, design);
}

}  // namespace msa::study
