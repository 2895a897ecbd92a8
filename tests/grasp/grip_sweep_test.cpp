// The grip-force sweep (softgrasp/grasp/grip_sweep.hpp) against what it stands for: its totals
// against their formula, per-link forces against the proportional split, and every point against
// a direct analyze_grasp of the scene with that grip and the joints held (bit for bit).

#include "softgrasp/grasp/grip_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/hand/dlr_hand.hpp"
#include "softgrasp/object/primitives.hpp"

namespace softgrasp::grasp {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// The built-in DLR-style hand closing on a 50 mm cube (examples/scene_dlr_cube.json) with a
// coarse pad mesh and 20-point ellipsoids, so one analysis takes well under a second.
Scene closing_scene() {
  Scene s(hand::make_dlr_two_finger_hand(),
          object::Object::from_primitive("cube", object::Primitive::box(Vec3::Constant(0.05)),
                                         "plastic"));
  s.object_pose.translation() = Vec3(0.0, 0.0, 0.17);
  // from every DOF at 0 (clamped to its limits), as the scene file reader starts
  s.joints.dof_values = s.hand.clamp_to_limits(Eigen::VectorXd::Zero(s.hand.num_dofs()));
  s.joints.close_until_contact = true;
  s.grip.total = 10.0;
  s.models = {{ModelChoice::kPoint, 0.0},
              {ModelChoice::kSoftFinger, 0.002},
              {ModelChoice::kSoftFingerFem, 0.0},
              {ModelChoice::kFiniteArea, 0.0}};
  s.fem.elements_across_contact = 1.5;
  s.wrench_sets.ellipsoid_points = 20;
  return s;
}

void collect(void* context, const std::string& line) {
  static_cast<std::vector<std::string>*>(context)->push_back(line);
}

TEST(GripSweep, TotalsRunEvenlyFromATenthToTwoAndAHalfTimesTheGrip) {
  EXPECT_THAT(grip_sweep_totals(10.0, 2), ElementsAre(1.0, 25.0));
  // total · (0.1 + 2.4 k / (n − 1)): 1, 7, 13, 19, 25 N for 10 N and five points
  const std::vector<double> five = grip_sweep_totals(10.0, 5);
  ASSERT_EQ(five.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(five[k], 1.0 + 6.0 * static_cast<double>(k), 1e-13) << k;
  }
  const std::vector<double> most = grip_sweep_totals(4.0, kMaxGripSweepPoints);
  ASSERT_EQ(most.size(), static_cast<std::size_t>(kMaxGripSweepPoints));
  EXPECT_DOUBLE_EQ(most.front(), 0.4);
  EXPECT_DOUBLE_EQ(most.back(), 10.0);
  for (std::size_t k = 1; k < most.size(); ++k) {
    EXPECT_NEAR(most[k] - most[k - 1], 9.6 / (kMaxGripSweepPoints - 1), 1e-13) << k;
  }
}

// The sweep's base is the grip the scene applies: Σ per-link forces when given (grip.total, then
// unused, keeps its default 10 N), else the total.
TEST(GripSweep, GripTotalIsWhatTheSceneApplies) {
  GripForce g;
  EXPECT_EQ(grip_total(g), 10.0);
  g.total = 7.5;
  EXPECT_EQ(grip_total(g), 7.5);
  g.per_link = {{"f0", 30.0}, {"f1", 70.0}};
  EXPECT_EQ(grip_total(g), 100.0);
  // its sweep brackets the applied grip: 0.1 … 2.5 × 100 N
  const std::vector<double> t = grip_sweep_totals(grip_total(g), 3);
  EXPECT_EQ(t.front(), 10.0);
  EXPECT_EQ(t.back(), 250.0);
}

TEST(GripSweep, TotalsRejectCountsAndGripsOutOfRange) {
  EXPECT_THROW(grip_sweep_totals(10.0, 1), InvalidInput);
  EXPECT_THROW(grip_sweep_totals(10.0, kMaxGripSweepPoints + 1), InvalidInput);
  EXPECT_THROW(grip_sweep_totals(0.0, 3), InvalidInput);
  EXPECT_THAT([] { grip_sweep_totals(10.0, 1); },
              ThrowsMessage<InvalidInput>("count: must be in [2, 20], got 1"));
  EXPECT_THAT([] { grip_sweep_totals(10.0, 21); },
              ThrowsMessage<InvalidInput>("count: must be in [2, 20], got 21"));
  EXPECT_THAT([] { grip_sweep_totals(-2.0, 3); },
              ThrowsMessage<InvalidInput>("sweep: grip total must be > 0 and finite (N), got -2"));
  EXPECT_THAT([] { grip_sweep_totals(std::numeric_limits<double>::infinity(), 3); },
              ThrowsMessage<InvalidInput>(HasSubstr("must be > 0 and finite (N), got inf")));
}

TEST(GripSweep, EachPointIsTheSceneAnalysedAtThatGripWithItsJointsHeld) {
  const Scene scene = closing_scene();
  const GraspAnalysis first = analyze_grasp(scene);
  ASSERT_EQ(first.detection.contacts.size(), 2u);
  ASSERT_TRUE(first.complete());
  std::vector<std::string> lines;
  const GripSweep sweep = compute_grip_sweep(scene, first, {4.0, 16.0}, collect, &lines);
  ASSERT_THAT(sweep.totals, ElementsAre(4.0, 16.0));
  ASSERT_EQ(sweep.analyses.size(), 2u);
  EXPECT_EQ(lines.front(), "sweep: grip 4 N");
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "sweep: grip 16 N"), 1);
  for (std::size_t k = 0; k < 2; ++k) {
    const double total = sweep.totals[k];
    // the same scene with the joints where the first analysis closed them, no closing
    Scene held = scene;
    held.joints.dof_values = first.detection.dof_values;
    held.joints.close_until_contact = false;
    held.grip.total = total;
    held.compute_volumes = false;
    const GraspAnalysis direct = analyze_grasp(held);
    const GraspAnalysis& a = sweep.analyses[k];
    EXPECT_EQ(a.detection.dof_values, first.detection.dof_values);
    ASSERT_EQ(a.detection.contacts.size(), direct.detection.contacts.size());
    ASSERT_EQ(a.normal_forces.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(a.detection.contacts[i].position, direct.detection.contacts[i].position);
      // no per-link forces: the total split equally
      EXPECT_EQ(a.normal_forces[i], total / 2.0);
      EXPECT_EQ(a.normal_forces[i], direct.normal_forces[i]);
      ASSERT_TRUE(a.fem[i] && direct.fem[i]);
      EXPECT_EQ(a.fem[i]->solution.e_z, direct.fem[i]->solution.e_z);
      EXPECT_EQ(a.fem[i]->solution.max_torque, direct.fem[i]->solution.max_torque);
      EXPECT_EQ(a.fem[i]->solution.contact_radius, direct.fem[i]->solution.contact_radius);
    }
    ASSERT_EQ(a.evaluations.size(), direct.evaluations.size());
    for (std::size_t e = 0; e < a.evaluations.size(); ++e) {
      ASSERT_EQ(a.evaluations[e].quality.has_value(), direct.evaluations[e].quality.has_value());
      EXPECT_EQ(a.evaluations[e].reason, direct.evaluations[e].reason);
      if (!a.evaluations[e].quality) continue;
      const GraspQuality& q = *a.evaluations[e].quality;
      const GraspQuality& r = *direct.evaluations[e].quality;
      EXPECT_EQ(q.l1.epsilon.epsilon, r.l1.epsilon.epsilon) << e;
      EXPECT_EQ(q.linf.epsilon.epsilon, r.linf.epsilon.epsilon) << e;
      // volumes off along a sweep
      EXPECT_FALSE(q.l1.volume.volume.has_value());
    }
  }
  // a larger patch at the larger force: e_z grows (paper Fig. 3)
  EXPECT_GT(sweep.analyses[1].fem[0]->solution.e_z, sweep.analyses[0].fem[0]->solution.e_z);
}

