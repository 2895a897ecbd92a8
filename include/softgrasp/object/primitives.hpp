#pragma once
/// @file
/// Box, sphere and cylinder primitives in their own frame (centred at the origin, SI units), and
/// their tessellation into closed, outward-oriented triangle meshes.

#include "softgrasp/core/types.hpp"
#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::object {

/// The primitive shapes with exact geometry.
enum class PrimitiveKind { kBox, kSphere, kCylinder };

/// "box", "sphere" or "cylinder".
const char* to_string(PrimitiveKind kind);

/// A validated primitive, centred at the origin of its frame. Build with the named constructors.
/// `half_extents` is the half size of the bounding box for every kind; `radius` is 0 for boxes;
/// `height` is 0 for boxes and spheres.
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kBox;
  Vec3 half_extents = Vec3::Zero();  ///< half edge lengths along x, y, z (m)
  double radius = 0.0;               ///< sphere / cylinder radius (m)
  double height = 0.0;               ///< cylinder length along z, centred at the origin (m)

  /// A box with full edge lengths `size` (m, each finite and > 0) along x, y, z.
  /// @throws InvalidInput "box size.<axis>: must be finite and > 0 (m), got <value>".
  static Primitive box(const Vec3& size);
  /// A sphere of radius `radius` (m, finite and > 0).
  static Primitive sphere(double radius);
  /// A cylinder of radius `radius` and length `height` along z (m, both finite and > 0).
  static Primitive cylinder(double radius, double height);
};

/// A closed, outward-oriented (counter-clockwise seen from outside) triangle mesh of `primitive`,
/// with every vertex on the exact surface. Box: 8 vertices, 12 faces (`segments` unused).
/// Sphere: `segments` meridians and ceil(segments/2) latitude bands (UV sphere, poles on ±z).
/// Cylinder: `segments` around z; caps fanned from their centres; the side split into rows about
/// as tall as the side faces are wide. Deterministic.
/// @param segments ≥ 3 (and ≤ 4096).
/// @throws InvalidInput "tessellate segments: must be in [3, 4096], got <value>".
TriangleMesh tessellate(const Primitive& primitive, int segments = 48);

}  // namespace softgrasp::object
