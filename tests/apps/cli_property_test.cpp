// A property test over the whole command line (issue 9, systematic guard): random designs, pose
// files, outputs and flags, drawn from the categories the audit found (non-finite and huge
// numbers, missing values, flags that swallow flags, junk bytes, inputs as outputs, devices,
// symlinks, directories). Whatever the run, the contract of docs/reliability.md holds:
//  - the exit status is documented (0, 2, 3, 4);
//  - on error: nothing on stdout, one line on stderr (after any warning lines), printable;
//  - no file is left behind, and a failed run changes no file that existed;
//  - on success: every number printed (JSON, table, CSV) is finite.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kCli;
using msa::test::kExamples;

using Rng = std::mt19937_64;

template <class T>
const T& pick(Rng& rng, const std::vector<T>& items) {
  return items[std::uniform_int_distribution<std::size_t>(0, items.size() - 1)(rng)];
}
bool chance(Rng& rng, double p) {
  return std::uniform_real_distribution<double>(0, 1)(rng) < p;
}

// How hostile this run is (0: a careful user, 1: an attacker): each run draws one, so that the
// valid paths (success, unreachable, environment failures) are reached as often as the invalid.
double noise = 0.0;
bool noisy(Rng& rng, double p) {
  return chance(rng, p * noise);
}

// A number as a user, a careless user or an attacker might type it.
std::string number(Rng& rng) {
  static const std::vector<std::string> odd = {
      "0",       "-0",   "1e300",     "-1e300", "1e-300", "nan", "inf", "-inf",  "1e309",
      "0x1p3",   "1,5",  "",          " ",      "+",      "--",  "1e",  "12abc", "\xff\xfe",
      "\x1b[2J", "1e-7", "89.999999", "180",    "-180",   "90",  "1e5", "1e6",   "3.14159"};
  if (!noisy(rng, 0.4)) {
    return std::to_string(std::uniform_real_distribution<double>(-60, 60)(rng));
  }
  return pick(rng, odd);
}

std::string numbers(Rng& rng, int count) {
  int n = count;
  if (noisy(rng, 0.1)) {
    n += chance(rng, 0.5) ? 1 : -1;
  }
  std::string text;
  for (int k = 0; k < n; ++k) {
    text += (k > 0 ? "," : "") + number(rng);
  }
  return noisy(rng, 0.05) ? text + "," : text;
}

// A file's text with a few values replaced, lines dropped or junk added.
std::string mutated(Rng& rng, const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line)) {
    if (noisy(rng, 0.03)) {
      continue;  // a dropped line
    }
    if (noisy(rng, 0.08)) {
      // Replace the first number on the line.
      const std::size_t at = line.find_first_of("0123456789", line.find(':') + 1);
      if (at != std::string::npos && line.find(':') != std::string::npos) {
        const std::size_t end = line.find_first_of(",} #", at);
        line =
            line.substr(0, at) + number(rng) + (end == std::string::npos ? "" : line.substr(end));
      }
    }
    if (noisy(rng, 0.01)) {
      line += pick(rng, std::vector<std::string>{"\nlegs: 2", "\nunknown: 1", "\nname: \xff",
                                                 "\n  radius: 0.1", " {", "\t", "\x00"});
    }
    out += line + "\n";
  }
  if (noisy(rng, 0.05)) {
    out = std::string(static_cast<std::size_t>(rng() % 200), static_cast<char>(rng() % 256));
  }
  return out;
}

// An example design, mutated.
std::string design_text(Rng& rng) {
  static const std::vector<std::string> names = {"wrist-rehab", "agile-eye", "middle-actuated",
                                                 "non-symmetric"};
  return mutated(rng, test::read_text(kExamples + pick(rng, names) + ".yaml"));
}

std::string poses_text(Rng& rng) {
  std::string text =
      noisy(rng, 0.3) ? pick(rng, std::vector<std::string>{"\xEF\xBB\xBFZ,Y,X", "x,y,z", "", "z,y"})
                      : "z,y,x";
  const int rows = static_cast<int>(1 + rng() % 12);
  for (int k = 0; k < rows; ++k) {
    text += "\n" + (!noisy(rng, 0.1) ? numbers(rng, 3) : std::string(rng() % 5000, '9'));
  }
  return !noisy(rng, 0.2) ? text + "\n" : text;
}

