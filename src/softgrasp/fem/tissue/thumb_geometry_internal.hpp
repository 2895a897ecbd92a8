#pragma once
// Private helpers of thumb.cpp and surface_capping.cpp: an icosphere, closest points on
// triangles, the closed-and-oriented check of a triangle surface.

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/mesh/gmsh_mesher.hpp"

namespace softgrasp::fem::detail {

// The unit icosphere: the icosahedron with vertex 0 = +e_z, vertex 1 = −e_z, an upper ring of 5
// at angles 72°k and a lower ring at 36° + 72°k (so the mesh is symmetric under y → −y),
// subdivided s times by edge midpoints pushed onto the sphere. Faces counter-clockwise seen from
// outside. 10·4^s + 2 vertices, 20·4^s faces. Deterministic.
inline SurfaceTriangles unit_icosphere(int s) {
  std::vector<Vec3> v;
  v.emplace_back(0.0, 0.0, 1.0);
  v.emplace_back(0.0, 0.0, -1.0);
  const double pi = std::acos(-1.0);
  const double zr = 1.0 / std::sqrt(5.0);
  const double rr = 2.0 / std::sqrt(5.0);
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * pi * k / 5.0;
    v.emplace_back(rr * std::cos(a), rr * std::sin(a), zr);
  }
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * pi * (k + 0.5) / 5.0;
    v.emplace_back(rr * std::cos(a), rr * std::sin(a), -zr);
  }
  std::vector<std::array<int, 3>> f;
  for (int k = 0; k < 5; ++k) {
    const int u0 = 2 + k, u1 = 2 + (k + 1) % 5;
    const int l0 = 7 + k, l1 = 7 + (k + 1) % 5;
    f.push_back({0, u0, u1});
    f.push_back({u0, l0, u1});
    f.push_back({l0, l1, u1});
    f.push_back({1, l1, l0});
  }
  for (int level = 0; level < s; ++level) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      const int id = static_cast<int>(v.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<std::array<int, 3>> g;
    g.reserve(4 * f.size());
    for (const auto& t : f) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      g.push_back({t[0], ab, ca});
      g.push_back({ab, t[1], bc});
      g.push_back({ca, bc, t[2]});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  SurfaceTriangles out;
  out.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.vertices.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  }
  out.faces.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) {
    out.faces.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  }
  return out;
}

// The point of triangle (a, b, c) closest to p (Ericson, Real-Time Collision Detection §5.1.5).
inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Directed edge counts: every undirected edge must be used exactly once in each direction.
// Throws InvalidInput naming the surface and the first offending edge.
inline void check_closed_oriented(const SurfaceTriangles& s, const std::string& name) {
  const Eigen::Index nv = s.vertices.rows();
  if (s.faces.rows() < 4) {
    throw InvalidInput(
        fmt::format("{}: needs at least 4 faces to be closed, got {}", name, s.faces.rows()));
  }
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = s.faces(f, k), b = s.faces(f, (k + 1) % 3);
      if (a < 0 || a >= nv || b < 0 || b >= nv) {
        throw InvalidInput(
            fmt::format("{}: face {} has a vertex index out of [0, {})", name, f, nv));
      }
      ++directed[{a, b}];
    }
  }
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    const int reverse = back == directed.end() ? 0 : back->second;
    if (count != 1 || reverse != 1) {
      throw InvalidInput(fmt::format(
          "{}: edge ({}, {}) is used {} time(s) in this direction and {} in the other; the "
          "surface must be closed and consistently oriented (each once)",
          name, edge.first, edge.second, count, reverse));
    }
  }
}

}  // namespace softgrasp::fem::detail
