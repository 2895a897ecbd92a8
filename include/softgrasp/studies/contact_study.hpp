#pragma once
/// @file
/// The fingertip contact study, what `softgrasp contact` computes (paper §III-C, §IV-B, Fig. 3;
/// docs/cli.md): a finger model (hemisphere, DLR-style pad, a Gmsh mesh, or a closed surface
/// meshed by gmsh) pressed by a rigid plane, ball or cylinder at each of a list of normal forces
/// or at a prescribed approach, with the linear condensed active set or the Newton solver; per
/// sample the contact patch, optional friction-coupled torsion and limit surface, and Hertz
/// reference; over the sweep power-law fits and a MuJoCo export. SI units (m, N, Pa).

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/friction/friction.hpp"
#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/mesh/gmsh_mesher.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"
#include "softgrasp/studies/hertz_reference.hpp"
#include "softgrasp/studies/power_law_fit.hpp"

namespace softgrasp::studies {

/// Which fingertip model the study builds.
enum class FingerKind {
  kSphere,       ///< graded hemisphere of `radius`, flat face fixed (fem/fingertip/sphere_fingertip.hpp)
  kPad,          ///< the DLR-style pad at `location` (fem/fingertip/pad_fingertip.hpp)
  kMeshFile,     ///< a Gmsh .msh tet mesh with the physical group "fixed"
  kSurfaceFile,  ///< a closed surface (.stl/.obj/.ply, m) meshed by gmsh, fixed by a core or a plane
};

/// The finger of a study.
struct FingerSpec {
  FingerKind kind = FingerKind::kSphere;
  double radius = 0.01;  ///< kSphere: R (m), > 0
  fem::PadLocation location = fem::PadLocation::kFlat;  ///< kPad: flat, intermediate or round
  /// kMeshFile: the .msh file; kSurfaceFile: the outer closed surface (.stl, .obj or .ply).
  std::string file;
  /// kSurfaceFile: the inner closed surface whose nodes are fixed (the rigid core), or empty
  /// with `fixed_plane` instead.
  std::string core_file;
  /// kSurfaceFile instead of `core_file`: the mounting plane, the nodes on or beyond it fixed.
  std::optional<fem::FixedPlane> fixed_plane;
  /// kMeshFile and kSurfaceFile: the unit plane normal m (|m| = 1 within 1e-9) from the object
  /// toward the finger; the plane touches the finger's node farthest along −m.
  Vec3 plane_normal = Vec3::UnitZ();
};

/// The rigid body, placed tangent to the finger's contact plane on its object side.
struct RigidBodySpec {
  fem::RigidSurfaceShape shape = fem::RigidSurfaceShape::kPlane;
  double radius = 0.0;  ///< kSphere / kCylinder: radius (m), > 0
  /// kCylinder: the axis (any non-zero length, projected onto the plane); default e_x (e_y when
  /// |m_x| ≥ 0.9) projected onto the plane.
  std::optional<Vec3> axis;
};

/// Everything a contact study needs. Defaults are those of `softgrasp contact`.
struct ContactStudyRequest {
  FingerSpec finger;
  RigidBodySpec rigid_body;
  fem::ElasticMaterial material{0.8e6, 0.3};  ///< E (Pa) > 0, ν in (−1, 0.5)
  fem::MaterialModel model = fem::MaterialModel::kLinear;
  fem::ElementKind element = fem::ElementKind::kAuto;  ///< kAuto: ANP when ν > 0.45
  fem::ContactMethod method = fem::ContactMethod::kActiveSet;
  double mu = 1.0;  ///< friction coefficient μ ≥ 0
  /// Normal forces (N), each finite and > 0, one sample each (ignored with `approach`).
  std::vector<double> forces{1.0};
  /// Prescribed approach δ (m, > 0) instead of forces: one sample whose force is the result.
  std::optional<double> approach;
  /// Element size (m, > 0) in the contact zone (sphere, pad: at most 200 elements across the
  /// expected contact radius; ≤ `radius` for a sphere) or of the gmsh mesh of a surface file;
  /// not used with a mesh file. Default: a/7 (sphere), a/5 (pad) with a the Hertz estimate at
  /// the largest force; a twentieth of the surface's bounding-box diagonal (surface file).
  std::optional<double> resolution;
  int max_iterations = 0;  ///< solver iterations (active set, or Newton per load step); 0: default
  int load_steps = 1;      ///< Newton load steps, ≥ 1 (only used by the Newton solver)
  double smoothing = fem::NewtonContactOptions{}.smoothing;  ///< eq. 7 s in (0, 0.1] (kSmoothed)
  /// Also solve torsion about the pressure centre with the friction loads deforming the finger
  /// (not with `approach`; against a curved body not with kSmoothed).
  bool coupled_friction = false;
  /// Also sample the limit surface, fit its ellipsoid, find the pure-torsion point (not with
  /// `approach`).
  bool limit_surface = false;
  /// Export the torsional friction at this force (N), within [min, max] of `forces` (not with
  /// `approach`).
  std::optional<double> mujoco_force;

