// Half solves with the sparse Cholesky factor (sparse_cholesky.hpp). The contact solves need
// the flexibility G_ij = b_iᵀ K⁻¹ b_j of a few hundred surface nodes; with K = Pᵀ L Lᵀ P that is
// y_iᵀ y_j for y = L⁻¹ P b, and a forward solve from a right-hand side with a handful of
// non-zeros only reaches the supernodes on their elimination-tree paths (about a third of the
// factor for a surface node of a 9k-node hemisphere), where a full solve visits the whole factor
// twice (docs/performance.md).

#include "softgrasp/fem/linalg/sparse_cholesky.hpp"

#include <cmath>

#if SOFTGRASP_HAVE_BLAS
extern "C" {
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b,
            const int* ldb);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc);
void dgemv_(const char* trans, const int* m, const int* n, const double* alpha, const double* a,
            const int* lda, const double* x, const int* incx, const double* beta, double* y,
            const int* incy);
void dtrsv_(const char* uplo, const char* trans, const char* diag, const int* n, const double* a,
            const int* lda, double* x, const int* incx);
}
#endif

namespace softgrasp::fem::internal {

void SparseCholesky::add_transposed_product(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                            const Eigen::Ref<const Eigen::MatrixXd>& B,
                                            Eigen::Ref<Eigen::MatrixXd> C) {
#if SOFTGRASP_HAVE_BLAS
  const auto m = static_cast<int>(A.cols()), n = static_cast<int>(B.cols());
  const auto k = static_cast<int>(A.rows());
  if (m == 0 || n == 0 || k == 0) return;
  const auto lda = static_cast<int>(A.outerStride()), ldb = static_cast<int>(B.outerStride());
  const auto ldc = static_cast<int>(C.outerStride());
  const double one = 1.0;
  dgemm_("T", "N", &m, &n, &k, &one, A.data(), &lda, B.data(), &ldb, &one, C.data(), &ldc);
#else
  C.noalias() += A.transpose() * B;
#endif
}


#if SOFTGRASP_HAVE_CHOLMOD
namespace {

using ConstBlock = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
using Block = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

// B ← L⁻¹ B, L the n×n lower triangle of `l` (leading dimension ldl), B n × nrhs (ldb).
void lower_solve(int n, int nrhs, const double* l, int ldl, double* b, int ldb) {
#if SOFTGRASP_HAVE_BLAS
  const double one = 1.0;
  dtrsm_("L", "L", "N", "N", &n, &nrhs, &one, l, &ldl, b, &ldb);
#else
  Block B(b, n, nrhs, Eigen::OuterStride<>(ldb));
  ConstBlock(l, n, n, Eigen::OuterStride<>(ldl)).triangularView<Eigen::Lower>().solveInPlace(B);
#endif
}

// C = A B, A m×k (lda), B k×n (ldb), C m×n (ldc = m).
void multiply(int m, int n, int k, const double* a, int lda, const double* b, int ldb, double* c) {
#if SOFTGRASP_HAVE_BLAS
  const double one = 1.0, zero = 0.0;
  dgemm_("N", "N", &m, &n, &k, &one, a, &lda, b, &ldb, &zero, c, &m);
#else
  Block(c, m, n, Eigen::OuterStride<>(m)).noalias() =
      ConstBlock(a, m, k, Eigen::OuterStride<>(lda)) * ConstBlock(b, k, n, Eigen::OuterStride<>(ldb));
#endif
}

// y ← y − Aᵀ x, A m×n (lda).
void subtract_transposed(int m, int n, const double* a, int lda, const double* x, double* y) {
#if SOFTGRASP_HAVE_BLAS
  const double minus_one = -1.0, one = 1.0;
  const int inc = 1;
  dgemv_("T", &m, &n, &minus_one, a, &lda, x, &inc, &one, y, &inc);
#else
  Eigen::Map<Eigen::VectorXd>(y, n).noalias() -=
      ConstBlock(a, m, n, Eigen::OuterStride<>(lda)).transpose() *
      Eigen::Map<const Eigen::VectorXd>(x, m);
#endif
}

// x ← L⁻ᵀ x, L the n×n lower triangle of `l` (ldl).
void lower_transposed_solve(int n, const double* l, int ldl, double* x) {
#if SOFTGRASP_HAVE_BLAS
  const int inc = 1;
  dtrsv_("L", "T", "N", &n, l, &ldl, x, &inc);
#else
  Eigen::Map<Eigen::VectorXd> v(x, n);
  ConstBlock(l, n, n, Eigen::OuterStride<>(ldl))
      .triangularView<Eigen::Lower>()
      .transpose()
      .solveInPlace(v);
#endif
}

// The arrays of a supernodal factor: supernode k holds columns super[k] … super[k+1]−1, its
// row indices s[pi[k] …], the first ones its own columns, and a column-major block of values
// at x + px[k] (leading dimension = its number of rows).
struct SupernodalFactor {
  explicit SupernodalFactor(const cholmod_factor* L)
      : nsuper(static_cast<int>(L->nsuper)),
        super(static_cast<const int*>(L->super)),
        pi(static_cast<const int*>(L->pi)),
        px(static_cast<const int*>(L->px)),
        s(static_cast<const int*>(L->s)),
        x(static_cast<const double*>(L->x)) {}
  int columns(int k) const { return super[k + 1] - super[k]; }
  int rows(int k) const { return pi[k + 1] - pi[k]; }
  int nsuper;
  const int* super;
  const int* pi;
  const int* px;
  const int* s;
  const double* x;
};

}  // namespace

// CholmodSupernodalLLT always leaves a supernodal LLᵀ factor with int indices (pi, px, s).
void SparseCholesky::build_tree() {
  const cholmod_factor* L = solver_->factor();
  const auto n = static_cast<int>(L->n);
  const auto* perm = static_cast<const int*>(L->Perm);
  inverse_permutation_.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) inverse_permutation_[static_cast<std::size_t>(perm[k])] = k;
  const SupernodalFactor f(L);
  column_supernode_.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < f.nsuper; ++k) {
    for (int j = f.super[k]; j < f.super[k + 1]; ++j) {
      column_supernode_[static_cast<std::size_t>(j)] = k;
    }
  }
  supernode_start_.assign(f.super, f.super + f.nsuper + 1);
  // the parent holds the first row below the supernode's diagonal block
  supernode_parent_.assign(static_cast<std::size_t>(f.nsuper), -1);
  for (int k = 0; k < f.nsuper; ++k) {
    if (f.rows(k) > f.columns(k)) {
      supernode_parent_[static_cast<std::size_t>(k)] =
          column_supernode_[static_cast<std::size_t>(f.s[f.pi[k] + f.columns(k)])];
    }
  }
}

