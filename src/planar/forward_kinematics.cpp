// Forward kinematics of the planar 3-RRR (docs/planar-3rrr.md, section 3): the three legs as
// distance constraints |P + R(phi) c_i - G_i| = L_i, eliminated to one trigonometric polynomial
// in phi whose real roots are found by a scan with bisection, then polished and verified on the
// original equations.
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/planar/kinematics.hpp"

namespace msa::planar {

namespace {
constexpr int kScanSteps = 4096;

using Vector2d = Eigen::Vector2d;
using Matrix2d = Eigen::Matrix2d;

Matrix2d rotation(double phi) {
  Matrix2d R;
  R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return R;
}

// The problem in dimensionless form (lengths divided by `scale`), so that every tolerance below is
// relative.
struct Constraints {
  std::array<Vector2d, kLegs> c;  // platform points, platform frame
  std::array<Vector2d, kLegs> G;  // fixed centres, base frame
  std::array<double, kLegs> L;    // distances
  double scale = 1.0;             // m
};

// For fixed phi, with e_i = R c_i - G_i, the equations |P + e_i|^2 = L_i^2 minus the first are
// linear in P: 2 (e_i - e_1) . P = L_i^2 - L_1^2 - |e_i|^2 + |e_1|^2, i = 2, 3.
struct LinearPart {
  Matrix2d M;
  Vector2d rhs;
  std::array<Vector2d, kLegs> e;
};

LinearPart linear_part(const Constraints& k, double phi) {
  LinearPart part;
  const Matrix2d R = rotation(phi);
  for (int i = 0; i < kLegs; ++i) {
    part.e[i] = R * k.c[i] - k.G[i];
  }
  for (int r = 0; r < 2; ++r) {
    const int i = r + 1;
    part.M.row(r) = 2.0 * (part.e[i] - part.e[0]).transpose();
    part.rhs(r) =
        k.L[i] * k.L[i] - k.L[0] * k.L[0] - part.e[i].squaredNorm() + part.e[0].squaredNorm();
  }
  return part;
}

// The eliminant F(phi) = |adj(M) rhs + det(M) e_1|^2 - det(M)^2 L_1^2: the first equation times
// det(M)^2 with P = adj(M) rhs / det(M) substituted. A trigonometric polynomial, without poles.
double eliminant(const Constraints& k, double phi) {
  const LinearPart p = linear_part(k, phi);
  const double det = p.M.determinant();
  const Vector2d adj_rhs(p.M(1, 1) * p.rhs(0) - p.M(0, 1) * p.rhs(1),
                         -p.M(1, 0) * p.rhs(0) + p.M(0, 0) * p.rhs(1));
  return (adj_rhs + det * p.e[0]).squaredNorm() - det * det * k.L[0] * k.L[0];
}

// The residuals |C_i - G_i|^2 - L_i^2 at (x, y, phi) and their Jacobian.
Eigen::Vector3d residuals(const Constraints& k, const Eigen::Vector3d& q, Eigen::Matrix3d* J) {
  Eigen::Vector3d r;
  const Matrix2d R = rotation(q(2));
  for (int i = 0; i < kLegs; ++i) {
    const Vector2d Rc = R * k.c[i];
    const Vector2d d = q.head<2>() + Rc - k.G[i];
    r(i) = d.squaredNorm() - k.L[i] * k.L[i];
    if (J != nullptr) {
      J->row(i) << 2.0 * d.x(), 2.0 * d.y(), 2.0 * (d.x() * -Rc.y() + d.y() * Rc.x());
    }
  }
  return r;
}

// The largest loop-closure error | |C_i - G_i| - L_i |, dimensionless.
double closure_error(const Constraints& k, const Eigen::Vector3d& q) {
  double error = 0.0;
  const Matrix2d R = rotation(q(2));
  for (int i = 0; i < kLegs; ++i) {
    error = std::max(error, std::abs((q.head<2>() + R * k.c[i] - k.G[i]).norm() - k.L[i]));
  }
  return error;
}

// Newton's method on the three closures from a candidate; stops when a step no longer reduces the
// residual (at a double root the Jacobian is singular: the least-squares step still converges).
Eigen::Vector3d polish(const Constraints& k, Eigen::Vector3d q) {
  Eigen::Matrix3d J;
  double best = residuals(k, q, &J).norm();
  for (int iteration = 0; iteration < 50 && best > 0.0; ++iteration) {
    const Eigen::Vector3d r = residuals(k, q, &J);
    const Eigen::Vector3d step = J.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(-r);
    const Eigen::Vector3d next = q + step;
    const double norm = residuals(k, next, nullptr).norm();
    if (!(norm < best)) {
      break;
    }
    best = norm;
    q = next;
  }
  return q;
}

// The platform positions P for a root phi of F: one when M is invertible, else the line of
// solutions of the two linear equations intersected with the first circle.
std::vector<Vector2d> positions_at(const Constraints& k, double phi) {
  const LinearPart p = linear_part(k, phi);
  const Eigen::JacobiSVD<Matrix2d> svd(p.M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector2d s = svd.singularValues();
  if (s(1) > 1e-8 * s(0)) {
    return {p.M.partialPivLu().solve(p.rhs)};
  }
  if (!(s(0) > 0.0)) {
    return {};
  }
  // P = P0 + t n with P0 the least-squares solution and n the null direction of M.
  const Vector2d P0 = svd.matrixV().col(0) * (svd.matrixU().col(0).dot(p.rhs) / s(0));
  const Vector2d n = svd.matrixV().col(1);
  const Vector2d a = P0 + p.e[0];
  const double half_b = a.dot(n);
  const double discriminant = half_b * half_b - (a.squaredNorm() - k.L[0] * k.L[0]);
  if (discriminant < -1e-12) {
    return {};
  }
  const double root = std::sqrt(std::max(discriminant, 0.0));
  return {P0 + (-half_b + root) * n, P0 + (-half_b - root) * n};
}

}  // namespace

std::vector<AssemblyMode> forward_kinematics(const Design& design, const Vector3d& actuated) {
  Constraints k;
  const double l1 = design.proximal.length;
  const double l2 = design.distal.length;
  k.scale = l1 + l2 + design.base_radius + design.platform_radius;
  for (int i = 0; i < kLegs; ++i) {
    const Vector3d A = base_point(design, i);
    const Vector3d c = platform_point_local(design, i);
    k.c[i] = c.head<2>() / k.scale;
    if (design.actuation[i] == Actuation::base) {
      k.G[i] = (A + l1 * planar_direction(actuated(i))).head<2>() / k.scale;
      k.L[i] = l2 / k.scale;
    } else {
      k.G[i] = A.head<2>() / k.scale;
      k.L[i] = std::sqrt(std::max(0.0, l1 * l1 + l2 * l2 + 2.0 * l1 * l2 * std::cos(actuated(i)))) /
               k.scale;
    }
  }

  // Scan F over one period; keep every sign change (bisected) and every local minimum of |F|
  // (a double root touches zero without changing sign).
  std::array<double, kScanSteps + 2> values{};
  const double step = 2.0 * kPi / kScanSteps;
  const auto angle = [&](int index) { return -kPi + step * index; };
  double largest = 0.0;
  for (int j = 0; j <= kScanSteps + 1; ++j) {
    values[j] = eliminant(k, angle(j));
    largest = std::max(largest, std::abs(values[j]));
  }
  if (!(largest > 1e-24)) {
    throw SingularConfiguration(
        "the platform has a continuum of poses for these actuated angles (a self-motion)");
  }
  std::vector<double> candidates;
  for (int j = 0; j < kScanSteps; ++j) {
    if ((values[j] < 0.0) != (values[j + 1] < 0.0) || values[j] == 0.0) {
      double low = angle(j);
      double high = angle(j + 1);
      double f_low = values[j];
      for (int iteration = 0; iteration < 60 && high - low > 1e-16; ++iteration) {
        const double middle = 0.5 * (low + high);
        const double f_middle = eliminant(k, middle);
        if ((f_middle < 0.0) == (f_low < 0.0) && f_middle != 0.0) {
          low = middle;
          f_low = f_middle;
        } else {
          high = middle;
        }
      }
      candidates.push_back(0.5 * (low + high));
    }
    const int m = j + 1;  // interior sample, neighbours m - 1 and m + 1
    if (std::abs(values[m]) <= std::abs(values[m - 1]) &&
        std::abs(values[m]) <= std::abs(values[m + 1])) {
      // Golden-section search of the minimum of |F| on [angle(m - 1), angle(m + 1)].
      const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
      double a = angle(m - 1);
      double b = angle(m + 1);
      for (int iteration = 0; iteration < 80 && b - a > 1e-15; ++iteration) {
        const double x1 = b - ratio * (b - a);
        const double x2 = a + ratio * (b - a);
        if (std::abs(eliminant(k, x1)) < std::abs(eliminant(k, x2))) {
          b = x2;
        } else {
          a = x1;
        }
      }
      const double phi = 0.5 * (a + b);
      // Only near-zero minima can be roots; the verification below is the final judge.
      if (std::abs(eliminant(k, phi)) <= 1e-6 * largest) {
        candidates.push_back(phi);
      }
    }
  }

  std::vector<Eigen::Vector3d> solutions;
  const double tolerance = kLoopClosureTolerance;
  for (const double phi : candidates) {
    for (const Vector2d& P : positions_at(k, phi)) {
      Eigen::Vector3d q(P.x(), P.y(), phi);
      q = polish(k, q);
      q(2) = wrap_angle(q(2));
      if (!(closure_error(k, q) <= tolerance)) {
        continue;
      }
      const bool known = std::any_of(solutions.begin(), solutions.end(), [&](const auto& s) {
        return std::abs(s(0) - q(0)) + std::abs(s(1) - q(1)) + std::abs(wrap_angle(s(2) - q(2))) <
               1e-7;
      });
      if (!known) {
        solutions.push_back(q);
      }
    }
  }
  std::sort(solutions.begin(), solutions.end(),
            [](const auto& a, const auto& b) { return a(2) < b(2); });

  std::vector<AssemblyMode> modes;
  for (const Eigen::Vector3d& q : solutions) {
    AssemblyMode mode;
    mode.pose = Pose(q(0) * k.scale, q(1) * k.scale, q(2));
    // The working mode each leg is in: from the known elbow B_i (base actuation) or from the sign
    // of the elbow angle q_i (middle actuation), +1 when 0.
    for (int i = 0; i < kLegs; ++i) {
      if (design.actuation[i] == Actuation::base) {
        LegConfiguration leg;
        leg.A = base_point(design, i);
        leg.B = leg.A + l1 * planar_direction(actuated(i));
        leg.C = platform_point(design, i, mode.pose);
        mode.mode[i] = elbow_sign(leg);
      } else {
        mode.mode[i] = std::sin(actuated(i)) < 0.0 ? -1 : 1;
      }
    }
    mode.ik = inverse_kinematics(design, mode.pose, mode.mode);
    if (!mode.ik.all_reachable()) {
      continue;  // cannot happen for a verified solution, except by rounding at a reach limit
    }
    const JacobianMatrices m = jacobian_matrices(design, mode.pose, mode.ik);
    for (int i = 0; i < kLegs; ++i) {
      mode.platform_signs[i] = m.A(i, 2) < 0.0 ? -1 : 1;
    }
    mode.parallel_sign = m.A.determinant() < 0.0 ? -1 : 1;
    modes.push_back(mode);
  }
  return modes;
}

}  // namespace msa::planar
