#pragma once
/// @file
/// The press experiment of a soft fingertip (issue 7 item 3, paper Fig. 7): a tet mesh of
/// nearly incompressible tissue over a fixed (rigid) core pressed by a rigid plane along
/// −pad_normal at a list of forces, solved by the neo-Hookean NewtonContactSolver with the
/// locking-free averaged nodal pressure element (ν = 0.49 by default), reporting per force the
/// contact area, the approach δ (force–displacement), e_z, τ_max, the volume change, the peak
/// pressure, the ring-integrated radial pressure profile with its paraboloid and Hertz fits
/// (pressure_profile.hpp), and the side bulge. Optionally two tissue layers (docs/fem.md "Tissue
/// layers"): a skin over the subcutaneous tissue, the tets of each given by a per-tet layer index
/// such as ThumbModel::tet_layer, solved with NewtonContactSolver(mesh, MaterialField).

#include <functional>
#include <optional>
#include <vector>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/tissue/pressure_profile.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"

namespace softgrasp::fem {

struct TissuePressPoint;

/// Options of press_tissue (SI units).
struct TissuePressOptions {
  /// Normal forces F (N), each > 0 and finite, solved independently from rest in this order.
  std::vector<double> forces = {0.25, 0.5, 1.0, 2.0, 3.5, 5.0, 7.5, 10.0};
  /// One tissue for the whole soft body: E in the 0.07–0.2 MPa Hertz range of human fingertips
  /// (REFERENCES §6), ν = 0.49 (≤ 5 % volume change); 0.499 is accepted.
  /// With `skin`: the subcutaneous tissue (the tets of layer 0).
  ElasticMaterial material{0.1e6, 0.49};
  /// Skin layer: when set, the tets t with tet_layer[t] == 1 are made of it and the others of
  /// `material` (a two-material MaterialField, indices = tet_layer); unset: one tissue. A skin
  /// equal to `material` gives bit-identical results to no skin (copies of one material are the
  /// uniform element, material_field.hpp). kAuto elements go by the larger ν of the two.
  std::optional<ElasticMaterial> skin;
  /// Per tet (#T entries) its layer: 0 subcutaneous, 1 skin, e.g. ThumbModel::tet_layer
  /// (press_tissue(ThumbModel, ...) fills it from the model when empty). Needed when `skin` is
  /// set, and then at least one tet must be 1; ignored without `skin`.
  std::vector<int> tet_layer;
  MaterialModel material_model = MaterialModel::kNeoHookean;
  ElementKind element = ElementKind::kAuto;  ///< kAuto: ANP since ν > 0.45
  double friction_coefficient = 1.0;         ///< μ ≥ 0, for τ_max and e_z only
  /// A force is ramped in ⌈F / load_step_force⌉ equal load steps (N, > 0): large neo-Hookean
  /// loads from rest need several.
  double load_step_force = 0.5;
  /// Start each force from the previous force's converged solution when it is larger (ramped
  /// in ⌈ΔF / load_step_force⌉ steps; retried from rest if that start does not converge);
  /// false: every force from rest (results then independent of the list's order).
  bool warm_start = true;
  int max_iterations = 60;  ///< Newton iterations per load step, ≥ 1
  double tolerance = 1e-9;  ///< force residual relative to F, in (0, 1e-3]
  /// Most rings of the radial pressure profile, ≥ 2; fewer when the patch is less than
  /// 2 × profile_rings node spacings wide (a ring holds several nodes).
  int profile_rings = 8;
  /// Bulge zone: free boundary nodes off the contact within bulge_zone_factor × the patch's
  /// largest contact-node distance of the pressure centre (measured in 3-D), ≥ 1.
  double bulge_zone_factor = 2.0;
  /// Keep every PlaneContactResult (displacements, tractions) in TissuePress::solutions (for
  /// .vtu output); off, only the measures are kept.
  bool keep_solutions = false;
  /// Called after each force with its index and point (progress lines); may be empty.
  std::function<void(std::size_t, const TissuePressPoint&)> progress;
};

/// The measures of one pressed state. Valid only when status is kConverged (0 otherwise).
struct TissuePressPoint {
  double force = 0.0;  ///< prescribed F = Σλ_i (N)
  SolveStatus status = SolveStatus::kMaxIterations;
  int iterations = 0;  ///< Newton iterations, a failed warm-started try included
  double residual = 0.0;  ///< force residual ‖f_int − r_c‖∞ / F of the solve
  ElementKind element = ElementKind::kLinearTet;  ///< the element the solve used
  double approach = 0.0;       ///< δ (m): the plane's advance into the undeformed pad
  double contact_area = 0.0;   ///< projected patch area (m²)
  double contact_radius = 0.0; ///< √(area/π) (m)
  double peak_pressure = 0.0;  ///< max λ_i/A_i (Pa), noisy (REFERENCES §4)
  double max_torque = 0.0;     ///< τ_max = μ Σλ_i|r_i − COP| (N·m)
  double e_z = 0.0;            ///< τ_max/(μF) (m), paper eq. 3
  int contact_nodes = 0;
  double force_balance = 0.0;  ///< |Σλ_i − F| / F
  double volume_change = 0.0;  ///< ΔV = deformed − rest volume (m³), exact tet volumes
  double relative_volume_change = 0.0;  ///< ΔV / V (V the mesh volume)
  /// Radial profile about the COP (radii measured in the plane), rings over the largest
  /// contact-node distance plus half the mean contact-node spacing √(area/#contact nodes),
  /// each ≥ 2 spacings wide; the shape fits use the cumulative force (pressure_profile.hpp).
  /// Empty with < 3 contact nodes.
  PressureProfile profile;
  /// Side bulge (m): the largest outward lateral displacement u_i · e_i of a free boundary node
  /// off the contact in the bulge zone, e_i the unit direction from the pressing axis (through
  /// the COP along the plane normal) to the node's rest position, in the plane. ≤ 0 if none
  /// moves outward.
  double side_bulge = 0.0;
  int side_bulge_node = -1;  ///< the node of side_bulge (−1 if the zone is empty)
  double solve_seconds = 0.0;
};

/// A press experiment, returned by value.
struct TissuePress {
  std::vector<TissuePressPoint> points;  ///< in the order of options.forces
  /// The materials used per tet: one material (index 0 everywhere) without a skin, else
  /// {material, skin} with tet_material = tet_layer.
  MaterialField materials;
  int skin_tets = 0;  ///< tets made of the skin (0 without a skin)
  /// Full solutions, parallel to points, when options.keep_solutions (else empty).
  std::vector<PlaneContactResult> solutions;
  RigidPlane plane;  ///< the pressing plane (point = pad_point, normal m = −pad_normal)
  bool all_converged() const;
};

/// Presses `mesh` (its fixed nodes held: the bone) with the rigid plane tangent at `pad_point`
/// (m) whose outward normal is −pad_normal (pad_normal: the outward surface normal of the pad,
/// any non-zero length), so the plane advances along −pad_normal into the pad. Each force is a
/// NewtonContactSolver solve in ⌈F / load_step_force⌉ load steps from rest, or (warm_start, a
/// larger force than the last converged one) in ⌈ΔF / load_step_force⌉ steps from that
/// solution; a force that does not converge is reported with its status and residual and the
/// sweep goes on.
/// @throws InvalidInput on an empty or non-positive force list, a zero or non-finite pad normal
///   or point, out-of-range options, an invalid skin, a skin with an empty tet_layer or one with
///   no tet of layer 1 ("tissue press: skin: the mesh has no skin layer ..."), a tet_layer whose
///   size is not #T or with an entry other than 0 or 1 (with a skin), or what
///   NewtonContactSolver rejects.
TissuePress press_tissue(const TetMesh& mesh, const Vec3& pad_point, const Vec3& pad_normal,
                         const TissuePressOptions& options = {});

/// press_tissue(thumb.mesh, thumb.pad_point, thumb.pad_normal, options) with options.tet_layer
/// taken from thumb.tet_layer when empty (a thumb made without skin_thickness has every tet 0, so
/// a skin is then rejected).
TissuePress press_tissue(const ThumbModel& thumb, TissuePressOptions options = {});

}  // namespace softgrasp::fem