SparseCholesky::HalfSolve SparseCholesky::forward(const std::vector<SparseRhs>& rhs) const {
  const cholmod_factor* L = solver_->factor();
  const SupernodalFactor f(L);
  // the supernodes on the paths from the non-zeros to their roots, ascending (children first)
  std::vector<char> reached(static_cast<std::size_t>(f.nsuper), 0);
  for (const SparseRhs& b : rhs) {
    for (const auto& [row, value] : b) {
      int k = column_supernode_[static_cast<std::size_t>(
          inverse_permutation_[static_cast<std::size_t>(row)])];
      while (k >= 0 && !reached[static_cast<std::size_t>(k)]) {
        reached[static_cast<std::size_t>(k)] = 1;
        k = supernode_parent_[static_cast<std::size_t>(k)];
      }
    }
  }
  HalfSolve out;
  std::vector<int> slot(L->n, -1);  // factor row → row of `values`
  std::vector<int> path;
  for (int k = 0; k < f.nsuper; ++k) {
    if (!reached[static_cast<std::size_t>(k)]) continue;
    path.push_back(k);
    for (int j = f.super[k]; j < f.super[k + 1]; ++j) {
      slot[static_cast<std::size_t>(j)] = static_cast<int>(out.rows.size());
      out.rows.push_back(j);
    }
  }
  const auto nrows = static_cast<int>(out.rows.size());
  const auto nrhs = static_cast<int>(rhs.size());
  out.values = Eigen::MatrixXd::Zero(nrows, nrhs);
  for (int c = 0; c < nrhs; ++c) {
    for (const auto& [row, value] : rhs[static_cast<std::size_t>(c)]) {
      out.values(slot[static_cast<std::size_t>(inverse_permutation_[static_cast<std::size_t>(row)])],
                 c) += value;
    }
  }
  Eigen::MatrixXd update;
  double* y = out.values.data();
  for (int k : path) {
    const int ncol = f.columns(k);
    const int nrow = f.rows(k);
    const double* lk = f.x + f.px[k];
    double* top = y + slot[static_cast<std::size_t>(f.super[k])];
    lower_solve(ncol, nrhs, lk, nrow, top, nrows);
    const int below = nrow - ncol;
    if (below == 0) continue;
    update.resize(below, nrhs);
    multiply(below, nrhs, ncol, lk + ncol, nrow, top, nrows, update.data());
    const int* rows_below = f.s + f.pi[k] + ncol;
    for (int c = 0; c < nrhs; ++c) {
      double* yc = y + static_cast<std::ptrdiff_t>(c) * nrows;
      const double* uc = update.data() + static_cast<std::ptrdiff_t>(c) * below;
      for (int q = 0; q < below; ++q) yc[slot[static_cast<std::size_t>(rows_below[q])]] -= uc[q];
    }
  }
  return out;
}

