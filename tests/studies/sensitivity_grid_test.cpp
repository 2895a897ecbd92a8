// The pre-registered sensitivity grid (studies/sensitivity_grid.hpp): its cells against closed
// forms and brute force, its offsets against contacts built by hand, its bookkeeping (knobs,
// matches, ratios) on a made-up experiment whose values are placed on the paper's, and the
// μ-independence of the FEM patch it relies on.
#include "softgrasp/studies/sensitivity_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/studies/paper_reproduction.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"
#include "softgrasp/wrench/grasp_wrench_space.hpp"

namespace softgrasp::studies {
namespace {

constexpr double kEdge = 0.05;
const double kRho = kEdge * std::sqrt(3.0) / 2.0;  // the cube's max radius, 43.3 mm

// A converged patch with both contacts at the face centres, a 2 mm square boundary about each
// COP and the given e_z.
GridPatch face_centre_patch(double e_z) {
  GridPatch p;
  p.status = fem::SolveStatus::kConverged;
  p.e_z = e_z;
  p.pressure_center_a = Vec3(kEdge / 2, 0.0, 0.0);
  p.pressure_center_b = Vec3(-kEdge / 2, 0.0, 0.0);
  p.boundary_a.resize(4, 3);
  p.boundary_b.resize(4, 3);
  const double s[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  for (int i = 0; i < 4; ++i) {
    p.boundary_a.row(i) << kEdge / 2, 1e-3 * s[i][0], 1e-3 * s[i][1];
    p.boundary_b.row(i) << -kEdge / 2, 1e-3 * s[i][0], 1e-3 * s[i][1];
  }
  return p;
}

// The same as an experiment point at 5 N.
grasp::ExperimentPoint face_centre_point(double e_z) {
  const GridPatch g = face_centre_patch(e_z);
  grasp::ExperimentPoint p;
  p.normal_force = 5.0;
  p.status = g.status;
  p.e_z = e_z;
  p.pressure_center = g.pressure_center_a;
  p.boundary = g.boundary_a;
  p.pressure_center_b = g.pressure_center_b;
  p.boundary_b = g.boundary_b;
  return p;
}

grasp::PaperExperimentResult made_up_result(const std::vector<double>& e_z, double rho = kRho) {
  grasp::PaperExperimentResult r;
  r.options.cube_edge = kEdge;
  r.options.forces = {5.0};
  r.options.table_force = 5.0;
  r.torque_scale = rho;
  const fem::PadLocation where[3] = {fem::PadLocation::kFlat, fem::PadLocation::kIntermediate,
                                     fem::PadLocation::kRound};
  for (std::size_t l = 0; l < e_z.size(); ++l) {
    grasp::LocationResult loc;
    loc.location = where[l];
    loc.points.push_back(face_centre_point(e_z[l]));
    loc.qualities.emplace_back();
    r.locations.push_back(loc);
  }
  return r;
}

GridSetup sfc(double mu, OffsetAxis axis = OffsetAxis::kNone, double d = 0.0,
              OffsetSense sense = OffsetSense::kTogether) {
  GridSetup s;
  s.model = GridContactModel::kSoftFinger;
  s.friction_coefficient = mu;
  s.ellipsoid = {"even40", EllipsoidPattern::kEven, 40};
  s.axis = axis;
  s.offset = d;
  s.sense = sense;
  return s;
}

// REFERENCES §2: two opposing SFC contacts at the face centres, c = μ e_z/ρ small: ε_L1 = c,
// ε_L∞ = 2c/√(1+c²). The inscribed 40-point set (poles and equator included) approaches them
// from below; measured 0.2 % low at these c, so [0.99, 1] of the continuous value.
TEST(StudiesSensitivityGrid, SoftFingerCellsMatchTheClosedForm) {
  for (double mu : {1.0, 2.0}) {
    const double e_z = 3e-3;
    const double c = mu * e_z / kRho;
    const grasp::GraspQualityValues q =
        evaluate_grid_setup(face_centre_patch(e_z), sfc(mu), kRho);
    ASSERT_TRUE(q.epsilon_l1 && q.epsilon_linf) << q.reason;
    EXPECT_LE(*q.epsilon_l1, c * (1 + 1e-9));
    EXPECT_GE(*q.epsilon_l1, 0.99 * c);
    const double linf = 2 * c / std::sqrt(1 + c * c);
    EXPECT_LE(*q.epsilon_linf, linf * (1 + 1e-9));
    EXPECT_GE(*q.epsilon_linf, 0.99 * linf);
    EXPECT_TRUE(q.volume_l1.has_value()) << q.reason;
    EXPECT_FALSE(q.volume_linf.has_value());
  }
}

// An offset cell equals brute force (one Qhull run over every generating point) on contacts
// built here by hand: A moved by +d along z, B by −d (opposite senses).
TEST(StudiesSensitivityGrid, OffsetCellsEqualBruteForceOnHandBuiltContacts) {
  const double e_z = 2e-3;
  const double d = 0.010;
  for (OffsetSense sense : {OffsetSense::kTogether, OffsetSense::kOpposite}) {
    GridSetup s = sfc(2.0, OffsetAxis::kZ, d, sense);
    s.ellipsoid = {"graspit20", EllipsoidPattern::kGraspIt20, 20};
    const grasp::GraspQualityValues q = evaluate_grid_setup(face_centre_patch(e_z), s, kRho);
    const double zb = sense == OffsetSense::kTogether ? d : -d;
    const Grasp g({Contact::soft_finger(Vec3(kEdge / 2, 0, d), -Vec3::UnitX(), 2.0, e_z),
                   Contact::soft_finger(Vec3(-kEdge / 2, 0, zb), Vec3::UnitX(), 2.0, e_z)},
                  Vec3::Zero(), kRho);
    WrenchSetOptions w;
    w.ellipsoid_pattern = EllipsoidPattern::kGraspIt20;
    w.ellipsoid_points = 20;
    const std::vector<WrenchMatrix> sets = compute_contact_wrench_sets(g, w);
    const EpsilonResult l1 =
        compute_epsilon_brute_force(GraspWrenchSpace(sets, GwsType::kL1));
    const EpsilonResult linf =
        compute_epsilon_brute_force(GraspWrenchSpace(sets, GwsType::kLinf));
    ASSERT_TRUE(q.epsilon_l1 && q.epsilon_linf) << q.reason;
    // the support-function iteration stops within its 1e-9 tolerance of the exact hull
    EXPECT_NEAR(*q.epsilon_l1, l1.epsilon, 1e-8);
    EXPECT_NEAR(*q.epsilon_linf, linf.epsilon, 1e-8);
    // and the offset matters: the unshifted grasp differs
    const grasp::GraspQualityValues q0 =
        evaluate_grid_setup(face_centre_patch(e_z), sfc(2.0), kRho);
    EXPECT_GT(std::abs(*q0.epsilon_linf - *q.epsilon_linf), 1e-6);
  }
}

// A "together" offset is a shear of the wrench space with determinant 1 (w ↦ [f; (τ + t×f)/ρ]):
// its L1 volume, computed here, equals the unshifted one, which the grid reuses for it.
TEST(StudiesSensitivityGrid, TogetherOffsetKeepsTheVolume) {
  GridPatch p = face_centre_patch(2e-3);
  p.boundary_a(0, 1) += 0.3e-3;  // break the square's symmetry
  for (GridContactModel model : {GridContactModel::kFiniteArea, GridContactModel::kSoftFinger}) {
    GridSetup s = sfc(1.0);
    s.model = model;
    const auto q0 = evaluate_grid_setup(p, s, kRho);
    s.axis = OffsetAxis::kZ;
    s.offset = 0.012;
    const auto q1 = evaluate_grid_setup(p, s, kRho);
    ASSERT_TRUE(q0.volume_l1 && q1.volume_l1);
    // Qhull's volume sums facet simplices: round-off 1e-12 relative at most here
    EXPECT_NEAR(*q1.volume_l1, *q0.volume_l1, 1e-9 * *q0.volume_l1);
    EXPECT_NE(*q1.epsilon_l1, *q0.epsilon_l1);  // epsilon is not shear-invariant
  }
  // in the grid: the together rows carry their unshifted row's volume
  SensitivityGridOptions small;
  small.offsets = {0.01};
  const SensitivityGrid g = compute_sensitivity_grid(made_up_result({2e-3, 1.5e-3, 1e-3}), small);
  const GridRow* base = nullptr;
  for (const GridRow& row : g.rows) {
    if (row.setup.axis == OffsetAxis::kNone) base = &row;
    if (row.setup.sense == OffsetSense::kTogether && row.setup.axis != OffsetAxis::kNone) {
      EXPECT_EQ(row.cells[1].quality.volume_l1, base->cells[1].quality.volume_l1);
    }
  }
}

TEST(StudiesSensitivityGrid, RegisteredSetupsAndKnobs) {
  const SensitivityGrid g = compute_sensitivity_grid(made_up_result({2e-3, 1.5e-3, 1e-3}));
  // 2 models × 2 μ × 2 ellipsoid sets × (1 + 2 axes × 2 senses × 6 signed offsets)
  ASSERT_EQ(g.rows.size(), 2u * 2u * 2u * 25u);
  const GridRow& base = g.rows.front();
  EXPECT_EQ(base.setup.model, GridContactModel::kFiniteArea);
  EXPECT_EQ(base.setup.friction_coefficient, 1.0);
  EXPECT_EQ(base.setup.ellipsoid.name, "even40");
  EXPECT_EQ(base.setup.axis, OffsetAxis::kNone);
  EXPECT_EQ(base.knobs_moved, 0);
  int max_knobs = 0;
  for (const GridRow& row : g.rows) {
    ASSERT_EQ(row.cells.size(), 3u);
    EXPECT_EQ(row.setup.pad, 0u);
    int expected = int(row.setup.model != GridContactModel::kFiniteArea) +
                   int(row.setup.friction_coefficient != 1.0) +
                   int(row.setup.ellipsoid.name != "even40") +
                   int(row.setup.axis != OffsetAxis::kNone);
    EXPECT_EQ(row.knobs_moved, expected);
    max_knobs = std::max(max_knobs, row.knobs_moved);
    if (row.setup.axis == OffsetAxis::kNone) {
      EXPECT_EQ(row.setup.offset, 0.0);
    }
    for (const GridCell& c : row.cells) {
      EXPECT_TRUE(c.on_face);  // ≤ 15 mm + 1 mm on a 25 mm half face
      EXPECT_TRUE(c.quality.epsilon_l1 && c.quality.epsilon_linf) << c.quality.reason;
    }
  }
  EXPECT_EQ(max_knobs, 4);
  // the offsets: ±5, ±10, ±15 mm on both axes in both senses, each once per model/μ/set
  std::set<std::tuple<OffsetAxis, OffsetSense, double>> seen;
  std::set<std::tuple<OffsetAxis, OffsetSense, double>> expected;
  for (OffsetAxis axis : {OffsetAxis::kY, OffsetAxis::kZ}) {
    for (OffsetSense sense : {OffsetSense::kTogether, OffsetSense::kOpposite}) {
      for (double d : {-0.015, -0.010, -0.005, 0.005, 0.010, 0.015}) {
        expected.emplace(axis, sense, d);
      }
    }
  }
  for (const GridRow& row : g.rows) {
    if (row.setup.model == GridContactModel::kFiniteArea && row.setup.friction_coefficient == 1.0 &&
        row.setup.ellipsoid.name == "even40" && row.setup.axis != OffsetAxis::kNone) {
      EXPECT_TRUE(seen.emplace(row.setup.axis, row.setup.sense, row.setup.offset).second);
    }
  }
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(g.normal_force, 5.0);
  EXPECT_EQ(g.torque_scale, kRho);
}

// e_z that puts the SFC μ = 1, 40-point, no-offset ε L∞ on `target` at torque scale ρ
// (bisection; ε grows with e_z until the grasp is force-limited).
double e_z_for_linf(double target, double rho) {
  double lo = 1e-5;
  double hi = 0.05;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    const auto q = evaluate_grid_setup(face_centre_patch(mid), sfc(1.0), rho);
    (*q.epsilon_linf < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// At the cube's max radius no e_z reaches the paper's values with two face-centre SFC contacts:
// ε L∞ levels off below 0.7 once torsion stops limiting (the moments about the face axes, with
// arm L/2 = 0.577 ρ, limit it).
TEST(StudiesSensitivityGrid, PapersValuesAreOutOfReachAtTheCubesMaxRadius) {
  for (double e_z : {0.02, 0.05, 0.2}) {
    const auto q = evaluate_grid_setup(face_centre_patch(e_z), sfc(1.0), kRho);
    EXPECT_LT(*q.epsilon_linf, 0.7);
  }
}

// A made-up experiment (ρ = 5 mm, where ε L∞ can reach the paper's range) whose SFC (μ = 1, 40
// points, no offset) L∞ values are 0.97 × the paper's: that row matches values and ratios
// within 5 % (values not within 2 %, ratios still exactly); it moved one knob (the model), so
// it is a single-knob match; its μ = 2 twin, two knobs, does not match values.
TEST(StudiesSensitivityGrid, MatchesAndRatiosOnAMadeUpExperimentNearThePapersValues) {
  const double rho = 0.005;
  const std::vector<double> e_z = {e_z_for_linf(0.97 * 0.893, rho),
                                   e_z_for_linf(0.97 * 0.828, rho),
                                   e_z_for_linf(0.97 * 0.778, rho)};
  SensitivityGridOptions small;
  small.offsets = {0.005};
  const auto r = made_up_result(e_z, rho);
  const SensitivityGrid g = compute_sensitivity_grid(r, small);
  const GridRow* hit = nullptr;
  const GridRow* twin = nullptr;
  for (const GridRow& row : g.rows) {
    if (row.setup.model == GridContactModel::kSoftFinger && row.setup.ellipsoid.name == "even40" &&
        row.setup.axis == OffsetAxis::kNone) {
      (row.setup.friction_coefficient == 1.0 ? hit : twin) = &row;
    }
  }
  ASSERT_NE(hit, nullptr);
  ASSERT_NE(twin, nullptr);
  EXPECT_EQ(hit->knobs_moved, 1);
  EXPECT_TRUE(hit->linf_values_match);
  EXPECT_TRUE(hit->linf_ratios_match);
  for (const GridCell& c : hit->cells) {
    EXPECT_TRUE(c.linf_matches_paper);
    // the bisection's 60 halvings of e_z leave ε within 1e-9 of the target
    EXPECT_NEAR(*c.quality.epsilon_linf, 0.97 * c.paper_value, 1e-9);
    EXPECT_NEAR(*c.linf_ratio_to_flat, c.paper_ratio_to_flat, 1e-8);
  }
  EXPECT_EQ(twin->knobs_moved, 2);
  EXPECT_FALSE(twin->linf_values_match);  // μ = 2 doubles c: far above the paper's values
  EXPECT_GE(g.linf_cell_matches(), 3);
  // a 2 % tolerance rejects the 3 % values but keeps the exact ratios
  small.tolerance = 0.02;
  const SensitivityGrid tight = compute_sensitivity_grid(r, small);
  for (const GridRow& row : tight.rows) {
    if (row.setup.model == hit->setup.model && row.setup.friction_coefficient == 1.0 &&
        row.setup.ellipsoid.name == "even40" && row.setup.axis == OffsetAxis::kNone) {
      EXPECT_FALSE(row.linf_values_match);
      EXPECT_TRUE(row.linf_ratios_match);
    }
  }
}

// A second pad doubles the rows, counts as a knob, and its cells use its own patches: with
// e_z doubled, its soft-finger L1 cells double too (ε L1 = c = μ e_z/ρ, torsion-limited).
TEST(StudiesSensitivityGrid, SecondPadIsAKnobWithItsOwnPatches) {
  const auto r = made_up_result({2e-3, 1.5e-3, 1e-3});
  GridPad other = built_in_grid_pad(r);
  other.name = "other";
  for (GridPatch& p : other.patches) p.e_z *= 2.0;
  SensitivityGridOptions small;
  small.offsets = {0.01};
  const SensitivityGrid g =
      compute_sensitivity_grid({built_in_grid_pad(r), other}, kRho, kEdge, small);
  ASSERT_EQ(g.rows.size(), 2u * 2u * 2u * 2u * 9u);
  const std::size_t half = g.rows.size() / 2;
  for (std::size_t i = 0; i < half; ++i) {
    const GridRow& a = g.rows[i];
    const GridRow& b = g.rows[i + half];
    EXPECT_EQ(a.setup.pad, 0u);
    EXPECT_EQ(b.setup.pad, 1u);
    EXPECT_EQ(b.knobs_moved, a.knobs_moved + 1);
    if (a.setup.model == GridContactModel::kSoftFinger && a.setup.axis == OffsetAxis::kNone) {
      for (std::size_t l = 0; l < 3; ++l) {
        // inscribed sets: ε ≈ c within their 1 % (both below c, so the ratio is within 1 %)
        EXPECT_NEAR(*b.cells[l].quality.epsilon_l1 / *a.cells[l].quality.epsilon_l1, 2.0, 0.02);
      }
    }
  }
  // pads must agree on their locations and force
  GridPad wrong = other;
  wrong.patches.pop_back();
  EXPECT_THROW(compute_sensitivity_grid({built_in_grid_pad(r), wrong}, kRho, kEdge, small),
               InvalidInput);
  wrong = other;
  wrong.normal_force = 4.0;
  EXPECT_THROW(compute_sensitivity_grid({built_in_grid_pad(r), wrong}, kRho, kEdge, small),
               InvalidInput);
  EXPECT_THROW(compute_sensitivity_grid({}, kRho, kEdge, small), InvalidInput);
  EXPECT_THROW(compute_sensitivity_grid({other}, 0.0, kEdge, small), InvalidInput);
  EXPECT_THROW(compute_sensitivity_grid({other}, kRho, -1.0, small), InvalidInput);
}

TEST(StudiesSensitivityGrid, ThreadCountDoesNotChangeAnyBit) {
  const auto r = made_up_result({2e-3, 1.5e-3, 1e-3});
  SensitivityGridOptions one;
  one.offsets = {0.01};
  one.threads = 1;
  SensitivityGridOptions three = one;
  three.threads = 3;
  const SensitivityGrid a = compute_sensitivity_grid(r, one);
  const SensitivityGrid b = compute_sensitivity_grid(r, three);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    for (std::size_t l = 0; l < 3; ++l) {
      const auto& x = a.rows[i].cells[l].quality;
      const auto& y = b.rows[i].cells[l].quality;
      EXPECT_EQ(x.epsilon_l1, y.epsilon_l1);
      EXPECT_EQ(x.epsilon_linf, y.epsilon_linf);
      EXPECT_EQ(x.volume_l1, y.volume_l1);
    }
  }
}

TEST(StudiesSensitivityGrid, NonConvergedSolveGivesReasonedEmptyCells) {
  auto r = made_up_result({2e-3, 1.5e-3, 1e-3});
  r.locations[1].points[0].status = fem::SolveStatus::kMaxIterations;
  SensitivityGridOptions small;
  small.offsets = {0.01};
  const SensitivityGrid g = compute_sensitivity_grid(r, small);
  for (const GridRow& row : g.rows) {
    EXPECT_FALSE(row.cells[1].quality.epsilon_linf.has_value());
    EXPECT_NE(row.cells[1].quality.reason.find("not converged"), std::string::npos);
    EXPECT_FALSE(row.linf_values_match);
    EXPECT_FALSE(row.cells[1].linf_ratio_to_flat.has_value());
  }
}

// A patch moved past the cube's edge is flagged, not silently scored.
TEST(StudiesSensitivityGrid, PatchOverTheEdgeIsFlagged) {
  auto r = made_up_result({2e-3});
  SensitivityGridOptions o;
  o.offsets = {0.0245};  // + 1 mm half patch > 25 mm half face
  const SensitivityGrid g = compute_sensitivity_grid(r, o);
  int flagged = 0;
  for (const GridRow& row : g.rows) flagged += int(!row.cells[0].on_face);
  EXPECT_EQ(flagged, 2 * 2 * 2 * 8);  // every offset row of every model, μ and set
}

TEST(StudiesSensitivityGrid, InvalidOptionsAreRefusedNamingTheField) {
  const auto r = made_up_result({2e-3});
  const auto refused = [&](SensitivityGridOptions o, const std::string& field) {
    try {
      compute_sensitivity_grid(r, o);
      ADD_FAILURE() << "accepted " << field;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  SensitivityGridOptions o;
  o.friction_coefficients = {};
  refused(o, "friction_coefficients");
  o = {};
  o.friction_coefficients = {1.0, -1.0};
  refused(o, "friction_coefficients");
  o = {};
  o.ellipsoid_sets = {};
  refused(o, "ellipsoid_sets");
  o = {};
  o.ellipsoid_sets = {{"graspit", EllipsoidPattern::kGraspIt20, 40}};
  refused(o, "ellipsoid_sets");
  o = {};
  o.offsets = {0.0};
  refused(o, "offsets");
  o = {};
  o.tolerance = 1.0;
  refused(o, "tolerance");
  o = {};
  o.max_hull_points = 3;
  refused(o, "max_hull_points");
  o = {};
  o.threads = -1;
  refused(o, "threads");
  auto bad = r;
  bad.options.table_force = 4.0;  // no point at the Table I force
  EXPECT_THROW(compute_sensitivity_grid(bad), InvalidInput);
}

// The grid reuses one FEM patch for every μ: with the linear pad the normal problem is
// frictionless and e_z = τ_max/(μ f_n) is μ-free. Solved here at μ = 1 and μ = 2.
TEST(StudiesSensitivityGrid, LinearPadPatchDoesNotDependOnMu) {
  grasp::PaperExperimentOptions o;
  o.forces = {5.0};
  o.picture_forces = {5.0};
  o.locations = {fem::PadLocation::kIntermediate};
  o.pad.elements_across_contact = 2.0;  // coarse: the property holds at any resolution
  const auto a = grasp::run_paper_experiment(o);
  o.friction_coefficient = 2.0;
  const auto b = grasp::run_paper_experiment(o);
  const auto& p = a.locations[0].points[0];
  const auto& q = b.locations[0].points[0];
  // the grid's patch of the built-in pad is this point
  const GridPatch g = built_in_grid_pad(a).patches[0];
  EXPECT_EQ(g.e_z, p.e_z);
  EXPECT_EQ(g.boundary_b, p.boundary_b);
  EXPECT_EQ(g.angle, a.locations[0].site.angle);
  ASSERT_EQ(p.status, fem::SolveStatus::kConverged);
  ASSERT_EQ(q.status, fem::SolveStatus::kConverged);
  // τ_max scales with μ exactly up to round-off in its sums
  EXPECT_NEAR(q.e_z, p.e_z, 1e-12 * p.e_z);
  EXPECT_EQ(q.boundary, p.boundary);
  EXPECT_EQ(q.boundary_b, p.boundary_b);
  EXPECT_EQ(q.pressure_center, p.pressure_center);
  // and B's patch is A's mirrored through the plane x = 0 of the symmetric pinch
  EXPECT_NEAR(p.pressure_center_b.x(), -p.pressure_center.x(), 1e-12);
}

}  // namespace
}  // namespace softgrasp::studies
