#include "softgrasp/fem/contact/rigid_surface.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

const char* to_string(RigidSurfaceShape shape) {
  switch (shape) {
    case RigidSurfaceShape::kPlane:
      return "plane";
    case RigidSurfaceShape::kSphere:
      return "sphere";
    case RigidSurfaceShape::kCylinder:
      return "cylinder";
  }
  return "unknown";
}

RigidSurface RigidSurface::plane(const RigidPlane& plane) {
  RigidSurface s;
  s.shape = RigidSurfaceShape::kPlane;
  s.point = plane.point;
  s.direction = plane.normal;
  return s;
}

RigidSurface RigidSurface::sphere(const Vec3& centre, double radius) {
  RigidSurface s;
  s.shape = RigidSurfaceShape::kSphere;
  s.point = centre;
  s.radius = radius;
  return s;
}

RigidSurface RigidSurface::cylinder(const Vec3& point_on_axis, const Vec3& axis, double radius) {
  RigidSurface s;
  s.shape = RigidSurfaceShape::kCylinder;
  s.point = point_on_axis;
  s.direction = axis;
  s.radius = radius;
  return s;
}

void validate(const RigidSurface& s, const std::string& where) {
  if (!s.point.allFinite()) {
    throw InvalidInput(fmt::format("{}.point: must be finite, got ({}, {}, {})", where, s.point.x(),
                                   s.point.y(), s.point.z()));
  }
  if (s.shape != RigidSurfaceShape::kSphere &&
      (!s.direction.allFinite() || !(s.direction.norm() > 0.0))) {
    throw InvalidInput(
        fmt::format("{}.direction: the {} {} must be finite and non-zero, got ({}, {}, {})", where,
                    to_string(s.shape), s.shape == RigidSurfaceShape::kPlane ? "normal" : "axis",
                    s.direction.x(), s.direction.y(), s.direction.z()));
  }
  if (s.shape != RigidSurfaceShape::kPlane && (!std::isfinite(s.radius) || !(s.radius > 0.0))) {
    throw InvalidInput(fmt::format("{}.radius: the {} radius must be > 0 (m), got {}", where,
                                   to_string(s.shape), s.radius));
  }
}

SurfacePoint closest_surface_point(const RigidSurface& s, const Vec3& x,
                                   const Vec3& fallback_normal) {
  SurfacePoint p;
  switch (s.shape) {
    case RigidSurfaceShape::kPlane: {
      p.normal = s.direction.normalized();
      p.signed_distance = p.normal.dot(x - s.point);
      p.point = x - p.signed_distance * p.normal;
      return p;
    }
    case RigidSurfaceShape::kSphere:
    case RigidSurfaceShape::kCylinder: {
      // radial vector from the centre (sphere) or from the axis (cylinder)
      Vec3 radial = x - s.point;
      Vec3 foot = s.point;
      if (s.shape == RigidSurfaceShape::kCylinder) {
        const Vec3 axis = s.direction.normalized();
        foot += axis.dot(radial) * axis;
        radial -= axis.dot(radial) * axis;
      }
      const double rho = radial.norm();
      p.normal = rho > 0.0 ? Vec3(radial / rho) : Vec3(fallback_normal.normalized());
      p.signed_distance = rho - s.radius;
      p.point = foot + s.radius * p.normal;
      return p;
    }
  }
  return p;
}

double touch_approach(const RigidSurface& s, const Vec3& d, const Vec3& x) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  if (s.shape == RigidSurfaceShape::kPlane) {
    // φ(x − δ d) = φ(x) − δ (m·d)
    const Vec3 m = s.direction.normalized();
    const double c = m.dot(d);
    return c > 0.0 ? m.dot(x - s.point) / c : kNever;
  }
  // |r − δ e| = R with r, e the parts of x − centre and d across the axis (all of them for a
  // ball): δ² |e|² − 2 δ r·e + |r|² − R² = 0, the smaller root
  Vec3 r = x - s.point;
  Vec3 e = d;
  if (s.shape == RigidSurfaceShape::kCylinder) {
    const Vec3 a = s.direction.normalized();
    r -= a.dot(r) * a;
    e -= a.dot(e) * a;
  }
  const double ee = e.squaredNorm();
  if (!(ee > 0.0)) return kNever;
  const double b = r.dot(e);
  const double disc = b * b - ee * (r.squaredNorm() - s.radius * s.radius);
  if (disc < 0.0) return kNever;
  // inside for δ in [lo, hi]; hi ≤ 0: x lies behind the body, which moves away from it
  const double root = std::sqrt(disc);
  if (!(b + root > 0.0)) return kNever;
  return (b - root) / ee;
}

}  // namespace softgrasp::fem
