#include "softgrasp/grasp/paper_experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "softgrasp/core/error.hpp"

namespace softgrasp::grasp {
namespace {

// A coarse pad and few forces so the whole file runs in seconds.
PaperExperimentOptions coarse_options() {
  PaperExperimentOptions o;
  o.forces = {1.0, 5.0, 12.0};
  o.table_force = 5.0;
  o.picture_forces = {5.0};
  o.pad.elements_across_contact = 2.0;
  o.pad.growth = 1.0;
  o.wrench_sets.ellipsoid_points = 20;
  return o;
}

const PaperExperimentResult& coarse_result() {
  static const PaperExperimentResult result = run_paper_experiment(coarse_options());
  return result;
}

TEST(GraspPaperExperiment, EverySolveConvergesOnTheCoarsePad) {
  const auto& r = coarse_result();
  ASSERT_EQ(r.locations.size(), 3u);
  EXPECT_TRUE(r.all_converged());
  EXPECT_NEAR(r.torque_scale, 0.025 * std::sqrt(3.0), 1e-15);
  for (const auto& loc : r.locations) {
    ASSERT_EQ(loc.points.size(), 3u);
    ASSERT_EQ(loc.qualities.size(), 3u);
    EXPECT_GE(loc.index_of(5.0), 0);
  }
  ASSERT_EQ(r.pictures.size(), 1u);
  EXPECT_GT(r.pictures[0].nodes.rows(), 3);
  EXPECT_EQ(r.pictures[0].nodes.rows(), r.pictures[0].pressure.size());
  EXPECT_GE(r.pictures[0].boundary.rows(), 3);
}

TEST(GraspPaperExperiment, PointContactQualityDoesNotDependOnForce) {
  for (const auto& loc : coarse_result().locations) {
    const auto& first = loc.qualities.front().point;
    ASSERT_TRUE(first.epsilon_l1.has_value());
    ASSERT_TRUE(first.epsilon_linf.has_value());
    for (const auto& q : loc.qualities) {
      ASSERT_TRUE(q.point.epsilon_l1 && q.point.epsilon_linf);
      EXPECT_NEAR(*q.point.epsilon_l1, *first.epsilon_l1, 1e-12);
      EXPECT_NEAR(*q.point.epsilon_linf, *first.epsilon_linf, 1e-12);
      ASSERT_EQ(q.point.volume_l1.has_value(), first.volume_l1.has_value());
      if (q.point.volume_l1) {
        EXPECT_NEAR(*q.point.volume_l1, *first.volume_l1, 1e-12);
      }
    }
    // two opposing point contacts cannot resist torsion about the grasp axis (REFERENCES §2)
    EXPECT_NEAR(*first.epsilon_l1, 0.0, 1e-12);
  }
}

TEST(GraspPaperExperiment, FiniteAreaIsAtLeastSoftFingerWhichBeatsPoint) {
  for (const auto& loc : coarse_result().locations) {
    for (const auto& q : loc.qualities) {
      ASSERT_TRUE(q.finite_area.epsilon_l1 && q.soft_finger.epsilon_l1) << q.finite_area.reason;
      EXPECT_GE(*q.finite_area.epsilon_l1, *q.soft_finger.epsilon_l1 - 1e-12);
      EXPECT_GE(*q.soft_finger.epsilon_l1, *q.point.epsilon_l1 - 1e-12);
      EXPECT_GT(*q.soft_finger.epsilon_l1, 0.0);
      ASSERT_TRUE(q.finite_area.epsilon_linf && q.soft_finger.epsilon_linf);
      EXPECT_GE(*q.finite_area.epsilon_linf, *q.soft_finger.epsilon_linf - 1e-12);
    }
  }
}

TEST(GraspPaperExperiment, FlatBeatsRoundAndEzGrowsWithForce) {
  const auto& r = coarse_result();
  const auto& flat = r.locations.front();
  const auto& round = r.locations.back();
  ASSERT_EQ(flat.location, fem::PadLocation::kFlat);
  ASSERT_EQ(round.location, fem::PadLocation::kRound);
  for (std::size_t k = 0; k < flat.points.size(); ++k) {
    EXPECT_GT(flat.points[k].max_torque, round.points[k].max_torque);
    EXPECT_GE(*flat.qualities[k].finite_area.epsilon_l1,
              *round.qualities[k].finite_area.epsilon_l1);
  }
  for (const auto& loc : r.locations) {
    for (std::size_t k = 1; k < loc.points.size(); ++k) {
      EXPECT_GE(loc.points[k].e_z, loc.points[k - 1].e_z) << fem::to_string(loc.location);
      EXPECT_GT(loc.points[k].max_torque, loc.points[k - 1].max_torque);
    }
  }
}

TEST(GraspPaperExperiment, PatchLiesOnTheCubeFace) {
  for (const auto& loc : coarse_result().locations) {
    for (const auto& p : loc.points) {
      EXPECT_NEAR(p.pressure_center.x(), 0.025, 1e-12);
      ASSERT_GE(p.boundary.rows(), 3);
      for (Eigen::Index i = 0; i < p.boundary.rows(); ++i) {
        EXPECT_NEAR(p.boundary(i, 0), 0.025, 1e-12);
        EXPECT_LT(std::abs(p.boundary(i, 1)), 0.025);
        EXPECT_LT(std::abs(p.boundary(i, 2)), 0.025);
      }
    }
  }
}

TEST(GraspPaperExperiment, RejectsBadOptions) {
  PaperExperimentOptions o = coarse_options();
  o.forces = {};
  EXPECT_THROW(run_paper_experiment(o), InvalidInput);
  o = coarse_options();
  o.forces = {1.0, -2.0};
  EXPECT_THROW(run_paper_experiment(o), InvalidInput);
  o = coarse_options();
  o.cube_edge = 0.0;
  EXPECT_THROW(run_paper_experiment(o), InvalidInput);
  o = coarse_options();
  o.friction_coefficient = -1.0;
  EXPECT_THROW(run_paper_experiment(o), InvalidInput);
  o = coarse_options();
  o.table_force = std::nan("");
  EXPECT_THROW(run_paper_experiment(o), InvalidInput);
}

TEST(GraspPaperExperiment, NonConvergedSolvesCarryNoNumbers) {
  PaperExperimentOptions o = coarse_options();
  o.locations = {fem::PadLocation::kFlat};
  o.forces = {5.0};
  o.picture_forces = {};
  o.max_iterations = 1;
  const PaperExperimentResult r = run_paper_experiment(o);
  ASSERT_EQ(r.locations.size(), 1u);
  const auto& p = r.locations[0].points[0];
  ASSERT_NE(p.status, fem::SolveStatus::kConverged);
  EXPECT_FALSE(r.all_converged());
  EXPECT_EQ(p.e_z, 0.0);
  EXPECT_FALSE(r.locations[0].qualities[0].finite_area.epsilon_l1.has_value());
  EXPECT_FALSE(r.locations[0].qualities[0].finite_area.reason.empty());
}

}  // namespace
}  // namespace softgrasp::grasp
