// LinearContactSolver::solve against a RigidSurface (plane, sphere, cylinder): sequential
// linearisation of the signed-distance gap, each linearised problem solved exactly by the
// condensed primal–dual active set with per-node contact normals.

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "softgrasp/fem/contact/contact_patch_internal.hpp"
#include "softgrasp/fem/contact/approach_check.hpp"
#include "softgrasp/fem/contact/linear_contact_impl.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"

namespace softgrasp::fem {

namespace {

void check_surface_options(const SurfaceContactOptions& o) {
  if (o.approach && !std::isfinite(*o.approach)) {
    throw InvalidInput(
        fmt::format("SurfaceContactOptions.approach: must be finite (m), got {}", *o.approach));
  }
  if (!o.approach && (!std::isfinite(o.normal_force) || !(o.normal_force > 0.0))) {
    throw InvalidInput(fmt::format(
        "SurfaceContactOptions.normal_force: must be > 0 (N), got {}; the finger must press on "
        "the rigid body",
        o.normal_force));
  }
  if (!std::isfinite(o.friction_coefficient) || o.friction_coefficient < 0.0) {
    throw InvalidInput(
        fmt::format("SurfaceContactOptions.friction_coefficient: must be >= 0, got {}",
                    o.friction_coefficient));
  }
  if (!o.approach_direction.allFinite() || !(o.approach_direction.norm() > 0.0)) {
    throw InvalidInput(fmt::format(
        "SurfaceContactOptions.approach_direction: must be finite and non-zero, got ({}, {}, {}); "
        "give the direction in which the rigid body moves toward the finger",
        o.approach_direction.x(), o.approach_direction.y(), o.approach_direction.z()));
  }
  if (o.max_iterations < 1) {
    throw InvalidInput(fmt::format("SurfaceContactOptions.max_iterations: must be >= 1, got {}",
                                   o.max_iterations));
  }
  if (o.max_linearizations < 1) {
    throw InvalidInput(fmt::format("SurfaceContactOptions.max_linearizations: must be >= 1, got {}",
                                   o.max_linearizations));
  }
  if (!std::isfinite(o.geometry_tolerance) || !(o.geometry_tolerance > 0.0) ||
      o.geometry_tolerance > 1e-3) {
    throw InvalidInput(
        fmt::format("SurfaceContactOptions.geometry_tolerance: must be in (0, 1e-3], got {}",
                    o.geometry_tolerance));
  }
}

}  // namespace

PlaneContactResult LinearContactSolver::solve(const RigidSurface& surface,
                                              const SurfaceContactOptions& options) {
  Impl& s = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  validate(surface, "RigidSurface");
  check_surface_options(options);
  const Vec3 d = options.approach_direction.normalized();
  const bool prescribed_approach = options.approach.has_value();
  double F = prescribed_approach ? 0.0 : options.normal_force;  // Σλ_i (m_i·d) once solved
  const double tol = options.geometry_tolerance;
  PlaneContactResult result;
  const Eigen::Index n = s.mesh.num_nodes();
  result.displacement = PointMatrix::Zero(n, 3);
  result.traction = Eigen::VectorXd::Zero(n);
  result.gap = Eigen::VectorXd::Zero(n);
  result.contact_normal = PointMatrix::Zero(n, 3);
  result.in_contact.assign(static_cast<std::size_t>(n), 0);
  if (!s.cholesky.ok() || s.candidates.empty()) {
    result.status = SolveStatus::kFactorizationFailed;
    return result;
  }
  const std::size_t nc = s.candidates.size();
  const Eigen::Index nci = static_cast<Eigen::Index>(nc);
  auto node_of = [&](int c) { return s.candidates[static_cast<std::size_t>(c)]; };
  auto rest = [&](int c) -> Vec3 { return s.mesh.nodes().row(node_of(c)).transpose(); };
  if (prescribed_approach) {  // the body must reach a candidate: δ beyond the first touch
    internal::check_approach_reaches("SurfaceContactOptions.approach", *options.approach,
                                     internal::first_touch(surface, d, s.mesh, s.candidates),
                                     to_string(surface.shape));
  }

  // the state: candidate displacements u (3·nc, from the condensed solve) and the approach δ
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * nci);
  double delta = prescribed_approach ? *options.approach : 0.0;
  // the linearisation at the state: g_i ≈ ḡ_i + m_i·u_i − c_i δ, c_i = m_i·d
  PointMatrix normal(nci, 3);
  Eigen::VectorXd g_bar(nci), c_dot(nci), g_true(nci);
  auto linearise = [&]() {
    for (Eigen::Index c = 0; c < nci; ++c) {
      const Vec3 uc = u.segment<3>(3 * c);
      const SurfacePoint sp =
          closest_surface_point(surface, rest(static_cast<int>(c)) + uc - delta * d, d);
      normal.row(c) = sp.normal.transpose();
      g_true(c) = sp.signed_distance;
      c_dot(c) = sp.normal.dot(d);
      g_bar(c) = sp.signed_distance - sp.normal.dot(uc) + c_dot(c) * delta;
    }
  };
  linearise();
  // round-off floor of φ: it is computed from coordinates of size geometry_scale (a 1 km ball
  // loses 1e-13 m to cancellation in |y − c| − R)
  const double geometry_scale = s.mesh.nodes().cwiseAbs().maxCoeff() + surface.point.norm() +
                                (surface.shape == RigidSurfaceShape::kPlane ? 0.0 : surface.radius);
  const double rounding = 1e-14 * geometry_scale;

