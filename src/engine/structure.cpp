// The general structure model: rigid bodies by elimination, joints by Lagrange multipliers, a
// sparse LU condensation onto the outputs (docs/model.md, section 5.5: M30-M32).
#include "msa/engine/structure.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "amd_ordering.hpp"
#include "msa/elements/flexible_link.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::engine {

namespace {

std::string quoted(const std::string& text) {
  return "'" + text + "'";
}

int find_root(std::vector<int>& parent, int node) {
  while (parent[node] != node) {
    parent[node] = parent[parent[node]];
    node = parent[node];
  }
  return node;
}

bool merges_bodies(const StructureElement& element) {
  if (std::holds_alternative<RigidLink>(element.kind)) {
    return true;
  }
  const auto* joint = std::get_if<JointElement>(&element.kind);
  return joint != nullptr && joint->free_count() == 0;
}

double structure_size(const std::vector<Vector3d>& positions) {
  double size = 0.0;
  for (const Vector3d& p : positions) {
    size = std::max(size, (p - positions.front()).norm());
  }
  return size;
}

}  // namespace

// --- building -----------------------------------------------------------------------------------

int StructureBuilder::add_node(const Vector3d& position, std::string label) {
  const int index = node_count();
  if (label.empty()) {
    label = "node " + std::to_string(index);
  }
  if (!position.allFinite()) {
    throw InvalidInput(label + " position", "finite coordinates (m)", "non-finite ones");
  }
  structure_.positions_.push_back(position);
  structure_.node_labels_.push_back(std::move(label));
  structure_.grounded_.push_back(false);
  return index;
}

void StructureBuilder::check_node(int node, const std::string& label, const char* end) const {
  if (node < 0 || node >= node_count()) {
    throw InvalidInput(label + " " + end + " node",
                       "one of the " + std::to_string(node_count()) + " nodes added",
                       std::to_string(node));
  }
}

void StructureBuilder::check_ends(int i, int j, const std::string& label) const {
  check_node(i, label, "first");
  check_node(j, label, "second");
  if (i == j) {
    throw InvalidInput(label, "two different end nodes",
                       "both ends at " + quoted(structure_.node_labels_[i]));
  }
}

StructureBuilder& StructureBuilder::add_rigid_link(int i, int j, std::string label) {
  check_ends(i, j, label);
  structure_.elements_.push_back(StructureElement{i, j, RigidLink{}, std::move(label)});
  return *this;
}

StructureBuilder& StructureBuilder::add_flexible_link(int i, int j, const Matrix6d& compliance_at_j,
                                                      std::string label) {
  check_ends(i, j, label);
  require_symmetric_positive_definite(label + " compliance", compliance_at_j);
  structure_.elements_.push_back(
      StructureElement{i, j, FlexibleLink{compliance_at_j}, std::move(label)});
  return *this;
}

StructureBuilder& StructureBuilder::add_element_stiffness(int i, int j, const Matrix12d& stiffness,
                                                          std::string label) {
  check_ends(i, j, label);
  if (!stiffness.allFinite()) {
    throw InvalidInput(label + " stiffness", "finite entries", "non-finite ones");
  }
  const double scale = stiffness.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || (stiffness - stiffness.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw InvalidInput(label + " stiffness", "a symmetric, non-zero 12x12 matrix",
                       "a non-symmetric or zero one");
  }
  // Rigid motions must cost nothing (eq. M10): K [I; D] = 0 for D = D(p_j - p_i).
  Eigen::Matrix<double, 12, 6> rigid;
  rigid << Matrix6d::Identity(),
      rigid_transfer(structure_.positions_[j] - structure_.positions_[i]);
  const double length = std::max(1.0, (structure_.positions_[j] - structure_.positions_[i]).norm());
  if ((stiffness * rigid).cwiseAbs().maxCoeff() > 1e-8 * scale * length) {
    throw InvalidInput(label + " stiffness",
                       "a free-free element stiffness whose null space holds the rigid motions",
                       "one that resists a rigid motion of the element");
  }
  Eigen::SelfAdjointEigenSolver<Matrix12d> eigen(stiffness, Eigen::EigenvaluesOnly);
  if (eigen.eigenvalues().minCoeff() < -1e-10 * eigen.eigenvalues().maxCoeff()) {
    throw InvalidInput(label + " stiffness", "positive semi-definite",
                       "an eigenvalue of " + format_value(eigen.eigenvalues().minCoeff()));
  }
  structure_.elements_.push_back(
      StructureElement{i, j, ElementStiffness{stiffness}, std::move(label)});
  return *this;
}

