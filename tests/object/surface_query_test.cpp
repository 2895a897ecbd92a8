#include "softgrasp/object/surface_query.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {
namespace {

using ::testing::HasSubstr;
using Kind = LocalSurface::Kind;
constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Independent point–triangle distance: projection inside the triangle, else the nearest edge.
double brute_distance(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 p = q - n.dot(q - a) * n;
  const auto inside_edge = [&](const Vec3& u, const Vec3& v) {
    return (v - u).cross(p - u).dot(n) >= 0;
  };
  if (inside_edge(a, b) && inside_edge(b, c) && inside_edge(c, a)) return (q - p).norm();
  const auto segment = [&](const Vec3& u, const Vec3& v) {
    const double t = std::clamp((q - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (q - (u + t * (v - u))).norm();
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

double brute_mesh_distance(const TriangleMesh& mesh, const Vec3& q) {
  double best = kInf;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    best = std::min(best, brute_distance(q, mesh.vertices().row(mesh.faces()(f, 0)).transpose(),
                                         mesh.vertices().row(mesh.faces()(f, 1)).transpose(),
                                         mesh.vertices().row(mesh.faces()(f, 2)).transpose()));
  }
  return best;
}

// inside test for a convex closed mesh: behind every face plane
bool inside_convex(const TriangleMesh& mesh, const Vec3& q) {
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    if (mesh.face_normal(f).dot(q - mesh.vertices().row(mesh.faces()(f, 0)).transpose()) > 0)
      return false;
  }
  return true;
}

Vec3 random_point(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Vec3(u(rng), u(rng), u(rng));
}

TEST(ClosestPoint, MeshMatchesBruteForceAndConvexSign) {
  const Object sphere("ball", tessellate(Primitive::sphere(0.05), 24));
  const Object box("crate", tessellate(Primitive::box(Vec3(0.02, 0.06, 0.04))));
  std::mt19937 rng(42);
  for (const Object* object : {&sphere, &box}) {
    for (int i = 0; i < 300; ++i) {
      const Vec3 q = random_point(rng, 0.08);
      const auto cp = closest_point(*object, q);
      const double brute = brute_mesh_distance(object->mesh(), q);
      // both are exact up to rounding of O(1e-17 m) per operation
      EXPECT_NEAR(std::abs(cp.signed_distance), brute, 1e-14);
      EXPECT_NEAR((q - cp.point).norm(), brute, 1e-14);
      EXPECT_EQ(cp.signed_distance < 0, inside_convex(object->mesh(), q)) << q.transpose();
      EXPECT_NEAR(cp.normal.norm(), 1.0, 1e-14);
      // the normal is the signed-distance gradient: point + d·normal = query
      EXPECT_LT((cp.point + cp.signed_distance * cp.normal - q).norm(), 1e-14);
      EXPECT_NEAR(
          brute_distance(
              cp.point,
              object->mesh().vertices().row(object->mesh().faces()(cp.face, 0)).transpose(),
              object->mesh().vertices().row(object->mesh().faces()(cp.face, 1)).transpose(),
              object->mesh().vertices().row(object->mesh().faces()(cp.face, 2)).transpose()),
          0.0, 1e-14);
    }
  }
}

TEST(ClosestPoint, NonConvexMeshSign) {
  // two disjoint boxes: inside iff inside one of them
  const auto a = tessellate(Primitive::box(Vec3(0.02, 0.02, 0.02)));
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = Vec3(0.03, 0.0, 0.0);
  const auto b = a.transformed(shift);
  PointMatrix v(16, 3);
  v << a.vertices(), b.vertices();
  FaceMatrix f(24, 3);
  f << a.faces(), (b.faces().array() + 8).matrix();
  const Object pair("pair", TriangleMesh(v, f));
  std::mt19937 rng(3);
  for (int i = 0; i < 300; ++i) {
    const Vec3 q = random_point(rng, 0.04) + Vec3(0.015, 0, 0);
    const bool inside = inside_convex(a, q) || inside_convex(b, q);
    const auto cp = closest_point(pair, q);
    EXPECT_EQ(cp.signed_distance < 0, inside) << q.transpose();
    EXPECT_NEAR(std::abs(cp.signed_distance), brute_mesh_distance(pair.mesh(), q), 1e-14);
  }
}

TEST(ClosestPoint, BoxPrimitiveExactAndAgreesWithMesh) {
  const auto p = Primitive::box(Vec3(0.04, 0.02, 0.06));
  const auto exact = Object::from_primitive("box", p);
  const Object mesh("box mesh", tessellate(p));
  // face, edge and corner regions by hand
  auto cp = closest_point(exact, Vec3(0.05, 0.0, 0.0));
  EXPECT_EQ(cp.point, Vec3(0.02, 0.0, 0.0));
  EXPECT_EQ(cp.normal, Vec3::UnitX());
  EXPECT_DOUBLE_EQ(cp.signed_distance, 0.03);
  cp = closest_point(exact, Vec3(0.05, 0.05, 0.0));  // edge: diagonal normal
  EXPECT_EQ(cp.point, Vec3(0.02, 0.01, 0.0));
  EXPECT_LT((cp.normal - Vec3(0.03, 0.04, 0).normalized()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(cp.signed_distance, 0.05);
  cp = closest_point(exact, Vec3(0.0, 0.005, 0.0));  // inside: nearest face +y at depth 0.005
  EXPECT_EQ(cp.normal, Vec3::UnitY());
  EXPECT_DOUBLE_EQ(cp.signed_distance, -0.005);
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 q = random_point(rng, 0.06);
    const auto e = closest_point(exact, q), m = closest_point(mesh, q);
    // the mesh is the box: same distance, point and normal to rounding
    EXPECT_NEAR(e.signed_distance, m.signed_distance, 1e-14);
    EXPECT_LT((e.point - m.point).norm(), 1e-14);
    EXPECT_LT((e.normal - m.normal).norm(), 1e-9);
  }
}

TEST(ClosestPoint, SphereAndCylinderPrimitives) {
  const auto sphere = Object::from_primitive("ball", Primitive::sphere(0.05));
  auto cp = closest_point(sphere, Vec3(0, 0.03, 0.04) * 2.0);
  EXPECT_LT((cp.point - Vec3(0, 0.03, 0.04)).norm(), 1e-16);
  EXPECT_DOUBLE_EQ(cp.signed_distance, 0.05);
  cp = closest_point(sphere, Vec3::Zero());
  EXPECT_EQ(cp.normal, Vec3::UnitZ());
  EXPECT_DOUBLE_EQ(cp.signed_distance, -0.05);

  const double r = 0.02, h = 0.1;
  const auto cyl = Object::from_primitive("can", Primitive::cylinder(r, h));
  cp = closest_point(cyl, Vec3(0.05, 0, 0.01));  // side
  EXPECT_LT((cp.point - Vec3(0.02, 0, 0.01)).norm(), 1e-17);
  EXPECT_DOUBLE_EQ(cp.signed_distance, 0.03);
  cp = closest_point(cyl, Vec3(0.005, 0, 0.08));  // above the cap
  EXPECT_EQ(cp.normal, Vec3::UnitZ());
  EXPECT_DOUBLE_EQ(cp.signed_distance, 0.03);
  cp = closest_point(cyl, Vec3(0.05, 0, 0.09));  // rim region: distance to the rim circle
  EXPECT_DOUBLE_EQ(cp.signed_distance, std::hypot(0.03, 0.04));
  cp = closest_point(cyl, Vec3(0.0, 0.015, 0.0));  // inside, nearer the side
  EXPECT_EQ(cp.normal, Vec3::UnitY());
  EXPECT_DOUBLE_EQ(cp.signed_distance, -0.005);
  cp = closest_point(cyl, Vec3(0.0, 0.0, -0.045));  // inside, nearer the bottom cap
  EXPECT_EQ(cp.normal, -Vec3::UnitZ());
  EXPECT_NEAR(cp.signed_distance, -0.005, 1e-17);

  // against a fine tessellation: the inscribed mesh is within the sagitta r(1 − cos(π/n))
  const int n = 256;
  const Object fine("fine", tessellate(Primitive::cylinder(r, h), n));
  const Object fine_sphere("fine ball", tessellate(Primitive::sphere(0.05), n));
  std::mt19937 rng(9);
  for (int i = 0; i < 200; ++i) {
    const Vec3 q = random_point(rng, 0.08);
    EXPECT_NEAR(closest_point(cyl, q).signed_distance, closest_point(fine, q).signed_distance,
                r * (1 - std::cos(kPi / n)) + 1e-15);
    // the UV sphere's worst face is at the equator, sagitta ≤ R(1 − cos(π/n))·2 (two directions)
    EXPECT_NEAR(closest_point(sphere, q).signed_distance,
                closest_point(fine_sphere, q).signed_distance, 2 * 0.05 * (1 - std::cos(kPi / n)));
  }
}

TEST(ClosestPoint, LargeMeshIsDeterministic) {
  const Object big("big", tessellate(Primitive::sphere(0.05), 100));  // 9,800 faces
  ASSERT_GT(big.mesh().num_faces(), 9000);
  std::mt19937 rng(1);
  for (int i = 0; i < 50; ++i) {
    const Vec3 q = random_point(rng, 0.1);
    const auto a = closest_point(big, q), b = closest_point(big, q);
    EXPECT_EQ(a.point, b.point);
    EXPECT_EQ(a.face, b.face);
    EXPECT_EQ(a.signed_distance, b.signed_distance);
  }
  EXPECT_THROW(closest_point(big, Vec3(0, std::nan(""), 0)), InvalidInput);
}

TEST(RayCast, PrimitivesAndMeshes) {
  const auto p = Primitive::box(Vec3(0.04, 0.02, 0.06));
  const auto box = Object::from_primitive("box", p);
  const Object box_mesh("box mesh", tessellate(p));
  EXPECT_DOUBLE_EQ(*ray_cast(box, Vec3(0.1, 0, 0), -Vec3::UnitX()), 0.08);
  EXPECT_DOUBLE_EQ(*ray_cast(box, Vec3::Zero(), Vec3::UnitZ()), 0.03);  // from inside: exit
  EXPECT_FALSE(ray_cast(box, Vec3(0.1, 0, 0), Vec3::UnitX()).has_value());
  EXPECT_FALSE(ray_cast(box, Vec3(0.1, 0.05, 0), -Vec3::UnitX()).has_value());
  const auto sphere = Object::from_primitive("ball", Primitive::sphere(0.05));
  EXPECT_NEAR(*ray_cast(sphere, Vec3(0, 0.03, -0.2), Vec3::UnitZ()), 0.2 - 0.04, 1e-16);
  EXPECT_FALSE(ray_cast(sphere, Vec3(0, 0.06, -0.2), Vec3::UnitZ()).has_value());
  const auto cyl = Object::from_primitive("can", Primitive::cylinder(0.02, 0.1));
  EXPECT_DOUBLE_EQ(*ray_cast(cyl, Vec3(0.1, 0, 0), -Vec3::UnitX()), 0.08);
  EXPECT_DOUBLE_EQ(*ray_cast(cyl, Vec3(0.01, 0, 0.2), -Vec3::UnitZ()), 0.15);
  EXPECT_FALSE(ray_cast(cyl, Vec3(0.03, 0, 0.2), -Vec3::UnitZ()).has_value());
  std::mt19937 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Vec3 o = random_point(rng, 0.1);
    const Vec3 d = random_point(rng, 1.0).normalized();
    const auto e = ray_cast(box, o, d), m = ray_cast(box_mesh, o, d);
    ASSERT_EQ(e.has_value(), m.has_value()) << o.transpose() << " / " << d.transpose();
    if (e) {
      EXPECT_NEAR(*e, *m, 1e-14);
    }
  }
  EXPECT_THROW(ray_cast(box, Vec3::Zero(), Vec3(1, 1, 0)), InvalidInput);
  EXPECT_THROW(ray_cast(box, Vec3(kInf, 0, 0), Vec3::UnitX()), InvalidInput);
}

TEST(LocalSurface, Primitives) {
  const auto box = Object::from_primitive("box", Primitive::box(Vec3(0.04, 0.02, 0.06)));
  auto s = local_surface(box, closest_point(box, Vec3(0.0, 0.0, 0.05)), 0.005);
  EXPECT_EQ(s.kind, Kind::kPlane);
  EXPECT_EQ(s.normal, Vec3::UnitZ());
  EXPECT_EQ(s.radius_1, kInf);
  // edge: the face whose normal is nearer the query normal (+y here: 0.04 > 0.01)
  s = local_surface(box, closest_point(box, Vec3(0.03, 0.05, 0.0)), 0.005);
  EXPECT_EQ(s.kind, Kind::kPlane);
  EXPECT_EQ(s.normal, Vec3::UnitY());
  const auto sphere = Object::from_primitive("ball", Primitive::sphere(0.05));
  s = local_surface(sphere, closest_point(sphere, Vec3(0.1, 0.1, 0.0)), 0.005);
  EXPECT_EQ(s.kind, Kind::kSphere);
  EXPECT_EQ(s.radius, 0.05);
  EXPECT_LT((s.normal - Vec3(1, 1, 0).normalized()).norm(), 1e-15);
  const auto cyl = Object::from_primitive("can", Primitive::cylinder(0.02, 0.1));
  s = local_surface(cyl, closest_point(cyl, Vec3(0.0, -0.05, 0.01)), 0.005);
  EXPECT_EQ(s.kind, Kind::kCylinder);
  EXPECT_EQ(s.radius, 0.02);
  EXPECT_EQ(s.axis, Vec3::UnitZ());
  EXPECT_EQ(s.normal, -Vec3::UnitY());
  EXPECT_EQ(s.radius_2, kInf);
  s = local_surface(cyl, closest_point(cyl, Vec3(0.01, 0.0, -0.09)), 0.005);
  EXPECT_EQ(s.kind, Kind::kPlane);
  EXPECT_EQ(s.normal, -Vec3::UnitZ());
  s = local_surface(cyl, closest_point(cyl, Vec3(0.03, 0.0, 0.1)), 0.005);  // rim, nearer the cap
  EXPECT_EQ(s.kind, Kind::kPlane);
  EXPECT_STREQ(to_string(Kind::kSaddleOrOther), "saddle_or_other");
}

TEST(LocalSurface, MeshPlaneSphereCylinder) {
  const double R = 0.05;
  // box mesh face, also near an edge (the crease bounds the patch)
  const Object box("box", tessellate(Primitive::box(Vec3(0.04, 0.04, 0.04))));
  for (const Vec3& q : {Vec3(0.005, 0.003, 0.05), Vec3(0.018, 0.0, 0.05)}) {
    const auto s = local_surface(box, closest_point(box, q), 0.01);
    EXPECT_EQ(s.kind, Kind::kPlane) << q.transpose();
    EXPECT_LT((s.normal - Vec3::UnitZ()).norm(), 1e-15);
  }
  // tessellated sphere and cylinder: the fit recovers R to within the tessellation error.
  // Face normals point along (circumcentre − centre), which lies R cos α from the centre
  // (α ≈ π/n the face's angular half size), and centroids sit off the circumcentres by a
  // fraction of a face: both relative errors are O((π/n)²)-sized for patches of a few faces.
  for (int n : {48, 96}) {
    const double tolerance = 4.0 * std::pow(kPi / n, 2);  // 0.017 at n = 48, 0.0043 at 96
    const Object ball("ball", tessellate(Primitive::sphere(R), n));
    const Object can("can", tessellate(Primitive::cylinder(R, 4 * R), n));
    std::mt19937 rng(static_cast<unsigned>(n));
    double worst_sphere = 0, worst_cylinder = 0;
    for (int i = 0; i < 20; ++i) {
      Vec3 dir = random_point(rng, 1.0);
      dir.z() *= 0.6;  // keep away from the poles' fans
      dir.normalize();
      const auto cp = closest_point(ball, 2 * R * dir);
      const auto s = local_surface(ball, cp, 0.3 * R);
      ASSERT_EQ(s.kind, Kind::kSphere)
          << to_string(s.kind) << " n=" << n << " " << s.radius_1 << " " << s.radius_2;
      EXPECT_NEAR(s.radius / R, 1.0, tolerance) << n;
      worst_sphere = std::max(worst_sphere, std::abs(s.radius / R - 1.0));
      EXPECT_LT((s.normal - dir).norm(), 2 * kPi / n);

      const double phi = 2 * kPi * (i + 0.37) / 20;
      const Vec3 q(2 * R * std::cos(phi), 2 * R * std::sin(phi), R * (i % 5 - 2) * 0.4);
      const auto c = local_surface(can, closest_point(can, q), 0.3 * R);
      ASSERT_EQ(c.kind, Kind::kCylinder)
          << to_string(c.kind) << " n=" << n << " " << c.radius_1 << " " << c.radius_2;
      EXPECT_NEAR(c.radius / R, 1.0, tolerance) << n;
      // the quads' split diagonals break the mirror symmetry a little: the fitted K has an
      // off-diagonal term of relative order (π/n)², tilting the axis by about that angle
      EXPECT_LT(std::acos(std::min(1.0, std::abs(c.axis.z()))), 2 * std::pow(kPi / n, 2)) << n;
      worst_cylinder = std::max(worst_cylinder, std::abs(c.radius / R - 1.0));
    }
    RecordProperty("worst_sphere_error_n" + std::to_string(n), std::to_string(worst_sphere));
    RecordProperty("worst_cylinder_error_n" + std::to_string(n), std::to_string(worst_cylinder));
    std::printf("n=%d worst relative radius error: sphere %.2e cylinder %.2e\n", n, worst_sphere,
                worst_cylinder);
  }
}

TEST(LocalSurface, MeshConcaveAndEllipsoid) {
  // a sphere mesh with every face flipped bounds a spherical cavity: concave, radius −R
  const double R = 0.05;
  const auto ball = tessellate(Primitive::sphere(R), 96);
  FaceMatrix flipped = ball.faces();
  flipped.col(1).swap(flipped.col(2));
  const Object cavity("cavity", TriangleMesh(ball.vertices(), flipped));
  const auto cp = closest_point(cavity, Vec3(0.5 * R, 0.1 * R, 0.2 * R));
  EXPECT_GT(cp.signed_distance, 0.0);  // the cavity's inside is "outside" the solid
  const auto s = local_surface(cavity, cp, 0.3 * R);
  EXPECT_EQ(s.kind, Kind::kSphere);
  EXPECT_NEAR(s.radius / -R, 1.0, 4.0 * std::pow(kPi / 96, 2));  // as for the convex sphere
  EXPECT_GT(s.normal.dot(-cp.point), 0.0);                       // outward = toward the centre

  // ellipsoid with semi-axes (a, a, c), at the tip (a, 0, 0): principal radii a²/a = a and c²/a
  const double a = 0.05, c = 0.1;
  PointMatrix v = ball.vertices();
  v.col(2) *= c / R;
  const Object egg("egg", TriangleMesh(v, ball.faces()));
  const auto tip = local_surface(egg, closest_point(egg, Vec3(2 * a, 0, 0)), 0.2 * a);
  EXPECT_EQ(tip.kind, Kind::kSaddleOrOther) << to_string(tip.kind);
  // the radii vary across the patch by O((patch / a)²) = 4 %, plus the tessellation error
  EXPECT_NEAR(tip.radius_1 / a, 1.0, 0.06);
  EXPECT_NEAR(tip.radius_2 / (c * c / a), 1.0, 0.06);
  EXPECT_LT(std::abs(std::abs(tip.axis.z()) - 1.0), 1e-3);  // radius_2's direction is z
  std::printf("egg radii %.5f (exact %.5f) %.5f (exact %.5f)\n", tip.radius_1, a, tip.radius_2,
              c * c / a);
}

TEST(LocalSurface, RejectsBadArguments) {
  const auto ball = Object::from_primitive("ball", Primitive::sphere(0.05));
  const auto cp = closest_point(ball, Vec3(0, 0, 1));
  try {
    (void)local_surface(ball, cp, 0.0);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("patch_radius: must be finite and > 0 (m), got 0"));
  }
  EXPECT_THROW((void)local_surface(ball, cp, -1.0), InvalidInput);
  EXPECT_THROW((void)local_surface(ball, cp, std::nan("")), InvalidInput);
  ClosestPoint bad = cp;
  bad.face = ball.mesh().num_faces();
  EXPECT_THROW((void)local_surface(ball, bad, 0.01), InvalidInput);
  bad.face = -1;
  EXPECT_THROW((void)local_surface(ball, bad, 0.01), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::object
