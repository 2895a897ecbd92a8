#pragma once
// Private: the state of LinearContactSolver shared by its plane solve (plane_contact.cpp) and its
// curved-surface solve (surface_contact.cpp).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/linalg/half_solved_loads.hpp"
#include "softgrasp/fem/linalg/projected_cg.hpp"
#include "softgrasp/fem/linalg/sparse_cholesky.hpp"

namespace softgrasp::fem {

struct LinearContactSolver::Impl {
  TetMesh mesh;
  MaterialField field;
  ElasticMaterial material;  // field.materials[0], for material()
  Eigen::SparseMatrix<double> K;
  std::vector<int> free_index;  // per global DoF: index among the free DoFs, or −1 when fixed
  Eigen::Index num_free = 0;
  internal::SparseCholesky cholesky;
  double factor_seconds = 0.0;
  std::vector<int> candidates;     // non-fixed boundary nodes
  std::vector<int> candidate_pos;  // per node: position in candidates, or −1
  double length_scale = 0.0;       // bounding-box diagonal (m)
  // flexibility for the plane normal `cached_normal`: the loads m e_j of every node j met so
  // far, half-solved (G_ij = mᵀ K⁻¹_ij m, m/N; symmetric by reciprocity)
  Vec3 cached_normal = Vec3::Zero();
  internal::HalfSolvedLoads normal_loads;
  // the loads e_x, e_y, e_z of every node met so far by a curved-surface or friction-coupled
  // solve, half-solved (three consecutive columns per node; G = K⁻¹ restricted to those DoFs,
  // m/N); independent of any normal, so never invalidated
  internal::HalfSolvedLoads unit_loads;
  bool unit_loads_ready = false;

  // Assembles and factorizes K of a validated field (plane_contact.cpp).
  // @throws InvalidInput if the mesh has no fixed nodes.
  Impl(TetMesh m, MaterialField f);

  // Right-hand sides per batched half solve, in units of `width` columns: as many as fit in 2²⁴
  // doubles (128 MiB) of full-height right-hand side, at least 64 columns; a dense block is
  // solved with BLAS-3 per supernode, so fewer, wider blocks cost less per column.
  std::size_t solve_batch(std::size_t width) const {
    const auto rows = static_cast<std::size_t>(std::max<Eigen::Index>(num_free, 1));
    return std::max<std::size_t>(64 / width, (std::size_t{1} << 24) / (rows * width));
  }

  // Fills result->equilibrium_residual (‖K_ff u_f − f_f‖/‖f_f‖ through the full K; fixed DoFs
  // carry u = 0) and result->residual (max |min(λ_i/F, g_i/|δ|)| over candidates: the
  // complementarity residual), from result's displacement, traction and gap.
  void set_residuals(const Eigen::VectorXd& f, double F, double delta,
                     PlaneContactResult* result) const {
    const auto n = static_cast<Eigen::Index>(mesh.nodes().rows());
    Eigen::VectorXd u_full(3 * n);
    for (Eigen::Index i = 0; i < n; ++i) {
      u_full.segment<3>(3 * i) = result->displacement.row(i).transpose();
    }
    const Eigen::VectorXd Ku = K * u_full;
    double r2 = 0.0;
    for (Eigen::Index dof = 0; dof < 3 * n; ++dof) {
      const int fi = free_index[static_cast<std::size_t>(dof)];
      if (fi >= 0) r2 += (Ku(dof) - f(fi)) * (Ku(dof) - f(fi));
    }
    result->equilibrium_residual = std::sqrt(r2) / std::max(f.norm(), 1e-300);
    double residual = 0.0;
    const double gap_scale = std::max(std::abs(delta), 1e-12 * length_scale);
    for (int node : candidates) {
      const double lam = result->traction(node) / F;
      const double gn = result->gap(node) / gap_scale;
      residual = std::max(residual, std::abs(std::min(lam, gn)));
    }
    result->residual = residual;
  }

  // Writes the displacement u (from the free-DoF solution; fixed DoFs 0) and every node's gap to
  // the displaced plane, g_i = m·(X_i + u_i − point) − δ, into `result`.
  void set_plane_state(const Eigen::VectorXd& u_free, const Vec3& m, const Vec3& point,
                       double delta, PlaneContactResult* result) const {
    for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
      for (int k = 0; k < 3; ++k) {
        const int fi = free_index[static_cast<std::size_t>(3 * i + k)];
        if (fi >= 0) result->displacement(i, k) = u_free(fi);
      }
      result->gap(i) = m.dot(mesh.nodes().row(i).transpose() +
                             result->displacement.row(i).transpose() - point) -
                       delta;
    }
  }

