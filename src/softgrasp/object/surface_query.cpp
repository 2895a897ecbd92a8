#include "softgrasp/object/surface_query.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "mesh_index.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::object {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// mesh patches: faces within 1° of the point's face are coplanar; creases above 60° end a patch
const double kCoplanarCos = std::cos(1.0 * std::numbers::pi / 180.0);
const double kCreaseCos = std::cos(60.0 * std::numbers::pi / 180.0);

// Exact closest point on the solid box [-h, h] (point and outward normal, signed distance).
ClosestPoint closest_on_box(const Vec3& h, const Vec3& q) {
  ClosestPoint cp;
  if ((q.cwiseAbs().array() <= h.array()).all()) {
    // inside or on the surface: the nearest face (ties to the lowest axis)
    int axis = 0;
    double depth = kInf;
    for (int i = 0; i < 3; ++i) {
      const double d = h(i) - std::abs(q(i));
      if (d < depth) {
        depth = d;
        axis = i;
      }
    }
    const double side = q(axis) >= 0.0 ? 1.0 : -1.0;
    cp.point = q;
    cp.point(axis) = side * h(axis);
    cp.normal = side * Vec3::Unit(axis);
    cp.signed_distance = -depth;
    return cp;
  }
  cp.point = q.cwiseMax(-h).cwiseMin(h);
  const Vec3 d = q - cp.point;
  cp.signed_distance = d.norm();
  cp.normal = d / cp.signed_distance;
  return cp;
}

ClosestPoint closest_on_sphere(double r, const Vec3& q) {
  ClosestPoint cp;
  const double d = q.norm();
  cp.normal = d > 0.0 ? Vec3(q / d) : Vec3::UnitZ();
  cp.point = r * cp.normal;
  cp.signed_distance = d - r;
  return cp;
}

ClosestPoint closest_on_cylinder(double r, double half_height, const Vec3& q) {
  ClosestPoint cp;
  const double rho = q.head<2>().norm();
  const Vec3 u = rho > 0.0 ? Vec3(q.x() / rho, q.y() / rho, 0.0) : Vec3::UnitX();
  const double zside = q.z() >= 0.0 ? 1.0 : -1.0;
  if (rho <= r && std::abs(q.z()) <= half_height) {
    // inside: the nearer of the side and the nearer cap (ties to the side)
    const double to_side = r - rho, to_cap = half_height - std::abs(q.z());
    if (to_side <= to_cap) {
      cp.point = Vec3(r * u.x(), r * u.y(), q.z());
      cp.normal = u;
      cp.signed_distance = -to_side;
    } else {
      cp.point = Vec3(q.x(), q.y(), zside * half_height);
      cp.normal = zside * Vec3::UnitZ();
      cp.signed_distance = -to_cap;
    }
    return cp;
  }
  // outside: project onto disk × interval (convex product)
  const double radial = std::min(rho, r);
  cp.point = Vec3(radial * u.x(), radial * u.y(), std::clamp(q.z(), -half_height, half_height));
  const Vec3 d = q - cp.point;
  cp.signed_distance = d.norm();
  cp.normal = d / cp.signed_distance;
  return cp;
}

// Parameter interval of a ray inside a solid (intersection of convex pieces).
struct Interval {
  double lo = -kInf, hi = kInf;
  void clip(double a, double b) {
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  void slab(double o, double d, double lower, double upper) {
    if (d == 0.0) {
      if (o < lower || o > upper) hi = -kInf;  // empty
      return;
    }
    clip((lower - o) / d, (upper - o) / d);
  }
  // the ray inside {x : |x|² ≤ r²} in a 1-D quadratic a t² + 2 b t + c ≤ 0
  void quadratic(double a, double b, double c) {
    if (a == 0.0) {
      if (c > 0.0) hi = -kInf;
      return;
    }
    const double disc = b * b - a * c;
    if (disc < 0.0) {
      hi = -kInf;
      return;
    }
    const double s = std::sqrt(disc);
    clip((-b - s) / a, (-b + s) / a);
  }
};

std::optional<double> first_hit(const Interval& in) {
  if (in.lo > in.hi || in.hi < 0.0) return std::nullopt;
  return in.lo >= 0.0 ? in.lo : in.hi;
}

Eigen::Index nearest_face(const Object& object, const Vec3& p) {
  return object.mesh_index().closest(p).face;
}

// Orthonormal tangents of n with the project's canonical rule (REFERENCES §1).
void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 a = std::abs(n.x()) >= 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  t1 = n.cross(a).normalized();
  t2 = n.cross(t1);
}

