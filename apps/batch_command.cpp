// msa-stiffness batch DESIGN --poses FILE.csv [--mode] [--solver fast|dense] [--threads N]
//                    [--fields NAME[,NAME...]] [--wrench ...] --out FILE.csv
// K_C (and indices) for every pose of a CSV; one output row per input row (interface.md).
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/batch.hpp"

namespace msa::cli {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct BatchOptions {
  CommonOptions common;
  std::string poses;
  std::string out;
  std::string mode;
  std::string solver = "fast";
  std::string fields = "theta,K";
  std::string wrench;
  int threads = 0;
  double singularity_threshold = 1e-6;
};

// An output column group: the actuated angles, K, or one stiffness index.
struct Field {
  enum class Kind { theta, K, index } kind;
  const IndexField* index = nullptr;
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
    } else if (const IndexField* index = find_index_field(item)) {
      fields.push_back({Field::Kind::index, index});
    } else {
      throw UsageError("--fields: unknown field '" + item + "', expected some of theta, K, " +
                       index_field_names());
    }
  }
  if (fields.empty()) {
    throw UsageError("--fields: expected at least one field name, got '" + text + "'");
  }
  return fields;
}

// Reads "z,y,x" rows in degrees (kept as given, for the output) and in rad; a located one-line
// error otherwise.
struct Poses {
  std::vector<Vector3d> degrees;
  std::vector<Vector3d> radians;
};
Poses read_poses(const std::string& path) {
  std::ifstream file(path);
  if (!file) {
    throw UsageError("--poses: cannot open '" + path + "' (expected a readable CSV file)");
  }
  std::string line;
  int number = 0;
  const auto fail = [&](const std::string& what) {
    throw UsageError(path + ":" + std::to_string(number) + ": " + what);
  };
  Poses poses;
  while (std::getline(file, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    std::string compact;
    for (char c : line) {
      if (c != ' ' && c != '\t') {
        compact += c;
      }
    }
    if (number == 1) {
      if (compact != "z,y,x") {
        fail("expected the header 'z,y,x' (Euler angles in degrees), got '" + line + "'");
      }
      continue;
    }
    if (compact.empty()) {
      continue;
    }
    double values[3];
    const char* p = compact.data();
    const char* end = compact.data() + compact.size();
    for (int k = 0; k < 3; ++k) {
      const auto [next, error] = std::from_chars(p, end, values[k]);
      if (error != std::errc() || !std::isfinite(values[k]) ||
          (k < 2 ? (next == end || *next != ',') : next != end)) {
        fail("expected three finite numbers z,y,x in degrees, got '" + line + "'");
      }
      p = next + 1;
    }
    poses.degrees.emplace_back(values[0], values[1], values[2]);
    poses.radians.emplace_back(values[0] * kDegree, values[1] * kDegree, values[2] * kDegree);
  }
  if (file.bad()) {
    throw UsageError("--poses: cannot read '" + path + "'");
  }
  return poses;
}

void append_number(std::string& out, double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, error == std::errc() ? end : buffer);
}

std::string header(const std::vector<Field>& fields, int legs) {
  std::string h = "z,y,x,status";
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::theta) {
      for (int i = 1; i <= legs; ++i) {
        h += ",theta" + std::to_string(i);
      }
    } else if (field.kind == Field::Kind::K) {
      for (int r = 1; r <= 6; ++r) {
        for (int c = 1; c <= 6; ++c) {
          h += ",K" + std::to_string(r) + std::to_string(c);
        }
      }
    } else {
      h += std::string(",") + field.index->name;
    }
  }
  return h + "\n";
}

void format_row(std::string& out, const Vector3d& zyx_degrees, const spm::PoseResult& r,
                const std::vector<Field>& fields, int legs) {
  for (int k = 0; k < 3; ++k) {
    append_number(out, zyx_degrees(k));
    out += ',';
  }
  out += spm::to_string(r.status);
  const bool ok = r.status == spm::PoseStatus::ok;
  const auto value = [&](double x) {
    out += ',';
    if (ok) {
      append_number(out, x);
    }
  };
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::theta) {
      for (int i = 0; i < legs; ++i) {
        value(spm::wrap_angle(r.theta[i]) / kDegree + 0.0);
      }
    } else if (field.kind == Field::Kind::K) {
      for (int row = 0; row < 6; ++row) {
        for (int col = 0; col < 6; ++col) {
          value(r.K(row, col));
        }
      }
    } else {
      value(field.index->value(r));
    }
  }
  out += '\n';
}