StructureBuilder& StructureBuilder::add_joint(int i, int j, const Joint& joint, std::string label) {
  check_ends(i, j, label);
  const double size = std::max(1.0, structure_size(structure_.positions_));
  if ((structure_.positions_[i] - structure_.positions_[j]).norm() > 1e-9 * size) {
    throw InvalidInput(
        label, "its two nodes at the same point",
        quoted(structure_.node_labels_[i]) + " and " + quoted(structure_.node_labels_[j]) + " " +
            format_value((structure_.positions_[i] - structure_.positions_[j]).norm()) +
            " m apart");
  }
  const int p = joint.free_count();
  if (joint.stiffness.rows() != p || joint.stiffness.cols() != p || !joint.stiffness.allFinite() ||
      !joint.free_twists.allFinite()) {
    throw InvalidInput(
        label + " stiffness", "a finite p x p matrix, p = number of free directions",
        std::to_string(joint.stiffness.rows()) + " x " + std::to_string(joint.stiffness.cols()));
  }
  if (p > 0) {
    Eigen::FullPivLU<Matrix6Xd> lu(joint.free_twists);
    if (lu.rank() < p) {
      throw InvalidInput(label + " axes", "independent free directions",
                         std::to_string(p - lu.rank()) + " dependent");
    }
  }
  structure_.elements_.push_back(StructureElement{i, j, joint, std::move(label)});
  return *this;
}

StructureBuilder& StructureBuilder::ground(int node) {
  check_node(node, "ground", "its");
  structure_.grounded_[node] = true;
  return *this;
}

StructureBuilder& StructureBuilder::add_output(int node) {
  check_node(node, "output", "its");
  if (std::find(structure_.outputs_.begin(), structure_.outputs_.end(), node) !=
      structure_.outputs_.end()) {
    throw InvalidInput("output", "each output node once",
                       quoted(structure_.node_labels_[node]) + " twice");
  }
  structure_.outputs_.push_back(node);
  return *this;
}

Structure StructureBuilder::build() const {
  Structure s = structure_;
  const int n = s.node_count();
  if (s.outputs_.empty()) {
    throw InvalidInput("structure", "at least one output node", "none");
  }
  if (std::none_of(s.grounded_.begin(), s.grounded_.end(), [](bool g) { return g; })) {
    throw InvalidInput("structure", "at least one grounded node", "none");
  }
  std::vector<bool> used(n, false);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> component(n);
  std::iota(component.begin(), component.end(), 0);
  for (const StructureElement& element : s.elements_) {
    used[element.first_node] = used[element.second_node] = true;
    component[find_root(component, element.first_node)] = find_root(component, element.second_node);
    if (merges_bodies(element)) {
      parent[find_root(parent, element.first_node)] = find_root(parent, element.second_node);
    }
  }
  for (int k = 0; k < n; ++k) {
    if (!used[k]) {
      throw InvalidInput(s.node_labels_[k], "a node at an end of at least one element",
                         "no element");
    }
  }
  // Every connected part must hold the ground or an output: a floating part would be a
  // mobility that says nothing about the outputs.
  std::vector<bool> anchored(n, false);
  for (int k = 0; k < n; ++k) {
    if (s.grounded_[k]) {
      anchored[find_root(component, k)] = true;
    }
  }
  for (const int o : s.outputs_) {
    if (!anchored[find_root(component, o)]) {
      throw InvalidInput(s.node_labels_[o], "an output connected to a grounded node",
                         "a part of the structure without any grounded node");
    }
  }
  for (int k = 0; k < n; ++k) {
    if (!anchored[find_root(component, k)]) {
      throw InvalidInput(s.node_labels_[k], "a node connected to a grounded node",
                         "a part of the structure without any grounded node or output");
    }
  }
  // Rigid bodies: one per root; its reference is the output node in it, else its first node.
  s.body_of_node_.assign(n, -1);
  std::vector<int> body_of_root(n, -1);
  for (int k = 0; k < n; ++k) {
    const int root = find_root(parent, k);
    if (body_of_root[root] < 0) {
      body_of_root[root] = s.body_count();
      s.body_reference_.push_back(k);
      s.body_grounded_.push_back(false);
    }
    const int body = body_of_root[root];
    s.body_of_node_[k] = body;
    if (s.grounded_[k]) {
      s.body_grounded_[body] = true;
    }
  }
  std::vector<int> output_of_body(s.body_count(), -1);
  for (const int o : s.outputs_) {
    const int body = s.body_of_node_[o];
    if (s.body_grounded_[body]) {
      throw InvalidInput(s.node_labels_[o], "an output that can move",
                         "a node grounded or rigidly joined to a grounded node");
    }
    if (output_of_body[body] >= 0) {
      throw InvalidInput(
          s.node_labels_[o], "outputs on different bodies",
          "rigidly joined to output " + quoted(s.node_labels_[output_of_body[body]]));
    }
    output_of_body[body] = o;
    s.body_reference_[body] = o;
  }
  return s;
}

