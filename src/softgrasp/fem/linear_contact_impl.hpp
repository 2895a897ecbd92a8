#pragma once
// Private: the state of LinearContactSolver shared by its plane solve (plane_contact.cpp) and its
// curved-surface solve (surface_contact.cpp).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <unordered_map>
#include <vector>

#include "softgrasp/fem/plane_contact.hpp"
#include "sparse_cholesky.hpp"

namespace softgrasp::fem {

struct LinearContactSolver::Impl {
  TetMesh mesh;
  ElasticMaterial material;
  Eigen::SparseMatrix<double> K;
  std::vector<int> free_index;  // per global DoF: index among the free DoFs, or −1 when fixed
  Eigen::Index num_free = 0;
  internal::SparseCholesky cholesky;
  double factor_seconds = 0.0;
  std::vector<int> candidates;     // non-fixed boundary nodes
  std::vector<int> candidate_pos;  // per node: position in candidates, or −1
  double length_scale = 0.0;       // bounding-box diagonal (m)
  // flexibility columns for the plane normal `cached_normal`: column j holds m·u_i at every
  // candidate i for a unit force m at candidate node j (G_ij, m/N; symmetric by reciprocity)
  Vec3 cached_normal = Vec3::Zero();
  std::unordered_map<int, Eigen::VectorXd> columns;
  // flexibility blocks for per-node normals (curved surfaces): block j (3·#candidates × 3) holds
  // the displacements of every candidate for unit forces e_x, e_y, e_z at candidate node j
  // (K⁻¹ restricted to candidate DoFs, m/N); independent of any normal, so never invalidated
  std::unordered_map<int, Eigen::MatrixXd> blocks;

  Impl(TetMesh m, const ElasticMaterial& mat) : mesh(std::move(m)), material(mat) {}

  // Solves K_ff w = f_f for a set of global load vectors given as free-DoF columns.
  Eigen::MatrixXd solve_free(const Eigen::MatrixXd& rhs) const { return cholesky.solve(rhs); }

  // Computes the missing flexibility blocks of `nodes` (3 solves each, batched).
  void ensure_blocks(const std::vector<int>& nodes, int* solves);

  void ensure_columns(const std::vector<int>& nodes, const Vec3& m, int* solves) {
    std::vector<int> missing;
    for (int j : nodes) {
      if (columns.find(j) == columns.end()) missing.push_back(j);
    }
    constexpr std::size_t kBatch = 64;
    for (std::size_t start = 0; start < missing.size(); start += kBatch) {
      const std::size_t count = std::min(kBatch, missing.size() - start);
      Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(num_free, static_cast<Eigen::Index>(count));
      for (std::size_t c = 0; c < count; ++c) {
        const int j = missing[start + c];
        for (int k = 0; k < 3; ++k) {
          const int f = free_index[static_cast<std::size_t>(3 * j + k)];
          if (f >= 0) rhs(f, static_cast<Eigen::Index>(c)) = m(k);
        }
      }
      const Eigen::MatrixXd w = solve_free(rhs);
      *solves += static_cast<int>(count);
      for (std::size_t c = 0; c < count; ++c) {
        Eigen::VectorXd col(static_cast<Eigen::Index>(candidates.size()));
        for (std::size_t i = 0; i < candidates.size(); ++i) {
          double v = 0.0;
          for (int k = 0; k < 3; ++k) {
            const int f = free_index[static_cast<std::size_t>(3 * candidates[i] + k)];
            if (f >= 0) v += m(k) * w(f, static_cast<Eigen::Index>(c));
          }
          col(static_cast<Eigen::Index>(i)) = v;
        }
        columns.emplace(missing[start + c], std::move(col));
      }
    }
  }
};

}  // namespace softgrasp::fem
