#pragma once
// The study tests' check of bad study files: each edit of a valid study text is refused with a
// DesignFileError whose message is one line holding the expected text (the key, the location).

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "msa/io/design_yaml.hpp"
#include "support/examples.hpp"

namespace msa::study::test_support {

/// `replace` in the valid text becomes `with`; the message must contain `expected`.
struct TextEdit {
  std::string replace, with, expected;
};

/// Every edit of `text` is refused by `parse` (a function of the edited text) with a one-line
/// message containing its `expected` and beginning with `prefix`.
template <class Parse>
void expect_located_errors(const std::string& text, const std::vector<TextEdit>& edits,
                           const Parse& parse, const std::string& prefix = "") {
  for (const TextEdit& edit : edits) {
    const std::string edited = msa::test::with(text, edit.replace, edit.with);
    try {
      parse(edited);
      ADD_FAILURE() << "accepted: " << edit.with;
    } catch (const io::DesignFileError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(edit.expected), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
    }
  }
}

}  // namespace msa::study::test_support
