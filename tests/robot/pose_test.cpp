// The robot layer's pose and its one Unreachable (msa/robot/pose.hpp).
#include "msa/robot/pose.hpp"

#include <gtest/gtest.h>

#include <type_traits>

#include "msa/planar/kinematics.hpp"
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

}  // namespace
}  // namespace msa::robot
