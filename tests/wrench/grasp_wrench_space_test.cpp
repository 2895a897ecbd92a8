#include "softgrasp/wrench/grasp_wrench_space.hpp"

#include <cmath>
#include <array>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"
#include "testing/random_grasp.hpp"

namespace softgrasp {
namespace {

using testing::random_ellipsoid_contacts;

WrenchMatrix axis_wrenches(int k) {  // rows +e_k and −e_k
  WrenchMatrix w = WrenchMatrix::Zero(2, 6);
  w(0, k) = 1.0;
  w(1, k) = -1.0;
  return w;
}

std::vector<WrenchMatrix> sets_of(const std::vector<Contact>& contacts,
                                  const WrenchSetOptions& options = {}) {
  return compute_contact_wrench_sets(Grasp(contacts, Vec3::Zero()), options);
}

// REFERENCES §2: the 6-D cross-polytope conv{±e_k}: inradius 1/√6, volume 2⁶/6!.
TEST(GraspWrenchSpace, CrossPolytopeClosedForm) {
  WrenchMatrix all(12, 6);
  for (int k = 0; k < 6; ++k) all.middleRows(2 * k, 2) = axis_wrenches(k);
  const GraspWrenchSpace gws({all}, GwsType::kL1);
  const EpsilonResult e = compute_epsilon(gws);
  EXPECT_EQ(e.status, QualityStatus::kExact);
  EXPECT_TRUE(e.force_closure);
  EXPECT_NEAR(e.epsilon, 1.0 / std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(e.worst_direction.cwiseAbs().minCoeff(), 1.0 / std::sqrt(6.0), 1e-9);
  EXPECT_NEAR(*compute_volume(gws).volume, 64.0 / 720.0, 1e-12);
}

// REFERENCES §2: the L∞ sum of the six segments [−e_k, e_k] is the cube [−1, 1]⁶.
TEST(GraspWrenchSpace, CubeClosedForm) {
  std::vector<WrenchMatrix> sets;
  for (int k = 0; k < 6; ++k) sets.push_back(axis_wrenches(k));
  const GraspWrenchSpace gws(sets, GwsType::kLinf);
  const EpsilonResult e = compute_epsilon(gws);
  EXPECT_NEAR(e.epsilon, 1.0, 1e-12);
  EXPECT_NEAR(*compute_volume(gws).volume, 64.0, 1e-9);
  EXPECT_NEAR(*compute_volume_brute_force(gws).volume, 64.0, 1e-9);
}

// REFERENCES §2: opposing SFC contacts on a 50 mm cube, ρ = 25√3 mm, μ = 1, e_z = 2 mm:
// ε_L1 = c = μ e_z/ρ, ε_L∞ = 2c/√(1+c²). Inscribed sets are at or below, circumscribed at or
// above, and the bracket narrows as k grows.
TEST(GraspWrenchSpace, OpposingSoftFingersBracketTheClosedForm) {
  const double rho = 0.025 * std::sqrt(3.0);
  const double c = 1.0 * 0.002 / rho;
  const double expected_l1 = c;
  const double expected_linf = 2.0 * c / std::sqrt(1.0 + c * c);
  EXPECT_NEAR(expected_l1, 0.046188, 5e-7);
  EXPECT_NEAR(expected_linf, 0.092278, 5e-7);
  const Grasp grasp({Contact::soft_finger(Vec3(-0.025, 0, 0), Vec3(1, 0, 0), 1.0, 0.002),
                     Contact::soft_finger(Vec3(0.025, 0, 0), Vec3(-1, 0, 0), 1.0, 0.002)},
                    Vec3::Zero(), rho);
  double previous_gap_l1 = 1e9;
  double previous_gap_linf = 1e9;
  for (int k : {20, 40, 80, 160, 320}) {
    QualityOptions options;
    options.wrench_sets.ellipsoid_points = k;
    options.compute_volumes = false;
    const GraspQuality q = compute_grasp_quality(grasp, options);
    const double lo1 = *q.l1.epsilon_inscribed;
    const double hi1 = *q.l1.epsilon_circumscribed;
    const double lo8 = *q.linf.epsilon_inscribed;
    const double hi8 = *q.linf.epsilon_circumscribed;
    // Exact computations of exact bounds: only round-off separates them from the closed form.
    EXPECT_LE(lo1, expected_l1 + 1e-12) << k;
    EXPECT_GE(hi1, expected_l1 - 1e-12) << k;
    EXPECT_LE(lo8, expected_linf + 1e-12) << k;
    EXPECT_GE(hi8, expected_linf - 1e-12) << k;
    EXPECT_LT(hi1 - lo1, previous_gap_l1) << k;
    EXPECT_LT(hi8 - lo8, previous_gap_linf) << k;
    previous_gap_l1 = hi1 - lo1;
    previous_gap_linf = hi8 - lo8;
  }
  // 320 points: within 1 % of the continuous value.
  EXPECT_LT(previous_gap_l1, 0.01 * expected_l1);
  EXPECT_LT(previous_gap_linf, 0.01 * expected_linf);
}

// REFERENCES §2: opposing point contacts cannot resist torsion about their axis.
TEST(GraspWrenchSpace, OpposingPointContactsAreRankDeficient) {
  const auto sets = sets_of({Contact::point_with_friction(Vec3(-0.02, 0, 0), Vec3(1, 0, 0), 0.5),
                             Contact::point_with_friction(Vec3(0.02, 0, 0), Vec3(-1, 0, 0), 0.5)});
  for (GwsType type : {GwsType::kL1, GwsType::kLinf}) {
    const GraspWrenchSpace gws(sets, type);
    EXPECT_EQ(gws.dimension(), 5);
    const EpsilonResult e = compute_epsilon(gws);
    EXPECT_EQ(e.epsilon, 0.0);
    EXPECT_FALSE(e.force_closure);
    EXPECT_NE(e.reason.find("span only 5 of the 6"), std::string::npos) << e.reason;
    // The missing direction is torsion about the grasp axis.
    EXPECT_NEAR(std::abs(e.worst_direction[3]), 1.0, 1e-9);
    const VolumeResult v = compute_volume(gws);
    EXPECT_EQ(v.volume, 0.0);
    EXPECT_FALSE(v.reason.empty());
  }
}

TEST(GraspWrenchSpace, OneSidedGraspIsNotForceClosure) {
  std::vector<Contact> contacts;
  for (int i = 0; i < 3; ++i) {
    contacts.push_back(Contact::soft_finger(Vec3(0.01 * i, 0.005 * (i % 2), -0.02),
                                            Vec3(0, 0.1 * i, 1), 0.5, 0.002));
  }
  WrenchSetOptions options;
  options.ellipsoid_points = 8;  // keeps the brute-force comparison (9³ points) quick
  const auto sets = sets_of(contacts, options);
  for (GwsType type : {GwsType::kL1, GwsType::kLinf}) {
    const GraspWrenchSpace gws(sets, type);
    const EpsilonResult e = compute_epsilon(gws);
    EXPECT_EQ(e.status, QualityStatus::kExact);
    EXPECT_FALSE(e.force_closure);
    EXPECT_EQ(e.epsilon, 0.0);
    EXPECT_NE(e.reason.find("origin is not strictly inside"), std::string::npos);
    // The reported direction is one the grasp cannot push along.
    Vec6 point;
    EXPECT_LE(gws.support(e.worst_direction, point), 1e-9);
    EXPECT_FALSE(compute_epsilon_brute_force(gws).force_closure);
  }
}

// The exact incremental epsilon equals brute-force Minkowski enumeration + Qhull.
TEST(GraspWrenchSpace, IncrementalEqualsBruteForceOnSmallGrasps) {
  struct Case {
    int contacts;
    ContactModel model;
    int edges;
    int points;
  };
  const Case cases[] = {{3, ContactModel::kPointWithFriction, 4, 0},
                        {4, ContactModel::kPointWithFriction, 4, 0},
                        {3, ContactModel::kPointWithFriction, 8, 0},
                        {2, ContactModel::kSoftFinger, 0, 8},
                        {3, ContactModel::kSoftFinger, 0, 6},
                        {2, ContactModel::kFiniteArea, 0, 6}};
  int compared = 0;
  for (const Case& c : cases) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      WrenchSetOptions options;
      if (c.edges) options.cone_edges = c.edges;
      if (c.points) options.ellipsoid_points = c.points;
      const auto sets = sets_of(random_ellipsoid_contacts(c.contacts, c.model, seed), options);
      for (GwsType type : {GwsType::kL1, GwsType::kLinf}) {
        const GraspWrenchSpace gws(sets, type);
        const EpsilonResult fast = compute_epsilon(gws);
        const EpsilonResult brute = compute_epsilon_brute_force(gws);
        ASSERT_EQ(brute.status, QualityStatus::kExact) << brute.reason;
        EXPECT_EQ(fast.force_closure, brute.force_closure);
        // Both exact; Qhull's facet offsets carry ~1e-12 round-off on O(1) wrenches.
        EXPECT_NEAR(fast.epsilon, brute.epsilon, 1e-9 * std::max(1.0, brute.epsilon))
            << "contacts " << c.contacts << " seed " << seed << " " << gws_type_name(type);
        if (brute.force_closure) ++compared;
        const VolumeResult pruned = compute_volume(gws);
        const VolumeResult all = compute_volume_brute_force(gws);
        ASSERT_TRUE(pruned.volume && all.volume) << pruned.reason << all.reason;
        EXPECT_NEAR(*pruned.volume, *all.volume, 1e-9 * *all.volume);
      }
    }
  }
  EXPECT_GE(compared, 10);  // the comparison must not pass vacuously on zeros
}

TEST(GraspWrenchSpace, SupportAtWorstDirectionIsEpsilonAndBoundsAllDirections) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (GwsType type : {GwsType::kL1, GwsType::kLinf}) {
    const GraspWrenchSpace gws(sets_of(random_ellipsoid_contacts(4, ContactModel::kSoftFinger, 5)),
                               type);
    const EpsilonResult e = compute_epsilon(gws);
    ASSERT_TRUE(e.force_closure);
    Vec6 point;
    EXPECT_NEAR(gws.support(e.worst_direction, point), e.epsilon, 1e-9);
    EXPECT_NEAR(e.worst_direction.norm(), 1.0, 1e-12);
    for (int i = 0; i < 2000; ++i) {
      Vec6 u;
      for (int k = 0; k < 6; ++k) u[k] = g(rng);
      EXPECT_GE(gws.support(u.normalized(), point), e.epsilon - 1e-12);
    }
  }
}

