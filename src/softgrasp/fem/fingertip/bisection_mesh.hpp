#pragma once
// Private: conforming newest-vertex (Maubach) bisection of a Kuhn lattice in a reference box,
// mapped to physical space by a smooth map. Shared by the parametric fingertip generators.

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem::internal {

// A tet under Maubach bisection: ordered corners (x0..x3) and tag k in {1, 2, 3}; its refinement
// edge is x0–xk.
struct TaggedTet {
  std::array<int, 4> v;
  int k;
};

class BisectionMesh {
 public:
  // `map` sends reference points to physical points (m); it must be smooth and orientation
  // consistent on the reference box so that mapped tets stay valid once refined.
  explicit BisectionMesh(std::function<Vec3(const Vec3&)> map) : map_(std::move(map)) {}

  int add_vertex(const Vec3& ref) {
    ref_.push_back(ref);
    phys_.push_back(map_(ref));
    return static_cast<int>(ref_.size()) - 1;
  }

  // Midpoint of edge (a, b), created once and shared by every tet on that edge.
  int midpoint(int a, int b) {
    const std::uint64_t key = edge_key(a, b);
    const auto it = midpoints_.find(key);
    if (it != midpoints_.end()) return it->second;
    const int m =
        add_vertex(0.5 * (ref_[static_cast<std::size_t>(a)] + ref_[static_cast<std::size_t>(b)]));
    midpoints_.emplace(key, m);
    return m;
  }

  bool has_midpoint(int a, int b) const { return midpoints_.count(edge_key(a, b)) != 0; }

  // Maubach: z = mid(x0, xk); children (x0..x_{k-1}, z, x_{k+1}..x3) and
  // (x1..xk, z, x_{k+1}..x3), both with tag k−1 (3 after 1).
  void bisect(const TaggedTet& t, std::vector<TaggedTet>& out) {
    const std::size_t k = static_cast<std::size_t>(t.k);
    const int z = midpoint(t.v[0], t.v[k]);
    const int child_tag = t.k > 1 ? t.k - 1 : 3;
    TaggedTet first{t.v, child_tag};
    first.v[k] = z;
    TaggedTet second{t.v, child_tag};
    for (std::size_t i = 0; i < k; ++i) second.v[i] = t.v[i + 1];
    second.v[k] = z;
    out.push_back(first);
    out.push_back(second);
  }

  const Vec3& phys(int i) const { return phys_[static_cast<std::size_t>(i)]; }
  const Vec3& ref(int i) const { return ref_[static_cast<std::size_t>(i)]; }
  std::size_t num_vertices() const { return ref_.size(); }

  // Kuhn lattice of the box origin + [0, cells·cell_size]: every cell split into the 6 tets
  // along its main diagonal (x0 = lowest corner, tag 3), a conforming triangulation.
  std::vector<TaggedTet> kuhn_lattice(const Vec3& origin, const std::array<int, 3>& cells,
                                      const Vec3& cell_size) {
    std::vector<int> grid;
    auto grid_index = [&](int i, int j, int k) {
      return static_cast<std::size_t>((k * (cells[1] + 1) + j) * (cells[0] + 1) + i);
    };
    for (int k = 0; k <= cells[2]; ++k) {
      for (int j = 0; j <= cells[1]; ++j) {
        for (int i = 0; i <= cells[0]; ++i) {
          grid.push_back(
              add_vertex(origin + Vec3(cell_size.x() * i, cell_size.y() * j, cell_size.z() * k)));
        }
      }
    }
    constexpr int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                         {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    std::vector<TaggedTet> tets;
    for (int k = 0; k < cells[2]; ++k) {
      for (int j = 0; j < cells[1]; ++j) {
        for (int i = 0; i < cells[0]; ++i) {
          for (const auto& perm : kPermutations) {
            std::array<int, 3> c = {i, j, k};
            TaggedTet t{{grid[grid_index(c[0], c[1], c[2])], 0, 0, 0}, 3};
            for (std::size_t s = 0; s < 3; ++s) {
              ++c[static_cast<std::size_t>(perm[s])];
              t.v[s + 1] = grid[grid_index(c[0], c[1], c[2])];
            }
            tets.push_back(t);
          }
        }
      }
    }
    return tets;
  }

  // Bisects every tet whose longest physical edge exceeds the smallest target size at its
  // corners, then bisects until no tet has a hanging midpoint on an edge (conformity closure);
  // repeats until every tet meets its target.
  void refine(std::vector<TaggedTet>& tets, const std::function<double(const Vec3&)>& target,
              const char* what) {
    constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (int pass = 0;; ++pass) {
      SOFTGRASP_CHECK(pass < 400, std::string(what) + " refinement did not terminate");
      std::vector<TaggedTet> next;
      next.reserve(tets.size() * 2);
      bool refined = false;
      for (const TaggedTet& t : tets) {
        double longest = 0.0;
        double smallest_target = std::numeric_limits<double>::infinity();
        for (const auto& e : kEdges) {
          longest = std::max(longest, (phys(t.v[static_cast<std::size_t>(e[0])]) -
                                       phys(t.v[static_cast<std::size_t>(e[1])]))
                                          .norm());
        }
        for (int v : t.v) smallest_target = std::min(smallest_target, target(phys(v)));
        if (longest > smallest_target) {
          bisect(t, next);
          refined = true;
        } else {
          next.push_back(t);
        }
      }
      tets.swap(next);
      if (!refined) break;
      for (int closure = 0;; ++closure) {
        SOFTGRASP_CHECK(closure < 400, std::string(what) + " conformity closure did not terminate");
        next.clear();
        bool changed = false;
        for (const TaggedTet& t : tets) {
          bool hanging = false;
          for (const auto& e : kEdges) {
            if (has_midpoint(t.v[static_cast<std::size_t>(e[0])],
                             t.v[static_cast<std::size_t>(e[1])])) {
              hanging = true;
              break;
            }
          }
          if (hanging) {
            bisect(t, next);
            changed = true;
          } else {
            next.push_back(t);
          }
        }
        tets.swap(next);
        if (!changed) break;
      }
    }
  }

  // Positively oriented tet rows of the physical mesh.
  TetMatrix tet_matrix(const std::vector<TaggedTet>& tets) const {
    TetMatrix out(static_cast<Eigen::Index>(tets.size()), 4);
    for (std::size_t t = 0; t < tets.size(); ++t) {
      std::array<int, 4> v = tets[t].v;
      if (signed_tet_volume(phys(v[0]), phys(v[1]), phys(v[2]), phys(v[3])) < 0.0) {
        std::swap(v[2], v[3]);
      }
      for (std::size_t a = 0; a < 4; ++a) {
        out(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(a)) = v[a];
      }
    }
    return out;
  }

 private:
  static std::uint64_t edge_key(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return (lo << 32) | hi;
  }

  std::function<Vec3(const Vec3&)> map_;
  std::vector<Vec3> ref_;
  std::vector<Vec3> phys_;
  std::unordered_map<std::uint64_t, int> midpoints_;
};

}  // namespace softgrasp::fem::internal