LocalSurface plane(const Vec3& point, const Vec3& normal) {
  LocalSurface s;
  s.kind = LocalSurface::Kind::kPlane;
  s.point = point;
  s.normal = normal;
  s.radius = s.radius_1 = s.radius_2 = kInf;
  return s;
}

LocalSurface primitive_surface(const Primitive& p, const ClosestPoint& at) {
  switch (p.kind) {
    case PrimitiveKind::kBox: {
      Vec3 best = Vec3::UnitX();
      double best_dot = -kInf;
      for (int axis = 0; axis < 3; ++axis) {
        for (double side : {1.0, -1.0}) {
          const Vec3 n = side * Vec3::Unit(axis);
          if (n.dot(at.normal) > best_dot) {
            best_dot = n.dot(at.normal);
            best = n;
          }
        }
      }
      return plane(at.point, best);
    }
    case PrimitiveKind::kSphere: {
      LocalSurface s;
      s.kind = LocalSurface::Kind::kSphere;
      s.point = at.point;
      const double d = at.point.norm();
      s.normal = d > 0.0 ? Vec3(at.point / d) : at.normal;
      s.radius = s.radius_1 = s.radius_2 = p.radius;
      return s;
    }
    case PrimitiveKind::kCylinder: {
      const double rho = at.point.head<2>().norm();
      const Vec3 u = rho > 0.0 ? Vec3(at.point.x() / rho, at.point.y() / rho, 0.0) : Vec3::UnitX();
      const Vec3 cap = (at.point.z() >= 0.0 ? 1.0 : -1.0) * Vec3::UnitZ();
      if (u.dot(at.normal) >= cap.dot(at.normal)) {
        LocalSurface s;
        s.kind = LocalSurface::Kind::kCylinder;
        s.point = at.point;
        s.normal = u;
        s.radius = s.radius_1 = p.radius;
        s.radius_2 = kInf;
        s.axis = Vec3::UnitZ();
        return s;
      }
      return plane(at.point, cap);
    }
  }
  SOFTGRASP_CHECK(false, "unknown primitive kind");
}

// Faces within patch_radius connected to `seed` across edges below the crease angle.
std::vector<Eigen::Index> smooth_patch(const internal::MeshIndex& index, Eigen::Index seed,
                                       const std::vector<Eigen::Index>& within, int extra_rings) {
  std::vector<Eigen::Index> patch{seed};
  const auto contains = [](const std::vector<Eigen::Index>& sorted, Eigen::Index f) {
    return std::binary_search(sorted.begin(), sorted.end(), f);
  };
  std::vector<Eigen::Index> in_patch{seed};  // kept sorted for lookups
  const auto add = [&](Eigen::Index g) {
    in_patch.insert(std::upper_bound(in_patch.begin(), in_patch.end(), g), g);
    patch.push_back(g);
  };
  // flood fill inside the radius
  for (std::size_t i = 0; i < patch.size(); ++i) {
    const Eigen::Index f = patch[i];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Index g = index.neighbour(f, k);
      if (g < 0 || contains(in_patch, g) || !contains(within, g)) continue;
      if (index.face_normal(f).dot(index.face_normal(g)) < kCreaseCos) continue;
      add(g);
    }
  }
  // extra rings regardless of the radius
  for (int ring = 0; ring < extra_rings; ++ring) {
    const std::size_t n = patch.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Index f = patch[i];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Index g = index.neighbour(f, k);
        if (g < 0 || contains(in_patch, g)) continue;
        if (index.face_normal(f).dot(index.face_normal(g)) < kCreaseCos) continue;
        add(g);
      }
    }
  }
  std::sort(patch.begin(), patch.end());
  return patch;
}

