#include "softgrasp/hand/joint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace softgrasp::hand {
namespace {

// Closed forms: rotation by q about e_z maps e_x to (cos q, sin q, 0); tolerances are rounding.
TEST(JointTransform, RevoluteAboutZAfterOrigin) {
  Joint j;
  j.type = JointType::kRevolute;
  j.origin.translation() = Vec3(1.0, 2.0, 3.0);
  j.axis = Vec3::UnitZ();
  const double q = 0.3;
  const Eigen::Isometry3d x = joint_transform(j, q);
  const Vec3 p = x * Vec3(1.0, 0.0, 0.0);
  EXPECT_NEAR((p - Vec3(1.0 + std::cos(q), 2.0 + std::sin(q), 3.0)).norm(), 0.0, 1e-15);
}

TEST(JointTransform, PrismaticTranslatesAlongAxisInJointFrame) {
  Joint j;
  j.type = JointType::kPrismatic;
  j.origin.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).matrix();
  j.axis = Vec3::UnitX();
  // joint x axis is the parent's y axis
  const Vec3 p = joint_transform(j, 0.25) * Vec3::Zero();
  EXPECT_NEAR((p - Vec3(0.0, 0.25, 0.0)).norm(), 0.0, 1e-15);
}

TEST(JointTransform, FixedIgnoresValue) {
  Joint j;
  j.type = JointType::kFixed;
  j.origin.translation() = Vec3(0.1, 0.0, 0.0);
  EXPECT_TRUE(joint_transform(j, 5.0).isApprox(j.origin));
  EXPECT_STREQ(to_string(JointType::kFixed), "fixed");
  EXPECT_STREQ(to_string(JointType::kRevolute), "revolute");
  EXPECT_STREQ(to_string(JointType::kPrismatic), "prismatic");
}

}  // namespace
}  // namespace softgrasp::hand
