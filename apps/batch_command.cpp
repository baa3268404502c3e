// msa-stiffness batch DESIGN --poses FILE.csv [--mode] [--solver fast|dense] [--threads N]
//                    [--fields NAME[,NAME...]] [--wrench ...] --out FILE.csv
// K_C (and indices) for every pose of a CSV; one output row per input row (interface.md).
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/npy.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/batch.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"
#include "robots.hpp"

namespace msa::cli {

namespace {
struct BatchOptions {
  CommonOptions common;
  std::string poses;
  std::string out;
  std::string mode;
  std::string solver = "fast";
  std::string fields = "theta,K";
  std::string wrench;
  std::string wrench_frame = "base";
  int threads = 0;
  double singularity_threshold = 1e-6;
  double linear_tolerance = 0.05;
  bool quiet = false;
  bool header_units = false;
  std::string point = "centre";
};

// An output column group: the actuated angles, K, or one stiffness index.
struct Field {
  enum class Kind { theta, K, index } kind;
  const robot::PoseIndex* index = nullptr;
};

std::vector<Field> parse_fields(const std::string& text) {
  std::vector<Field> fields;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item == "theta") {
      fields.push_back({Field::Kind::theta});
    } else if (item == "K") {
      fields.push_back({Field::Kind::K});
    } else if (const robot::PoseIndex* index = robot::find_pose_index(item)) {
      fields.push_back({Field::Kind::index, index});
      // A critical load is written with its flag (robot::companion_index) unless asked apart.
      const robot::PoseIndex* companion = robot::companion_index(*index);
      if (companion != nullptr && text.find(companion->name) == std::string::npos) {
        fields.push_back({Field::Kind::index, companion});
      }
    } else {
      throw UsageError("--fields: unknown field " + sys::quoted(item) +
                       ", expected some of theta, K, " + robot::pose_index_names());
    }
  }
  if (fields.empty()) {
    throw UsageError("--fields: expected at least one field name, got " + sys::quoted(text));
  }
  return fields;
}

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, error == std::errc() ? end : buffer);
}

// The output's columns, names (public: interface.md) and units, in order; then the input's
// other columns, passed through.
std::vector<std::pair<std::string, std::string>> columns(const PoseSpace& space,
                                                         const std::vector<Field>& fields,
                                                         const robot::BatchRequest& request) {
  std::vector<std::pair<std::string, std::string>> out;
  for (int k = 0; k < space.columns.count; ++k) {
    const auto c = static_cast<std::size_t>(k);
    out.emplace_back(space.columns.names[c], space.columns.units[c]);
  }
  out.emplace_back("status", "-");
  const int legs = space.legs;
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::theta) {
      for (int i = 1; i <= legs; ++i) {
        out.emplace_back("theta" + std::to_string(i), actuator_unit(space.actuator_units, i - 1));
      }
    } else if (field.kind == Field::Kind::K) {
      for (int r = 1; r <= 6; ++r) {
        for (int c = 1; c <= 6; ++c) {
          // K's blocks: force per translation, force per rotation (= moment per translation),
          // moment per rotation.
          const int rotations = (r > 3 ? 1 : 0) + (c > 3 ? 1 : 0);
          out.emplace_back("K" + std::to_string(r) + std::to_string(c),
                           rotations == 0 ? "N/m" : (rotations == 1 ? "N/rad" : "N m/rad"));
        }
      }
    } else {
      out.emplace_back(field.index->name, robot::index_unit(*field.index, request));
    }
  }
  return out;
}

std::string header(const std::vector<std::pair<std::string, std::string>>& columns,
                   const std::vector<std::string>& extra, bool units) {
  std::string h;
  for (const auto& [name, unit] : columns) {
    // (status has no unit: "status", as in map's CSV)
    h += (h.empty() ? "" : ",") + name + (units && name != "status" ? " (" + unit + ")" : "");
  }
  for (const std::string& name : extra) {
    h += "," + name;
  }
  return h + "\n";
}