  /// The element the solves use: `element` resolved for ν (fem::resolve_element_kind).
  fem::ElementKind element_used() const;
  /// True when the Newton solver runs: neo-Hookean, smoothed contact or the ANP element; else
  /// the condensed linear solver (linear material, linear tets, exact active set).
  bool uses_newton() const;
};

/// Checks the request. @throws StudyInputError (an InvalidInput) "<field>: <what>, got <value>"
///   naming the request field ("finger.radius", "finger.file", "finger.core_file",
///   "finger.fixed_plane", "finger.plane_normal", "rigid_body.radius", "rigid_body.axis",
///   "material", "mu", "forces", "approach", "resolution", "max_iterations", "load_steps",
///   "smoothing", "coupled_friction", "limit_surface", "mujoco_force").
void validate(const ContactStudyRequest& request);

/// What the study built: the finger model's description and its Hertz grading.
struct FingerModelInfo {
  /// e.g. "hemisphere R = 10 mm, flat face fixed", "pad (flat: rho1 = … mm, rho2 = … mm)",
  /// "mesh FILE".
  std::string description;
  std::optional<double> hertz_radius;             ///< R of the Hertz reference (sphere, pad), m
  std::optional<double> expected_contact_radius;  ///< a of the mesh grading (sphere, pad), m
  std::optional<double> zone_element_size;        ///< element size in the contact zone (m)
  std::optional<fem::PadContactSite> pad_site;    ///< kPad: the contact site
};

/// The limit surface of one converged sample (fem/friction/friction.hpp): samples over CORs at
/// 0.25–16 contact radii in 8 directions, the least-squares ellipsoid, the pure-torsion point.
struct LimitSurface {
  std::vector<fem::FrictionSample> samples;
  fem::LimitSurfaceEllipsoid ellipsoid;
  fem::PureTorsion pure_torsion;
};

/// One converged sample.
struct ContactStudySample {
  /// Normal force (N): the requested one, or with a prescribed approach the result (Σλ on a
  /// plane; Σλ_i (m_i·d) along the approach direction d against a curved body).
  double force = 0.0;
  fem::PlaneContactResult result;  ///< the contact solve
  double seconds = 0.0;            ///< wall time of the contact solve (s)
  std::optional<fem::FrictionCoupledResult> coupled;  ///< with coupled_friction
  std::optional<LimitSurface> limit_surface;          ///< with limit_surface
  std::optional<HertzReference> hertz;  ///< sphere and pad fingers: Hertz at `force`
};

/// Power-law fits of a sweep: a = c N^γ and τ_max = c' N^{1+γ} (c' = k μ).
struct SweepFits {
  std::optional<PowerLawFit> radius;  ///< contact radius against force; none with a zero a
  std::optional<PowerLawFit> torque;  ///< τ_max against force; none when μ = 0 or a τ = 0
  /// Why a fit is missing ("a single force: no power-law fit", "mu = 0: no torque fit", ...);
  /// empty when both are there.
  std::string reason;
};

/// The power-law fits of samples (forces and patches): none for fewer than 2 samples.
SweepFits fit_sweep(const std::vector<ContactStudySample>& samples, double mu);

/// The MuJoCo condim="4" export at a force of the sweep.
struct MujocoExport {
  double normal_force = 0.0;        ///< f_n (N), the request's mujoco_force
  double torsional_friction = 0.0;  ///< μ_t = τ_max / f_n (m), interpolated along the sweep
  std::string snippet;              ///< `<geom condim="4" friction="μ μ_t 0.0001"/>`
};

/// How a study ended.
enum class ContactStudyStatus {
  kConverged,                  ///< every sample converged
  kContactNotConverged,        ///< a contact solve did not converge (see failure)
  kCoupledFrictionNotConverged,  ///< a friction-coupled torsion did not converge (see failure)
};

/// "converged", "contact_not_converged", "coupled_friction_not_converged".
const char* to_string(ContactStudyStatus status);

/// The sample that stopped the study.
struct ContactStudyFailure {
  double force = 0.0;             ///< the requested force (N); with an approach: 0
  std::optional<double> approach; ///< the prescribed approach (m), if any
  fem::SolveStatus solve_status = fem::SolveStatus::kConverged;  ///< the solve's status
  int iterations = 0;             ///< its iterations
  double residual = 0.0;          ///< its residual
  int updates = 0;                ///< friction-coupled: fixed-point updates
  double slip_change = 0.0;       ///< friction-coupled: the last update's slip change (rad)
  /// e.g. "solver did not converge at F = 0.05 N: status max_iterations, 1 iterations,
  /// residual 0.2".
  std::string message;
};

/// The study's results, returned by value.
struct ContactStudy {
  /// kConverged, or the first non-convergence (then `failure`; samples holds the converged ones
  /// before it, and fits and mujoco are empty).
  ContactStudyStatus status = ContactStudyStatus::kConverged;
  std::optional<ContactStudyFailure> failure;
  FingerModelInfo finger;
  /// The solved mesh (results index its nodes); never null in a returned study.
  std::shared_ptr<const fem::TetMesh> mesh;
  fem::RigidPlane plane;          ///< the finger's contact plane (normal toward the finger)
  fem::RigidSurface rigid_body;   ///< the placed rigid body (a plane: `plane`)
  fem::ElementKind element = fem::ElementKind::kLinearTet;  ///< the element used
  std::vector<ContactStudySample> samples;
  SweepFits fits;
  std::optional<MujocoExport> mujoco;  ///< with mujoco_force
  std::string solver;         ///< "linear condensed active set" or "newton"
  std::string sparse_solver;  ///< the sparse Cholesky (LinearContactSolver::sparse_solver_name)
  std::optional<double> factorization_seconds;  ///< the linear solver's factorization (s)
  double seconds = 0.0;  ///< wall time from model building to the last sample (s)
  bool converged() const { return status == ContactStudyStatus::kConverged; }
};

/// Progress of a running study, reported after the model is built and after each sample.
struct ContactStudyProgress {
  /// False: the model was just built (finger set, no sample yet); true: a sample converged.
  bool sample_done = false;
  const FingerModelInfo* finger = nullptr;  ///< the model (valid during the call)
  std::size_t samples_done = 0;   ///< converged samples so far
  std::size_t sample_count = 0;   ///< samples requested
  double force = 0.0;             ///< the last sample's requested force (N)
  double seconds = 0.0;           ///< wall time since the start (s)
};

/// Runs the study: validates the request, builds the finger model (meshing a surface file with
/// gmsh), places the rigid body, solves every sample and computes the fits and the export.
/// `progress`, when set, is called on the calling thread.
/// @throws StudyInputError (an InvalidInput) for an invalid request (validate) or a model that
///   cannot be built: "finger.file: …" (a file that cannot be read or meshed), "finger.core_file:
///   …", "finger.fixed_plane: …" (gmsh with a fixed plane), "resolution: too fine: …",
///   "rigid_body.axis: the cylinder axis must not be along the contact normal (…)"; InvalidInput
///   from the limit-surface fit. Non-convergence is the returned status, never thrown.
ContactStudy run_contact_study(
    const ContactStudyRequest& request,
    const std::function<void(const ContactStudyProgress&)>& progress = {});

}  // namespace softgrasp::studies
