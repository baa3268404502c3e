// Python bindings (pybind11): the library's names in snake_case; degrees at this boundary like the
// command line; C++ validation errors become ValueError with the same message, unreachable and
// singular poses RuntimeError subclasses.
#include <cmath>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/map.hpp"
#include "msa/spm/vjm.hpp"
#include "msa/sys/text.hpp"

namespace py = pybind11;
using namespace msa;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Every number that enters from Python is checked as the command line checks it (ValueError):
// finite, and angles within io::kMaxAngleDegrees, wrenches within 1e9 N (N m).
void require_finite_within(const char* quantity, const double* values, std::size_t count,
                           double limit, const char* what) {
  for (std::size_t k = 0; k < count; ++k) {
    if (!std::isfinite(values[k]) || std::abs(values[k]) > limit) {
      throw InvalidInput(quantity, what, format_value(values[k]));
    }
  }
}

Matrix3d orientation(const std::array<double, 3>& zyx_deg) {
  require_finite_within("orientation", zyx_deg.data(), 3, io::kMaxAngleDegrees,
                        "three finite angles Z, Y, X in deg, each within +-1e5");
  return spm::orientation_from_zyx(zyx_deg[0] * kDeg, zyx_deg[1] * kDeg, zyx_deg[2] * kDeg);
}

Vector6d wrench_of(const std::array<double, 6>& w) {
  require_finite_within("wrench", w.data(), 6, 1e9,
                        "six finite numbers Fx, Fy, Fz (N), Mx, My, Mz (N m), each within +-1e9");
  return Eigen::Map<const Vector6d>(w.data());
}

double threshold_of(double threshold) {
  if (!(threshold >= 0.0 && threshold <= 1.0)) {
    throw InvalidInput("singularity_threshold", "a number in [0, 1]", format_value(threshold));
  }
  return threshold;
}

engine::Solver batch_solver(const std::string& solver) {
  if (solver != "dense" && solver != "fast") {
    throw InvalidInput("solver", "dense or fast", sys::quoted(solver));
  }
  return solver == "fast" ? engine::Solver::fast : engine::Solver::dense;
}

spm::WorkingMode mode_of(const spm::Design& design, const std::string& text) {
  if (text.empty()) {
    return spm::default_mode(design);
  }
  spm::WorkingMode mode;
  for (char c : text) {
    if (c != '+' && c != '-') {
      throw InvalidInput("mode", "one + or - per leg", sys::quoted(text));
    }
    mode.push_back(c == '+' ? 1 : -1);
  }
  if (static_cast<int>(mode.size()) != design.legs) {
    throw InvalidInput("mode", "one + or - per leg (" + std::to_string(design.legs) + ")",
                       sys::quoted(text));
  }
  return mode;
}

py::array_t<double> matrix(const Matrix6d& K) {
  py::array_t<double> out({6, 6});
  auto r = out.mutable_unchecked<2>();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      r(i, j) = K(i, j);
    }
  }
  return out;
}

std::vector<double> degrees(const std::vector<double>& radians) {
  std::vector<double> out;
  for (double a : radians) {
    out.push_back(spm::wrap_angle(a) / kDeg + 0.0);
  }
  return out;
}