struct Scenario {
  std::vector<std::string> arguments;
  std::set<std::string> outputs;      // files (relative to the work directory) a success may write
  std::set<std::string> output_dirs;  // directories whose every file a success may write
  bool json = false;
  bool reports_on_status_3 = false;  // optimize without a feasible design writes its report
};

Scenario scenario(Rng& rng) {
  Scenario s;
  const std::string command =
      pick(rng, noisy(rng, 0.05)
                    ? std::vector<std::string>{"nonsense", "", "--json"}
                    : std::vector<std::string>{"stiffness", "stiffness", "deflection", "ik", "fk",
                                               "link", "batch", "batch", "batch", "map"});
  s.arguments.push_back(command);
  s.arguments.push_back(
      !noisy(rng, 0.1) ? "design.yaml"
                       : pick(rng, std::vector<std::string>{"missing.yaml", "/dev/zero", ".", ""}));
  std::vector<std::vector<std::string>> groups;  // a flag with its value, shuffled as one
  const auto flag = [&](const std::string& name, const std::string& value) {
    if (noisy(rng, 0.05)) {
      groups.push_back({name + "="});  // an empty value
    } else if (noisy(rng, 0.05)) {
      groups.push_back({name});  // the value forgotten
    } else {
      groups.push_back({name, value});
    }
  };
  const auto output = [&](const std::string& default_name) {
    const std::string name =
        chance(rng, 0.8) ? default_name
                         : pick(rng, std::vector<std::string>{
                                         "design.yaml", "poses.csv", "existing.csv", "link.csv",
                                         "adir", "/dev/full", "/dev/null", "nodir/x.csv", "-"});
    return name;
  };
  if (command == "stiffness" || command == "deflection" || command == "ik") {
    flag("--orientation", numbers(rng, 3));
  }
  if (command == "deflection" || ((command == "batch" || command == "map") && chance(rng, 0.3))) {
    flag("--wrench", numbers(rng, 6));
  }
  if (command == "deflection" && chance(rng, 0.1)) {
    // Large displacements, kept cheap: two load steps, whole links.
    groups.push_back({"--nonlinear"});
    flag("--steps", noisy(rng, 0.3) ? pick(rng, std::vector<std::string>{"0", "x", "-3"}) : "2");
    flag("--link-segments", noisy(rng, 0.3) ? "0" : "1");
  }
  if (command == "fk") {
    flag("--theta", numbers(rng, 3));
  }
  if (command == "link") {
    flag("--link", noisy(rng, 0.3) ? pick(rng, std::vector<std::string>{"middle", ""})
                                   : pick(rng, std::vector<std::string>{"proximal", "distal"}));
  }
  if (command != "link" && command != "fk" && chance(rng, 0.3)) {
    flag("--mode", noisy(rng, 0.5) ? pick(rng, std::vector<std::string>{"++", "abc", ""})
                                   : pick(rng, std::vector<std::string>{"+++", "+-+", "---"}));
  }
  if (command != "link" && command != "fk" && chance(rng, 0.2)) {
    flag("--singularity-threshold", noisy(rng, 0.5) ? number(rng) : "1e-5");
  }
  if ((command == "stiffness" || command == "deflection" || command == "batch") &&
      chance(rng, 0.3)) {
    flag("--solver",
         noisy(rng, 0.3) ? "x" : pick(rng, std::vector<std::string>{"fast", "dense", "vjm"}));
  }
  if (command == "batch") {
    flag("--poses", !noisy(rng, 0.1)
                        ? "poses.csv"
                        : pick(rng, std::vector<std::string>{"missing.csv", "/dev/zero", "-"}));
    const std::string out = output("k.csv");
    flag("--out", out);
    s.outputs.insert(out);
    if (chance(rng, 0.4)) {
      flag("--fields",
           noisy(rng, 0.3)
               ? pick(rng, std::vector<std::string>{"bogus", ""})
               : pick(rng, std::vector<std::string>{"theta", "K", "min-rot-stiffness", "deflection",
                                                    "worst-force-deflection", "theta,deflection"}));
    }
    if (chance(rng, 0.2)) {
      flag("--threads", noisy(rng, 0.5) ? pick(rng, std::vector<std::string>{"0", "-1", "5000"})
                                        : pick(rng, std::vector<std::string>{"1", "2"}));
    }
  }
  if (command == "map") {
    flag("--grid", noisy(rng, 0.5)
                       ? pick(rng, std::vector<std::string>{"q:1:2:3", "y:-1e300:1:2", ""})
                       : pick(rng, std::vector<std::string>{"y:-30:30:4", "x:-10:10:3,y:-5:5:2",
                                                            "y:0:0:1", "y:-60:60:5"}));
    flag("--index", noisy(rng, 0.3) ? "nope"
                                    : pick(rng, std::vector<std::string>{
                                                    "min-rot-stiffness", "deflection",
                                                    "serial-singularity,min-trans-stiffness"}));
    const std::string prefix =
        chance(rng, 0.85) ? "m" : pick(rng, std::vector<std::string>{"adir", "nodir/m", "adir/"});
    flag("--out", prefix);
    for (const char* extension : {".csv", ".json", ".png"}) {
      s.outputs.insert(prefix + extension);
    }
  }
  if (chance(rng, 0.4)) {
    groups.push_back({"--json"});
    s.json = true;
  }
  if (noisy(rng, 0.05)) {
    groups.push_back({pick(rng, std::vector<std::string>{"--bogus", "extra", "--json=1"})});
  }
  std::shuffle(groups.begin(), groups.end(), rng);  // flags in any order
  for (const std::vector<std::string>& group : groups) {
    s.arguments.insert(s.arguments.end(), group.begin(), group.end());
  }
  return s;
}