// The .npy header of the output (io::npy_header): one record per pose with the CSV's columns.
// The row count is not known while streaming: kShapeDigits are reserved for it and rewritten
// when the rows are done.
constexpr int kShapeDigits = 20;

std::string npy_header(const std::vector<std::pair<std::string, std::string>>& columns,
                       const std::vector<std::string>& extra, std::size_t rows) {
  std::vector<std::pair<std::string, std::string>> fields;
  for (const auto& [name, unit] : columns) {
    fields.emplace_back(name, name == "status" ? "|i1" : "<f8");
  }
  for (const std::string& name : extra) {
    fields.emplace_back(name, "<f8");
  }
  return io::npy_header(fields, {rows}, kShapeDigits);
}

void append_double(std::string& out, double value) {
  static_assert(sizeof(double) == 8, "IEEE doubles");
  char bytes[8];
  std::memcpy(bytes, &value, 8);  // x86-64 and arm64 are little-endian, as '<f8' says
  out.append(bytes, 8);
}

// One record of the .npy output: the CSV row's values, status as its code (0 ok, 1 unreachable,
// 2 singular, 4 limit-point, 5 diverged: PoseStatus), NaN where the CSV is empty; passed-through
// columns as numbers, NaN when empty. Returns the index of a passed-through column that is not a
// number, or -1.
int format_record(std::string& out, const robot::Pose& pose, const robot::PoseResult& r,
                  const std::vector<Field>& fields, int legs, const std::string* extra,
                  const std::vector<std::string>& units) {
  for (int k = 0; k < pose.size(); ++k) {
    append_double(out, pose(k));
  }
  out += static_cast<char>(static_cast<int>(r.status));
  const bool ok = r.status == robot::PoseStatus::ok;
  const double nan = std::nan("");
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::theta) {
      for (int i = 0; i < legs; ++i) {
        append_double(out, ok ? actuator_as_written(units, i, r.theta[i]) : nan);
      }
    } else if (field.kind == Field::Kind::K) {
      for (int row = 0; row < 6; ++row) {
        for (int col = 0; col < 6; ++col) {
          append_double(out, ok ? r.K(row, col) : nan);
        }
      }
    } else {
      append_double(out,
                    robot::index_defined(*field.index, r.status) ? field.index->value(r) : nan);
    }
  }
  if (extra != nullptr) {
    const char* p = extra->data();
    const char* end = p + extra->size();
    for (int column = 0;; ++column) {
      const char* comma = std::find(p, end, ',');
      const char* a = p;
      const char* b = comma;
      while (a < b && (*a == ' ' || *a == '\t')) {
        ++a;
      }
      while (b > a && (b[-1] == ' ' || b[-1] == '\t')) {
        --b;
      }
      double value = nan;
      if (a != b) {
        const bool plus = *a == '+' && b - a > 1 && a[1] != '-' && a[1] != '+';
        const auto [stop, error] = std::from_chars(a + (plus ? 1 : 0), b, value);
        if (error != std::errc() || stop != b) {
          return column;
        }
      }
      append_double(out, value);
      if (comma == end) {
        break;
      }
      p = comma + 1;
    }
  }
  return -1;
}

void format_row(std::string& out, const robot::Pose& pose, const robot::PoseResult& r,
                const std::vector<Field>& fields, int legs, const std::string* extra,
                const std::vector<std::string>& units) {
  for (int k = 0; k < pose.size(); ++k) {
    append_number(out, pose(k));
    out += ',';
  }
  out += robot::to_string(r.status);
  const bool ok = r.status == robot::PoseStatus::ok;
  const auto value = [&](double x, bool defined) {
    out += ',';
    if (defined) {
      append_number(out, x);
    }
  };
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::theta) {
      for (int i = 0; i < legs; ++i) {
        value(actuator_as_written(units, i, r.theta[i]), ok);
      }
    } else if (field.kind == Field::Kind::K) {
      for (int row = 0; row < 6; ++row) {
        for (int col = 0; col < 6; ++col) {
          value(r.K(row, col), ok);
        }
      }
    } else {
      value(field.index->value(r), robot::index_defined(*field.index, r.status));
    }
  }
  if (extra != nullptr) {
    out += ',';
    out += *extra;
  }
  out += '\n';
}

