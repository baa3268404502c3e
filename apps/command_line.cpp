// The command line (../shared/docs/interface.md): parsing, the subcommand table, and the mapping
// of every failure to its exit status: 0 success, 2 bad input, 3 unreachable or singular pose, 4
// the environment failed (a missing tool, an unwritable output, a full disk), other: a defect
// (docs/reliability.md). main.cpp runs it; fuzz/fuzz_command_line.cpp parses with it.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/robot/pose.hpp"
#include "msa/sys/text.hpp"

namespace {

// Every message is one line of printable text, bounded: the values it echoes were already cut
// and escaped where they were quoted (sys::quoted); this is the last guard for anything else
// (a library's message, an argument CLI11 echoes).
std::string one_line(const std::string& text) {
  std::string line = msa::sys::escaped(text, 2000);
  while (!line.empty() && line.back() == ' ') {
    line.pop_back();
  }
  return line;
}

int report(const std::string& message, int status) {
  std::cerr << "msa-stiffness: error: " << one_line(message) << '\n';
  return status;
}

// A design-file message already starts with FILE:LINE:COLUMN (the form editors and compilers use),
// so it is printed as it is, the same text as the library's DesignFileError.
int report_design_error(const std::string& message) {
  std::cerr << one_line(message) << '\n';
  return 2;
}

// CLI11 reports a missing required option or subcommand before arguments it did not expect, so a
// misspelt flag (--lnk) or subcommand would be reported as a missing one: name them first, in the
// order given.
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error, int argc,
                                char** argv) {
  const bool required = dynamic_cast<const CLI::RequiredError*>(&error) != nullptr;
  const bool extras = dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr;
  std::vector<std::string> unexpected = app.remaining(true);
  if ((!required && !extras) || unexpected.empty()) {
    return error.what();
  }
  std::vector<std::string> ordered;
  for (int i = 1; i < argc; ++i) {
    const auto found = std::find(unexpected.begin(), unexpected.end(), argv[i]);
    if (found != unexpected.end()) {
      ordered.push_back(*found);
      unexpected.erase(found);
    }
  }
  ordered.insert(ordered.end(), unexpected.begin(), unexpected.end());
  if (app.get_subcommands().empty() && ordered.front().rfind('-', 0) != 0) {
    std::string known;
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + command->get_name();
    }
    return "unknown subcommand " + msa::sys::quoted(ordered.front()) +
           ", expected one of: " + known;
  }
  std::string list;
  for (const std::string& argument : ordered) {
    list += (list.empty() ? "" : " ") + argument;
  }
  return std::string(ordered.size() == 1 ? "unexpected argument: " : "unexpected arguments: ") +
         list;
}

// CLI11 lets an option take the next flag as its value (`--orientation --mode +-+` reads
// "--mode" as the orientation) and takes `--mode=` as an empty value, then blames what follows:
// a value-taking option given nothing, or followed by another flag, is named here instead.
void check_option_values(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) {
    return;
  }
  const CLI::App* command = nullptr;
  for (const CLI::App* candidate : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (candidate->get_name() == argv[1]) {
      command = candidate;
    }
  }
  if (command == nullptr) {
    return;
  }
  for (int k = 2; k < argc; ++k) {
    const std::string argument = argv[k];
    if (argument == "--") {
      return;
    }
    if (argument.rfind("--", 0) != 0) {
      continue;
    }
    const std::size_t equals = argument.find('=');
    const std::string name = argument.substr(0, equals);
    const CLI::Option* option = command->get_option_no_throw(name);
    if (option == nullptr || option->get_expected_min() == 0) {
      continue;  // a flag, or unknown (CLI11 names it)
    }
    if (equals != std::string::npos) {
      if (equals + 1 == argument.size()) {
        throw msa::cli::UsageError(name + ": expected a value after '=', got nothing");
      }
      continue;
    }
    if (k + 1 >= argc) {
      throw msa::cli::UsageError(name + ": expected a value, got nothing");
    }
    const std::string next = argv[k + 1];
    // "--" and a letter is a flag; "---" (a working mode) or "--5" is a value.
    if (next.rfind("--", 0) == 0 && next.size() > 2 &&
        std::isalpha(static_cast<unsigned char>(next[2]))) {
      throw msa::cli::UsageError(name + ": expected a value, got the flag " +
                                 msa::sys::quoted(next));
    }
    ++k;
  }
}

}  // namespace

int msa::cli::run_command_line(int argc, char** argv, bool execute) {
  CLI::App app{
      "msa-stiffness: elastostatic (stiffness) models of parallel manipulators by matrix "
      "structural analysis. SI units; angles in degrees at the command line and in design files.",
      "msa-stiffness"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "msa-stiffness 0.1.0");
  msa::cli::Runner runner;
  msa::cli::add_stiffness_command(app, runner);
  msa::cli::add_deflection_command(app, runner);
  msa::cli::add_ik_command(app, runner);
  msa::cli::add_fk_command(app, runner);
  msa::cli::add_link_command(app, runner);
  msa::cli::add_batch_command(app, runner);
  msa::cli::add_fea_command(app, runner);
  msa::cli::add_map_command(app, runner);
  msa::cli::add_draw_command(app, runner);
  msa::cli::add_sweep_command(app, runner);
  msa::cli::add_optimize_command(app, runner);
  msa::cli::add_compare_command(app, runner);
  msa::cli::add_mechanism_command(app, runner);

  msa::cli::set_invocation(argc, argv);
  try {
    check_option_values(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    return report(parse_error_message(app, error, argc, argv) + " (see msa-stiffness --help)", 2);
  } catch (const msa::cli::UsageError& error) {
    return report(error.what(), 2);
  }
  if (!execute) {
    return 0;
  }

  try {
    const int status = runner();
    // A write error on standard output (a full disk, a closed pipe) is the environment's.
    std::cout.flush();
    if (!std::cout) {
      return report("cannot write to standard output", 4);
    }
    return status;
  } catch (const msa::io::InputFileError& error) {
    return report_design_error(error.what());
  } catch (const msa::EnvironmentFailure& error) {
    return report(error.what(), 4);
  } catch (const std::filesystem::filesystem_error& error) {
    return report(error.what(), 4);
  } catch (const std::bad_alloc&) {
    return report("out of memory", 4);
  } catch (const std::system_error& error) {
    return report(std::string("the system refused: ") + error.what(), 4);
  } catch (const msa::cli::UsageError& error) {
    return report(error.what(), 2);
  } catch (const msa::InvalidInput& error) {
    return report(error.what(), 2);
  } catch (const msa::cli::PoseError& error) {
    return report(error.what(), 3);
  } catch (const msa::robot::Unreachable& error) {  // every robot family's
    return report(error.what(), 3);
  } catch (const msa::SingularConfiguration& error) {
    return report(error.what(), 3);
  } catch (const std::exception& error) {
    return report(std::string("internal error (please report): ") + error.what(), 70);
  }
}
