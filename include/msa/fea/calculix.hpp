#pragma once
/// @file
/// A CalculiX model of the whole manipulator at one pose, for validation (docs/model.md, M25).
///
/// Curved links as 3-D solids (C3D20R, quadratic hexahedra on the arc), each link end face tied to
/// a *RIGID BODY whose reference and rotation nodes carry the joints. Every joint axis passes
/// through O, so all reference nodes sit at O and a revolute joint is: equal translations of the
/// two reference nodes and a relative rotation parallel to the axis (*EQUATION). The actuator is a
/// SPRING1 on a node whose degree of freedom is the rotation about its axis. The platform is a
/// pair of nodes at O (translation, rotation) loaded by six unit load cases; their deflections
/// are the compliance columns, K_fea = C^-1. An elastic platform (design key `platform`, M34)
/// adds one straight solid spoke per leg (C3D20R, the platform's rectangle, its radial side along
/// the spoke's y axis as in MSA): its outer face is a rigid body carrying joint 5-6, its inner
/// face is tied to the platform's reference nodes at O (the hub and its rigid link to O).

#include <filesystem>
#include <optional>
#include <string>

#include "msa/planar/kinematics.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::fea {

struct MeshOptions {
  /// Per link along it; 0: for a curved link one per 3 deg of arc, for a straight one (the planar
  /// robot's links) about one per largest section side, at least 8 either way. The spherical
  /// robot's platform spokes always take the straight links' automatic count.
  int elements_along = 0;
  int elements_radial = 2;  ///< across the radial side
  int elements_normal = 2;  ///< across the normal side
};

struct Deck {
  std::string text;                ///< the CalculiX input (.inp)
  int platform_node = 0;           ///< its translations are the platform's at O
  int platform_rotation_node = 0;  ///< its three degrees of freedom are the platform rotation
  int nodes = 0;
  int elements = 0;
};

/// The deck for `design` at orientation Q (mode for the actuated angles). Six unit load cases print
/// the platform's deflection (.dat); a seventh, under `shape_wrench` (N, N m at O) when given,
/// writes the deformed shape of the whole mesh to the .frd for viewing (else the first case's).
/// Throws InvalidInput for sections (links' or platform's) other than rectangles, Unreachable for
/// an unreachable pose.
Deck calculix_deck(const spm::Design& design, const Matrix3d& Q, const spm::WorkingMode& mode,
                   const MeshOptions& mesh, const std::optional<Vector6d>& shape_wrench = {});

/// The deck of the planar 3-RRR robot at `pose` (x, y in m, phi in rad) in working mode `mode`:
/// the links as straight C3D20R bars from joint to joint (the rectangle's width in the plane), each
/// end face a rigid body with its reference node at the joint point; revolute joints about z as
/// equations; the actuated joint's spring (and the passive joints' when their stiffness is not 0);
/// the platform a rigid body through the three C_i with its reference node at P, where the six
/// unit load cases act. Throws InvalidInput for sections other than rectangles,
/// planar::Unreachable for an unreachable pose.
Deck calculix_deck(const planar::Design& design, const planar::Pose& pose,
                   const planar::WorkingMode& mode, const MeshOptions& mesh,
                   const std::optional<Vector6d>& shape_wrench = {});

struct FeaResult {
  Matrix6d K;  ///< at O, base axes, SI
  Matrix6d compliance;
  double seconds = 0.0;  ///< wall time of ccx
  std::filesystem::path deck;
  int nodes = 0;
  int elements = 0;
};

/// Writes the deck into `directory` as `job`.inp, runs ccx there, reads `job`.dat. Throws
/// std::runtime_error (with ccx's last output line) when ccx is missing or fails.
FeaResult run_calculix(const Deck& deck, const std::filesystem::path& directory,
                       const std::string& job = "spm");

/// The 6x6 compliance from a .dat file of six steps printing the two platform nodes.
Matrix6d compliance_from_dat(const std::string& dat, int platform_node, int rotation_node);

}  // namespace msa::fea
