// msa-stiffness compare DESIGN... --workspace SPEC --index NAME[,NAME...] [--modes]
//                       [--actuations] [--out PREFIX]
// The table of Popov and Klimchik (2018)'s kind: each design, working mode and actuation over a
// workspace: reach, min / mean / a quantile / max of each index and where its worst pose is.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/io/quantity.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/map.hpp"
#include "msa/study/study.hpp"
#include "msa/study/workspace_summary.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"
#include "robots.hpp"

namespace msa::cli {

namespace {
struct CompareOptions {
  std::vector<std::string> designs;
  std::string workspace, at, index = "effective-rot-stiffness", mode, point = "centre", wrench, out;
  std::string wrench_frame = "base";
  bool modes = false, actuations = false, json = false;
  double quantile = 5.0;
  int threads = 0;
  double singularity_threshold = 1e-6;
  double linear_tolerance = 0.05;
};

// The workspace in the robot's pose coordinates, as written (PoseSpace::columns): a poses file or
// a grid (with the robot's presets), the coordinates off the grid from --at.
std::vector<robot::Pose> workspace_poses(const CompareOptions& options, const PoseSpace& space,
                                         std::string& kind) {
  std::vector<robot::Pose> poses;
  const robot::Pose at_values =
      parse_fixed_coordinates(options.at, space.columns, space.at_default, space.at_description);
  if (options.workspace.size() > 4 &&
      options.workspace.compare(options.workspace.size() - 4, 4, ".csv") == 0) {
    kind = "poses";
    // Read to its end before anything is evaluated: a FIFO or a device could block forever or
    // never end (a study's poses file is refused the same way).
    const std::string special = io::special_file_kind(options.workspace);
    if (!special.empty()) {
      throw UsageError("--workspace: expected a regular poses file (.csv), not " + special +
                       ", got " + sys::quoted(options.workspace));
    }
    std::ifstream in(options.workspace, std::ios::binary);
    if (!in) {
      throw UsageError("--workspace: cannot open the poses file " + sys::quoted(options.workspace));
    }
    io::PoseCsvReader reader(in, options.workspace, space.columns);
    std::vector<std::string> extras;
    while (reader.read(4096, poses, &extras) > 0) {
      if (poses.size() > robot::kMaxWorkspacePoses) {
        throw UsageError("--workspace: expected at most " +
                         std::to_string(robot::kMaxWorkspacePoses) + " poses");
      }
    }
    return poses;
  }
  kind = "grid";
  std::vector<robot::GridAxis> grid;
  try {
    grid = robot::parse_grid(options.workspace, space.columns, space.grid_presets);
  } catch (const InvalidInput& error) {
    throw UsageError(std::string("--workspace: expected a poses file (.csv) or ") +
                     error.expected() + ", got " + error.got());
  }
  // One cap for every workspace evaluated as a whole (map streams larger grids).
  if (robot::grid_cells(grid) > robot::kMaxWorkspacePoses) {
    throw UsageError("--workspace: expected at most " + std::to_string(robot::kMaxWorkspacePoses) +
                     " poses, got " + std::to_string(robot::grid_cells(grid)) +
                     " cells (map streams larger grids)");
  }
  for (std::size_t k = 0; k < robot::grid_cells(grid); ++k) {
    poses.push_back(robot::grid_cell(grid, at_values, k));
  }
  return poses;
}

using study::IndexSummary;

struct Row {
  std::string design, mode, actuation;
  double reachable = 0;  ///< the fraction of usable (ok) poses
  /// The fractions of reachable, regular poses whose structure does not carry the wrench
  /// (limit-point, diverged): not usable, but their load limits are summarised (M50, M51).
  double limit_point = 0, diverged = 0;
  /// The fractions of poses singular for the row's actuation (M19) and out of reach.
  double singular = 0, unreachable = 0;
  std::vector<IndexSummary> indices;  // empty when no pose is reachable
};

// Why a row has no value: "no pose reachable", "no usable pose (N reachable, all singular)" (for
// its actuation, M19), or the load not carried (limit-point, diverged; M50, M51).
std::string no_usable_pose(const Row& row, std::size_t poses) {
  if (row.limit_point + row.diverged > 0.0) {
    return "no usable pose (the load not carried at " +
           io::engineering(100.0 * (row.limit_point + row.diverged), 4) +
           " %: limit-point or diverged)";
  }
  const double reachable = std::round((1.0 - row.unreachable) * static_cast<double>(poses));
  if (reachable < 1.0) {
    return "no pose reachable";
  }
  return "no usable pose (" + format_value(reachable) + " reachable, all singular)";
}

// "a,b,c": a worst pose in the table, four significant digits per coordinate.
std::string worst_text(const robot::Pose& pose) {
  std::string text;
  for (int k = 0; k < pose.size(); ++k) {
    text += (k ? "," : "") + io::engineering(pose(k), 4);
  }
  return text;
}

// One row: a design in a mode and actuation over the workspace, in chunks (the study's path).
Row compare_row(const PoseSpace& space, const std::vector<robot::Pose>& poses,
                const std::vector<const robot::PoseIndex*>& indices,
                const robot::BatchRequest& request, const CompareOptions& options,
                study::WorkspaceBuffers& buffers) {
  study::WorkspaceSummary summary = study::summarize_workspace(
      poses, indices, options.quantile / 100.0,
      [&](const std::vector<robot::Pose>& chunk, std::vector<robot::PoseResult>& results) {
        space.evaluate(chunk, request, options.threads, results, {});
      },
      buffers);
  return Row{space.design_name, space.mode,          space.actuation,
             summary.usable,    summary.limit_point, summary.diverged,
             summary.singular,  summary.unreachable, std::move(summary.indices)};
}

int run_compare(const CompareOptions& options) {
  if (!options.out.empty()) {
    check_output_prefix(options.out, "--out");
  }
  const std::vector<const robot::PoseIndex*> indices = parse_index_list(options.index, false);
  robot::BatchRequest request;
  request.indices = true;
  request.singularity_threshold = options.singularity_threshold;
  request.linear_tolerance = options.linear_tolerance;
  request_indices(request, indices, options.wrench, options.wrench_frame);
  // Every design, working mode and actuation scheme through its robot's PoseSpace; the designs
  // must share a robot (one workspace, one set of coordinates).
  // Each design is read once; its modes and actuations are variants of the loaded design.
  std::vector<PoseSpace> bases;
  std::vector<Vector3d> points;  // each design's --point, in its platform frame
  for (const std::string& path : options.designs) {
    CommonOptions common;
    common.design_path = path;
    points.emplace_back(Vector3d::Zero());
    bases.push_back(load_pose_space(common, options.mode, options.point, points.back()));
  }
  const PoseSpace& first = bases.front();
  for (std::size_t d = 1; d < bases.size(); ++d) {
    // One workspace for all: two parallel files may name different coordinates (a Delta's
    // x, y, z, a wrist's yaw, pitch, roll), which a pose's numbers would mix up.
    const std::string a = first.columns.joined(), b = bases[d].columns.joined();
    if (bases[d].robot == first.robot && a != b) {
      throw UsageError(
          "DESIGN: expected designs with the same pose coordinates (one "
          "workspace), got " +
          sys::quoted(options.designs.front(), 200) + " (" + a + ") and " +
          sys::quoted(options.designs[d], 200) + " (" + b + ")");
    }
  }
  std::string kind;
  const std::vector<robot::Pose> poses = workspace_poses(options, first, kind);
  std::vector<Row> rows;
  study::WorkspaceBuffers buffers;
  for (std::size_t d = 0; d < bases.size(); ++d) {
    const PoseSpace& base = bases[d];
    const std::string& path = options.designs[d];
    request.point = points[d];
    if (base.robot != first.robot) {
      throw UsageError("DESIGN: expected designs of one robot, got " +
                       sys::quoted(options.designs.front(), 200) + " (" + first.robot + ") and " +
                       sys::quoted(path, 200) + " (" + base.robot + ")");
    }
    std::vector<std::string> modes{options.mode};
    if (options.modes) {
      if (base.working_modes.empty()) {
        throw UsageError("--modes: tries every working mode, at most 8 legs");
      }
      modes = base.working_modes;
    }
    const std::vector<std::string> schemes = options.actuations
                                                 ? std::vector<std::string>{"base", "middle"}
                                                 : std::vector<std::string>{""};
    for (const std::string& scheme : schemes) {
      for (const std::string& mode : modes) {
        const PoseSpace space = base.variant(mode, scheme);
        rows.push_back(compare_row(space, poses, indices, request, options, buffers));
      }
    }
  }
  // The coordinates of the worst poses: names and units (upper case in the table, "Z,Y,X").
  const robot::PoseCoordinates& coordinates = first.columns;
  const bool euler = std::string(coordinates.names[0]) == "z";
  std::string upper_names;
  for (int k = 0; k < coordinates.count; ++k) {
    std::string name = coordinates.names[static_cast<std::size_t>(k)];
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    upper_names += (k ? "," : "") + name;
  }
  const std::string q = "q" + format_value(options.quantile);
  nlohmann::json json_rows = nlohmann::json::array();
  for (const Row& row : rows) {
    nlohmann::json j{{"design", row.design},           {"mode", row.mode},
                     {"actuation", row.actuation},     {"reachable", row.reachable},
                     {"limit_point", row.limit_point}, {"diverged", row.diverged},
                     {"singular", row.singular},       {"unreachable", row.unreachable}};
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (row.indices.empty() || row.indices[i].count == 0) {
        j[indices[i]->name] = nullptr;
        continue;
      }
      const IndexSummary& s = row.indices[i];
      j[indices[i]->name] = {{"min", s.min},
                             {"mean", s.mean},
                             {q, s.quantile},
                             {"max", s.max},
                             {"unit", robot::index_unit(*indices[i], request)},
                             {"worst_pose", pose_json(s.worst)}};
      if (euler) {
        j[indices[i]->name]["worst_pose_zyx_deg"] = pose_json(s.worst);
      }
    }
    json_rows.push_back(j);
  }
  nlohmann::json document{{"rows", json_rows},
                          {"workspace", options.workspace},
                          {"workspace_kind", kind},
                          {"poses", poses.size()},
                          {"robot", first.robot},
                          {"coordinates", nlohmann::json::array()},
                          {"point", options.point},
                          {"wrench_frame", options.wrench_frame},
                          {"output_point", first.output_point},
                          {"quantile", options.quantile},
                          {"indices", nlohmann::json::array()},
                          {"command_line", invocation()},
                          {"version", "msa-stiffness 0.1.0"}};
  for (int k = 0; k < coordinates.count; ++k) {
    const auto c = static_cast<std::size_t>(k);
    document["coordinates"].push_back(
        {{"name", coordinates.names[c]}, {"unit", coordinates.units[c]}});
  }
  for (const robot::PoseIndex* index : indices) {
    document["indices"].push_back({{"name", index->name},
                                   {"unit", robot::index_unit(*index, request)},
                                   {"larger_is_better", robot::larger_is_better(*index)}});
  }
  require_finite(document);
  std::vector<std::string> files;
  if (!options.out.empty()) {
    sys::OutputFiles outputs;
    for (const std::string& path : options.designs) {
      outputs.add_input(path, "DESIGN");
    }
    const std::string csv = options.out + ".csv", json = options.out + ".json",
                      png = options.out + ".png";
    std::ostream& csv_file = outputs.open(csv, "--out");
    std::ostream& json_file = outputs.open(json, "--out");
    const std::string png_temporary = outputs.reserve(png, "--out");
    csv_file << "design,mode,actuation,reachable";
    for (const robot::PoseIndex* index : indices) {
      for (const std::string& what :
           {std::string("min"), std::string("mean"), q, std::string("max")}) {
        csv_file << "," << index->name << ":" << what << " (" << robot::index_unit(*index, request)
                 << ")";
      }
      for (int k = 0; k < coordinates.count; ++k) {
        const auto c = static_cast<std::size_t>(k);
        csv_file << "," << index->name << ":worst_" << coordinates.names[c] << " ("
                 << coordinates.units[c] << ")";
      }
    }
    csv_file << "\n";
    for (const Row& row : rows) {
      const auto field = [](const std::string& text) {
        return text.find_first_of(",\"") == std::string::npos ? text : "\"" + text + "\"";
      };
      csv_file << field(row.design) << "," << row.mode << "," << field(row.actuation) << ","
               << format_value(row.reachable);
      for (std::size_t i = 0; i < indices.size(); ++i) {
        if (row.indices.empty() || row.indices[i].count == 0) {
          csv_file << ",,,," << std::string(static_cast<std::size_t>(coordinates.count), ',');
          continue;
        }
        const IndexSummary& s = row.indices[i];
        for (const double v : {s.min, s.mean, s.quantile, s.max}) {
          csv_file << "," << format_value(v);
        }
        for (int k = 0; k < s.worst.size(); ++k) {
          csv_file << "," << format_value(s.worst(k));
        }
      }
      csv_file << "\n";
    }
    json_file << document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    outputs.flush();
    run_python_module("msa_stiffness.study_plot",
                      {"compare", outputs.written_path(1), png_temporary});
    outputs.commit();
    files = {csv, json, png};
    document["files"] = files;
  }
  if (options.json) {
    print_json(document);
    return 0;
  }
  // The table: one line per design x mode x actuation, each index's min / mean / q / max.
  std::cout << "workspace " << sys::escaped(options.workspace, 200) << " (" << poses.size()
            << " poses), indices at the " << options.point << " point\n";
  std::vector<std::string> header{"design", "mode", "actuation", "reach"};
  for (const robot::PoseIndex* index : indices) {
    header.push_back(std::string(index->name) + " (" + robot::index_unit(*index, request) +
                     ") min / mean / " + q + " / max @ worst " + upper_names);
  }
  std::vector<std::vector<std::string>> table{header};
  for (const Row& row : rows) {
    std::vector<std::string> line{sys::escaped(row.design, 60), row.mode, row.actuation,
                                  io::engineering(100.0 * row.reachable, 4) + " %"};
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (row.indices.empty() || row.indices[i].count == 0) {
        // every pose unreachable or singular, or the wrench carried at none (limit-point)
        line.push_back(no_usable_pose(row, poses.size()));
        continue;
      }
      const IndexSummary& s = row.indices[i];
      line.push_back(io::engineering(s.min, 4) + " / " + io::engineering(s.mean, 4) + " / " +
                     io::engineering(s.quantile, 4) + " / " + io::engineering(s.max, 4) + " @ " +
                     worst_text(s.worst));
    }
    table.push_back(line);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& line : table) {
    for (std::size_t k = 0; k < line.size(); ++k) {
      width[k] = std::max(width[k], line[k].size());
    }
  }
  for (const auto& line : table) {
    std::string text;
    for (std::size_t k = 0; k < line.size(); ++k) {
      text += (k ? "  " : "") + line[k] + std::string(width[k] - line[k].size(), ' ');
    }
    while (!text.empty() && text.back() == ' ') {
      text.pop_back();
    }
    std::cout << text << "\n";
  }
  if (!files.empty()) {
    std::cerr << "compare: wrote " << files[0] << ", " << files[1] << ", " << files[2] << "\n";
  }
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "each design x working mode x actuation over a workspace: reach, min / mean / quantile / "
      "max of each index and its worst pose (a table; --out PREFIX: PREFIX.csv, .json and a "
      "picture on one scale)");
  command->add_option("DESIGN", options->designs, "design files (YAML)")->required();
  command
      ->add_option("--workspace", options->workspace,
                   "a wrist preset, a grid AXIS:FROM:TO:COUNT[,...] (deg) or a poses file (.csv, "
                   "header z,y,x); for planar-3rrr designs AXIS x, y (m) or phi (deg) and the "
                   "header x,y,phi; for a parallel robot its pose coordinates (m, deg)")
      ->required();
  command->add_option("--at", options->at,
                      "the fixed Euler angles Z,Y,X of a grid (deg, default 0,0,0); X,Y,PHI (m, m, "
                      "deg) for planar-3rrr designs; another robot's pose coordinates, in its "
                      "order");
  command->add_option("--index", options->index, "one or more of " + index_help());
  add_mode_option(*command, options->mode);
  command->add_flag("--modes", options->modes, "every working mode");
  command->add_flag("--actuations", options->actuations,
                    "both actuation schemes (all legs base, all legs middle)");
  command
      ->add_option("--quantile", options->quantile,
                   "the percentile reported beside min, mean, max (default 5)")
      ->check(finite_range(0.0, 100.0));
  add_load_options(*command, options->wrench, options->wrench_frame,
                   "at the point, for the loaded indices");
  add_point_option(*command, options->point, "the point of the indices");
  command->add_option("--out", options->out, "output prefix: PREFIX.csv, PREFIX.json, PREFIX.png");
  command->add_flag("--json", options->json, "the rows as JSON on stdout");
  command->add_option("--threads", options->threads, "threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  add_singularity_threshold_option(*command, options->singularity_threshold,
                                   "poses whose singularity measure is below this are excluded");
  add_linear_tolerance_option(*command, options->linear_tolerance);
  command->callback([options, &runner] { runner = [options] { return run_compare(*options); }; });
}

}  // namespace msa::cli