// The values of one row, as they are written; a non-finite number written (in an `ok` row, or
// a load limit of a limit-point or diverged one) is a defect (the pose would have been
// classified singular), never printed.
void check_row_finite(const robot::PoseResult& r, const std::vector<Field>& fields, int legs) {
  bool finite = true;
  const bool ok = r.status == robot::PoseStatus::ok;
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::theta) {
      for (int i = 0; i < legs && ok; ++i) {
        finite = finite && std::isfinite(r.theta[i]);
      }
    } else if (field.kind == Field::Kind::K) {
      finite = finite && (!ok || r.K.allFinite());
    } else if (robot::index_defined(*field.index, r.status)) {
      finite = finite && std::isfinite(field.index->value(r));
    }
  }
  if (!finite) {
    throw std::logic_error("a result of an ok pose is not finite");
  }
}

// Binary output by the extension (any case): NumPy's .npy, a structured array with the CSV's
// columns.
bool npy_output(const std::string& out) {
  if (out.size() <= 4) {
    return false;
  }
  std::string extension = out.substr(out.size() - 4);
  for (char& c : extension) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return extension == ".npy";
}

// A .npy file's header holds the row count, known only when the last row is written: it is
// rewritten at the end, which a stream (a pipe, a FIFO, /dev/stdout on a terminal) cannot take.
// Refused before anything is read, so that an error never leaves a stream with a header of 0
// rows (docs/reliability.md).
void refuse_npy_stream(const std::string& out) {
  const std::string kind = io::special_file_kind(out);
  if (!kind.empty()) {
    throw UsageError(
        "--out: expected a regular file or a new file name for .npy output (its "
        "header's row count is written last), not " +
        kind + ", got " + sys::quoted(out, 200) + "; write CSV to a stream");
  }
}

// The rows of one chunk formatted in parallel, one block of text (CSV) or records (.npy) per
// worker, in order. `first_line` is the line number of the chunk's first row in `source`.
struct ChunkFormat {
  const std::vector<Field>& fields;
  int legs;
  const std::vector<std::string>& actuator_units;  ///< PoseSpace::actuator_units
  bool npy;
  const std::string& source;
  const std::vector<std::string>& extra_columns;
};

void format_chunk(const ChunkFormat& format, const std::vector<robot::Pose>& poses,
                  const std::vector<robot::PoseResult>& results,
                  const std::vector<std::string>& extras, std::size_t first_line,
                  std::vector<std::string>& blocks) {
  const unsigned workers = static_cast<unsigned>(blocks.size());
  const bool pass_through = !format.extra_columns.empty();
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(workers);
  const std::size_t per = (poses.size() + workers - 1) / workers;
  const auto join_all = [&] {
    for (std::thread& thread : pool) {
      thread.join();
    }
  };
  const auto format_block = [&](unsigned t) {
    blocks[t].clear();
    const std::size_t begin = std::min(poses.size(), t * per);
    const std::size_t end = std::min(poses.size(), begin + per);
    for (std::size_t k = begin; k < end; ++k) {
      check_row_finite(results[k], format.fields, format.legs);
      const std::string* extra = pass_through ? &extras[k] : nullptr;
      if (!format.npy) {
        format_row(blocks[t], poses[k], results[k], format.fields, format.legs, extra,
                   format.actuator_units);
      } else if (const int bad = format_record(blocks[t], poses[k], results[k], format.fields,
                                               format.legs, extra, format.actuator_units);
                 bad >= 0) {
        std::string value = *extra;
        for (int c = 0; c < bad; ++c) {
          value.erase(0, value.find(',') + 1);
        }
        value = value.substr(0, value.find(','));
        throw io::InputFileError(
            sys::escaped(format.source, 200) + ":" + std::to_string(first_line + k) + ": column '" +
            sys::escaped(format.extra_columns[bad], 100) +
            "': expected a number for .npy output (it holds numbers only; write CSV to "
            "pass text through), got " +
            sys::quoted(value));
      }
    }
  };
  try {
    for (unsigned t = 0; t < workers; ++t) {
      pool.emplace_back([&, t] {
        try {
          format_block(t);
        } catch (...) {
          errors[t] = std::current_exception();  // rethrown on the main thread, never escapes
        }
      });
    }
  } catch (...) {
    join_all();  // a thread the system refused: the started ones joined, then exit 4
    throw;
  }
  join_all();
  for (const std::exception_ptr& error : errors) {
    if (error) {
      std::rethrow_exception(error);
    }
  }
}

