#pragma once
// Private: contact-node flexibility from half solves (issue 3 item 9). The condensed contact
// solves need b_iᵀ K⁻¹ b_j for the loads b of a few hundred contact nodes, and the displacement
// of every candidate node under a combination of them. With K = Pᵀ L Lᵀ P both come from the
// forward half solves y_j = L⁻¹ P b_j (sparse_cholesky.hpp): the first is the Gram matrix
// y_iᵀ y_j, the second one backward half solve of Σ c_j y_j — no full solve per contact node.

#include <Eigen/Core>
#include <algorithm>
#include <unordered_map>
#include <utility>
#include <vector>

#include "sparse_cholesky.hpp"

namespace softgrasp::fem::internal {

class HalfSolvedLoads {
 public:
  /// Forgets every load; `rows` is the size of the factorized matrix.
  void reset(Eigen::Index rows) {
    first_column_.clear();
    rows_.clear();
    slot_.assign(static_cast<std::size_t>(rows), -1);
    batches_.clear();
    batch_of_column_.clear();
    gram_.resize(0, 0);
  }
  bool contains(int key) const { return first_column_.count(key) > 0; }
  /// The first of the columns of `key` (its loads are consecutive columns).
  Eigen::Index column(int key) const { return first_column_.at(key); }
  /// G_ij = b_iᵀ K⁻¹ b_j over all loads added so far (symmetric).
  const Eigen::MatrixXd& gram() const { return gram_; }

  /// Adds `width` loads per key (rhs[width·c + l] is load l of keys[c]; keys not present yet)
  /// with one batched forward half solve, and extends the Gram matrix.
  void add(const SparseCholesky& cholesky, const std::vector<int>& keys, int width,
           const std::vector<SparseCholesky::SparseRhs>& rhs) {
    const SparseCholesky::HalfSolve h = cholesky.forward(rhs);
    for (int row : h.rows) {
      int& slot = slot_[static_cast<std::size_t>(row)];
      if (slot < 0) {
        slot = static_cast<int>(rows_.size());
        rows_.push_back(row);
      }
    }
    // Rows get slots in the order they are first reached, so a batch's columns vanish on every
    // slot given after it (off their elimination-tree paths): each batch is stored on the slots
    // that existed when it was added, with no zero padding and no copy when later ones grow.
    const auto added = static_cast<Eigen::Index>(rhs.size());
    Eigen::MatrixXd values =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows_.size()), added);
    for (std::size_t r = 0; r < h.rows.size(); ++r) {
      values.row(slot_[static_cast<std::size_t>(h.rows[r])]) =
          h.values.row(static_cast<Eigen::Index>(r));
    }
    const Eigen::Index old_cols = gram_.cols();
    Eigen::MatrixXd g(old_cols + added, old_cols + added);
    g.topLeftCorner(old_cols, old_cols) = gram_;
    for (std::size_t p = 0; p < batches_.size(); ++p) {
      const Eigen::MatrixXd& earlier = batches_[p];
      g.block(batch_first_[p], old_cols, earlier.cols(), added) =
          SparseCholesky::transposed_product(earlier, values.topRows(earlier.rows()));
    }
    g.bottomLeftCorner(added, old_cols) = g.topRightCorner(old_cols, added).transpose();
    g.bottomRightCorner(added, added) = SparseCholesky::transposed_product(values, values);
    gram_.swap(g);
    batch_first_.push_back(old_cols);
    for (Eigen::Index c = 0; c < added; ++c) {
      batch_of_column_.push_back(static_cast<int>(batches_.size()));
    }
    batches_.push_back(std::move(values));
    for (std::size_t c = 0; c < keys.size(); ++c) {
      first_column_.emplace(keys[c], old_cols + width * static_cast<Eigen::Index>(c));
    }
  }

  /// x = K⁻¹ Σ_c coefficients_c b_{columns_c}: one backward half solve.
  Eigen::VectorXd solve_combination(const SparseCholesky& cholesky,
                                    const std::vector<Eigen::Index>& columns,
                                    const Eigen::VectorXd& coefficients) const {
    Eigen::VectorXd combined = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rows_.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const auto p = static_cast<std::size_t>(batch_of_column_[static_cast<std::size_t>(columns[c])]);
      const Eigen::MatrixXd& batch = batches_[p];
      combined.head(batch.rows()) +=
          coefficients(static_cast<Eigen::Index>(c)) * batch.col(columns[c] - batch_first_[p]);
    }
    Eigen::VectorXd z = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(slot_.size()));
    for (std::size_t r = 0; r < rows_.size(); ++r) z(rows_[r]) = combined(static_cast<Eigen::Index>(r));
    return cholesky.backward(z);
  }

 private:
  std::unordered_map<int, Eigen::Index> first_column_;
  std::vector<int> rows_;  // factor row of each slot
  std::vector<int> slot_;  // per factor row: its slot, or −1
  std::vector<Eigen::MatrixXd> batches_;  // half solves of each batch, on the slots then given
  std::vector<Eigen::Index> batch_first_;  // first column of each batch
  std::vector<int> batch_of_column_;
  Eigen::MatrixXd gram_;
};

}  // namespace softgrasp::fem::internal
