// The paper's Table I beside ours and the claimed trends (studies/paper_reproduction.hpp), on a
// hand-made experiment result (no FEM): the numbers `softgrasp reproduce` reports.
#include "softgrasp/studies/paper_reproduction.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {
namespace {

using grasp::LocationResult;
using grasp::PaperExperimentResult;

// A location with points at `forces` (converged) whose finite-area ε L1 is `eps[k]` and ε L∞
// eps[k] + 0.1 (so that ratios in the two spaces differ).
LocationResult location(fem::PadLocation where, const std::vector<double>& forces,
                        const std::vector<std::optional<double>>& eps) {
  LocationResult loc;
  loc.location = where;
  for (std::size_t k = 0; k < forces.size(); ++k) {
    grasp::ExperimentPoint p;
    p.normal_force = forces[k];
    p.status = fem::SolveStatus::kConverged;
    loc.points.push_back(p);
    grasp::QualityPoint q;
    q.normal_force = forces[k];
    q.finite_area.epsilon_l1 = eps[k];
    if (eps[k]) q.finite_area.epsilon_linf = *eps[k] + 0.1;
    loc.qualities.push_back(q);
  }
  return loc;
}

PaperExperimentResult result() {
  PaperExperimentResult r;
  r.options.forces = {1.0, 3.0, 5.0, 7.0, 9.0};
  r.options.table_force = 5.0;
  // flat: the sweep plus a picture force 6 N that is not in the sweep
  r.locations.push_back(location(fem::PadLocation::kFlat, {1.0, 3.0, 5.0, 6.0, 7.0, 9.0},
                                 {0.2, 0.5, 0.6, 100.0, 0.65, 0.68}));
  r.locations.push_back(location(fem::PadLocation::kIntermediate, {1.0, 3.0, 5.0, 7.0, 9.0},
                                 {0.1, 0.3, 0.45, 0.5, 0.5}));
  r.locations.push_back(location(fem::PadLocation::kRound, {1.0, 3.0, 5.0, 7.0, 9.0},
                                 {0.1, 0.2, 0.3, 0.35, 0.4}));
  return r;
}

TEST(StudiesPaperReproduction, PaperValues) {
  EXPECT_EQ(paper_table1_value(fem::PadLocation::kFlat), 0.893);
  EXPECT_EQ(paper_table1_value(fem::PadLocation::kIntermediate), 0.828);
  EXPECT_EQ(paper_table1_value(fem::PadLocation::kRound), 0.778);
}

TEST(StudiesPaperReproduction, SweepForcesAreExactMatches) {
  const PaperExperimentResult r = result();
  EXPECT_TRUE(is_sweep_force(r, 3.0));
  EXPECT_FALSE(is_sweep_force(r, 6.0));
  EXPECT_FALSE(is_sweep_force(r, 3.0000001));
}

TEST(StudiesPaperReproduction, Table1RatiosToFlat) {
  const std::vector<Table1Row> rows = compute_table1(result());
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].location, fem::PadLocation::kIntermediate);
  EXPECT_EQ(rows[1].normal_force, 5.0);
  EXPECT_EQ(rows[1].status, fem::SolveStatus::kConverged);
  EXPECT_EQ(*rows[1].quality.epsilon_l1, 0.45);
  EXPECT_EQ(*rows[0].epsilon_l1_ratio_to_flat, 1.0);
  EXPECT_EQ(*rows[1].epsilon_l1_ratio_to_flat, 0.45 / 0.6);
  EXPECT_EQ(*rows[2].epsilon_l1_ratio_to_flat, 0.3 / 0.6);
  EXPECT_EQ(rows[2].paper_value, 0.778);
  EXPECT_EQ(rows[2].paper_ratio_to_flat, 0.778 / 0.893);
  // the paper's space, L∞, is the default of the trend and has its own ratios
  EXPECT_EQ(*rows[1].epsilon_linf_ratio_to_flat, (0.45 + 0.1) / (0.6 + 0.1));
  const auto t = compute_table1_trend(rows);
  ASSERT_TRUE(t.has_value());
  EXPECT_TRUE(t->decreasing);
  EXPECT_EQ(t->first, 0.6 + 0.1);
  EXPECT_EQ(t->third, 0.3 + 0.1);
  const auto t1 = compute_table1_trend(rows, GwsType::kL1);
  ASSERT_TRUE(t1.has_value());
  EXPECT_EQ(t1->first, 0.6);
  EXPECT_EQ(t1->third, 0.3);
}

TEST(StudiesPaperReproduction, MissingValuesGiveNoRatioAndNoTrend) {
  PaperExperimentResult r = result();
  r.locations[0].qualities[2].finite_area.epsilon_l1.reset();  // flat at 5 N not computed
  const std::vector<Table1Row> rows = compute_table1(r);
  for (const Table1Row& row : rows) EXPECT_FALSE(row.epsilon_l1_ratio_to_flat.has_value());
  EXPECT_FALSE(compute_table1_trend(rows, GwsType::kL1).has_value());
  EXPECT_TRUE(rows[1].epsilon_linf_ratio_to_flat.has_value());  // L∞ is still there
  r.locations[0].qualities[2].finite_area.epsilon_linf.reset();
  EXPECT_FALSE(compute_table1(r)[1].epsilon_linf_ratio_to_flat.has_value());
  EXPECT_FALSE(compute_table1_trend(compute_table1(r)).has_value());
  r = result();
  r.locations[0].qualities[2].finite_area.epsilon_l1 = 0.0;  // flat ε = 0: no ratio
  EXPECT_FALSE(compute_table1(r)[1].epsilon_l1_ratio_to_flat.has_value());
  r.locations.pop_back();
  EXPECT_FALSE(compute_table1_trend(compute_table1(r)).has_value());
}

TEST(StudiesPaperReproduction, Fig5TrendOverTheFlatSweep) {
  const auto tinf = compute_fig5_trend(result());  // the paper's space by default
  ASSERT_TRUE(tinf.has_value());
  EXPECT_EQ(tinf->curve.front().second, 0.2 + 0.1);
  const auto t = compute_fig5_trend(result(), GwsType::kL1);
  ASSERT_TRUE(t.has_value());
  // the 6 N picture force is not on the curve
  ASSERT_EQ(t->curve.size(), 5u);
  EXPECT_EQ(t->mid, 2u);
  EXPECT_EQ(t->curve[2].first, 5.0);
  EXPECT_EQ(t->first_half_gain, 0.6 - 0.2);
  EXPECT_EQ(t->second_half_gain, 0.68 - 0.6);
  EXPECT_TRUE(t->rising);
  EXPECT_TRUE(t->levelling_off);
  PaperExperimentResult r = result();
  r.options.forces = {1.0, 3.0};
  EXPECT_FALSE(compute_fig5_trend(r).has_value());  // fewer than 3 points
  r = result();
  r.locations.erase(r.locations.begin());
  EXPECT_FALSE(compute_fig5_trend(r).has_value());  // no flat location
}

// A location without a point at the Table I force is refused, not read out of range.
TEST(StudiesPaperReproduction, Table1WithoutTheTableForceIsRefused) {
  PaperExperimentResult r = result();
  r.options.table_force = 4.0;  // no location has a point at 4 N
  EXPECT_THROW(compute_table1(r), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::studies