// What a run did, for its summary.
struct BatchTally {
  std::size_t poses;
  std::map<std::string, std::size_t> counts;  // by status name
  unsigned threads;
  double compute_seconds, seconds;
};

std::size_t count_of(const BatchTally& tally, robot::PoseStatus status) {
  const auto found = tally.counts.find(robot::to_string(status));
  return found == tally.counts.end() ? 0 : found->second;
}

// ", N limit-point, M diverged" for the summary line when there are any (the load not carried).
std::string load_counts(const BatchTally& tally) {
  std::string text;
  for (const robot::PoseStatus status :
       {robot::PoseStatus::limit_point, robot::PoseStatus::diverged}) {
    if (count_of(tally, status) > 0) {
      text += ", " + std::to_string(count_of(tally, status)) + " " + robot::to_string(status);
    }
  }
  return text;
}

// The summary: JSON on stdout with --json, one line on stderr unless --quiet.
void report_batch(const BatchOptions& options, const PoseSpace& space,
                  const std::vector<std::pair<std::string, std::string>>& output_columns,
                  const std::vector<std::string>& passed_through, const BatchTally& tally) {
  if (options.common.json) {
    nlohmann::json summary;
    summary["design"] = space.design_name;
    summary["robot"] = space.robot;
    summary["out"] = options.out;
    summary["fields"] = options.fields;
    summary["mode"] = space.mode;
    summary["solver"] = options.solver;
    summary["threads"] = tally.threads;
    summary["poses"] = tally.poses;
    for (const robot::PoseStatus status :
         robot::pose_statuses()) {  // ok, unreachable, singular, ...
      summary[robot::to_string(status)] = count_of(tally, status);
    }
    summary["seconds"] = tally.seconds;
    summary["compute_seconds"] = tally.compute_seconds;
    summary["point"] = options.point == "tool" ? "tool" : "centre";
    summary["wrench_frame"] = options.wrench_frame;
    nlohmann::json units;
    for (const auto& [name, unit] : output_columns) {
      units[name] = unit;
    }
    summary["units"] = units;
    summary["passed_through"] = passed_through;
    print_json(summary);
  }
  if (!options.quiet) {
    std::fprintf(stderr,
                 "batch: %zu poses (%zu ok, %zu unreachable, %zu singular%s) in %.3f s (%.3f s "
                 "computing), %.0f poses/s, solver %s, %u threads\n",
                 tally.poses, count_of(tally, robot::PoseStatus::ok),
                 count_of(tally, robot::PoseStatus::unreachable),
                 count_of(tally, robot::PoseStatus::singular), load_counts(tally).c_str(),
                 tally.seconds, tally.compute_seconds,
                 tally.seconds > 0 ? static_cast<double>(tally.poses) / tally.seconds : 0.0,
                 options.solver.c_str(), tally.threads);
  }
}

