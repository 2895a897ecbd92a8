#include "softgrasp/grasp/contact_detection.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/hand/dlr_hand.hpp"
#include "softgrasp/object/primitives.hpp"

namespace softgrasp::grasp {
namespace {

using ::testing::HasSubstr;

// A one-link "finger": a unit-ish tetrahedron of points around its origin, 2 mm across.
object::TriangleMesh finger_tip(double size = 0.002) {
  PointMatrix v(4, 3);
  v << 0, 0, 0, size, 0, 0, 0, size, 0, 0, 0, size;
  object::FaceMatrix f(4, 3);
  f << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return object::TriangleMesh(v, f);
}

// palm + one finger link on a joint of the given type along/about `axis`, at `origin`.
hand::Hand one_joint_hand(hand::JointType type, const Vec3& axis, const Vec3& origin,
                          double lower, double upper, const Vec3& tip_offset) {
  std::vector<hand::Link> links(2);
  links[0].name = "palm";
  links[1].name = "finger";
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = tip_offset;
  links[1].geometry.push_back(finger_tip().transformed(shift));
  hand::Joint j;
  j.name = "j";
  j.type = type;
  j.parent_link = 0;
  j.child_link = 1;
  j.origin.translation() = origin;
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  hand::Dof d;
  d.name = "q";
  d.lower = lower;
  d.upper = upper;
  d.joints = {{0, 1.0, 0.0}};
  return hand::Hand("test hand", std::move(links), {j}, {d});
}

Scene box_scene(hand::Hand h, const Vec3& box_centre, const Vec3& box_size) {
  Scene s(std::move(h), object::Object::from_primitive("box", object::Primitive::box(box_size),
                                                       "wood"));
  s.object_pose.translation() = box_centre;
  s.link_material = "wood";
  s.joints.dof_values = Eigen::VectorXd::Zero(1);
  s.joints.close_until_contact = true;
  s.joints.close_directions = {1};
  return s;
}

TEST(GraspContactDetection, PrismaticFingerStopsAtTheFace) {
  // the finger's leading vertex starts at x = 0.002 and moves along +x; the box face is at
  // x = 0.1 − 0.02 = 0.08: contact at q = 0.078 (conservative advancement stops within tol)
  Scene s = box_scene(one_joint_hand(hand::JointType::kPrismatic, Vec3::UnitX(), Vec3::Zero(),
                                     0.0, 0.5, Vec3::Zero()),
                      Vec3(0.1, 0.0, 0.0), Vec3(0.04, 0.04, 0.04));
  const ContactDetectionResult r = detect_contacts(s);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_NEAR(r.dof_values(0), 0.078, s.contact_tolerance);
  EXPECT_LE(r.dof_values(0), 0.078);  // never through the face
  const DetectedContact& c = r.contacts[0];
  EXPECT_EQ(c.link_name, "finger");
  EXPECT_FALSE(c.soft);
  // in the object frame: on the face x = −0.02, normal into the box (+x)
  EXPECT_NEAR(c.position.x(), -0.02, 1e-12);
  EXPECT_NEAR((c.normal - Vec3::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_EQ(c.surface.kind, object::LocalSurface::Kind::kPlane);
}

TEST(GraspContactDetection, RevoluteFingerTouchesAtTheAnalyticAngle) {
  // a link rotating about z at the origin with its tip points at radius 0.05 along +x
  // (vertices at x = 0.05 … 0.052); a box face at y = 0.02 (box centred at y = 0.04): the
  // farthest vertex (0.052, 0, 0) first reaches y = 0.02 at sin q = 0.02 / 0.052, but the
  // vertex (0.05, 0.002, 0) is ahead: it reaches y = 0.02 when 0.05 sin q + 0.002 cos q = 0.02
  Scene s = box_scene(one_joint_hand(hand::JointType::kRevolute, Vec3::UnitZ(), Vec3::Zero(),
                                     0.0, 1.5, Vec3(0.05, 0.0, 0.0)),
                      Vec3(0.05, 0.04, 0.0), Vec3(0.1, 0.04, 0.04));
  const ContactDetectionResult r = detect_contacts(s);
  ASSERT_EQ(r.contacts.size(), 1u);
  // solve 0.05 sin q + 0.002 cos q = 0.02 for the vertex (0.05, 0.002): R sin(q + φ) = 0.02
  const double R = std::hypot(0.05, 0.002);
  const double q_vertex = std::asin(0.02 / R) - std::atan2(0.002, 0.05);
  const double q_far = std::asin(0.02 / 0.052);
  const double q_expected = std::min(q_vertex, q_far);
  // the stop is within the distance tolerance: at the vertex's approach speed dy/dq ≈ 0.046 m/rad
  // (> 0.04) that is within tol / 0.04 rad
  EXPECT_NEAR(r.dof_values(0), q_expected, s.contact_tolerance / 0.04);
  EXPECT_LE(r.dof_values(0), q_expected + 1e-12);
  EXPECT_NEAR(r.contacts[0].position.y(), -0.02, 1e-12);  // on the face y = 0.02 (object frame)
}

TEST(GraspContactDetection, FingerThatNeverTouchesIsAnError) {
  Scene s = box_scene(one_joint_hand(hand::JointType::kPrismatic, Vec3::UnitX(), Vec3::Zero(),
                                     0.0, 0.05, Vec3::Zero()),
                      Vec3(0.1, 0.0, 0.0), Vec3(0.04, 0.04, 0.04));
  EXPECT_THAT([&] { detect_contacts(s); },
              ::testing::ThrowsMessage<InvalidInput>(
                  HasSubstr("finger 'finger' reached its joint limits without touching object "
                            "'box'")));
  s.allow_missing_contacts = true;
  // allowed to miss, but then nothing touches at all
  EXPECT_THAT([&] { detect_contacts(s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("no link touches object 'box'")));
}

TEST(GraspContactDetection, GivenJointsReportLinksWithinTolerance) {
  Scene s = box_scene(one_joint_hand(hand::JointType::kPrismatic, Vec3::UnitX(), Vec3::Zero(),
                                     0.0, 0.5, Vec3::Zero()),
                      Vec3(0.1, 0.0, 0.0), Vec3(0.04, 0.04, 0.04));
  s.joints.close_until_contact = false;
  s.joints.dof_values(0) = 0.078 + 0.5 * s.contact_tolerance;  // overlapping by tol/2
  const ContactDetectionResult r = detect_contacts(s);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_NEAR(r.contacts[0].distance, -0.5 * s.contact_tolerance, 1e-12);
  s.joints.dof_values(0) = 0.07;  // 8 mm away
  EXPECT_THAT([&] { detect_contacts(s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("closest 8 mm")));
}

TEST(GraspContactDetection, DlrHandClosesOnACubeWithBothPads) {
  // the built-in hand's flat-location pinch pose: closing from the open hand touches both pads
  const hand::DlrHandOptions options;
  const hand::CubePinch pinch = hand::dlr_cube_pinch(options, fem::PadLocation::kFlat, 0.05);
  Scene s(hand::make_dlr_two_finger_hand(options),
          object::Object::from_primitive("cube", object::Primitive::box(Vec3::Constant(0.05)),
                                         "plastic"));
  s.object_pose = pinch.object_pose;
  s.joints.dof_values = s.hand.clamp_to_limits(Eigen::VectorXd::Zero(s.hand.num_dofs()));
  s.joints.close_until_contact = true;
  const ContactDetectionResult r = detect_contacts(s);
  ASSERT_EQ(r.contacts.size(), 2u);
  for (const DetectedContact& c : r.contacts) {
    EXPECT_TRUE(c.soft) << c.link_name;
    // on a side face x = ±0.025 of the cube, pushing into it
    EXPECT_NEAR(std::abs(c.position.x()), 0.025, 1e-12) << c.link_name;
    EXPECT_NEAR(std::abs(c.normal.x()), 1.0, 1e-12) << c.link_name;
    EXPECT_LT(c.normal.x() * c.position.x(), 0.0) << c.link_name;
    EXPECT_LE(std::abs(c.distance), s.contact_tolerance) << c.link_name;
  }
  // the mirror-symmetric hand and pose give mirror contacts
  EXPECT_NEAR(r.contacts[0].position.x(), -r.contacts[1].position.x(), 1e-6);
  EXPECT_NEAR(r.contacts[0].pad_angle, r.contacts[1].pad_angle, 1e-3);
}

TEST(GraspContactDetection, WarnsWhenAPaddedLinksRigidGeometryOverlapsTheObject) {
  // a finger moving along −z with the default pad (flat point at z = −C = −8 mm in its frame)
  // and a rigid vertex sticking out 0.5 mm beyond the pad: the pad stops the finger, the vertex
  // is then 0.5 mm inside the box (less the ≤ 1e-5 m the pad stops short of touching)
  hand::Hand h = one_joint_hand(hand::JointType::kPrismatic, -Vec3::UnitZ(), Vec3::Zero(), 0.0,
                                0.5, Vec3(0.0, 0.0, -0.0085));
  std::vector<hand::Link> links = h.links();
  links[1].soft_pad = hand::SoftPad{};
  Scene s = box_scene(hand::Hand("padded", links, h.joints(), h.dofs()), Vec3(0.0, 0.0, -0.1),
                      Vec3(0.04, 0.04, 0.04));
  s.link_material = "wood";
  s.object = object::Object::from_primitive("box", object::Primitive::box(Vec3::Constant(0.04)),
                                            "plastic");
  const ContactDetectionResult r = detect_contacts(s);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_TRUE(r.contacts[0].soft);
  // the box top is at z = −0.08: the pad's flat point reaches it at q = 0.072
  EXPECT_NEAR(r.dof_values(0), 0.072, s.contact_tolerance);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_THAT(r.warnings[0], HasSubstr("its rigid geometry overlaps object 'box' by 0.49"));
}

}  // namespace
}  // namespace softgrasp::grasp
