#include "softgrasp/grasp/grasp_analysis.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/hand/dlr_hand.hpp"
#include "softgrasp/object/primitives.hpp"

namespace softgrasp::grasp {
namespace {

using ::testing::HasSubstr;

constexpr double kCube = 0.05;

// The built-in hand holding the 50 mm cube at the flat pad location (hand::dlr_cube_pinch),
// with a coarse pad mesh so the test runs in seconds.
Scene pinch_scene() {
  const hand::DlrHandOptions options;
  const hand::CubePinch pinch = hand::dlr_cube_pinch(options, fem::PadLocation::kFlat, kCube);
  Scene s(hand::make_dlr_two_finger_hand(options),
          object::Object::from_primitive("cube", object::Primitive::box(Vec3::Constant(kCube)),
                                         "plastic"));
  s.object_pose = pinch.object_pose;
  s.joints.dof_values = pinch.dof_values;
  s.grip.total = 10.0;
  s.models = {{ModelChoice::kPoint, 0.0},
              {ModelChoice::kSoftFinger, 0.002},
              {ModelChoice::kSoftFingerFem, 0.0},
              {ModelChoice::kFiniteArea, 0.0}};
  s.fem.elements_across_contact = 2.0;
  s.compute_volumes = false;
  s.wrench_sets.ellipsoid_points = 20;
  return s;
}

const GraspAnalysis& pinch_analysis() {
  static const GraspAnalysis a = analyze_grasp(pinch_scene());
  return a;
}

double epsilon_l1(const GraspAnalysis& a, std::size_t e) {
  EXPECT_TRUE(a.evaluations.at(e).quality.has_value()) << a.evaluations.at(e).reason;
  return a.evaluations.at(e).quality->l1.epsilon.epsilon;
}

TEST(GraspAnalysis, PinchContactsSitAtTheFaceCentres) {
  const GraspAnalysis& a = pinch_analysis();
  ASSERT_EQ(a.detection.contacts.size(), 2u);
  ASSERT_TRUE(a.complete());
  for (std::size_t i = 0; i < 2; ++i) {
    const DetectedContact& c = a.detection.contacts[i];
    EXPECT_TRUE(c.soft);
    EXPECT_EQ(c.pad_location, fem::PadLocation::kFlat);
    // dlr_cube_pinch puts the pad's flat point on the face centre (its own test: 1e-12)
    EXPECT_NEAR(std::abs(c.position.x()), kCube / 2, 1e-9);
    EXPECT_NEAR(c.position.y(), 0.0, 1e-6);
    EXPECT_NEAR(c.position.z(), 0.0, 1e-6);
    EXPECT_NEAR(c.pad_angle, 0.0, 1e-3);
    // the total grip split equally
    EXPECT_DOUBLE_EQ(a.normal_forces[i], 5.0);
    // rubber pad on plastic (GraspIt! table)
    EXPECT_DOUBLE_EQ(a.friction_coefficients[i], 1.0);
  }
  // the mirror finger's FEM problem is the first one's: solved once
  ASSERT_TRUE(a.fem[0] && a.fem[1]);
  EXPECT_FALSE(a.fem[0]->solution.reused);
  EXPECT_TRUE(a.fem[1]->solution.reused);
  EXPECT_DOUBLE_EQ(a.fem[0]->solution.e_z, a.fem[1]->solution.e_z);
  // torque scale: the cube's max radius about its centroid
  EXPECT_NEAR(a.torque_scale, kCube * std::sqrt(3.0) / 2, 1e-15);
}

TEST(GraspAnalysis, FemPatchMatchesADirectPadSolve) {
  // the same pad, graded at the flat location for 5 N, pressed on its tangent plane directly
  const GraspAnalysis& a = pinch_analysis();
  fem::PadFingertipOptions o;
  o.location = fem::PadLocation::kFlat;
  o.flat_angle = std::clamp(a.detection.contacts[0].pad_angle, 0.0, 89.0);
  o.expected_force = 5.0;
  o.elements_across_contact = 2.0;
  const fem::TetMesh mesh = fem::make_pad_fingertip(o);
  fem::LinearContactSolver solver(mesh, {0.8e6, 0.3});
  fem::PlaneContactOptions po;
  po.normal_force = 5.0;
  const fem::PlaneContactResult r = solver.solve(fem::pad_contact_site(o, o.location).plane, po);
  ASSERT_EQ(r.status, fem::SolveStatus::kConverged);
  ASSERT_EQ(a.fem[0]->mesh_nodes, mesh.num_nodes());
  // same mesh and problem up to the ~1e-12 m difference between the analytic tangent plane and
  // the one the pipeline derives from the cube face: 1e-6 relative
  EXPECT_NEAR(a.fem[0]->solution.e_z, r.patch.e_z, 1e-6 * r.patch.e_z);
  EXPECT_NEAR(a.fem[0]->solution.contact_radius, r.patch.contact_radius,
              1e-6 * r.patch.contact_radius);
}

TEST(GraspAnalysis, ModelsSideBySide) {
  const GraspAnalysis& a = pinch_analysis();
  ASSERT_EQ(a.evaluations.size(), 4u);
  // two opposing point contacts cannot resist torsion about the grasp axis (REFERENCES §2)
  EXPECT_NEAR(epsilon_l1(a, 0), 0.0, 1e-12);
  // the given-e_z soft finger against the same grasp built by hand at the face centres
  const double mu = 1.0;
  const Grasp by_hand({Contact::soft_finger(Vec3(kCube / 2, 0, 0), -Vec3::UnitX(), mu, 0.002),
                       Contact::soft_finger(Vec3(-kCube / 2, 0, 0), Vec3::UnitX(), mu, 0.002)},
                      Vec3::Zero(), kCube * std::sqrt(3.0) / 2);
  QualityOptions q;
  q.wrench_sets.ellipsoid_points = 20;
  q.compute_volumes = false;
  const double expected = compute_grasp_quality(by_hand, q).l1.epsilon.epsilon;
  // contact positions agree to 1e-6 m (the pinch solve): epsilon to 1e-5 relative
  EXPECT_NEAR(epsilon_l1(a, 1), expected, 1e-5 * expected);
  // finite area = soft finger at the COP + extra unit normal forces: its hull contains the
  // soft finger's, so epsilon can only grow
  const double sfc_fem = epsilon_l1(a, 2);
  const double finite = epsilon_l1(a, 3);
  EXPECT_GT(sfc_fem, 0.0);
  EXPECT_GE(finite, sfc_fem - 1e-12);
  // golden value of this coarse pad (a regression check, 1e-3 relative: a change of the pad
  // mesher or solver moves it; the default mesh gives e_z = 2.26 mm at 5 N, the paper's pads
  // 1.5–3 mm over 0–25 N, Fig. 3)
  EXPECT_NEAR(1e3 * a.fem[0]->solution.e_z, 3.0643, 3e-3);
}

TEST(GraspAnalysis, PerLinkForcesAndTheirErrors) {
  Scene s = pinch_scene();
  s.models = {{ModelChoice::kPoint, 0.0}};
  s.grip.per_link = {{"f0_distal", 3.0}, {"f1_distal", 7.0}};
  const GraspAnalysis a = analyze_grasp(s);
  ASSERT_EQ(a.normal_forces.size(), 2u);
  EXPECT_DOUBLE_EQ(a.normal_forces[0], 3.0);
  EXPECT_DOUBLE_EQ(a.normal_forces[1], 7.0);
  // point contacts only: no FEM is run
  EXPECT_FALSE(a.fem[0].has_value());
  s.grip.per_link = {{"f0_distal", 3.0}};
  EXPECT_THAT([&] { analyze_grasp(s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("no force for contact link 'f1_distal'")));
  s.grip.per_link = {{"no_such_link", 3.0}};
  EXPECT_THAT([&] { analyze_grasp(s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("unknown link 'no_such_link'")));
}

TEST(GraspAnalysis, RejectsJointsOutsideTheirLimits) {
  Scene s = pinch_scene();
  s.joints.dof_values(0) = 3.0;
  EXPECT_THAT([&] { analyze_grasp(s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("outside its limits")));
}

// Linearisation settings the wrench sets cannot use are scene errors up front, not per-model
// "not computed" reasons after the FEM has run.
TEST(GraspAnalysis, RejectsUnusableWrenchSetSettings) {
  Scene s = pinch_scene();
  s.wrench_sets.cone_edges = 2;
  EXPECT_THAT([&] { analyze_grasp(s); }, ::testing::ThrowsMessage<InvalidInput>(
                                             HasSubstr("quality.cone_edges: must be >= 3, got 2")));
  s = pinch_scene();
  s.wrench_sets.ellipsoid_pattern = EllipsoidPattern::kGraspIt20;
  s.wrench_sets.ellipsoid_points = 12;
  EXPECT_THAT([&] { analyze_grasp(s); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr(
                  "quality.ellipsoid_points: must be 20 for GraspIt!'s pattern, got 12")));
}

TEST(GraspAnalysis, NonConvergedFemLeavesItsModelsWithoutQuality) {
  Scene s = pinch_scene();
  s.fem.max_iterations = 1;
  const GraspAnalysis a = analyze_grasp(s);
  EXPECT_FALSE(a.complete());
  ASSERT_TRUE(a.fem[0]);
  EXPECT_FALSE(a.fem[0]->solution.converged());
  EXPECT_TRUE(a.evaluations[0].quality.has_value());   // pcwf needs no FEM
  EXPECT_FALSE(a.evaluations[2].quality.has_value());  // sfc_fem
  EXPECT_THAT(a.evaluations[2].reason, HasSubstr("did not converge"));
}

}  // namespace
}  // namespace softgrasp::grasp
