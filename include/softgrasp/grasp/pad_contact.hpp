#pragma once
/// @file
/// One soft pad pressed on an object's local surface (paper §IV-C): the FEM solve at the
/// requested normal force and what the grasp analysis takes from it — pressure centre, patch
/// boundary and e_z — mapped into the object frame.
///
/// Frames: P is the pad's own frame (the frame its TetMesh is given in, e.g. the finger frame of
/// pad_fingertip.hpp), O the object frame. `pad_to_object` is X_OP at first touch: the pad's
/// undeformed surface touches (or nearly touches) the object's surface. The solve moves the rigid
/// surface toward the pad by δ along d = the object's outward normal at the contact (REFERENCES
/// §1: −n); the deformed patch is then mapped back rigidly, x_O = X_OP (x_P − δ d_P), so that the
/// patch lies on the object's (undisplaced) surface.

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "softgrasp/contact/contact.hpp"
#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::grasp {

/// Inputs of one pad contact solve (SI units).
struct PadContactProblem {
  fem::ElasticMaterial material{0.8e6, 0.3};  ///< the pad's material (paper: E = 0.8 MPa)
  /// Per-tet materials of the pad mesh (hand::SoftPad::materials), used instead of `material`
  /// by both solvers when set (one entry per tet of the mesh, else InvalidInput).
  std::shared_ptr<const fem::MaterialField> materials;
  /// Small-strain (LinearContactSolver: planes, spheres, cylinders) or neo-Hookean
  /// (NewtonContactSolver: planes only).
  fem::MaterialModel model = fem::MaterialModel::kLinear;
  Eigen::Isometry3d pad_to_object = Eigen::Isometry3d::Identity();  ///< X_OP at first touch
  /// The object's local surface at the contact in the object frame O (plane, sphere, cylinder).
  /// It is translated along its normal in the solve so that it touches the undeformed pad
  /// exactly; a small initial gap or overlap from contact detection is removed that way.
  fem::RigidSurface surface;
  /// Where the pad touches, in O (the detected contact point): selects the surface normal d
  /// (the surface's outward normal at its closest point to this point).
  Vec3 contact_point = Vec3::Zero();
  double normal_force = 1.0;          ///< f_n (N) > 0, along d
  double friction_coefficient = 1.0;  ///< μ ≥ 0, for τ_max and e_z
  int max_iterations = 60;            ///< active set (linear) / Newton per load step, ≥ 1
  int load_steps = 4;                 ///< neo-Hookean force ramp, ≥ 1
};

/// The solved contact, returned by value.
struct PadContactSolution {
  fem::SolveStatus status = fem::SolveStatus::kMaxIterations;  ///< kConverged, or why not
  int iterations = 0;     ///< solver iterations
  double residual = 0.0;  ///< final residual of the solve
  double solve_seconds = 0.0;  ///< FEM wall time (s), stiffness and factorization included
  double approach = 0.0;       ///< δ (m) beyond first touch
  /// s (m): the surface was moved by s along d to touch the undeformed pad (> 0: closed a gap,
  /// < 0: removed an overlap); the surface advanced s + δ in all.
  double touch_shift = 0.0;
  /// The patch as the solver measured it, in the pad frame P (valid when converged).
  fem::ContactPatch patch_in_pad;
  // In the object frame O; valid only when status is kConverged:
  Vec3 pressure_center = Vec3::Zero();  ///< COP on the object's surface (m)
  Vec3 normal = Vec3::UnitZ();          ///< unit contact normal into the object (n, REFERENCES §1)
  PointMatrix boundary;                 ///< convex patch boundary (#B by 3, m)
  PointMatrix contact_points;           ///< every contact node's position (#C by 3, m)
  double e_z = 0.0;                     ///< τ_max / (μ f_n) (m), eq. 3
  double max_torque = 0.0;              ///< τ_max (N·m)
  double contact_radius = 0.0;          ///< √(area/π) (m)
  double friction_coefficient = 0.0;    ///< μ of the problem
  // The pad-frame data the object-frame fields are mapped from:
  fem::RigidSurface surface_in_pad;       ///< the rigid surface at first touch, in P
  Vec3 approach_direction_in_pad = Vec3::UnitZ();  ///< d in P (toward the pad)
  PointMatrix contact_points_in_pad;      ///< deformed contact node positions in P (m)
  /// u per mesh node (#N by 3, m, in P) relative to the pad at first touch: the pad held at its
  /// fixed nodes, the surface advanced by s + δ along d (valid when converged; else empty).
  PointMatrix displacement_in_pad;
  /// λ_i per mesh node (#N, N): the contact force on node i, along the surface normal at it
  /// (d for a plane); 0 off the contact. Σλ_i = f_n on a plane (valid when converged; else empty).
  Eigen::VectorXd traction;
  /// True when taken from an equivalent solve by reuse_pad_contact (solve_seconds 0).
  bool reused = false;

  bool converged() const { return status == fem::SolveStatus::kConverged; }
  /// The finite-area contact of §IV-C (SFC at the COP with e_z + unit normal forces at the
  /// boundary vertices). @throws InvalidInput when not converged or the patch is degenerate.
  Contact finite_area_contact() const;
  /// A soft-finger contact at the COP with the FEM's e_z. @throws InvalidInput when not converged.
  Contact soft_finger_contact() const;
};

/// Solves the pad contact. Non-convergence is a status (never an exception).
/// @throws InvalidInput on invalid inputs (force, μ, surface, iterations; a curved surface with
/// the neo-Hookean model; materials that do not fit the mesh: "pad contact: materials/...").
PadContactSolution solve_pad_contact(const fem::TetMesh& pad_mesh,
                                     const PadContactProblem& problem);

/// The solution of an equivalent problem reused: when `problem` poses, in the pad frame and on
/// the same mesh, the same contact as `solved_problem` (same force, μ, material and materials
/// pointer, model, limits
/// and touching surface to 1e-9 of the pad's size) — e.g. the mirror-image finger of a symmetric
/// pinch — `solved` is mapped into `problem`'s object frame; otherwise nullopt.
/// @throws InvalidInput on an invalid `problem`.
std::optional<PadContactSolution> reuse_pad_contact(const fem::TetMesh& pad_mesh,
                                                    const PadContactSolution& solved,
                                                    const PadContactProblem& solved_problem,
                                                    const PadContactProblem& problem);

}  // namespace softgrasp::grasp
