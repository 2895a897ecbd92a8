#pragma once
/// @file
/// The paper's numbers beside ours (what `softgrasp reproduce` reports): Table I of Ciocarlie,
/// Miller & Allen (2005) next to the finite-area qualities of grasp::run_paper_experiment in the
/// paper's own space, L∞ (§IV-C/D: "the convex hull of the Minkowski sum of all contact wrench
/// spaces"), with L1 beside it, as values and as ratios to the flat grasp (the paper does not
/// state its normalisation), and the trends the paper claims: ε decreasing flat → intermediate → round (Table I) and, for the flat location,
/// ε rising with the normal force and levelling off (Fig. 5).

#include <optional>
#include <utility>
#include <vector>

#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/grasp/paper_experiment.hpp"
#include "softgrasp/wrench/grasp_wrench_space.hpp"

namespace softgrasp::studies {

/// The paper's Table I grasp quality of a pad location: flat 0.893, intermediate 0.828, round
/// 0.778 (no normalisation stated).
double paper_table1_value(fem::PadLocation location);

/// Whether `force` (N) is one of the sweep forces of `r` (Figs. 3 and 5), exact match; the
/// Table I and picture forces are solved too but belong to the sweep only when listed in it.
bool is_sweep_force(const grasp::PaperExperimentResult& r, double force);

/// One row of Table I: a location's finite-area quality at the Table I force, and the paper's.
struct Table1Row {
  fem::PadLocation location = fem::PadLocation::kFlat;
  double normal_force = 0.0;  ///< f_n (N), r.options.table_force
  fem::SolveStatus status = fem::SolveStatus::kMaxIterations;  ///< the FEM solve's
  grasp::GraspQualityValues quality;  ///< finite-area contacts (nullopt values with the reason)
  double paper_value = 0.0;           ///< paper_table1_value(location)
  /// ε L∞ / ε L∞ of the flat location (the paper's space); nullopt when either is missing or
  /// the flat one is ≤ 0.
  std::optional<double> epsilon_linf_ratio_to_flat;
  /// ε L1 / ε L1 of the flat location, likewise.
  std::optional<double> epsilon_l1_ratio_to_flat;
  double paper_ratio_to_flat = 0.0;  ///< paper_value / the paper's flat value
};

/// The rows of Table I, one per location of `r` in its order.
std::vector<Table1Row> compute_table1(const grasp::PaperExperimentResult& r);

/// The Table I trend in one space: the epsilons of exactly three rows (in row order, normally
/// flat, intermediate, round) and whether they strictly decrease; nullopt unless there are three
/// rows all with an epsilon in that space.
struct Table1Trend {
  double first = 0.0;
  double second = 0.0;
  double third = 0.0;
  bool decreasing = false;  ///< first > second > third
};
std::optional<Table1Trend> compute_table1_trend(const std::vector<Table1Row>& rows,
                                                GwsType space = GwsType::kLinf);

/// The Fig. 5 trend of the flat location's finite-area epsilon (one space) over the sweep forces.
struct Fig5Trend {
  /// (f_n (N), ε) at the sweep forces where ε was computed, ascending force.
  std::vector<std::pair<double, double>> curve;
  std::size_t mid = 0;             ///< curve.size() / 2: the split of the two halves
  double first_half_gain = 0.0;    ///< ε(curve[mid]) − ε(curve.front())
  double second_half_gain = 0.0;   ///< ε(curve.back()) − ε(curve[mid])
  bool rising = false;             ///< ε(curve.back()) > ε(curve.front())
  bool levelling_off = false;      ///< second_half_gain < first_half_gain
};
/// nullopt when `r` has no flat location or fewer than three points on the curve.
std::optional<Fig5Trend> compute_fig5_trend(const grasp::PaperExperimentResult& r,
                                            GwsType space = GwsType::kLinf);

}  // namespace softgrasp::studies