LocalSurface mesh_surface(const Object& object, const ClosestPoint& at, double patch_radius) {
  const internal::MeshIndex& index = object.mesh_index();
  const auto within = index.faces_within(at.point, patch_radius);
  std::vector<Eigen::Index> patch = smooth_patch(index, at.face, within, 0);
  const Vec3 n0 = index.face_normal(at.face);
  const bool coplanar = std::all_of(patch.begin(), patch.end(), [&](Eigen::Index f) {
    return index.face_normal(f).dot(n0) >= kCoplanarCos;
  });
  if (coplanar) return plane(at.point, n0);
  for (int rings = 1; patch.size() < 3 && rings <= 2; ++rings) {
    patch = smooth_patch(index, at.face, within, rings);
  }

  // tangent frame of the area-weighted mean normal
  Vec3 n = Vec3::Zero();
  for (const auto f : patch) n += index.face_area(f) * index.face_normal(f);
  n.normalize();
  Vec3 t1, t2;
  tangents(n, t1, t2);

  // n_t = g + K x, unknowns (g1, g2, K11, K12, K22), two rows per face, weight √area
  const auto rows = static_cast<Eigen::Index>(2 * patch.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, 5);
  Eigen::VectorXd b(rows);
  for (std::size_t j = 0; j < patch.size(); ++j) {
    const auto f = patch[j];
    const double w = std::sqrt(index.face_area(f));
    const Vec3 d = index.face_centroid(f) - at.point;
    const double x = d.dot(t1), y = d.dot(t2);
    const Vec3& nf = index.face_normal(f);
    const auto r = static_cast<Eigen::Index>(2 * j);
    A.row(r) << w, 0.0, w * x, w * y, 0.0;
    A.row(r + 1) << 0.0, w, 0.0, w * x, w * y;
    b(r) = w * nf.dot(t1);
    b(r + 1) = w * nf.dot(t2);
  }
  // scale the curvature columns by the patch radius for conditioning
  A.rightCols(3) *= patch_radius;
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
  cod.setThreshold(1e-9);
  Eigen::VectorXd sol = cod.solve(b);
  sol.tail(3) *= patch_radius;
  Eigen::Matrix2d K;
  K << sol(2), sol(3), sol(3), sol(4);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(K);
  // order by |κ| descending: κ1 the most curved
  int i1 = std::abs(eig.eigenvalues()(0)) >= std::abs(eig.eigenvalues()(1)) ? 0 : 1;
  const int i2 = 1 - i1;
  const double k1 = eig.eigenvalues()(i1), k2 = eig.eigenvalues()(i2);
  const auto radius_of = [&](double k) {
    return std::abs(k) * patch_radius < 1e-3 ? kInf : 1.0 / k;
  };
  LocalSurface s;
  s.point = at.point;
  s.normal = (n + sol(0) * t1 + sol(1) * t2).normalized();
  s.radius_1 = radius_of(k1);
  s.radius_2 = radius_of(k2);
  const Eigen::Vector2d v2 = eig.eigenvectors().col(i2);
  Vec3 axis = v2(0) * t1 + v2(1) * t2;
  axis = (axis - axis.dot(s.normal) * s.normal).normalized();
  Eigen::Index big = 0;
  axis.cwiseAbs().maxCoeff(&big);
  if (axis(big) < 0.0) axis = -axis;  // deterministic sign

  const double r1 = s.radius_1, r2 = s.radius_2;
  if (std::isinf(r1)) return plane(at.point, s.normal);
  if (std::isfinite(r2) && r1 * r2 > 0.0 &&
      std::abs(r1 - r2) <= 0.1 * std::max(std::abs(r1), std::abs(r2))) {
    s.kind = LocalSurface::Kind::kSphere;
    s.radius = 2.0 / (k1 + k2);
  } else if (std::isinf(r2) || std::abs(r2) > 20.0 * std::abs(r1)) {
    s.kind = LocalSurface::Kind::kCylinder;
    s.radius = r1;
    s.radius_2 = kInf;
    s.axis = axis;
  } else {
    s.kind = LocalSurface::Kind::kSaddleOrOther;
    s.radius = r1;
    s.axis = axis;
  }
  return s;
}

}  // namespace