int run_batch(const BatchOptions& options) {
  robot::BatchRequest request;
  const PoseSpace space =
      load_pose_space(options.common, options.mode, options.point, request.point);
  const std::vector<Field> fields = parse_fields(options.fields);
  request.solver = parse_solver(options.solver);
  request.singularity_threshold = options.singularity_threshold;
  request.linear_tolerance = options.linear_tolerance;
  std::vector<const robot::PoseIndex*> indices;
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::index) {
      indices.push_back(field.index);
    }
  }
  // A given --wrench is always checked, whether or not a field uses it; the fields that need
  // one are named (request_indices).
  request_indices(request, indices, options.wrench, options.wrench_frame);
  if (options.common.json) {
    struct stat out_info {
    }, stdout_info{};
    const bool same =
        options.out == "-" ||
        (::stat(options.out.c_str(), &out_info) == 0 && ::fstat(STDOUT_FILENO, &stdout_info) == 0 &&
         out_info.st_dev == stdout_info.st_dev && out_info.st_ino == stdout_info.st_ino);
    if (same) {
      throw UsageError("--json: cannot share standard output with --out; give --out a file");
    }
  }

  // The input: a file or standard input ("-"), read in chunks.
  std::ifstream file;
  std::istream* input = &std::cin;
  if (options.poses != "-") {
    file.open(options.poses, std::ios::binary);
    if (!file) {
      throw UsageError("--poses: cannot open " + sys::quoted(options.poses, 200) + " (" +
                       std::strerror(errno) + "); expected a readable CSV file");
    }
    input = &file;
  }
  io::PoseCsvReader reader(*input, options.poses == "-" ? "<stdin>" : options.poses, space.columns);
  const bool npy = npy_output(options.out);
  if (options.header_units && npy) {
    throw UsageError(
        "--header-units: only for CSV output; a .npy file's field names are the "
        "bare column names");
  }
  if (npy) {
    refuse_npy_stream(options.out);
  }

  // The output: written to a temporary file renamed at the end (sys::OutputFiles), so an error or
  // a signal leaves the previous file as it was. Chunks of 2^16 poses are read, evaluated on all
  // threads, formatted in parallel and appended in order: memory stays bounded whatever the
  // number of poses (docs/reliability.md).
  sys::OutputFiles outputs;
  outputs.add_input(options.common.design_path, "DESIGN");
  if (options.poses != "-") {
    outputs.add_input(options.poses, "--poses");
  }
  std::ostream& out = options.out == "-" ? std::cout : outputs.open(options.out, "--out");
  // The header goes out with the first chunk, once that chunk has been read and evaluated: a
  // stream (--out -, a pipe) cannot be taken back, so an error in the first 65,536 rows leaves
  // it empty (a later one ends it early; docs/reliability.md).
  bool header_written = false;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const unsigned workers = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                               : std::max(1u, std::thread::hardware_concurrency());
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<robot::PoseResult> results;
  std::vector<robot::Pose> poses;
  std::vector<std::string> extras;
  const std::string source = options.poses == "-" ? "<stdin>" : options.poses;
  const auto output_columns = columns(space, fields, request);
  const ChunkFormat format{fields, space.legs, space.actuator_units,
                           npy,    source,     reader.extra_columns()};
  std::vector<std::string> blocks(workers);
  std::map<std::string, std::size_t> counts;
  std::size_t total = 0;
  double compute_seconds = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    poses.clear();
    extras.clear();
    if (reader.read(kChunk, poses, &extras) == 0) {
      break;
    }
    const auto compute_start = std::chrono::steady_clock::now();
    space.evaluate(poses, request, static_cast<int>(workers), results, {});
    compute_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - compute_start).count();
    // Line numbers: the header is line 1.
    format_chunk(format, poses, results, extras, total + 2, blocks);
    if (!header_written) {
      out << (npy ? npy_header(output_columns, reader.extra_columns(), 0)
                  : header(output_columns, reader.extra_columns(), options.header_units));
      header_written = true;
    }
    for (const std::string& block : blocks) {
      out.write(block.data(), static_cast<std::streamsize>(block.size()));
    }
    for (std::size_t k = 0; k < poses.size(); ++k) {
      ++counts[robot::to_string(results[k].status)];
    }
    total += poses.size();
    if (terminal && !options.quiet) {
      std::fprintf(stderr, "\rbatch: %zu poses done", total);
    }
  }
  if (terminal && !options.quiet) {
    std::fprintf(stderr, "\r%*s\r", 40, "");
  }
  if (npy) {
    // The row count, now known, into the space the header reserved (the same length).
    const std::string final_header = npy_header(output_columns, reader.extra_columns(), total);
    // A write error (a full disk, a file-size limit) is reported with its reason, before the
    // seek that would fail because of it.
    outputs.flush();
    if (!out.seekp(0)) {
      const int error = errno;
      throw EnvironmentFailure("--out: cannot seek in " + sys::quoted(options.out, 200) +
                               " to write the .npy row count (" + std::strerror(error) + ")");
    }
    out.write(final_header.data(), static_cast<std::streamsize>(final_header.size()));
  }
  if (options.out == "-") {
    out.flush();
    if (!out) {
      throw EnvironmentFailure("--out: cannot write to standard output");
    }
  } else {
    outputs.commit();
  }
  BatchTally tally{total, counts, workers, compute_seconds,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
  report_batch(options, space, output_columns, reader.extra_columns(), tally);
  return 0;
}

}  // namespace

