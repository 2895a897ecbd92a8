#pragma once
// Mean tet edge lengths of a mesh in two regions, for tests of graded meshes.

#include <functional>

#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::testing {

/// Mean edge length (m) and count of the tets whose centroid satisfies a predicate.
struct EdgeStats {
  double mean = 0.0;
  int tets = 0;
};

inline EdgeStats mean_tet_edge(const fem::TetMesh& m, const std::function<bool(const Vec3&)>& where) {
  EdgeStats s;
  double sum = 0.0;
  for (Eigen::Index t = 0; t < m.num_tets(); ++t) {
    Vec3 c = Vec3::Zero();
    double edge = 0.0;
    for (int i = 0; i < 4; ++i) {
      c += m.nodes().row(m.tets()(t, i)).transpose() / 4.0;
      for (int j = i + 1; j < 4; ++j) {
        edge += (m.nodes().row(m.tets()(t, i)) - m.nodes().row(m.tets()(t, j))).norm() / 6.0;
      }
    }
    if (where(c)) {
      sum += edge;
      ++s.tets;
    }
  }
  s.mean = s.tets > 0 ? sum / s.tets : 0.0;
  return s;
}

}  // namespace softgrasp::testing
