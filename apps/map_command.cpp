// msa-stiffness map DESIGN [--mode] --grid SPEC [--at Z,Y,X] --index NAME[,NAME...] [--wrench ...]
//                  --out PREFIX
// Stiffness indices over a grid of orientations: PREFIX.csv, PREFIX.json, PREFIX.png.
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/npy.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/map.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"
#include "progress.hpp"
#include "robots.hpp"

namespace msa::cli {

namespace {
struct MapOptions {
  CommonOptions common;
  std::string mode, grid, at, index, wrench, out, solver = "fast";
  std::string wrench_frame = "base";
  int threads = 0;
  double singularity_threshold = 1e-6;
  double linear_tolerance = 0.05;
  std::string point = "centre";
  std::string cut;  ///< NAME:MIN
  std::optional<double> vmin, vmax;
  bool log = false;
  int contours = 0;
  std::string cmap = "viridis";
  std::string format = "png";
  bool quiet = false;
  bool progress = false;  ///< --progress: also when stderr is not a terminal
  bool npz = false;
};

// Colour maps offered (matplotlib's names): checked here so that a typo is a usage error (exit
// 2), not a failure of the plotting child.
const std::vector<std::string> kColourMaps{"viridis", "plasma",   "inferno",  "magma",
                                           "cividis", "turbo",    "coolwarm", "RdYlGn",
                                           "RdYlBu",  "Spectral", "Greys",    "Blues"};

struct Cut {
  const robot::PoseIndex* index = nullptr;
  double min = 0.0;
};

// --cut NAME:MIN: cells whose index is below MIN (the index's unit) are `below-cut`.
Cut parse_cut(const std::string& text) {
  Cut cut;
  if (text.empty()) {
    return cut;
  }
  const std::size_t colon = text.rfind(':');
  const std::string name = text.substr(0, colon == std::string::npos ? text.size() : colon);
  cut.index = robot::find_pose_index(name);
  const std::string value = colon == std::string::npos ? "" : text.substr(colon + 1);
  const char* end = value.data() + value.size();
  const auto [stop, error] = std::from_chars(value.data(), end, cut.min);
  if (cut.index == nullptr || value.empty() || error != std::errc() || stop != end ||
      !std::isfinite(cut.min)) {
    throw UsageError("--cut: expected NAME:MIN with NAME one of " + robot::pose_index_names() +
                     " and MIN a finite number in its unit, got " + sys::quoted(text));
  }
  return cut;
}

int run_map(const MapOptions& options) {
  check_output_prefix(options.out, "--out");
  robot::BatchRequest request;
  const PoseSpace space =
      load_pose_space(options.common, options.mode, options.point, request.point);
  std::vector<robot::GridAxis> grid;
  try {
    grid = robot::parse_grid(options.grid, space.columns, space.grid_presets);
  } catch (const InvalidInput& error) {
    throw UsageError(error.what());
  }
  // The coordinates off the grid, as written (--at, else the robot's defaults).
  const robot::Pose at_values =
      parse_fixed_coordinates(options.at, space.columns, space.at_default, space.at_description);
  const std::vector<double> at(at_values.data(), at_values.data() + at_values.size());
  const std::vector<const robot::PoseIndex*> indices = parse_index_list(options.index, true);
  const Cut cut = parse_cut(options.cut);
  for (const auto& [flag, value] : {std::pair{"--vmin", options.vmin}, {"--vmax", options.vmax}}) {
    if (value && !std::isfinite(*value)) {
      throw UsageError(std::string(flag) + ": expected a finite number, got " +
                       format_value(*value));
    }
  }
  if (options.vmin && options.vmax && !(*options.vmin < *options.vmax)) {
    throw UsageError("--vmax: expected a value above --vmin, got " + format_value(*options.vmax));
  }
  if (options.log &&
      ((options.vmin && !(*options.vmin > 0)) || (options.vmax && !(*options.vmax > 0)))) {
    throw UsageError("--log: expected a positive --vmin and --vmax for a log colour scale");
  }
  request.indices = true;
  request.singularity_threshold = options.singularity_threshold;
  request.solver = parse_solver(options.solver);
  request.linear_tolerance = options.linear_tolerance;
  request_indices(request, indices, options.wrench, options.wrench_frame);
  // All three outputs appear together or not at all, and the previous ones stay if anything
  // fails (sys::OutputFiles; the picture is drawn into a temporary file beside PREFIX.png).
  sys::OutputFiles outputs;
  outputs.add_input(options.common.design_path, "DESIGN");
  const std::string csv = options.out + ".csv", json = options.out + ".json",
                    png = options.out + "." + options.format;
  std::ostream& csv_file = outputs.open(csv, "--out");
  std::ostream& json_file = outputs.open(json, "--out");
  const std::string png_temporary = outputs.reserve(png, "--out");
  const std::string npz = options.out + ".npz";
  std::ostream* npz_file = options.npz ? &outputs.open(npz, "--out") : nullptr;
  // For --npz the whole grid is kept (8 bytes per cell and index, 1 for the status).
  std::vector<std::vector<double>> grid_values(options.npz ? indices.size() : 0);
  std::vector<signed char> grid_status;

  for (int k = 0; k < space.columns.count; ++k) {
    const auto c = static_cast<std::size_t>(k);
    csv_file << space.columns.names[c] << " (" << space.columns.units[c] << "),";
  }
  csv_file << "status";
  for (const robot::PoseIndex* index : indices) {
    csv_file << "," << index->name << " (" << robot::index_unit(*index, request) << ")";
  }
  csv_file << "\n";
  // Cells in row-major order over the grid axes (the first axis slowest), evaluated and written
  // in chunks: memory stays bounded whatever the grid's size.
  const std::size_t n0 = static_cast<std::size_t>(grid[0].count);
  const std::size_t n1 = grid.size() > 1 ? static_cast<std::size_t>(grid[1].count) : 1;
  const std::size_t total = robot::grid_cells(grid);
  const auto cell = [&](std::size_t k) { return robot::grid_cell(grid, at_values, k); };
  // Progress for grids of at least 100,000 cells, or any with --progress (apps/progress.hpp).
  ProgressPrinter bar(total >= 100000 || options.progress
                          ? progress_mode(options.quiet, options.progress)
                          : ProgressMode::off,
                      "map", total, "cells");
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<robot::Pose> cells;
  std::vector<robot::PoseResult> results;
  std::size_t ok = 0, below_cut = 0;
  std::map<std::string, std::size_t> status_counts;  // of the status column (below-cut too)
  std::string text;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t first = 0; first < total; first += kChunk) {
    const std::size_t last = std::min(total, first + kChunk);
    cells.clear();
    for (std::size_t k = first; k < last; ++k) {
      cells.push_back(cell(k));
    }
    space.evaluate(cells, request, options.threads, results, bar.callback(first));
    text.clear();
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const robot::PoseResult& r = results[k];
      const bool cell_cut = r.status == robot::PoseStatus::ok && cut.index != nullptr &&
                            !(cut.index->value(r) >= cut.min);
      const bool cell_ok = r.status == robot::PoseStatus::ok && !cell_cut;
      const std::string status = cell_cut ? std::string("below-cut") : robot::to_string(r.status);
      for (Eigen::Index c = 0; c < cells[k].size(); ++c) {
        text += format_value(cells[k](c)) + ",";  // every coordinate, as the header names them
      }
      text += status;
      ok += cell_ok ? 1 : 0;
      below_cut += cell_cut ? 1 : 0;
      ++status_counts[status];
      for (std::size_t i = 0; i < indices.size(); ++i) {
        // An ok cell has every index; a limit-point or diverged one the load limits (M50, M51).
        const bool defined = !cell_cut && robot::index_defined(*indices[i], r.status);
        const double value = indices[i]->value(r);
        if (defined && !std::isfinite(value)) {
          throw std::logic_error("a result of an ok cell is not finite");
        }
        text += "," + (defined ? format_value(value) : std::string());
        if (options.npz) {
          grid_values[i].push_back(defined ? value : std::nan(""));
        }
      }
      if (options.npz) {
        grid_status.push_back(
            static_cast<signed char>(cell_cut ? robot::kBelowCutCode : static_cast<int>(r.status)));
      }
      text += "\n";
    }
    csv_file << text;
    bar.update(last);
  }
  bar.finish(total);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json meta;
  meta["design"] = space.design_name;
  meta["robot"] = space.robot;
  meta["design_file"] = shown_path(options.common.design_path);
  meta["mode"] = space.mode;
  // The pose's coordinates and the fixed values (their units); at_deg when all are angles.
  nlohmann::json coordinates = nlohmann::json::array();
  bool all_degrees = true;
  for (int k = 0; k < space.columns.count; ++k) {
    const auto c = static_cast<std::size_t>(k);
    coordinates.push_back({{"name", space.columns.names[c]}, {"unit", space.columns.units[c]}});
    all_degrees = all_degrees && std::string(space.columns.units[c]) == "deg";
  }
  meta["coordinates"] = coordinates;
  meta["at"] = at;
  if (all_degrees) {
    meta["at_deg"] = at;
  }
  nlohmann::json axes = nlohmann::json::array();
  for (const robot::GridAxis& g : grid) {
    // The values written out (the one grid expansion, robot::grid_values): readers need not
    // recompute them.
    axes.push_back({{"axis", g.name},
                    {"from", g.from},
                    {"to", g.to},
                    {"count", g.count},
                    {"unit", space.columns.units[g.coordinate]},
                    {"values", robot::grid_values(g)}});
  }
  meta["grid"] = axes;
  meta["grid_spec"] = options.grid;
  meta["preset"] = nullptr;
  for (const auto& [name, spec] : space.grid_presets) {
    if (options.grid == name) {
      meta["preset"] = name;
    }
  }
  meta["point"] = options.point == "tool" ? "tool" : "centre";
  meta["tool_point"] = to_json(space.tool_point);
  meta["output_point"] = space.output_point;
  meta["cut"] = nullptr;
  if (cut.index != nullptr) {
    meta["cut"] = {{"index", cut.index->name}, {"min", cut.min}, {"unit", cut.index->unit}};
  }
  meta["below_cut_cells"] = below_cut;
  nlohmann::json ranges;
  for (const robot::PoseIndex* index : indices) {
    ranges[index->name] = {options.vmin ? nlohmann::json(*options.vmin) : nlohmann::json(),
                           options.vmax ? nlohmann::json(*options.vmax) : nlohmann::json()};
  }
  meta["plot"] = {{"ranges", ranges},
                  {"log", options.log},
                  {"contours", options.contours},
                  {"cmap", options.cmap}};
  meta["singularity_threshold"] = options.singularity_threshold;
  nlohmann::json names = nlohmann::json::array();
  for (const robot::PoseIndex* index : indices) {
    names.push_back(index->name);
  }
  meta["indices"] = names;
  nlohmann::json units;
  for (const robot::PoseIndex& field : robot::pose_indices()) {
    units[field.name] = robot::index_unit(field, request);
  }
  meta["units"] = units;
  meta["cells"] = total;
  meta["ok_cells"] = ok;
  // Every status of the CSV's column, 0 for those absent (below-cut: with --cut only).
  nlohmann::json counts;
  for (const robot::PoseStatus status : robot::pose_statuses()) {
    counts[robot::to_string(status)] = status_counts[robot::to_string(status)];
  }
  counts["below-cut"] = below_cut;
  meta["status_counts"] = counts;
  if (request.load_limits) {
    // The load path's limits (M50, M51): searched up to the cap, located to the tolerance.
    meta["load_limits"] = {{"cap", robot::kLoadFactorCap},
                           {"tolerance", robot::kLoadLimitTolerance},
                           {"linear_tolerance", request.linear_tolerance}};
  }
  meta["solver"] = options.solver;
  meta["seconds"] = seconds;
  meta["command_line"] = invocation();
  meta["version"] = "msa-stiffness 0.1.0";
  if (request.deflection) {
    meta["wrench"] = std::vector<double>(request.wrench.data(), request.wrench.data() + 6);
    meta["wrench_frame"] = robot::to_string(request.wrench_frame);
  }
  if (options.npz) {
    meta["npz"] = npz;
  }
  require_finite(meta);
  json_file << meta.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  if (npz_file != nullptr) {
    // NumPy's .npz: the grid's axes (deg), the fixed angles, the status codes and each index,
    // shaped like the grid (first axis slowest), readable by numpy.load alone.
    std::vector<std::size_t> shape{n0};
    if (grid.size() > 1) {
      shape.push_back(n1);
    }
    std::vector<std::pair<std::string, std::string>> members;
    for (const robot::GridAxis& g : grid) {
      const std::vector<double> values = robot::grid_values(g);
      members.emplace_back(g.name, io::npy_doubles(values, {values.size()}));
    }
    members.emplace_back(all_degrees ? "at_deg" : "at", io::npy_doubles(at, {at.size()}));
    members.emplace_back("status", io::npy_int8(grid_status, shape));
    for (std::size_t i = 0; i < indices.size(); ++i) {
      members.emplace_back(indices[i]->name, io::npy_doubles(grid_values[i], shape));
    }
    const std::string archive = io::npz_archive(members);
    npz_file->write(archive.data(), static_cast<std::streamsize>(archive.size()));
  }
  // The picture: the Python package's plotting (matplotlib) reads the CSV and JSON just written
  // (still under their temporary names) and draws into the reserved temporary PNG.
  outputs.flush();
  run_python_module("msa_stiffness.plot",
                    {outputs.written_path(1), outputs.written_path(0), png_temporary});
  outputs.commit();
  if (options.common.json) {
    print_json({{"design", space.design_name},
                {"files", options.npz ? nlohmann::json{csv, json, png, npz}
                                      : nlohmann::json{csv, json, png}},
                {"cells", total},
                {"ok_cells", ok},
                {"seconds", seconds}});
  }
  if (!options.quiet) {
    std::fprintf(stderr, "map: %zu cells (%zu ok) in %.3f s; wrote %s, %s, %s%s\n", total, ok,
                 seconds, sys::escaped(csv, 200).c_str(), sys::escaped(json, 200).c_str(),
                 sys::escaped(png, 200).c_str(),
                 options.npz ? (", " + sys::escaped(npz, 200)).c_str() : "");
  }
  return 0;
}

}  // namespace

