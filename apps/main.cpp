// msa-stiffness: one binary, one subcommand per task (../shared/docs/interface.md).
// Exit status: 0 success, 2 bad input, 3 unreachable or singular pose, other: a defect.
#include <iostream>
#include <string>

#include "commands.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"

namespace {

std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') {
      c = ' ';
    }
  }
  while (!text.empty() && text.back() == ' ') {
    text.pop_back();
  }
  return text;
}

int report(const std::string& message, int status) {
  std::cerr << "msa-stiffness: error: " << one_line(message) << '\n';
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "msa-stiffness: elastostatic (stiffness) models of parallel manipulators by matrix "
      "structural analysis. SI units; angles in degrees at the command line and in design files.",
      "msa-stiffness"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "msa-stiffness 0.1.0");
  msa::cli::Runner runner;
  msa::cli::add_link_command(app, runner);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    return report(std::string(error.what()) + " (see msa-stiffness --help)", 2);
  }

  try {
    return runner();
  } catch (const msa::io::DesignFileError& error) {
    return report(error.what(), 2);
  } catch (const msa::cli::UsageError& error) {
    return report(error.what(), 2);
  } catch (const msa::InvalidInput& error) {
    return report(error.what(), 2);
  } catch (const msa::cli::PoseError& error) {
    return report(error.what(), 3);
  } catch (const msa::SingularConfiguration& error) {
    return report(error.what(), 3);
  } catch (const std::exception& error) {
    return report(std::string("internal error (please report): ") + error.what(), 70);
  }
}
