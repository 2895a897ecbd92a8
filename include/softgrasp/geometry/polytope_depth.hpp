#pragma once
/// @file
/// Exact depth of the origin in a convex polytope known only through its support function.
///
/// The support function of a Minkowski sum is the sum of the summands' support functions, so the
/// L∞ grasp wrench space never has to be enumerated. An inner polytope P (the hull of support
/// points) is grown by adding, in the direction u of its facet nearest the origin, the support
/// point of the full set, until that facet is supporting (h(u) = offset): the idea of the paper's
/// ref. [19], i.e. an expanding-polytope iteration in D dimensions. Since P ⊆ S,
///   offset of P's nearest facet ≤ depth(S) ≤ h(u) for every unit u,
/// so the result is a certified bracket that closes to the exact value.

#include <functional>
#include <vector>

#include <Eigen/Core>

namespace softgrasp {

enum class DepthStatus {
  kConverged,         ///< bracket closed to the tolerance: depth is exact
  kNotFullDimensional,///< the support points span fewer than D dimensions: no interior
  kIterationLimit,    ///< stopped at max_iterations; [depth, upper_bound] still brackets it
  kNumericalFailure,  ///< the hull update became inconsistent; the bracket still holds
};

template <int D>
struct PolytopeDepth {
  using Vec = Eigen::Matrix<double, D, 1>;
  DepthStatus status = DepthStatus::kConverged;
  /// Signed distance from the origin to the boundary of the inner polytope: positive when the
  /// origin is inside. A lower bound on the set's depth (exact when converged).
  double depth = 0.0;
  /// The least support value h(u) met: an upper bound on the depth.
  double upper_bound = 0.0;
  /// Outward unit normal of the nearest facet: the direction of least support ("worst").
  Vec direction = Vec::Zero();
  /// Affine dimension of the points seen (D unless kNotFullDimensional).
  int rank = D;
  int iterations = 0;
  int vertices = 0;
  int facets = 0;
  /// Absolute tolerance used for convergence, in the units of the points.
  double tolerance = 0.0;
};

/// h(u) = max over the set of u·x; writes a maximiser (a support point) into `point`.
template <int D>
using SupportFunction =
    std::function<double(const Eigen::Matrix<double, D, 1>& u, Eigen::Matrix<double, D, 1>& point)>;

struct DepthOptions {
  /// Convergence when h(u) − offset ≤ relative_tolerance · (largest point norm seen).
  double relative_tolerance = 1e-10;
  /// Also bounded by the hull's capacity of 65 534 vertices (one per iteration).
  int max_iterations = 60000;
};

/// Depth of the origin in the convex set whose support function is `support`. `seeds` are
/// points of the set (at least D+1 affinely independent ones, or support points are used to
/// find them). Deterministic; no global state.
template <int D>
PolytopeDepth<D> compute_polytope_depth(const SupportFunction<D>& support,
                                        const std::vector<Eigen::Matrix<double, D, 1>>& seeds,
                                        const DepthOptions& options = {});

extern template PolytopeDepth<3> compute_polytope_depth<3>(
    const SupportFunction<3>&, const std::vector<Eigen::Matrix<double, 3, 1>>&,
    const DepthOptions&);
extern template PolytopeDepth<6> compute_polytope_depth<6>(
    const SupportFunction<6>&, const std::vector<Eigen::Matrix<double, 6, 1>>&,
    const DepthOptions&);

}  // namespace softgrasp
