#pragma once
/// @file
/// The paper's experiment (Ciocarlie, Miller & Allen 2005, §IV-B..D, Table I, Figs. 3, 5, 6):
/// the built-in DLR-style hand (hand/dlr_hand.hpp) pinches a cube between its two soft distal
/// pads at the centres of two opposite faces, with the pads touching at their flat,
/// intermediate or round location. For each location and normal force the pad FEM is pressed on a plane (the cube
/// face); the patch (COP, convex boundary, e_z) is mapped onto the face and the grasp quality is
/// computed with finite-area, soft-finger and point contacts.
///
/// Object frame O: origin at the cube's centre (the torque reference point), grasp axis x.
/// Finger A (the hand's f0) touches the face x = +L/2 and pushes along n_A = −e_x (into the
/// cube, REFERENCES §1), finger B (f1) the face x = −L/2 with n_B = +e_x, the mirror-symmetric
/// grasp of paper Fig. 4. The deformed patch is mapped into O rigidly by each pad's pose from the
/// hand's forward kinematics.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/hand/dlr_hand.hpp"
#include "softgrasp/wrench/contact_wrench_set.hpp"

namespace softgrasp::grasp {

/// The pad's material model in the FEM.
enum class PadMaterial {
  kLinear,      ///< small strain, condensed LinearContactSolver (one factorization per location)
  kNeoHookean,  ///< compressible neo-Hookean, NewtonContactSolver (each force from rest)
};

/// "linear", "neo-hookean".
const char* to_string(PadMaterial material);

/// Inputs of the experiment (SI units). Defaults are the paper's setting where it states one.
struct PaperExperimentOptions {
  double cube_edge = 0.050;  ///< L (m), > 0; the paper does not state the cube's size
  /// μ, rubber on plastic or metal (GraspIt! table, REFERENCES §5), ≥ 0.
  double friction_coefficient = 1.0;
  /// ρ (m); 0 means the cube's max radius L√3/2 (GraspIt!'s convention, REFERENCES §1).
  double torque_scale = 0.0;
  /// Forces f_n (N) of the sweep (Figs. 3 and 5), each > 0 and finite, at least one.
  std::vector<double> forces = {0.5, 3.0, 5.5, 8.0, 10.5, 13.0, 15.5, 18.0, 20.5, 23.0, 25.0};
  double table_force = 5.0;  ///< f_n (N) of Table I, > 0 (solved also when not in `forces`)
  /// Forces (N) of the flat-location patch pictures (Fig. 6), each > 0; solved as well.
  std::vector<double> picture_forces = {5.0, 25.0};
  std::vector<fem::PadLocation> locations = {fem::PadLocation::kFlat,
                                             fem::PadLocation::kIntermediate,
                                             fem::PadLocation::kRound};
  /// Pad geometry and mesh grading. `location` is overwritten per location and
  /// `expected_force` by the largest solved force; the material is `youngs_modulus`/`poissons_ratio`.
  fem::PadFingertipOptions pad;
  double youngs_modulus = 0.8e6;  ///< E (Pa), the paper's pad; > 0
  double poissons_ratio = 0.3;    ///< ν in (−1, 0.5)
  PadMaterial material = PadMaterial::kLinear;
  int max_iterations = 60;  ///< active set (linear) or Newton per load step (neo-Hookean), ≥ 1
  int load_steps = 4;       ///< neo-Hookean only: force ramp steps, ≥ 1
  WrenchSetOptions wrench_sets;   ///< linearisation of cones and ellipsoids
  /// The built-in hand that holds the cube (its `pad` is replaced by `pad` above): per location
  /// hand::dlr_cube_pinch gives the finger configuration, and forward kinematics places each
  /// pad's contact patch on the cube.
  hand::DlrHandOptions hand;
  /// Largest Qhull point set for one volume: the L∞ volume of two finite-area contacts (≈ 2.4k
  /// points after pruning) exceeds it and is null with the reason (it costs ≈ 10 s per grasp).
  std::int64_t max_hull_points = 500;
};

/// One FEM solve at one force and location, with what the grasp analysis took from it.
struct ExperimentPoint {
  double normal_force = 0.0;  ///< f_n (N)
  fem::SolveStatus status = fem::SolveStatus::kMaxIterations;
  int iterations = 0;
  double residual = 0.0;
  double solve_seconds = 0.0;
  // Patch measures; valid only when status is kConverged (0 otherwise).
  double max_torque = 0.0;      ///< τ_max (N·m)
  double e_z = 0.0;             ///< τ_max/(μ f_n) (m), eq. 3
  double contact_radius = 0.0;  ///< √(area/π) (m)
  int contact_nodes = 0;
  int boundary_vertices = 0;
  /// Finger A's contact in the object frame: COP on the face (m) and the boundary vertices
  /// (#B by 3, m) on the face.
  Vec3 pressure_center = Vec3::Zero();
  PointMatrix boundary;
  /// Finger B's contact in the object frame, the same patch mapped by B's pose (the face
  /// x = −L/2).
  Vec3 pressure_center_b = Vec3::Zero();
  PointMatrix boundary_b;
};

/// Quality of one grasp (both fingers) in both spaces; nullopt with a reason when not computed.
struct GraspQualityValues {
  std::optional<double> epsilon_l1;
  std::optional<double> volume_l1;
  std::optional<double> epsilon_linf;
  std::optional<double> volume_linf;
  std::string reason;  ///< why a value is missing (non-converged FEM, degenerate patch, Qhull)
};

/// Qualities at one force for the three contact models.
struct QualityPoint {
  double normal_force = 0.0;
  GraspQualityValues finite_area;  ///< SFC at the COP + boundary normal forces (§IV-C)
  GraspQualityValues soft_finger;  ///< SFC with the FEM e_z at the COP
  GraspQualityValues point;        ///< rigid PCWF at the face centres (independent of force)
};

/// The sweep of one location.
struct LocationResult {
  fem::PadLocation location = fem::PadLocation::kFlat;
  fem::PadContactSite site;
  /// The hand's pinch: DOF values (f0_base, f0_middle, f1_base, f1_middle; rad) and the cube's
  /// pose in the palm frame.
  Eigen::VectorXd dof_values;
  Eigen::Isometry3d cube_pose = Eigen::Isometry3d::Identity();
  int mesh_nodes = 0;
  int mesh_tets = 0;
  double factorization_seconds = 0.0;
  std::vector<ExperimentPoint> points;     ///< every solved force, ascending
  std::vector<QualityPoint> qualities;     ///< one per point, same order
  bool all_converged() const;
  /// Index of the point with this force (exact match), or −1.
  int index_of(double force) const;
};

/// A contact patch picture (paper Fig. 6) in the plane frame of the finger-A contact: in-plane
/// coordinates (m) about the COP, (p, q) = (finger axis projected, n × it).
struct PatchPicture {
  fem::PadLocation location = fem::PadLocation::kFlat;
  double normal_force = 0.0;
  fem::SolveStatus status = fem::SolveStatus::kMaxIterations;
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> nodes;  ///< contact nodes (m)
  Eigen::VectorXd pressure;  ///< λ_i / A_i (Pa), A_i the lumped projected surface area
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> boundary;  ///< convex boundary (m)
};

/// Progress callback: a short line per finished solve (no newline).
using ProgressCallback = void (*)(void* context, const std::string& line);

/// Everything the experiment produced, returned by value.
struct PaperExperimentResult {
  PaperExperimentOptions options;  ///< as used (forces sorted, torque scale resolved)
  double torque_scale = 0.0;       ///< ρ (m)
  std::vector<LocationResult> locations;
  std::vector<PatchPicture> pictures;
  double fem_seconds = 0.0;      ///< meshing, factorization and solves (s)
  double quality_seconds = 0.0;  ///< wrench spaces (s)
  bool all_converged() const;
};

/// Runs the experiment. Non-converged solves are kept as points with their status and no
/// numbers (qualities nullopt with the reason); they never throw.
/// @throws InvalidInput on out-of-range options (naming the field and value).
PaperExperimentResult run_paper_experiment(const PaperExperimentOptions& options,
                                           ProgressCallback progress = nullptr,
                                           void* progress_context = nullptr);

}  // namespace softgrasp::grasp
