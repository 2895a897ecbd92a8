#include "mesh_index.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object::internal {

namespace {

constexpr int kLeafSize = 4;

// Traversal stack without heap allocation; the median-split tree's depth is log2(#F) + 1 and
// each pop pushes at most two children, so 2·64 entries cover any mesh that fits in memory.
class NodeStack {
 public:
  explicit NodeStack(int root) { push(root); }
  bool empty() const { return size_ == 0; }
  void push(int node) {
    SOFTGRASP_CHECK(size_ < static_cast<int>(nodes_.size()), "AABB tree traversal stack overflow");
    nodes_[static_cast<std::size_t>(size_++)] = node;
  }
  int pop() { return nodes_[static_cast<std::size_t>(--size_)]; }

 private:
  std::array<int, 128> nodes_{};
  int size_ = 0;
};

double squared_box_distance(const Eigen::AlignedBox3d& box, const Vec3& q) {
  return box.squaredExteriorDistance(q);
}

// Slab test: entry parameter of the ray into the box, or +inf when it misses (t ≥ 0 only).
double ray_box_entry(const Eigen::AlignedBox3d& box, const Vec3& o, const Vec3& inv_d) {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    double a = (box.min()(i) - o(i)) * inv_d(i);
    double b = (box.max()(i) - o(i)) * inv_d(i);
    if (std::isnan(a) || std::isnan(b)) {
      // direction component 0 and origin on the slab plane: inside iff within the slab
      if (o(i) < box.min()(i) || o(i) > box.max()(i))
        return std::numeric_limits<double>::infinity();
      continue;
    }
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

}  // namespace

TriangleHit closest_on_triangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  TriangleHit hit;
  const auto done = [&](const Vec3& p, Feature feature, int local) {
    hit.point = p;
    hit.squared_distance = (q - p).squaredNorm();
    hit.feature = feature;
    hit.local = local;
    return hit;
  };
  const Vec3 ab = b - a, ac = c - a, ap = q - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return done(a, Feature::kVertex, 0);
  const Vec3 bp = q - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return done(b, Feature::kVertex, 1);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return done(a + (d1 / (d1 - d3)) * ab, Feature::kEdge, 0);
  const Vec3 cp = q - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return done(c, Feature::kVertex, 2);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return done(a + (d2 / (d2 - d6)) * ac, Feature::kEdge, 2);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return done(b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), Feature::kEdge, 1);
  }
  const double denom = 1.0 / (va + vb + vc);
  return done(a + ab * (vb * denom) + ac * (vc * denom), Feature::kFace, 0);
}

MeshIndex::MeshIndex(const TriangleMesh& mesh) : vertices_(mesh.vertices()), faces_(mesh.faces()) {
  const auto nf = faces_.rows();
  const auto n = static_cast<std::size_t>(nf);
  normals_.resize(n);
  areas_.resize(n);
  for (Eigen::Index f = 0; f < nf; ++f) {
    normals_[static_cast<std::size_t>(f)] = mesh.face_normal(f);
    areas_[static_cast<std::size_t>(f)] = mesh.face_area(f);
  }

  // edges: undirected vertex pair -> incident (face, local edge), in face order
  std::map<std::pair<int, int>, std::vector<std::pair<Eigen::Index, int>>> edges;
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int u = faces_(f, k), w = faces_(f, (k + 1) % 3);
      edges[{std::min(u, w), std::max(u, w)}].emplace_back(f, k);
    }
  }
  neighbour_.setConstant(nf, 3, -1);
  edge_normals_.assign(3 * n, Vec3::Zero());
  for (const auto& [key, incident] : edges) {
    Vec3 sum = Vec3::Zero();
    for (const auto& [f, k] : incident) sum += normals_[static_cast<std::size_t>(f)];
    if (!(sum.norm() > 1e-12)) sum = normals_[static_cast<std::size_t>(incident.front().first)];
    sum.normalize();
    for (const auto& [f, k] : incident)
      edge_normals_[3 * static_cast<std::size_t>(f) + static_cast<std::size_t>(k)] = sum;
    if (incident.size() == 2) {
      neighbour_(incident[0].first, incident[0].second) = incident[1].first;
      neighbour_(incident[1].first, incident[1].second) = incident[0].first;
    }
  }

  // angle-weighted vertex pseudo-normals
  vertex_normals_.assign(static_cast<std::size_t>(vertices_.rows()), Vec3::Zero());
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = vertex(f, k);
      const Vec3 e1 = (vertex(f, (k + 1) % 3) - p).normalized();
      const Vec3 e2 = (vertex(f, (k + 2) % 3) - p).normalized();
      const double angle = std::acos(std::clamp(e1.dot(e2), -1.0, 1.0));
      vertex_normals_[static_cast<std::size_t>(faces_(f, k))] +=
          angle * normals_[static_cast<std::size_t>(f)];
    }
  }
  for (auto& v : vertex_normals_) {
    if (v.norm() > 1e-12) v.normalize();
  }

  const auto box = mesh.bounds();
  size_ = (box.row(1) - box.row(0)).norm();

  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * n / kLeafSize + 2);
  build(0, static_cast<int>(n));
}