int add_chain(StructureBuilder& builder, const Model& chain, const std::string& prefix) {
  const int first = builder.node_count();
  for (int k = 0; k < chain.node_count(); ++k) {
    builder.add_node(chain.position(k), prefix + "node " + std::to_string(k));
  }
  for (int k = 0; k < chain.element_count(); ++k) {
    const Element& element = chain.element(k);
    const std::string label = prefix + element.label;
    std::visit(
        [&](const auto& kind) {
          using Kind = std::decay_t<decltype(kind)>;
          if constexpr (std::is_same_v<Kind, RigidLink>) {
            builder.add_rigid_link(first + k, first + k + 1, label);
          } else if constexpr (std::is_same_v<Kind, FlexibleLink>) {
            builder.add_flexible_link(first + k, first + k + 1, kind.compliance_at_second_node,
                                      label);
          } else {
            builder.add_joint(first + k, first + k + 1, kind, label);
          }
        },
        element.kind);
  }
  builder.ground(first);
  return first + chain.output_node();
}

Structure moved_structure(const Structure& structure, std::vector<Vector3d> positions,
                          std::vector<StructureElementKind> kinds) {
  if (positions.size() != structure.positions_.size() ||
      kinds.size() != structure.elements_.size()) {
    throw InvalidInput("moved structure",
                       std::to_string(structure.node_count()) + " positions and " +
                           std::to_string(structure.element_count()) + " elements",
                       std::to_string(positions.size()) + " and " + std::to_string(kinds.size()));
  }
  Structure s = structure;
  s.positions_ = std::move(positions);
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    StructureElement& e = s.elements_[k];
    const auto* joint = std::get_if<JointElement>(&e.kind);
    const auto* moved = std::get_if<JointElement>(&kinds[k]);
    if (kinds[k].index() != e.kind.index() ||
        (joint != nullptr && moved->free_count() != joint->free_count())) {
      throw InvalidInput(e.label, "the same kind of element as in the structure moved",
                         "another kind");
    }
    e.kind = std::move(kinds[k]);
  }
  return s;
}

Structure chain_structure(const Model& chain) {
  StructureBuilder builder;
  builder.add_output(add_chain(builder, chain));
  return builder.build();
}

// --- condensation -------------------------------------------------------------------------------

struct StructureData::Impl {
  // Unknown numbering: interior body twists and joint multipliers (A), then output twists.
  std::vector<int> body_column;  // first column of each body's twist, -1 if grounded
  std::vector<int> joint_row;    // first multiplier row of each element that is a joint, else -1
  int interior = 0;
  int outputs = 0;
  Eigen::SparseMatrix<double> A;
  // A's block pattern (see Assembly): groups' first unknowns, then per column group its blocks'
  // row groups and their offsets within each column.
  std::vector<int> group_first;
  std::vector<std::pair<int, int>> block_pairs;
  std::vector<int> column_blocks;
  std::vector<int> block_rows;
  std::vector<int> block_offset;
  MatrixXd B;
  MatrixXd D;
  VectorXd scale;  // symmetric equilibration of A
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  // Without joints A is the interior stiffness: symmetric, positive definite unless mobile.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, SuiteSparseAmdOrdering> ldlt;
  bool pattern_analysed = false;
  bool lu_analysed = false;
  bool ldlt_analysed = false;
  std::vector<int> pattern_outer;
  std::vector<int> pattern_inner;
  const Structure* factorised = nullptr;
  MatrixXd a_inverse_b;
  MatrixXd K;
};

StructureData::StructureData() : impl_(std::make_unique<Impl>()) {}
StructureData::~StructureData() = default;
StructureData::StructureData(StructureData&&) noexcept = default;
StructureData& StructureData::operator=(StructureData&&) noexcept = default;

namespace {

// The twist of node n as the map T_n of its body's twist (eq. M30): D(p_n - p_ref).
Matrix6d node_map(const Structure& s, int node) {
  return rigid_transfer(s.position(node) - s.position(s.body_reference(s.body_of(node))));
}

// The spring of an elastic joint on the relative twist r = dt_j - dt_i: with r = S q and the
// joint's energy q^T K_e q / 2, q = (S^T S)^-1 S^T r, so K_r = P^T K_e P, P = (S^T S)^-1 S^T
// (eq. M14; for unit orthogonal S, K_r = S K_e S^T as in the chain solvers).
Matrix6d joint_spring(const Joint& joint) {
  if (!joint.is_elastic()) {
    return Matrix6d::Zero();
  }
  const MatrixUpTo6d gram = joint.free_twists.transpose() * joint.free_twists;
  const MatrixXd P = gram.llt().solve(MatrixXd(joint.free_twists.transpose()));
  return P.transpose() * joint.stiffness * P;
}

Matrix12d element_stiffness(const Structure& s, const StructureElement& element) {
  if (const auto* link = std::get_if<FlexibleLink>(&element.kind)) {
    return flexible_link_stiffness(
        link->compliance_at_second_node,
        s.position(element.second_node) - s.position(element.first_node));
  }
  return std::get<ElementStiffness>(element.kind).stiffness;
}

// The interior matrix A is made of whole blocks, group x group, where a group is the unknowns of
// one body (its 6 twist components) or of one joint (its 6 - p multipliers). Assembly runs twice
// over the elements: first the blocks' positions (the pattern), then their values written
// straight into A's compressed columns, so that no triplet list (144k entries, 2.3 MB for a
// 1,000-element structure) and no conversion temporaries are allocated: on this machine the
// first touch of their pages cost more than the factorisation.
class Assembly {
 public:
  Assembly(const Structure& s, StructureData::Impl& d) : s_(s), d_(d) {}

