// Half solves with the sparse Cholesky factor (src/softgrasp/fem/linalg/sparse_cholesky.hpp,
// half_solved_loads.hpp; issue 3 item 9): the contact solves take the flexibility of contact
// nodes as Gram products of pruned forward half solves y = L⁻¹ P b and displacements from one
// backward half solve. Both are checked against full solves of the same factorization — an
// independent route (CHOLMOD's own solve visits the whole factor). Tolerance 1e-11 relative:
// both routes are backward stable and K_ff's condition number is ~1e5 here.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "softgrasp/fem/linalg/half_solved_loads.hpp"  // private (src/)
#include "softgrasp/fem/linalg/sparse_cholesky.hpp"    // private (src/)

namespace softgrasp::fem {
namespace {

using internal::HalfSolvedLoads;
using internal::SparseCholesky;

struct FreeStiffness {
  Eigen::SparseMatrix<double> lower;  // K_ff, lower triangle
  Eigen::SparseMatrix<double> full;   // K_ff, both triangles
  std::vector<int> surface_dofs;      // free DoFs of boundary nodes
};

FreeStiffness sphere_stiffness() {
  SphereFingertipOptions o;
  o.radius = 0.01;
  o.contact_radius = hertz_sphere_on_plane(0.01, 1e6, 0.3, 0.05).contact_radius;
  o.elements_across_contact = 1.0;
  const LinearContactSolver solver(make_sphere_fingertip(o), ElasticMaterial{1e6, 0.3});
  const TetMesh& mesh = solver.mesh();
  const Eigen::SparseMatrix<double>& K = solver.stiffness();
  std::vector<int> index(static_cast<std::size_t>(K.rows()), -1);
  int n = 0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    if (mesh.is_fixed(static_cast<int>(i))) continue;
    for (int c = 0; c < 3; ++c) index[static_cast<std::size_t>(3 * i + c)] = n++;
  }
  std::vector<Eigen::Triplet<double>> lower, full;
  for (int col = 0; col < K.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int r = index[static_cast<std::size_t>(it.row())];
      const int c = index[static_cast<std::size_t>(it.col())];
      if (r < 0 || c < 0) continue;
      full.emplace_back(r, c, it.value());
      if (r >= c) lower.emplace_back(r, c, it.value());
    }
  }
  FreeStiffness out;
  out.lower.resize(n, n);
  out.lower.setFromTriplets(lower.begin(), lower.end());
  out.full.resize(n, n);
  out.full.setFromTriplets(full.begin(), full.end());
  for (int node : mesh.boundary_nodes()) {
    if (mesh.is_fixed(node)) continue;
    for (int c = 0; c < 3; ++c) out.surface_dofs.push_back(index[static_cast<std::size_t>(3 * node + c)]);
  }
  return out;
}

// Random loads with 1–3 non-zeros on surface DoFs (like a contact node's load).
std::vector<SparseCholesky::SparseRhs> random_loads(const std::vector<int>& dofs, int count,
                                                    unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, dofs.size() - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<SparseCholesky::SparseRhs> out(static_cast<std::size_t>(count));
  for (auto& b : out) {
    const std::size_t first = pick(rng) / 3 * 3;  // the x DoF of a node (DoFs come in threes)
    for (std::size_t k = 0; k < 3; ++k) {
      if (k == 0 || value(rng) > 0.0) b.emplace_back(dofs[first + k], value(rng));
    }
  }
  return out;
}

Eigen::MatrixXd dense(const std::vector<SparseCholesky::SparseRhs>& loads, Eigen::Index n) {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(loads.size()));
  for (std::size_t c = 0; c < loads.size(); ++c) {
    for (const auto& [row, v] : loads[c]) B(row, static_cast<Eigen::Index>(c)) += v;
  }
  return B;
}

TEST(FemHalfSolve, GramOfForwardHalfSolvesIsTheFlexibility) {
  const FreeStiffness k = sphere_stiffness();
  SparseCholesky chol;
  ASSERT_TRUE(chol.factorize(k.lower));
  const auto loads = random_loads(k.surface_dofs, 40, 7);
  const Eigen::MatrixXd B = dense(loads, k.lower.rows());
  const Eigen::MatrixXd X = chol.solve(B);
  const Eigen::MatrixXd flexibility = B.transpose() * X;  // bᵢᵀ K⁻¹ bⱼ by full solves
  const SparseCholesky::HalfSolve h = chol.forward(loads);
  ASSERT_EQ(h.values.rows(), static_cast<Eigen::Index>(h.rows.size()));
#if SOFTGRASP_HAVE_CHOLMOD
  // pruning: a few surface loads reach only part of the supernodal factor (Eigen's fallback
  // returns every row)
  EXPECT_LT(h.rows.size(), static_cast<std::size_t>(k.lower.rows()));
#endif
  EXPECT_TRUE(std::is_sorted(h.rows.begin(), h.rows.end()));
  const Eigen::MatrixXd gram = h.values.transpose() * h.values;
  EXPECT_LT((gram - flexibility).norm(), 1e-11 * flexibility.norm());
}

