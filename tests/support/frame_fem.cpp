#include "support/frame_fem.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <functional>
#include <map>
#include <stdexcept>

#include "msa/spatial.hpp"

namespace msa::test {

int FrameModel::add_node(const Vector3d& position) {
  positions_.push_back(position);
  kinds_.push_back(NodeKind::free);
  leaders_.push_back(-1);
  return node_count() - 1;
}

void FrameModel::add_beam(int i, int j, const StraightBeam& beam, const Vector3d& y_hint) {
  const Matrix3d frame = straight_beam_frame(positions_[i], positions_[j], y_hint);
  beams_.push_back(Beam{i, j, straight_beam_global_stiffness(beam, frame)});
}

void FrameModel::add_element(int i, int j, const Matrix12d& stiffness) {
  beams_.push_back(Beam{i, j, stiffness});
}

void FrameModel::clamp(int node) {
  kinds_[node] = NodeKind::clamped;
}

void FrameModel::add_hinge(int leader, int follower, const Matrix6Xd& free_twists,
                           const MatrixUpTo6d& stiffness) {
  if (kinds_[follower] != NodeKind::free) {
    throw std::logic_error("hinge follower already constrained");
  }
  kinds_[follower] = NodeKind::hinged;
  hinges_.push_back(Hinge{leader, follower, free_twists, stiffness});
}

void FrameModel::add_rigid_tie(int leader, int follower) {
  if (kinds_[follower] != NodeKind::free) {
    throw std::logic_error("tie follower already constrained");
  }
  kinds_[follower] = NodeKind::tied;
  leaders_[follower] = leader;
}

Matrix6d FrameModel::condensed_stiffness(int output) const {
  if (kinds_[output] != NodeKind::free) {
    throw std::logic_error("the output node must be a free node");
  }
  // Generalised coordinates: 6 per free node, p per hinge.
  int coordinate_count = 0;
  std::vector<int> first_coordinate(node_count(), -1);
  for (int n = 0; n < node_count(); ++n) {
    if (kinds_[n] == NodeKind::free) {
      first_coordinate[n] = coordinate_count;
      coordinate_count += 6;
    }
  }
  std::map<int, const Hinge*> hinge_of;
  std::vector<int> hinge_coordinate(hinges_.size());
  for (std::size_t h = 0; h < hinges_.size(); ++h) {
    hinge_of[hinges_[h].follower] = &hinges_[h];
    hinge_coordinate[h] = coordinate_count;
    coordinate_count += static_cast<int>(hinges_[h].free_twists.cols());
  }
  // Each node's 6 dofs as a (sparse) linear map of the coordinates: coordinate -> 6-vector.
  std::vector<std::map<int, Vector6d>> maps(node_count());
  std::vector<bool> done(node_count(), false);
  std::function<const std::map<int, Vector6d>&(int)> node_map =
      [&](int n) -> const std::map<int, Vector6d>& {
    if (done[n]) {
      return maps[n];
    }
    std::map<int, Vector6d> m;
    switch (kinds_[n]) {
      case NodeKind::free:
        for (int k = 0; k < 6; ++k) {
          m[first_coordinate[n] + k] = Vector6d::Unit(k);
        }
        break;
      case NodeKind::clamped:
        break;
      case NodeKind::hinged: {
        const Hinge& hinge = *hinge_of.at(n);
        m = node_map(hinge.leader);
        const int first = hinge_coordinate[hinge_of.at(n) - hinges_.data()];
        for (int k = 0; k < hinge.free_twists.cols(); ++k) {
          m[first + k] = hinge.free_twists.col(k);
        }
        break;
      }
      case NodeKind::tied: {
        const Matrix6d D = rigid_transfer(positions_[n] - positions_[leaders_[n]]);
        for (const auto& [coordinate, column] : node_map(leaders_[n])) {
          m[coordinate] = D * column;
        }
        break;
      }
    }
    maps[n] = std::move(m);
    done[n] = true;
    return maps[n];
  };

  std::vector<Eigen::Triplet<double>> t_entries;
  for (int n = 0; n < node_count(); ++n) {
    for (const auto& [coordinate, column] : node_map(n)) {
      for (int r = 0; r < 6; ++r) {
        if (column(r) != 0.0) {
          t_entries.emplace_back(6 * n + r, coordinate, column(r));
        }
      }
    }
  }
  std::vector<Eigen::Triplet<double>> k_entries;
  for (const Beam& beam : beams_) {
    const int dof[2] = {6 * beam.i, 6 * beam.j};
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) {
        for (int r = 0; r < 6; ++r) {
          for (int c = 0; c < 6; ++c) {
            k_entries.emplace_back(dof[a] + r, dof[b] + c, beam.stiffness(6 * a + r, 6 * b + c));
          }
        }
      }
    }
  }
  using Sparse = Eigen::SparseMatrix<double>;
  Sparse T(6 * node_count(), coordinate_count);
  T.setFromTriplets(t_entries.begin(), t_entries.end());
  Sparse K(6 * node_count(), 6 * node_count());
  K.setFromTriplets(k_entries.begin(), k_entries.end());
  Sparse reduced = Sparse(T.transpose()) * K * T;
  for (std::size_t h = 0; h < hinges_.size(); ++h) {
    const int p = static_cast<int>(hinges_[h].free_twists.cols());
    for (int r = 0; r < p; ++r) {
      for (int c = 0; c < p; ++c) {
        reduced.coeffRef(hinge_coordinate[h] + r, hinge_coordinate[h] + c) +=
            hinges_[h].stiffness(r, c);
      }
    }
  }
  // Static condensation onto the output node's coordinates.
  const int o = first_coordinate[output];
  std::vector<int> internal;
  for (int c = 0; c < coordinate_count; ++c) {
    if (c < o || c >= o + 6) {
      internal.push_back(c);
    }
  }
  std::vector<int> position_in_internal(coordinate_count, -1);
  for (std::size_t k = 0; k < internal.size(); ++k) {
    position_in_internal[internal[k]] = static_cast<int>(k);
  }
  std::vector<Eigen::Triplet<double>> ii_entries;
  MatrixXd K_io = MatrixXd::Zero(static_cast<Eigen::Index>(internal.size()), 6);
  Matrix6d K_oo = Matrix6d::Zero();
  for (int col = 0; col < reduced.outerSize(); ++col) {
    for (Sparse::InnerIterator it(reduced, col); it; ++it) {
      const int r = static_cast<int>(it.row());
      const int c = static_cast<int>(it.col());
      const bool r_out = r >= o && r < o + 6;
      const bool c_out = c >= o && c < o + 6;
      if (r_out && c_out) {
        K_oo(r - o, c - o) += it.value();
      } else if (!r_out && c_out) {
        K_io(position_in_internal[r], c - o) += it.value();
      } else if (!r_out && !c_out) {
        ii_entries.emplace_back(position_in_internal[r], position_in_internal[c], it.value());
      }
    }
  }
  Sparse K_ii(static_cast<Eigen::Index>(internal.size()),
              static_cast<Eigen::Index>(internal.size()));
  K_ii.setFromTriplets(ii_entries.begin(), ii_entries.end());
  Eigen::SimplicialLDLT<Sparse> ldlt(K_ii);
  if (ldlt.info() != Eigen::Success) {
    throw std::runtime_error("frame model: internal stiffness is singular");
  }
  const MatrixXd solved = ldlt.solve(K_io);
  const Matrix6d condensed = K_oo - K_io.transpose() * solved;
  return 0.5 * (condensed + condensed.transpose());
}

Matrix6d discretised_arc_tip_compliance(double radius, double arc_angle, const Vector3d& start_dir,
                                        const Vector3d& normal, const Section& section,
                                        const Material& material, BeamTheory theory, int elements) {
  FrameModel model;
  const double step = arc_angle / elements;
  const double chord = 2.0 * radius * std::sin(step / 2.0);
  const StraightBeam beam = make_straight_beam(chord, section, material, theory);
  for (int k = 0; k <= elements; ++k) {
    model.add_node(radius * (rotation_about(normal, k * step) * start_dir));
  }
  for (int k = 0; k < elements; ++k) {
    // Section axes: y radial at the chord's middle, z the arc normal (both principal).
    const Vector3d middle = rotation_about(normal, (k + 0.5) * step) * start_dir;
    model.add_beam(k, k + 1, beam, middle);
  }
  model.clamp(0);
  return model.condensed_stiffness(elements).inverse();
}

}  // namespace msa::test