  void run() {
    d_.B.setZero(d_.interior, d_.outputs);
    d_.D.setZero(d_.outputs, d_.outputs);
    find_groups();
    d_.block_pairs.clear();
    pattern_only_ = true;
    add_elements();
    build_pattern();
    pattern_only_ = false;
    add_elements();
  }

 private:
  // Adds the block `make()` (a matrix) at (row unknowns, column unknowns); grounded bodies have
  // no unknowns (-1). In the pattern pass only the position is recorded.
  template <class MakeBlock>
  void add(int row, int col, const MakeBlock& make) {
    if (row < 0 || col < 0) {
      return;
    }
    const bool interior_row = row < d_.interior;
    const bool interior_col = col < d_.interior;
    if (pattern_only_) {
      if (interior_row && interior_col) {
        d_.block_pairs.emplace_back(col, row);
      }
      return;
    }
    if (!interior_row && interior_col) {
      return;  // (output row, interior column): the transpose of B, by symmetry
    }
    const auto M = make();
    if (interior_row && interior_col) {
      const int group = group_of(col);
      const auto first = d_.block_rows.begin() + d_.column_blocks[group];
      const auto last = d_.block_rows.begin() + d_.column_blocks[group + 1];
      const auto block = std::lower_bound(first, last, row) - d_.block_rows.begin();
      const int offset = d_.block_offset[block];
      int* outer = d_.A.outerIndexPtr();
      double* values = d_.A.valuePtr();
      for (int c = 0; c < M.cols(); ++c) {
        double* column = values + outer[col + c] + offset;
        for (int r = 0; r < M.rows(); ++r) {
          column[r] += M(r, c);
        }
      }
    } else if (interior_row) {
      d_.B.block(row, col - d_.interior, M.rows(), M.cols()) += M;
    } else {
      d_.D.block(row - d_.interior, col - d_.interior, M.rows(), M.cols()) += M;
    }
  }

  int column(int node) const { return d_.body_column[s_.body_of(node)]; }

  void add_elements() {
    for (int e = 0; e < s_.element_count(); ++e) {
      const StructureElement& element = s_.element(e);
      const int i = element.first_node;
      const int j = element.second_node;
      if (s_.body_of(i) == s_.body_of(j)) {
        continue;  // merged rigid link or weld, or a joint spanned by a rigid path: no strain
      }
      const Matrix6d T_i = node_map(s_, i);
      const Matrix6d T_j = node_map(s_, j);
      const int ci = column(i);
      const int cj = column(j);
      if (const auto* joint = std::get_if<JointElement>(&element.kind)) {
        // Eq. (6): lambda^r (T_j q_j - T_i q_i) = 0, multipliers at d_.joint_row[e].
        const auto R = constrained_selection(*joint);
        const int row = d_.joint_row[e];
        const auto G_i = [&] { return MatrixXd(-R * T_i); };
        const auto G_j = [&] { return MatrixXd(R * T_j); };
        add(row, ci, G_i);
        add(row, cj, G_j);
        add(ci, row, [&] { return MatrixXd(G_i().transpose()); });
        add(cj, row, [&] { return MatrixXd(G_j().transpose()); });
        // Eq. (5): the joint's spring on the relative twist.
        if (joint->is_elastic()) {
          const Matrix6d K_r = pattern_only_ ? Matrix6d::Zero() : joint_spring(*joint);
          add(ci, ci, [&] { return Matrix6d(T_i.transpose() * K_r * T_i); });
          add(ci, cj, [&] { return Matrix6d(-T_i.transpose() * K_r * T_j); });
          add(cj, ci, [&] { return Matrix6d(-T_j.transpose() * K_r * T_i); });
          add(cj, cj, [&] { return Matrix6d(T_j.transpose() * K_r * T_j); });
        }
        continue;
      }
      // Eq. (3): the element's 12x12 stiffness in its bodies' twists.
      const Matrix12d K = pattern_only_ ? Matrix12d::Zero() : element_stiffness(s_, element);
      add(ci, ci, [&] { return Matrix6d(T_i.transpose() * K.topLeftCorner<6, 6>() * T_i); });
      add(ci, cj, [&] { return Matrix6d(T_i.transpose() * K.topRightCorner<6, 6>() * T_j); });
      add(cj, ci, [&] { return Matrix6d(T_j.transpose() * K.bottomLeftCorner<6, 6>() * T_i); });
      add(cj, cj, [&] { return Matrix6d(T_j.transpose() * K.bottomRightCorner<6, 6>() * T_j); });
    }
  }

  // The groups' first unknowns, ascending (bodies are numbered before joints), and n at the end.
  void find_groups() {
    d_.group_first.clear();
    for (const int col : d_.body_column) {
      if (col >= 0 && col < d_.interior) {
        d_.group_first.push_back(col);
      }
    }
    for (const int row : d_.joint_row) {
      if (row >= 0) {
        d_.group_first.push_back(row);
      }
    }
    std::sort(d_.group_first.begin(), d_.group_first.end());
    d_.group_first.push_back(d_.interior);
  }

