#pragma once
/// @file
/// What contact detection asks of an object's surface: the signed closest point, ray casts and
/// the local surface type (plane, sphere, cylinder) that the FEM contact needs. All quantities in
/// the object frame, SI units.

#include <optional>

#include "softgrasp/core/types.hpp"
#include "softgrasp/object/object.hpp"

namespace softgrasp::object {

/// The surface point nearest to a query.
struct ClosestPoint {
  Vec3 point = Vec3::Zero();     ///< on the surface (m)
  Vec3 normal = Vec3::UnitZ();   ///< outward unit normal there (see closest_point)
  Eigen::Index face = -1;        ///< face of object.mesh() nearest to `point`
  double signed_distance = 0.0;  ///< |query − point|, > 0 outside, < 0 inside (m)
};

/// The nearest surface point to `query` (object frame, m).
///
/// Primitives are exact: box (faces, edges, corners), sphere, finite cylinder with caps.
/// Meshes use an AABB tree (microseconds for 10k faces); the sign comes from the angle-weighted
/// pseudo-normal of the nearest feature (face, edge or vertex; Bærentzen & Aanæs 2005), which is
/// exact for closed, consistently oriented meshes. `normal` is ±(query − point)/|query − point|,
/// the gradient of the signed distance (equal to the face normal on a face region), and the
/// feature's (pseudo-)normal when the query lies on the surface (|distance| ≤ 1e-12 of the size).
/// Deterministic: ties go to the lowest face index; a query at a sphere's centre gets +z.
/// @throws InvalidInput "closest_point query: must be finite, got [...]".
ClosestPoint closest_point(const Object& object, const Vec3& query);

/// Distance t ≥ 0 to the first surface point origin + t·direction (m), or nullopt when the ray
/// misses; from inside the object, the exit point. Exact for primitives.
/// @param direction unit vector (|norm − 1| ≤ 1e-6).
/// @throws InvalidInput on a non-finite origin or a non-unit direction.
std::optional<double> ray_cast(const Object& object, const Vec3& origin, const Vec3& direction);

/// The object's surface near a point, as the FEM contact sees it.
struct LocalSurface {
  enum class Kind { kPlane, kSphere, kCylinder, kSaddleOrOther };
  Kind kind = Kind::kPlane;
  Vec3 point = Vec3::Zero();    ///< the closest point (m)
  Vec3 normal = Vec3::UnitZ();  ///< outward unit normal
  /// Sphere / cylinder radius (m); +inf for a plane; radius_1 for kSaddleOrOther. Negative for a
  /// concave surface (curving toward the outward normal).
  double radius = 0.0;
  /// Unit cylinder axis; for kSaddleOrOther the principal direction of radius_2; zero otherwise.
  Vec3 axis = Vec3::Zero();
  /// Principal radii (m), |radius_1| ≤ |radius_2|, +inf for a flat direction; signed like radius.
  double radius_1 = 0.0;
  double radius_2 = 0.0;
};

/// "plane", "sphere", "cylinder" or "saddle_or_other".
const char* to_string(LocalSurface::Kind kind);

/// The local surface at `at` (a result of closest_point on the same object).
///
/// Primitives are exact: a box face is a plane; at a box edge or corner the face whose normal is
/// closest to `at.normal` is reported (ties: +x, −x, +y, −y, +z, −z); sphere → sphere; cylinder
/// side → cylinder (axis z), caps → plane (rim: the one whose normal is closer to `at.normal`).
/// `patch_radius` is then unused.
///
/// Meshes: the patch is the faces within `patch_radius` of `at.point` that are connected to
/// `at.face` across edges whose dihedral angle is below 60° (creases bound the patch). If every
/// patch face's normal is within 1° of `at.face`'s, the surface is a plane. Otherwise the shape
/// operator K (2×2, convex positive) is fitted by area-weighted least squares to the faces'
/// normals, n_t(x) = g + K x, with x the face centroid in the tangent plane of the mean normal
/// (grown by one face ring, twice at most, when the patch has fewer than 3 faces; minimum-norm
/// solution when it is still rank-deficient). Principal radii 1/κ with |κ|·patch_radius < 1e-3
/// counted flat (+inf). Classified as sphere when both radii agree within 10 % (radius = mean
/// curvature radius 2/(κ1 + κ2)), cylinder when |radius_2| > 20 |radius_1| (radius_2 reported
/// +inf), plane when both are flat, else kSaddleOrOther. The normal is the fitted one at the
/// point. patch_radius should span several faces; below one face a curved mesh reads as planar.
/// @param patch_radius finite and > 0 (m).
/// @throws InvalidInput on a bad patch_radius or a face index not in the object's mesh.
LocalSurface local_surface(const Object& object, const ClosestPoint& at, double patch_radius);

}  // namespace softgrasp::object
