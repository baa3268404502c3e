#include "msa/fea/calculix.hpp"

#include "deck_writer.hpp"
#include "msa/constants.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "msa/elements/corotational.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/sys/cleanup.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/process.hpp"
#include "msa/sys/text.hpp"

namespace msa::fea {

namespace {

using detail::brick_mesh;
using detail::Writer;

// The solid mesh of one link placed as the beam model places it (spm::leg_geometry): xi along
// the arc, eta along the arc normal, zeta radial ((tangent, normal, radial) is right-handed).
void link_mesh(Writer& w, const CurvedBeam& beam, const ArcPlacement& arc, double radial_side,
               double normal_side, const MeshOptions& mesh, const std::string& elset,
               std::vector<int>& start_face, std::vector<int>& end_face) {
  // At least one element per 3 deg of arc (docs/validation.md), at least 8; the 1e-9 keeps an
  // arc of a whole number of 3 deg steps (90 deg: 30) from gaining one by rounding.
  const int ns =
      mesh.elements_along > 0
          ? mesh.elements_along
          : std::max(8, static_cast<int>(std::ceil(beam.arc_angle / (3.0 * kDegree) - 1e-9)));
  const Vector3d& start = arc.start_direction;
  const Vector3d& normal = arc.normal;
  const Vector3d tangent_dir = normal.cross(start);
  brick_mesh(
      w, ns, mesh.elements_normal, mesh.elements_radial,
      [&](double s, double e, double z) {
        const double phi = beam.arc_angle * s;
        const Vector3d radial = std::cos(phi) * start + std::sin(phi) * tangent_dir;
        return Vector3d(arc.centre + (beam.radius + z * radial_side) * radial +
                        e * normal_side * normal);
      },
      elset, start_face, end_face);
}

}  // namespace

namespace {

// Large rotations (NLGEOM): what the deck adds for the load and the reading of the platform.
struct LargeRotationParts {
  std::vector<int> platform_nodes;  // the platform body's own points (the handle, its frame)
  int load_node = 0;
  std::vector<int> frame_nodes;  // r Q e_x, r Q e_y, r Q e_z
  double frame_radius = 0.0;
};

// The spherical robot's deck. Linear: every joint as *EQUATIONs on the bodies' reference and
// rotation nodes, the platform a pair of nodes at O (M25). Large rotations (`large`, M48): each
// body also carries a node on its joint's axis, a revolute joint is two tied points (the
// reference nodes at O, the axis nodes), the actuator a lever spring, and the platform a rigid
// body with the load point and three frame points, whose displacements give its rotation.
Deck robot_deck(const spm::Design& design, const Matrix3d& Q, const spm::WorkingMode& mode,
                const MeshOptions& mesh, const std::optional<Vector6d>& shape_wrench,
                const LargeDeflectionLoad* large) {
  using namespace detail;
  for (const spm::LinkDesign* link : {&design.proximal, &design.distal}) {
    if (link->section.shape != SectionShape::rectangle) {
      throw InvalidInput("section.shape", "rectangle for the CalculiX model",
                         to_string(link->section.shape));
    }
  }
  const bool elastic = spm::has_elastic_platform(design);
  if (elastic && design.platform.section.shape != SectionShape::rectangle) {
    throw InvalidInput("platform.section.shape", "rectangle for the CalculiX model",
                       to_string(design.platform.section.shape));
  }
  const spm::InverseKinematics ik = spm::checked_inverse_kinematics(design, Q, mode, 0.0, false);
  Writer w;
  const Body platform{w.node(Vector3d::Zero()), w.node(Vector3d::Zero())};
  LargeRotationParts parts;
  // Section sides from the constants (rectangle: A = radial normal, I_normal = normal radial^3/12).
  const auto sides = rectangle_sides;
  const auto [proximal_radial, proximal_normal] = sides(design.proximal.section);
  const auto [distal_radial, distal_normal] = sides(design.distal.section);
  const CurvedBeam proximal = spm::proximal_beam(design);
  const CurvedBeam distal = spm::distal_beam(design);
  const auto [platform_radial, platform_normal] =
      elastic ? sides(design.platform.section) : std::pair<double, double>(0.0, 0.0);
  std::vector<int> hub_face;  // the spokes' inner end faces
  // A node of a body on an axis through O (large rotations), at distance r from O along it.
  const auto axis_node = [&](std::vector<int>& body_nodes, const Vector3d& axis, double r) {
    const int node = w.node(r * axis);
    body_nodes.push_back(node);
    return node;
  };
  for (int i = 0; i < design.legs; ++i) {
    const spm::LegGeometry g = spm::leg_geometry(design, i, Q, ik.theta[i]);
    const Vector3d& u = g.u;
    const Vector3d& wv = g.w;
    const Vector3d& v = g.v;
    const std::string leg = std::to_string(i + 1);
    std::vector<int> p_start, p_end, d_start, d_end;
    link_mesh(w, proximal, g.proximal_arc, proximal_radial, proximal_normal, mesh, "EPROXIMAL",
              p_start, p_end);
    link_mesh(w, distal, g.distal_arc, distal_radial, distal_normal, mesh, "EDISTAL", d_start,
              d_end);
    const bool base = design.actuation[i] == spm::Actuation::base;
    int q1 = 0, q2 = 0, q3 = 0, q4 = 0, lever_end = 0, anchor = 0;
    const double r = proximal.radius;
    // Large rotations: each body's reference node at its joint on the axis (near its face, which
    // CalculiX's nonlinear rigid-body constraints converge best with) and a second axis node at
    // O; a joint ties the two pairs.
    Vector3d at1 = Vector3d::Zero(), at2 = Vector3d::Zero(), at4 = Vector3d::Zero();
    if (large) {
      at1 = proximal.radius * u;
      at2 = proximal.radius * wv;
      at4 = distal.radius * v;
      q1 = axis_node(p_start, u, 0.0);
      q2 = axis_node(p_end, wv, 0.0);
      q3 = axis_node(d_start, wv, 0.0);
      q4 = axis_node(d_end, v, 0.0);
      // The actuator's lever: a point of the turning body r from the axis, and 10 r along the
      // tangent its anchor on the other body (the ground for a base motor).
      const Vector3d axis = base ? u : wv;
      const Vector3d e = axis.unitOrthogonal();
      const Vector3d lever = (base ? at1 : at2) + r * e;
      lever_end = w.node(lever);
      anchor = w.node(lever + 10.0 * r * axis.cross(e));
      (base ? p_start : d_start).push_back(lever_end);
      if (base) {
        w.constraints << "*BOUNDARY\n" << anchor << ", 1, 3\n";
      } else {
        p_end.push_back(anchor);
      }
    }
    const Body b1 = rigid_body(w, "NP" + leg + "A", p_start, at1);
    const Body b2 = rigid_body(w, "NP" + leg + "B", p_end, at2);
    const Body b3 = rigid_body(w, "ND" + leg + "A", d_start, at2);
    const Body b4 = rigid_body(w, "ND" + leg + "B", d_end, at4);
    // Joint 1-2 about u: translations fixed, rotation about u only (elastic when base-actuated).
    w.constraints << "*BOUNDARY\n" << b1.ref << ", 1, 3\n";
    // Joint 3-4 about w (elastic when middle-actuated); the reference nodes on the axis make the
    // rigid segment R1 w -> R2 w part of the distal body.
    equal_translations(w, b2, b3);
    // Joint 5-6 about v to the platform: its rigid body, or the outer end of the leg's spoke,
    // whose inner end is tied to the platform body (M34: the hub, rigid to O, is that body).
    Body platform_side = platform;
    int q5 = 0;
    if (elastic) {
      const Matrix3d R = Q * spm::platform_spoke_frame(design, i);
      std::vector<int> outer, inner;
      bar_mesh(w, design.distal.radius * v, Q * spm::platform_hub(design), R, platform_radial,
               platform_normal, mesh, 0, "EPLATFORM", outer, inner);
      if (large) {
        q5 = axis_node(outer, v, 0.0);
      }
      platform_side = rigid_body(w, "NS" + leg + "A", outer, at4);
      hub_face.insert(hub_face.end(), inner.begin(), inner.end());
      if (large) {
        tie_points(w, platform_side.ref, b4.ref);
      } else {
        equal_translations(w, platform_side, b4);
      }
    } else if (large) {
      // The platform's one reference node is at O: its point at the joint is a node of its body,
      // tied to b4's reference, and b4's node at O is tied to the platform's reference.
      tie_points(w, axis_node(parts.platform_nodes, v, distal.radius), b4.ref);
      tie_points(w, platform.ref, q4);
    } else {
      equal_translations(w, platform_side, b4);
    }
    if (large) {
      tie_points(w, 0, q1);
      tie_points(w, q2, q3);
      if (elastic) {
        tie_points(w, q5, q4);
      }
      lever_spring(w, lever_end, anchor, design.actuator_stiffness, r, i + 1);
      continue;
    }
    rotation_parallel(w, Body{}, b1, u);
    rotation_parallel(w, b2, b3, wv);
    rotation_parallel(w, platform_side, b4, v);
    if (base) {
      torsion_spring(w, Body{}, b1, u, design.actuator_stiffness, i + 1);
    } else {
      torsion_spring(w, b2, b3, wv, design.actuator_stiffness, i + 1);
    }
  }
  std::vector<int>& platform_nodes = elastic ? hub_face : parts.platform_nodes;
  if (large) {
    // The load point and three frame points, r along the platform's axes.
    parts.load_node = w.node(Q * large->point);
    platform_nodes.push_back(parts.load_node);
    parts.frame_radius = design.distal.radius;
    for (int k = 0; k < 3; ++k) {
      parts.frame_nodes.push_back(w.node(parts.frame_radius * Q.col(k)));
      platform_nodes.push_back(parts.frame_nodes.back());
    }
  }
  if (elastic || large) {
    tie_to_body(w, elastic ? "NHUB" : "NPLATFORMBODY", platform_nodes, platform);
  }
  std::vector<DeckMaterial> materials{
      {"EPROXIMAL", design.proximal.material.youngs_modulus,
       design.proximal.material.poisson_ratio},
      {"EDISTAL", design.distal.material.youngs_modulus, design.distal.material.poisson_ratio}};
  if (elastic) {
    materials.push_back({"EPLATFORM", design.platform.material.youngs_modulus,
                         design.platform.material.poisson_ratio});
  }
  const std::string title = "'" + design.name + "'";
  if (!large) {
    return assemble_deck(w, title, platform, materials, shape_wrench);
  }
  // The ties' stiffness: 1e5 times the stiffest link's E h (the stiffness scale of one of its
  // solid elements), so a tie stretches by 1e-5 of the link's own local deflection while the
  // system stays well conditioned.
  double scale = 0.0;
  for (const spm::LinkDesign* link : {&design.proximal, &design.distal}) {
    scale = std::max(scale, link->material.youngs_modulus * sides(link->section).first);
  }
  if (elastic) {
    scale = std::max(scale, design.platform.material.youngs_modulus * platform_radial);
  }
  write_point_ties(w, 1e5 * scale);
  std::vector<int> printed{parts.load_node, platform.ref};
  printed.insert(printed.end(), parts.frame_nodes.begin(), parts.frame_nodes.end());
  Deck deck = assemble_large_deflection_deck(w, title, platform, materials, parts.load_node,
                                             large->force, large->load_factors, printed);
  deck.point_nodes = printed;
  deck.load_point = Q * large->point;
  deck.frame_axes = Q;
  deck.frame_radius = parts.frame_radius;
  deck.load_factors = large->load_factors;
  return deck;
}

}  // namespace

Deck calculix_deck(const spm::Design& design, const Matrix3d& Q, const spm::WorkingMode& mode,
                   const MeshOptions& mesh, const std::optional<Vector6d>& shape_wrench) {
  return robot_deck(design, Q, mode, mesh, shape_wrench, nullptr);
}

Deck calculix_large_deflection_deck(const spm::Design& design, const Matrix3d& Q,
                                    const spm::WorkingMode& mode, const MeshOptions& mesh,
                                    const LargeDeflectionLoad& load) {
  if (!load.force.allFinite() || !load.point.allFinite()) {
    throw InvalidInput("wrench", "finite forces (N) and a finite point (m)", "non-finite ones");
  }
  // CalculiX prints times with 7 digits: factors from 1e-4 and 1e-4 apart stay distinct.
  bool valid = !load.load_factors.empty() && load.load_factors.front() >= 1e-4 &&
               load.load_factors.back() <= 1.0;
  for (std::size_t k = 1; valid && k < load.load_factors.size(); ++k) {
    valid = load.load_factors[k] >= load.load_factors[k - 1] + 1e-4;
  }
  if (!valid) {
    throw InvalidInput("load factors", "increasing fractions of the load in [1e-4, 1], 1e-4 apart",
                       std::to_string(load.load_factors.size()) + " values");
  }
  return robot_deck(design, Q, mode, mesh, std::nullopt, &load);
}

Matrix6d compliance_from_dat(const std::string& dat, int platform_node, int rotation_node) {
  Matrix6d C = Matrix6d::Constant(std::nan(""));
  std::istringstream in(dat);
  std::string line;
  int step = -1;
  while (std::getline(in, line)) {
    if (line.find("displacements") != std::string::npos) {
      ++step;
      continue;
    }
    std::istringstream fields(line);
    int node = 0;
    double a = 0, b = 0, c = 0;
    if (step >= 0 && step < 6 && (fields >> node >> a >> b >> c)) {
      const int row = node == platform_node ? 0 : (node == rotation_node ? 3 : -1);
      if (row >= 0) {
        C(row, step) = a;
        C(row + 1, step) = b;
        C(row + 2, step) = c;
      }
    }
  }
  if (!C.allFinite()) {
    throw std::runtime_error("the CalculiX results lack some platform displacements");
  }
  return C;
}

RunDirectory::RunDirectory(const std::filesystem::path& directory) : directory_(directory) {
  // The outermost missing ancestor: what a failed run removes again (when still empty).
  std::error_code ignored;
  for (std::filesystem::path missing = directory; !missing.empty();
       missing = missing.parent_path()) {
    if (std::filesystem::exists(std::filesystem::symlink_status(missing, ignored))) {
      break;
    }
    created_ = missing;
    if (missing == missing.parent_path()) {
      break;
    }
  }
  sys::create_output_directory(directory.string(), "--out");
  std::string name = (directory / ".msa-fea.tmp-XXXXXX").string();
  // mkdtemp: created exclusively (mode 0700), a name no other run has; registered before any
  // signal can come, so that an interrupted run leaves no staging directory behind.
  const sys::BlockedSignals blocked;
  if (::mkdtemp(name.data()) == nullptr) {
    const int error = errno;
    const std::string reason = std::strerror(error);
    remove_created();
    throw EnvironmentFailure("--out: cannot create a directory in " +
                             sys::quoted(directory.string()) + " (" + reason + ")");
  }
  staging_ = name;
  try {
    cleanup_slot_ = sys::register_temporary(staging_.string());
  } catch (...) {
    std::filesystem::remove(staging_, ignored);
    remove_created();
    throw;
  }
}

void RunDirectory::remove_created() const {
  if (created_.empty()) {
    return;
  }
  // Only the empty directories this run created, innermost first: another program may have
  // put a file there meanwhile.
  std::error_code ignored;
  for (std::filesystem::path d = directory_; !d.empty(); d = d.parent_path()) {
    if (!std::filesystem::remove(d, ignored) || d == created_ || d == d.parent_path()) {
      break;
    }
  }
}

RunDirectory::~RunDirectory() {
  if (committed_) {
    return;
  }
  std::error_code ignored;
  std::filesystem::remove_all(staging_, ignored);
  sys::unregister_temporary(cleanup_slot_);
  remove_created();
}

void RunDirectory::commit() {
  std::error_code error;
  std::vector<std::filesystem::path> staged;
  for (std::filesystem::directory_iterator entry(staging_, error), end; !error && entry != end;
       entry.increment(error)) {
    staged.push_back(entry->path());
  }
  if (error) {
    throw EnvironmentFailure("--out: cannot read the directory " + sys::quoted(staging_.string()) +
                             " (" + error.message() + ")");
  }
  // The deck last: a deck of this pose is in place only when its results are.
  std::stable_partition(staged.begin(), staged.end(),
                        [](const std::filesystem::path& p) { return p.extension() != ".inp"; });
  for (const std::filesystem::path& from : staged) {
    const std::filesystem::path to = directory_ / from.filename();
    if (::rename(from.c_str(), to.c_str()) != 0) {
      const int rename_error = errno;
      throw EnvironmentFailure("--out: cannot write " + sys::quoted(to.string()) + " (" +
                               std::strerror(rename_error) + ")");
    }
  }
  std::filesystem::remove(staging_, error);
  sys::unregister_temporary(cleanup_slot_);
  committed_ = true;
}

namespace {

struct CcxRun {
  std::filesystem::path inp;  // where the deck is once committed
  std::string dat;            // empty when ccx wrote none
  std::string log_path;       // in the staging directory
  bool succeeded = false;
  std::string how;  // how ccx ended when it did not succeed: "exit status 1"
  double seconds = 0.0;
};

// Writes the deck into the staging directory as `job`.inp and runs ccx there.
CcxRun run_ccx(const Deck& deck, const RunDirectory& directory, const std::string& job) {
  CcxRun run;
  run.inp = directory.directory() / (job + ".inp");
  {
    sys::OutputFiles outputs;
    outputs.open((directory.staging() / (job + ".inp")).string(), "--out") << deck.text;
    outputs.commit();
  }
  // ccx without a shell: an argument vector, the staging directory as its working directory, a
  // timeout, and killed with this process (sys::run_process). The staging directory is fresh,
  // so no stale result of an earlier run can be read as this run's.
  sys::ProcessRequest request;
  request.arguments = {"ccx", "-i", job};
  request.working_directory = directory.staging().string();
  request.log_path = (directory.staging() / (job + ".log")).string();
  request.environment = {{"OMP_NUM_THREADS", "2"}};
  request.timeout_seconds = 3600.0;
  const auto start = std::chrono::steady_clock::now();
  const sys::ProcessResult status = sys::run_process(request, "install Debian's calculix-ccx");
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ifstream dat_file(directory.staging() / (job + ".dat"));
  std::stringstream dat;
  dat << dat_file.rdbuf();
  run.dat = dat.str();
  run.log_path = request.log_path;
  run.succeeded = status.succeeded();
  run.how = status.signal_number != 0 ? "killed by signal " + std::to_string(status.signal_number)
                                      : "exit status " + std::to_string(status.exit_status);
  return run;
}

// The log is in the staging directory, removed with it: its last line is quoted instead.
[[noreturn]] void ccx_failed(const CcxRun& run) {
  const std::string last = sys::last_line_of(run.log_path);
  throw EnvironmentFailure("ccx failed (" + (run.succeeded ? std::string("no results") : run.how) +
                           ")" + (last.empty() ? std::string() : ": " + last));
}

}  // namespace

FeaResult run_calculix(const Deck& deck, RunDirectory& directory, const std::string& job) {
  const CcxRun run = run_ccx(deck, directory, job);
  if (!run.succeeded || run.dat.empty()) {
    ccx_failed(run);
  }
  FeaResult result;
  result.seconds = run.seconds;
  result.compliance = compliance_from_dat(run.dat, deck.platform_node, deck.platform_rotation_node);
  result.compliance = 0.5 * (result.compliance + result.compliance.transpose());
  result.K = result.compliance.inverse();
  result.deck = run.inp;
  result.nodes = deck.nodes;
  result.elements = deck.elements;
  return result;
}

FeaResult run_calculix(const Deck& deck, const std::filesystem::path& directory,
                       const std::string& job) {
  RunDirectory run(directory);
  FeaResult result = run_calculix(deck, run, job);
  run.commit();
  return result;
}

std::vector<FeaLoadLevel> large_deflection_from_dat(const std::string& dat, const Deck& deck) {
  // Blocks "displacements (vx,vy,vz) for set NPOINTS and time  t", then "node ux uy uz" lines.
  std::map<double, std::map<int, Vector3d>> blocks;
  std::istringstream in(dat);
  std::string line;
  std::map<int, Vector3d>* block = nullptr;
  while (std::getline(in, line)) {
    const std::size_t at = line.find("displacements");
    if (at != std::string::npos) {
      const std::size_t time = line.find("time");
      block = time == std::string::npos ? nullptr
                                        : &blocks[std::strtod(line.c_str() + time + 4, nullptr)];
      continue;
    }
    std::istringstream fields(line);
    int node = 0;
    Vector3d u;
    if (block != nullptr && (fields >> node >> u.x() >> u.y() >> u.z())) {
      (*block)[node] = u;
    }
  }
  std::vector<FeaLoadLevel> levels;
  for (const auto& block_at_time : blocks) {
    const double time = block_at_time.first;
    const std::map<int, Vector3d>& displacements = block_at_time.second;
    const auto factor = std::find_if(deck.load_factors.begin(), deck.load_factors.end(),
                                     [time](double f) { return std::abs(f - time) <= 1e-6; });
    if (factor == deck.load_factors.end()) {
      continue;  // not a printed load factor
    }
    std::vector<Vector3d> u;
    for (const int node : deck.point_nodes) {
      const auto found = displacements.find(node);
      if (found == displacements.end() || !found->second.allFinite()) {
        throw std::runtime_error(
            "the CalculiX results lack the platform's displacements at load "
            "factor " +
            std::to_string(time));
      }
      u.push_back(found->second);
    }
    // The platform's rotation: the frame points (r Q e_k from O) moved to r R Q e_k, so
    // R = B A^-1 with A, B the frame before and after (relative to the reference at O), made
    // exactly orthogonal (the printed digits) by the nearest rotation.
    Matrix3d B;
    for (int k = 0; k < 3; ++k) {
      B.col(k) = deck.frame_radius * deck.frame_axes.col(k) + u[2 + k] - u[1];
    }
    const Matrix3d A = deck.frame_radius * deck.frame_axes;
    const Eigen::JacobiSVD<Matrix3d> svd(B * A.inverse(),
                                         Eigen::ComputeFullU | Eigen::ComputeFullV);
    Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    FeaLoadLevel level;
    level.load_factor = *factor;
    level.deflection << u[0], rotation_vector(R);
    levels.push_back(level);
  }
  return levels;
}

FeaLargeDeflection run_calculix_large_deflection(const Deck& deck, RunDirectory& directory,
                                                 const std::string& job) {
  if (deck.point_nodes.empty()) {
    throw std::logic_error("run_calculix_large_deflection: not a large-deflection deck");
  }
  const CcxRun run = run_ccx(deck, directory, job);
  // ccx's own verdict: the last *ERROR line of its log (e.g. "too many cutbacks" when its
  // Newton iterations stall); none when it was killed or could not read the deck.
  std::string ccx_error;
  {
    std::ifstream log(run.log_path);
    std::string line;
    while (std::getline(log, line)) {
      const std::size_t at = line.find("*ERROR");
      if (at != std::string::npos) {
        ccx_error = line.substr(at);
      }
    }
  }
  if (!run.succeeded && ccx_error.empty()) {
    ccx_failed(run);  // killed, or no verdict: the environment (exit 4)
  }
  // A run that stopped may have left its last block half printed: only whole blocks are read.
  std::string dat = run.dat;
  if (!run.succeeded) {
    const std::size_t last = dat.rfind("displacements");
    dat = last == std::string::npos ? std::string() : dat.substr(0, last);
  }
  FeaLargeDeflection result;
  result.levels = large_deflection_from_dat(dat, deck);
  result.complete = run.succeeded && result.levels.size() == deck.load_factors.size();
  if (!result.complete) {
    result.message =
        "ccx stopped " +
        (result.levels.empty()
             ? std::string("before the first load factor")
             : "after load factor " + std::to_string(result.levels.back().load_factor)) +
        " (its Newton iterations): " +
        (ccx_error.empty() ? sys::last_line_of(run.log_path) : ccx_error);
  }
  result.seconds = run.seconds;
  result.deck = run.inp;
  result.nodes = deck.nodes;
  result.elements = deck.elements;
  return result;
}

FeaLargeDeflection run_calculix_large_deflection(const Deck& deck,
                                                 const std::filesystem::path& directory,
                                                 const std::string& job) {
  RunDirectory run(directory);
  FeaLargeDeflection result = run_calculix_large_deflection(deck, run, job);
  run.commit();
  return result;
}

}  // namespace msa::fea
