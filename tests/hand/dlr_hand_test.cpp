#include "softgrasp/hand/dlr_hand.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "softgrasp/core/error.hpp"

namespace softgrasp::hand {
namespace {

using ::testing::HasSubstr;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST(DlrHand, Structure) {
  const Hand hand = make_dlr_two_finger_hand();
  EXPECT_EQ(hand.name(), "dlr_two_finger");
  EXPECT_EQ(hand.links().size(), 7u);
  EXPECT_EQ(hand.joints().size(), 6u);
  EXPECT_EQ(hand.num_dofs(), 4);
  EXPECT_EQ(hand.leaf_links(),
            (std::vector<int>{hand.link_index("f0_distal"), hand.link_index("f1_distal")}));
  EXPECT_EQ(hand.fingers(), (std::vector<std::vector<int>>{{0, 1}, {2, 3}}));
  for (const Link& link : hand.links()) {
    EXPECT_EQ(link.soft_pad.has_value(), link.name.ends_with("_distal")) << link.name;
    EXPECT_EQ(link.geometry.size(), 1u);
  }
  const SoftPad& pad =
      *hand.links()[static_cast<std::size_t>(hand.link_index("f0_distal"))].soft_pad;
  EXPECT_DOUBLE_EQ(pad.material.youngs_modulus, 0.8e6);  // paper §IV-D
  EXPECT_DOUBLE_EQ(hand.dofs()[1].upper, 100.0 * kDeg);
}

// At q = 0 each finger is straight, splayed outward by the mount tilt τ: the distal axis sits
// at (±(s + (L1 + L2) sin τ), 0, (L1 + L2) cos τ); the middle DOF turns the distal link by
// (1 + 1.047619)·q relative to the proximal one.
TEST(DlrHand, ForwardKinematicsClosedForm) {
  const DlrHandOptions o;
  const Hand hand = make_dlr_two_finger_hand(o);
  const double tau = o.mount_tilt * kDeg, s = 0.5 * o.base_separation;
  const double l = o.proximal_length + o.middle_length;
  auto poses = hand.link_poses(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(4));
  const int d0 = hand.link_index("f0_distal"), d1 = hand.link_index("f1_distal");
  EXPECT_NEAR((poses[static_cast<std::size_t>(d0)].translation() -
               Vec3(s + l * std::sin(tau), 0, l * std::cos(tau)))
                  .norm(),
              0.0, 1e-15);
  EXPECT_NEAR((poses[static_cast<std::size_t>(d1)].translation() -
               Vec3(-s - l * std::sin(tau), 0, l * std::cos(tau)))
                  .norm(),
              0.0, 1e-15);

  const double q1 = 0.3, q2 = 0.5;
  poses = hand.link_poses(Eigen::Isometry3d::Identity(), Eigen::Vector4d(q1, q2, 0, 0));
  // finger 0 in the x–z plane: a link at angle φ from +z toward −x (closing) points along
  // (−sin φ, 0, cos φ); angles: proximal q1 − τ, middle q1 + q2 − τ, distal + 1.047619·q2
  auto dir = [](double phi) { return Vec3(-std::sin(phi), 0.0, std::cos(phi)); };
  const Vec3 distal =
      Vec3(s, 0, 0) + o.proximal_length * dir(q1 - tau) + o.middle_length * dir(q1 + q2 - tau);
  const auto& x_d0 = poses[static_cast<std::size_t>(d0)];
  EXPECT_NEAR((x_d0.translation() - distal).norm(), 0.0, 1e-15);
  EXPECT_NEAR((x_d0.linear().col(0) - dir(q1 + q2 * (1 + o.distal_ratio) - tau)).norm(), 0.0,
              1e-15);
}

bool inside_cube(const Vec3& p, const Vec3& centre, double half, double margin) {
  return ((p - centre).cwiseAbs().array() < half - margin).all();
}

// The pinch touches each pad at the requested location: FK of the returned DOFs puts the pad's
// site (fem::pad_contact_site) on the cube face x = ±25 mm with its outward normal along ∓x;
// no vertex of the link boxes or of the pad surfaces is inside the cube (1 µm margin).
TEST(DlrHand, CubePinchAtAllThreeLocations) {
  const DlrHandOptions o;
  const Hand hand = make_dlr_two_finger_hand(o);
  for (auto location :
       {fem::PadLocation::kFlat, fem::PadLocation::kIntermediate, fem::PadLocation::kRound}) {
    SCOPED_TRACE(fem::to_string(location));
    const CubePinch pinch = dlr_cube_pinch(o, location, 0.05);
    const auto poses =
        hand.link_poses(Eigen::Isometry3d::Identity(), pinch.dof_values);  // in limits
    const fem::PadContactSite site = fem::pad_contact_site(o.pad, location);
    const Vec3 centre = pinch.object_pose.translation();
    EXPECT_NEAR(centre.x(), 0.0, 1e-15);
    for (int f = 0; f < 2; ++f) {
      const int link = hand.link_index(f == 0 ? "f0_distal" : "f1_distal");
      const SoftPad& pad = *hand.links()[static_cast<std::size_t>(link)].soft_pad;
      const Eigen::Isometry3d x_wp = poses[static_cast<std::size_t>(link)] * pad.placement;
      const Vec3 p = x_wp * site.point, n = x_wp.linear() * site.normal;
      EXPECT_NEAR((p - pinch.contact_points[static_cast<std::size_t>(f)]).norm(), 0.0, 1e-12);
      EXPECT_NEAR((n - pinch.contact_normals[static_cast<std::size_t>(f)]).norm(), 0.0, 1e-12);
      EXPECT_NEAR(std::abs(p.x()), 0.025, 1e-12);
      EXPECT_NEAR(p.z(), centre.z(), 1e-12);
      const Vec3 local = poses[static_cast<std::size_t>(link)].inverse() * p;
      EXPECT_NEAR(pad_location_angle(pad, local), site.angle / kDeg, 1e-6);
    }
    for (std::size_t l = 0; l < hand.links().size(); ++l) {
      const Link& link = hand.links()[l];
      std::vector<object::TriangleMesh> meshes = link.geometry;
      if (link.soft_pad) meshes.push_back(pad_surface(*link.soft_pad));
      for (const auto& mesh : meshes) {
        const object::TriangleMesh world = mesh.transformed(poses[l]);
        for (Eigen::Index v = 0; v < world.num_vertices(); ++v) {
          ASSERT_FALSE(inside_cube(world.vertices().row(v).transpose(), centre, 0.025, 1e-6))
              << link.name << " vertex " << v;
        }
      }
    }
    std::printf("pinch %s: base %.3f deg, middle %.3f deg, cube centre z %.4f m\n",
                fem::to_string(location), pinch.dof_values(0) / kDeg, pinch.dof_values(1) / kDeg,
                centre.z());
  }
}

// Closing the base DOF of finger 0 toward the flat pinch (middle DOF held at its pinch value):
// the pad stays clear of the cube face x = 25 mm until the pinch angle, where its flat point
// touches (pad_surface vertices; 1 mm grid, so "touches" to the 0.1 µm of the surface's
// vertex at the flat point).
TEST(DlrHand, ClosingTheBaseDofTouchesAtTheFlatLocation) {
  const DlrHandOptions o;
  const Hand hand = make_dlr_two_finger_hand(o);
  const CubePinch pinch = dlr_cube_pinch(o, fem::PadLocation::kFlat, 0.05);
  const int link = hand.link_index("f0_distal");
  const object::TriangleMesh pad =
      pad_surface(*hand.links()[static_cast<std::size_t>(link)].soft_pad);
  auto clearance = [&](double base) {
    Eigen::VectorXd q = pinch.dof_values;
    q(0) = base;
    const auto poses = hand.link_poses(Eigen::Isometry3d::Identity(), q);
    const object::TriangleMesh world = pad.transformed(poses[static_cast<std::size_t>(link)]);
    return world.vertices().col(0).minCoeff() - 0.025;
  };
  for (double base = -20.0 * kDeg; base < pinch.dof_values(0) - 0.5 * kDeg; base += kDeg) {
    EXPECT_GT(clearance(base), 0.0) << base / kDeg;
  }
  EXPECT_NEAR(clearance(pinch.dof_values(0)), 0.0, 1e-7);
}

TEST(DlrHand, RejectsInvalidOptions) {
  DlrHandOptions o;
  o.mount_tilt = 95.0;
  EXPECT_THROW((void)make_dlr_two_finger_hand(o), InvalidInput);
  o = DlrHandOptions{};
  o.middle_length = 0.0;
  EXPECT_THROW((void)make_dlr_two_finger_hand(o), InvalidInput);
  o = DlrHandOptions{};
  o.pad.thickness = -1.0;
  EXPECT_THROW((void)make_dlr_two_finger_hand(o), InvalidInput);
  EXPECT_THROW((void)dlr_cube_pinch(DlrHandOptions{}, fem::PadLocation::kFlat, -0.05),
               InvalidInput);
  try {
    (void)dlr_cube_pinch(DlrHandOptions{}, fem::PadLocation::kFlat, 0.5);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("no finger configuration within the joint limits"));
  }
}

}  // namespace
}  // namespace softgrasp::hand
