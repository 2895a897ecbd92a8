#pragma once
// Private: the sparsity pattern of a tet mesh's 3N×3N stiffness (and neo-Hookean tangent), built
// once per mesh, with each tet's positions in the value array, so that assembly scatters the
// 12×12 element matrices straight into a copy of the pattern instead of building triplets and
// sorting them (setFromTriplets) every time. The pattern and the summation order (tet order) are
// those of setFromTriplets, so the assembled matrix is the same, bit for bit.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem::internal {

struct StiffnessPattern {
  // 3N×3N, column-major and compressed, all values 0: the union of the tets' 3×3 node blocks
  Eigen::SparseMatrix<double> matrix;
  // per tet t, block (a, b) and column j of node b's 3: offsets[48 t + 12 a + 3 b + j] is the
  // position in matrix.valuePtr() of entry (3·tets(t, a), 3·tets(t, b) + j); rows +1, +2 follow
  std::vector<int> offsets;

  // values[·] += the element matrix Ke (12×12, corner a axis i at 3a + i) of tet t
  template <typename Matrix>
  void scatter(Eigen::Index t, const Matrix& Ke, double* values) const {
    const int* off = offsets.data() + 48 * t;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) {
        for (int j = 0; j < 3; ++j) {
          double* v = values + off[12 * a + 3 * b + j];
          for (int i = 0; i < 3; ++i) v[i] += Ke(3 * a + i, 3 * b + j);
        }
      }
    }
  }
};

// The pattern of `mesh` (cached per thread for the last few meshes, recognised by their node
// count and tet array, so repeated assemblies of one mesh build it once).
std::shared_ptr<const StiffnessPattern> stiffness_pattern(const TetMesh& mesh);

// The lower triangle of the free rows and columns of K (free_index: per DoF its free index or
// −1, increasing over the free DoFs), for the Cholesky; no triplets.
Eigen::SparseMatrix<double> free_lower(const Eigen::SparseMatrix<double>& K,
                                       const std::vector<int>& free_index, Eigen::Index num_free);

}  // namespace softgrasp::fem::internal
