#pragma once
// Private: the state NewtonContactSolver shares between its plane solve (newton_contact.cpp) and
// its curved-surface solve (newton_surface_contact.cpp), and the smoothed eq. (7) Newton load
// step both run.

#include <fmt/format.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"
#include "softgrasp/fem/linalg/sparse_cholesky.hpp"

namespace softgrasp::fem {

struct NewtonContactSolver::Impl {
  TetMesh mesh;
  MaterialField field;
  ElasticMaterial material;       // field.materials[0], for material()
  double max_nu = 0.0;            // the field's largest ν (element choice, locking warning)
  double max_mu = 0.0;            // the field's largest μ (Pa; the energy's round-off scale)
  Eigen::SparseMatrix<double> K;  // linear stiffness: nodal normal stiffness k_i, area measure
  std::vector<int> candidates;    // non-fixed boundary nodes
  double length_scale = 0.0;
  std::unique_ptr<LinearContactSolver> linear;  // initial guesses (built on first use)
  // the ANP solves (built on first use): the element's K, the guess solver and the K of the
  // patch indicator (linear tets of the same E* at a capped ν, see anp_equivalent)
  Eigen::SparseMatrix<double> K_anp;
  std::unique_ptr<LinearContactSolver> anp_guess;
  Eigen::SparseMatrix<double> K_anp_indicator;
  // the field is validated by the caller
  Impl(TetMesh m, MaterialField f)
      : mesh(std::move(m)),
        field(std::move(f)),
        material(field.materials.front()),
        max_nu(max_poissons_ratio(field)),
        max_mu(max_shear_modulus(field)) {
    if (mesh.fixed_nodes().empty()) {
      throw InvalidInput(fmt::format(
          "NewtonContactSolver: the mesh has no fixed nodes ({} nodes); the body would be free to "
          "move rigidly, fix its core",
          mesh.num_nodes()));
    }
    K = assemble_stiffness(mesh, field);
    for (int i : mesh.boundary_nodes()) {
      if (!mesh.is_fixed(i)) candidates.push_back(i);
    }
    if (candidates.empty()) {
      throw InvalidInput(fmt::format(
          "NewtonContactSolver: every boundary node of the mesh is fixed ({} nodes); nothing can "
          "touch the rigid body, free the contact surface",
          mesh.num_nodes()));
    }
    const Vec3 lo = mesh.nodes().colwise().minCoeff().transpose();
    const Vec3 hi = mesh.nodes().colwise().maxCoeff().transpose();
    length_scale = (hi - lo).norm();
  }
  // the linear stiffness of a resolved element
  const Eigen::SparseMatrix<double>& stiffness(ElementKind element) {
    if (element != ElementKind::kAveragedNodalPressure) return K;
    if (K_anp.size() == 0) K_anp = assemble_stiffness(mesh, field, element);
    return K_anp;
  }
  // The K of the patch indicator φ = k g − λ (below, after anp_equivalent).
  const Eigen::SparseMatrix<double>& patch_stiffness(bool anp);
};

namespace internal {

// Linear tets of the same plane-strain modulus E* = E/(1 − ν²) as `m` (the modulus of Hertz
// contact) at ν' = min(ν, nu_cap): they do not lock at ν' ≤ 0.45, so their contact patch is close
// to the locking-free one.
inline ElasticMaterial anp_equivalent(const ElasticMaterial& m, double nu_cap) {
  if (m.poissons_ratio <= nu_cap) return m;
  return {m.plane_strain_modulus() * (1.0 - nu_cap * nu_cap), nu_cap};
}

// anp_equivalent applied to every material of the field
inline MaterialField anp_equivalent(MaterialField field, double nu_cap) {
  for (ElasticMaterial& m : field.materials) m = anp_equivalent(m, nu_cap);
  return field;
}

// Traction and "in contact" of every candidate from a converged or final iterate: smoothed,
// λ̃_i = λ_i/k_i > g_i (the indicator of eq. 7); active set, tied with λ_i > 0.
inline void set_contact_flags(const std::vector<int>& candidates, const Eigen::VectorXd& lambda,
                              const Eigen::VectorXd& k_node, const std::vector<char>& tied,
                              bool smooth, PlaneContactResult* result) {
  for (int c : candidates) {
    const auto uc = static_cast<std::size_t>(c);
    result->traction(c) = lambda(c);
    const bool contact =
        smooth ? lambda(c) / k_node(c) > result->gap(c) : tied[uc] && lambda(c) > 0.0;
    result->in_contact[uc] = contact ? 1 : 0;
  }
}

}  // namespace internal

// The patch indicator needs k of the contact's scale: an ANP K_ii grows with λ (∝ 1/(1 − 2ν)),
// which Hertz contact does not feel (it depends on E* only), and would pin the interpolated edge
// to the last contact node (−6 % on a at ν = 0.499); the ANP solves use linear tets of the same
// E* at min(ν, 0.3) instead (at ν ≤ 0.3: the linear-tet solves' own indicator), built once.
inline const Eigen::SparseMatrix<double>& NewtonContactSolver::Impl::patch_stiffness(bool anp) {
  if (!anp) return K;
  if (K_anp_indicator.size() == 0) {
    K_anp_indicator = assemble_stiffness(mesh, internal::anp_equivalent(field, 0.3));
  }
  return K_anp_indicator;
}

namespace internal {

// The checks of NewtonContactOptions shared by both solves (one-line InvalidInput naming the
// field and value); num_nodes sizes external_load and warm_start.
void check_newton_options(const NewtonContactOptions& o, Eigen::Index num_nodes);
// The approach of load step `step` of `steps` with a prescribed approach: equal increments from
// `start` (the first touch, or a warm start's δ) to `target`; the last step is exactly `target`.
inline double stepped_approach(double start, double target, int step, int steps) {
  return step == steps ? target : start + (target - start) * step / steps;
}

// Removes unknown D from a symmetric Newton system (a prescribed approach fixes δ): its row and
// column of H become the identity's and rhs(D) = 0, so the step leaves D unchanged.
inline void pin_unknown(Eigen::Index D, Eigen::SparseMatrix<double>* H, Eigen::VectorXd* rhs) {
  H->prune([D](Eigen::Index row, Eigen::Index col, double) { return row != D && col != D; });
  H->coeffRef(D, D) = 1.0;
  (*rhs)(D) = 0.0;
}

// The force scale of a prescribed-approach residual: the force F the iterate carries, or 1 N
// while it carries none (a failed solve's residual is then still a number, not 0/0).
inline double force_scale(double carried) { return carried > 0.0 ? carried : 1.0; }

// What one primal–dual active-set update of the Newton solves did to the tied set.
enum class TiedSetUpdate {
  kUnchanged,  // no node leaves or enters: the set is optimal (the caller checks the residual)
  kChanged,    // `tied` now holds the next set: re-tie and re-evaluate without a step
  kEmpty,      // the next set would be empty (kSingularContact)
};

// The update once the body is in equilibrium on `tied` (both solves): tied nodes with λ ≤ 0
// leave, untied candidates with gap(c) < −gap_tol enter; in `cautious` mode (set on the first
// repeated set, anti-cycling) only the most negative λ leaves, else the deepest node enters.
// `gap` is called for untied candidates only.
template <class GapOf>
TiedSetUpdate update_tied_set(const std::vector<int>& candidates, const Eigen::VectorXd& lambda,
                              GapOf gap, double gap_tol, bool* cautious,
                              std::set<std::vector<char>>* seen, std::vector<char>* tied) {
  std::vector<char> next = *tied;
  std::vector<std::pair<double, int>> leaving;
  std::vector<std::pair<double, int>> entering;
  for (int c : candidates) {
    const std::size_t uc = static_cast<std::size_t>(c);
    if ((*tied)[uc]) {
      if (lambda(c) <= 0.0) leaving.emplace_back(lambda(c), c);
    } else {
      const double g = gap(c);
      if (g < -gap_tol) entering.emplace_back(g, c);
    }
  }
  std::sort(leaving.begin(), leaving.end());
  std::sort(entering.begin(), entering.end());
  if (*cautious) {  // a repeated set: one node at a time
    if (!leaving.empty())
      leaving.resize(1), entering.clear();
    else if (!entering.empty())
      entering.resize(1);
  }
  for (const auto& e : leaving) next[static_cast<std::size_t>(e.second)] = 0;
  for (const auto& e : entering) next[static_cast<std::size_t>(e.second)] = 1;
  if (next == *tied) return TiedSetUpdate::kUnchanged;
  if (!seen->insert(*tied).second) *cautious = true;
  if (std::find(next.begin(), next.end(), 1) == next.end()) return TiedSetUpdate::kEmpty;
  tied->swap(next);
  return TiedSetUpdate::kChanged;
}

// ---- the smoothed complementarity of eq. (7), shared by the plane and curved solves ----

// eq. (7): w = (g + l)/2 − √(((g − l)/2)² + ε) and its partial derivatives ∂w/∂g, ∂w/∂l
struct Smooth {
  double w, wg, wl;
};
inline Smooth smoothed(double g, double l, double eps) {
  const double h = 0.5 * (g - l);
  const double root = std::sqrt(h * h + eps);
  return {0.5 * (g + l) - root, 0.5 - 0.5 * h / root, 0.5 + 0.5 * h / root};
}

// One candidate's gap at (u, δ) in a smoothed solve: g_i, the force direction m_i = ∂g_i/∂u_i,
// m_i·d (∂g_i/∂δ = −m_i·d) and ∇²φ at y_i = X_i + u_i − δ d (zero for a plane). The plane solve
// uses md = 1 (its δ is along m), which leaves its arithmetic as it was before the curved solve
// shared it (x·1 is exact).
struct SmoothedGap {
  double g = 0.0;
  Vec3 m = Vec3::UnitZ();
  double md = 1.0;
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
};

// The fixed data of a smoothed solve.
struct SmoothedProblem {
  const TetMesh& mesh;
  const MaterialField& field;
  MaterialModel model;
  ElementKind element;
  const std::vector<int>& candidates;
  const Eigen::VectorXd& k_node;  // k_i > 0 (N/m): λ̃_i = λ_i / k_i, a length like g_i
  const Eigen::VectorXd& f_ext;   // 3N dead loads, fixed rows zero
  Vec3 d;                         // the approach direction (curvature term only)
  double smoothing;               // ε = (smoothing · ℓ)²
  double tolerance;
  int max_iterations;
  double length_scale;  // the mesh's bounding-box diagonal
  bool curved;          // add the curvature term −λ_i ∇²φ_i near equilibrium
  // δ prescribed (held at the caller's value): no force row, F = Σλ_i (m_i·d) the result
  bool prescribed_approach;
};

// λ_i = k_i ε / max(g_i − g_min, √ε), ε = (smoothing·ℓ)², g_i the rest gaps (indexed by node),
// g_min their minimum over the candidates.
inline void smoothed_cold_lambda(const std::vector<int>& candidates,
                                 const Eigen::VectorXd& rest_gap, double g_min,
                                 const Eigen::VectorXd& k_node, double ell, double smoothing,
                                 Eigen::VectorXd* lambda) {
  for (int c : candidates) {
    const double eps = std::pow(smoothing * ell, 2);
    (*lambda)(c) = k_node(c) * eps / std::max(rest_gap(c) - g_min, std::sqrt(eps));
  }
}

// The cold start of a smoothed solve from rest: ℓ = F / k of the candidate with the smallest
// rest gap (the approach of a point load on it), or, with the approach δ prescribed, ℓ =
// max(|δ|, δ − g_min) (> 0 once δ passes first touch, also at δ = 0 on an overlapping start),
// and λ_i from smoothed_cold_lambda. Returns ℓ.
inline double smoothed_cold_start(const std::vector<int>& candidates,
                                  const Eigen::VectorXd& rest_gap, double g_min,
                                  const Eigen::VectorXd& k_node, double F, double smoothing,
                                  std::optional<double> prescribed_delta,
                                  Eigen::VectorXd* lambda) {
  int closest = candidates.front();
  for (int c : candidates) {
    if (rest_gap(c) < rest_gap(closest)) closest = c;
  }
  const double ell = prescribed_delta
                         ? std::max(std::abs(*prescribed_delta), *prescribed_delta - g_min)
                         : F / k_node(closest);
  smoothed_cold_lambda(candidates, rest_gap, g_min, k_node, ell, smoothing, lambda);
  return ell;
}

// One load step of the smoothed Newton solve (paper eqs. 7–10) at prescribed force F along d:
// unknowns u (free nodes), δ and λ_i at every candidate; residuals f_int(u) − f_ext − Σλ_i m_i,
// Σλ_i (m_i·d) − F and w(g_i, λ_i/k_i) at ε = (smoothing · ℓ)², ℓ = |δ| of the iterate, frozen
// for the rest of the step once the force residual is < 1e-3 F and |δ| changed by < 1e-3 since
// the previous iterate (docs/fem.md, "ε's scale ℓ"). Linearising w, dλ_i = −(k_i/w_l)(w + w_g dg_i)
// with dg_i = m_i·(du_i − d dδ), and eliminating dλ leaves a symmetric system in (du, dδ): K_t plus
// per candidate A_i (c_i m_i m_iᵀ − λ_i ∇²φ_i) A_iᵀ, c_i = k_i w_g/w_l, A_iᵀ = [I, −d] (the
// curvature part once the force residual is < 1e-2 F, dropped for an iteration whose matrix it
// would make indefinite). Full Newton steps, shortened only to keep every tet valid. Converged
// when the force residual < tolerance·F and every |w| < tolerance·ℓ with ℓ frozen. `gap_of(u, δ,
// node)` gives the SmoothedGap. Updates u, δ, λ, ℓ, the counters of `result` and the force
// residual (relative to F); returns kConverged, kMaxIterations, kInvertedElement or
// kFactorizationFailed. With p.prescribed_approach, δ stays at *delta_io, the force row is dropped
// (F unused) and the force residual is relative to the force carried, Σλ_i (m_i·d).
template <class GapOf>
SolveStatus smoothed_load_step(const SmoothedProblem& p, GapOf gap_of, double F,
                               Eigen::VectorXd* u_io, double* delta_io, Eigen::VectorXd* lambda_io,
                               double* ell_io, SparseCholesky* cholesky, PlaneContactResult* result,
                               double* force_residual_out) {
  using Triplets = std::vector<Eigen::Triplet<double>>;
  const TetMesh& mesh = p.mesh;
  const Eigen::Index n = mesh.num_nodes();
  const std::size_t nc = p.candidates.size();
  Eigen::VectorXd& u = *u_io;
  double& delta = *delta_io;
  Eigen::VectorXd& lambda = *lambda_io;
  double& ell = *ell_io;
  double& force_residual = *force_residual_out;
  // the reduction u = T y: 3 unknowns per free node, δ last (an empty column of T)
  Triplets trip;
  std::vector<Eigen::Index> first(static_cast<std::size_t>(n), -1);
  Eigen::Index D = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (mesh.is_fixed(static_cast<int>(i))) continue;
    first[static_cast<std::size_t>(i)] = D;
    for (int k = 0; k < 3; ++k) trip.emplace_back(3 * i + k, D + k, 1.0);
    D += 3;
  }
  const Eigen::Index ny = D + 1;
  Eigen::SparseMatrix<double> T(3 * n, ny);
  T.setFromTriplets(trip.begin(), trip.end());
  auto free_force_residual = [&](const Eigen::VectorXd& r) {
    double worst = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!mesh.is_fixed(static_cast<int>(i)))
        worst = std::max(worst, r.segment<3>(3 * i).lpNorm<Eigen::Infinity>());
    }
    return worst;
  };
  bool ell_frozen = false;
  for (int it = 0; it < p.max_iterations; ++it) {
    ++result->iterations;
    const BodyResponse body = compute_body_response(mesh, p.field, p.model, p.element, u, true);
    if (!body.valid) return SolveStatus::kInvertedElement;
    std::vector<SmoothedGap> G(nc);
    for (std::size_t ci = 0; ci < nc; ++ci) G[ci] = gap_of(u, delta, p.candidates[ci]);
    Eigen::SparseMatrix<double> H = T.transpose() * body.tangent * T;
    Eigen::VectorXd rhs(ny);
    const double ell_before = ell;  // the previous iterate's |δ|
    if (!ell_frozen && std::abs(delta) > 0.0) ell = std::abs(delta);
    if (!(ell > 0.0)) ell = 1e-6 * p.length_scale;
    const double eps = std::pow(p.smoothing * ell, 2);
    Eigen::VectorXd r_u = body.force - p.f_ext;
    double sum_lambda = 0.0;  // Σλ_i (m_i·d)
    double w_max = 0.0;
    Triplets springs;
    rhs.setZero();
    for (std::size_t ci = 0; ci < nc; ++ci) {
      const int c = p.candidates[ci];
      r_u.segment<3>(3 * c) -= lambda(c) * G[ci].m;
      sum_lambda += lambda(c) * G[ci].md;
      w_max = std::max(w_max, std::abs(smoothed(G[ci].g, lambda(c) / p.k_node(c), eps).w));
    }
    const Eigen::VectorXd r_y = T.transpose() * r_u;
    rhs.head(D) = -r_y.head(D);
    const bool pinned = p.prescribed_approach;  // δ fixed: no δ row or column
    rhs(D) = pinned ? 0.0 : F - sum_lambda;
    // eq. (7) at every candidate, linearised: springs c_i = k_i w_g / w_l along m_i
    std::vector<Smooth> ws(nc);
    for (std::size_t ci = 0; ci < nc; ++ci) {
      const int c = p.candidates[ci];
      const Vec3& m = G[ci].m;
      const double md = G[ci].md;
      const Smooth w = smoothed(G[ci].g, lambda(c) / p.k_node(c), eps);
      ws[ci] = w;
      const double cc = p.k_node(c) * w.wg / w.wl;
      const double q = p.k_node(c) * w.w / w.wl;
      const Eigen::Index f0 = first[static_cast<std::size_t>(c)];
      for (int a = 0; a < 3; ++a) {
        rhs(f0 + a) -= q * m(a);
        for (int b = 0; b < 3; ++b) springs.emplace_back(f0 + a, f0 + b, cc * m(a) * m(b));
        if (pinned) continue;
        springs.emplace_back(f0 + a, D, -cc * md * m(a));
        springs.emplace_back(D, f0 + a, -cc * md * m(a));
      }
      if (pinned) continue;
      springs.emplace_back(D, D, cc * md * md);
      rhs(D) += q * md;
    }
    if (pinned) springs.emplace_back(D, D, 1.0);
    Eigen::SparseMatrix<double> S(ny, ny);
    S.setFromTriplets(springs.begin(), springs.end());
    H += S;
    force_residual = pinned ? free_force_residual(r_u) / force_scale(sum_lambda)
                            : std::max(free_force_residual(r_u), std::abs(F - sum_lambda)) / F;
    const bool small = force_residual < p.tolerance && w_max < p.tolerance * ell;
    if (small && ell_frozen) return SolveStatus::kConverged;
    if (force_residual < 1e-3 && std::abs(ell - ell_before) <= 1e-3 * ell) ell_frozen = true;
    // the curvature of the gap, −λ_i A_i ∇²φ_i A_iᵀ: blocks −λH (u_i u_i), λHd (u_i δ), −λdᵀHd
    Triplets curvature;
    if (p.curved && force_residual < 1e-2) {
      for (std::size_t ci = 0; ci < nc; ++ci) {
        const int c = p.candidates[ci];
        if (!(lambda(c) > 0.0)) continue;
        const Eigen::Matrix3d C = -lambda(c) * G[ci].hessian;
        const Vec3 Cd = C * p.d;
        const Eigen::Index f0 = first[static_cast<std::size_t>(c)];
        for (int a = 0; a < 3; ++a) {
          for (int b = 0; b < 3; ++b) curvature.emplace_back(f0 + a, f0 + b, C(a, b));
          if (pinned) continue;
          curvature.emplace_back(f0 + a, D, -Cd(a));
          curvature.emplace_back(D, f0 + a, -Cd(a));
        }
        if (!pinned) curvature.emplace_back(D, D, p.d.dot(Cd));
      }
    }
    // Newton step (full; shortened only to keep every tet valid)
    bool factorized = false;
    if (!curvature.empty()) {
      Eigen::SparseMatrix<double> Hc(ny, ny);
      Hc.setFromTriplets(curvature.begin(), curvature.end());
      ++result->linear_solves;
      factorized = cholesky->factorize(Eigen::SparseMatrix<double>(
          Eigen::SparseMatrix<double>(H + Hc).triangularView<Eigen::Lower>()));
    }
    if (!factorized) {
      // no curvature term, or it made the matrix indefinite: the Gauss–Newton matrix
      if (!cholesky->factorize(Eigen::SparseMatrix<double>(H.triangularView<Eigen::Lower>())))
        return SolveStatus::kFactorizationFailed;
      ++result->linear_solves;
    }
    Eigen::VectorXd dy = cholesky->solve(rhs);
    if (pinned) dy(D) = 0.0;  // exactly: δ is given
    const Eigen::VectorXd du = T * dy;
    Eigen::VectorXd dlam = Eigen::VectorXd::Zero(n);
    for (std::size_t ci = 0; ci < nc; ++ci) {
      const int c = p.candidates[ci];
      const double dg = G[ci].m.dot(du.segment<3>(3 * c)) - G[ci].md * dy(D);
      dlam(c) = -(p.k_node(c) / ws[ci].wl) * (ws[ci].w + ws[ci].wg * dg);
    }
    double alpha = 1.0;
    for (int ls = 0; ls < 30; ++ls, alpha *= 0.5) {
      const Eigen::VectorXd trial = u + alpha * du;
      if (compute_body_response(mesh, p.field, p.model, p.element, trial, false).valid) break;
    }
    u += alpha * du;
    delta += alpha * dy(D);
    lambda += alpha * dlam;
  }
  return SolveStatus::kMaxIterations;
}

}  // namespace internal
}  // namespace softgrasp::fem
