#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "fem/fem_test_meshes.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

SphereFingertipOptions small_options() {
  SphereFingertipOptions o;
  o.radius = 0.01;
  o.contact_radius = 0.0007;
  return o;
}

TEST(FemSphereFingertip, IsAValidClosedHemisphere) {
  const SphereFingertipOptions o = small_options();
  const TetMesh mesh = make_sphere_fingertip(o);  // TetMesh validates orientation and conformity
  // the polyhedron is inscribed: volume just below (2/3)πR³
  const double exact = 2.0 / 3.0 * std::numbers::pi * std::pow(o.radius, 3);
  EXPECT_LT(mesh.volume(), exact);
  EXPECT_GT(mesh.volume(), 0.97 * exact);
  // closed surface: Euler characteristic V − E + F = 2 of the boundary
  std::set<std::pair<int, int>> edges;
  const TriangleMatrix& f = mesh.boundary_faces();
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const int a = f(i, k), b = f(i, (k + 1) % 3);
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  EXPECT_EQ(static_cast<long>(mesh.boundary_nodes().size()) - static_cast<long>(edges.size()) +
                static_cast<long>(f.rows()),
            2);
  // boundary nodes lie on the sphere or on the flat face; fixed nodes are exactly the flat face
  for (int i : mesh.boundary_nodes()) {
    const Vec3 p = mesh.nodes().row(i).transpose();
    const bool on_flat = p.z() == 0.0;
    EXPECT_EQ(on_flat, mesh.is_fixed(i)) << i;
    if (!on_flat) {
      EXPECT_NEAR(p.norm(), o.radius, 1e-12 * o.radius) << i;
    }
    EXPECT_LE(p.z(), 0.0);
  }
  for (int i : mesh.fixed_nodes()) EXPECT_EQ(mesh.nodes()(i, 2), 0.0);
  // the pole is a node (the contact starts there)
  EXPECT_NEAR(mesh.nodes().col(2).minCoeff(), -o.radius, 1e-15);
}

TEST(FemSphereFingertip, ResolvesTheContactRadiusWithTenSurfaceElements) {
  // mean length of the surface edges inside the expected contact radius a: a / mean ≥ 10 is
  // the resolution REFERENCES §4 asks for 3 % radius checks
  const SphereFingertipOptions o = small_options();
  const TetMesh mesh = make_sphere_fingertip(o);
  const Vec3 pole(0, 0, -o.radius);
  double sum = 0.0;
  int count = 0;
  const TriangleMatrix& f = mesh.boundary_faces();
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = mesh.nodes().row(f(i, k)).transpose();
      const Vec3 b = mesh.nodes().row(f(i, (k + 1) % 3)).transpose();
      if ((a - pole).norm() < o.contact_radius && (b - pole).norm() < o.contact_radius) {
        sum += (a - b).norm();
        ++count;
      }
    }
  }
  ASSERT_GT(count, 0);
  const double mean = sum / count;
  std::printf("nodes %ld, tets %ld, a / mean surface edge = %.1f\n",
              static_cast<long>(mesh.num_nodes()), static_cast<long>(mesh.num_tets()),
              o.contact_radius / mean);
  EXPECT_GE(o.contact_radius / mean, 10.0);
  EXPECT_LT(mesh.num_nodes(), 15000);  // "modest": graded, not uniform
}

TEST(FemSphereFingertip, IsDeterministic) {
  SphereFingertipOptions o = small_options();
  o.elements_across_contact = 3;
  const TetMesh a = make_sphere_fingertip(o);
  const TetMesh b = make_sphere_fingertip(o);
  EXPECT_EQ(a.nodes(), b.nodes());
  EXPECT_EQ(a.tets(), b.tets());
}

TEST(FemSphereFingertip, RejectsBadOptions) {
  SphereFingertipOptions o = small_options();
  o.radius = -1.0;
  expect_invalid([&] { make_sphere_fingertip(o); }, {"SphereFingertipOptions.radius", "-1"});
  o = small_options();
  o.contact_radius = 0.02;
  expect_invalid([&] { make_sphere_fingertip(o); }, {"contact_radius", "0.02"});
  o = small_options();
  o.elements_across_contact = 0.5;
  expect_invalid([&] { make_sphere_fingertip(o); }, {"elements_across_contact", "0.5"});
  o = small_options();
  o.growth = 0.0;
  expect_invalid([&] { make_sphere_fingertip(o); }, {"growth"});
}

}  // namespace
}  // namespace softgrasp::fem