  int group_of(int first_unknown) const {
    return static_cast<int>(
        std::lower_bound(d_.group_first.begin(), d_.group_first.end(), first_unknown) -
        d_.group_first.begin());
  }

  // A's compressed columns from the recorded blocks: each column of a group holds, in order, the
  // rows of the groups it meets. Explicit zeros are kept, so the pattern depends on the topology
  // only and stays the same from one configuration to the next.
  void build_pattern() {
    auto& pairs = d_.block_pairs;  // (column group's first unknown, row group's first unknown)
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    const int groups = static_cast<int>(d_.group_first.size()) - 1;
    d_.column_blocks.assign(static_cast<std::size_t>(groups) + 1, 0);
    d_.block_rows.resize(pairs.size());
    d_.block_offset.resize(pairs.size());
    std::vector<int> column_size(static_cast<std::size_t>(groups), 0);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const int group = group_of(pairs[k].first);
      const int row_group = group_of(pairs[k].second);
      d_.block_rows[k] = pairs[k].second;
      d_.block_offset[k] = column_size[group];
      column_size[group] += d_.group_first[row_group + 1] - d_.group_first[row_group];
      d_.column_blocks[group + 1] = static_cast<int>(k) + 1;
    }
    for (int g = 0; g < groups; ++g) {
      d_.column_blocks[g + 1] = std::max(d_.column_blocks[g + 1], d_.column_blocks[g]);
    }
    const int n = d_.interior;
    d_.A.resize(n, n);
    int* outer = d_.A.outerIndexPtr();
    outer[0] = 0;
    for (int g = 0; g < groups; ++g) {
      for (int col = d_.group_first[g]; col < d_.group_first[g + 1]; ++col) {
        outer[col + 1] = outer[col] + column_size[g];
      }
    }
    d_.A.resizeNonZeros(outer[n]);
    int* inner = d_.A.innerIndexPtr();
    for (int g = 0; g < groups; ++g) {
      for (int col = d_.group_first[g]; col < d_.group_first[g + 1]; ++col) {
        int position = outer[col];
        for (int k = d_.column_blocks[g]; k < d_.column_blocks[g + 1]; ++k) {
          const int row_group = group_of(d_.block_rows[k]);
          for (int row = d_.block_rows[k]; row < d_.group_first[row_group + 1]; ++row) {
            inner[position++] = row;
          }
        }
      }
    }
    std::fill(d_.A.valuePtr(), d_.A.valuePtr() + outer[n], 0.0);
  }

  const Structure& s_;
  StructureData::Impl& d_;
  bool pattern_only_ = true;
};

void number_unknowns(const Structure& s, StructureData::Impl& d) {
  d.body_column.assign(s.body_count(), -1);
  d.joint_row.assign(s.element_count(), -1);
  int next = 0;
  for (int b = 0; b < s.body_count(); ++b) {
    const bool is_output = std::find(s.output_nodes().begin(), s.output_nodes().end(),
                                     s.body_reference(b)) != s.output_nodes().end();
    if (!s.body_is_grounded(b) && !is_output) {
      d.body_column[b] = next;
      next += 6;
    }
  }
  for (int e = 0; e < s.element_count(); ++e) {
    const StructureElement& element = s.element(e);
    const auto* joint = std::get_if<JointElement>(&element.kind);
    if (joint != nullptr && s.body_of(element.first_node) != s.body_of(element.second_node) &&
        joint->free_count() < 6) {
      d.joint_row[e] = next;
      next += 6 - joint->free_count();
    }
  }
  d.interior = next;
  d.outputs = 6 * static_cast<int>(s.output_nodes().size());
  for (std::size_t k = 0; k < s.output_nodes().size(); ++k) {
    d.body_column[s.body_of(s.output_nodes()[k])] = next + 6 * static_cast<int>(k);
  }
}

// A vector for messages, 3 significant digits, rounding residue below 1e-9 of `scale` shown as 0.
std::string vector_text(const Vector3d& v, double scale) {
  std::ostringstream out;
  out.precision(3);
  out << '(';
  for (int k = 0; k < 3; ++k) {
    out << (k == 0 ? "" : ", ") << (std::abs(v(k)) < 1e-9 * scale ? 0.0 : v(k));
  }
  out << ')';
  return out.str();
}

std::vector<Vector3d> node_positions(const Structure& s) {
  std::vector<Vector3d> p;
  for (int k = 0; k < s.node_count(); ++k) {
    p.push_back(s.position(k));
  }
  return p;
}

std::string quoted_list(const std::vector<std::string>& names, std::size_t shown) {
  std::string text;
  for (std::size_t k = 0; k < std::min(shown, names.size()); ++k) {
    text += (k == 0 ? "" : ", ") + quoted(names[k]);
  }
  if (names.size() > shown) {
    text += " and " + std::to_string(names.size() - shown) + " more";
  }
  return text;
}

