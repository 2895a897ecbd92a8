#include "softgrasp/fem/sphere_fingertip.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {
namespace {

// A tet under Maubach bisection: ordered corners (x0..x3) and tag k in {1, 2, 3}; its refinement
// edge is x0–xk.
struct TaggedTet {
  std::array<int, 4> v;
  int k;
};

class BisectionMesh {
 public:
  explicit BisectionMesh(double radius) : radius_(radius) {}

  int add_vertex(const Vec3& ref) {
    ref_.push_back(ref);
    phys_.push_back(radius_ * cube_to_ball(ref));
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

  // Cube [−1,1]³ → unit ball; faces go to the sphere.
  static Vec3 cube_to_ball(const Vec3& p) {
    const double x2 = p.x() * p.x();
    const double y2 = p.y() * p.y();
    const double z2 = p.z() * p.z();
    return {p.x() * std::sqrt(1.0 - y2 / 2.0 - z2 / 2.0 + y2 * z2 / 3.0),
            p.y() * std::sqrt(1.0 - z2 / 2.0 - x2 / 2.0 + z2 * x2 / 3.0),
            p.z() * std::sqrt(1.0 - x2 / 2.0 - y2 / 2.0 + x2 * y2 / 3.0)};
  }

 private:
  static std::uint64_t edge_key(int a, int b) {
    const auto lo = static_cast<std::uint64_t>(std::min(a, b));
    const auto hi = static_cast<std::uint64_t>(std::max(a, b));
    return (lo << 32) | hi;
  }

  double radius_;
  std::vector<Vec3> ref_;
  std::vector<Vec3> phys_;
  std::unordered_map<std::uint64_t, int> midpoints_;
};

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

void check_option(bool ok, const char* field, double value, const char* range) {
  if (!ok) {
    throw InvalidInput(
        fmt::format("SphereFingertipOptions.{}: must be {}, got {}", field, range, value));
  }
}

}  // namespace

TetMesh make_sphere_fingertip(const SphereFingertipOptions& o) {
  check_option(std::isfinite(o.radius) && o.radius > 0.0, "radius", o.radius, "> 0 (m)");
  check_option(
      std::isfinite(o.contact_radius) && o.contact_radius > 0.0 && o.contact_radius <= o.radius,
      "contact_radius", o.contact_radius, "in (0, radius] (m)");
  check_option(std::isfinite(o.elements_across_contact) && o.elements_across_contact >= 1.0 &&
                   o.elements_across_contact <= 200.0,
               "elements_across_contact", o.elements_across_contact, "in [1, 200]");
  check_option(std::isfinite(o.fine_zone_factor) && o.fine_zone_factor >= 1.0, "fine_zone_factor",
               o.fine_zone_factor, ">= 1");
  check_option(std::isfinite(o.growth) && o.growth > 0.0, "growth", o.growth, "> 0");
  check_option(std::isfinite(o.max_element_size) && o.max_element_size >= 0.0, "max_element_size",
               o.max_element_size, ">= 0 (m, 0 = R/2)");

  const double h_contact = o.contact_radius / o.elements_across_contact;
  const double h_max = o.max_element_size > 0.0 ? o.max_element_size : 0.5 * o.radius;
  const double r_fine = o.fine_zone_factor * o.contact_radius;
  const Vec3 pole(0.0, 0.0, -o.radius);
  // target longest edge at a point: h_contact in the surface layer of the contact zone, growing
  // linearly with the distance beyond the zone and with the depth below the surface
  auto target = [&](const Vec3& x) {
    const double beyond = std::max(0.0, (x - pole).norm() - r_fine);
    const double depth = std::max(0.0, o.radius - x.norm());
    return std::min(h_max, h_contact + o.growth * (beyond + depth));
  };

  // Kuhn lattice of [−1,1]²×[−1,0], cells of size 1/2: every cube split into the 6 tets along
  // its main diagonal (x0 = lowest corner, tag 3), which is a conforming triangulation.
  BisectionMesh mesh(o.radius);
  constexpr int kCells[3] = {4, 4, 2};
  std::vector<int> grid;
  auto grid_index = [&](int i, int j, int k) {
    return (k * (kCells[1] + 1) + j) * (kCells[0] + 1) + i;
  };
  for (int k = 0; k <= kCells[2]; ++k) {
    for (int j = 0; j <= kCells[1]; ++j) {
      for (int i = 0; i <= kCells[0]; ++i) {
        grid.push_back(mesh.add_vertex(Vec3(-1.0 + 0.5 * i, -1.0 + 0.5 * j, -1.0 + 0.5 * k)));
      }
    }
  }
  constexpr int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                       {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<TaggedTet> tets;
  for (int k = 0; k < kCells[2]; ++k) {
    for (int j = 0; j < kCells[1]; ++j) {
      for (int i = 0; i < kCells[0]; ++i) {
        for (const auto& perm : kPermutations) {
          std::array<int, 3> c = {i, j, k};
          TaggedTet t{{grid[static_cast<std::size_t>(grid_index(c[0], c[1], c[2]))], 0, 0, 0}, 3};
          for (std::size_t s = 0; s < 3; ++s) {
            ++c[static_cast<std::size_t>(perm[s])];
            t.v[s + 1] = grid[static_cast<std::size_t>(grid_index(c[0], c[1], c[2]))];
          }
          tets.push_back(t);
        }
      }
    }
  }

  // refine: bisect every tet whose longest edge exceeds the target size at its point nearest
  // the pole, then bisect until no tet has a hanging midpoint on an edge (conformity closure)
  for (int pass = 0;; ++pass) {
    SOFTGRASP_CHECK(pass < 400, "sphere fingertip refinement did not terminate");
    std::vector<TaggedTet> next;
    next.reserve(tets.size() * 2);
    bool refined = false;
    for (const TaggedTet& t : tets) {
      double longest = 0.0;
      double smallest_target = std::numeric_limits<double>::infinity();
      for (const auto& e : kEdges) {
        longest = std::max(longest, (mesh.phys(t.v[static_cast<std::size_t>(e[0])]) -
                                     mesh.phys(t.v[static_cast<std::size_t>(e[1])]))
                                        .norm());
      }
      for (int v : t.v) smallest_target = std::min(smallest_target, target(mesh.phys(v)));
      if (longest > smallest_target) {
        mesh.bisect(t, next);
        refined = true;
      } else {
        next.push_back(t);
      }
    }
    tets.swap(next);
    if (!refined) break;
    for (int closure = 0;; ++closure) {
      SOFTGRASP_CHECK(closure < 400, "sphere fingertip conformity closure did not terminate");
      next.clear();
      bool changed = false;
      for (const TaggedTet& t : tets) {
        bool hanging = false;
        for (const auto& e : kEdges) {
          if (mesh.has_midpoint(t.v[static_cast<std::size_t>(e[0])],
                                t.v[static_cast<std::size_t>(e[1])])) {
            hanging = true;
            break;
          }
        }
        if (hanging) {
          mesh.bisect(t, next);
          changed = true;
        } else {
          next.push_back(t);
        }
      }
      tets.swap(next);
      if (!changed) break;
    }
  }

  // export: positively oriented tets; the flat face z = 0 (exact in the dyadic reference
  // coordinates) is fixed
  PointMatrix nodes(static_cast<Eigen::Index>(mesh.num_vertices()), 3);
  std::vector<int> fixed;
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    Vec3 p = mesh.phys(static_cast<int>(i));
    if (mesh.ref(static_cast<int>(i)).z() == 0.0) {
      p.z() = 0.0;
      fixed.push_back(static_cast<int>(i));
    }
    nodes.row(static_cast<Eigen::Index>(i)) = p.transpose();
  }
  TetMatrix tet_matrix(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t t = 0; t < tets.size(); ++t) {
    std::array<int, 4> v = tets[t].v;
    if (signed_tet_volume(mesh.phys(v[0]), mesh.phys(v[1]), mesh.phys(v[2]), mesh.phys(v[3])) <
        0.0) {
      std::swap(v[2], v[3]);
    }
    for (std::size_t a = 0; a < 4; ++a) {
      tet_matrix(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(a)) = v[a];
    }
  }
  return TetMesh(std::move(nodes), std::move(tet_matrix), std::move(fixed));
}

}  // namespace softgrasp::fem