Vec3 MeshIndex::vertex(Eigen::Index f, int k) const {
  return vertices_.row(faces_(f, k)).transpose();
}

Vec3 MeshIndex::face_centroid(Eigen::Index f) const {
  return (vertex(f, 0) + vertex(f, 1) + vertex(f, 2)) / 3.0;
}

int MeshIndex::build(int begin, int end) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, centroids;
  for (int i = begin; i < end; ++i) {
    const Eigen::Index f = order_[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k) box.extend(vertex(f, k));
    centroids.extend(face_centroid(f));
  }
  nodes_[static_cast<std::size_t>(id)].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[static_cast<std::size_t>(id)].begin = begin;
    nodes_[static_cast<std::size_t>(id)].end = end;
    return id;
  }
  // median split on the longest centroid axis; ties broken by face index (deterministic)
  Eigen::Index axis = 0;
  centroids.sizes().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  const auto key = [&](int f) { return face_centroid(f)(axis); };
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) {
                     const double ka = key(a), kb = key(b);
                     return ka < kb || (ka == kb && a < b);
                   });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  nodes_[static_cast<std::size_t>(id)].left = left;
  nodes_[static_cast<std::size_t>(id)].right = right;
  return id;
}

TriangleHit MeshIndex::closest(const Vec3& q) const {
  TriangleHit best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  NodeStack stack(0);
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<std::size_t>(stack.pop())];
    if (squared_box_distance(node.box, q) > best.squared_distance) continue;
    if (node.left < 0) {
      for (int i = node.begin; i < node.end; ++i) {
        const Eigen::Index f = order_[static_cast<std::size_t>(i)];
        TriangleHit hit = closest_on_triangle(q, vertex(f, 0), vertex(f, 1), vertex(f, 2));
        if (hit.squared_distance < best.squared_distance ||
            (hit.squared_distance == best.squared_distance && f < best.face)) {
          hit.face = f;
          best = hit;
        }
      }
      continue;
    }
    // visit the nearer child first (pushed last)
    const Node& l = nodes_[static_cast<std::size_t>(node.left)];
    const Node& r = nodes_[static_cast<std::size_t>(node.right)];
    if (squared_box_distance(l.box, q) <= squared_box_distance(r.box, q)) {
      stack.push(node.right);
      stack.push(node.left);
    } else {
      stack.push(node.left);
      stack.push(node.right);
    }
  }
  return best;
}

Vec3 MeshIndex::feature_normal(const TriangleHit& hit) const {
  const auto f = static_cast<std::size_t>(hit.face);
  switch (hit.feature) {
    case Feature::kFace:
      return normals_[f];
    case Feature::kEdge:
      return edge_normals_[3 * f + static_cast<std::size_t>(hit.local)];
    case Feature::kVertex:
      return vertex_normals_[static_cast<std::size_t>(faces_(hit.face, hit.local))];
  }
  return normals_[f];
}

std::optional<std::pair<double, Eigen::Index>> MeshIndex::ray_cast(const Vec3& origin,
                                                                   const Vec3& direction) const {
  const Vec3 inv_d = direction.cwiseInverse();
  double best_t = std::numeric_limits<double>::infinity();
  Eigen::Index best_face = -1;
  NodeStack stack(0);
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<std::size_t>(stack.pop())];
    const double entry = ray_box_entry(node.box, origin, inv_d);
    if (std::isinf(entry) || entry > best_t) continue;  // a miss, or behind the best hit
    if (node.left >= 0) {
      stack.push(node.right);
      stack.push(node.left);
      continue;
    }
    for (int i = node.begin; i < node.end; ++i) {
      const Eigen::Index f = order_[static_cast<std::size_t>(i)];
      // Möller–Trumbore, both sides of the face
      const Vec3 a = vertex(f, 0), e1 = vertex(f, 1) - a, e2 = vertex(f, 2) - a;
      const Vec3 p = direction.cross(e2);
      const double det = e1.dot(p);
      if (std::abs(det) < 1e-300) continue;
      const double inv = 1.0 / det;
      const Vec3 s = origin - a;
      const double u = s.dot(p) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const Vec3 qv = s.cross(e1);
      const double v = direction.dot(qv) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      const double t = e2.dot(qv) * inv;
      if (t >= 0.0 && (t < best_t || (t == best_t && f < best_face))) {
        best_t = t;
        best_face = f;
      }
    }
  }
  if (best_face < 0) return std::nullopt;
  return std::pair{best_t, best_face};
}

std::vector<Eigen::Index> MeshIndex::faces_within(const Vec3& p, double r) const {
  std::vector<Eigen::Index> found;
  const double r2 = r * r;
  NodeStack stack(0);
  while (!stack.empty()) {
    const Node& node = nodes_[static_cast<std::size_t>(stack.pop())];
    if (squared_box_distance(node.box, p) > r2) continue;
    if (node.left >= 0) {
      stack.push(node.right);
      stack.push(node.left);
      continue;
    }
    for (int i = node.begin; i < node.end; ++i) {
      const Eigen::Index f = order_[static_cast<std::size_t>(i)];
      if (closest_on_triangle(p, vertex(f, 0), vertex(f, 1), vertex(f, 2)).squared_distance <= r2) {
        found.push_back(f);
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace softgrasp::object::internal
