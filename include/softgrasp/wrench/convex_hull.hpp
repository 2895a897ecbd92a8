#pragma once
/// @file
/// Convex hulls of point sets in 2–8 dimensions (adapter over reentrant Qhull; Qhull's types never
/// appear here). Thread-safe: each call owns its Qhull state and captures Qhull's text.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace softgrasp {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct ConvexHull {
  /// False when Qhull failed; `message` then holds Qhull's own first error line.
  bool ok = false;
  std::string message;
  /// Volume in the points' dimension.
  double volume = 0.0;
  /// Row indices of the input points that are hull vertices, ascending.
  std::vector<int> vertices;
  /// Outward unit facet normals (#F by d) and offsets: n·x = offset on the facet, so the
  /// signed distance from the origin to facet f is offsets[f].
  RowMatrixXd normals;
  Eigen::VectorXd offsets;
};

/// Hull of #N by d points (d ≥ 2, N ≥ d+1, full-dimensional; check rank first: Qhull reports a
/// flat input as an error). Qhull runs with triangulated output ("Qt") and default merging.
ConvexHull compute_convex_hull(const RowMatrixXd& points);

/// An orthonormal basis (#r by d rows) of the affine span of the rows, and its origin (a row
/// of the input). Used to hull point sets that are flat in their ambient space.
struct AffineSpan {
  Eigen::VectorXd origin;
  RowMatrixXd basis;
};
AffineSpan compute_affine_span(const RowMatrixXd& points);

}  // namespace softgrasp