  // Half-solves the unit loads of the `nodes` not met yet (batched).
  void ensure_unit_loads(const std::vector<int>& nodes, int* solves) {
    if (!unit_loads_ready) {
      unit_loads.reset(num_free);
      unit_loads_ready = true;
    }
    std::vector<int> missing;
    for (int j : nodes) {
      if (!unit_loads.contains(j)) missing.push_back(j);
    }
    const std::size_t kBatch = solve_batch(3);
    for (std::size_t start = 0; start < missing.size(); start += kBatch) {
      const std::size_t count = std::min(kBatch, missing.size() - start);
      const std::vector<int> keys(missing.begin() + static_cast<std::ptrdiff_t>(start),
                                  missing.begin() + static_cast<std::ptrdiff_t>(start + count));
      std::vector<internal::SparseCholesky::SparseRhs> rhs(3 * count);
      for (std::size_t c = 0; c < count; ++c) {
        for (int k = 0; k < 3; ++k) {
          const int f = free_index[static_cast<std::size_t>(3 * keys[c] + k)];
          if (f >= 0) rhs[3 * c + static_cast<std::size_t>(k)].emplace_back(f, 1.0);
        }
      }
      unit_loads.add(cholesky, keys, 3, rhs);
      *solves += static_cast<int>(3 * count);
    }
  }

  // K⁻¹_ab (3×3, m/N) of two nodes met by ensure_unit_loads.
  Eigen::Matrix3d unit_flexibility(int a, int b) const {
    return unit_loads.gram().block<3, 3>(unit_loads.column(a), unit_loads.column(b));
  }

  // Displacements (3 per candidate) under the nodal forces loads.row(b) at nodes[b] (met by
  // ensure_unit_loads): one backward half solve.
  Eigen::VectorXd candidate_displacement(const std::vector<int>& nodes, const PointMatrix& loads,
                                         int* solves) const {
    std::vector<Eigen::Index> columns;
    Eigen::VectorXd coefficients(3 * static_cast<Eigen::Index>(nodes.size()));
    for (std::size_t b = 0; b < nodes.size(); ++b) {
      for (int k = 0; k < 3; ++k) {
        columns.push_back(unit_loads.column(nodes[b]) + k);
        coefficients(3 * static_cast<Eigen::Index>(b) + k) = loads(static_cast<Eigen::Index>(b), k);
      }
    }
    const Eigen::VectorXd w = unit_loads.solve_combination(cholesky, columns, coefficients);
    ++*solves;
    Eigen::VectorXd out = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(candidates.size()));
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        const int f = free_index[static_cast<std::size_t>(3 * candidates[i] + k)];
        if (f >= 0) out(3 * static_cast<Eigen::Index>(i) + k) = w(f);
      }
    }
    return out;
  }

  // The plane solve's condensed system for projected CG (projected_cg.hpp): b = d (initial
  // distances per candidate), the Jacobi proxy 1/G_ii ≈ mᵀK_ii m, and the product
  // p ↦ m·u_c at every candidate c for u = K⁻¹ Σ_a p_a m e_a (one full solve, counted in *solves).
  internal::ProjectedCgProblem plane_cg_problem(const Vec3& m, const Eigen::VectorXd& d,
                                                int* solves) const {
    internal::ProjectedCgProblem pb;
    pb.b = d;
    const auto nc = static_cast<Eigen::Index>(candidates.size());
    pb.preconditioner.resize(nc);
    for (Eigen::Index c = 0; c < nc; ++c) {
      const Eigen::Index i = candidates[static_cast<std::size_t>(c)];
      const Eigen::Matrix3d Kii = Eigen::Matrix3d(K.block(3 * i, 3 * i, 3, 3));
      pb.preconditioner(c) = m.dot(Kii * m);
    }
    pb.product = [this, m, solves](const std::vector<int>& set, const Eigen::VectorXd& p) {
      Eigen::VectorXd f = Eigen::VectorXd::Zero(num_free);
      for (std::size_t a = 0; a < set.size(); ++a) {
        const int node = candidates[static_cast<std::size_t>(set[a])];
        for (int k = 0; k < 3; ++k) {
          const int fi = free_index[static_cast<std::size_t>(3 * node + k)];
          if (fi >= 0) f(fi) += p(static_cast<Eigen::Index>(a)) * m(k);
        }
      }
      ++*solves;
      return normal_at_candidates(cholesky.solve(f), m);
    };
    return pb;
  }

  // Half-solves the normal loads of the `nodes` not met yet (batched).
  void ensure_columns(const std::vector<int>& nodes, const Vec3& m, int* solves) {
    std::vector<int> missing;
    for (int j : nodes) {
      if (!normal_loads.contains(j)) missing.push_back(j);
    }
    const std::size_t kBatch = solve_batch(1);
    for (std::size_t start = 0; start < missing.size(); start += kBatch) {
      const std::size_t count = std::min(kBatch, missing.size() - start);
      const std::vector<int> keys(missing.begin() + static_cast<std::ptrdiff_t>(start),
                                  missing.begin() + static_cast<std::ptrdiff_t>(start + count));
      std::vector<internal::SparseCholesky::SparseRhs> rhs(count);
      for (std::size_t c = 0; c < count; ++c) {
        for (int k = 0; k < 3; ++k) {
          const int f = free_index[static_cast<std::size_t>(3 * keys[c] + k)];
          if (f >= 0 && m(k) != 0.0) rhs[c].emplace_back(f, m(k));
        }
      }
      normal_loads.add(cholesky, keys, 1, rhs);
      *solves += static_cast<int>(count);
    }
  }

  // The normal displacements m·u_i of every candidate under the loads Σ_b λ_b m e_{nodes_b}
  // (nodes met by ensure_columns): one backward half solve.
  Eigen::VectorXd candidate_normal_displacement(const std::vector<int>& nodes,
                                                const Eigen::VectorXd& lambda, const Vec3& m,
                                                int* solves) const {
    std::vector<Eigen::Index> columns;
    for (int j : nodes) columns.push_back(normal_loads.column(j));
    ++*solves;
    return normal_at_candidates(normal_loads.solve_combination(cholesky, columns, lambda), m);
  }

  // m·u_c at every candidate c of a free-DoF displacement (fixed DoFs 0).
  Eigen::VectorXd normal_at_candidates(const Eigen::VectorXd& u_free, const Vec3& m) const {
    Eigen::VectorXd out(static_cast<Eigen::Index>(candidates.size()));
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      double v = 0.0;
      for (int k = 0; k < 3; ++k) {
        const int f = free_index[static_cast<std::size_t>(3 * candidates[c] + k)];
        if (f >= 0) v += m(k) * u_free(f);
      }
      out(static_cast<Eigen::Index>(c)) = v;
    }
    return out;
  }
};

