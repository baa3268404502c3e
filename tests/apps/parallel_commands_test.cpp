// robot: parallel on the command line (docs/parallel-robot.md): what a review found misleading,
// each now an exit status and a whole one-line message.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace parallel_commands_test {

class ParallelCommands : public test::CommandTest {};

std::string example(const char* name) {
  return test::quoted(test::kExamples + "parallel/" + name);
}

// --singularity-threshold applies to a parallel design's pose commands as to the others': the
// hexapod at its reference assembly has a parallel measure of 0.077 (M53), below 0.5.
TEST_F(ParallelCommands, TheSingularityThresholdRefusesAPoseNearASingularity) {
  const std::string message =
      error("stiffness " + example("hexapod.yaml") + " --singularity-threshold 0.5", 3);
  EXPECT_NE(message.find("is singular: singularity measures serial 0.139893, parallel 0.0771743 "
                         "(below --singularity-threshold 0.5)"),
            std::string::npos)
      << message;
  EXPECT_EQ(run("ik " + example("hexapod.yaml") + " --singularity-threshold 0.05").status, 0);
  const test::RunResult ik = run("ik " + example("hexapod.yaml"));
  EXPECT_NE(ik.out.find("singularity measures (1 best, 0 singular): serial 0.14, parallel 0.0772"),
            std::string::npos)
      << ik.out;
}

// fk of actuator values outside their range (the hexapod's 0.45 .. 0.65 m stroke) is no
// assembly of the robot, as ik of a pose that needs them.
TEST_F(ParallelCommands, ForwardKinematicsKeepsTheActuatorsRanges) {
  const std::string message =
      error("fk " + example("hexapod.yaml") + " --theta 0.7,0.7,0.7,0.7,0.7,0.7", 3);
  EXPECT_NE(message.find("actuator 'actuator a 1' at 0.7 m is outside its range 0.45 m .. 0.65 m"),
            std::string::npos)
      << message;
  EXPECT_EQ(run("fk " + example("hexapod.yaml") + " --theta 0.6,0.6,0.6,0.6,0.6,0.6").status, 0);
}

// --curve was silently ignored (exit 0, no file).
TEST_F(ParallelCommands, ACurveIsRefusedRatherThanIgnored) {
  const std::string message =
      error("deflection " + example("delta.yaml") + " --nonlinear --curve " +
                test::quoted((dir_ / "c.csv").string()),
            2);
  EXPECT_NE(message.find("--curve is not available for a parallel design yet"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "c.csv"));
}

// The unreachable message said "... have no solution near" and stopped.
TEST_F(ParallelCommands, AnUnreachablePoseSaysWhy) {
  const std::string message = error("ik " + example("delta.yaml") + " --pose 0,0,-0.8", 3);
  EXPECT_NE(message.find("the equations of leg 'leg 1' have no solution on the way from the "
                         "reference assembly (the leg cannot reach its platform joint there)"),
            std::string::npos)
      << message;
}

}  // namespace parallel_commands_test
}  // namespace msa

namespace msa {
namespace parallel_commands_test {

// compare fed the Delta's x, y, z to the wrist written as a parallel file as its yaw, pitch and
// roll (exit 0, numbers of other poses), and a hexapod's six as "pose: expected 3 coordinates".
TEST_F(ParallelCommands, CompareRefusesDesignsWithOtherPoseCoordinates) {
  for (const char* other : {"spherical-3rrr.yaml", "hexapod.yaml"}) {
    const std::string message =
        error("compare " + example("delta.yaml") + " " + example(other) +
                  " --workspace x:-0.1:0.1:3 --index effective-rot-stiffness --out " +
                  test::quoted((dir_ / "c").string()),
              2);
    EXPECT_NE(message.find("expected designs with the same pose coordinates (one workspace)"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("(x,y,z) and"), std::string::npos) << message;
  }
}

}  // namespace parallel_commands_test
}  // namespace msa
