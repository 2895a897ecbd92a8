#pragma once
// Small meshes and helpers shared by the FEM tests.

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/tet_mesh.hpp"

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