std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    const std::string name = std::filesystem::relative(entry.path(), dir).string();
    files[name] = entry.is_symlink()     ? "link:" + std::filesystem::read_symlink(entry).string()
                  : entry.is_directory() ? "dir"
                                         : test::read_text(entry.path());
  }
  return files;
}

bool printable_line(const std::string& line) {
  for (const char c : line) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      return false;
    }
  }
  return true;
}

void expect_finite_json(const nlohmann::json& document, const std::string& context) {
  if (document.is_number_float()) {
    EXPECT_TRUE(std::isfinite(document.get<double>())) << context;
  }
  if (document.is_structured()) {
    for (const nlohmann::json& item : document) {
      expect_finite_json(item, context);
    }
  }
}

// Every cell of a CSV or word of a table that looks like a number must be finite.
void expect_finite_text(const std::string& text, const std::string& context) {
  for (const char* bad : {"nan", "inf", "NaN", "Inf"}) {
    std::size_t at = text.find(bad);
    while (at != std::string::npos) {
      // Allowed inside words (e.g. "infinite", "singular" does not contain them; "unreachable"
      // neither): a match must not stand alone between separators.
      const bool left = at == 0 || std::string(",; \n\t(=").find(text[at - 1]) != std::string::npos;
      const std::size_t end = at + std::strlen(bad);
      const bool right =
          end == text.size() || std::string(",; \n\t)").find(text[end]) != std::string::npos;
      EXPECT_FALSE(left && right) << context << ": a non-finite number in\n"
                                  << text.substr(0, 2000);
      at = text.find(bad, end);
    }
  }
}

// Whether `name` (relative to the work directory) is one of the scenario's outputs.
bool declared(const Scenario& s, const std::string& name) {
  if (s.outputs.count(name) > 0 || (name == "existing.csv" && s.outputs.count("link.csv") > 0)) {
    return true;
  }
  for (const std::string& dir : s.output_dirs) {
    if (name == dir || name.rfind(dir + "/", 0) == 0) {
      return true;
    }
  }
  return false;
}

// The work directory every run starts from: the inputs, a file, a link to it and a directory.
void lay_out(const std::filesystem::path& work, Rng& rng) {
  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work / "adir");
  std::ofstream(work / "design.yaml", std::ios::binary) << design_text(rng);
  std::ofstream(work / "poses.csv", std::ios::binary) << poses_text(rng);
  std::ofstream(work / "existing.csv") << "previous\n";
  std::filesystem::create_symlink("existing.csv", work / "link.csv");
}

