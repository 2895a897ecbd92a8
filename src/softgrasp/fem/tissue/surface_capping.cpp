#include "softgrasp/fem/tissue/surface_capping.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/tissue/thumb_geometry_internal.hpp"

namespace softgrasp::fem {
namespace {

// Vertices with identical coordinates merged onto their first copy (faces renumbered, vertex
// array unchanged so indices keep referring to the input).
TriangleMatrix merged_faces(const SurfaceTriangles& s, const char* what) {
  const Eigen::Index nv = s.vertices.rows();
  std::map<std::array<double, 3>, int> first;
  std::vector<int> remap(static_cast<std::size_t>(nv));
  for (Eigen::Index i = 0; i < nv; ++i) {
    const std::array<double, 3> key{s.vertices(i, 0), s.vertices(i, 1), s.vertices(i, 2)};
    remap[static_cast<std::size_t>(i)] = first.emplace(key, static_cast<int>(i)).first->second;
  }
  TriangleMatrix f = s.faces;
  for (Eigen::Index k = 0; k < f.rows(); ++k) {
    for (int j = 0; j < 3; ++j) {
      const int v = f(k, j);
      if (v < 0 || v >= nv) {
        throw InvalidInput(
            fmt::format("{}: face {} vertex index {} is out of [0, {})", what, k, v, nv));
      }
      f(k, j) = remap[static_cast<std::size_t>(v)];
    }
  }
  return f;
}

SurfaceBoundary boundary_of(const Eigen::Index nv, const TriangleMatrix& faces, const char* what) {
  // undirected edge → (use count, direction of its first use)
  std::map<std::pair<int, int>, std::pair<int, std::pair<int, int>>> edges;
  for (Eigen::Index k = 0; k < faces.rows(); ++k) {
    for (int j = 0; j < 3; ++j) {
      const int a = faces(k, j), b = faces(k, (j + 1) % 3);
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      if (e.first++ == 0) e.second = {a, b};
    }
  }
  SurfaceBoundary out;
  std::map<int, int> next;
  for (const auto& [key, use] : edges) {
    if (use.first >= 3) ++out.non_manifold_edges;
    if (use.first != 1) continue;
    ++out.boundary_edges;
    const auto [a, b] = use.second;
    if (!next.emplace(a, b).second) {
      throw InvalidInput(fmt::format(
          "{}: boundary vertex {} starts two boundary edges (a pinched boundary); the loops are "
          "ambiguous",
          what, a));
    }
  }
  (void)nv;
  std::map<int, bool> visited;
  for (const auto& [start, unused] : next) {
    (void)unused;
    if (visited[start]) continue;
    std::vector<int> loop;
    int v = start;
    while (!visited[v]) {
      visited[v] = true;
      loop.push_back(v);
      const auto it = next.find(v);
      if (it == next.end()) {
        throw InvalidInput(fmt::format("{}: boundary through vertex {} does not close", what, v));
      }
      v = it->second;
    }
    if (v != start) {
      throw InvalidInput(
          fmt::format("{}: boundary through vertex {} does not close into a loop", what, start));
    }
    out.loops.push_back(std::move(loop));
  }
  return out;
}

}  // namespace

SurfaceBoundary surface_boundary(const SurfaceTriangles& surface) {
  return boundary_of(surface.vertices.rows(), merged_faces(surface, "surface"), "surface");
}

CappedSurface cap_open_surface(const SurfaceTriangles& surface, const CapOptions& options,
                               const char* what) {
  if (!std::isfinite(options.planarity_tolerance) || options.planarity_tolerance < 0.0 ||
      options.planarity_tolerance > 1.0) {
    throw InvalidInput(fmt::format("cap options.planarity_tolerance: must be in [0, 1], got {}",
                                   options.planarity_tolerance));
  }
  if (options.min_loop_vertices < 3) {
    throw InvalidInput(fmt::format("cap options.min_loop_vertices: must be >= 3, got {}",
                                   options.min_loop_vertices));
  }
  for (Eigen::Index i = 0; i < surface.vertices.rows(); ++i) {
    if (!surface.vertices.row(i).allFinite()) {
      throw InvalidInput(fmt::format("{}: vertex {} is not finite", what, i));
    }
  }
  const TriangleMatrix faces = merged_faces(surface, what);
  const SurfaceBoundary b = boundary_of(surface.vertices.rows(), faces, what);
  if (b.non_manifold_edges > 0) {
    throw InvalidInput(fmt::format("{}: {} non-manifold edge(s) (used by 3 or more faces)", what,
                                   b.non_manifold_edges));
  }
  if (b.loops.empty()) {
    throw InvalidInput(fmt::format("{}: has no boundary edge (already closed)", what));
  }

  CappedSurface out;
  out.boundary_edges = b.boundary_edges;
  out.loops = static_cast<int>(b.loops.size());
  out.surface.vertices = surface.vertices;
  Eigen::Index fan_faces = 0;
  for (const auto& loop : b.loops) fan_faces += static_cast<Eigen::Index>(loop.size()) - 2;
  out.surface.faces.resize(faces.rows() + fan_faces, 3);
  out.surface.faces.topRows(faces.rows()) = faces;

  Eigen::Index f = faces.rows();
  for (std::size_t l = 0; l < b.loops.size(); ++l) {
    const std::vector<int>& loop = b.loops[l];
    const int n = static_cast<int>(loop.size());
    if (n < options.min_loop_vertices) {
      throw InvalidInput(fmt::format("{}: boundary loop {} has {} vertices, fewer than {}", what, l,
                                     n, options.min_loop_vertices));
    }
    // centroid and least-squares plane of the loop's vertices
    Vec3 c = Vec3::Zero();
    for (int v : loop) c += surface.vertices.row(v).transpose();
    c /= n;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    double reach = 0.0;
    for (int v : loop) {
      const Vec3 d = surface.vertices.row(v).transpose() - c;
      cov += d * d.transpose();
      reach = std::max(reach, d.norm());
    }
    Vec3 normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
    double off_plane = 0.0;
    for (int v : loop) {
      off_plane =
          std::max(off_plane, std::abs(normal.dot(surface.vertices.row(v).transpose() - c)));
    }
    const double planarity = reach > 0.0 ? off_plane / reach : 0.0;
    if (!(reach > 0.0) || planarity > options.planarity_tolerance) {
      throw InvalidInput(fmt::format(
          "{}: boundary loop {} ({} vertices) is not planar enough to cap: largest distance from "
          "its plane / largest radius = {:.3g} > planarity_tolerance {}",
          what, l, n, planarity, options.planarity_tolerance));
    }
    // project the loop, reversed (the cap traverses each boundary edge the other way), on its
    // plane, oriented counter-clockwise; then clip ears
    std::vector<int> poly(loop.rbegin(), loop.rend());
    const Vec3 e1 = normal.unitOrthogonal();
    const Vec3 e2 = normal.cross(e1);
    std::vector<Eigen::Vector2d> q;
    for (int v : poly) {
      const Vec3 d = surface.vertices.row(v).transpose() - c;
      q.emplace_back(d.dot(e1), d.dot(e2));
    }
    double twice_area = 0.0;
    for (int k = 0; k < n; ++k) {
      const auto& a = q[static_cast<std::size_t>(k)];
      const auto& b2 = q[static_cast<std::size_t>((k + 1) % n)];
      twice_area += a.x() * b2.y() - a.y() * b2.x();
    }
    if (twice_area < 0.0) {
      // looking from the other side: mirror the second coordinate
      for (auto& p2 : q) p2.y() = -p2.y();
    }
    auto cross2 = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a,
                     const Eigen::Vector2d& b2) {
      return (a.x() - o.x()) * (b2.y() - o.y()) - (a.y() - o.y()) * (b2.x() - o.x());
    };
    // a simple polygon: no two non-adjacent edges touch
    for (int i = 0; i < n; ++i) {
      for (int j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        const auto& a0 = q[static_cast<std::size_t>(i)];
        const auto& a1 = q[static_cast<std::size_t>((i + 1) % n)];
        const auto& b0 = q[static_cast<std::size_t>(j)];
        const auto& b1 = q[static_cast<std::size_t>((j + 1) % n)];
        const double d1 = cross2(a0, a1, b0), d2 = cross2(a0, a1, b1);
        const double d3 = cross2(b0, b1, a0), d4 = cross2(b0, b1, a1);
        if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) {
          throw InvalidInput(fmt::format(
              "{}: boundary loop {} ({} vertices) is not a simple polygon when projected on its "
              "plane (edges {} and {} cross); it cannot be capped",
              what, l, n, i, j));
        }
      }
    }
    std::vector<int> live(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) live[static_cast<std::size_t>(k)] = k;
    int cap_faces = 0;
    while (live.size() > 3) {
      bool clipped = false;
      const std::size_t m = live.size();
      for (std::size_t k = 0; k < m && !clipped; ++k) {
        const int ia = live[(k + m - 1) % m], ib = live[k], ic = live[(k + 1) % m];
        const auto& A = q[static_cast<std::size_t>(ia)];
        const auto& B = q[static_cast<std::size_t>(ib)];
        const auto& C = q[static_cast<std::size_t>(ic)];
        if (!(cross2(A, B, C) > 0.0)) continue;  // reflex or degenerate corner
        bool empty = true;
        for (std::size_t j = 0; j < m && empty; ++j) {
          const int ip = live[j];
          if (ip == ia || ip == ib || ip == ic) continue;
          const auto& P = q[static_cast<std::size_t>(ip)];
          empty = !(cross2(A, B, P) >= 0.0 && cross2(B, C, P) >= 0.0 && cross2(C, A, P) >= 0.0);
        }
        if (!empty) continue;
        out.surface.faces.row(f++) << poly[static_cast<std::size_t>(ia)],
            poly[static_cast<std::size_t>(ib)], poly[static_cast<std::size_t>(ic)];
        ++cap_faces;
        live.erase(live.begin() + static_cast<std::ptrdiff_t>(k));
        clipped = true;
      }
      if (!clipped) {
        throw InvalidInput(fmt::format(
            "{}: boundary loop {} ({} vertices) is not a simple polygon when projected on its "
            "plane (no ear left with {} vertices to go); it cannot be capped",
            what, l, n, live.size()));
      }
    }
    out.surface.faces.row(f++) << poly[static_cast<std::size_t>(live[0])],
        poly[static_cast<std::size_t>(live[1])], poly[static_cast<std::size_t>(live[2])];
    ++cap_faces;
    out.loop_vertices.push_back(n);
    out.loop_planarity.push_back(planarity);
    out.cap_faces.push_back(cap_faces);
  }
  detail::check_closed_oriented(out.surface, what);
  return out;
}

}  // namespace softgrasp::fem