// Rotating all wrenches by diag(R, R) and translating the whole grasp leave ε and volume alone.
TEST(GraspWrenchSpace, InvariantUnderRigidMotion) {
  const auto contacts = random_ellipsoid_contacts(3, ContactModel::kSoftFinger, 11);
  std::vector<Contact> moved;
  const Vec3 shift(0.3, -0.2, 0.7);
  for (const Contact& c : contacts) {
    moved.push_back(Contact::soft_finger(c.position() + shift, c.frame().normal(), c.mu(), c.e_z()));
  }
  WrenchSetOptions options;
  options.ellipsoid_points = 12;
  const auto base = compute_contact_wrench_sets(Grasp(contacts, Vec3::Zero(), 0.03), options);
  const auto shifted = compute_contact_wrench_sets(Grasp(moved, shift, 0.03), options);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix<double, 6, 6> RR = Eigen::Matrix<double, 6, 6>::Zero();
  RR.topLeftCorner<3, 3>() = R;
  RR.bottomRightCorner<3, 3>() = R;
  std::vector<WrenchMatrix> rotated;
  for (const auto& s : base) rotated.push_back(s * RR.transpose());
  for (GwsType type : {GwsType::kL1, GwsType::kLinf}) {
    const GraspWrenchSpace a(base, type);
    const double eps = compute_epsilon(a).epsilon;
    const double vol = *compute_volume(a).volume;
    ASSERT_GT(eps, 0.0);
    for (const std::vector<WrenchMatrix>* other : std::array<const std::vector<WrenchMatrix>*, 2>{&shifted, &rotated}) {
      const GraspWrenchSpace b(*other, type);
      EXPECT_NEAR(compute_epsilon(b).epsilon, eps, 1e-10 * eps);
      EXPECT_NEAR(*compute_volume(b).volume, vol, 1e-9 * vol);
    }
  }
}

