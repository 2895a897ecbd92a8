#pragma once
/// @file
/// A validated triangle surface mesh (object geometry, link geometry), SI units (m).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "softgrasp/core/types.hpp"

namespace softgrasp::object {

/// #F by 3 vertex indices, one triangle per row, counter-clockwise seen from outside.
using FaceMatrix = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// An immutable triangle mesh.
///
/// Invariants (checked on construction, InvalidInput naming the index and value otherwise):
/// at least one face; finite coordinates; indices in [0, #V); no face with a repeated index or
/// zero area (below 1e-14 of its longest edge squared). Closedness and orientation are not
/// required here; consumers that need them (mass properties) check them.
class TriangleMesh {
 public:
  /// @param vertices #V by 3 positions (m).
  /// @param faces #F by 3 indices into `vertices`.
  /// @throws InvalidInput on any violated invariant.
  TriangleMesh(PointMatrix vertices, FaceMatrix faces);

  const PointMatrix& vertices() const { return vertices_; }
  const FaceMatrix& faces() const { return faces_; }
  Eigen::Index num_vertices() const { return vertices_.rows(); }
  Eigen::Index num_faces() const { return faces_.rows(); }

  /// Unit normal of face f, (b−a)×(c−a) normalised.
  Vec3 face_normal(Eigen::Index f) const;
  /// Area of face f (m²).
  double face_area(Eigen::Index f) const;
  /// Axis-aligned bounds: row 0 the minimum corner, row 1 the maximum corner (m).
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> bounds() const;

  /// The mesh with every vertex mapped by `pose` (x ↦ pose · x).
  TriangleMesh transformed(const Eigen::Isometry3d& pose) const;
  /// The mesh with every vertex multiplied by `factor` (> 0; e.g. 1e-3 for files in mm).
  TriangleMesh scaled(double factor) const;

 private:
  PointMatrix vertices_;
  FaceMatrix faces_;
};

}  // namespace softgrasp::object