void add_map_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* command = app.add_subcommand(
      "map",
      "stiffness indices over a grid of poses (one or two Euler angles, the others fixed by --at; "
      "deg; for a planar-3rrr design one or two of x, y (m) and phi (deg)), written as PREFIX.csv "
      "(one row per cell, units in the header), PREFIX.json "
      "(metadata) and PREFIX.png (or .svg, .pdf: --format; heat map or curve, unreachable, "
      "singular, limit-point, diverged and below-cut cells masked, home marked)");
  add_common_options(*command, options->common);
  add_mode_option(*command, options->mode);
  command
      ->add_option("--grid", options->grid,
                   "AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT] (AXIS z, y or x; deg) or a wrist "
                   "preset: flexion-extension (y), radial-ulnar (x), pronation-supination (z), "
                   "wrist (y and x); for a planar-3rrr design AXIS x, y (m) or phi (deg); for a "
                   "parallel robot one of its pose coordinates (m, deg)")
      ->required();
  command->add_option("--at", options->at,
                      "the fixed Euler angles Z,Y,X (deg, default 0,0,0); for a planar-3rrr "
                      "design the fixed X,Y,PHI (m, m, deg); for another robot all its pose "
                      "coordinates, in its order");
  command->add_option("--index", options->index, "one or more of " + index_help())->required();
  add_load_options(*command, options->wrench, options->wrench_frame,
                   "at the point, for deflection and the loaded indices");
  add_point_option(*command, options->point, "the point of the wrench, deflection and indices");
  command->add_option("--cut", options->cut,
                      "NAME:MIN: mask cells whose index NAME is below MIN (its unit), e.g. "
                      "effective-rot-stiffness:5 (status below-cut)");
  command->add_option("--vmin", options->vmin, "lower end of the colour range (the CSV's unit)");
  command->add_option("--vmax", options->vmax, "upper end of the colour range (the CSV's unit)");
  command->add_flag("--log", options->log, "logarithmic colour scale (or y axis of a curve)");
  command->add_option("--contours", options->contours, "contour lines over heat maps (0: none)")
      ->check(CLI::Range(0, 50));
  command->add_option("--cmap", options->cmap, "colour map (default viridis)")
      ->check(CLI::IsMember(kColourMaps));
  command->add_option("--format", options->format, "picture format: png (default), svg, pdf")
      ->check(CLI::IsMember({"png", "svg", "pdf"}));
  command->add_flag("--quiet", options->quiet, "no progress and no summary on stderr");
  command->add_flag("--progress", options->progress,
                    "progress on stderr also when it is not a terminal (a line about every 10 s)");
  command->add_flag("--npz", options->npz,
                    "also PREFIX.npz (NumPy): the axes' angles (deg), at_deg, status (int8: 0 ok, "
                    "1 unreachable, 2 singular, 3 below-cut, 4 limit-point, 5 diverged) and each "
                    "index shaped like the grid");
  command->add_option("--out", options->out, "output prefix")->required();
  add_solver_option(*command, options->solver);
  command->add_option("--threads", options->threads, "threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  add_singularity_threshold_option(*command, options->singularity_threshold,
                                   "cells whose singularity measure (0..1) is below this are "
                                   "masked");
  add_linear_tolerance_option(*command, options->linear_tolerance);
  command->callback([options, &runner, command] {
    (void)command;
    runner = [options] { return run_map(*options); };
  });
}

}  // namespace msa::cli
