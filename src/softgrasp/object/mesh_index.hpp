#pragma once
// Private to the object module: an AABB tree over a TriangleMesh's faces with the adjacency and
// angle-weighted pseudo-normals (Bærentzen & Aanæs 2005) that signed closest-point queries need.

#include <optional>
#include <vector>

#include "softgrasp/core/types.hpp"
#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::object::internal {

/// Which part of a triangle a closest point lies on.
enum class Feature { kFace, kEdge, kVertex };

/// The nearest point of one face to a query.
struct TriangleHit {
  Vec3 point = Vec3::Zero();
  double squared_distance = 0.0;
  Eigen::Index face = -1;
  Feature feature = Feature::kFace;
  int local = 0;  // edge k (from corner k to corner k+1) or vertex k of the face
};

/// Nearest point on triangle (a, b, c) to q (Ericson, Real-Time Collision Detection, §5.1.5).
TriangleHit closest_on_triangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

class MeshIndex {
 public:
  explicit MeshIndex(const TriangleMesh& mesh);

  /// The nearest surface point to q; ties go to the lowest face index. Deterministic.
  TriangleHit closest(const Vec3& q) const;
  /// Outward pseudo-normal of the hit's feature (face normal, edge or vertex pseudo-normal).
  Vec3 feature_normal(const TriangleHit& hit) const;
  /// First hit t ≥ 0 of the ray origin + t·direction and its face.
  std::optional<std::pair<double, Eigen::Index>> ray_cast(const Vec3& origin,
                                                          const Vec3& direction) const;
  /// Faces whose nearest point to p is within distance r, in increasing index order.
  std::vector<Eigen::Index> faces_within(const Vec3& p, double r) const;

  /// Neighbour across edge k of face f (the edge from corner k to k+1), -1 on a boundary or a
  /// non-manifold edge.
  Eigen::Index neighbour(Eigen::Index f, int k) const { return neighbour_(f, k); }
  const Vec3& face_normal(Eigen::Index f) const { return normals_[static_cast<std::size_t>(f)]; }
  double face_area(Eigen::Index f) const { return areas_[static_cast<std::size_t>(f)]; }
  Vec3 face_centroid(Eigen::Index f) const;
  Vec3 vertex(Eigen::Index f, int k) const;
  /// Diagonal of the mesh's bounds (m).
  double size() const { return size_; }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int left = -1, right = -1;  // children, -1 for leaves
    int begin = 0, end = 0;     // leaf face range in order_
  };
  int build(int begin, int end);

  PointMatrix vertices_;
  FaceMatrix faces_;
  std::vector<Vec3> normals_;
  std::vector<double> areas_;
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 3, Eigen::RowMajor> neighbour_;
  std::vector<Vec3> edge_normals_;    // 3 per face
  std::vector<Vec3> vertex_normals_;  // per vertex
  double size_ = 0.0;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace softgrasp::object::internal
