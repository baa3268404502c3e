#pragma once
// Random test values drawn in a fixed order. C++ leaves the evaluation order of function
// arguments unspecified (GCC goes right to left, clang left to right), so f(d(rng), d(rng),
// d(rng)) tests other values under another compiler; these helpers sequence the draws.

#include <random>

#include "msa/spm/kinematics.hpp"
#include "msa/types.hpp"

namespace msa::test {

/// Three draws as a vector (a, b, c) with c drawn first, then b, then a: the values GCC gave the
/// former argument lists, so the tests keep the poses they were written with.
template <class Distribution, class Engine>
Vector3d draw_three(Distribution& distribution, Engine& engine) {
  const double c = distribution(engine);
  const double b = distribution(engine);
  const double a = distribution(engine);
  return Vector3d(a, b, c);
}

/// An orientation from three Euler angles Z, Y, X (rad) drawn as draw_three does.
template <class Distribution, class Engine>
Matrix3d random_orientation(Distribution& distribution, Engine& engine) {
  const Vector3d zyx = draw_three(distribution, engine);
  return spm::orientation_from_zyx(zyx(0), zyx(1), zyx(2));
}

}  // namespace msa::test
