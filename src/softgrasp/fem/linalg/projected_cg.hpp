#pragma once
// Private: the condensed contact system on an active set A solved by preconditioned conjugate
// gradients, each iteration one product with the flexibility G (one full solve with the
// stiffness factorization) instead of G_AA formed from half solves. Used by the plane solve
// (plane_contact.cpp) when A is too large for the dense route: forming G_AA costs
// (contact nodes)² rows of the factor, CG a few dozen solves.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace softgrasp::fem::internal {

/// The system on A (positions `set` among m candidates), for G symmetric positive definite:
///   force given:    G_AA x − δ 1 = −b_A,  1ᵀx = F   (x and δ unknown), or
///   approach given: G_AA x = δ 1 − b_A                (x unknown).
struct ProjectedCgProblem {
  std::vector<int> set;               ///< A: positions among the candidates, distinct
  Eigen::VectorXd b;                  ///< b over all candidates (the initial distances d, m)
  Eigen::VectorXd preconditioner;     ///< > 0 per candidate: ≈ 1/G_ii (N/m), Jacobi
  std::optional<double> force;        ///< F (N) when the force is given
  double approach = 0.0;              ///< δ (m) when `force` is unset
  /// Tolerances relative to the approach: stop when max_A |g_i| ≤ tolerance · max(|δ|, floor),
  /// g = b + Gx − δ, δ the current iterate's (not known before the solve when F is given).
  double tolerance = 0.0;
  /// Converged also when CG stops short of `tolerance` (the gaps stall: no new best for 8
  /// products; a breakdown; the budget) at or below stall_tolerance · max(|δ|, floor): the floor
  /// set by the products' round-off (≈ cond(K)·ε relative; 7e-9 δ at 4.4k nodes, 8e-8 δ at 59k
  /// measured).
  double stall_tolerance = 0.0;
  double floor = 0.0;                 ///< the smallest δ scale (m), for δ ≈ 0
  int max_products = 1000;            ///< products with G at most
  /// (A, p over A in A's order) ↦ G_{:,A} p over every candidate (length m).
  std::function<Eigen::VectorXd(const std::vector<int>&, const Eigen::VectorXd&)> product;
};

struct ProjectedCgResult {
  Eigen::VectorXd x;       ///< over A, in `set`'s order
  Eigen::VectorXd Gx;      ///< G_{:,A} x over every candidate (for the gaps off A)
  double delta = 0.0;      ///< δ: the given one, or the multiplier of 1ᵀx = F
  double gap_residual = 0.0;  ///< max_A |b_i + (Gx)_i − δ| (m)
  int products = 0;
  bool converged = false;
};

/// Conjugate gradients from x0 (over A; shifted onto 1ᵀx = F when the force is given) in the
/// subspace 1ᵀx = F: the residual is projected onto 1ᵀz = 0 in the preconditioner's metric, so
/// every iterate keeps the force, and δ is the preconditioner-weighted mean of b_A + (Gx)_A.
inline ProjectedCgResult projected_cg(const ProjectedCgProblem& pb, Eigen::VectorXd x0) {
  const auto na = static_cast<Eigen::Index>(pb.set.size());
  ProjectedCgResult out;
  auto on_set = [&](const Eigen::VectorXd& all) {
    Eigen::VectorXd v(na);
    for (Eigen::Index a = 0; a < na; ++a) v(a) = all(pb.set[static_cast<std::size_t>(a)]);
    return v;
  };
  const Eigen::VectorXd k = on_set(pb.preconditioner);
  const Eigen::VectorXd bA = on_set(pb.b);
  const double k_sum = k.sum();
  // z = M⁻¹r, projected onto 1ᵀz = 0 in the M-metric (M⁻¹ = diag k): z = k∘r − k (kᵀr)/Σk
  auto precondition = [&](const Eigen::VectorXd& r) {
    Eigen::VectorXd z = k.cwiseProduct(r);
    if (pb.force) z -= k * (z.sum() / k_sum);
    return z;
  };
  // δ and the gaps on A from r = −b_A − (Gx)_A (+ δ1 when δ is given)
  auto gaps = [&](const Eigen::VectorXd& r, double* delta) {
    if (pb.force) {
      *delta = -k.dot(r) / k_sum;  // minimises Σ k_i g_i²
      return Eigen::VectorXd(-r.array() - *delta);
    }
    *delta = pb.approach;
    return Eigen::VectorXd(-r);
  };
  if (pb.force) x0 += k * ((*pb.force - x0.sum()) / k_sum);
  out.x = std::move(x0);
  out.Gx = pb.product(pb.set, out.x);
  ++out.products;
  Eigen::VectorXd r = -bA - on_set(out.Gx);
  if (!pb.force) r.array() += pb.approach;
  Eigen::VectorXd z = precondition(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  // the products carry the factorization's round-off (≈ cond(K)·ε, not the same in every
  // solve), so the gaps stall at a floor (7e-9 δ at 4.4k nodes, 8e-8 δ at 59k) after which CG
  // drifts: keep the best iterate and stop once it has not improved for kPatience products
  constexpr int kPatience = 8;
  ProjectedCgResult best;
  int since_best = 0;
  auto scale = [&](double delta) { return std::max(std::abs(delta), pb.floor); };
  for (;;) {
    out.gap_residual = gaps(r, &out.delta).cwiseAbs().maxCoeff();
    if (best.products == 0 || out.gap_residual < best.gap_residual) {
      best = out;
      since_best = 0;
    } else {
      ++since_best;
    }
    if (out.gap_residual <= pb.tolerance * scale(out.delta)) break;
    if (since_best >= kPatience || out.products >= pb.max_products || !(rz > 0.0)) break;
    const Eigen::VectorXd Gp = pb.product(pb.set, p);
    ++out.products;
    const Eigen::VectorXd q = on_set(Gp);
    const double pq = p.dot(q);
    if (!(pq > 0.0)) break;  // G not positive definite on A (round-off at convergence)
    const double alpha = rz / pq;
    out.x += alpha * p;
    out.Gx += alpha * Gp;
    r -= alpha * q;
    z = precondition(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  best.products = out.products;
  best.converged =
      best.gap_residual <= std::max(pb.tolerance, pb.stall_tolerance) * scale(best.delta);
  return best;
}

}  // namespace softgrasp::fem::internal