TEST(GraspWrenchSpace, AddingAContactNeverShrinksTheSpace) {
  const auto contacts = random_ellipsoid_contacts(4, ContactModel::kSoftFinger, 21);
  WrenchSetOptions options;
  options.ellipsoid_points = 6;
  for (GwsType type : {GwsType::kL1, GwsType::kLinf}) {
    double previous_eps = 0.0;
    double previous_vol = 0.0;
    for (size_t n = 1; n <= contacts.size(); ++n) {
      const std::vector<Contact> subset(contacts.begin(), contacts.begin() + n);
      const auto sets = compute_contact_wrench_sets(Grasp(subset, Vec3::Zero(), 0.03), options);
      const GraspWrenchSpace gws(sets, type);
      const double eps = compute_epsilon(gws).epsilon;
      VolumeOptions budget;
      budget.max_hull_points = 20'000;
      const VolumeResult vol = compute_volume(gws, budget);
      ASSERT_TRUE(vol.volume.has_value()) << vol.reason;
      EXPECT_GE(eps, previous_eps - 1e-12) << n;
      EXPECT_GE(*vol.volume, previous_vol * (1 - 1e-9)) << n;
      previous_eps = eps;
      previous_vol = *vol.volume;
    }
    EXPECT_GT(previous_eps, 0.0);
  }
}

