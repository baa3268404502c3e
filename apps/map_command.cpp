// msa-stiffness map DESIGN [--mode] --grid SPEC [--at Z,Y,X] --index NAME[,NAME...] [--wrench ...]
//                  --out PREFIX
// Stiffness indices over a grid of orientations: PREFIX.csv, PREFIX.json, PREFIX.png.
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/map.hpp"

namespace msa::cli {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct MapOptions {
  CommonOptions common;
  std::string mode, grid, at = "0,0,0", index, wrench, out, solver = "fast";
  int threads = 0;
  double singularity_threshold = 1e-6;
  std::string command_line;
};

std::string number(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, error == std::errc() ? end : buffer);
}

int run_map(const MapOptions& options) {
  const spm::Design design = io::load_design(options.common.design_path);
  const spm::WorkingMode mode = parse_mode(options.mode, design.legs);
  std::vector<spm::GridAxis> grid;
  try {
    grid = spm::parse_grid(options.grid);
  } catch (const InvalidInput& error) {
    throw UsageError(error.what());
  }
  const std::vector<double> at =
      parse_number_list(options.at, 3, "--at", "three angles Z,Y,X in degrees");
  std::vector<const IndexField*> indices;
  {
    std::stringstream stream(options.index);
    std::string item;
    while (std::getline(stream, item, ',')) {
      const IndexField* field = find_index_field(item);
      if (field == nullptr) {
        throw UsageError("--index: unknown index '" + item + "', expected some of " +
                         index_field_names());
      }
      indices.push_back(field);
    }
  }
  spm::BatchRequest request;
  request.indices = true;
  request.singularity_threshold = options.singularity_threshold;
  request.solver = parse_solver(options.solver);
  for (const IndexField* index : indices) {
    if (std::string(index->name) == "deflection") {
      if (options.wrench.empty()) {
        throw UsageError("--wrench: the index 'deflection' needs --wrench Fx,Fy,Fz,Mx,My,Mz");
      }
      const std::vector<double> w = parse_number_list(options.wrench, 6, "--wrench",
                                                      "six numbers Fx,Fy,Fz (N),Mx,My,Mz (N m)");
      request.deflection = true;
      request.wrench = Eigen::Map<const Vector6d>(w.data());
    }
  }
  // Cells in row-major order over the grid axes (the first axis slowest).
  std::vector<Vector3d> cells;
  const int n0 = grid[0].count;
  const int n1 = grid.size() > 1 ? grid[1].count : 1;
  const auto slot = [](char axis) { return axis == 'z' ? 0 : (axis == 'y' ? 1 : 2); };
  for (int a = 0; a < n0; ++a) {
    for (int b = 0; b < n1; ++b) {
      Vector3d zyx(at[0], at[1], at[2]);
      zyx(slot(grid[0].axis)) = grid[0].value(a);
      if (grid.size() > 1) {
        zyx(slot(grid[1].axis)) = grid[1].value(b);
      }
      cells.push_back(zyx);
    }
  }
  std::vector<Vector3d> radians;
  for (const Vector3d& c : cells) {
    radians.push_back(c * kDegree);
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<spm::PoseResult> results;
  const bool terminal = ::isatty(STDERR_FILENO) == 1 && cells.size() >= 100000;
  spm::evaluate_batch(spm::make_batch_plan(design), radians, mode, request, options.threads,
                      results,
                      terminal ? std::function<void(std::size_t)>([&](std::size_t done) {
                        std::fprintf(stderr, "\r%zu / %zu cells", done, cells.size());
                      })
                               : std::function<void(std::size_t)>());
  if (terminal) {
    std::fprintf(stderr, "\r%40s\r", "");
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Write to temporary names, rename at the end: no half-written output.
  const std::string tag = ".tmp" + std::to_string(::getpid());
  const std::string csv = options.out + ".csv", json = options.out + ".json",
                    png = options.out + ".png";
  {
    std::ofstream file(csv + tag);
    if (!file) {
      throw UsageError("--out: cannot write '" + csv + "'");
    }
    file << "z (deg),y (deg),x (deg),status";
    for (const IndexField* index : indices) {
      file << "," << index->name << " (" << index->unit << ")";
    }
    file << "\n";
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const spm::PoseResult& r = results[k];
      file << number(cells[k](0)) << "," << number(cells[k](1)) << "," << number(cells[k](2)) << ","
           << spm::to_string(r.status);
      for (const IndexField* index : indices) {
        file << "," << (r.status == spm::PoseStatus::ok ? number(index->value(r)) : "");
      }
      file << "\n";
    }
  }
  std::size_t ok = 0;
  for (const spm::PoseResult& r : results) {
    ok += r.status == spm::PoseStatus::ok ? 1 : 0;
  }
  {
    nlohmann::json meta;
    meta["design"] = design.name;
    meta["design_file"] = options.common.design_path;
    meta["mode"] = spm::to_string(mode);
    meta["at_deg"] = at;
    nlohmann::json axes = nlohmann::json::array();
    for (const spm::GridAxis& g : grid) {
      axes.push_back(
          {{"axis", std::string(1, g.axis)}, {"from", g.from}, {"to", g.to}, {"count", g.count}});
    }
    meta["grid"] = axes;
    meta["grid_spec"] = options.grid;
    nlohmann::json names = nlohmann::json::array();
    for (const IndexField* index : indices) {
      names.push_back(index->name);
    }
    meta["indices"] = names;
    nlohmann::json units;
    for (const IndexField& field : index_fields()) {
      units[field.name] = field.unit;
    }
    meta["units"] = units;
    meta["cells"] = cells.size();
    meta["ok_cells"] = ok;
    meta["solver"] = options.solver;
    meta["seconds"] = seconds;
    meta["command_line"] = options.command_line;
    meta["version"] = "msa-stiffness 0.1.0";
    if (request.deflection) {
      meta["wrench"] = std::vector<double>(request.wrench.data(), request.wrench.data() + 6);
    }
    std::ofstream file(json + tag);
    file << meta.dump(2) << "\n";
  }
  // The picture: the Python package's plotting (matplotlib), on the files just written.
  std::filesystem::rename(csv + tag, csv);
  std::filesystem::rename(json + tag, json);
  if (!run_python_module("msa_stiffness.plot", shell_quoted(json), options.out + ".plot.log") ||
      !std::filesystem::exists(png)) {
    std::filesystem::remove(csv);
    std::filesystem::remove(json);
    throw std::runtime_error(
        "plotting the map failed (Debian's python3-matplotlib and the "
        "msa_stiffness package are needed; see " +
        options.out + ".plot.log)");
  }
  std::fprintf(stderr, "map: %zu cells (%zu ok) in %.3f s; wrote %s, %s, %s\n", cells.size(), ok,
               seconds, csv.c_str(), json.c_str(), png.c_str());
  return 0;
}

}  // namespace