void add_batch_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<BatchOptions>();
  CLI::App* command = app.add_subcommand(
      "batch",
      "K_C for every pose of a CSV (header z,y,x: Z-Y-X Euler angles in deg; x,y,phi in m, m, "
      "deg for a planar-3rrr design; other columns are passed through): one output row per "
      "input row, the pose's columns, status (ok, unreachable, singular, limit-point, diverged) "
      "then the fields (default theta,K: theta1..thetaN in deg, or m for a prismatic actuator, "
      "K11..K66 row-major in N/m, "
      "N/rad, N m/rad), then the input's other columns; a summary on stderr");
  add_common_options(*command, options->common);
  command
      ->add_option("--poses", options->poses,
                   "input CSV with header z,y,x (deg), x,y,phi (m, m, deg) for a planar-3rrr "
                   "design, or a parallel robot's coordinates as its pose.coordinates names "
                   "them (m, deg); - for stdin")
      ->required();
  command
      ->add_option("--out", options->out,
                   "output CSV (- for stdout), or FILE.npy: a NumPy structured array with the "
                   "CSV's columns as fields (float64; status int8: 0 ok, 1 unreachable, 2 "
                   "singular, 4 limit-point, 5 diverged; NaN where the CSV is empty)")
      ->required();
  add_mode_option(*command, options->mode);
  add_solver_option(*command, options->solver);
  command->add_option("--threads", options->threads, "threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  command->add_option("--fields", options->fields,
                      "theta (deg, or m for a prismatic actuator), K, or indices: " + index_help() +
                          "; default theta,K");
  add_load_options(*command, options->wrench, options->wrench_frame,
                   "at the point, for deflection and the loaded indices");
  add_point_option(*command, options->point,
                   "the point of the wrench, deflection and indices (K stays at O)");
  command->add_flag("--header-units", options->header_units,
                    "header names with units, 'K11 (N/m)', as in map's CSV (default: the bare "
                    "names; the units are in --json's summary)");
  add_singularity_threshold_option(*command, options->singularity_threshold,
                                   "rows whose singularity measure (0..1) is below this are "
                                   "'singular'");
  add_linear_tolerance_option(*command, options->linear_tolerance);
  command->add_flag("--quiet", options->quiet, "no progress and no summary on stderr");
  command->callback([options, &runner] { runner = [options] { return run_batch(*options); }; });
}

}  // namespace msa::cli