spm::RobotStiffness robot(const spm::Design& d, const std::array<double, 3>& zyx,
                          const std::string& mode, const std::string& solver, double threshold) {
  if (solver == "vjm") {
    return spm::robot_stiffness_vjm(d, orientation(zyx), mode_of(d, mode), threshold_of(threshold));
  }
  if (solver != "dense" && solver != "fast") {
    throw InvalidInput("solver", "dense, fast or vjm", sys::quoted(solver));
  }
  return spm::robot_stiffness(d, orientation(zyx), mode_of(d, mode), batch_solver(solver),
                              threshold_of(threshold));
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "MSA stiffness models of the 3-RRR spherical parallel manipulator (C++ core).";
  py::register_exception<io::DesignFileError>(m, "DesignError", PyExc_ValueError);
  py::register_exception<InvalidInput>(m, "InvalidInputError", PyExc_ValueError);
  py::register_exception<spm::Unreachable>(m, "UnreachableError", PyExc_RuntimeError);
  py::register_exception<SingularConfiguration>(m, "SingularError", PyExc_RuntimeError);

  py::class_<spm::Design>(m, "Design", "A validated design (SI inside; see interface.md).")
      .def_static(
          "from_yaml", [](const std::string& path) { return io::load_design(path); },
          py::arg("path"), "Reads and validates a design file (YAML, SI, angles in deg).")
      .def_static(
          "from_text",
          [](const std::string& text, const std::string& source) {
            return io::parse_design(text, source);
          },
          py::arg("text"), py::arg("source") = "<text>",
          "Parses design text (YAML or JSON); `source` names it in error messages.")
      .def_property_readonly("name", [](const spm::Design& d) { return d.name; })
      .def_property_readonly("legs", [](const spm::Design& d) { return d.legs; })
      .def_property_readonly("angles_deg",
                             [](const spm::Design& d) {
                               return std::map<std::string, double>{{"alpha1", d.alpha1 / kDeg},
                                                                    {"alpha2", d.alpha2 / kDeg},
                                                                    {"beta1", d.beta1 / kDeg},
                                                                    {"beta2", d.beta2 / kDeg}};
                             })
      .def_property_readonly("radii", [](const spm::Design& d) {
        return std::pair<double, double>(d.proximal.radius, d.distal.radius);
      });

  m.def(
      "parse_grid",
      [](const std::string& spec) {
        py::list out;
        for (const spm::GridAxis& g : spm::parse_grid(spec)) {
          out.append(py::make_tuple(std::string(1, g.axis), g.from, g.to, g.count));
        }
        return out;
      },
      py::arg("spec"),
      "[(axis, from, to, count)] from 'AXIS:FROM:TO:COUNT[,...]' (deg) or a wrist preset name.");
  m.attr("WRIST_PRESETS") = spm::wrist_presets();
  m.def(
      "ik",
      [](const spm::Design& d, const std::array<double, 3>& zyx, const std::string& mode) {
        return degrees(
            spm::checked_inverse_kinematics(d, orientation(zyx), mode_of(d, mode), 0.0, false)
                .theta);
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "",
      "Actuated angles (deg, wrapped to (-180, 180]) for the orientation Z, Y, X (deg) in the "
      "working mode ('+' per leg by default). Raises UnreachableError.");
  m.def(
      "fk",
      [](const spm::Design& d, const std::vector<double>& theta_deg) {
        require_finite_within("theta", theta_deg.data(), theta_deg.size(), io::kMaxAngleDegrees,
                              "finite angles in deg, each within +-1e5");
        std::vector<double> theta;
        for (double t : theta_deg) {
          theta.push_back(t * kDeg);
        }
        py::list out;
        for (const spm::AssemblyMode& s : spm::forward_kinematics(d, theta)) {
          const Vector3d zyx = spm::zyx_from_orientation(s.Q);
          out.append(py::make_tuple(degrees({zyx(0), zyx(1), zyx(2)}), spm::to_string(s.mode)));
        }
        return out;
      },
      py::arg("design"), py::arg("theta"),
      "All assembly modes for the actuated angles (deg): a list of (orientation Z, Y, X in deg, "
      "working mode).");
  m.def(
      "stiffness",
      [](const spm::Design& d, const std::array<double, 3>& zyx, const std::string& mode,
         const std::string& solver,
         double threshold) { return matrix(robot(d, zyx, mode, solver, threshold).K); },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "", py::arg("solver") = "dense",
      py::arg("singularity_threshold") = 1e-6,
      "K_C (6x6 numpy array) at O in the base frame: rows (dp_x, dp_y, dp_z, dphi_x, dphi_y, "
      "dphi_z), columns (F_x, F_y, F_z, M_x, M_y, M_z), N/m, N/rad, N m/rad. solver: dense, fast "
      "or vjm.");
  m.def(
      "leg_stiffness",
      [](const spm::Design& d, const std::array<double, 3>& zyx, const std::string& mode) {
        py::list out;
        for (const spm::LegStiffness& leg : robot(d, zyx, mode, "dense", 1e-6).legs) {
          out.append(py::make_tuple(matrix(leg.K), leg.rank));
        }
        return out;
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "",
      "Each leg's K_Ci at O (6x6) with its rank.");
  m.def(
      "leg_geometry",
      [](const spm::Design& d, const std::array<double, 3>& zyx, const std::string& mode) {
        const Matrix3d Q = orientation(zyx);
        const spm::InverseKinematics ik =
            spm::checked_inverse_kinematics(d, Q, mode_of(d, mode), 0.0, false);
        py::list legs;
        for (int i = 0; i < d.legs; ++i) {
          const spm::LegAxes axes = spm::leg_axes(d, i);
          const Vector3d w = spm::intermediate_axis(d, i, ik.theta[i]);
          const Vector3d v = Q * axes.v_platform;
          const auto vec = [](const Vector3d& x) { return std::vector<double>{x(0), x(1), x(2)}; };
          py::dict leg;
          leg["u"] = vec(axes.u);
          leg["w"] = vec(w);
          leg["v"] = vec(v);
          leg["actuation"] = spm::to_string(d.actuation[i]);
          legs.append(leg);
        }
        return legs;
      },
      py::arg("design"), py::arg("orientation"), py::arg("mode") = "",
      "Per leg the unit axes u (motor), w (intermediate), v (platform) in the base frame at the "
      "pose, and its actuation.");
  m.def(
      "deflection",
      [](const spm::Design& d, const std::array<double, 3>& zyx, const std::array<double, 6>& w,
         const std::string& mode) {
        const Vector6d wrench = wrench_of(w);
        const Vector6d dt = spm::platform_deflection(robot(d, zyx, mode, "dense", 1e-6).K, wrench);
        return std::vector<double>(dt.data(), dt.data() + 6);
      },
      py::arg("design"), py::arg("orientation"), py::arg("wrench"), py::arg("mode") = "",
      "Platform deflection at O (dp in m, dphi in rad) under the wrench (F in N, M in N m).");
  m.def(
      "batch",
      [](const spm::Design& d, py::array_t<double, py::array::c_style | py::array::forcecast> poses,
         const std::string& mode, const std::string& solver, int threads, bool indices,
         std::optional<std::array<double, 6>> wrench, double threshold) {
        if (poses.ndim() != 2 || poses.shape(1) != 3) {
          throw InvalidInput("poses", "an (N, 3) array of Z, Y, X in deg", "another shape");
        }
        const auto p = poses.unchecked<2>();
        std::vector<Vector3d> zyx;
        for (py::ssize_t k = 0; k < p.shape(0); ++k) {
          const double row[3] = {p(k, 0), p(k, 1), p(k, 2)};
          for (double angle : row) {
            if (!std::isfinite(angle) || std::abs(angle) > io::kMaxAngleDegrees) {
              throw InvalidInput("poses[" + std::to_string(k) + "]",
                                 "three finite angles Z, Y, X in deg, each within +-1e5",
                                 format_value(angle));
            }
          }
          zyx.emplace_back(row[0] * kDeg, row[1] * kDeg, row[2] * kDeg);
        }
        spm::BatchRequest request;
        request.solver = batch_solver(solver);
        request.indices = indices;
        request.singularity_threshold = threshold_of(threshold);
        if (wrench) {
          request.deflection = true;
          request.wrench = wrench_of(*wrench);
        }
        if (threads < 0 || threads > 1024) {
          throw InvalidInput("threads", "0 (all cores) to 1024", std::to_string(threads));
        }
        std::vector<spm::PoseResult> results;
        {
          py::gil_scoped_release release;
          spm::evaluate_batch(spm::make_batch_plan(d), zyx, mode_of(d, mode), request, threads,
                              results);
        }
        const py::ssize_t n = static_cast<py::ssize_t>(results.size());
        py::array_t<double> K({n, py::ssize_t(6), py::ssize_t(6)});
        py::array_t<double> theta({n, py::ssize_t(d.legs)});
        py::list status;
        auto k = K.mutable_unchecked<3>();
        auto t = theta.mutable_unchecked<2>();
        std::map<std::string, py::array_t<double>> columns;
        const char* names[] = {
            "min-trans-stiffness", "max-trans-stiffness",    "min-rot-stiffness",
            "max-rot-stiffness",   "worst-force-deflection", "worst-moment-deflection",
            "serial-singularity",  "parallel-singularity",   "deflection"};
        for (const char* name : names) {
          columns[name] = py::array_t<double>(n);
        }
        const double nan = std::nan("");
        for (py::ssize_t i = 0; i < n; ++i) {
          const spm::PoseResult& r = results[i];
          const bool ok = r.status == spm::PoseStatus::ok;
          status.append(spm::to_string(r.status));
          for (int a = 0; a < 6; ++a) {
            for (int b = 0; b < 6; ++b) {
              k(i, a, b) = ok ? r.K(a, b) : nan;
            }
          }
          for (int leg = 0; leg < d.legs; ++leg) {
            t(i, leg) = ok ? spm::wrap_angle(r.theta[leg]) / kDeg + 0.0 : nan;
          }
          const double values[] = {r.translational_eigenvalues(0), r.translational_eigenvalues(2),
                                   r.rotational_eigenvalues(0),    r.rotational_eigenvalues(2),
                                   r.worst_force_deflection,       r.worst_moment_deflection,
                                   r.singularity.serial,           r.singularity.parallel,
                                   r.deflection_magnitude};
          for (int c = 0; c < 9; ++c) {
            const bool needs_indices = c < 6;
            const bool available =
                ok && (c == 6 || c == 7 || (needs_indices && indices) || (c == 8 && wrench));
            columns[names[c]].mutable_at(i) = available ? values[c] : nan;
          }
        }
        py::dict out;
        out["status"] = status;
        out["K"] = K;
        out["theta"] = theta;
        for (auto& [name, column] : columns) {
          out[py::str(name)] = column;
        }
        return out;
      },
      py::arg("design"), py::arg("poses"), py::arg("mode") = "", py::arg("solver") = "fast",
      py::arg("threads") = 0, py::arg("indices") = true, py::arg("wrench") = py::none(),
      py::arg("singularity_threshold") = 1e-6,
      "K_C and indices for many poses (an (N, 3) array of Z, Y, X in deg): a dict with 'status' "
      "(ok, unreachable, singular), 'K' (N, 6, 6), 'theta' (N, legs, deg) and the index columns "
      "of `map` (N,), NaN where not ok. SI units.");
}
