#pragma once
/// @file
/// Parametric robot fingertip pad (issue 3 `pad`, paper Fig. 2): a soft layer of given thickness
/// over a rigid core, like the distal link of the DLR hand, meshed without an external mesher and
/// graded toward a chosen contact location (`flat`, `intermediate`, `round`).
///
/// Geometry (finger frame: x along the finger toward the tip, y across, z out of the back of
/// the finger; the pad faces −z). The outer surface is a patch of the ellipsoid
/// (x/A)² + (y/B)² + (z/C)² = 1, parametrised by
/// S(α, β) = (A sin α cos β, B sin β, −C cos α cos β), α ∈ [−base_angle, tip_angle],
/// β ∈ [−side_angle, side_angle]; α = 0 is the middle of the pad (normal −z, the flattest
/// point), α = 90° the tip (normal +x, the most curved). The rigid core is the ellipsoid with
/// semi-axes (A−h, B−h, C−h) in the same parametrisation; its nodes are fixed. The side and end
/// walls of the layer are free. With the defaults (A, B, C, h) = (24, 11, 8, 4) mm the local
/// radii of curvature at the three locations (y = 0, normal tilted by θ from −z toward +x) are
///
/// | location | θ | along the finger ρ₁ | across ρ₂ | √(ρ₁ρ₂) |
/// |---|---|---|---|---|
/// | flat | 0° | 72.0 mm | 15.1 mm | 33.0 mm |
/// | intermediate | 35° | 10.4 mm | 7.94 mm | 9.09 mm |
/// | round | 65° | 3.46 mm | 5.50 mm | 4.36 mm |
///
/// (with D = √(A² sin²θ + C² cos²θ): ρ₁ = A²C²/D³, ρ₂ = B²/D; pad_contact_site returns them for
/// any options.)

#include <string>

#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// The three contact locations of paper Fig. 2, in the order of increasing local curvature.
enum class PadLocation { kFlat, kIntermediate, kRound };

/// "flat", "intermediate", "round".
const char* to_string(PadLocation location);
/// Inverse of to_string. @throws InvalidInput naming the accepted values.
PadLocation parse_pad_location(const std::string& name);

/// Dimensions and mesh grading of the pad (SI units).
struct PadFingertipOptions {
  double length = 0.024;      ///< A (m): semi-axis along the finger, pad centre to tip, > 0
  double half_width = 0.011;  ///< B (m): semi-axis across the finger, > 0
  double depth = 0.008;       ///< C (m): semi-axis normal to the pad, > 0
  double thickness = 0.004;   ///< h (m): soft layer thickness, in (0, min(A, B, C))
  double base_angle = 50.0;   ///< pad extent toward the finger's base, α_min = −base_angle (deg)
  double tip_angle = 110.0;   ///< pad extent over the tip, α_max (deg), in (90, 150)
  double side_angle = 60.0;   ///< pad extent across, |β| ≤ side_angle (deg), in (0, 80)
  /// Tilt θ (deg) of the outward normal from −z toward +x at each location.
  double flat_angle = 0.0;
  double intermediate_angle = 35.0;
  double round_angle = 65.0;

  PadLocation location = PadLocation::kFlat;  ///< where the mesh is graded
  /// Expected contact radius a (m) at the location; sets the element size there. 0: the Hertz
  /// estimate for `expected_force`, `material` and the location's radius √(ρ₁ρ₂).
  double contact_radius = 0.0;
  double expected_force = 1.0;           ///< F (N) for the Hertz estimate, > 0
  ElasticMaterial material{0.8e6, 0.3};  ///< for the estimate only; the paper's pad: 0.8 MPa
  /// Longest tet edge in the contact zone ≤ a / elements_across_contact, in [1, 200].
  double elements_across_contact = 5.0;
  /// The contact zone is the ball of radius fine_zone_factor·a about the contact point, ≥ 1.
  double fine_zone_factor = 1.6;
  double growth = 0.35;           ///< target edge growth per metre beyond the zone, > 0
  double max_element_size = 0.0;  ///< largest edge (m); 0 means h (the layer thickness)
};

/// A contact location on the pad's outer surface (undeformed, finger frame).
struct PadContactSite {
  PadLocation location = PadLocation::kFlat;
  double angle = 0.0;             ///< θ (rad), the normal's tilt from −z toward +x
  Vec3 point = Vec3::Zero();      ///< contact point on the outer surface (m)
  Vec3 normal = -Vec3::UnitZ();   ///< outward unit surface normal at the point
  double radius_along = 0.0;      ///< ρ₁ (m): principal radius in the x–z plane
  double radius_across = 0.0;     ///< ρ₂ (m): principal radius along y
  double effective_radius = 0.0;  ///< √(ρ₁ρ₂) (m), Hertz's equivalent radius
  /// The rigid plane tangent at the point, outward normal m = −normal (toward the finger),
  /// ready for LinearContactSolver::solve.
  RigidPlane plane;
};

/// The contact site of a named location.
/// @throws InvalidInput on out-of-range options (as make_pad_fingertip).
PadContactSite pad_contact_site(const PadFingertipOptions& options, PadLocation location);

/// Meshes the pad deterministically: a Kuhn lattice of the reference box
/// (arc length along α at β = 0) × (B β) × (thickness fraction), refined by conforming
/// newest-vertex bisection until every tet's longest edge is below
/// min(h_max, a/n + growth · max(0, |x − p| − fine_zone_factor·a)), p the contact point of
/// `options.location`, then mapped onto the layer. Core nodes (thickness fraction 0) are fixed.
/// @throws InvalidInput on out-of-range options.
TetMesh make_pad_fingertip(const PadFingertipOptions& options = {});

}  // namespace softgrasp::fem
