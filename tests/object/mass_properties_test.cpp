#include "softgrasp/object/mass_properties.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

double relative_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).norm() / b.norm();
}

TEST(MassProperties, PrimitiveClosedForms) {
  // hand-computed: box 1×2×3, V = 6, I = V(b²+c²)/12 ...
  const auto box = compute_mass_properties(Primitive::box(Vec3(1, 2, 3)));
  EXPECT_DOUBLE_EQ(box.volume, 6.0);
  EXPECT_EQ(box.centroid, Vec3::Zero());
  EXPECT_LT(
      relative_error(box.inertia_per_density, Vec3(6.5, 5.0, 2.5).asDiagonal().toDenseMatrix()),
      1e-15);
  const auto sphere = compute_mass_properties(Primitive::sphere(2.0));
  EXPECT_DOUBLE_EQ(sphere.volume, 32.0 * kPi / 3.0);
  EXPECT_DOUBLE_EQ(sphere.inertia_per_density(1, 1), 0.4 * sphere.volume * 4.0);
  const auto cyl = compute_mass_properties(Primitive::cylinder(1.0, 2.0));
  EXPECT_DOUBLE_EQ(cyl.volume, 2.0 * kPi);
  EXPECT_DOUBLE_EQ(cyl.inertia_per_density(2, 2), cyl.volume / 2.0);
  EXPECT_DOUBLE_EQ(cyl.inertia_per_density(0, 0), cyl.volume * (3.0 + 4.0) / 12.0);
  EXPECT_EQ(cyl.inertia_per_density(0, 1), 0.0);
}

TEST(MassProperties, TessellatedBoxIsExact) {
  const auto p = Primitive::box(Vec3(0.05, 0.02, 0.08));
  const auto mesh = compute_mass_properties(tessellate(p));
  const auto exact = compute_mass_properties(p);
  // the polyhedron is the box: only rounding (a few ulps of each 1e-5-sized term)
  EXPECT_NEAR(mesh.volume, exact.volume, 1e-15 * exact.volume * 10);
  EXPECT_LT(mesh.centroid.norm(), 1e-17);
  EXPECT_LT(relative_error(mesh.inertia_per_density, exact.inertia_per_density), 1e-13);
}

TEST(MassProperties, TessellatedCylinderIsExactPrism) {
  // independent closed form for the regular n-gon prism of circumradius r:
  // V = (n/2) r² sin(2π/n) h, I_zz = h · polar moment = h (n r⁴/12) sin(2π/n)(2 + cos(2π/n))
  const double r = 0.02, h = 0.07;
  for (int n : {3, 8, 48}) {
    const auto m = compute_mass_properties(tessellate(Primitive::cylinder(r, h), n));
    const double s = std::sin(2 * kPi / n), c = std::cos(2 * kPi / n);
    const double volume = 0.5 * n * r * r * s * h;
    EXPECT_NEAR(m.volume / volume, 1.0, 1e-12) << n;
    EXPECT_NEAR(m.inertia_per_density(2, 2) / (h * n * std::pow(r, 4) / 12.0 * s * (2 + c)), 1.0,
                1e-12)
        << n;
    EXPECT_LT(m.centroid.norm(), 1e-15);
  }
}

TEST(MassProperties, TessellationsConvergeQuadratically) {
  // inscribed polyhedra: error ∝ 1/segments², so doubling segments divides it by ≈ 4
  const auto sphere = Primitive::sphere(0.05);
  const auto cyl = Primitive::cylinder(0.03, 0.1);
  for (const auto& p : {sphere, cyl}) {
    const auto exact = compute_mass_properties(p);
    double previous_v = 0, previous_i = 0;
    for (int n : {24, 48, 96}) {
      const auto m = compute_mass_properties(tessellate(p, n));
      const double ev = std::abs(m.volume - exact.volume) / exact.volume;
      const double ei = relative_error(m.inertia_per_density, exact.inertia_per_density);
      // leading term: e.g. prism V ratio sin(2π/n)/(2π/n) ≈ 1 − (2π/n)²/6
      EXPECT_LT(ev, 2.0 * std::pow(2 * kPi / n, 2)) << to_string(p.kind) << n;
      if (previous_v > 0) {
        EXPECT_NEAR(previous_v / ev, 4.0, 0.3) << to_string(p.kind) << n;
        EXPECT_NEAR(previous_i / ei, 4.0, 0.3) << to_string(p.kind) << n;
      }
      previous_v = ev;
      previous_i = ei;
    }
  }
}

TEST(MassProperties, RigidMotionKeepsVolumeAndInertiaEigenvalues) {
  const auto mesh = tessellate(Primitive::box(Vec3(0.01, 0.03, 0.05)));
  const auto base = compute_mass_properties(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() =
        Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    pose.translation() = Vec3(u(rng), u(rng), u(rng)) * 10.0;  // far from the origin (10 m)
    const auto m = compute_mass_properties(mesh.transformed(pose));
    // sums are taken about the bounds' centre, so cancellation stays at size scale
    EXPECT_NEAR(m.volume / base.volume, 1.0, 1e-12);
    EXPECT_LT((m.centroid - pose.translation()).norm(), 1e-12);
    const Eigen::Matrix3d rotated =
        pose.linear() * base.inertia_per_density * pose.linear().transpose();
    EXPECT_LT(relative_error(m.inertia_per_density, rotated), 1e-10);
    const Eigen::Vector3d ev =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.inertia_per_density).eigenvalues();
    const Eigen::Vector3d ev0 =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(base.inertia_per_density).eigenvalues();
    EXPECT_LT((ev - ev0).norm() / ev0.norm(), 1e-10);
  }
}

