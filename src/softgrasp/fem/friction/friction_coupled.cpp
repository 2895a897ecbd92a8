#include "softgrasp/fem/friction/friction_coupled.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "softgrasp/fem/contact/contact_patch_internal.hpp"
#include "softgrasp/fem/friction/friction_coupled_internal.hpp"
#include "softgrasp/fem/contact/linear_contact_impl.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

void validate(const SlidingFriction& sliding) {
  if (sliding.max_updates < 1) {
    throw InvalidInput(
        fmt::format("SlidingFriction.max_updates: must be >= 1, got {}", sliding.max_updates));
  }
  if (!(sliding.regularization >= 0.0 && sliding.regularization <= 0.5)) {
    throw InvalidInput(fmt::format("SlidingFriction.regularization: must be in [0, 0.5], got {}",
                                   sliding.regularization));
  }
  if (!(sliding.tolerance > 0.0 && sliding.tolerance <= 1e-3)) {
    throw InvalidInput(
        fmt::format("SlidingFriction.tolerance: must be in (0, 1e-3], got {}", sliding.tolerance));
  }
  if (sliding.kind == SlidingFriction::Kind::kRotation && !sliding.center_at_pressure_center &&
      !sliding.center_of_rotation.allFinite()) {
    throw InvalidInput("SlidingFriction.center_of_rotation: must be finite");
  }
  if (sliding.kind == SlidingFriction::Kind::kTranslation &&
      !(sliding.direction.allFinite() && sliding.direction.norm() > 0.0)) {
    throw InvalidInput(fmt::format(
        "SlidingFriction.direction: must be finite and non-zero, got ({}, {}, {})",
        sliding.direction.x(), sliding.direction.y(), sliding.direction.z()));
  }
}

