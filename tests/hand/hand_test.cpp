#include "softgrasp/hand/hand.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "softgrasp/core/error.hpp"

namespace softgrasp::hand {
namespace {

using ::testing::HasSubstr;

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(x, y, z);
  return t;
}

// A planar arm: base → (j1 about z) → upper → (j2 about z, 0.3 m along x) → fore, plus a
// second branch base → (prismatic p along y) → slider, and a fixed tool on fore.
struct Arm {
  std::vector<Link> links{
      {"base", {}, {}}, {"upper", {}, {}}, {"fore", {}, {}}, {"slider", {}, {}}, {"tool", {}, {}}};
  std::vector<Joint> joints{
      {"j1", JointType::kRevolute, 0, 1, translation(0, 0, 0.1), Vec3::UnitZ(), -2.0, 2.0},
      {"j2", JointType::kRevolute, 1, 2, translation(0.3, 0, 0), Vec3::UnitZ(), -2.0, 2.0},
      {"p", JointType::kPrismatic, 0, 3, Eigen::Isometry3d::Identity(), Vec3::UnitY(), 0.0, 0.1},
      {"t", JointType::kFixed, 2, 4, translation(0.2, 0, 0), Vec3::UnitZ(), 0.0, 0.0}};
  std::vector<Dof> dofs{{"shoulder", -1.0, 1.0, {{0, 1.0, 0.0}}},
                        {"elbow", -0.5, 0.5, {{1, 2.0, 0.1}}},
                        {"slide", 0.0, 0.05, {{2, 1.0, 0.0}}}};
  Hand make() const { return Hand("arm", links, joints, dofs); }
};

// Hand-derived planar forward kinematics: fore at the end of a 0.3 m upper arm, angles add.
TEST(Hand, ForwardKinematicsMatchesPlanarClosedForm) {
  const Hand hand = Arm{}.make();
  const double q1 = 0.4, e = 0.25;
  const double q2 = 2.0 * e + 0.1;  // coupling: ratio 2, offset 0.1
  Eigen::Isometry3d base = translation(1.0, -1.0, 0.5);
  base.linear() = Eigen::AngleAxisd(0.7, Vec3::UnitX()).matrix();
  const auto poses = hand.link_poses(base, Eigen::Vector3d(q1, e, 0.03));
  ASSERT_EQ(poses.size(), 5u);
  const Vec3 fore_local(0.3 * std::cos(q1), 0.3 * std::sin(q1), 0.1);
  EXPECT_NEAR((poses[2].translation() - base * fore_local).norm(), 0.0, 1e-14);
  const Eigen::Matrix3d r = base.linear() * Eigen::AngleAxisd(q1 + q2, Vec3::UnitZ()).matrix();
  EXPECT_NEAR((poses[2].linear() - r).norm(), 0.0, 1e-14);
  const Vec3 tool_local = fore_local + 0.2 * Vec3(std::cos(q1 + q2), std::sin(q1 + q2), 0.0);
  EXPECT_NEAR((poses[4].translation() - base * tool_local).norm(), 0.0, 1e-14);
  EXPECT_NEAR((poses[3].translation() - base * Vec3(0, 0.03, 0)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(poses[0].isApprox(base));
  const Eigen::VectorXd q = hand.joint_values(Eigen::Vector3d(q1, e, 0.03));
  EXPECT_DOUBLE_EQ(q(1), q2);
  EXPECT_DOUBLE_EQ(q(3), 0.0);
}

TEST(Hand, LookupsFingersAndClamp) {
  const Hand hand = Arm{}.make();
  EXPECT_EQ(hand.link_index("fore"), 2);
  EXPECT_EQ(hand.dof_index("slide"), 2);
  EXPECT_EQ(hand.joint_index("t"), 3);
  EXPECT_EQ(hand.root_link(), 0);
  EXPECT_EQ(hand.parent_joint(4), 3);
  EXPECT_EQ(hand.leaf_links(), (std::vector<int>{3, 4}));
  EXPECT_EQ(hand.fingers(), (std::vector<std::vector<int>>{{2}, {0, 1}}));
  const Eigen::VectorXd c = hand.clamp_to_limits(Eigen::Vector3d(5.0, std::nan(""), -1.0));
  EXPECT_EQ(c, Eigen::Vector3d(1.0, -0.5, 0.0));
}

TEST(Hand, RejectsUnknownNamesWithAHint) {
  const Hand hand = Arm{}.make();
  try {
    (void)hand.link_index("hand");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown link 'hand' (links: base, upper, fore"));
  }
  EXPECT_THROW((void)hand.dof_index("wrist"), InvalidInput);
  EXPECT_THROW((void)hand.joint_index("j9"), InvalidInput);
}

TEST(Hand, RejectsDofValuesOutsideLimitsOrOfWrongSize) {
  const Hand hand = Arm{}.make();
  try {
    (void)hand.link_poses(Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.0, 0.7, 0.0));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "dof 'elbow': value 0.7 outside its limits [-0.5, 0.5]");
  }
  EXPECT_THROW(
      (void)hand.link_poses(Eigen::Isometry3d::Identity(), Eigen::Vector3d(std::nan(""), 0.0, 0.0)),
      InvalidInput);
  try {
    (void)hand.link_poses(Eigen::Isometry3d::Identity(), Eigen::Vector2d(0.0, 0.0));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected 3 values, got 2"));
  }
  EXPECT_THROW((void)hand.clamp_to_limits(Eigen::VectorXd(1)), InvalidInput);
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.5;
  EXPECT_THROW((void)hand.link_poses(sheared, Eigen::Vector3d::Zero()), InvalidInput);
}

void expect_rejected(const std::function<void(Arm&)>& edit, const std::string& message) {
  Arm arm;
  edit(arm);
  try {
    (void)arm.make();
    FAIL() << "expected InvalidInput containing: " << message;
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr(message));
  }
}

TEST(Hand, ConstructionRejectsInvalidModels) {
  expect_rejected([](Arm& a) { a.links[1].name = "base"; }, "link 1: duplicate name 'base'");
  expect_rejected([](Arm& a) { a.joints[1].name = ""; }, "joint 1: name must not be empty");
  expect_rejected([](Arm& a) { a.dofs[1].name = "shoulder"; }, "duplicate name 'shoulder'");
  expect_rejected([](Arm& a) { a.joints[0].child_link = 7; },
                  "child_link must be in [0, 5), got 7");
  expect_rejected([](Arm& a) { a.joints[0].parent_link = 1; },
                  "parent_link and child_link are both 1");
  expect_rejected([](Arm& a) { a.joints[2].child_link = 2; },
                  "link 'fore' already has parent joint 'j2'");
  expect_rejected([](Arm& a) { a.joints.pop_back(); }, "exactly one root link");
  expect_rejected(
      [](Arm& a) {  // upper ↔ fore cycle detached from the root
        a.joints[0].child_link = 3;
        a.joints[2].child_link = 1;
        a.joints[2].parent_link = 2;
      },
      "not connected to the root link");
  expect_rejected([](Arm& a) { a.joints[0].axis = Vec3(1, 1, 0); }, "axis must be a unit vector");
  expect_rejected([](Arm& a) { a.joints[1].lower = 3.0; }, "lower <= upper, got [3, 2]");
  expect_rejected([](Arm& a) { a.joints[1].origin.linear() *= 2.0; }, "finite rigid transform");
  expect_rejected([](Arm& a) { a.dofs[0].upper = std::nan(""); }, "dof 'shoulder': limits");
  expect_rejected([](Arm& a) { a.dofs[2].joints.clear(); }, "dof 'slide': drives no joint");
  expect_rejected([](Arm& a) { a.dofs[2].joints[0].joint = 9; },
                  "coupled joint index must be in [0, 4), got 9");
  expect_rejected([](Arm& a) { a.dofs[2].joints[0].joint = 3; },
                  "drives joint 't', which is fixed");
  expect_rejected([](Arm& a) { a.dofs[1].joints[0].ratio = 0.0; }, "finite non-zero ratio");
  expect_rejected([](Arm& a) { a.dofs[2].joints[0].joint = 1; },
                  "joint 'j2' is already driven by dof 'elbow'");
  expect_rejected([](Arm& a) { a.dofs.pop_back(); }, "prismatic joint 'p' is driven by no dof");
  expect_rejected(
      [](Arm& a) {
        a.links.clear();
        a.joints.clear();
        a.dofs.clear();
      },
      "at least one link");
  expect_rejected(
      [](Arm& a) {
        a.links[4].soft_pad = SoftPad{};
        a.links[4].soft_pad->material.poissons_ratio = 0.5;
      },
      "link 'tool'.soft_pad.material");
}

}  // namespace
}  // namespace softgrasp::hand