TEST(MassProperties, TwoBodiesFollowParallelAxisTheorem) {
  // two disjoint closed boxes in one mesh: volumes add, inertia by the parallel-axis theorem
  const auto a = Primitive::box(Vec3(1, 2, 3));
  const auto b = Primitive::box(Vec3(2, 1, 1));
  const Vec3 ca(-3, 0, 0), cb(4, 1, -2);
  Eigen::Isometry3d pa = Eigen::Isometry3d::Identity(), pb = Eigen::Isometry3d::Identity();
  pa.translation() = ca;
  pb.translation() = cb;
  const auto ma = tessellate(a).transformed(pa), mb = tessellate(b).transformed(pb);
  PointMatrix v(16, 3);
  v << ma.vertices(), mb.vertices();
  FaceMatrix f(24, 3);
  f << ma.faces(), (mb.faces().array() + 8).matrix();
  const auto m = compute_mass_properties(TriangleMesh(v, f));
  const auto ea = compute_mass_properties(a), eb = compute_mass_properties(b);
  const double volume = ea.volume + eb.volume;
  const Vec3 c = (ea.volume * ca + eb.volume * cb) / volume;
  const auto shift = [&](const MassProperties& e, const Vec3& at) {
    const Vec3 d = at - c;
    return Eigen::Matrix3d(e.inertia_per_density +
                           e.volume *
                               (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  EXPECT_NEAR(m.volume, volume, 1e-12);
  EXPECT_LT((m.centroid - c).norm(), 1e-12);
  EXPECT_LT(relative_error(m.inertia_per_density, shift(ea, ca) + shift(eb, cb)), 1e-13);
}

void expect_invalid(const TriangleMesh& mesh, const std::string& part) {
  try {
    (void)compute_mass_properties(mesh);
    FAIL() << "expected InvalidInput containing " << part;
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST(MassProperties, RejectsOpenInconsistentAndInsideOutMeshes) {
  const auto box = tessellate(Primitive::box(Vec3(1, 1, 1)));
  // open: drop the last face (7, 5, 1 after the +x quad split: 1, 7, 5)
  const FaceMatrix open = box.faces().topRows(11);
  const auto last = box.faces().row(11);
  // the first edge in sorted order among the removed face's edges is reported
  int lo = std::min({last(0), last(1), last(2)});
  int mid = last(0) + last(1) + last(2) - lo - std::max({last(0), last(1), last(2)});
  expect_invalid(TriangleMesh(box.vertices(), open),
                 "mesh is not closed: edge (" + std::to_string(lo) + ", " + std::to_string(mid) +
                     ") is shared by 1 face(s)");
  FaceMatrix flipped_one = box.faces();
  std::swap(flipped_one(0, 1), flipped_one(0, 2));
  expect_invalid(TriangleMesh(box.vertices(), flipped_one), "oriented inconsistently along edge");
  FaceMatrix inside_out = box.faces();
  inside_out.col(1).swap(inside_out.col(2));
  expect_invalid(TriangleMesh(box.vertices(), inside_out), "mesh is inside-out (volume -");
  // two triangles back to back: closed, consistently oriented, but no volume
  PointMatrix v(3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  FaceMatrix sheet(2, 3);
  sheet << 0, 1, 2, 0, 2, 1;
  expect_invalid(TriangleMesh(v, sheet), "encloses no volume");
  // an edge shared by three faces
  PointMatrix w(5, 3);
  w << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  FaceMatrix fin(3, 3);
  fin << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  expect_invalid(TriangleMesh(w, fin), "edge (0, 1) is shared by 3 face(s)");
}

TEST(MaxRadius, MeshAndPrimitives) {
  const auto p = Primitive::box(Vec3(0.02, 0.04, 0.06));
  const Vec3 ref(0.001, -0.002, 0.003);
  // the farthest corner is (−0.01, 0.02, −0.03)
  EXPECT_DOUBLE_EQ(max_radius(p, ref), (Vec3(-0.01, 0.02, -0.03) - ref).norm());
  EXPECT_DOUBLE_EQ(max_radius(tessellate(p), ref), max_radius(p, ref));
  EXPECT_DOUBLE_EQ(max_radius(Primitive::sphere(0.05), Vec3(0, 0.03, 0.04)), 0.1);
  // cylinder: with the reference on the +x side the farthest rim point (φ = π) is a vertex
  const auto cyl = Primitive::cylinder(0.02, 0.1);
  const Vec3 on_x(0.005, 0, 0.01);
  EXPECT_DOUBLE_EQ(max_radius(cyl, on_x), std::hypot(0.025, 0.06));
  EXPECT_NEAR(max_radius(tessellate(cyl, 48), on_x), max_radius(cyl, on_x), 1e-15);
  // general reference: the inscribed tessellation is below by at most r(1 − cos(π/n))
  const Vec3 general(0.003, 0.004, -0.02);
  const double exact = max_radius(cyl, general);
  const double mesh = max_radius(tessellate(cyl, 96), general);
  EXPECT_LE(mesh, exact + 1e-15);
  EXPECT_GE(mesh, exact - 0.02 * (1 - std::cos(kPi / 96)));
}

}  // namespace
}  // namespace softgrasp::object