FrictionCoupledResult LinearContactSolver::solve(const RigidPlane& plane,
                                                 const PlaneContactOptions& options,
                                                 const SlidingFriction& sliding) {
  validate(sliding);
  const auto t0 = std::chrono::steady_clock::now();
  if (options.approach) {
    throw InvalidInput(fmt::format(
        "PlaneContactOptions.approach: the friction-coupled solve takes a prescribed force, got "
        "approach {} m; unset it and give normal_force",
        *options.approach));
  }
  FrictionCoupledResult out;
  out.contact = solve(plane, options);  // validates the plane and options
  const PlaneContactResult base = out.contact;
  out.slip_direction = PointMatrix::Zero(base.displacement.rows(), 3);
  if (base.status != SolveStatus::kConverged) return out;
  out.frictionless_max_torque = base.patch.max_torque;
  out.frictionless_contact_radius = base.patch.contact_radius;

  Impl& s = *impl_;
  const double mu = options.friction_coefficient;
  const double F = options.normal_force;
  const Vec3 m = plane.normal.normalized();
  const Vec3 n = -m;  // into the object (REFERENCES §1)
  const std::size_t nc = s.candidates.size();

  // candidate data: initial distance to the plane, deformed position
  Eigen::VectorXd d(static_cast<Eigen::Index>(nc));
  std::vector<Vec3> positions(nc);
  std::vector<int> active;
  for (std::size_t c = 0; c < nc; ++c) {
    const int node = s.candidates[c];
    const Vec3 x = s.mesh.nodes().row(node).transpose();
    d(static_cast<Eigen::Index>(c)) = m.dot(x - plane.point);
    positions[c] = x + base.displacement.row(node).transpose();
    if (base.in_contact[static_cast<std::size_t>(node)]) active.push_back(static_cast<int>(c));
  }
  const double patch_size =
      internal::patch_extent(positions, active, base.patch.pressure_center, s.length_scale);

  // slip directions of the candidates for the current COR / direction (the shared fixed point,
  // friction_coupled_internal.hpp)
  double delta = base.approach;
  internal::SlipIteration iteration(sliding, m, plane.point, patch_size,
                                    base.patch.pressure_center, delta);
  std::vector<Vec3> vhat(nc);
  for (std::size_t c = 0; c < nc; ++c) vhat[c] = iteration.slip(positions[c]);

  PlaneContactResult& result = out.contact;
  Eigen::VectorXd lambda_active;
  std::vector<int> solved_set;
  Eigen::VectorXd f_free = Eigen::VectorXd::Zero(s.num_free);
  Eigen::VectorXd u_free = Eigen::VectorXd::Zero(s.num_free);  // K_ff⁻¹ f_free of the last update
  bool inner_ok_at_end = false;  // u_free belongs to the final f_free
  bool settled = false;
  SolveStatus status = SolveStatus::kConverged;
  for (out.updates = 1; out.updates <= sliding.max_updates; ++out.updates) {
    // the active set on G̃ (unsymmetric) with the current slip directions
    std::set<std::vector<int>> seen;
    bool cautious = false;
    bool inner_converged = false;
    inner_ok_at_end = false;
    for (int it = 1; it <= options.max_iterations; ++it) {
      ++result.iterations;
      std::vector<int> nodes;
      for (int c : active) nodes.push_back(s.candidates[static_cast<std::size_t>(c)]);
      s.ensure_unit_loads(nodes, &result.linear_solves);
      const auto na = static_cast<Eigen::Index>(active.size());
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(na + 1, na + 1);
      Eigen::VectorXd rhs(na + 1);
      // G̃_ab = mᵀ K⁻¹_ab w_b: the normal gap of active node a under the load w_b = m − μ v̂_b
      for (Eigen::Index b = 0; b < na; ++b) {
        const auto cb = static_cast<std::size_t>(active[static_cast<std::size_t>(b)]);
        const Vec3 w = m - mu * vhat[cb];
        for (Eigen::Index a = 0; a < na; ++a) {
          M(a, b) = m.dot(s.unit_flexibility(nodes[static_cast<std::size_t>(a)],
                                             nodes[static_cast<std::size_t>(b)]) *
                          w);
        }
        M(b, na) = -1.0;
        M(na, b) = 1.0;
        rhs(b) = -d(active[static_cast<std::size_t>(b)]);
      }
      rhs(na) = F;
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
      const Eigen::VectorXd x = lu.solve(rhs);
      if (!x.allFinite() || (M * x - rhs).norm() > 1e-8 * (rhs.norm() + 1e-300)) {
        status = SolveStatus::kSingularContact;
        break;
      }
      lambda_active = x.head(na);
      solved_set = active;
      delta = x(na);
      // every candidate's normal gap under the loads λ_b w_b: one backward half solve
      PointMatrix loads(na, 3);
      for (Eigen::Index b = 0; b < na; ++b) {
        const auto cb = static_cast<std::size_t>(active[static_cast<std::size_t>(b)]);
        loads.row(b) = (lambda_active(b) * (m - mu * vhat[cb])).transpose();
      }
      const Eigen::VectorXd u = s.candidate_displacement(nodes, loads, &result.linear_solves);
      Eigen::VectorXd g = (d.array() - delta).matrix();
      for (std::size_t i = 0; i < nc; ++i) {
        g(static_cast<Eigen::Index>(i)) += m.dot(u.segment<3>(3 * static_cast<Eigen::Index>(i)));
      }
      const double gap_tol = 1e-10 * std::max(std::abs(delta), 1e-9 * s.length_scale);
      std::vector<int> next = next_active_set(active, lambda_active, g, gap_tol, cautious);
      if (next == active) {
        inner_converged = true;
        break;
      }
      if (next.empty()) next.push_back(active.front());
      if (!seen.insert(active).second) cautious = true;
      active.swap(next);
    }
    if (status != SolveStatus::kConverged) break;
    if (!inner_converged) {
      status = SolveStatus::kMaxIterations;
      break;
    }
    // displacement under the contact and friction loads; new positions, COR and slips
    f_free.setZero();
    for (std::size_t b = 0; b < solved_set.size(); ++b) {
      const auto c = static_cast<std::size_t>(solved_set[b]);
      const Vec3 load = lambda_active(static_cast<Eigen::Index>(b)) * (m - mu * vhat[c]);
      for (int k = 0; k < 3; ++k) {
        const int fi = s.free_index[static_cast<std::size_t>(3 * s.candidates[c] + k)];
        if (fi >= 0) f_free(fi) += load(k);
      }
    }
    u_free = s.cholesky.solve(f_free);
    ++result.linear_solves;
    inner_ok_at_end = true;
    for (std::size_t c = 0; c < nc; ++c) {
      const int node = s.candidates[c];
      Vec3 u = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        const int fi = s.free_index[static_cast<std::size_t>(3 * node + k)];
        if (fi >= 0) u(k) = u_free(fi);
      }
      positions[c] = s.mesh.nodes().row(node).transpose() + u;
    }
    // the COR at the COP of these tractions (or pinned to a sticking node, see SlipIteration)
    const double center_change =
        iteration.update_center(positions, solved_set, lambda_active, delta);
    out.center_residual = iteration.center_residual();
    out.slip_change = 0.0;
    std::vector<char> in_solved(nc, 0);
    for (int c : solved_set) in_solved[static_cast<std::size_t>(c)] = 1;
    for (std::size_t c = 0; c < nc; ++c) {
      const Vec3 v = iteration.slip(positions[c]);
      if (in_solved[c]) {
        const double change = (v - vhat[c]).norm();  // ≈ the angle for unit vectors
        out.slip_change = std::max(out.slip_change, change);
      }
      vhat[c] = v;
    }
    iteration.record_slip_change(out.slip_change);
    if (iteration.settled(out.slip_change, center_change)) {
      settled = true;
      break;
    }
  }
  if (out.updates > sliding.max_updates) out.updates = sliding.max_updates;
  if (status == SolveStatus::kConverged && !settled) status = SolveStatus::kMaxIterations;

  // the final state, with the loads the last λ were solved for (v̂ of that solve = the settled
  // directions when converged)
  result.status = status;
  result.approach = delta;
  result.traction.setZero();
  result.displacement.setZero();
  std::fill(result.in_contact.begin(), result.in_contact.end(), 0);
  result.patch = ContactPatch{};
  if (solved_set.empty()) return out;
  if (!inner_ok_at_end) {  // the last update stopped before its displacement solve
    u_free = s.cholesky.solve(f_free);
    ++result.linear_solves;
  }
  s.set_plane_state(u_free, m, plane.point, delta, &result);
  for (std::size_t b = 0; b < solved_set.size(); ++b) {
    const int node = s.candidates[static_cast<std::size_t>(solved_set[b])];
    result.traction(node) = lambda_active(static_cast<Eigen::Index>(b));
    result.in_contact[static_cast<std::size_t>(node)] = 1;
  }
  s.set_residuals(f_free, F, delta, &result);
  if (status == SolveStatus::kConverged) {
    internal::measure_patch(s.mesh, s.K, m, plane.point, mu, F, &result);
    const Vec3& cop = result.patch.pressure_center;
    out.pressure_center_shift = (cop - base.patch.pressure_center).norm();
    out.center_of_rotation = iteration.center();
    if (iteration.pinned() >= 0)
      out.sticking_node = s.candidates[static_cast<std::size_t>(iteration.pinned())];
    for (std::size_t b = 0; b < solved_set.size(); ++b) {
      const auto c = static_cast<std::size_t>(solved_set[b]);
      const int node = s.candidates[c];
      // the slip the last λ were solved for (recompute from the final positions: settled)
      out.slip_direction.row(node) = vhat[c].transpose();
      internal::add_friction(positions[c], vhat[c], lambda_active(static_cast<Eigen::Index>(b)),
                             mu, n, cop, &out.force, &out.torque);
    }
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

double friction_coupled_force_balance(const LinearContactSolver& solver,
                                      const FrictionCoupledResult& result, const Vec3& plane_normal,
                                      double mu) {
  const Eigen::VectorXd u = internal::coupled_displacement(solver.mesh(), result);
  // R = (K u) at the fixed nodes
  return internal::coupled_force_balance(solver.mesh(), result, plane_normal.normalized(), mu,
                                         solver.stiffness() * u);
}

}  // namespace softgrasp::fem
