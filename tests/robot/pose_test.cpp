// The robot layer's pose and its one Unreachable (msa/robot/pose.hpp).
#include "msa/robot/pose.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "msa/errors.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/planar/kinematics.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/types.hpp"

namespace msa::robot {
namespace {

// One type for every family: the CLI's exit status 3 and Python's UnreachableError catch it once.
static_assert(std::is_same_v<spm::Unreachable, Unreachable>);
static_assert(std::is_same_v<planar::Unreachable, Unreachable>);

TEST(RobotPose, UnreachableOfEitherRobotIsTheRobotLayers) {
  // A planar pose 10 m away from the default design (legs well under 1 m long): the family's
  // own message, thrown as robot::Unreachable.
  const planar::Design design = planar::default_design();
  try {
    planar::checked_inverse_kinematics(design, planar::Pose(10.0, 0.0, 0.0), design.working_mode);
    FAIL() << "the pose is out of reach";
  } catch (const Unreachable& error) {
    EXPECT_NE(std::string(error.what()).find("out of reach of leg"), std::string::npos)
        << error.what();
  }
}

TEST(RobotPose, HoldsOneToSixCoordinatesInline) {
  static_assert(Pose::MaxRowsAtCompileTime == kMaxPoseCoordinates);
  // The six values inline, with the size and alignment padding (a heap pointer would not hold
  // them).
  static_assert(sizeof(Pose) >= sizeof(double) * kMaxPoseCoordinates && sizeof(Pose) <= 64);
  for (int n = 1; n <= kMaxPoseCoordinates; ++n) {
    Pose pose = Pose::LinSpaced(n, 1.0, static_cast<double>(n));
    EXPECT_EQ(pose.size(), n);
    EXPECT_EQ(pose(n - 1), n);
  }
  const Vector3d three(1.0, 2.0, 3.0);
  const Pose from_three = three;  // the spherical and planar robots' 3-vectors
  EXPECT_EQ(from_three.size(), 3);
  EXPECT_EQ(Vector3d(from_three), three);
}

// Fake robots for the generic code: a hexapod's six coordinates and a 1-DOF robot's one.
const PoseCoordinates kSix{{"x", "y", "z", "roll", "pitch", "yaw"},
                           {"m", "m", "m", "deg", "deg", "deg"},
                           "the platform's position in m and its ZYX angles in degrees",
                           "in m and degrees",
                           "x, y, z in m, roll, pitch, yaw in deg",
                           6};
const PoseCoordinates kOne{{"q"}, {"m"}, "the slide's position in m", "in m", "q in m", 1};

TEST(RobotPose, PoseFilesOfSixCoordinatesInAnyColumnOrder) {
  // The pose columns shuffled around two passed-through ones: each coordinate from its column,
  // the other fields kept as written, in order.
  std::istringstream in(
      "id,yaw,x,note,y,z,pitch,roll\n"
      "7,30,0.1,\"a, b\",0.2,0.6,-5,2.5\n"
      "8,0,0,c,0,0.5,0,0\n");
  io::PoseCsvReader reader(in, "six.csv", kSix);
  std::vector<Pose> poses;
  std::vector<std::string> extras;
  ASSERT_EQ(reader.read(10, poses, &extras), 2u);
  ASSERT_EQ(poses[0].size(), 6);
  EXPECT_EQ(Vector6d(poses[0]), (Vector6d() << 0.1, 0.2, 0.6, 2.5, -5, 30).finished());
  EXPECT_EQ(Vector6d(poses[1]), (Vector6d() << 0, 0, 0.5, 0, 0, 0).finished());
  EXPECT_EQ(extras, (std::vector<std::string>{"7,\"a, b\"", "8,c"}));
  EXPECT_EQ(reader.extra_columns(), (std::vector<std::string>{"id", "note"}));
  // The fast path (the pose's columns alone, in order) reads the same numbers.
  std::istringstream plain("x,y,z,roll,pitch,yaw\n0.1,0.2,0.6,2.5,-5,30\n");
  io::PoseCsvReader plain_reader(plain, "plain.csv", kSix);
  std::vector<Pose> same;
  ASSERT_EQ(plain_reader.read(10, same), 1u);
  EXPECT_EQ(same[0], poses[0]);
}

TEST(RobotPose, PoseFileErrorsCountTheRobotsCoordinates) {
  const auto message = [](const std::string& text, const PoseCoordinates& coordinates) {
    std::istringstream in(text);
    try {
      io::PoseCsvReader reader(in, "p.csv", coordinates);
      std::vector<Pose> poses;
      while (reader.read(10, poses) > 0) {
      }
    } catch (const io::InputFileError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("x,y,z,roll,pitch\n", kSix),
            "p.csv:1: expected the header 'x,y,z,roll,pitch,yaw' (the platform's position in m "
            "and its ZYX angles in degrees, other columns passed through), got 'x,y,z,roll,pitch'");
  EXPECT_EQ(message("x,y,z,roll,pitch,yaw\n1,2,3,4,5\n", kSix),
            "p.csv:2: expected six finite numbers x,y,z,roll,pitch,yaw in m and degrees (each "
            "within +-100000), got '1,2,3,4,5'");
  EXPECT_EQ(message("q\n0.25\nx\n", kOne),
            "p.csv:3: expected one finite number q in m (each within +-100000), got 'x'");
  std::istringstream one("Q\n0.25\n-0.5\n");
  io::PoseCsvReader reader(one, "one.csv", kOne);
  std::vector<Pose> poses;
  ASSERT_EQ(reader.read(10, poses), 2u);
  EXPECT_EQ(poses[1].size(), 1);
  EXPECT_EQ(poses[1](0), -0.5);
}

TEST(RobotPose, GridsOverAnyTwoOfSixCoordinatesAndOverOne) {
  // Two of six axes, the other four from `at`, row-major (the first axis slowest).
  const std::vector<GridAxis> grid = parse_grid("yaw:-30:30:3,z:0.5:0.6:2", kSix, {});
  ASSERT_EQ(grid.size(), 2u);
  EXPECT_EQ(grid[0].coordinate, 5);
  EXPECT_EQ(grid[1].coordinate, 2);
  Pose at(6);
  at << 0.1, 0.2, 9.0, 1.0, 2.0, 9.0;
  ASSERT_EQ(grid_cells(grid), 6u);
  const Pose last = grid_cell(grid, at, 5);
  EXPECT_EQ(Vector6d(last), (Vector6d() << 0.1, 0.2, 0.6, 1.0, 2.0, 30.0).finished());
  EXPECT_EQ(Vector6d(grid_cell(grid, at, 1)),
            (Vector6d() << 0.1, 0.2, 0.6, 1.0, 2.0, -30.0).finished());
  // A 1-DOF robot: its one coordinate, five cells.
  const std::vector<GridAxis> line = parse_grid("q:0:1:5", kOne, {});
  ASSERT_EQ(grid_cells(line), 5u);
  const Pose q = grid_cell(line, Pose::Zero(1), 3);
  ASSERT_EQ(q.size(), 1);
  EXPECT_EQ(q(0), 0.75);
  // Errors list every coordinate; an axis the robot does not have is refused.
  for (const char* spec : {"phi:0:1:3", "q:0:1:3,q:0:1:3"}) {
    try {
      parse_grid(spec, spec[0] == 'p' ? kSix : kOne, {});
      ADD_FAILURE() << "accepted " << spec;
    } catch (const InvalidInput& error) {
      const std::string expected =
          spec[0] == 'p' ? "AXIS x, y, z, roll, pitch or yaw, x, y, z in m" : "AXIS q, q in m";
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace msa::robot
