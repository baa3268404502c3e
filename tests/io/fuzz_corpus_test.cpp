// The fuzzers' seed corpora (fuzz/corpus), findings included, replayed in the ordinary test suite:
// each input ends in a documented outcome (a valid design or pose list, or one located one-line
// InputFileError), so a fixed finding stays fixed without running libFuzzer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "msa/io/design_yaml.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/planar/batch.hpp"
#include "msa/study/study_yaml.hpp"
// The mechanism harness's own checks (the fuzz directory is not on the include path).
#include "../../fuzz/mechanism_outcome.hpp"

namespace msa::io {
namespace {

const std::filesystem::path kCorpus = std::filesystem::path(MSA_SOURCE_DIR) / "fuzz" / "corpus";

std::string read(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

void expect_one_located_line(const std::string& message, const std::string& source) {
  EXPECT_EQ(message.rfind(source, 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_LT(message.size(), 2000u);
}

TEST(FuzzCorpus, DesignInputsEndInADocumentedOutcome) {
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus / "design")) {
    ++inputs;
    // The fuzzer feeds every reader the same bytes (fuzz/fuzz_design.cpp).
    const std::string text = read(entry.path());
    int read_by = 0;
    try {
      parse_design(text, "<corpus>");
      ++read_by;
    } catch (const DesignFileError& error) {
      expect_one_located_line(error.what(), "<corpus>");
    }
    try {
      parse_mechanism(text, "<corpus>");
      ++read_by;
    } catch (const DesignFileError& error) {
      expect_one_located_line(error.what(), "<corpus>");
    }
    try {
      parse_planar_design(text, "<corpus>");
      ++read_by;
    } catch (const DesignFileError& error) {
      expect_one_located_line(error.what(), "<corpus>");
    }
    EXPECT_LE(read_by, 1) << entry.path();  // the kinds exclude each other
  }
  EXPECT_GE(inputs, 8);
}

TEST(FuzzCorpus, PoseInputsEndInADocumentedOutcome) {
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus / "poses")) {
    ++inputs;
    // With each robot's pose coordinates, as fuzz/fuzz_poses.cpp reads them.
    for (const robot::PoseCoordinates* coordinates :
         {&euler_pose_columns(), &planar::pose_coordinates()}) {
      std::istringstream in(read(entry.path()));
      try {
        PoseCsvReader reader(in, "<corpus>", *coordinates);
        std::vector<robot::Pose> poses;
        std::vector<std::string> extras;
        const bool pass_through = !reader.extra_columns().empty();
        while (reader.read(100, poses, pass_through ? &extras : nullptr) > 0) {
        }
        EXPECT_EQ(poses.size(), reader.rows());
      } catch (const InputFileError& error) {
        expect_one_located_line(error.what(), "<corpus>:");
      }
    }
  }
  EXPECT_GE(inputs, 6);
}

TEST(FuzzCorpus, StudyInputsEndInADocumentedOutcome) {
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus / "study")) {
    ++inputs;
    try {
      const study::Study s = study::parse_study(read(entry.path()), "<corpus>",
                                                std::string(MSA_SOURCE_DIR) + "/examples");
      EXPECT_GT(study::sweep_size(s), 0u);
    } catch (const DesignFileError& error) {
      EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
    }
  }
  EXPECT_GE(inputs, 2);
}

// Every mechanism seed, findings included, through the harness's checks (fuzz/fuzz_mechanism.cpp):
// refused with one located line, or read with finite results. Both outcomes occur.
TEST(FuzzCorpus, MechanismInputsEndInADocumentedOutcome) {
  int refused = 0;
  int accepted = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kCorpus / "mechanism")) {
    try {
      const fuzz::MechanismOutcome outcome =
          fuzz::mechanism_outcome(read(entry.path()), "<corpus>");
      ++(outcome == fuzz::MechanismOutcome::read ? accepted : refused);
    } catch (const fuzz::Undocumented& finding) {
      ADD_FAILURE() << entry.path() << ": " << finding.what;
    }
  }
  EXPECT_GE(refused, 10);
  EXPECT_GE(accepted, 10);
}

}  // namespace
}  // namespace msa::io
