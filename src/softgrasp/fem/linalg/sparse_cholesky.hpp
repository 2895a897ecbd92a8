#pragma once
// Private: the sparse symmetric positive definite factorization used by the FEM. CHOLMOD's
// supernodal LLᵀ when the build found it (SOFTGRASP_HAVE_CHOLMOD), else Eigen's SimplicialLDLT
// (about 15× slower, REFERENCES §4). CHOLMOD's supernodal module is GPL.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#if SOFTGRASP_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace softgrasp::fem::internal {

class SparseCholesky {
 public:
  // Factorizes the SPD matrix A (lower triangle used); false when it is not positive definite.
  // When A has the sparsity pattern of the last successful factorization (a Newton iteration on
  // the same contact set), the symbolic analysis (fill-reducing ordering, supernodes) is reused
  // and only the numeric factorization runs; the ordering depends on the pattern alone, so the
  // factor is the same as from a fresh analysis.
  bool factorize(const Eigen::SparseMatrix<double>& A) {
    if (!same_pattern(A)) {
      solver_ = std::make_unique<Solver>();
      solver_->analyzePattern(A);
      remember_pattern(A);
      inverse_permutation_.clear();
    }
    solver_->factorize(A);
    ok_ = solver_->info() == Eigen::Success;
    if (!ok_) outer_.clear();  // analyse afresh next time
    if (ok_ && inverse_permutation_.empty()) build_tree();
    return ok_;
  }
  bool ok() const { return ok_; }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const { return solver_->solve(B); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return solver_->solve(b); }

  /// A right-hand side with few non-zeros: (row, value) pairs, rows in [0, n).
  using SparseRhs = std::vector<std::pair<int, double>>;
  /// Half solves Y = W P B with W = L⁻¹ (LLᵀ) or D^{-1/2} L⁻¹ (LDLᵀ), so that
  /// bᵢᵀ A⁻¹ bⱼ = yᵢᵀ yⱼ: Gram products of forward half solves stand in for full solves
  /// (the flexibility of contact nodes, sparse_cholesky.cpp). Y is zero outside the rows reached
  /// from the non-zeros of B along the elimination tree; only the supernodes on those paths are
  /// visited. `rows` lists those rows (factor order, ascending), `values` Y there (#rows × #rhs).
  struct HalfSolve {
    std::vector<int> rows;
    Eigen::MatrixXd values;
  };
  /// Requires ok().
  HalfSolve forward(const std::vector<SparseRhs>& rhs) const;
  /// The other half: x = A⁻¹ b = Pᵀ Wᵀ z for z = W P b, given in factor order (length n).
  /// Requires ok().
  Eigen::VectorXd backward(const Eigen::VectorXd& z) const;
  /// The factor's supernode tree, for pruned Gram products of half solves (ok() required):
  /// supernode k holds the factor columns [supernode_start(k), supernode_start(k + 1)); a half
  /// solve from matrix row r is non-zero exactly on the supernodes from the one holding factor
  /// column factor_position(r) up to the root. Without CHOLMOD: one supernode.
  int factor_position(int row) const {
    return inverse_permutation_[static_cast<std::size_t>(row)];
  }
  int supernode_of_column(int column) const {
    return column_supernode_[static_cast<std::size_t>(column)];
  }
  int supernode_parent(int k) const { return supernode_parent_[static_cast<std::size_t>(k)]; }
  int supernode_start(int k) const { return supernode_start_[static_cast<std::size_t>(k)]; }
  int supernode_count() const { return static_cast<int>(supernode_start_.size()) - 1; }
  /// C += AᵀB (C a block of a column-major matrix), through the BLAS when the build has it.
  static void add_transposed_product(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                     const Eigen::Ref<const Eigen::MatrixXd>& B,
                                     Eigen::Ref<Eigen::MatrixXd> C);
  static const char* name() {
#if SOFTGRASP_HAVE_CHOLMOD
    return "CHOLMOD supernodal LLt";
#else
    return "Eigen SimplicialLDLT";
#endif
  }

 private:
#if SOFTGRASP_HAVE_CHOLMOD
  // Eigen's wrapper, with read access to CHOLMOD's supernodal factor for the half solves.
  class Solver : public Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
   public:
    const cholmod_factor* factor() const { return this->m_cholmodFactor; }
  };
#else
  using Solver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
#endif
  // Per factorization (after the analysis): the supernode of each factor column, each
  // supernode's parent in the elimination tree (−1 at a root) and the inverse permutation.
  void build_tree();
  std::vector<int> column_supernode_;
  std::vector<int> supernode_parent_;
  std::vector<int> supernode_start_;
  std::vector<int> inverse_permutation_;
  bool same_pattern(const Eigen::SparseMatrix<double>& A) const {
    if (!solver_ || outer_.empty() || !A.isCompressed() || A.rows() != rows_ ||
        A.cols() + 1 != static_cast<Eigen::Index>(outer_.size()) ||
        A.nonZeros() != static_cast<Eigen::Index>(inner_.size())) {
      return false;
    }
    return std::equal(outer_.begin(), outer_.end(), A.outerIndexPtr()) &&
           std::equal(inner_.begin(), inner_.end(), A.innerIndexPtr());
  }
  void remember_pattern(const Eigen::SparseMatrix<double>& A) {
    outer_.clear();
    inner_.clear();
    if (!A.isCompressed()) return;
    rows_ = A.rows();
    outer_.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.cols() + 1);
    inner_.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  }

  std::unique_ptr<Solver> solver_;
  bool ok_ = false;
  Eigen::Index rows_ = 0;
  std::vector<int> outer_;  // pattern of the analysed matrix (empty: none reusable)
  std::vector<int> inner_;
};

}  // namespace softgrasp::fem::internal