TEST(GripSweep, PerLinkForcesScaleProportionallyToEachTotal) {
  Scene scene = closing_scene();
  scene.models = {{ModelChoice::kPoint, 0.0}};  // no FEM: only the forces matter here
  scene.grip.per_link = {{"f0_distal", 3.0}, {"f1_distal", 7.0}};
  const GraspAnalysis first = analyze_grasp(scene);
  ASSERT_EQ(first.normal_forces.size(), 2u);
  const GripSweep sweep = compute_grip_sweep(scene, first, {4.0, 16.0});
  ASSERT_EQ(sweep.analyses.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const double total = sweep.totals[k];
    const std::vector<double>& f = sweep.analyses[k].normal_forces;
    ASSERT_EQ(f.size(), 2u);
    // 3 : 7 of the total (f0_distal's contact comes first)
    EXPECT_NEAR(f[0], 0.3 * total, 1e-14 * total);
    EXPECT_NEAR(f[1], 0.7 * total, 1e-14 * total);
    EXPECT_NEAR(f[0] + f[1], total, 1e-14 * total);
    EXPECT_NEAR(f[1] / f[0], 7.0 / 3.0, 1e-14);
  }
  // the scene given is left as it was
  EXPECT_EQ(scene.grip.per_link.at("f0_distal"), 3.0);
  EXPECT_EQ(scene.grip.per_link.at("f1_distal"), 7.0);
}

TEST(GripSweep, ABadTotalStopsTheSweepThere) {
  Scene scene = closing_scene();
  scene.models = {{ModelChoice::kPoint, 0.0}};
  const GraspAnalysis first = analyze_grasp(scene);
  std::vector<std::string> lines;
  EXPECT_THAT([&] { compute_grip_sweep(scene, first, {4.0, -1.0, 8.0}, collect, &lines); },
              ThrowsMessage<InvalidInput>("sweep: force must be > 0 and finite (N), got -1"));
  // 4 N was analysed, 8 N never reached
  EXPECT_EQ(lines.front(), "sweep: grip 4 N");
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "sweep: grip 8 N"), 0);
}

}  // namespace
}  // namespace softgrasp::grasp