void add_map_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* command = app.add_subcommand(
      "map",
      "stiffness indices over a grid of orientations (one or two Euler angles, the others fixed "
      "by --at; deg), written as PREFIX.csv (one row per cell, units in the header), PREFIX.json "
      "(metadata) and PREFIX.png (heat map, unreachable/singular cells masked, home marked)");
  add_common_options(*command, options->common);
  command->add_option("--mode", options->mode, "working mode, one + or - per leg (default all +)");
  command
      ->add_option("--grid", options->grid,
                   "AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT] (AXIS z, y or x; deg) or a wrist "
                   "preset: flexion-extension (y), radial-ulnar (x), pronation-supination (z), "
                   "wrist (y and x)")
      ->required();
  command->add_option("--at", options->at, "the fixed Euler angles Z,Y,X (deg, default 0,0,0)");
  command
      ->add_option("--index", options->index,
                   "min-trans-stiffness, max-trans-stiffness (N/m), min-rot-stiffness, "
                   "max-rot-stiffness (N m/rad), deflection (m, needs --wrench), "
                   "worst-force-deflection (m/N), worst-moment-deflection (rad/(N m)), "
                   "serial-singularity, parallel-singularity (0..1)")
      ->required();
  command->add_option("--wrench", options->wrench, "Fx,Fy,Fz,Mx,My,Mz at O (N, N m)");
  command->add_option("--out", options->out, "output prefix")->required();
  add_solver_option(*command, options->solver);
  command->add_option("--threads", options->threads, "threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  command
      ->add_option("--singularity-threshold", options->singularity_threshold,
                   "cells whose singularity measure (0..1) is below this are masked (default 1e-6)")
      ->check(CLI::Range(0.0, 1.0));
  command->callback([options, &runner, command] {
    options->command_line = "msa-stiffness map " + options->common.design_path + " --grid " +
                            options->grid + " --index " + options->index + " --at " + options->at +
                            (options->mode.empty() ? "" : " --mode " + options->mode) +
                            (options->wrench.empty() ? "" : " --wrench " + options->wrench) +
                            " --out " + options->out;
    (void)command;
    runner = [options] { return run_map(*options); };
  });
}

}  // namespace msa::cli
