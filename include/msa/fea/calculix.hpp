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
#include <vector>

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
  /// Large-deflection decks only: the printed nodes (the load point, the platform's reference
  /// at O, then three frame points frame_radius along the platform's axes), where the load acts
  /// (base frame, m) and the load factors printed.
  std::vector<int> point_nodes;
  Vector3d load_point = Vector3d::Zero();
  Matrix3d frame_axes = Matrix3d::Identity();  ///< the frame points' directions (Q)
  double frame_radius = 0.0;
  std::vector<double> load_factors;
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

/// The load of a large-deflection run: a force (a dead load: fixed in the base frame) at a point
/// of the platform.
struct LargeDeflectionLoad {
  Vector3d force = Vector3d::Zero();  ///< N, base axes
  Vector3d point = Vector3d::Zero();  ///< platform frame, m (O, or the tool point)
  /// The fractions of the force at which the deflection is printed: increasing, in [1e-4, 1],
  /// at least 1e-4 apart (CalculiX prints times with 7 digits).
  std::vector<double> load_factors{1.0};
};

/// The geometrically nonlinear deck (NLGEOM, docs/model.md M48) of the same solid model: joints
/// kept exact at large rotations (each revolute joint two tied points on its axis), the actuator
/// a lever spring, the platform a rigid body carrying the load point. One step ramps the force
/// from zero. Throws as calculix_deck, and InvalidInput for non-finite loads or bad factors.
Deck calculix_large_deflection_deck(const spm::Design& design, const Matrix3d& Q,
                                    const spm::WorkingMode& mode, const MeshOptions& mesh,
                                    const LargeDeflectionLoad& load);

struct FeaResult {
  Matrix6d K;  ///< at O, base axes, SI
  Matrix6d compliance;
  double seconds = 0.0;  ///< wall time of ccx
  std::filesystem::path deck;
  int nodes = 0;
  int elements = 0;
};

/// The output directory of CalculiX runs, changed as one transaction (docs/reliability.md): ccx
/// runs in a fresh staging directory created exclusively inside it (registered for removal on
/// signals, sys::register_temporary), and commit() renames the staged files over the previous
/// run's only when the caller has accepted the results. Destroyed without commit() (any failure)
/// it removes the staging directory, and the directory itself when this object created it, so
/// the previous run's files stay as they were. Throws EnvironmentFailure (naming --out) when the
/// directories cannot be created.
class RunDirectory {
 public:
  explicit RunDirectory(const std::filesystem::path& directory);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  /// Where the files end up (as given), and where ccx writes them until commit().
  const std::filesystem::path& directory() const { return directory_; }
  const std::filesystem::path& staging() const { return staging_; }

  /// Renames every staged file into directory() (replacing files of the same names), then removes
  /// the staging directory. Throws EnvironmentFailure when a rename fails (the files renamed
  /// before it stay: best effort, as for sys::OutputFiles).
  void commit();

 private:
  void remove_created() const;
  std::filesystem::path directory_;
  std::filesystem::path staging_;
  std::filesystem::path created_;  ///< the outermost directory created here, or empty
  int cleanup_slot_ = -1;
  bool committed_ = false;
};

/// Writes the deck into the staging directory of `directory` as `job`.inp, runs ccx there and
/// reads `job`.dat; nothing is committed (the caller commits once it accepts the result). The
/// result's `deck` is the committed path, directory()/`job`.inp. Throws EnvironmentFailure (with
/// ccx's last output line) when ccx is missing or fails.
FeaResult run_calculix(const Deck& deck, RunDirectory& directory, const std::string& job = "spm");

/// The same in its own RunDirectory, committed when the result has been read.
FeaResult run_calculix(const Deck& deck, const std::filesystem::path& directory,
                       const std::string& job = "spm");

/// The deflection at one load factor: the load point's displacement and the platform's rotation
/// vector, (dp; phi), m and rad, base frame.
struct FeaLoadLevel {
  double load_factor = 0.0;
  Vector6d deflection = Vector6d::Zero();
};

struct FeaLargeDeflection {
  std::vector<FeaLoadLevel> levels;  ///< one per load factor reached
  bool complete = false;             ///< every load factor of the deck reached
  std::string message;               ///< when not: where and why ccx stopped
  double seconds = 0.0;              ///< wall time of ccx
  std::filesystem::path deck;
  int nodes = 0;
  int elements = 0;
};

/// Runs a large-deflection deck as run_calculix does (staged, not committed). When ccx stops short
/// of the full load with its own *ERROR (its Newton iterations stalled) the result is not
/// `complete` and `message` quotes it, with the levels reached. Throws EnvironmentFailure when
/// ccx cannot run, is killed or fails without a verdict, std::runtime_error when a printed block
/// lacks a point.
FeaLargeDeflection run_calculix_large_deflection(const Deck& deck, RunDirectory& directory,
                                                 const std::string& job = "spm-nonlinear");

/// The same in its own RunDirectory, committed when a result (complete or not) has been read.
FeaLargeDeflection run_calculix_large_deflection(const Deck& deck,
                                                 const std::filesystem::path& directory,
                                                 const std::string& job = "spm-nonlinear");

/// The deflections at each load factor from the .dat of a large-deflection deck.
std::vector<FeaLoadLevel> large_deflection_from_dat(const std::string& dat, const Deck& deck);

/// The 6x6 compliance from a .dat file of six steps printing the two platform nodes.
Matrix6d compliance_from_dat(const std::string& dat, int platform_node, int rotation_node);

}  // namespace msa::fea
