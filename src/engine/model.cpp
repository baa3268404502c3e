#include "msa/engine/model.hpp"

#include "msa/elements/flexible_link.hpp"
#include "msa/errors.hpp"

namespace msa::engine {

ChainBuilder::ChainBuilder(const Vector3d& base_position) {
  if (!base_position.allFinite()) {
    throw InvalidInput("base position", "finite coordinates (m)", "non-finite ones");
  }
  model_.positions_.push_back(base_position);
}

bool ChainBuilder::last_is_joint() const {
  return !model_.elements_.empty() &&
         std::holds_alternative<JointElement>(model_.elements_.back().kind);
}

bool ChainBuilder::last_is_link() const {
  return !model_.elements_.empty() && !last_is_joint();
}

ChainBuilder& ChainBuilder::add_rigid_link(const Vector3d& to, std::string label) {
  if (!to.allFinite()) {
    throw InvalidInput(label + " end point", "finite coordinates (m)", "non-finite ones");
  }
  if (last_is_link()) {
    add_joint(rigid_joint(), "weld");
  }
  model_.elements_.push_back(Element{RigidLink{}, std::move(label)});
  model_.positions_.push_back(to);
  return *this;
}

ChainBuilder& ChainBuilder::add_flexible_link(const Vector3d& to, const Matrix6d& compliance_at_to,
                                              std::string label) {
  if (!to.allFinite()) {
    throw InvalidInput(label + " end point", "finite coordinates (m)", "non-finite ones");
  }
  require_symmetric_positive_definite(label + " compliance", compliance_at_to);
  if (last_is_link()) {
    add_joint(rigid_joint(), "weld");
  }
  model_.elements_.push_back(Element{FlexibleLink{compliance_at_to}, std::move(label)});
  model_.positions_.push_back(to);
  return *this;
}

ChainBuilder& ChainBuilder::add_joint(const Joint& joint, std::string label) {
  if (last_is_joint()) {
    add_rigid_link(model_.positions_.back(), "zero-length link");
  }
  if (joint.stiffness.rows() != joint.free_count() ||
      joint.stiffness.cols() != joint.free_count() || !joint.stiffness.allFinite()) {
    throw InvalidInput(
        label + " stiffness", "a finite p x p matrix, p = number of free directions",
        std::to_string(joint.stiffness.rows()) + " x " + std::to_string(joint.stiffness.cols()));
  }
  model_.elements_.push_back(Element{joint, std::move(label)});
  model_.positions_.push_back(model_.positions_.back());
  return *this;
}

Model ChainBuilder::build() const {
  if (model_.elements_.empty()) {
    throw InvalidInput("chain", "at least one element", "none");
  }
  if (!last_is_joint()) {
    return model_;
  }
  ChainBuilder finished = *this;
  finished.add_rigid_link(model_.positions_.back(), "zero-length link");
  return finished.model_;
}

}  // namespace msa::engine
