// msa-stiffness: one binary, one subcommand per task (../shared/docs/interface.md); the command
// line itself is apps/command_line.cpp.
#include "commands.hpp"
#include "msa/sys/cleanup.hpp"

int main(int argc, char** argv) {
  // Interrupted, the program removes its temporary outputs and kills its children.
  msa::sys::install_cleanup_on_signals();
  return msa::cli::run_command_line(argc, argv);
}
