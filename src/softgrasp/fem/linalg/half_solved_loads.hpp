#pragma once
// Private: contact-node flexibility from half solves (issue 3 item 9). The condensed contact
// solves need b_iᵀ K⁻¹ b_j for the loads b of a few hundred contact nodes, and the displacement
// of every candidate node under a combination of them. With K = Pᵀ L Lᵀ P both come from the
// forward half solves y_j = L⁻¹ P b_j (sparse_cholesky.hpp): the first is the Gram matrix
// y_iᵀ y_j, the second one backward half solve of Σ c_j y_j — no full solve per contact node.

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "softgrasp/fem/linalg/sparse_cholesky.hpp"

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
    // keys in the order of their first factor column: the factor is postordered, so the loads
    // under one supernode's subtree — those whose half solves reach it — become a contiguous
    // range of columns (the Gram products below work on those ranges)
    const auto nkeys = keys.size();
    const auto w = static_cast<std::size_t>(width);
    std::vector<std::pair<int, std::size_t>> leaf(nkeys);
    for (std::size_t c = 0; c < nkeys; ++c) {
      int first = std::numeric_limits<int>::max();
      for (std::size_t l = 0; l < w; ++l) {
        for (const auto& entry : rhs[w * c + l]) {
          first = std::min(first, cholesky.factor_position(entry.first));
        }
      }
      leaf[c] = {first, c};
    }
    std::sort(leaf.begin(), leaf.end());
    std::vector<int> sorted_keys(nkeys);
    std::vector<SparseCholesky::SparseRhs> sorted_rhs(rhs.size());
    for (std::size_t c = 0; c < nkeys; ++c) {
      sorted_keys[c] = keys[leaf[c].second];
      for (std::size_t l = 0; l < w; ++l) sorted_rhs[w * c + l] = rhs[w * leaf[c].second + l];
    }
    const SparseCholesky::HalfSolve h = cholesky.forward(sorted_rhs);
    for (int row : h.rows) {
      int& slot = slot_[static_cast<std::size_t>(row)];
      if (slot < 0) {
        slot = static_cast<int>(rows_.size());
        rows_.push_back(row);
      }
    }
    // Rows get slots in the order they are first reached (a supernode's rows all at once, in one
    // run), so a batch's columns vanish on every slot given after it: each batch is stored on the
    // slots that existed when it was added, with no zero padding and no copy when later ones grow.
    const auto added = static_cast<Eigen::Index>(sorted_rhs.size());
    Batch batch;
    batch.values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows_.size()), added);
    for (std::size_t r = 0; r < h.rows.size(); ++r) {
      batch.values.row(slot_[static_cast<std::size_t>(h.rows[r])]) =
          h.values.row(static_cast<Eigen::Index>(r));
    }
    batch.first_column = gram_.cols();
    batch.reach = reach_ranges(cholesky, sorted_rhs);
    // G over the new columns: y_iᵀ y_j only gathers the supernodes both paths share
    const Eigen::Index old_cols = gram_.cols();
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(old_cols + added, old_cols + added);
    g.topLeftCorner(old_cols, old_cols) = gram_;
    for (const Batch& earlier : batches_) add_gram(cholesky, earlier, batch, &g);
    add_gram(cholesky, batch, batch, &g);
    g.bottomLeftCorner(added, old_cols) = g.topRightCorner(old_cols, added).transpose();
    gram_.swap(g);
    for (Eigen::Index c = 0; c < added; ++c) {
      batch_of_column_.push_back(static_cast<int>(batches_.size()));
    }
    batches_.push_back(std::move(batch));
    for (std::size_t c = 0; c < nkeys; ++c) {
      first_column_.emplace(sorted_keys[c], old_cols + width * static_cast<Eigen::Index>(c));
    }
  }

  /// x = K⁻¹ Σ_c coefficients_c b_{columns_c}: one backward half solve.
  Eigen::VectorXd solve_combination(const SparseCholesky& cholesky,
                                    const std::vector<Eigen::Index>& columns,
                                    const Eigen::VectorXd& coefficients) const {
    Eigen::VectorXd combined = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rows_.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const Batch& batch =
          batches_[static_cast<std::size_t>(batch_of_column_[static_cast<std::size_t>(columns[c])])];
      combined.head(batch.values.rows()) += coefficients(static_cast<Eigen::Index>(c)) *
                                            batch.values.col(columns[c] - batch.first_column);
    }
    Eigen::VectorXd z = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(slot_.size()));
    for (std::size_t r = 0; r < rows_.size(); ++r) z(rows_[r]) = combined(static_cast<Eigen::Index>(r));
    return cholesky.backward(z);
  }

 private:
  // A supernode reached by a batch and the range [first, last] of its columns that reach it.
  struct Reach {
    int supernode;
    Eigen::Index first, last;
  };
  struct Batch {
    Eigen::MatrixXd values;      // the half solves, on the slots given up to this batch
    Eigen::Index first_column;   // of the Gram matrix
    std::vector<Reach> reach;    // ascending supernodes
  };

  // For every supernode on the paths of the loads: the first and last column reaching it.
  static std::vector<Reach> reach_ranges(const SparseCholesky& cholesky,
                                         const std::vector<SparseCholesky::SparseRhs>& rhs) {
    std::vector<Eigen::Index> first(static_cast<std::size_t>(cholesky.supernode_count()), -1);
    std::vector<Eigen::Index> last(first.size(), -1);
    for (std::size_t c = 0; c < rhs.size(); ++c) {
      const auto col = static_cast<Eigen::Index>(c);
      for (const auto& entry : rhs[c]) {
        int k = cholesky.supernode_of_column(cholesky.factor_position(entry.first));
        while (k >= 0 && last[static_cast<std::size_t>(k)] != col) {
          if (first[static_cast<std::size_t>(k)] < 0) first[static_cast<std::size_t>(k)] = col;
          last[static_cast<std::size_t>(k)] = col;
          k = cholesky.supernode_parent(k);
        }
      }
    }
    std::vector<Reach> out;
    for (std::size_t k = 0; k < first.size(); ++k) {
      if (first[k] >= 0) out.push_back({static_cast<int>(k), first[k], last[k]});
    }
    return out;
  }

  // G(a's columns, b's columns) += Σ over the supernodes both reach of their rows' products.
  void add_gram(const SparseCholesky& cholesky, const Batch& a, const Batch& b,
                Eigen::MatrixXd* g) const {
    std::size_t i = 0, j = 0;
    while (i < a.reach.size() && j < b.reach.size()) {
      const Reach& ra = a.reach[i];
      const Reach& rb = b.reach[j];
      if (ra.supernode < rb.supernode) {
        ++i;
      } else if (rb.supernode < ra.supernode) {
        ++j;
      } else {
        const int start = cholesky.supernode_start(ra.supernode);
        const Eigen::Index r0 = slot_[static_cast<std::size_t>(start)];
        const Eigen::Index nr = cholesky.supernode_start(ra.supernode + 1) - start;
        const Eigen::Index na = ra.last - ra.first + 1, nb = rb.last - rb.first + 1;
        SparseCholesky::add_transposed_product(
            a.values.block(r0, ra.first, nr, na), b.values.block(r0, rb.first, nr, nb),
            g->block(a.first_column + ra.first, b.first_column + rb.first, na, nb));
        ++i;
        ++j;
      }
    }
  }

  std::unordered_map<int, Eigen::Index> first_column_;
  std::vector<int> rows_;  // factor row of each slot
  std::vector<int> slot_;  // per factor row: its slot, or −1
  std::vector<Batch> batches_;
  std::vector<int> batch_of_column_;
  Eigen::MatrixXd gram_;
};

}  // namespace softgrasp::fem::internal
