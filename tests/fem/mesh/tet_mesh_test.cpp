#include "softgrasp/fem/mesh/tet_mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

PointMatrix unit_tet_nodes() {
  PointMatrix x(4, 3);
  x << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  return x;
}

TetMatrix one_tet() {
  TetMatrix t(1, 4);
  t << 0, 1, 2, 3;
  return t;
}

TEST(FemTetMesh, SingleTetBoundaryIsOrientedOutward) {
  const TetMesh mesh(unit_tet_nodes(), one_tet(), {3, 0, 3});
  EXPECT_NEAR(mesh.volume(), 1.0 / 6.0, 1e-15);
  ASSERT_EQ(mesh.boundary_faces().rows(), 4);
  EXPECT_EQ(mesh.boundary_nodes().size(), 4U);
  EXPECT_EQ(mesh.fixed_nodes(), (std::vector<int>{0, 3}));  // sorted, merged
  EXPECT_TRUE(mesh.is_fixed(3));
  EXPECT_FALSE(mesh.is_fixed(1));
  const Vec3 centroid(0.25, 0.25, 0.25);
  for (Eigen::Index f = 0; f < 4; ++f) {
    const Vec3 a = mesh.nodes().row(mesh.boundary_faces()(f, 0)).transpose();
    const Vec3 b = mesh.nodes().row(mesh.boundary_faces()(f, 1)).transpose();
    const Vec3 c = mesh.nodes().row(mesh.boundary_faces()(f, 2)).transpose();
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3.0 - centroid), 0.0) << "face " << f;
  }
}

TEST(FemTetMesh, CubeBoundaryHasTwelveTrianglesAndClosedSurface) {
  const TetMesh mesh = testing::unit_cube();
  EXPECT_NEAR(mesh.volume(), 1.0, 1e-14);
  ASSERT_EQ(mesh.boundary_faces().rows(), 12);
  // outward orientation: the divergence theorem gives the volume from the oriented faces
  double volume = 0.0;
  for (Eigen::Index f = 0; f < 12; ++f) {
    const Vec3 a = mesh.nodes().row(mesh.boundary_faces()(f, 0)).transpose();
    const Vec3 b = mesh.nodes().row(mesh.boundary_faces()(f, 1)).transpose();
    const Vec3 c = mesh.nodes().row(mesh.boundary_faces()(f, 2)).transpose();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  EXPECT_NEAR(volume, 1.0, 1e-14);
}

TEST(FemTetMesh, RejectsEmptyMesh) {
  expect_invalid([] { TetMesh(unit_tet_nodes(), TetMatrix(0, 4)); }, {"TetMesh", "no tetrahedra"});
}

TEST(FemTetMesh, RejectsNonFiniteCoordinate) {
  PointMatrix x = unit_tet_nodes();
  x(2, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_invalid([&] { TetMesh(x, one_tet()); }, {"node 2", "non-finite", "nan"});
}

TEST(FemTetMesh, RejectsIndexOutOfRange) {
  TetMatrix t = one_tet();
  t(0, 3) = 7;
  expect_invalid([&] { TetMesh(unit_tet_nodes(), t); }, {"tet 0", "node 7", "[0, 4)"});
  t(0, 3) = -1;
  expect_invalid([&] { TetMesh(unit_tet_nodes(), t); }, {"tet 0", "node -1"});
}

TEST(FemTetMesh, RejectsInvertedTet) {
  TetMatrix t = one_tet();
  std::swap(t(0, 2), t(0, 3));
  expect_invalid([&] { TetMesh(unit_tet_nodes(), t); }, {"tet 0", "inverted", "-0.166667"});
}

TEST(FemTetMesh, RejectsZeroVolumeTet) {
  PointMatrix x = unit_tet_nodes();
  x.row(3) << 0.5, 0.5, 0.0;  // coplanar
  expect_invalid([&] { TetMesh(x, one_tet()); }, {"tet 0", "zero volume"});
}

TEST(FemTetMesh, RejectsUnreferencedNode) {
  PointMatrix x(5, 3);
  x.topRows(4) = unit_tet_nodes();
  x.row(4) << 2, 2, 2;
  expect_invalid([&] { TetMesh(x, one_tet()); }, {"node 4", "referenced by no tet"});
}

TEST(FemTetMesh, RejectsFixedNodeOutOfRange) {
  expect_invalid(
      [] {
        TetMesh(unit_tet_nodes(), one_tet(), {0, 9});
      },
      {"fixed node entry 1", "9", "out of range"});
}

TEST(FemTetMesh, RejectsFaceSharedByThreeTets) {
  PointMatrix x(6, 3);
  x << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, 1, 0.3, 0.1, -1, 0.1, 0.3, 2;
  TetMatrix t(3, 4);
  t << 0, 1, 2, 3,  // above the face (0 1 2)
      0, 2, 1, 4,   // below
      0, 1, 2, 5;   // above again: overlaps the first
  expect_invalid([&] { TetMesh(x, t); }, {"face (0 1 2)", "more than two tets"});
}

}  // namespace
}  // namespace softgrasp::fem