int run_batch(const BatchOptions& options) {
  const spm::Design design = io::load_design(options.common.design_path);
  const std::vector<Field> fields = parse_fields(options.fields);
  spm::BatchRequest request;
  request.solver = parse_solver(options.solver);
  request.singularity_threshold = options.singularity_threshold;
  for (const Field& field : fields) {
    if (field.kind == Field::Kind::index) {
      request.indices = request.indices || field.index->needs_indices;
      request.deflection = request.deflection || std::string(field.index->name) == "deflection";
    }
  }
  if (request.deflection) {
    if (options.wrench.empty()) {
      throw UsageError("--wrench: the field 'deflection' needs --wrench Fx,Fy,Fz,Mx,My,Mz");
    }
    const std::vector<double> w =
        parse_number_list(options.wrench, 6, "--wrench", "six numbers Fx,Fy,Fz (N),Mx,My,Mz (N m)");
    request.wrench = Eigen::Map<const Vector6d>(w.data());
  }
  const spm::WorkingMode mode = parse_mode(options.mode, design.legs);
  const spm::BatchPlan plan = spm::make_batch_plan(design);
  const Poses poses = read_poses(options.poses);
  const std::size_t total = poses.radians.size();

  // Chunks of 2^16 poses: evaluated on all threads, formatted in parallel, appended in order to a
  // temporary file that is renamed at the end (no half-written output on any error). The
  // buffers are reused, so memory stays bounded whatever the number of poses.
  const std::string temporary = options.out + ".tmp" + std::to_string(::getpid());
  std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
  if (!file) {
    throw UsageError("--out: cannot write '" + options.out + "'");
  }
  file << header(fields, design.legs);
  const bool terminal = ::isatty(STDERR_FILENO) == 1 && total >= 100000;
  const unsigned workers = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                               : std::max(1u, std::thread::hardware_concurrency());
  constexpr std::size_t kChunk = 1 << 16;
  std::vector<spm::PoseResult> results;
  std::vector<Vector3d> chunk;
  std::vector<std::string> blocks(workers);
  std::size_t counts[3] = {0, 0, 0};
  double compute_seconds = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t first = 0; first < total; first += kChunk) {
    const std::size_t last = std::min(total, first + kChunk);
    chunk.assign(poses.radians.begin() + static_cast<std::ptrdiff_t>(first),
                 poses.radians.begin() + static_cast<std::ptrdiff_t>(last));
    const auto compute_start = std::chrono::steady_clock::now();
    spm::evaluate_batch(plan, chunk, mode, request, static_cast<int>(workers), results);
    compute_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - compute_start).count();
    std::vector<std::thread> pool;
    const std::size_t per = (chunk.size() + workers - 1) / workers;
    for (unsigned t = 0; t < workers; ++t) {
      pool.emplace_back([&, t] {
        blocks[t].clear();
        const std::size_t begin = std::min(chunk.size(), t * per);
        const std::size_t end = std::min(chunk.size(), begin + per);
        for (std::size_t k = begin; k < end; ++k) {
          format_row(blocks[t], poses.degrees[first + k], results[k], fields, design.legs);
        }
      });
    }
    for (std::thread& thread : pool) {
      thread.join();
    }
    for (const std::string& block : blocks) {
      file.write(block.data(), static_cast<std::streamsize>(block.size()));
    }
    for (std::size_t k = 0; k < chunk.size(); ++k) {
      ++counts[static_cast<int>(results[k].status)];
    }
    if (terminal) {
      const int width = 40;
      const int filled = static_cast<int>(width * last / total);
      std::fprintf(stderr, "\r[%s%s] %zu / %zu", std::string(filled, '#').c_str(),
                   std::string(width - filled, ' ').c_str(), last, total);
    }
  }
  if (terminal) {
    std::fprintf(stderr, "\r%*s\r", 70, "");
  }
  file.close();
  if (!file) {
    std::filesystem::remove(temporary);
    throw UsageError("--out: cannot write '" + options.out + "'");
  }
  std::error_code error;
  std::filesystem::rename(temporary, options.out, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw UsageError("--out: cannot write '" + options.out + "' (" + error.message() + ")");
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "batch: %zu poses (%zu ok, %zu unreachable, %zu singular) in %.3f s (%.3f s "
               "computing), %.0f poses/s, solver %s, %u threads\n",
               total, counts[0], counts[1], counts[2], seconds, compute_seconds,
               seconds > 0 ? static_cast<double>(total) / seconds : 0.0, options.solver.c_str(),
               workers);
  return 0;
}

}  // namespace

void add_batch_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<BatchOptions>();
  CLI::App* command = app.add_subcommand(
      "batch",
      "K_C for every pose of a CSV (header z,y,x: Z-Y-X Euler angles in deg): one output row per "
      "input row, z,y,x,status (ok, unreachable, singular) then the fields (default theta,K: "
      "theta1..thetaN in deg, K11..K66 row-major in N/m, N/rad, N m/rad); a summary on stderr");
  add_common_options(*command, options->common);
  command->add_option("--poses", options->poses, "input CSV with header z,y,x (deg)")->required();
  command->add_option("--out", options->out, "output CSV")->required();
  command->add_option("--mode", options->mode, "working mode, one + or - per leg (default all +)");
  add_solver_option(*command, options->solver);
  command->add_option("--threads", options->threads, "threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  command->add_option(
      "--fields", options->fields,
      "theta, K, min-trans-stiffness, max-trans-stiffness (N/m), min-rot-stiffness, "
      "max-rot-stiffness (N m/rad), deflection (m, needs --wrench), "
      "worst-force-deflection (m/N), worst-moment-deflection (rad/(N m)), "
      "serial-singularity, parallel-singularity (0..1)");
  command->add_option("--wrench", options->wrench,
                      "Fx,Fy,Fz,Mx,My,Mz at O (N, N m) for deflection");
  command
      ->add_option("--singularity-threshold", options->singularity_threshold,
                   "rows whose singularity measure (0..1) is below this are 'singular' "
                   "(default 1e-6)")
      ->check(CLI::Range(0.0, 1.0));
  command->callback([options, &runner] { runner = [options] { return run_batch(*options); }; });
}

}  // namespace msa::cli