Eigen::VectorXd SparseCholesky::backward(const Eigen::VectorXd& z) const {
  const cholmod_factor* L = solver_->factor();
  const SupernodalFactor f(L);
  Eigen::VectorXd w = z;
  Eigen::VectorXd gathered;
  for (int k = f.nsuper - 1; k >= 0; --k) {
    const int first = f.super[k];
    const int ncol = f.columns(k);
    const int nrow = f.rows(k);
    const double* lk = f.x + f.px[k];
    const int below = nrow - ncol;
    if (below > 0) {
      gathered.resize(below);
      const int* rows_below = f.s + f.pi[k] + ncol;
      for (int q = 0; q < below; ++q) gathered(q) = w(rows_below[q]);
      subtract_transposed(below, ncol, lk + ncol, nrow, gathered.data(), w.data() + first);
    }
    lower_transposed_solve(ncol, lk, nrow, w.data() + first);
  }
  const auto* perm = static_cast<const int*>(L->Perm);
  Eigen::VectorXd out(w.size());
  for (Eigen::Index k = 0; k < w.size(); ++k) out(perm[k]) = w(k);
  return out;
}

#else  // Eigen's SimplicialLDLT: P A Pᵀ = L D Lᵀ, W = D^{-1/2} L⁻¹ (dense half solves)

void SparseCholesky::build_tree() {
  const auto n = static_cast<int>(solver_->rows());
  inverse_permutation_.assign(static_cast<std::size_t>(n), 0);
  column_supernode_.assign(static_cast<std::size_t>(n), 0);
  supernode_parent_.assign(1, -1);
  supernode_start_ = {0, n};
}

SparseCholesky::HalfSolve SparseCholesky::forward(const std::vector<SparseRhs>& rhs) const {
  const Eigen::Index n = solver_->rows();
  HalfSolve out;
  out.rows.resize(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) out.rows[static_cast<std::size_t>(k)] = static_cast<int>(k);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(rhs.size()));
  for (std::size_t c = 0; c < rhs.size(); ++c) {
    for (const auto& [row, value] : rhs[c]) B(row, static_cast<Eigen::Index>(c)) += value;
  }
  out.values = solver_->permutationP() * B;
  solver_->matrixL().solveInPlace(out.values);
  out.values = solver_->vectorD().cwiseSqrt().cwiseInverse().asDiagonal() * out.values;
  return out;
}

Eigen::VectorXd SparseCholesky::backward(const Eigen::VectorXd& z) const {
  Eigen::VectorXd w = solver_->vectorD().cwiseSqrt().cwiseInverse().asDiagonal() * z;
  solver_->matrixU().solveInPlace(w);
  return solver_->permutationPinv() * w;
}

#endif

}  // namespace softgrasp::fem::internal
