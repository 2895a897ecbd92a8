#include "softgrasp/object/primitives.hpp"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename F>
void expect_invalid(F&& f, const std::string& part) {
  try {
    f();
    FAIL() << "expected InvalidInput containing " << part;
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST(Primitive, NamedConstructors) {
  const auto box = Primitive::box(Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(box.kind, PrimitiveKind::kBox);
  EXPECT_EQ(box.half_extents, Vec3(0.05, 0.1, 0.15));
  const auto sphere = Primitive::sphere(0.04);
  EXPECT_EQ(sphere.kind, PrimitiveKind::kSphere);
  EXPECT_EQ(sphere.radius, 0.04);
  EXPECT_EQ(sphere.half_extents, Vec3::Constant(0.04));
  const auto cyl = Primitive::cylinder(0.02, 0.1);
  EXPECT_EQ(cyl.kind, PrimitiveKind::kCylinder);
  EXPECT_EQ(cyl.radius, 0.02);
  EXPECT_EQ(cyl.height, 0.1);
  EXPECT_EQ(cyl.half_extents, Vec3(0.02, 0.02, 0.05));
  EXPECT_STREQ(to_string(PrimitiveKind::kBox), "box");
  EXPECT_STREQ(to_string(PrimitiveKind::kSphere), "sphere");
  EXPECT_STREQ(to_string(PrimitiveKind::kCylinder), "cylinder");
}

TEST(Primitive, RejectsBadSizes) {
  expect_invalid([] { Primitive::box(Vec3(0, 1, 1)); },
                 "box size.x: must be finite and > 0 (m), got 0");
  expect_invalid([] { Primitive::box(Vec3(1, -1, 1)); },
                 "box size.y: must be finite and > 0 (m), got -1");
  expect_invalid([] { Primitive::box(Vec3(1, 1, kNaN)); },
                 "box size.z: must be finite and > 0 (m), got nan");
  expect_invalid([] { Primitive::sphere(0); }, "sphere radius: must be finite and > 0 (m), got 0");
  expect_invalid([] { Primitive::sphere(kInf); },
                 "sphere radius: must be finite and > 0 (m), got inf");
  expect_invalid([] { Primitive::cylinder(-1, 1); },
                 "cylinder radius: must be finite and > 0 (m), got -1");
  expect_invalid([] { Primitive::cylinder(1, 0); },
                 "cylinder height: must be finite and > 0 (m), got 0");
}

TEST(Tessellate, BoxCountsAndVertices) {
  const auto mesh = tessellate(Primitive::box(Vec3(2, 4, 6)));
  EXPECT_EQ(mesh.num_vertices(), 8);
  EXPECT_EQ(mesh.num_faces(), 12);
  for (Eigen::Index i = 0; i < 8; ++i) {
    EXPECT_EQ(mesh.vertices().row(i).cwiseAbs(), Eigen::RowVector3d(1, 2, 3));
  }
  // outward: each face normal points away from the centre (convex solid)
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 a = mesh.vertices().row(mesh.faces()(f, 0)).transpose();
    EXPECT_GT(mesh.face_normal(f).dot(a), 0.0) << f;
  }
}

TEST(Tessellate, SphereAndCylinderVerticesOnSurfaceAndOutward) {
  const double r = 0.03, h = 0.1;
  for (int segments : {3, 4, 7, 48}) {
    const auto sphere = tessellate(Primitive::sphere(r), segments);
    const int bands = (segments + 1) / 2;
    EXPECT_EQ(sphere.num_vertices(), 2 + (bands - 1) * segments);
    EXPECT_EQ(sphere.num_faces(), 2 * segments * (bands - 1));
    for (Eigen::Index i = 0; i < sphere.num_vertices(); ++i) {
      EXPECT_NEAR(sphere.vertices().row(i).norm(), r, 1e-15);
    }
    for (Eigen::Index f = 0; f < sphere.num_faces(); ++f) {
      const Vec3 a = sphere.vertices().row(sphere.faces()(f, 0)).transpose();
      EXPECT_GT(sphere.face_normal(f).dot(a), 0.0);
    }
    const auto cyl = tessellate(Primitive::cylinder(r, h), segments);
    for (Eigen::Index i = 2; i < cyl.num_vertices(); ++i) {  // 0, 1: cap centres
      EXPECT_NEAR(cyl.vertices().row(i).head<2>().norm(), r, 1e-15);
    }
    for (Eigen::Index f = 0; f < cyl.num_faces(); ++f) {
      const Vec3 c = (cyl.vertices().row(cyl.faces()(f, 0)) +
                      cyl.vertices().row(cyl.faces()(f, 1)) + cyl.vertices().row(cyl.faces()(f, 2)))
                         .transpose() /
                     3.0;
      EXPECT_GT(cyl.face_normal(f).dot(c), 0.0);
    }
  }
}

TEST(Tessellate, DeterministicAndValidated) {
  const auto a = tessellate(Primitive::cylinder(0.01, 0.05), 24);
  const auto b = tessellate(Primitive::cylinder(0.01, 0.05), 24);
  EXPECT_EQ(a.vertices(), b.vertices());
  EXPECT_EQ(a.faces(), b.faces());
  expect_invalid([] { tessellate(Primitive::sphere(1), 2); },
                 "segments: must be in [3, 4096], got 2");
  expect_invalid([] { tessellate(Primitive::sphere(1), 5000); }, "got 5000");
}

}  // namespace
}  // namespace softgrasp::object
