#pragma once
// The subcommand table: each subcommand lives in its own file and registers itself here.

#include "cli_common.hpp"

namespace msa::cli {

/// Parses the arguments and runs the subcommand; returns the exit status (every exception is
/// mapped to one, command_line.cpp). `execute` false stops after parsing (the fuzzer's mode).
int run_command_line(int argc, char** argv, bool execute = true);

void add_stiffness_command(CLI::App& app, Runner& runner);
void add_deflection_command(CLI::App& app, Runner& runner);
void add_ik_command(CLI::App& app, Runner& runner);
void add_fk_command(CLI::App& app, Runner& runner);
void add_link_command(CLI::App& app, Runner& runner);
void add_batch_command(CLI::App& app, Runner& runner);
void add_fea_command(CLI::App& app, Runner& runner);
void add_map_command(CLI::App& app, Runner& runner);
void add_draw_command(CLI::App& app, Runner& runner);
void add_sweep_command(CLI::App& app, Runner& runner);
void add_optimize_command(CLI::App& app, Runner& runner);
void add_compare_command(CLI::App& app, Runner& runner);
void add_mechanism_command(CLI::App& app, Runner& runner);

}  // namespace msa::cli
