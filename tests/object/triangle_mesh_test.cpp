#include "softgrasp/object/triangle_mesh.hpp"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {
namespace {

using ::testing::HasSubstr;

TriangleMesh right_triangle() {
  PointMatrix v(3, 3);
  v << 0, 0, 0, 2, 0, 0, 0, 3, 0;
  FaceMatrix f(1, 3);
  f << 0, 1, 2;
  return TriangleMesh(v, f);
}

void expect_invalid(const PointMatrix& v, const FaceMatrix& f, const std::string& part) {
  try {
    TriangleMesh mesh(v, f);
    FAIL() << "expected InvalidInput containing " << part;
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST(TriangleMesh, NormalAreaBounds) {
  const auto mesh = right_triangle();
  EXPECT_EQ(mesh.num_vertices(), 3);
  EXPECT_EQ(mesh.num_faces(), 1);
  // legs 2 and 3: area 3, counter-clockwise in the xy plane → +z; exact in floating point
  EXPECT_EQ(mesh.face_area(0), 3.0);
  EXPECT_EQ(mesh.face_normal(0), Vec3::UnitZ());
  const auto box = mesh.bounds();
  EXPECT_EQ(Vec3(box.row(0).transpose()), Vec3(0, 0, 0));
  EXPECT_EQ(Vec3(box.row(1).transpose()), Vec3(2, 3, 0));
}

TEST(TriangleMesh, TransformedAndScaled) {
  const auto mesh = right_triangle();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Vec3(0.1, -0.2, 5.0);
  const auto moved = mesh.transformed(pose);
  // rigid motion: area kept, normal rotated (a few ulps of rounding)
  EXPECT_NEAR(moved.face_area(0), 3.0, 1e-14);
  EXPECT_LT((moved.face_normal(0) - pose.linear() * Vec3::UnitZ()).norm(), 1e-14);
  EXPECT_EQ(moved.faces(), mesh.faces());
  const auto small = mesh.scaled(1e-3);
  EXPECT_NEAR(small.face_area(0), 3e-6, 1e-20);  // area scales with the square
  EXPECT_THROW((void)mesh.scaled(0.0), InvalidInput);
  EXPECT_THROW((void)mesh.scaled(-2.0), InvalidInput);
  EXPECT_THROW((void)mesh.scaled(std::numeric_limits<double>::quiet_NaN()), InvalidInput);
}

TEST(TriangleMesh, RejectsBadInput) {
  PointMatrix v(4, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0;
  FaceMatrix none(0, 3);
  expect_invalid(v, none, "at least one face");
  FaceMatrix f(1, 3);
  f << 0, 1, 4;
  expect_invalid(v, f, "face 0 index 2 must be in [0, 4), got 4");
  f << -1, 1, 2;
  expect_invalid(v, f, "face 0 index 0 must be in [0, 4), got -1");
  f << 0, 1, 1;
  expect_invalid(v, f, "face 0 repeats a vertex index");
  f << 0, 1, 3;  // collinear
  expect_invalid(v, f, "face 0 has zero area");
  PointMatrix bad = v;
  bad(2, 1) = std::numeric_limits<double>::infinity();
  f << 0, 1, 2;
  expect_invalid(bad, f, "vertex 2 must be finite");
}

}  // namespace
}  // namespace softgrasp::object