// Names the motion `mode` (interior unknowns, unscaled; the outputs held) and the elements that
// allow it: the nodes that move and the joints whose two sides move apart (M32).
[[noreturn]] void report_mobility(const Structure& s, const StructureData::Impl& d,
                                  const VectorXd& mode) {
  const double length = structure_length(s);
  std::vector<Vector6d> twists(s.node_count(), Vector6d::Zero());
  const auto size_of = [&](const Vector6d& t) {
    return t.head<3>().norm() + length * t.tail<3>().norm();
  };
  double largest = 0.0;
  int moving_node = -1;
  for (int k = 0; k < s.node_count(); ++k) {
    const int col = d.body_column[s.body_of(k)];
    if (col >= 0 && col < d.interior) {
      twists[k] = node_map(s, k) * mode.segment<6>(col);
      if (size_of(twists[k]) > largest) {
        largest = size_of(twists[k]);
        moving_node = k;
      }
    }
  }
  // The mode in the equilibrated unknowns, where body twists and multipliers are comparable: a
  // mode that is all multipliers (its twist part rounding residue) is a dependence of the
  // constraints, not a motion.
  int body_unknowns = d.interior;
  for (const int row : d.joint_row) {
    body_unknowns = row >= 0 ? std::min(body_unknowns, row) : body_unknowns;
  }
  const bool same_size = d.scale.size() == mode.size();
  const VectorXd equilibrated = same_size ? VectorXd(mode.cwiseQuotient(d.scale)) : mode;
  const bool only_multipliers =
      equilibrated.head(body_unknowns).norm() <= 1e-6 * equilibrated.norm();
  if (moving_node < 0 || !(largest > 0.0) || only_multipliers) {
    throw StructureSingular(
        "the structure's constraints are dependent: a closed loop of rigid bodies and joints is "
        "over-constrained, or an output is held rigidly in some direction (make a link in the "
        "way flexible or free a joint direction)",
        {}, {}, StructureSingular::Kind::dependent_constraints);
  }
  std::vector<std::string> nodes;
  std::vector<int> node_indices;
  for (int k = 0; k < s.node_count(); ++k) {
    if (size_of(twists[k]) > 1e-6 * largest) {
      nodes.push_back(s.node_label(k));
      node_indices.push_back(k);
    }
  }
  std::vector<std::string> joints;
  std::vector<int> joint_indices;
  Vector3d joint_centre = Vector3d::Zero();
  for (int e = 0; e < s.element_count(); ++e) {
    const StructureElement& element = s.element(e);
    if (std::holds_alternative<JointElement>(element.kind) &&
        size_of(twists[element.second_node] - twists[element.first_node]) > 1e-6 * largest) {
      joints.push_back(element.label);
      joint_indices.push_back(e);
      joint_centre += s.position(element.first_node);
    }
  }
  // The axis is placed nearest to the joints that move (a ball's centre, the middle of coaxial
  // hinges), else nearest to the node that moves most.
  const Vector3d near = joints.empty()
                            ? s.position(moving_node)
                            : Vector3d(joint_centre / static_cast<double>(joints.size()));
  std::string message =
      "the structure has an internal mobility (a motion with the outputs held that nothing "
      "resists): " +
      describe_screw(twist_screw(twists[moving_node], s.position(moving_node), near, length),
                     length) +
      " of " + quoted(s.node_label(moving_node));
  message += nodes.size() > 1 ? ", moving " + quoted_list(nodes, 6) : "";
  message += joints.empty() ? "" : "; joints involved: " + quoted_list(joints, 8);
  throw StructureSingular(message, joint_indices, node_indices);
}

// Below this, the smallest singular value of the equilibrated interior matrix (entries of order
// one) is taken as zero: an exact mobility leaves rounding residue (1e-17..1e-15 measured), a
// stiff well-posed structure stays far above (tests/engine/structure_test.cpp, M32).
constexpr double kMobilityThreshold = 1e-12;

// Inverse iteration with the factorisation of the equilibrated A: returns the estimate of A's
// smallest singular value and leaves the matching vector (unscaled) in `mode`.
template <class Solver>
double smallest_singular_value(const Solver& lu, const VectorXd& scale, VectorXd& mode) {
  const Eigen::Index n = scale.size();
  VectorXd x(n);
  // A fixed, irregular start (deterministic, with no component likely to vanish).
  for (Eigen::Index k = 0; k < n; ++k) {
    x(k) = 1.0 + 0.5 * std::sin(1.7 * static_cast<double>(k) + 0.3);
  }
  x.normalize();
  double estimate = 0.0;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const VectorXd y = lu.solve(x);
    const double norm = y.norm();
    if (!std::isfinite(norm) || !(norm > 0.0)) {
      estimate = 0.0;
      break;
    }
    estimate = 1.0 / norm;
    x = y / norm;
  }
  mode = scale.asDiagonal() * x;
  return estimate;
}

}  // namespace

