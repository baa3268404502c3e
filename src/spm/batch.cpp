#include "msa/spm/batch.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::spm {

namespace {

// The compliance at O of an arc clamped at its base-side end, in its tip frame: the tip is at
// R e2, so O - tip = (0, -R, 0) there (eq. M3 with d = -R e2).
Matrix6d compliance_at_centre(const CurvedBeam& beam) {
  return transport_compliance(curved_beam_tip_compliance(beam), Vector3d(0.0, -beam.radius, 0.0));
}

// Upper triangle of a symmetric 3x3: (00, 01, 02, 11, 12, 22).
using Symmetric3 = std::array<double, 6>;

// Adds the link's contribution to the reduced compliance (eq. M23): C_ff += R ff R^T,
// c_fm += R fm R^T m, c_mm += m^T R mm R^T m, with (e1, e2, e3) the columns of R and the link's
// 12 non-zero entries.
inline void add_link(const BatchPlan::LinkAtCentre& k, const Vector3d& e1, const Vector3d& e2,
                     const Vector3d& e3, const Vector3d& m, Symmetric3& C_ff, Vector3d& c_fm,
                     double& c_mm) {
  const double m1 = e1.dot(m), m2 = e2.dot(m), m3 = e3.dot(m);
  // a e1 e1^T + b (e1 e2^T + e2 e1^T) + c e2 e2^T + e e3 e3^T, entry by entry.
  const auto entry = [&](int i, int j) {
    return k.a * e1(i) * e1(j) + k.b * (e1(i) * e2(j) + e2(i) * e1(j)) + k.c * e2(i) * e2(j) +
           k.e * e3(i) * e3(j);
  };
  C_ff[0] += entry(0, 0);
  C_ff[1] += entry(0, 1);
  C_ff[2] += entry(0, 2);
  C_ff[3] += entry(1, 1);
  C_ff[4] += entry(1, 2);
  C_ff[5] += entry(2, 2);
  c_fm += (k.p * m3) * e1 + (k.q * m3) * e2 + (k.r * m1 + k.s * m2) * e3;
  c_mm += k.t * m1 * m1 + 2.0 * k.u * m1 * m2 + k.v * m2 * m2 + k.w * m3 * m3;
}

BatchPlan::LinkAtCentre link_at_centre(const CurvedBeam& beam) {
  const Matrix6d C = compliance_at_centre(beam);
  BatchPlan::LinkAtCentre k{C(0, 0), C(0, 1), C(1, 1), C(2, 2), C(0, 5), C(1, 5),
                            C(2, 3), C(2, 4), C(3, 3), C(3, 4), C(4, 4), C(5, 5)};
  // The decoupling is exact (products with exact zeros), so the rebuilt matrix must match.
  Matrix6d rebuilt = Matrix6d::Zero();
  rebuilt(0, 0) = k.a;
  rebuilt(0, 1) = rebuilt(1, 0) = k.b;
  rebuilt(1, 1) = k.c;
  rebuilt(2, 2) = k.e;
  rebuilt(0, 5) = rebuilt(5, 0) = k.p;
  rebuilt(1, 5) = rebuilt(5, 1) = k.q;
  rebuilt(2, 3) = rebuilt(3, 2) = k.r;
  rebuilt(2, 4) = rebuilt(4, 2) = k.s;
  rebuilt(3, 3) = k.t;
  rebuilt(3, 4) = rebuilt(4, 3) = k.u;
  rebuilt(4, 4) = k.v;
  rebuilt(5, 5) = k.w;
  if (!(rebuilt == C)) {
    throw std::logic_error("curved link compliance at O lost its in-plane/out-of-plane structure");
  }
  return k;
}

inline Matrix3d frame_from(const Vector3d& e2, const Vector3d& e3) {
  Matrix3d R;
  R.col(0) = e2.cross(e3);
  R.col(1) = e2;
  R.col(2) = e3;
  return R;
}

void fill_indices(const BatchRequest& request, PoseResult& result) {
  const Matrix6d& K = result.K;
  Eigen::LLT<Matrix6d> llt(K);
  if (llt.info() != Eigen::Success) {
    result.status = PoseStatus::singular;
    return;
  }
  if (request.indices) {
    // The iterative 3x3 solver, not computeDirect: the closed form loses up to 1e-8 relative on
    // blocks whose eigenvalues spread over decades.
    Eigen::SelfAdjointEigenSolver<Matrix3d> t(K.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    Eigen::SelfAdjointEigenSolver<Matrix3d> r(K.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
    result.translational_eigenvalues = t.eigenvalues();
    result.rotational_eigenvalues = r.eigenvalues();
    const Matrix6d C = llt.solve(Matrix6d::Identity());
    Eigen::SelfAdjointEigenSolver<Matrix3d> cf(C.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    Eigen::SelfAdjointEigenSolver<Matrix3d> cm(C.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
    result.worst_force_deflection = cf.eigenvalues()(2);
    result.worst_moment_deflection = cm.eigenvalues()(2);
  }
  if (request.deflection) {
    const Vector6d dt = llt.solve(request.wrench);
    result.deflection_magnitude = dt.head<3>().norm();
    result.rotation_magnitude = dt.tail<3>().norm();
  }
}

}  // namespace

std::string to_string(PoseStatus status) {
  switch (status) {
    case PoseStatus::ok:
      return "ok";
    case PoseStatus::unreachable:
      return "unreachable";
    case PoseStatus::singular:
      return "singular";
  }
  return "unknown";
}

BatchPlan make_batch_plan(const Design& design) {
  validate_design(design);
  if (design.legs > kMaxBatchLegs) {
    throw InvalidInput("legs", "at most " + std::to_string(kMaxBatchLegs) + " for batch evaluation",
                       std::to_string(design.legs));
  }
  BatchPlan plan;
  plan.design = design;
  plan.legs = design.legs;
  plan.cos_alpha1 = std::cos(design.alpha1);
  plan.sin_alpha1 = std::sin(design.alpha1);
  plan.cos_alpha2 = std::cos(design.alpha2);
  plan.sin_alpha2 = std::sin(design.alpha2);
  plan.inverse_sin_alpha1 = 1.0 / plan.sin_alpha1;
  plan.inverse_sin_alpha2 = 1.0 / plan.sin_alpha2;
  for (int i = 0; i < design.legs; ++i) {
    plan.axes[i] = leg_axes(design, i);
    plan.base_actuated[i] = design.actuation[i] == Actuation::base;
  }
  plan.actuator_compliance = 1.0 / design.actuator_stiffness;
  plan.proximal = link_at_centre(proximal_beam(design));
  plan.distal = link_at_centre(distal_beam(design));
  return plan;
}

void evaluate_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                   const BatchRequest& request, PoseResult& result) {
  result = PoseResult{};
  Matrix3d normals;  // rows w_i x v_i normalised, for the parallel measure (3 legs)
  result.singularity.serial = 1.0;
  std::array<Vector3d, kMaxBatchLegs> w_axis, v_axis;
  for (int i = 0; i < plan.legs; ++i) {
    const LegAxes& axes = plan.axes[i];
    const Vector3d v = Q * axes.v_platform;
    // Inverse kinematics without trigonometric calls (M18): theta = phi -+ gamma from the
    // cosines and sines of phi = atan2(B, A) and gamma = acos(C / rho).
    const double A = plan.sin_alpha1 * axes.a.dot(v);
    const double B = plan.sin_alpha1 * axes.b.dot(v);
    const double C = plan.cos_alpha2 - plan.cos_alpha1 * axes.u.dot(v);
    const double rho2 = A * A + B * B;
    if (!(C * C <= rho2 * (1.0 + 2e-12)) || rho2 == 0.0) {
      result.status = PoseStatus::unreachable;
      return;
    }
    const double inverse_rho = 1.0 / std::sqrt(rho2);
    const double cos_phi = A * inverse_rho, sin_phi = B * inverse_rho;
    const double cos_gamma = std::min(1.0, std::max(-1.0, C * inverse_rho));
    const double sin_gamma = std::sqrt(std::max(0.0, 1.0 - cos_gamma * cos_gamma));
    const double sign = mode[i] > 0 ? 1.0 : -1.0;  // theta = phi - sign * gamma
    const double cos_theta = cos_phi * cos_gamma + sign * sin_phi * sin_gamma;
    const double sin_theta = sin_phi * cos_gamma - sign * cos_phi * sin_gamma;
    if (request.theta) {
      const double theta = std::atan2(sin_theta, cos_theta);
      result.theta[i] = theta == -3.14159265358979323846 ? -theta : theta;
    }
    const Vector3d w =
        plan.cos_alpha1 * axes.u + plan.sin_alpha1 * (cos_theta * axes.a + sin_theta * axes.b);
    w_axis[i] = w;
    v_axis[i] = v;
    result.singularity.serial =
        std::min(result.singularity.serial, std::abs(axes.u.cross(w).dot(v)));
    if (i < 3) {
      normals.row(i) = w.cross(v).normalized().transpose();
    }
  }
  result.singularity.parallel = plan.legs == 3 ? std::abs(normals.determinant()) : 1.0;
  if (plan.legs != 3) {
    result.singularity.parallel =
        singularity_measures(
            plan.design, Q,
            std::vector<double>(result.theta.begin(), result.theta.begin() + plan.legs))
            .parallel;
  }
  const double threshold = request.singularity_threshold;
  if (!(result.singularity.serial >= threshold) || result.singularity.serial == 0.0 ||
      !(result.singularity.parallel >= threshold) || result.singularity.parallel == 0.0) {
    result.status = PoseStatus::singular;
    return;
  }

  if (request.solver != engine::Solver::fast) {
    if (!request.theta) {
      for (int i = 0; i < plan.legs; ++i) {
        result.theta[i] = leg_inverse_kinematics(plan.design, i, Q, mode[i]).value_or(0.0);
      }
    }
    // The paper's method per leg, through the engine (the reference; allocates).
    for (int i = 0; i < plan.legs; ++i) {
      const engine::Model model = leg_model(plan.design, i, Q, result.theta[i]);
      engine::Data data(model);
      try {
        result.K += engine::cartesian_stiffness(model, data, request.solver);
      } catch (const SingularConfiguration&) {
        result.status = PoseStatus::singular;
        return;
      }
    }
  } else {
    for (int i = 0; i < plan.legs; ++i) {
      const LegAxes& axes = plan.axes[i];
      const Vector3d& w = w_axis[i];
      const Vector3d& v = v_axis[i];
      // Tip frames (e1, e2, e3): proximal e2 = w, e3 = u x w / sin alpha1; distal e2 = v,
      // e3 = w x v / sin alpha2; e1 = e2 x e3 (M21).
      const Vector3d proximal_e3 = axes.u.cross(w) * plan.inverse_sin_alpha1;
      const Vector3d distal_e3 = w.cross(v) * plan.inverse_sin_alpha2;
      // m spans the moments the two passive joints let through: their axes' cross product.
      Vector3d m = plan.base_actuated[i] ? distal_e3 : Vector3d(axes.u.cross(v));
      const double m_norm2 = m.squaredNorm();
      if (!(m_norm2 > 1e-24)) {
        result.status = PoseStatus::singular;
        return;
      }
      m *= 1.0 / std::sqrt(m_norm2);
      Symmetric3 C_ff{};
      Vector3d c_fm = Vector3d::Zero();
      double c_mm = 0.0;
      add_link(plan.proximal, w.cross(proximal_e3), w, proximal_e3, m, C_ff, c_fm, c_mm);
      add_link(plan.distal, v.cross(distal_e3), v, distal_e3, m, C_ff, c_fm, c_mm);
      // The actuated joint: a pure rotation about its axis through O, compliance 1/K_act.
      const double m_dot_axis = m.dot(plan.base_actuated[i] ? axes.u : w);
      c_mm += m_dot_axis * m_dot_axis * plan.actuator_compliance;
      // (P C0 P^T)^-1 by blocks: G_ff = C_ff^-1 + g g^T / s, G_fm = -g / s, G_mm = 1 / s,
      // g = C_ff^-1 c_fm, s = c_mm - c_fm . g; C_ff^-1 by cofactors (symmetric 3x3).
      const double i00 = C_ff[3] * C_ff[5] - C_ff[4] * C_ff[4];
      const double i01 = C_ff[2] * C_ff[4] - C_ff[1] * C_ff[5];
      const double i02 = C_ff[1] * C_ff[4] - C_ff[2] * C_ff[3];
      const double det = C_ff[0] * i00 + C_ff[1] * i01 + C_ff[2] * i02;
      if (!(det > 0.0) || !(C_ff[0] > 0.0)) {
        result.status = PoseStatus::singular;
        return;
      }
      const double inverse_det = 1.0 / det;
      Matrix3d C_ff_inverse;
      C_ff_inverse << i00, i01, i02,                                                          //
          i01, C_ff[0] * C_ff[5] - C_ff[2] * C_ff[2], C_ff[1] * C_ff[2] - C_ff[0] * C_ff[4],  //
          i02, C_ff[1] * C_ff[2] - C_ff[0] * C_ff[4], C_ff[0] * C_ff[3] - C_ff[1] * C_ff[1];
      C_ff_inverse *= inverse_det;
      const Vector3d g = C_ff_inverse * c_fm;
      const double s = c_mm - c_fm.dot(g);
      if (!(s > 0.0)) {
        result.status = PoseStatus::singular;
        return;
      }
      const double inverse_s = 1.0 / s;
      result.K.topLeftCorner<3, 3>().noalias() += C_ff_inverse + inverse_s * g * g.transpose();
      const Matrix3d K_tr = -inverse_s * g * m.transpose();
      result.K.topRightCorner<3, 3>() += K_tr;
      result.K.bottomLeftCorner<3, 3>() += K_tr.transpose();
      result.K.bottomRightCorner<3, 3>().noalias() += inverse_s * m * m.transpose();
    }
  }
  if (request.indices || request.deflection) {
    fill_indices(request, result);
  }
}

void evaluate_batch(const BatchPlan& plan, const std::vector<Vector3d>& zyx,
                    const WorkingMode& mode, const BatchRequest& request, int threads,
                    std::vector<PoseResult>& results,
                    const std::function<void(std::size_t)>& progress) {
  if (static_cast<int>(mode.size()) != plan.legs) {
    throw InvalidInput("mode", "one sign per leg (" + std::to_string(plan.legs) + ")",
                       std::to_string(mode.size()) + " signs");
  }
  results.resize(zyx.size());
  const std::size_t count = zyx.size();
  int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::max(1, std::min<int>(workers, static_cast<int>(std::max<std::size_t>(count, 1))));
  std::atomic<std::size_t> done{0};
  const auto work = [&](std::size_t begin, std::size_t end) {
    constexpr std::size_t kReport = 4096;
    for (std::size_t k = begin; k < end; ++k) {
      evaluate_pose(plan, orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2)), mode, request,
                    results[k]);
      if ((k - begin + 1) % kReport == 0) {
        done += kReport;
      }
    }
    done += (end - begin) % kReport;
  };
  // Contiguous blocks: each pose is computed by the same code whatever the split, so the results
  // are identical for any thread count.
  std::vector<std::thread> pool;
  const std::size_t block = (count + workers - 1) / workers;
  for (int t = 1; t < workers; ++t) {
    const std::size_t begin = std::min(count, t * block);
    const std::size_t end = std::min(count, begin + block);
    pool.emplace_back(work, begin, end);
  }
  std::thread first(work, 0, std::min(count, block));
  if (progress) {
    while (done.load() < count) {
      progress(done.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  first.join();
  for (std::thread& thread : pool) {
    thread.join();
  }
  if (progress) {
    progress(count);
  }
}

}  // namespace msa::spm
