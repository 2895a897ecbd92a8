#pragma once
// The common unit of the FEM benchmarks: one sparse Cholesky factorization + one solve of the
// free-DoF stiffness K_ff (K without the fixed DoFs), with the factorization the solvers use
// (src/softgrasp/fem/linalg/sparse_cholesky.hpp), in seconds (the least of 3 runs): wall time, and the process CPU time in
// `cpu_seconds` when given (steadier than wall time on a loaded machine; equal to the work when
// CHOLMOD/OpenBLAS run one thread: OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>
#include <vector>

#include <Eigen/SparseCore>

#include "softgrasp/fem/linalg/sparse_cholesky.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

// Process CPU time (s), all threads.
inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Per global DoF of the mesh: its index among the free DoFs (nodes not fixed), or −1; the count
// of free DoFs in *count.
inline std::vector<int> free_dof_index(const TetMesh& mesh, int* count) {
  std::vector<int> index(static_cast<std::size_t>(3 * mesh.num_nodes()), -1);
  int n = 0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    if (mesh.is_fixed(static_cast<int>(i))) continue;
    for (int c = 0; c < 3; ++c) index[static_cast<std::size_t>(3 * i + c)] = n++;
  }
  *count = n;
  return index;
}

// K's entries between free DoFs, renumbered by `index` (free_dof_index), appended to *entries.
inline void append_free_entries(const Eigen::SparseMatrix<double>& K,
                                const std::vector<int>& index,
                                std::vector<Eigen::Triplet<double>>* entries) {
  for (int col = 0; col < K.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int r = index[static_cast<std::size_t>(it.row())];
      const int c = index[static_cast<std::size_t>(it.col())];
      if (r >= 0 && c >= 0) entries->emplace_back(r, c, it.value());
    }
  }
}

inline double factorization_reference_seconds(const TetMesh& mesh,
                                              const Eigen::SparseMatrix<double>& K,
                                              double* cpu_seconds = nullptr) {
  int n = 0;
  const std::vector<int> index = free_dof_index(mesh, &n);
  std::vector<Eigen::Triplet<double>> entries;
  append_free_entries(K, index, &entries);
  Eigen::SparseMatrix<double> Kff(n, n);
  Kff.setFromTriplets(entries.begin(), entries.end());
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
  // the least of 3 runs (each a fresh analysis + factorization + solve): a single run of the
  // small references (10–100 ms) varies 2–3× on the loaded 2-core machine
  double best = std::numeric_limits<double>::infinity();
  double best_cpu = std::numeric_limits<double>::infinity();
  for (int run = 0; run < 3; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_seconds();
    internal::SparseCholesky chol;
    chol.factorize(Kff);
    const Eigen::VectorXd x = chol.solve(b);
    benchmark::DoNotOptimize(x.data());
    best_cpu = std::min(best_cpu, process_cpu_seconds() - c0);
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  if (cpu_seconds != nullptr) *cpu_seconds = best_cpu;
  return best;
}

}  // namespace softgrasp::fem