TEST(FemHalfSolve, BackwardOfTheForwardHalfIsTheFullSolve) {
  const FreeStiffness k = sphere_stiffness();
  SparseCholesky chol;
  ASSERT_TRUE(chol.factorize(k.lower));
  const auto loads = random_loads(k.surface_dofs, 3, 11);
  const SparseCholesky::HalfSolve h = chol.forward(loads);
  const Eigen::MatrixXd X = chol.solve(dense(loads, k.lower.rows()));
  for (Eigen::Index c = 0; c < 3; ++c) {
    // rows off the returned paths must be exactly zero for this to hold
    Eigen::VectorXd z = Eigen::VectorXd::Zero(k.lower.rows());
    for (std::size_t r = 0; r < h.rows.size(); ++r) z(h.rows[r]) = h.values(static_cast<Eigen::Index>(r), c);
    const Eigen::VectorXd x = chol.backward(z);
    EXPECT_LT((x - X.col(c)).norm(), 1e-11 * X.col(c).norm());
    // and it solves K x = b (the factorization itself is right)
    const Eigen::VectorXd b = dense({loads[static_cast<std::size_t>(c)]}, k.lower.rows()).col(0);
    EXPECT_LT((k.full * x - b).norm(), 1e-9 * b.norm());
  }
}

TEST(FemHalfSolve, LoadsAddedInBatchesKeepOneGramMatrix) {
  const FreeStiffness k = sphere_stiffness();
  SparseCholesky chol;
  ASSERT_TRUE(chol.factorize(k.lower));
  const auto loads = random_loads(k.surface_dofs, 30, 3);
  HalfSolvedLoads store;
  store.reset(k.lower.rows());
  // three batches of 10 keys, width 1; later batches reach rows the first did not
  for (int batch = 0; batch < 3; ++batch) {
    std::vector<int> keys;
    std::vector<SparseCholesky::SparseRhs> rhs;
    for (int c = 10 * batch; c < 10 * batch + 10; ++c) {
      keys.push_back(100 + c);
      rhs.push_back(loads[static_cast<std::size_t>(c)]);
    }
    store.add(chol, keys, 1, rhs);
  }
  const Eigen::MatrixXd B = dense(loads, k.lower.rows());
  const Eigen::MatrixXd flexibility = B.transpose() * chol.solve(B);
  ASSERT_EQ(store.gram().rows(), 30);
  // columns are reordered within a batch (by first factor column): compare through column()
  Eigen::MatrixXd gram(30, 30);
  std::vector<char> used(30, 0);
  for (int i = 0; i < 30; ++i) {
    ASSERT_TRUE(store.contains(100 + i));
    const Eigen::Index ci = store.column(100 + i);
    ASSERT_GE(ci, 10 * (i / 10));  // within its batch's columns
    ASSERT_LT(ci, 10 * (i / 10) + 10);
    used[static_cast<std::size_t>(ci)] = 1;
    for (int j = 0; j < 30; ++j) gram(i, j) = store.gram()(ci, store.column(100 + j));
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), 30);
  EXPECT_LT((gram - flexibility).norm(), 1e-11 * flexibility.norm());
  EXPECT_LT((store.gram() - store.gram().transpose()).norm(), 1e-14 * flexibility.norm());
  EXPECT_FALSE(store.contains(99));
  // displacement under a combination of loads from different batches
  const std::vector<Eigen::Index> columns = {store.column(102), store.column(115), store.column(129)};
  const Eigen::Vector3d coefficients(0.5, -2.0, 1.25);
  const Eigen::VectorXd x = store.solve_combination(chol, columns, coefficients);
  const Eigen::VectorXd expected =
      chol.solve(Eigen::VectorXd(0.5 * B.col(2) - 2.0 * B.col(15) + 1.25 * B.col(29)));
  EXPECT_LT((x - expected).norm(), 1e-11 * expected.norm());
}

}  // namespace
}  // namespace softgrasp::fem
