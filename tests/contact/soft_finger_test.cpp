#include "softgrasp/contact/soft_finger.hpp"

#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {
namespace {

// Counts points per latitude (rounded to 1e-9 rad).
std::map<long long, int> latitude_counts(const PointMatrix& dirs) {
  std::map<long long, int> counts;
  for (Eigen::Index i = 0; i < dirs.rows(); ++i) {
    ++counts[std::llround(std::asin(std::clamp(dirs(i, 2), -1.0, 1.0)) * 1e9)];
  }
  return counts;
}

TEST(SoftFinger, EvenPatternHasPolesEquatorAndUnitPoints) {
  for (int k : {5, 6, 12, 20, 40, 41, 80, 160}) {
    const PointMatrix dirs = ellipsoid_directions(k, EllipsoidPattern::kEven);
    ASSERT_EQ(dirs.rows(), k);
    auto counts = latitude_counts(dirs);
    EXPECT_EQ(counts[std::llround(M_PI / 2 * 1e9)], 1) << k;
    EXPECT_EQ(counts[-std::llround(M_PI / 2 * 1e9)], 1) << k;
    EXPECT_GE(counts[0], 3) << k;
    for (Eigen::Index i = 0; i < k; ++i) EXPECT_NEAR(dirs.row(i).norm(), 1.0, 1e-15);
    // Mirror symmetry in z: each latitude's count equals its mirror's.
    for (const auto& [lat, c] : counts) EXPECT_EQ(c, counts[-lat]) << k;
  }
}

TEST(SoftFinger, FortyPointsUseFiveRings) {
  // 2 poles + rings at 0°, ±30°, ±60° with 10, 9, 5 points.
  const auto counts = latitude_counts(ellipsoid_directions(40, EllipsoidPattern::kEven));
  EXPECT_EQ(counts.size(), 7u);
  EXPECT_EQ(counts.at(0), 10);
  EXPECT_EQ(counts.at(std::llround(M_PI / 6 * 1e9)), 9);
  EXPECT_EQ(counts.at(std::llround(M_PI / 3 * 1e9)), 5);
}

TEST(SoftFinger, GraspItPatternHas1_5_8_5_1Points) {
  const auto counts = latitude_counts(ellipsoid_directions(20, EllipsoidPattern::kGraspIt20));
  ASSERT_EQ(counts.size(), 5u);
  EXPECT_EQ(counts.at(0), 8);
  EXPECT_EQ(counts.at(std::llround(M_PI / 4 * 1e9)), 5);
  EXPECT_EQ(counts.at(-std::llround(M_PI / 4 * 1e9)), 5);
}

TEST(SoftFinger, CircumscriptionScaleOfTheOctahedronIsSqrt3) {
  // k = 6 is the octahedron (poles + 4-point equator): inradius 1/√3.
  const PointMatrix dirs = ellipsoid_directions(6, EllipsoidPattern::kEven);
  EXPECT_NEAR(circumscription_scale(dirs), std::sqrt(3.0), 1e-12);
  // Finer sets approach the sphere: scale decreases towards 1.
  const double s40 = circumscription_scale(ellipsoid_directions(40, EllipsoidPattern::kEven));
  const double s160 = circumscription_scale(ellipsoid_directions(160, EllipsoidPattern::kEven));
  EXPECT_GT(s40, s160);
  EXPECT_GT(s160, 1.0);
}

TEST(SoftFinger, InscribedLoadsLieOnTheEllipsoid) {
  const ContactFrame f = ContactFrame::from_normal(Vec3(0.1, 0.9, -0.2));
  const double mu = 0.8;
  const double e_z = 0.003;
  const ContactLoadMatrix loads =
      soft_finger_loads(f, mu, e_z, 40, EllipsoidPattern::kEven, Linearization::kInscribed);
  double max_torsion = 0.0;
  for (Eigen::Index i = 0; i < loads.rows(); ++i) {
    const Vec3 force = loads.row(i).head<3>().transpose();
    const double fn = force.dot(f.normal());
    const double fx = force.dot(f.t1());
    const double fy = force.dot(f.t2());
    const double tz = loads(i, 3);
    EXPECT_NEAR(fn, 1.0, 1e-15);
    // Eq. (3) with equality: the points are on the surface of the ellipsoid.
    EXPECT_NEAR(fx * fx + fy * fy + tz * tz / (e_z * e_z), mu * mu, 1e-12);
    max_torsion = std::max(max_torsion, tz);
  }
  EXPECT_NEAR(max_torsion, e_z * mu, 1e-15);  // τ_z,max = e_z μ f_n at the pole
}

TEST(SoftFinger, RejectsBadInput) {
  const ContactFrame f = ContactFrame::from_normal(Vec3(0, 0, 1));
  const auto even = EllipsoidPattern::kEven;
  const auto in = Linearization::kInscribed;
  EXPECT_THROW(soft_finger_loads(f, 0.5, -1e-3, 40, even, in), InvalidInput);
  EXPECT_THROW(soft_finger_loads(f, -0.5, 1e-3, 40, even, in), InvalidInput);
  EXPECT_THROW(soft_finger_loads(f, 0.5, std::nan(""), 40, even, in), InvalidInput);
  EXPECT_THROW(ellipsoid_directions(4, even), InvalidInput);
  EXPECT_THROW(ellipsoid_directions(40, EllipsoidPattern::kGraspIt20), InvalidInput);
}

}  // namespace
}  // namespace softgrasp
