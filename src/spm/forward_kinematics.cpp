// Forward kinematics of the 3-RRR spherical manipulator (docs/model.md, M20).
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::spm {

namespace {
// v on the cone of half-angle alpha2 about w: v = cos a2 w + sin a2 (cos psi p + sin psi q).
struct Cone {
  Vector3d w, p, q;
};

Cone cone_about(const Vector3d& w) {
  const Vector3d helper = std::abs(w.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d p = w.cross(helper).normalized();
  return Cone{w, p, w.cross(p)};
}

struct Geometry {
  double ca, sa;         // cos, sin alpha2
  Cone cone[3];          // about w_1, w_2, w_3
  double c12, c13, c23;  // platform angles v_i^P . v_j^P
};

Vector3d on_cone(const Geometry& g, int leg, double c, double s) {
  const Cone& k = g.cone[leg];
  return g.ca * k.w + g.sa * (c * k.p + s * k.q);
}

// For v_1 given: v_1 . v_j = c_1j reads A cos psi_j + B sin psi_j = C.
struct Linear {
  double A, B, C;
};
Linear constraint_from_v1(const Geometry& g, const Vector3d& v1, int j, double c1j) {
  const Cone& k = g.cone[j];
  return Linear{g.sa * v1.dot(k.p), g.sa * v1.dot(k.q), c1j - g.ca * v1.dot(k.w)};
}

// rho^2 (cos psi, sin psi) = (A C - e B s, B C + e A s), s = sqrt(rho^2 - C^2): as (x0 + x1 s).
struct Half {
  double x0, x1, y0, y1, rho2, sigma;
};
Half half_angle_form(const Linear& l) {
  return Half{
      l.A * l.C, -l.B, l.B * l.C, l.A, l.A * l.A + l.B * l.B, l.A * l.A + l.B * l.B - l.C * l.C};
}

// G = rho2^2 rho3^2 (v2 . v3 - c23) with s2, s3 formal: G = P + Q s2 + R s3 + S s2 s3.
double g_value(const Geometry& g, const Half& h2, const Half& h3, double s2, double s3) {
  const double X2 = h2.x0 + h2.x1 * s2, Y2 = h2.y0 + h2.y1 * s2;
  const double X3 = h3.x0 + h3.x1 * s3, Y3 = h3.y0 + h3.y1 * s3;
  const Cone& k2 = g.cone[1];
  const Cone& k3 = g.cone[2];
  return (g.ca * g.ca * k2.w.dot(k3.w) - g.c23) * h2.rho2 * h3.rho2 +
         g.ca * g.sa * h2.rho2 * (X3 * k2.w.dot(k3.p) + Y3 * k2.w.dot(k3.q)) +
         g.ca * g.sa * h3.rho2 * (X2 * k2.p.dot(k3.w) + Y2 * k2.q.dot(k3.w)) +
         g.sa * g.sa *
             (X2 * X3 * k2.p.dot(k3.p) + X2 * Y3 * k2.p.dot(k3.q) + Y2 * X3 * k2.q.dot(k3.p) +
              Y2 * Y3 * k2.q.dot(k3.q));
}

// The eliminant: the product of G over the four sign choices of (s2, s3).
double eliminant(const Geometry& g, double psi) {
  const Vector3d v1 = on_cone(g, 0, std::cos(psi), std::sin(psi));
  const Half h2 = half_angle_form(constraint_from_v1(g, v1, 1, g.c12));
  const Half h3 = half_angle_form(constraint_from_v1(g, v1, 2, g.c13));
  const double P = g_value(g, h2, h3, 0, 0);
  const double Q = g_value(g, h2, h3, 1, 0) - P;
  const double R = g_value(g, h2, h3, 0, 1) - P;
  const double S = g_value(g, h2, h3, 1, 1) - P - Q - R;
  const double first = P * P + S * S * h2.sigma * h3.sigma - Q * Q * h2.sigma - R * R * h3.sigma;
  const double cross = Q * R - P * S;
  return first * first - 4.0 * cross * cross * h2.sigma * h3.sigma;
}

// The last loop closure on one branch: v_2 . v_3 - c_23 with v_2, v_3 from the sign choices
// (e2, e3); empty where a branch does not exist (sigma < 0: v_1 too far from a cone).
std::optional<double> branch_residual(const Geometry& g, double psi, double e2, double e3) {
  const Vector3d v1 = on_cone(g, 0, std::cos(psi), std::sin(psi));
  const Half h2 = half_angle_form(constraint_from_v1(g, v1, 1, g.c12));
  const Half h3 = half_angle_form(constraint_from_v1(g, v1, 2, g.c13));
  if (!(h2.rho2 > 0.0 && h3.rho2 > 0.0 && h2.sigma >= 0.0 && h3.sigma >= 0.0)) {
    return std::nullopt;
  }
  const double s2 = e2 * std::sqrt(h2.sigma);
  const double s3 = e3 * std::sqrt(h3.sigma);
  const Vector3d v2 = on_cone(g, 1, (h2.x0 + h2.x1 * s2) / h2.rho2, (h2.y0 + h2.y1 * s2) / h2.rho2);
  const Vector3d v3 = on_cone(g, 2, (h3.x0 + h3.x1 * s3) / h3.rho2, (h3.y0 + h3.y1 * s3) / h3.rho2);
  return v2.dot(v3) - g.c23;
}

// Candidates from a scan of the four branches: sign changes refined by bisection, and local
// minima of |residual| (double roots, where the sign does not change).
void scan_branches(const Geometry& g, std::vector<double>& candidates) {
  constexpr int kSteps = 2048;
  const double step = 2.0 * kPi / kSteps;
  for (double e2 : {-1.0, 1.0}) {
    for (double e3 : {-1.0, 1.0}) {
      std::vector<std::optional<double>> r(kSteps + 2);
      for (int k = 0; k < kSteps + 2; ++k) {
        r[k] = branch_residual(g, k * step, e2, e3);
      }
      for (int k = 0; k + 1 < kSteps + 2; ++k) {
        if (!r[k] || !r[k + 1]) {
          continue;
        }
        if ((*r[k] <= 0.0) != (*r[k + 1] <= 0.0)) {
          double low = k * step, high = (k + 1) * step;
          const bool low_negative = *r[k] <= 0.0;
          for (int iteration = 0; iteration < 60; ++iteration) {
            const double middle = 0.5 * (low + high);
            const std::optional<double> value = branch_residual(g, middle, e2, e3);
            if (!value) {
              break;
            }
            ((*value <= 0.0) == low_negative ? low : high) = middle;
          }
          candidates.push_back(0.5 * (low + high));
        } else if (k > 0 && r[k - 1] && std::abs(*r[k]) <= std::abs(*r[k - 1]) &&
                   std::abs(*r[k]) <= std::abs(*r[k + 1]) && std::abs(*r[k]) < 1e-2) {
          candidates.push_back(k * step);
        }
      }
    }
  }
}

Matrix3d procrustes(const Matrix3d& target, const Matrix3d& source) {
  // argmin over rotations of |Q source - target|: Q = U diag(1, 1, det) V^T of target source^T.
  Eigen::JacobiSVD<Matrix3d> svd(target * source.transpose(),
                                 Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3d D = Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

}  // namespace

WorkingMode working_mode(const Design& design, const Matrix3d& Q,
                         const std::vector<double>& theta) {
  WorkingMode mode;
  for (int i = 0; i < design.legs; ++i) {
    const LegAxes axes = leg_axes(design, i);
    const Vector3d w = intermediate_axis(design, i, theta[i]);
    mode.push_back(axes.u.cross(w).dot(Q * axes.v_platform) < 0.0 ? -1 : +1);
  }
  return mode;
}

std::vector<AssemblyMode> forward_kinematics(const Design& design,
                                             const std::vector<double>& theta) {
  if (design.legs != 3) {
    throw InvalidInput("legs", "3 for forward kinematics", std::to_string(design.legs));
  }
  if (theta.size() != 3) {
    throw InvalidInput("theta", "3 actuated angles", std::to_string(theta.size()));
  }
  Geometry g;
  g.ca = std::cos(design.alpha2);
  g.sa = std::sin(design.alpha2);
  Vector3d vP[3];
  for (int i = 0; i < 3; ++i) {
    g.cone[i] = cone_about(intermediate_axis(design, i, theta[i]));
    vP[i] = leg_axes(design, i).v_platform;
  }
  g.c12 = vP[0].dot(vP[1]);
  g.c13 = vP[0].dot(vP[2]);
  g.c23 = vP[1].dot(vP[2]);

  // Fourier coefficients of the degree-16 trigonometric polynomial from 64 exact samples.
  constexpr int kSamples = 64;
  constexpr int kPolynomialDegree = 16;
  std::vector<double> samples(kSamples);
  for (int n = 0; n < kSamples; ++n) {
    samples[n] = eliminant(g, 2.0 * kPi * n / kSamples);
  }
  using Complex = std::complex<double>;
  std::vector<Complex> c(2 * kPolynomialDegree + 1);  // c[k + 16] multiplies z^k, z = exp(i psi)
  double largest = 0.0;
  for (int k = -kPolynomialDegree; k <= kPolynomialDegree; ++k) {
    Complex sum = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      sum += samples[n] * std::polar(1.0, -2.0 * kPi * k * n / kSamples);
    }
    c[k + kPolynomialDegree] = sum / double(kSamples);
    largest = std::max(largest, std::abs(c[k + kPolynomialDegree]));
  }
  std::vector<double> candidates;
  if (largest > 0.0) {
    // z^16 f = sum c_k z^(k+16); drop leading coefficients that vanish (a lower degree).
    int top = 2 * kPolynomialDegree;
    while (top > 0 && std::abs(c[top]) < 1e-13 * largest) {
      --top;
    }
    int bottom = 0;
    while (bottom < top && std::abs(c[bottom]) < 1e-13 * largest) {
      ++bottom;  // roots at z = 0 are not on the unit circle
    }
    const int degree = top - bottom;
    if (degree > 0) {
      Eigen::MatrixXcd companion = Eigen::MatrixXcd::Zero(degree, degree);
      for (int r = 1; r < degree; ++r) {
        companion(r, r - 1) = 1.0;
      }
      for (int r = 0; r < degree; ++r) {
        companion(r, degree - 1) = -c[bottom + r] / c[top];
      }
      Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eigen(companion, false);
      for (int r = 0; r < degree; ++r) {
        const Complex z = eigen.eigenvalues()(r);
        // Roots of a real-angle solution lie on |z| = 1, computed to rounding when simple. The
        // eliminant's roots can be multiple: for alpha2 = 90 deg and orthogonal platform axes
        // (the Agile Eye) P = Q = R = 0 and f = S^4 sigma2^2 sigma3^2, so each solution is a 4-fold
        // root scattered by up to ~0.1; the branch scan below covers that case. Every candidate
        // is checked and polished on the original equations, a spurious one rejected there.
        if (std::abs(std::abs(z) - 1.0) < 1e-3) {
          candidates.push_back(std::arg(z));
        }
      }
    }
  }

  scan_branches(g, candidates);

  std::vector<AssemblyMode> solutions;
  const Matrix3d source = (Matrix3d() << vP[0], vP[1], vP[2]).finished();
  for (double psi : candidates) {
    const Vector3d v1 = on_cone(g, 0, std::cos(psi), std::sin(psi));
    const Half h2 = half_angle_form(constraint_from_v1(g, v1, 1, g.c12));
    const Half h3 = half_angle_form(constraint_from_v1(g, v1, 2, g.c13));
    if (h2.rho2 <= 0.0 || h3.rho2 <= 0.0) {
      continue;
    }
    const double s2 = std::sqrt(std::max(h2.sigma, 0.0));
    const double s3 = std::sqrt(std::max(h3.sigma, 0.0));
    for (double e2 : {-1.0, 1.0}) {
      for (double e3 : {-1.0, 1.0}) {
        const Vector3d v2 =
            on_cone(g, 1, (h2.x0 + h2.x1 * e2 * s2) / h2.rho2, (h2.y0 + h2.y1 * e2 * s2) / h2.rho2);
        const Vector3d v3 =
            on_cone(g, 2, (h3.x0 + h3.x1 * e3 * s3) / h3.rho2, (h3.y0 + h3.y1 * e3 * s3) / h3.rho2);
        Matrix3d Q = procrustes((Matrix3d() << v1, v2, v3).finished(), source);
        // Newton on the loop closures w_i . (Q v_i^P) = cos alpha2, Q <- exp([delta]x) Q, until
        // the residual stops falling (quadratic convergence: a few steps from a good candidate).
        double previous = std::numeric_limits<double>::infinity();
        for (int iteration = 0; iteration < 30; ++iteration) {
          Vector3d residual;
          Matrix3d jacobian;
          for (int i = 0; i < 3; ++i) {
            const Vector3d v = Q * vP[i];
            residual(i) = g.cone[i].w.dot(v) - g.ca;
            jacobian.row(i) = v.cross(g.cone[i].w).transpose();
          }
          const double size = residual.cwiseAbs().maxCoeff();
          if (!(size < previous) || size == 0.0) {
            break;
          }
          previous = size;
          const Eigen::FullPivLU<Matrix3d> lu(jacobian);
          if (!lu.isInvertible()) {
            break;
          }
          const Vector3d delta = -lu.solve(residual);
          if (delta.norm() > 0.0) {
            Q = rotation_about(delta, delta.norm()) * Q;
          }
        }
        // Keep Q a rotation to rounding.
        Q = procrustes(Q, Matrix3d::Identity());
        double error = 0.0;
        for (int i = 0; i < 3; ++i) {
          error = std::max(error, std::abs(g.cone[i].w.dot(Q * vP[i]) - g.ca));
        }
        // A wrong sign choice or a spurious root leaves a residual of order 1; 1e-9 is far above
        // the polished residual (1e-15) and far below any such miss.
        if (error > 1e-9) {
          continue;
        }
        bool known = false;
        for (const AssemblyMode& s : solutions) {
          known = known || (s.Q - Q).cwiseAbs().maxCoeff() < 1e-6;
        }
        if (!known) {
          solutions.push_back(AssemblyMode{Q, working_mode(design, Q, theta)});
        }
      }
    }
  }
  // More than the eliminant's bound of 8 means the loop closures hold on a curve (e.g. coaxial
  // motors with all w_i equal): the platform has a self-motion, no finite set of assembly modes.
  if (solutions.size() > 8) {
    throw SingularConfiguration(
        "the actuated angles leave the platform a continuum of orientations (a self-motion)");
  }
  return solutions;
}

robot::SingularityMeasures singularity_measures(const Design& design, const Matrix3d& Q,
                                                const std::vector<double>& theta) {
  robot::SingularityMeasures m;
  m.serial = 1.0;
  MatrixXd rows(design.legs, 3);
  for (int i = 0; i < design.legs; ++i) {
    const LegAxes axes = leg_axes(design, i);
    const Vector3d w = intermediate_axis(design, i, theta[i]);
    const Vector3d v = Q * axes.v_platform;
    m.serial = std::min(m.serial, std::abs(axes.u.cross(w).dot(v)));
    const Vector3d n = actuation_normal(leg_actuation(design, i), axes.u, w, v);
    const Vector3d unit = n.norm() > 0.0 ? Vector3d(n.normalized()) : Vector3d(Vector3d::Zero());
    rows.row(i) = unit.transpose();
  }
  if (design.legs == 3) {
    m.parallel = std::abs(Matrix3d(rows).determinant());
  } else {
    Eigen::JacobiSVD<MatrixXd> svd(rows);
    m.parallel = svd.singularValues().size() == 3 ? svd.singularValues()(2) : 0.0;
  }
  return m;
}

}  // namespace msa::spm