  // start from the candidate(s) closest to the rigid body
  const double g_min = g_true.minCoeff();
  std::vector<int> active;
  for (Eigen::Index c = 0; c < nci; ++c) {
    if (g_true(c) <= g_min + 1e-9 * s.length_scale) active.push_back(static_cast<int>(c));
  }

  Eigen::VectorXd lambda_active;
  std::vector<int> solved_set;
  PointMatrix used_normal = normal;  // the normals the last linearised solve used
  bool converged = false;
  bool failed = false;
  result.iterations = 0;
  for (int lin = 1; lin <= options.max_linearizations + 1 && !failed; ++lin) {
    if (lin > 1) {
      // geometry settled: the contact normals at the new state equal those the forces used,
      // and the true gaps of the contact nodes vanish (the linearisation is consistent)
      linearise();
      double normal_change = 0.0;
      double active_gap = 0.0;
      for (int c : solved_set) {
        normal_change = std::max(normal_change, (normal.row(c) - used_normal.row(c)).norm());
        active_gap = std::max(active_gap, std::abs(g_true(c)));
      }
      if (normal_change <= tol && active_gap <= tol * std::abs(delta) + rounding) {
        converged = true;
        break;
      }
      if (lin > options.max_linearizations) break;
    }
    used_normal = normal;
    ++result.linearizations;
    // primal–dual active set on the linearised problem: on A solve
    // G_AA λ_A − c_A δ = −ḡ_A, c_Aᵀλ_A = F (G_ij = m_iᵀ K⁻¹_ij m_j; prescribed approach:
    // G_AA λ_A = c_A δ − ḡ_A, without the force row); then
    // A ← {i ∈ A : λ_i > 0} ∪ {i ∉ A : g_i < 0}
    std::set<std::vector<int>> seen;
    bool cautious = false;
    bool set_converged = false;
    for (int it = 1; it <= options.max_iterations; ++it) {
      ++result.iterations;
      std::vector<int> nodes;
      for (int c : active) nodes.push_back(node_of(c));
      s.ensure_unit_loads(nodes, &result.linear_solves);
      const Eigen::Index na = static_cast<Eigen::Index>(active.size());
      const Eigen::Index nx = prescribed_approach ? na : na + 1;  // + δ when the force is given
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nx, nx);
      Eigen::VectorXd rhs(nx);
      for (Eigen::Index b = 0; b < na; ++b) {
        const int cb = active[static_cast<std::size_t>(b)];
        const Vec3 mb = normal.row(cb).transpose();
        for (Eigen::Index a = 0; a < na; ++a) {
          const int ca = active[static_cast<std::size_t>(a)];
          M(a, b) = normal.row(ca).transpose().dot(
              s.unit_flexibility(nodes[static_cast<std::size_t>(a)],
                                 nodes[static_cast<std::size_t>(b)]) *
              mb);
        }
        if (prescribed_approach) {
          rhs(b) = c_dot(cb) * delta - g_bar(cb);
          continue;
        }
        M(b, na) = -c_dot(cb);
        M(na, b) = c_dot(cb);
        rhs(b) = -g_bar(cb);
      }
      if (!prescribed_approach) rhs(na) = F;
      M.topLeftCorner(na, na) =
          0.5 * (M.topLeftCorner(na, na) + M.topLeftCorner(na, na).transpose()).eval();
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
      const Eigen::VectorXd x = lu.solve(rhs);
      if (!x.allFinite() || (M * x - rhs).norm() > 1e-8 * (rhs.norm() + 1e-300)) {
        result.status = SolveStatus::kSingularContact;
        failed = true;
        break;
      }
      lambda_active = x.head(na);
      solved_set = active;
      if (!prescribed_approach) delta = x(na);
      // displacements and linearised gaps of all candidates
      PointMatrix loads(na, 3);
      for (Eigen::Index b = 0; b < na; ++b) {
        loads.row(b) = lambda_active(b) * normal.row(active[static_cast<std::size_t>(b)]);
      }
      u = s.candidate_displacement(nodes, loads, &result.linear_solves);
      Eigen::VectorXd g(nci);
      for (Eigen::Index c = 0; c < nci; ++c) {
        g(c) = g_bar(c) + normal.row(c).transpose().dot(u.segment<3>(3 * c)) - c_dot(c) * delta;
      }
      const double gap_tol = 1e-10 * std::max(std::abs(delta), 1e-9 * s.length_scale);
      std::vector<int> next = next_active_set(active, lambda_active, g, gap_tol, cautious);
      if (next == active) {
        set_converged = true;
        break;
      }
      if (next.empty()) next.push_back(active.front());
      if (!seen.insert(active).second) cautious = true;
      active.swap(next);
    }
    if (!failed && !set_converged) {
      result.status = SolveStatus::kMaxIterations;
      failed = true;
    }
  }
  if (!failed) result.status = converged ? SolveStatus::kConverged : SolveStatus::kMaxIterations;
  result.approach = delta;
  if (prescribed_approach) {
    F = 0.0;  // the force along d the solved λ carry, Σλ_i (m_i·d) with the normals they used
    for (std::size_t b = 0; b < solved_set.size(); ++b) {
      F += lambda_active(static_cast<Eigen::Index>(b)) *
           used_normal.row(solved_set[b]).dot(d.transpose());
    }
  }

  // displacement from one solve with the contact forces λ_i m_i; tractions, gaps, residuals
  Eigen::VectorXd f = Eigen::VectorXd::Zero(s.num_free);
  for (std::size_t b = 0; b < solved_set.size(); ++b) {
    const int c = solved_set[b];
    const int node = node_of(c);
    const double lam = lambda_active(static_cast<Eigen::Index>(b));
    result.traction(node) = lam;
    result.in_contact[static_cast<std::size_t>(node)] = 1;
    for (int k = 0; k < 3; ++k) {
      const int fi = s.free_index[static_cast<std::size_t>(3 * node + k)];
      if (fi >= 0) f(fi) += lam * used_normal(c, k);
    }
  }
  const Eigen::VectorXd u_free = s.cholesky.solve(f);
  ++result.linear_solves;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const int fi = s.free_index[static_cast<std::size_t>(3 * i + k)];
      if (fi >= 0) result.displacement(i, k) = u_free(fi);
    }
    const SurfacePoint sp = closest_surface_point(
        surface,
        s.mesh.nodes().row(i).transpose() + result.displacement.row(i).transpose() - delta * d, d);
    result.gap(i) = sp.signed_distance;
    const int c = s.candidate_pos[static_cast<std::size_t>(i)];
    // the force directions of contact nodes; elsewhere the normal at the closest point
    result.contact_normal.row(i) = c >= 0 && result.in_contact[static_cast<std::size_t>(i)]
                                       ? Vec3(used_normal.row(c).transpose())
                                       : sp.normal;
  }
  // a failed prescribed-approach solve may carry no force: scale its residuals by 1 N, not 0
  s.set_residuals(f, F > 0.0 ? F : 1.0, delta, &result);

  // contact patch in the tangent plane of the displaced surface at the COP
  if (result.status == SolveStatus::kConverged) {
    const internal::PatchGeometry geometry =
        internal::displaced_surface_geometry(surface, d, delta, result);
    internal::measure_patch(s.mesh, s.K, geometry, options.friction_coefficient, F, &result);
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace softgrasp::fem