MatrixXd condensed_stiffness(const Structure& structure, StructureData& data) {
  StructureData::Impl& d = data.impl();
  d.factorised = nullptr;
  number_unknowns(structure, d);
  Assembly assembly(structure, d);
  assembly.run();
  const int n = d.interior;
  if (n == 0) {
    d.a_inverse_b.setZero(0, d.outputs);
    d.K = 0.5 * (d.D + d.D.transpose());
    d.factorised = &structure;
    return d.K;
  }
  Eigen::SparseMatrix<double>& A = d.A;
  // Symmetric equilibration (Ruiz, 2001): S A S with rows and columns of unit largest entry, so
  // that stiffnesses (1e2..1e9 in N, m) and constraint rows (1, m) meet on one scale and the
  // pivots, like the mobility test, reflect the structure rather than the units.
  d.scale = VectorXd::Ones(n);
  for (int pass = 0; pass < 4; ++pass) {
    VectorXd largest = VectorXd::Zero(n);
    for (int col = 0; col < A.outerSize(); ++col) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it) {
        const double value = std::abs(it.value() * d.scale(it.row()) * d.scale(col));
        largest(it.row()) = std::max(largest(it.row()), value);
      }
    }
    for (int k = 0; k < n; ++k) {
      if (!(largest(k) > 0.0)) {
        for (int e = 0; e < structure.element_count(); ++e) {
          const auto* joint = std::get_if<JointElement>(&structure.element(e).kind);
          if (joint != nullptr && d.joint_row[e] >= 0 && k >= d.joint_row[e] &&
              k < d.joint_row[e] + 6 - joint->free_count()) {
            throw StructureSingular(
                "joint " + quoted(structure.element(e).label) +
                    " joins two bodies that are each grounded or an output: the outputs are rigid "
                    "in its constrained directions (put a flexible element in between)",
                {e}, {}, StructureSingular::Kind::rigid_output);
          }
        }
        VectorXd mode = VectorXd::Zero(n);
        mode(k) = 1.0;
        report_mobility(structure, d, mode);  // an unknown that no equation holds
      }
      d.scale(k) /= std::sqrt(largest(k));
    }
  }
  for (int col = 0; col < A.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it) {
      it.valueRef() *= d.scale(it.row()) * d.scale(col);
    }
  }
  // The symbolic analysis (ordering, elimination tree) depends only on the pattern, which the
  // explicit zeros keep fixed for a given topology: analyse again only when it changes.
  const auto same = [](const std::vector<int>& stored, const int* begin, std::size_t size) {
    return stored.size() == size && std::equal(stored.begin(), stored.end(), begin);
  };
  const int* outer = d.A.outerIndexPtr();
  const int* inner = d.A.innerIndexPtr();
  const auto nonzeros = static_cast<std::size_t>(d.A.nonZeros());
  if (!d.pattern_analysed || !same(d.pattern_outer, outer, static_cast<std::size_t>(n) + 1) ||
      !same(d.pattern_inner, inner, nonzeros)) {
    d.pattern_outer.assign(outer, outer + n + 1);
    d.pattern_inner.assign(inner, inner + nonzeros);
    d.pattern_analysed = true;
    d.lu_analysed = false;
    d.ldlt_analysed = false;
  }
  // B's condensation with whichever factorisation holds.
  const auto condense = [&](const auto& solver) {
    // A^-1 B = S (S A S)^-1 S B; K = D - B^T A^-1 B (eq. M31).
    const MatrixXd scaled_b = d.scale.asDiagonal() * d.B;
    d.a_inverse_b = d.scale.asDiagonal() * MatrixXd(solver.solve(scaled_b));
    const MatrixXd K = d.D - d.B.transpose() * d.a_inverse_b;
    if (!K.allFinite()) {
      throw SingularConfiguration("the structure's condensed stiffness is not finite");
    }
    d.K = 0.5 * (K + K.transpose());
    d.factorised = &structure;
    return d.K;
  };
  VectorXd mode;
  // A structure without joints: A is its interior stiffness, symmetric and positive definite
  // unless the structure is mobile, so a sparse LDL^T (SuiteSparse's AMD ordering) factorises
  // it, several times faster than the LU (1004 beams: ordering and factorisation 1.6 ms against
  // 7.7 ms with new buffers, the factorisation alone 0.8 ms against 2.2 ms). All its pivots
  // positive prove A positive definite (Sylvester's law of inertia), and the mobility test below
  // still applies to it; any other outcome (a pivot not positive: a mobility, or rounding on a near
  // one) is left to the LU, which finds and names the motion.
  const bool has_joints =
      std::any_of(d.joint_row.begin(), d.joint_row.end(), [](int row) { return row >= 0; });
  if (!has_joints) {
    if (!d.ldlt_analysed) {
      d.ldlt.analyzePattern(d.A);
      d.ldlt_analysed = true;
    }
    d.ldlt.factorize(d.A);
    if (d.ldlt.info() == Eigen::Success && (d.ldlt.vectorD().array() > 0.0).all() &&
        smallest_singular_value(d.ldlt, d.scale, mode) >= kMobilityThreshold) {
      return condense(d.ldlt);
    }
  }
  if (!d.lu_analysed) {
    d.lu.analyzePattern(d.A);
    d.lu_analysed = true;
  }
  d.lu.factorize(d.A);
  if (d.lu.info() != Eigen::Success) {
    // An exactly zero pivot: find the motion on a lightly regularised copy (1e-9 of the
    // equilibrated entries on the diagonal), whose smallest mode is the mobility.
    Eigen::SparseMatrix<double> regularised = d.A;
    for (int k = 0; k < n; ++k) {
      regularised.coeffRef(k, k) += 1e-9;
    }
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu(regularised);
    if (lu.info() == Eigen::Success) {
      smallest_singular_value(lu, d.scale, mode);
    } else {
      mode = VectorXd::Zero(n);
    }
    d.pattern_analysed = false;
    report_mobility(structure, d, mode);
  }
  if (smallest_singular_value(d.lu, d.scale, mode) < kMobilityThreshold) {
    report_mobility(structure, d, mode);
  }
  return condense(d.lu);
}

