#pragma once
/// @file
/// Rigid bodies the fingertip is pressed on, given by their signed distance: a plane, a sphere
/// and a cylinder (issue 3 item 4, the paper's "planar contacts only" limitation lifted). Each
/// surface is convex toward the finger, so its signed distance φ is a convex function of the
/// point and its tangent-plane linearisation never over-estimates the gap (the basis of the
/// curved-contact solve in LinearContactSolver::solve(const RigidSurface&, ...)).

#include <optional>
#include <string>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"

namespace softgrasp::fem {

/// The kind of rigid body.
enum class RigidSurfaceShape {
  kPlane,     ///< {x : m·(x − point) = 0}, body on the side −m
  kSphere,    ///< ball of `radius` about `point`
  kCylinder,  ///< infinite solid cylinder of `radius` about the line through `point` along `axis`
};

/// "plane", "sphere", "cylinder".
const char* to_string(RigidSurfaceShape shape);

/// A rigid body at zero approach. Build it with the named constructors; the solver translates it
/// by δ d (d the approach direction) toward the finger. Normals are the rigid surface's outward
/// normals, pointing from the object toward the finger (= −n of REFERENCES §1).
struct RigidSurface {
  RigidSurfaceShape shape = RigidSurfaceShape::kPlane;
  /// plane: a point of the plane; sphere: the centre; cylinder: a point of the axis (m)
  Vec3 point = Vec3::Zero();
  /// plane: the outward normal m; cylinder: the axis direction; unused for a sphere. Any
  /// non-zero length (normalised on use).
  Vec3 direction = Vec3::UnitZ();
  double radius = 0.0;  ///< sphere / cylinder radius (m), > 0; unused for a plane

  /// The plane of a RigidPlane (same point and outward normal).
  static RigidSurface plane(const RigidPlane& plane);
  /// A rigid ball of radius R (m) about `centre`.
  static RigidSurface sphere(const Vec3& centre, double radius);
  /// A rigid infinite cylinder of radius R (m) about the line through `point_on_axis` along
  /// `axis`.
  static RigidSurface cylinder(const Vec3& point_on_axis, const Vec3& axis, double radius);
};

/// Validates a surface: finite point and direction, non-zero direction where it is used, radius
/// finite and > 0 for a sphere or cylinder.
/// @throws InvalidInput "<where>: ..." naming the field and value.
void validate(const RigidSurface& surface, const std::string& where = "RigidSurface");

/// The closest point of a surface (at zero approach) to a point x.
struct SurfacePoint {
  /// φ(x): distance from x to the surface, positive outside the rigid body (m)
  double signed_distance = 0.0;
  Vec3 point = Vec3::Zero();    ///< the closest surface point (m)
  Vec3 normal = Vec3::UnitZ();  ///< unit outward normal there, = ∇φ(x)
};

/// φ(x), its gradient and the closest point. For a point on the sphere's centre (or on the
/// cylinder's axis) the normal is undefined and `fallback_normal` (normalised) is used.
/// Assumes a validated surface.
SurfacePoint closest_surface_point(const RigidSurface& surface, const Vec3& x,
                                   const Vec3& fallback_normal = Vec3::UnitZ());

/// The approach δ (m) at which the body, moved by δ d (d unit), first reaches the point x: the
/// body holds x for δ in [δ_lo, δ_hi] (φ(x − δ d) ≤ 0, φ convex); returns δ_lo (negative when x
/// is inside at δ = 0) when δ_hi > 0, else +∞: advancing along +d never reaches x (a plane with
/// m·d ≤ 0, a ball or cylinder whose swept volume misses x or that moves away from it). Assumes
/// a validated surface.
double touch_approach(const RigidSurface& surface, const Vec3& d, const Vec3& x);

/// Options of a contact solve against a RigidSurface.
struct SurfaceContactOptions {
  /// F (N), > 0: the prescribed force along the approach direction, F = Σλ_i (m_i·d) (the
  /// force that does work on δ); Σλ_i is reported as ContactPatch::normal_force. Unused when
  /// `approach` is set.
  double normal_force = 1.0;
  double friction_coefficient = 1.0;  ///< μ ≥ 0, for τ_max and e_z only
  /// d: the rigid body moves by δ d, toward the finger; any non-zero length (normalised).
  Vec3 approach_direction = Vec3::UnitZ();
  int max_iterations = 50;      ///< active set iterations per linearisation, ≥ 1
  int max_linearizations = 30;  ///< updates of the contact normals and gap linearisation, ≥ 1
  /// Convergence of the geometry, in (0, 1e-3]: contact normals settled to this (rad) and the
  /// true gap of contact nodes below this times |δ|.
  double geometry_tolerance = 1e-10;
  /// Prescribed approach instead of prescribed force: the body is moved by this δ (m) along d
  /// and F = Σλ_i (m_i·d) is the result (`normal_force` unused). Must be finite and exceed the
  /// first touch, min_i touch_approach(X_i) over the free boundary nodes (otherwise the body
  /// does not reach the finger). Unset: the force is prescribed.
  std::optional<double> approach;
};

}  // namespace softgrasp::fem
