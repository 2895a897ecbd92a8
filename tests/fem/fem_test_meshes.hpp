#pragma once
// Small meshes and helpers shared by the FEM tests.

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem::testing {

// The unit cube [0,1]³ as the 6 Kuhn tets around its main diagonal, positively oriented.
inline TetMesh unit_cube(std::vector<int> fixed = {0, 1, 2, 3}) {
  PointMatrix nodes(8, 3);
  for (int i = 0; i < 8; ++i) nodes.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  TetMatrix tets(6, 4);
  for (int t = 0; t < 6; ++t) {
    int v = 0;
    tets(t, 0) = 0;
    for (int s = 0; s < 3; ++s) {
      v |= 1 << kPerm[t][s];
      tets(t, s + 1) = v;
    }
    if (signed_tet_volume(nodes.row(tets(t, 0)).transpose(), nodes.row(tets(t, 1)).transpose(),
                          nodes.row(tets(t, 2)).transpose(),
                          nodes.row(tets(t, 3)).transpose()) < 0) {
      std::swap(tets(t, 2), tets(t, 3));
    }
  }
  return TetMesh(nodes, tets, std::move(fixed));
}

// The grid of boxes with corners at (xs[i], ys[j], zs[k]) (ascending), each box split into the 6
// Kuhn tets around its main diagonal (the same diagonal everywhere, so conforming), positively
// oriented; node (i, j, k) at index i + |xs|(j + |ys| k); fixed(i, j, k) picks the fixed nodes.
inline TetMesh kuhn_grid(const std::vector<double>& xs, const std::vector<double>& ys,
                         const std::vector<double>& zs,
                         const std::function<bool(int, int, int)>& fixed) {
  const int px = static_cast<int>(xs.size()), py = static_cast<int>(ys.size()),
            pz = static_cast<int>(zs.size());
  const auto id = [&](int i, int j, int k) { return i + px * (j + py * k); };
  PointMatrix nodes(px * py * pz, 3);
  std::vector<int> fixed_nodes;
  for (int k = 0; k < pz; ++k) {
    for (int j = 0; j < py; ++j) {
      for (int i = 0; i < px; ++i) {
        nodes.row(id(i, j, k)) << xs[static_cast<std::size_t>(i)],
            ys[static_cast<std::size_t>(j)], zs[static_cast<std::size_t>(k)];
        if (fixed(i, j, k)) fixed_nodes.push_back(id(i, j, k));
      }
    }
  }
  constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  TetMatrix tets(6 * (px - 1) * (py - 1) * (pz - 1), 4);
  Eigen::Index t = 0;
  for (int k = 0; k + 1 < pz; ++k) {
    for (int j = 0; j + 1 < py; ++j) {
      for (int i = 0; i + 1 < px; ++i) {
        const auto corner = [&](int bits) {
          return id(i + (bits & 1), j + ((bits >> 1) & 1), k + ((bits >> 2) & 1));
        };
        for (const auto& perm : kPerm) {
          int bits = 0;
          tets(t, 0) = corner(0);
          for (int s = 0; s < 3; ++s) {
            bits |= 1 << perm[s];
            tets(t, s + 1) = corner(bits);
          }
          const auto p = [&](int c) { return Vec3(nodes.row(tets(t, c)).transpose()); };
          if (signed_tet_volume(p(0), p(1), p(2), p(3)) < 0) std::swap(tets(t, 2), tets(t, 3));
          ++t;
        }
      }
    }
  }
  return TetMesh(nodes, tets, std::move(fixed_nodes));
}

// n + 1 evenly spaced values from a to b.
inline std::vector<double> evenly_spaced(double a, double b, int n) {
  std::vector<double> v(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) v[static_cast<std::size_t>(i)] = a + (b - a) * i / n;
  return v;
}

// A fresh directory under the system temp dir for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("softgrasp_fem_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

// Expects `body` to throw InvalidInput whose message contains every string in `parts`.
template <typename Body>
void expect_invalid(Body body, std::initializer_list<std::string> parts) {
  try {
    body();
  } catch (const softgrasp::InvalidInput& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(what.find(p), std::string::npos) << "missing '" << p << "' in: " << what;
    }
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InvalidInput, got another exception: " << e.what();
    return;
  }
  ADD_FAILURE() << "expected InvalidInput mentioning " << *parts.begin();
}

}  // namespace softgrasp::fem::testing
