#include "softgrasp/geometry/polytope_depth.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "softgrasp/wrench/convex_hull.hpp"

namespace softgrasp {
namespace {

template <int D>
using Points = std::vector<Eigen::Matrix<double, D, 1>>;

template <int D>
SupportFunction<D> support_of(const Points<D>& points) {
  return [points](const Eigen::Matrix<double, D, 1>& u, Eigen::Matrix<double, D, 1>& out) {
    double best = -1e300;
    for (const auto& p : points) {
      if (u.dot(p) > best) {
        best = u.dot(p);
        out = p;
      }
    }
    return best;
  };
}

TEST(PolytopeDepth, CubeHasDepthOne) {
  Points<3> cube;
  for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  const auto r = compute_polytope_depth<3>(support_of<3>(cube), cube);
  EXPECT_EQ(r.status, DepthStatus::kConverged);
  EXPECT_NEAR(r.depth, 1.0, 1e-12);
  EXPECT_NEAR(r.upper_bound, 1.0, 1e-12);
  EXPECT_NEAR(r.direction.cwiseAbs().maxCoeff(), 1.0, 1e-12);  // an axis
}

TEST(PolytopeDepth, OctahedronHasDepthOneOverSqrt3) {
  Points<3> octa;
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    v[k / 2] = k % 2 ? -1.0 : 1.0;
    octa.push_back(v);
  }
  const auto r = compute_polytope_depth<3>(support_of<3>(octa), octa);
  EXPECT_EQ(r.status, DepthStatus::kConverged);
  EXPECT_NEAR(r.depth, 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(PolytopeDepth, OriginOutsideGivesNonPositiveDepth) {
  Points<3> cube;
  for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1 ? 3 : 1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  const auto r = compute_polytope_depth<3>(support_of<3>(cube), cube);
  EXPECT_EQ(r.status, DepthStatus::kConverged);
  EXPECT_LE(r.depth, 0.0);
  EXPECT_LE(r.upper_bound, 0.0);  // h(u) ≤ 0 certifies the origin is not interior
}

TEST(PolytopeDepth, FlatSetIsNotFullDimensional) {
  Points<3> square{{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
  const auto r = compute_polytope_depth<3>(support_of<3>(square), square);
  EXPECT_EQ(r.status, DepthStatus::kNotFullDimensional);
  EXPECT_EQ(r.rank, 2);
}

TEST(PolytopeDepth, IterationLimitKeepsACertifiedBracket) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  Points<6> cloud;
  for (int i = 0; i < 400; ++i) {
    Eigen::Matrix<double, 6, 1> v;
    for (int k = 0; k < 6; ++k) v[k] = g(rng);
    cloud.push_back(v.normalized());
  }
  DepthOptions options;
  options.max_iterations = 3;
  const auto capped = compute_polytope_depth<6>(support_of<6>(cloud), {}, options);
  const auto exact = compute_polytope_depth<6>(support_of<6>(cloud), {});
  ASSERT_EQ(exact.status, DepthStatus::kConverged);
  EXPECT_EQ(capped.status, DepthStatus::kIterationLimit);
  EXPECT_LE(capped.depth, exact.depth + 1e-12);
  EXPECT_GE(capped.upper_bound, exact.depth - 1e-12);
}

// Against Qhull's facets on random clouds: the inscribed radius is the least facet offset.
TEST(PolytopeDepth, MatchesQhullOnRandomClouds6D) {
  std::mt19937 rng(42);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 30 + 15 * trial;
    Points<6> cloud;
    RowMatrixXd matrix(n, 6);
    for (int i = 0; i < n; ++i) {
      Eigen::Matrix<double, 6, 1> v;
      for (int k = 0; k < 6; ++k) v[k] = g(rng) + (k == 0 ? 0.3 : 0.0);
      cloud.push_back(v);
      matrix.row(i) = v.transpose();
    }
    const ConvexHull hull = compute_convex_hull(matrix);
    ASSERT_TRUE(hull.ok) << hull.message;
    const double expected = hull.offsets.minCoeff();
    const auto r = compute_polytope_depth<6>(support_of<6>(cloud), cloud);
    ASSERT_EQ(r.status, DepthStatus::kConverged);
    if (expected > 0) {
      // Both are exact up to round-off on O(1) coordinates.
      EXPECT_NEAR(r.depth, expected, 1e-9) << "trial " << trial;
    } else {
      EXPECT_LE(r.depth, 1e-9) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace softgrasp
