#pragma once
/// @file
/// The exception thrown for non-physical or malformed input. It keeps the pieces of its message
/// (which quantity, what was expected, what was given) so that the design-file reader can prefix
/// the file location and key and the command line can print it as one line.

#include <stdexcept>
#include <string>

namespace msa {

class InvalidInput : public std::invalid_argument {
 public:
  /// @param quantity the name of the offending quantity, e.g. "E" or "section.radial"
  /// @param expected what a valid value is, e.g. "a finite value > 0 (Pa)"
  /// @param got the offending value as text
  InvalidInput(std::string quantity, std::string expected, std::string got);

  const std::string& quantity() const { return quantity_; }
  const std::string& expected() const { return expected_; }
  const std::string& got() const { return got_; }

 private:
  std::string quantity_;
  std::string expected_;
  std::string got_;
};

/// Formats a double for messages with enough digits to be read back exactly.
std::string format_value(double value);

/// Throws InvalidInput unless value is finite and > 0.
void require_positive(const std::string& quantity, double value, const std::string& unit);

/// Throws InvalidInput unless low <= value <= high (finite): the physically meaningful range of a
/// quantity, so that no later product or quotient overflows (docs/reliability.md lists them).
void require_in_range(const std::string& quantity, double value, double low, double high,
                      const std::string& unit);

}  // namespace msa

namespace msa {

/// Thrown when a structure cannot carry load as modelled: its MSA system is singular (a mechanism
/// with an internal mobility, dependent passive joints) or a pose is singular. The command line
/// reports it with exit status 3.
class SingularConfiguration : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace msa

namespace msa {

/// The environment failed, not the input nor the program: a missing external tool (ccx,
/// matplotlib), an output that cannot be written, a full disk, a child process that timed out.
/// The message gives the reason (strerror); the command line reports it with exit status 4.
class EnvironmentFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace msa