ClosestPoint closest_point(const Object& object, const Vec3& query) {
  if (!query.allFinite()) {
    throw InvalidInput(fmt::format("closest_point query: must be finite, got [{}, {}, {}]",
                                   query.x(), query.y(), query.z()));
  }
  if (const auto& p = object.primitive()) {
    ClosestPoint cp;
    switch (p->kind) {
      case PrimitiveKind::kBox:
        cp = closest_on_box(p->half_extents, query);
        break;
      case PrimitiveKind::kSphere:
        cp = closest_on_sphere(p->radius, query);
        break;
      case PrimitiveKind::kCylinder:
        cp = closest_on_cylinder(p->radius, 0.5 * p->height, query);
        break;
    }
    cp.face = nearest_face(object, cp.point);
    return cp;
  }
  const internal::MeshIndex& index = object.mesh_index();
  const internal::TriangleHit hit = index.closest(query);
  const Vec3 pseudo = index.feature_normal(hit);
  const Vec3 d = query - hit.point;
  const double distance = std::sqrt(hit.squared_distance);
  const double sign = d.dot(pseudo) >= 0.0 ? 1.0 : -1.0;
  ClosestPoint cp;
  cp.point = hit.point;
  cp.face = hit.face;
  cp.signed_distance = sign * distance;
  cp.normal = distance > 1e-12 * index.size() ? Vec3(sign * d / distance) : pseudo;
  return cp;
}

std::optional<double> ray_cast(const Object& object, const Vec3& origin, const Vec3& direction) {
  if (!origin.allFinite()) {
    throw InvalidInput(fmt::format("ray_cast origin: must be finite, got [{}, {}, {}]", origin.x(),
                                   origin.y(), origin.z()));
  }
  if (!direction.allFinite() || std::abs(direction.norm() - 1.0) > 1e-6) {
    throw InvalidInput(fmt::format("ray_cast direction: must be a unit vector, got [{}, {}, {}]",
                                   direction.x(), direction.y(), direction.z()));
  }
  if (const auto& p = object.primitive()) {
    Interval in;
    switch (p->kind) {
      case PrimitiveKind::kBox:
        for (int i = 0; i < 3; ++i) {
          in.slab(origin(i), direction(i), -p->half_extents(i), p->half_extents(i));
        }
        break;
      case PrimitiveKind::kSphere:
        in.quadratic(1.0, origin.dot(direction), origin.squaredNorm() - p->radius * p->radius);
        break;
      case PrimitiveKind::kCylinder:
        in.quadratic(direction.head<2>().squaredNorm(), origin.head<2>().dot(direction.head<2>()),
                     origin.head<2>().squaredNorm() - p->radius * p->radius);
        in.slab(origin.z(), direction.z(), -0.5 * p->height, 0.5 * p->height);
        break;
    }
    return first_hit(in);
  }
  const auto hit = object.mesh_index().ray_cast(origin, direction);
  if (!hit) return std::nullopt;
  return hit->first;
}

const char* to_string(LocalSurface::Kind kind) {
  switch (kind) {
    case LocalSurface::Kind::kPlane:
      return "plane";
    case LocalSurface::Kind::kSphere:
      return "sphere";
    case LocalSurface::Kind::kCylinder:
      return "cylinder";
    case LocalSurface::Kind::kSaddleOrOther:
      return "saddle_or_other";
  }
  return "unknown";
}

LocalSurface local_surface(const Object& object, const ClosestPoint& at, double patch_radius) {
  if (!std::isfinite(patch_radius) || !(patch_radius > 0.0)) {
    throw InvalidInput(fmt::format("local_surface patch_radius: must be finite and > 0 (m), got {}",
                                   patch_radius));
  }
  if (at.face < 0 || at.face >= object.mesh().num_faces()) {
    throw InvalidInput(fmt::format("local_surface face: must be in [0, {}) for object {}, got {}",
                                   object.mesh().num_faces(), object.name(), at.face));
  }
  if (!at.point.allFinite() || !at.normal.allFinite()) {
    throw InvalidInput("local_surface: point and normal must be finite");
  }
  if (const auto& p = object.primitive()) return primitive_surface(*p, at);
  return mesh_surface(object, at, patch_radius);
}

}  // namespace softgrasp::object
