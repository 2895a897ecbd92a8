#include "softgrasp/fem/mesh/tet_mesh.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

double signed_tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

namespace {

// Faces of a positively oriented tet (a, b, c, d), each oriented outward: the face opposite a is
// (b, c, d), opposite b (a, d, c), opposite c (a, b, d), opposite d (a, c, b).
constexpr int kFaceLocal[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

}  // namespace

TetMesh::TetMesh(PointMatrix nodes, TetMatrix tets, std::vector<int> fixed_nodes)
    : nodes_(std::move(nodes)), tets_(std::move(tets)), fixed_nodes_(std::move(fixed_nodes)) {
  const Eigen::Index n = nodes_.rows();
  if (tets_.rows() == 0) {
    throw InvalidInput(
        fmt::format("TetMesh: the mesh has no tetrahedra ({} nodes); "
                    "a volume mesh needs at least one tet",
                    n));
  }
  // coordinates
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(nodes_(i, k))) {
        throw InvalidInput(fmt::format(
            "TetMesh: node {} has a non-finite coordinate ({}, {}, {}); check the mesh file", i,
            nodes_(i, 0), nodes_(i, 1), nodes_(i, 2)));
      }
    }
  }
  // indices, orientation and volume
  std::vector<char> referenced(static_cast<std::size_t>(n), 0);
  for (Eigen::Index t = 0; t < tets_.rows(); ++t) {
    for (int k = 0; k < 4; ++k) {
      const int v = tets_(t, k);
      if (v < 0 || v >= n) {
        throw InvalidInput(fmt::format(
            "TetMesh: tet {} refers to node {} out of range [0, {}); check the node numbering", t,
            v, n));
      }
      referenced[static_cast<std::size_t>(v)] = 1;
    }
    const std::array<Vec3, 4> x = {
        nodes_.row(tets_(t, 0)).transpose(), nodes_.row(tets_(t, 1)).transpose(),
        nodes_.row(tets_(t, 2)).transpose(), nodes_.row(tets_(t, 3)).transpose()};
    double longest = 0.0;
    for (int a = 0; a < 4; ++a) {
      for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (x[a] - x[b]).norm());
    }
    const double volume = signed_tet_volume(x[0], x[1], x[2], x[3]);
    if (volume < 0.0) {
      throw InvalidInput(fmt::format(
          "TetMesh: tet {} ({} {} {} {}) is inverted (signed volume {:.6g} m^3); order its nodes "
          "so that det[b-a, c-a, d-a] > 0",
          t, tets_(t, 0), tets_(t, 1), tets_(t, 2), tets_(t, 3), volume));
    }
    if (!(volume > 1e-12 * longest * longest * longest)) {
      throw InvalidInput(fmt::format(
          "TetMesh: tet {} ({} {} {} {}) has zero volume ({:.6g} m^3, longest edge {:.6g} m); "
          "remove degenerate elements",
          t, tets_(t, 0), tets_(t, 1), tets_(t, 2), tets_(t, 3), volume, longest));
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!referenced[static_cast<std::size_t>(i)]) {
      throw InvalidInput(fmt::format(
          "TetMesh: node {} at ({}, {}, {}) is referenced by no tet; remove unused nodes", i,
          nodes_(i, 0), nodes_(i, 1), nodes_(i, 2)));
    }
  }
  // fixed nodes
  for (std::size_t k = 0; k < fixed_nodes_.size(); ++k) {
    const int v = fixed_nodes_[k];
    if (v < 0 || v >= n) {
      throw InvalidInput(fmt::format(
          "TetMesh: fixed node entry {} is {}, out of range [0, {}); check the fixed set", k, v,
          n));
    }
  }
  std::sort(fixed_nodes_.begin(), fixed_nodes_.end());
  fixed_nodes_.erase(std::unique(fixed_nodes_.begin(), fixed_nodes_.end()), fixed_nodes_.end());

  // boundary faces: those referenced by exactly one tet
  struct FaceUse {
    int count = 0;
    std::array<int, 3> oriented{};
    Eigen::Index tet = 0;
  };
  std::map<std::array<int, 3>, FaceUse> faces;
  for (Eigen::Index t = 0; t < tets_.rows(); ++t) {
    for (const auto& local : kFaceLocal) {
      const std::array<int, 3> oriented = {tets_(t, local[0]), tets_(t, local[1]),
                                           tets_(t, local[2])};
      std::array<int, 3> key = oriented;
      std::sort(key.begin(), key.end());
      FaceUse& use = faces[key];
      if (++use.count > 2) {
        throw InvalidInput(fmt::format(
            "TetMesh: face ({} {} {}) is shared by more than two tets (tets {} and {} and more); "
            "the mesh is not a manifold",
            key[0], key[1], key[2], use.tet, t));
      }
      use.oriented = oriented;
      use.tet = t;
    }
  }
  std::vector<std::array<int, 3>> boundary;
  for (const auto& [key, use] : faces) {
    if (use.count == 1) boundary.push_back(use.oriented);
  }
  boundary_faces_.resize(static_cast<Eigen::Index>(boundary.size()), 3);
  std::vector<char> on_boundary(static_cast<std::size_t>(n), 0);
  for (std::size_t f = 0; f < boundary.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      boundary_faces_(static_cast<Eigen::Index>(f), k) = boundary[f][static_cast<std::size_t>(k)];
      on_boundary[static_cast<std::size_t>(boundary[f][static_cast<std::size_t>(k)])] = 1;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (on_boundary[static_cast<std::size_t>(i)]) boundary_nodes_.push_back(static_cast<int>(i));
  }
}

bool TetMesh::is_fixed(int node) const {
  return std::binary_search(fixed_nodes_.begin(), fixed_nodes_.end(), node);
}

double TetMesh::tet_volume(Eigen::Index t) const {
  return signed_tet_volume(nodes_.row(tets_(t, 0)).transpose(), nodes_.row(tets_(t, 1)).transpose(),
                           nodes_.row(tets_(t, 2)).transpose(),
                           nodes_.row(tets_(t, 3)).transpose());
}

double TetMesh::volume() const {
  double v = 0.0;
  for (Eigen::Index t = 0; t < tets_.rows(); ++t) v += tet_volume(t);
  return v;
}

}  // namespace softgrasp::fem
