#include "softgrasp/wrench/grasp_quality.hpp"

#include <cmath>
#include <cstring>
#include <thread>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"
#include "testing/random_grasp.hpp"

namespace softgrasp {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const GraspQuality& a, const GraspQuality& b) {
  EXPECT_TRUE(same_bits(a.l1.epsilon.epsilon, b.l1.epsilon.epsilon));
  EXPECT_TRUE(same_bits(a.linf.epsilon.epsilon, b.linf.epsilon.epsilon));
  EXPECT_TRUE(same_bits(*a.l1.volume.volume, *b.l1.volume.volume));
  ASSERT_EQ(a.linf.volume.volume.has_value(), b.linf.volume.volume.has_value());
  if (a.linf.volume.volume) {
    EXPECT_TRUE(same_bits(*a.linf.volume.volume, *b.linf.volume.volume));
  }
  for (int k = 0; k < 6; ++k) {
    EXPECT_TRUE(same_bits(a.linf.epsilon.worst_direction[k], b.linf.epsilon.worst_direction[k]));
  }
}

Grasp sample_grasp() {
  return Grasp(testing::random_ellipsoid_contacts(3, ContactModel::kSoftFinger, 9), Vec3::Zero());
}

QualityOptions small_options() {
  QualityOptions options;
  options.wrench_sets.ellipsoid_points = 6;  // small enough for quick L∞ volumes
  return options;
}

TEST(GraspQuality, DefaultTorqueScaleIsTheFarthestContact) {
  const Grasp g({Contact::point_with_friction(Vec3(0.01, 0, 0), Vec3(-1, 0, 0), 0.5),
                 Contact::point_with_friction(Vec3(0, -0.03, 0.04), Vec3(0, 1, 0), 0.5)},
                Vec3::Zero());
  EXPECT_FALSE(g.torque_scale_given());
  EXPECT_NEAR(g.torque_scale(), 0.05, 1e-15);
}

TEST(GraspQuality, RejectsBadGrasps) {
  const Contact c = Contact::point_with_friction(Vec3(0.01, 0, 0), Vec3(-1, 0, 0), 0.5);
  EXPECT_THROW(Grasp({}, Vec3::Zero()), InvalidInput);
  EXPECT_THROW(Grasp({c}, Vec3::Zero(), 0.0), InvalidInput);
  EXPECT_THROW(Grasp({c}, Vec3(NAN, 0, 0)), InvalidInput);
  EXPECT_THROW(Grasp({c}, Vec3(0.01, 0, 0)), InvalidInput);  // default ρ would be 0
}

TEST(GraspQuality, DeterministicBitForBit) {
  const Grasp g = sample_grasp();
  expect_identical(compute_grasp_quality(g, small_options()),
                   compute_grasp_quality(g, small_options()));
}

TEST(GraspQuality, ThreadsGiveTheSerialNumbers) {
  const Grasp g = sample_grasp();
  const GraspQuality serial = compute_grasp_quality(g, small_options());
  std::vector<GraspQuality> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) {
    threads.emplace_back([&g, &r] { r = compute_grasp_quality(g, small_options()); });
  }
  for (auto& t : threads) t.join();
  for (const auto& r : results) expect_identical(r, serial);
}

TEST(GraspQuality, FiniteAreaContainsTheSoftFingerSpace) {
  // Same geometry: the finite-area set is the SFC set plus boundary normal forces (§IV-C), so
  // every space contains the SFC one; the patch adds resistance to tangential moments.
  const auto fa = testing::random_ellipsoid_contacts(4, ContactModel::kFiniteArea, 9);
  std::vector<Contact> sfc;
  for (const Contact& c : fa) {
    sfc.push_back(Contact::soft_finger(c.position(), c.frame().normal(), c.mu(), c.e_z()));
  }
  QualityOptions options = small_options();
  const auto q_fa = compute_grasp_quality(Grasp(fa, Vec3::Zero(), 0.03), options);
  const auto q_sfc = compute_grasp_quality(Grasp(sfc, Vec3::Zero(), 0.03), options);
  ASSERT_TRUE(q_sfc.l1.epsilon.force_closure);
  EXPECT_GE(q_fa.l1.epsilon.epsilon, q_sfc.l1.epsilon.epsilon - 1e-12);
  EXPECT_GE(q_fa.linf.epsilon.epsilon, q_sfc.linf.epsilon.epsilon - 1e-12);
  EXPECT_GT(*q_fa.l1.volume.volume, *q_sfc.l1.volume.volume);
}

}  // namespace
}  // namespace softgrasp