// Runs one scenario in `work` and checks the contract of docs/reliability.md; returns the status.
int run_and_check(const Scenario& s, const std::filesystem::path& root,
                  const std::filesystem::path& work, int run, const std::string& environment) {
  const auto before = snapshot(work);
  std::string arguments =
      "-C " + test::quoted(work.string()) + " " + environment + " " + test::quoted(kCli);
  std::string shown;
  for (const std::string& argument : s.arguments) {
    arguments += " " + test::quoted(argument);
    shown += " " + test::quoted(argument);
  }
  const test::RunResult r = test::run_program("/usr/bin/env", arguments, root);
  const std::string context = "run " + std::to_string(run) + ": msa-stiffness" + shown +
                              "\nstderr: " + r.err.substr(0, 500) + "\ndesign:\n" +
                              test::read_text(work / "design.yaml").substr(0, 3000);
  if (noise == 0.0 && r.status == 2 && std::getenv("MSA_PROPERTY_DEBUG")) {
    std::fprintf(stderr, "%s\n", context.substr(0, 400).c_str());
  }
  EXPECT_TRUE(r.status == 0 || r.status == 2 || r.status == 3 || r.status == 4) << context;
  const std::vector<std::string> lines = test::lines_of(r.err);
  for (const std::string& line : lines) {
    EXPECT_TRUE(printable_line(line)) << context;
    EXPECT_LT(line.size(), 3000u) << context;
  }
  const auto after = snapshot(work);
  const bool wrote = r.status == 0 || (r.status == 3 && s.reports_on_status_3);
  if (r.status != 0) {
    EXPECT_EQ(r.out, "") << context;
    EXPECT_GE(lines.size(), 1u) << context;
    for (std::size_t k = 0; k + 1 < lines.size(); ++k) {
      EXPECT_NE(lines[k].find(": warning: "), std::string::npos) << context;
    }
    if (!wrote) {
      EXPECT_EQ(after, before) << context;  // nothing left behind, nothing changed
      return r.status;
    }
  }
  // Success: only the declared outputs are new or changed, and every number is finite.
  for (const auto& [name, content] : after) {
    const auto was = before.find(name);
    const bool changed = was == before.end() || was->second != content;
    EXPECT_TRUE(!changed || declared(s, name)) << context << "\nunexpected file: " << name;
    if (changed && name.size() > 4 && name.compare(name.size() - 4, 4, ".png") != 0) {
      expect_finite_text(content, context + "\nin " + name);
    }
  }
  for (const auto& [name, content] : before) {
    EXPECT_TRUE(after.count(name) > 0 || declared(s, name)) << context << "\nremoved: " << name;
  }
  if (r.status != 0) {
    return r.status;
  }
  if (s.json && !s.outputs.count("-")) {
    const nlohmann::json document = nlohmann::json::parse(r.out, nullptr, false);
    EXPECT_FALSE(document.is_discarded()) << context << "\nstdout: " << r.out.substr(0, 500);
    expect_finite_json(document, context);
  } else {
    expect_finite_text(r.out, context);
  }
  return r.status;
}

// The runs must reach every outcome, or the generator has gone blind.
void expect_every_status(const std::map<int, int>& statuses) {
  std::ostringstream summary;
  for (const auto& [status, count] : statuses) {
    summary << status << ":" << count << " ";
  }
  for (const int status : {0, 2, 3, 4}) {
    EXPECT_GT(statuses.count(status), 0u)
        << "no run ended with status " << status << " (" << summary.str() << ")";
  }
  ::testing::Test::RecordProperty("statuses", summary.str());
}

int property_runs(int default_runs, int divisor) {
  // MSA_PROPERTY_RUNS sets another count (make sanitize: fewer, each run of the sanitized
  // program being slower); `divisor` scales it for the slower commands.
  const char* runs_text = std::getenv("MSA_PROPERTY_RUNS");
  return runs_text != nullptr ? std::max(50 / divisor, std::atoi(runs_text) / divisor)
                              : default_runs;
}

