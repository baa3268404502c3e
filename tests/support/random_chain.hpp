#pragma once
// Random serial chains for the engine tests: straight flexible links, rigid links and joints of
// every kind, elastic or passive, with at most 4 passive freedoms so that a chain keeps a
// stiffness.

#include <random>

#include "msa/elements/straight_beam.hpp"
#include "msa/engine/model.hpp"

namespace msa::test {

/// A straight beam's tip compliance in global axes, for a beam from p to q.
Matrix6d beam_compliance(const StraightBeam& beam, const Vector3d& p, const Vector3d& q,
                         const Vector3d& y_hint);

/// An aluminium beam of 20 x 12 mm rectangular section.
StraightBeam beam_of_length(double length, BeamTheory theory = BeamTheory::timoshenko);

Vector3d random_unit(std::mt19937& rng);

engine::Model random_chain(std::mt19937& rng);

}  // namespace msa::test