Matrix6d output_stiffness(const Structure& structure, StructureData& data) {
  if (structure.output_nodes().size() != 1) {
    throw InvalidInput("structure outputs", "exactly one output node",
                       std::to_string(structure.output_nodes().size()));
  }
  return condensed_stiffness(structure, data);
}

StructureState structure_state(const Structure& structure, const StructureData& data,
                               const VectorXd& dt_out) {
  const StructureData::Impl& d = data.impl();
  if (d.factorised != &structure) {
    throw std::logic_error(
        "structure_state: data holds no condensation of this structure (call "
        "condensed_stiffness(structure, data) first)");
  }
  if (dt_out.size() != d.outputs) {
    throw InvalidInput("output deflection", std::to_string(d.outputs) + " entries",
                       std::to_string(dt_out.size()));
  }
  // [A B; B^T D] [x; dt_out] = [0; W]: x = -A^-1 B dt_out.
  VectorXd unknowns(d.interior + d.outputs);
  unknowns.head(d.interior) = -d.a_inverse_b * dt_out;
  unknowns.tail(d.outputs) = dt_out;
  StructureState state;
  for (int k = 0; k < structure.node_count(); ++k) {
    const int col = d.body_column[structure.body_of(k)];
    state.node_deflections.push_back(
        col < 0 ? Vector6d::Zero() : Vector6d(node_map(structure, k) * unknowns.segment<6>(col)));
  }
  for (int e = 0; e < structure.element_count(); ++e) {
    const StructureElement& element = structure.element(e);
    const Vector6d& dt_i = state.node_deflections[element.first_node];
    const Vector6d& dt_j = state.node_deflections[element.second_node];
    Vector6d wrench = Vector6d::Zero();
    if (const auto* joint = std::get_if<JointElement>(&element.kind)) {
      // The joint's constraint wrench lambda^r^T mu plus its spring (eqs. 5, 6).
      if (d.joint_row[e] >= 0) {
        const auto R = constrained_selection(*joint);
        wrench = R.transpose() * unknowns.segment(d.joint_row[e], 6 - joint->free_count()) +
                 joint_spring(*joint) * (dt_j - dt_i);
      }
    } else if (!std::holds_alternative<RigidLink>(element.kind)) {
      const Matrix12d K = element_stiffness(structure, element);
      wrench = K.bottomLeftCorner<6, 6>() * dt_i + K.bottomRightCorner<6, 6>() * dt_j;
    }
    state.element_wrenches.push_back(wrench);
  }
  return state;
}

Screw twist_screw(const Vector6d& twist, const Vector3d& at, const Vector3d& near, double length) {
  const Vector3d v = twist.head<3>();
  const Vector3d w = twist.tail<3>();
  Screw screw;
  if (!(w.norm() * length > 1e-3 * v.norm())) {
    screw.translation = true;
    screw.axis = v.normalized();
    return screw;
  }
  // The axis: points x with v + w x (x - at) parallel to w, x = at + w x v / |w|^2 + s w; the
  // one nearest to `near` takes s = w . (near - x0) / |w|^2.
  const Vector3d x0 = at + w.cross(v) / w.squaredNorm();
  screw.axis = w.normalized();
  screw.point = x0 + w.dot(near - x0) / w.squaredNorm() * w;
  screw.pitch = w.dot(v) / w.squaredNorm();
  return screw;
}

std::string describe_screw(const Screw& screw, double length) {
  if (screw.translation) {
    return "a translation along " + vector_text(screw.axis, 1.0);
  }
  std::string text = "a rotation about the axis " + vector_text(screw.axis, 1.0) + " through " +
                     vector_text(screw.point, length) + " m";
  if (std::abs(screw.pitch) > 1e-6 * length) {
    std::ostringstream out;
    out.precision(3);
    out << screw.pitch;
    text += " with pitch " + out.str() + " m/rad";
  }
  return text;
}

double structure_length(const Structure& structure) {
  return std::max(1e-3, structure_size(node_positions(structure)));
}

}  // namespace msa::engine