/// One primal–dual active-set update, shared by the plane and curved-surface solves: keep the
/// active nodes with λ > 0 (in `cautious` mode, drop only the most negative one: anti-cycling),
/// then add the candidates that penetrate (gap < −gap_tol), deepest first and at most 2|A| + 4
/// per iteration — a too-small set overshoots the approach (one node is a point load), and a
/// pure PDAS step would add every node pushed through the surface, each costing flexibility
/// columns. Returns the sorted next set.
inline std::vector<int> next_active_set(const std::vector<int>& active,
                                        const Eigen::VectorXd& lambda_active,
                                        const Eigen::VectorXd& gap, double gap_tol, bool cautious) {
  const auto nc = static_cast<std::size_t>(gap.size());
  const auto na = static_cast<Eigen::Index>(active.size());
  std::vector<int> next;
  std::vector<char> is_active(nc, 0);
  Eigen::Index most_negative = -1;
  for (Eigen::Index b = 0; b < na; ++b) {
    is_active[static_cast<std::size_t>(active[static_cast<std::size_t>(b)])] = 1;
    if (lambda_active(b) <= 0.0 &&
        (most_negative < 0 || lambda_active(b) < lambda_active(most_negative))) {
      most_negative = b;
    }
  }
  for (Eigen::Index b = 0; b < na; ++b) {
    const bool keep = cautious ? b != most_negative : lambda_active(b) > 0.0;
    if (keep) next.push_back(active[static_cast<std::size_t>(b)]);
  }
  std::vector<std::pair<double, int>> entering;
  for (std::size_t c = 0; c < nc; ++c) {
    const double gc = gap(static_cast<Eigen::Index>(c));
    if (!is_active[c] && gc < -gap_tol) entering.emplace_back(gc, static_cast<int>(c));
  }
  std::sort(entering.begin(), entering.end());
  const std::size_t cap = 2 * active.size() + 4;
  if (entering.size() > cap) entering.resize(cap);
  for (const auto& e : entering) next.push_back(e.second);
  std::sort(next.begin(), next.end());
  return next;
}

}  // namespace softgrasp::fem
