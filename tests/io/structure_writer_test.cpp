// Any structure written as a mechanism file (io::structure_to_mechanism_yaml) reads back to the
// same structure: the same condensed stiffness, node for node and element for element.
#include "msa/io/structure_writer.hpp"

#include <gtest/gtest.h>

#include "msa/io/mechanism_yaml.hpp"
#include "support/examples.hpp"

namespace msa::io {
namespace {

using msa::test::kExamples;

std::vector<std::string> element_names(const Mechanism& mechanism) {
  std::vector<std::string> names;
  for (const MechanismElement& element : mechanism.elements) {
    names.push_back(element.name);
  }
  return names;
}

// Every number is written as its shortest exact decimal, so the structure read back holds the
// same doubles: the beams' and arcs' compliances come back as `compliance` elements (the same
// 6x6), joints with the same axes; the condensation then does the same arithmetic but for the
// order of the elements' kinds (none changes here): 1e-12 relative allows for a different
// summation order of the rigid bodies' blocks.
TEST(StructureWriter, MechanismFilesReadBackToTheSameStiffness) {
  for (const char* file : {"mechanisms/delta.yaml", "mechanisms/wrist-rehab-home.yaml",
                           "mechanisms/wrist-rehab-elastic-platform.yaml"}) {
    SCOPED_TRACE(file);
    const Mechanism original = load_mechanism(std::string(kExamples) + "/" + file);
    const std::string text = structure_to_mechanism_yaml(
        original.structure, original.name, element_names(original), original.wrench, "test");
    const Mechanism copy = parse_mechanism(text, "copy.yaml");
    ASSERT_EQ(copy.structure.node_count(), original.structure.node_count());
    ASSERT_EQ(copy.structure.element_count(), original.structure.element_count());
    engine::StructureData a, b;
    const Matrix6d Ka = engine::output_stiffness(original.structure, a);
    const Matrix6d Kb = engine::output_stiffness(copy.structure, b);
    EXPECT_LT((Ka - Kb).norm(), 1e-12 * Ka.norm());
    ASSERT_EQ(copy.wrench.has_value(), original.wrench.has_value());
    if (original.wrench) {
      EXPECT_EQ(*copy.wrench, *original.wrench);
    }
    for (int n = 0; n < copy.structure.node_count(); ++n) {
      EXPECT_EQ(copy.structure.position(n), original.structure.position(n));
      EXPECT_EQ(copy.structure.is_grounded(n), original.structure.is_grounded(n));
    }
    EXPECT_EQ(element_names(copy), element_names(original));
  }
}

}  // namespace
}  // namespace msa::io
