#pragma once
/// @file
/// TetMesh: a validated linear tetrahedral mesh (the FEM model's geometry), its outward boundary
/// surface and its set of fixed (Dirichlet) nodes.

#include <Eigen/Core>
#include <vector>

#include "softgrasp/core/types.hpp"

namespace softgrasp::fem {

/// #T by 4 node indices of linear tetrahedra, one per row (row-major).
using TetMatrix = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;
/// #F by 3 node indices of triangles, one per row (row-major).
using TriangleMatrix = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Signed volume (m³) of the tetrahedron (a, b, c, d): det[b−a, c−a, d−a] / 6, positive when
/// (b−a, c−a, d−a) is right-handed.
double signed_tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// An immutable, validated tetrahedral mesh.
///
/// Invariants (checked on construction, InvalidInput naming the index and value otherwise):
/// at least one tet; finite coordinates; indices in [0, #N); every tet positively oriented with a
/// volume above 1e-12 of its longest edge cubed (inverted and degenerate tets are rejected, not
/// repaired); every node referenced by some tet; no face shared by more than two tets; fixed
/// node indices in range (duplicates are merged).
class TetMesh {
 public:
  /// @param nodes #N by 3 node positions (m).
  /// @param tets #T by 4 node indices, each positively oriented (see signed_tet_volume).
  /// @param fixed_nodes indices of the nodes held at zero displacement (any order).
  /// @throws InvalidInput on any violated invariant.
  TetMesh(PointMatrix nodes, TetMatrix tets, std::vector<int> fixed_nodes = {});

  const PointMatrix& nodes() const { return nodes_; }
  const TetMatrix& tets() const { return tets_; }
  /// Sorted, unique fixed node indices.
  const std::vector<int>& fixed_nodes() const { return fixed_nodes_; }
  /// Boundary faces (faces of exactly one tet), oriented with outward normals
  /// ((b−a)×(c−a) points out of the body).
  const TriangleMatrix& boundary_faces() const { return boundary_faces_; }
  /// Sorted indices of the nodes on the boundary surface.
  const std::vector<int>& boundary_nodes() const { return boundary_nodes_; }

  Eigen::Index num_nodes() const { return nodes_.rows(); }
  Eigen::Index num_tets() const { return tets_.rows(); }
  /// True when node i is fixed (O(log #fixed)).
  bool is_fixed(int node) const;
  /// Volume (m³) of tet t.
  double tet_volume(Eigen::Index t) const;
  /// Total volume (m³).
  double volume() const;

 private:
  PointMatrix nodes_;
  TetMatrix tets_;
  std::vector<int> fixed_nodes_;
  TriangleMatrix boundary_faces_;
  std::vector<int> boundary_nodes_;
};

}  // namespace softgrasp::fem
