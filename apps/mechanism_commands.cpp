// stiffness, deflection and link on a mechanism file (kind: mechanism, docs/mechanism-file.md):
// the general structure model condensed onto the file's output nodes.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli_common.hpp"
#include "mechanism_commands.hpp"
#include "msa/constants.hpp"
#include "msa/engine/stiffness_matrix.hpp"
#include "msa/engine/structure.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/io/quantity.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::cli {

// A mechanism file's wrench and --wrench have one bound (docs/reliability.md).
static_assert(io::kMaxMechanismWrench == kMaxWrench);

namespace {
const std::vector<std::string> kTwistLabels = {"dp_x",   "dp_y",   "dp_z",
                                               "dphi_x", "dphi_y", "dphi_z"};
const std::vector<std::string> kWrenchLabels = {"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"};

nlohmann::json matrix_json(const MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    std::vector<double> row(static_cast<std::size_t>(M.cols()));
    for (Eigen::Index c = 0; c < M.cols(); ++c) {
      row[static_cast<std::size_t>(c)] = M(r, c);
    }
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json six_json(const Vector6d& v) {
  return std::vector<double>(v.data(), v.data() + 6);
}

std::vector<std::string> output_names(const io::Mechanism& mechanism) {
  std::vector<std::string> names;
  for (const int node : mechanism.structure.output_nodes()) {
    names.push_back(mechanism.structure.node_label(node));
  }
  return names;
}

// "(a, b, c)" in engineering form, rounding residue below 1e-12 of the largest shown as 0.
std::string triple(const Vector3d& v) {
  const double scale = v.cwiseAbs().maxCoeff();
  return "(" + io::engineering(v.x(), 6, scale) + ", " + io::engineering(v.y(), 6, scale) + ", " +
         io::engineering(v.z(), 6, scale) + ")";
}

// Called once every number of a result is computed, before anything is printed: a non-finite
// one is a defect (exit 70), never printed, and never after part of a table went out.
void require_finite_result(bool finite) {
  if (!finite) {
    throw std::logic_error("a result is not finite");
  }
}

bool all_finite(const std::vector<Vector6d>& values) {
  return std::all_of(values.begin(), values.end(),
                     [](const Vector6d& value) { return value.allFinite(); });
}

// The free motions of the single output's singular K, each a screw (M32) with its axis point
// nearest to the output, as the structure model names an internal mobility.
std::vector<engine::Screw> free_motions(const io::Mechanism& mechanism, const Matrix6d& K) {
  const Vector3d at = mechanism.structure.position(mechanism.structure.output_nodes().front());
  const Matrix6Xd twists = engine::stiffness_free_motions(K);
  std::vector<engine::Screw> screws;
  for (Eigen::Index k = 0; k < twists.cols(); ++k) {
    screws.push_back(
        engine::twist_screw(twists.col(k), at, at, engine::structure_length(mechanism.structure)));
  }
  return screws;
}

nlohmann::json screw_json(const engine::Screw& screw, double length) {
  nlohmann::json out;
  out["motion"] = screw.translation ? "translation" : "rotation";
  out["axis"] = std::vector<double>(screw.axis.data(), screw.axis.data() + 3);
  if (!screw.translation) {
    out["point"] = std::vector<double>(screw.point.data(), screw.point.data() + 3);
    out["pitch"] = screw.pitch;
  }
  out["description"] = engine::describe_screw(screw, length);
  return out;
}

// "a rotation about ... ; a translation along ..." for messages.
std::string free_motion_text(const io::Mechanism& mechanism, const Matrix6d& K) {
  std::string text;
  for (const engine::Screw& screw : free_motions(mechanism, K)) {
    text += (text.empty() ? "" : "; ") +
            engine::describe_screw(screw, engine::structure_length(mechanism.structure));
  }
  return text;
}

}  // namespace

nlohmann::json StructureReport::json_header(const io::Mechanism& mechanism) const {
  nlohmann::json out = json;
  out["kind"] = kind;
  out["name"] = mechanism.name;
  return out;
}

std::string StructureReport::title(const io::Mechanism& mechanism) const {
  return (what.empty() ? "mechanism" : what) + " '" + mechanism.name + "'";
}

bool is_mechanism_file(const CommonOptions& common) {
  return common.file->is_mechanism(common.design_path);
}

namespace {
// The mechanism of the command's design file, from the text read once.
io::Mechanism mechanism_of(const CommonOptions& common) {
  return io::parse_mechanism(common.design_text(), common.design_path);
}
}  // namespace

void refuse_pose_flags(const PoseOptions& pose) {
  for (const auto& [flag, value] :
       {std::pair<const char*, const std::string&>{"--orientation", pose.orientation},
        {"--mode", pose.mode}}) {
    if (!value.empty()) {
      throw UsageError(std::string(flag) +
                       " does not apply to a mechanism file (it describes one configuration)");
    }
  }
}

int run_mechanism_stiffness(const CommonOptions& common) {
  return report_structure_stiffness(mechanism_of(common), common.json, StructureReport{});
}

int report_structure_stiffness(const io::Mechanism& mechanism, bool json,
                               const StructureReport& report) {
  engine::StructureData data;
  const MatrixXd K = engine::condensed_stiffness(mechanism.structure, data);
  const std::vector<std::string> outputs = output_names(mechanism);
  const bool single = outputs.size() == 1;
  const bool definite = single && !engine::is_singular_stiffness(K);
  std::optional<engine::StiffnessIndices> indices;
  if (definite) {
    indices = engine::stiffness_indices(K);
  }
  require_finite_result(K.allFinite() &&
                        (!indices || (std::isfinite(1.0 / indices->worst_moment_deflection) &&
                                      std::isfinite(1.0 / indices->worst_force_deflection))));
  if (json) {
    nlohmann::json out = report.json_header(mechanism);
    out["outputs"] = outputs;
    out["K"] = matrix_json(K);
    out["nodes"] = mechanism.structure.node_count();
    out["elements"] = mechanism.structure.element_count();
    if (single) {
      out["rank"] = engine::stiffness_rank(K);
    }
    if (single && !definite) {
      // The free motions at the output: K's null space as screws (global axes, m, m/rad).
      out["free_motions"] = nlohmann::json::array();
      for (const engine::Screw& screw : free_motions(mechanism, K)) {
        out["free_motions"].push_back(
            screw_json(screw, engine::structure_length(mechanism.structure)));
      }
    }
    if (definite) {
      out["indices"] = indices_json(K);
    }
    out["units"] =
        "K: N/m, N/rad, N m/rad, global axes at each output; rows (dp_x, dp_y, dp_z, dphi_x, "
        "dphi_y, dphi_z) of each output in turn, columns (F_x, F_y, F_z, M_x, M_y, M_z) likewise";
    print_json(out);
    return 0;
  }
  std::ostringstream out;  // written out whole, once complete
  out << "Stiffness of " << report.title(mechanism) << " (" << mechanism.structure.node_count()
      << " nodes, " << mechanism.structure.element_count() << " elements), global axes\n"
      << report.lines;
  if (indices) {
    out << "Felt at '" << outputs.front() << "' (weakest direction):\n"
        << "  effective rotational stiffness    " << std::setw(10)
        << io::engineering(1.0 / indices->worst_moment_deflection, 4) << " N m/rad\n"
        << "  effective translational stiffness " << std::setw(10)
        << io::engineering(1.0 / indices->worst_force_deflection, 4) << " N/m\n";
  } else if (single) {
    out << "K is singular at '" << outputs.front() << "': rank " << engine::stiffness_rank(K)
        << ", the output's free motion: " << free_motion_text(mechanism, K) << "\n";
  }
  for (std::size_t a = 0; a < outputs.size(); ++a) {
    for (std::size_t b = 0; b < outputs.size(); ++b) {
      out << "\nK, rows: motion of '" << outputs[a] << "', columns: wrench at '" << outputs[b]
          << "' (N/m, N/rad, N m/rad):\n";
      print_matrix(
          out, K.block<6, 6>(6 * static_cast<Eigen::Index>(a), 6 * static_cast<Eigen::Index>(b)),
          kTwistLabels, kWrenchLabels);
    }
  }
  std::cout << out.str();
  return 0;
}

namespace {

// The JSON common to the linear and the nonlinear deflection of a mechanism.
nlohmann::json deflection_json(const io::Mechanism& mechanism, const StructureReport& report,
                               const std::string& output, const Vector6d& wrench,
                               const Vector6d& deflection, const std::vector<Vector6d>& nodes) {
  nlohmann::json out = report.json_header(mechanism);
  out["output"] = output;
  out["wrench"] = six_json(wrench);
  out["deflection"] = six_json(deflection);
  nlohmann::json by_name = nlohmann::json::object();
  for (int k = 0; k < mechanism.structure.node_count(); ++k) {
    by_name[mechanism.structure.node_label(k)] = six_json(nodes[k]);
  }
  out["nodes"] = by_name;
  return out;
}

// Every node's line of the table: its displacement (mm) and rotation (deg, named `rotation`).
void print_nodes(std::ostream& out, const engine::Structure& s, const std::vector<Vector6d>& nodes,
                 const char* rotation) {
  out << "\nEvery node (mm, deg):\n";
  std::size_t width = 4;
  for (int k = 0; k < s.node_count(); ++k) {
    width = std::max(width, s.node_label(k).size());
  }
  for (int k = 0; k < s.node_count(); ++k) {
    out << "  " << std::left << std::setw(static_cast<int>(width)) << s.node_label(k) << std::right
        << "  dp " << triple(nodes[k].head<3>() * 1e3) << "  " << rotation << " "
        << triple(nodes[k].tail<3>() / kDegree) << "\n";
  }
}

// --nonlinear on a mechanism file: the deflected state of every node (displacement and rotation
// vector) instead of the linear one; element wrenches are not reported.
int report_nonlinear_mechanism(const io::Mechanism& mechanism, const StructureReport& report,
                               const std::string& output, const Vector6d& wrench,
                               const Vector6d& linear, const NonlinearRequest& request, bool json) {
  // No hint: the robots' (--curve, map --index critical-load) does not apply to a mechanism file,
  // and the message already names the critical load and the last stable state.
  const engine::NonlinearSolution solution =
      solve_or_explain(mechanism.structure, wrench, request, "");
  const engine::Structure& s = mechanism.structure;
  std::vector<Vector6d> nodes;
  for (int k = 0; k < s.node_count(); ++k) {
    Vector6d dt;
    dt << solution.nodes[k].position - s.position(k), rotation_vector(solution.nodes[k].rotation);
    nodes.push_back(dt);
  }
  require_finite_result(solution.output_deflection.allFinite() && all_finite(nodes) &&
                        solution.tangent_compliance.allFinite() &&
                        (!solution.tangent_stiffness || solution.tangent_stiffness->allFinite()));
  if (json) {
    nlohmann::json out =
        deflection_json(mechanism, report, output, wrench, solution.output_deflection, nodes);
    add_nonlinear_json(out, solution, linear, request, false);
    out["units"] =
        "deflection and nodes: (dp_x, dp_y, dp_z) m, rotation vector (phi_x, phi_y, phi_z) rad, "
        "global axes; wrench (F; M) N, N m; tangent_stiffness N/m, N/rad, N m/rad";
    print_json(out);
    return 0;
  }
  std::ostringstream out;  // written out whole, once complete
  out << "Deflection of " << report.title(mechanism) << " at '" << output
      << "' under the wrench there (global axes), large displacements\n"
      << report.lines;
  print_deflection(out, solution.output_deflection);
  print_nonlinear_summary(out, solution, linear);
  print_nodes(out, s, nodes, "phi");
  std::cout << out.str();
  return 0;
}

}  // namespace

int run_mechanism_deflection(const CommonOptions& common, const std::string& wrench_text,
                             const NonlinearRequest& nonlinear) {
  return report_structure_deflection(mechanism_of(common), wrench_text, common.json, nonlinear,
                                     StructureReport{});
}

int report_structure_deflection(const io::Mechanism& mechanism, const std::string& wrench_text,
                                bool json, const NonlinearRequest& nonlinear,
                                const StructureReport& report) {
  if (mechanism.structure.output_nodes().size() != 1) {
    throw UsageError("deflection: the mechanism has " +
                     std::to_string(mechanism.structure.output_nodes().size()) +
                     " output nodes; --wrench acts on a single one");
  }
  if (wrench_text.empty() && !mechanism.wrench) {
    throw UsageError("--wrench is required (the " +
                     std::string(report.what.empty() ? "mechanism" : "design") +
                     " file has no 'wrench')");
  }
  const Vector6d wrench = wrench_text.empty() ? *mechanism.wrench : parse_wrench(wrench_text);
  engine::StructureData data;
  const Matrix6d K = engine::output_stiffness(mechanism.structure, data);
  if (engine::is_singular_stiffness(K)) {
    throw PoseError("the output has a free motion (K is singular, rank " +
                    std::to_string(engine::stiffness_rank(K)) +
                    "): " + free_motion_text(mechanism, K) + "; no static deflection exists");
  }
  const Vector6d deflection = K.llt().solve(wrench);
  const engine::StructureState state =
      engine::structure_state(mechanism.structure, data, deflection);
  // The linear answer is part of every report (the nonlinear one shows it beside its own).
  require_finite_result(deflection.allFinite() && all_finite(state.node_deflections) &&
                        all_finite(state.element_wrenches));
  const std::string output = output_names(mechanism).front();
  if (nonlinear.enabled) {
    return report_nonlinear_mechanism(mechanism, report, output, wrench, deflection, nonlinear,
                                      json);
  }
  if (json) {
    nlohmann::json out =
        deflection_json(mechanism, report, output, wrench, deflection, state.node_deflections);
    nlohmann::json elements = nlohmann::json::object();
    for (int e = 0; e < mechanism.structure.element_count(); ++e) {
      elements[mechanism.structure.element(e).label] = six_json(state.element_wrenches[e]);
    }
    out["element_wrenches"] = elements;
    out["units"] =
        "deflection and nodes: (dp_x, dp_y, dp_z) m, (dphi_x, dphi_y, dphi_z) rad, global axes; "
        "wrench and element_wrenches (F; M) N, N m: element_wrenches act on each element at its "
        "'to' node (zero for rigid links and welds)";
    print_json(out);
    return 0;
  }
  std::ostringstream out;  // written out whole, once complete
  out << "Deflection of " << report.title(mechanism) << " at '" << output
      << "' under the wrench there (global axes)\n"
      << report.lines;
  print_deflection(out, deflection);
  print_nodes(out, mechanism.structure, state.node_deflections, "dphi");
  std::cout << out.str();
  return 0;
}

int run_mechanism_link(const CommonOptions& common, const std::string& element_name) {
  const io::Mechanism mechanism = mechanism_of(common);
  const bool json = common.json;
  if (element_name.empty()) {
    // No element named: the list, so that the user can pick one.
    if (json) {
      nlohmann::json elements = nlohmann::json::array();
      for (const io::MechanismElement& element : mechanism.elements) {
        elements.push_back(
            {{"name", element.name}, {"type", element.type}, {"description", element.description}});
      }
      print_json({{"kind", "mechanism"}, {"name", mechanism.name}, {"elements", elements}});
      return 0;
    }
    std::cout << "Elements of mechanism '" << mechanism.name << "' (give one with --link NAME):\n";
    for (const io::MechanismElement& element : mechanism.elements) {
      std::cout << "  " << element.name << ": " << element.description << "\n";
    }
    return 0;
  }
  const io::MechanismElement* found = nullptr;
  std::string names;
  for (const io::MechanismElement& element : mechanism.elements) {
    if (element.name == element_name) {
      found = &element;
    }
    if (element.compliance) {
      names += (names.empty() ? "" : ", ") + element.name;
    }
  }
  if (found == nullptr || !found->compliance) {
    throw UsageError("--link: " +
                     (found == nullptr ? "no element named '" + element_name + "'"
                                       : "'" + element_name + "' is a " + found->description +
                                             ", without a compliance") +
                     "; the flexible elements are: " + names);
  }
  const Matrix6d& C = *found->compliance;
  // In the element's own frame when it has one (a beam's x, y, z; an arc's tip frame).
  const Matrix6d C_local = found->frame ? Matrix6d(rotate_6x6(C, found->frame->transpose())) : C;
  require_finite_result(C.allFinite() && C_local.allFinite());
  if (json) {
    nlohmann::json out;
    out["kind"] = "mechanism";
    out["name"] = mechanism.name;
    out["link"] = found->name;
    out["type"] = found->type;
    out["description"] = found->description;
    out["compliance_global"] = to_json(C);
    if (found->frame) {
      out["compliance"] = to_json(C_local);
      out["frame"] = {{"e1", to_json(Vector3d(found->frame->col(0)))},
                      {"e2", to_json(Vector3d(found->frame->col(1)))},
                      {"e3", to_json(Vector3d(found->frame->col(2)))}};
    }
    out["units"] =
        "m/N, 1/N (= rad/N), rad/(N m); clamped at 'from', loaded at 'to'; translation first";
    print_json(out);
    return 0;
  }
  std::ostringstream out;  // written out whole, once complete
  out << "Compliance of element '" << found->name << "' of mechanism '" << mechanism.name
      << "': " << found->description << ", clamped at 'from', loaded at 'to'\n";
  if (found->frame) {
    out << "\nIn the element's frame (e1, e2, e3 = columns in global axes):\n";
    print_matrix(out, C_local, {"u1", "u2", "u3", "theta1", "theta2", "theta3"},
                 {"F1", "F2", "F3", "M1", "M2", "M3"});
  }
  out << "\nIn global axes (m/N, 1/N, rad/(N m)):\n";
  print_matrix(out, C, kTwistLabels, kWrenchLabels);
  std::cout << out.str();
  return 0;
}

}  // namespace msa::cli