TEST(GraspWrenchSpace, IterationLimitReportsABracketNotANumber) {
  const GraspWrenchSpace gws(sets_of(random_ellipsoid_contacts(4, ContactModel::kSoftFinger, 2)),
                             GwsType::kLinf);
  DepthOptions options;
  options.max_iterations = 2;
  const EpsilonResult capped = compute_epsilon(gws, options);
  const EpsilonResult exact = compute_epsilon(gws);
  EXPECT_EQ(capped.status, QualityStatus::kBracketed);
  EXPECT_NE(capped.reason.find("iteration limit"), std::string::npos);
  EXPECT_LE(capped.epsilon, exact.epsilon + 1e-12);
  EXPECT_GE(capped.upper_bound, exact.epsilon - 1e-12);
}

TEST(GraspWrenchSpace, IntractableVolumeIsNullWithReason) {
  const GraspWrenchSpace gws(sets_of(random_ellipsoid_contacts(3, ContactModel::kSoftFinger, 4)),
                             GwsType::kLinf);
  VolumeOptions options;
  options.max_hull_points = 500;
  const VolumeResult v = compute_volume(gws, options);
  EXPECT_FALSE(v.volume.has_value());
  EXPECT_NE(v.reason.find("intractable"), std::string::npos) << v.reason;
  EXPECT_THROW(compute_volume_brute_force(gws, 1000), InvalidInput);
}

TEST(GraspWrenchSpace, RejectsEmptyOrNonFiniteSets) {
  EXPECT_THROW(GraspWrenchSpace({}, GwsType::kL1), InvalidInput);
  EXPECT_THROW(GraspWrenchSpace({WrenchMatrix(0, 6)}, GwsType::kL1), InvalidInput);
  WrenchMatrix bad = WrenchMatrix::Zero(1, 6);
  bad(0, 2) = NAN;
  EXPECT_THROW(GraspWrenchSpace({bad}, GwsType::kLinf), InvalidInput);
}

}  // namespace
}  // namespace softgrasp