TEST(CliProperty, RandomRunsKeepTheContract) {
  const std::filesystem::path root = test::scratch_directory();
  const std::filesystem::path work = root / "work";
  Rng rng(20261215);
  // 600 runs (90 s in the Release build: the map runs draw with Python).
  const int runs = property_runs(600, 1);
  std::map<int, int> statuses;
  for (int run = 0; run < runs; ++run) {
    noise = pick(rng, std::vector<double>{0.0, 0.0, 0.1, 0.3, 1.0});
    lay_out(work, rng);
    const Scenario s = scenario(rng);
    ++statuses[run_and_check(s, root, work, run, "")];
    if (HasFatalFailure() || HasNonfatalFailure()) {
      break;
    }
  }
  std::filesystem::remove_all(root);
  expect_every_status(statuses);
}

// The study commands (sweep, optimize), compare, mechanism, and mechanism files read by
// stiffness and deflection (linear and --nonlinear): their inputs mutated as above.
std::string study_text(Rng& rng) {
  std::string text =
      "design: " + std::string(chance(rng, 0.7) ? "design.yaml" : kExamples + "wrist-rehab.yaml") +
      "\nworkspace: {grid: \"y:-20:20:3,x:-20:20:3\"}\n" + (chance(rng, 0.3) ? "mode: any\n" : "") +
      "variables:\n  angles.alpha1: [40, 80]\n  proximal.section.radial: [6 mm, 20 mm]\n" +
      (chance(rng, 0.2) ? "choices:\n  actuation: [base, middle]\n" : "") +
      "objectives:\n  - {maximize: effective-rot-stiffness, over: " +
      pick(rng, std::vector<std::string>{"min", "mean", "q10"}) + "}\n" +
      (chance(rng, 0.4) ? "  - {minimize: mass}\n" : "") + "constraints:\n  - {index: mass, max: " +
      pick(rng, std::vector<std::string>{"0.2", "0.001"}) + " kg}\n" +
      pick(rng, std::vector<std::string>{"sweep: {method: grid, points: 3}\n",
                                         "sweep: {method: lhs, samples: 6, seed: 2}\n"}) +
      "optimize: {evaluations: 40, population: 8}\n";
  return mutated(rng, text);
}

