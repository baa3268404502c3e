#pragma once
// The whole manipulator as an independent frame model (for tests and the validation report):
// every arc a chain of straight frame elements, joints and the rigid platform by constraint
// elimination (support/frame_fem), condensed onto the platform node at O. It shares only the
// kinematics (axes, IK) with the code under test.

#include "msa/spm/kinematics.hpp"

namespace msa::test {

/// K_C at orientation Q (default working mode) with `elements_per_link` chords per arc.
Matrix6d frame_model_stiffness(const spm::Design& design, const Matrix3d& Q, int elements_per_link);

}  // namespace msa::test
