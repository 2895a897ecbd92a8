#include "softgrasp/fem/contact/rigid_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fem/fem_test_meshes.hpp"

namespace softgrasp::fem {
namespace {

// φ(x) is the signed distance: |∇φ| = 1, φ(x − φ m) = 0 at the closest point, and a finite
// difference of φ equals the returned normal
void expect_distance_field(const RigidSurface& s, const Vec3& x) {
  const SurfacePoint p = closest_surface_point(s, x);
  EXPECT_NEAR(p.normal.norm(), 1.0, 1e-14);
  EXPECT_NEAR((x - p.point).norm(), std::abs(p.signed_distance), 1e-14);
  EXPECT_NEAR(closest_surface_point(s, p.point).signed_distance, 0.0, 1e-14);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = h * Vec3::Unit(k);
    const double fd = (closest_surface_point(s, x + e).signed_distance -
                       closest_surface_point(s, x - e).signed_distance) /
                      (2 * h);
    EXPECT_NEAR(fd, p.normal(k), 1e-8) << to_string(s.shape) << " component " << k;
  }
}

TEST(FemRigidSurface, SignedDistancesAndNormals) {
  RigidPlane plane;
  plane.point = Vec3(0, 0, 1);
  plane.normal = Vec3(0, 0, 2);  // any length
  const RigidSurface p = RigidSurface::plane(plane);
  EXPECT_NEAR(closest_surface_point(p, Vec3(3, 4, 1.5)).signed_distance, 0.5, 1e-15);
  const RigidSurface s = RigidSurface::sphere(Vec3(1, 2, 3), 0.5);
  const SurfacePoint sp = closest_surface_point(s, Vec3(1, 2, 5));
  EXPECT_NEAR(sp.signed_distance, 1.5, 1e-15);
  EXPECT_LT((sp.normal - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((sp.point - Vec3(1, 2, 3.5)).norm(), 1e-15);
  EXPECT_NEAR(closest_surface_point(s, Vec3(1, 2, 3.2)).signed_distance, -0.3, 1e-15);  // inside
  // a point on the centre takes the fallback normal
  EXPECT_LT((closest_surface_point(s, s.point, Vec3(0, 3, 0)).normal - Vec3::UnitY()).norm(),
            1e-15);
  const RigidSurface c = RigidSurface::cylinder(Vec3(0, 0, -1), Vec3(2, 0, 0), 0.25);
  const SurfacePoint cp =
      closest_surface_point(c, Vec3(7, 0, 1));  // distance along the axis ignored
  EXPECT_NEAR(cp.signed_distance, 1.75, 1e-15);
  EXPECT_LT((cp.normal - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((cp.point - Vec3(7, 0, -0.75)).norm(), 1e-15);
  for (const RigidSurface* surface : {&p, &s, &c}) {
    expect_distance_field(*surface, Vec3(0.3, -0.4, 0.9));
    expect_distance_field(*surface, Vec3(-1.1, 2.5, 4.0));
  }
  EXPECT_STREQ(to_string(RigidSurfaceShape::kCylinder), "cylinder");
}

TEST(FemRigidSurface, RejectsBadSurfaces) {
  using testing::expect_invalid;
  expect_invalid([] { validate(RigidSurface::sphere(Vec3::Zero(), 0.0)); },
                 {"RigidSurface.radius", "sphere", "> 0", "got 0"});
  expect_invalid([] { validate(RigidSurface::cylinder(Vec3::Zero(), Vec3::UnitX(), -2.0)); },
                 {"radius", "cylinder", "-2"});
  expect_invalid([] { validate(RigidSurface::cylinder(Vec3::Zero(), Vec3::Zero(), 1.0)); },
                 {"direction", "axis", "non-zero"});
  RigidPlane bad;
  bad.normal = Vec3::Zero();
  expect_invalid([&] { validate(RigidSurface::plane(bad), "surface"); },
                 {"surface.direction", "plane normal"});
  expect_invalid([] { validate(RigidSurface::sphere(Vec3(std::nan(""), 0, 0), 1.0)); },
                 {"point", "finite"});
  // a sphere ignores its direction
  RigidSurface s = RigidSurface::sphere(Vec3::Zero(), 1.0);
  s.direction = Vec3::Zero();
  EXPECT_NO_THROW(validate(s));
}

}  // namespace
}  // namespace softgrasp::fem