Scenario study_scenario(Rng& rng) {
  Scenario s;
  const std::string command =
      pick(rng, std::vector<std::string>{"sweep", "optimize", "compare", "mechanism",
                                         "mechanism-file", "mechanism-file"});
  std::vector<std::vector<std::string>> groups;
  const auto flag = [&](const std::string& name, const std::string& value) {
    if (noisy(rng, 0.05)) {
      groups.push_back({name});  // the value forgotten
    } else {
      groups.push_back({name, value});
    }
  };
  const auto out_dir = [&] {
    const std::string dir =
        chance(rng, 0.85) ? "sdir"
                          : pick(rng, std::vector<std::string>{"adir", "existing.csv", "/dev/null",
                                                               "nodir/sdir", "design.yaml"});
    flag("--out", dir);
    s.output_dirs.insert(dir);
  };
  if (command == "sweep" || command == "optimize") {
    s.arguments = {command, !noisy(rng, 0.1) ? "study.yaml" : "/dev/zero"};
    out_dir();
    s.reports_on_status_3 = command == "optimize";
    if (command == "optimize" && chance(rng, 0.3)) {
      flag("--evaluations", noisy(rng, 0.5)
                                ? pick(rng, std::vector<std::string>{"-1", "2.5", "9", "1e9", "x"})
                                : "20");
    }
    if (command == "optimize" && chance(rng, 0.3)) {
      flag("--seed",
           noisy(rng, 0.5) ? pick(rng, std::vector<std::string>{"-1", "4294967296", "x"}) : "7");
    }
    groups.push_back({"--quiet"});
  } else if (command == "compare") {
    s.arguments = {"compare", "design.yaml"};
    if (chance(rng, 0.4)) {
      s.arguments.push_back(kExamples + "agile-eye.yaml");
    }
    flag("--workspace",
         noisy(rng, 0.3) ? pick(rng, std::vector<std::string>{"y:-1:1:0", "poses.csv", "adir", "q"})
                         : pick(rng, std::vector<std::string>{"y:-20:20:4", "poses.csv",
                                                              "y:-10:10:3,x:-10:10:2"}));
    flag("--index", noisy(rng, 0.3) ? "nope" : "min-rot-stiffness,deflection");
    if (chance(rng, 0.4)) {
      flag("--quantile", noisy(rng, 0.5) ? number(rng) : "10");
    }
    if (chance(rng, 0.3)) {
      flag("--wrench", numbers(rng, 6));
    }
    if (chance(rng, 0.3)) {
      groups.push_back({"--modes"});
    }
    if (chance(rng, 0.5)) {
      const std::string prefix =
          chance(rng, 0.8) ? "cmp"
                           : pick(rng, std::vector<std::string>{"adir", "/dev/stdout", "nodir/c"});
      flag("--out", prefix);
      for (const char* extension : {".csv", ".json", ".png"}) {
        s.outputs.insert(prefix + extension);
      }
    }
  } else if (command == "mechanism") {
    s.arguments = {"mechanism", "design.yaml"};
    flag("--orientation", numbers(rng, 3));
    const std::string out = chance(rng, 0.5) ? "m.yaml" : "-";
    flag("--out", out);
    s.outputs.insert(out);
  } else {
    s.arguments = {pick(rng, std::vector<std::string>{"stiffness", "deflection", "deflection"}),
                   "mech.yaml"};
    if (s.arguments[0] == "deflection") {
      if (chance(rng, 0.7)) {
        flag("--wrench", numbers(rng, 6));
      }
      if (chance(rng, 0.3)) {
        groups.push_back({"--nonlinear"});
        flag("--steps", noisy(rng, 0.3) ? "0" : "2");
      }
    }
  }
  if (chance(rng, 0.4) && command != "sweep" && command != "optimize") {
    groups.push_back({"--json"});
    s.json = true;
  }
  std::shuffle(groups.begin(), groups.end(), rng);
  for (const std::vector<std::string>& group : groups) {
    s.arguments.insert(s.arguments.end(), group.begin(), group.end());
  }
  return s;
}

TEST(CliProperty, StudiesCompareAndMechanismFilesKeepTheContract) {
  const std::filesystem::path root = test::scratch_directory();
  const std::filesystem::path work = root / "work";
  // Pictures are drawn by a stand-in interpreter that writes a PNG signature to the last argument
  // (the picture's path): their own tests cover them, this test the commands' contract, at a
  // fraction of the time (matplotlib takes about a second a picture).
  const std::filesystem::path stub = root / "python-stub";
  std::ofstream(stub)
      << "#!/bin/sh\nfor a; do last=$a; done\nprintf '\\211PNG\\r\\n' > \"$last\"\n";
  std::filesystem::permissions(stub, std::filesystem::perms::owner_all);
  const std::string environment = "MSA_STIFFNESS_PYTHON=" + test::quoted(stub.string());
  static const std::vector<std::string> mechanisms = {"delta", "wrist-rehab-home",
                                                      "wrist-rehab-elastic-platform"};
  Rng rng(20261225);
  const int runs = property_runs(150, 4);
  std::map<int, int> statuses;
  for (int run = 0; run < runs; ++run) {
    noise = pick(rng, std::vector<double>{0.0, 0.0, 0.1, 0.3, 1.0});
    lay_out(work, rng);
    std::ofstream(work / "study.yaml", std::ios::binary) << study_text(rng);
    std::ofstream(work / "mech.yaml", std::ios::binary) << mutated(
        rng, test::read_text(kExamples + "mechanisms/" + pick(rng, mechanisms) + ".yaml"));
    const Scenario s = study_scenario(rng);
    ++statuses[run_and_check(s, root, work, run, environment)];
    if (HasFatalFailure() || HasNonfatalFailure()) {
      break;
    }
  }
  std::filesystem::remove_all(root);
  expect_every_status(statuses);
}

}  // namespace
}  // namespace msa
