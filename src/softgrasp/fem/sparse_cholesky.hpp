#pragma once
// Private: the sparse symmetric positive definite factorization used by the FEM. CHOLMOD's
// supernodal LLᵀ when the build found it (SOFTGRASP_HAVE_CHOLMOD), else Eigen's SimplicialLDLT
// (about 15× slower, REFERENCES §4). CHOLMOD's supernodal module is GPL.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

#if SOFTGRASP_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace softgrasp::fem::internal {

class SparseCholesky {
 public:
  // Factorizes the SPD matrix A (lower triangle used); false when it is not positive definite.
  bool factorize(const Eigen::SparseMatrix<double>& A) {
    solver_ = std::make_unique<Solver>();
    solver_->compute(A);
    ok_ = solver_->info() == Eigen::Success;
    return ok_;
  }
  bool ok() const { return ok_; }
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const { return solver_->solve(B); }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return solver_->solve(b); }
  static const char* name() {
#if SOFTGRASP_HAVE_CHOLMOD
    return "CHOLMOD supernodal LLt";
#else
    return "Eigen SimplicialLDLT";
#endif
  }

 private:
#if SOFTGRASP_HAVE_CHOLMOD
  using Solver = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
#else
  using Solver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>;
#endif
  std::unique_ptr<Solver> solver_;
  bool ok_ = false;
};

}  // namespace softgrasp::fem::internal
