// NewtonContactSolver::solve against a RigidSurface (plane, ball, cylinder): the active set
// inside Newton with the active nodes projected onto the displaced surface and tied to its
// tangent plane, re-linearised every iteration, or the smoothed eq. (7) on the true gaps
// φ(X_i + u_i − δ d) (the load step shared with the plane solve, newton_contact_impl.hpp);
// equations in newton_contact.hpp and docs/fem.md, "Curved rigid bodies in the Newton solver".

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "softgrasp/fem/contact/contact_patch_internal.hpp"
#include "softgrasp/fem/contact/approach_check.hpp"
#include "softgrasp/fem/contact/newton_contact_impl.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/linalg/sparse_cholesky.hpp"

namespace softgrasp::fem {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// The tangent-plane frame of an active node at its projected position.
struct TieFrame {
  Vec3 m = Vec3::UnitZ();  // outward normal ∇φ
  Vec3 t1 = Vec3::UnitX();
  Vec3 t2 = Vec3::UnitY();
  double c = 1.0;          // m·d
  double rho = 0.0;        // distance to the centre (ball) or axis (cylinder); 0 for a plane
  Eigen::Index first = 0;  // reduced index of its two tangential unknowns
};

// ∇²φ at a point of normal m and distance ρ from the centre / axis: (I − m mᵀ)/ρ for a ball,
// (P − m mᵀ)/ρ for a cylinder (P = I − a aᵀ); zero for a plane.
Eigen::Matrix3d distance_hessian(const RigidSurface& surface, const Vec3& m, double rho) {
  if (surface.shape == RigidSurfaceShape::kPlane || !(rho > 0.0)) return Eigen::Matrix3d::Zero();
  Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
  if (surface.shape == RigidSurfaceShape::kCylinder) {
    const Vec3 a = surface.direction.normalized();
    P -= a * a.transpose();
  }
  return (P - m * m.transpose()) / rho;
}

Eigen::SparseMatrix<double> lower(const Eigen::SparseMatrix<double>& A) {
  return A.triangularView<Eigen::Lower>();
}

}  // namespace

PlaneContactResult NewtonContactSolver::solve(const RigidSurface& surface,
                                              const Vec3& approach_direction,
                                              const NewtonContactOptions& o) {
  Impl& s = *impl_;
  const auto t_start = std::chrono::steady_clock::now();
  internal::check_newton_options(o, s.mesh.num_nodes());
  validate(surface, "RigidSurface");
  if (!approach_direction.allFinite() || !(approach_direction.norm() > 0.0)) {
    throw InvalidInput(fmt::format(
        "NewtonContactSolver: approach_direction: must be finite and non-zero, got ({}, {}, {}); "
        "give the direction in which the rigid body moves toward the finger",
        approach_direction.x(), approach_direction.y(), approach_direction.z()));
  }
  const Vec3 d = approach_direction.normalized();

  // a plane is the plane solve: δ d moves it by δ (m·d) along m, and F = Σλ (m·d)
  if (surface.shape == RigidSurfaceShape::kPlane) {
    const Vec3 m = surface.direction.normalized();
    const double c = m.dot(d);
    if (!(c > 0.0)) {
      throw InvalidInput(fmt::format(
          "NewtonContactSolver: approach_direction: must point toward the finger, along the "
          "plane's outward normal (m·d > 0), got m·d = {}",
          c));
    }
    const RigidPlane plane{surface.point, surface.direction};
    PlaneContactResult result;
    if (c == 1.0) {
      result = solve(plane, o);
    } else {
      // (a prescribed δ along d is δ (m·d) along m; the force along d, Σλ (m·d), the result)
      NewtonContactOptions po = o;
      po.normal_force = o.normal_force / c;
      if (o.approach) po.approach = *o.approach * c;
      PlaneContactResult start;
      if (o.warm_start != nullptr) {
        start = *o.warm_start;
        start.approach *= c;
        po.warm_start = &start;
      }
      result = solve(plane, po);
      result.approach = o.approach ? *o.approach : result.approach / c;  // exactly the given δ
      ContactPatch& p = result.patch;
      const double F = o.approach ? result.traction.sum() * c : o.normal_force;
      p.torsional_friction = F > 0.0 ? p.max_torque / F : 0.0;
      p.e_z = o.friction_coefficient > 0.0 && F > 0.0 ? p.max_torque / (o.friction_coefficient * F)
                                                      : 0.0;
    }
    result.contact_normal = PointMatrix(s.mesh.num_nodes(), 3);
    result.contact_normal.rowwise() = m.transpose();
    return result;
  }
  const TetMesh& mesh = s.mesh;
  const Eigen::Index n = mesh.num_nodes();
  const double F_total = o.normal_force;
  const ElementKind element = resolve_element_kind(o.element, s.max_nu);
  const bool anp = element == ElementKind::kAveragedNodalPressure;
  const std::size_t un = static_cast<std::size_t>(n);
  Eigen::VectorXd f_ext = Eigen::VectorXd::Zero(3 * n);
  if (o.external_load.size() > 0) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!mesh.is_fixed(static_cast<int>(i)))
        f_ext.segment<3>(3 * i) = o.external_load.row(i).transpose();
    }
  }
  auto rest = [&](Eigen::Index i) -> Vec3 { return mesh.nodes().row(i).transpose(); };
  auto closest = [&](const Eigen::VectorXd& uu, double dd, Eigen::Index i) {
    return closest_surface_point(surface, rest(i) + uu.segment<3>(3 * i) - dd * d, d);
  };
  // prescribed approach: δ past the first touch; the load steps advance the body from there (or
  // from a warm start's δ) to it
  const bool prescribed = o.approach.has_value();
  const double first_touch =
      prescribed ? internal::first_touch(surface, d, mesh, s.candidates) : 0.0;
  if (prescribed) {
    internal::check_approach_reaches("NewtonContactOptions.approach", *o.approach, first_touch,
                                     to_string(surface.shape));
  }
  double delta_start = first_touch;
  const double first_approach =
      prescribed ? internal::stepped_approach(first_touch, *o.approach, 1, o.load_steps) : 0.0;

  PlaneContactResult result;
  result.element = element;
  result.warning = locking_warning(element, s.max_nu);
  result.traction = Eigen::VectorXd::Zero(n);
  result.in_contact.assign(un, 0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * n);
  double delta = 0.0;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(n);
  std::vector<char> tied(un, 0);
  // start: the candidate(s) closest to the rigid body at rest
  auto tie_closest = [&]() {
    double g_min = std::numeric_limits<double>::infinity();
    for (int c : s.candidates) g_min = std::min(g_min, closest(u, delta, c).signed_distance);
    for (int c : s.candidates) {
      if (closest(u, delta, c).signed_distance <= g_min + 1e-9 * s.length_scale)
        tied[static_cast<std::size_t>(c)] = 1;
    }
  };
  tie_closest();

  // neo-Hookean and ANP solves start from a linear solve of the first load step (as the plane
  // solve: the condensed curved solver, or for neo-Hookean ANP the linear ANP Newton solve)
  const bool warm_started = o.warm_start != nullptr;
  const bool warm = o.material_model == MaterialModel::kNeoHookean || anp || warm_started;
  double F_start = 0.0;
  const PlaneContactResult* start = o.warm_start;
  PlaneContactResult guess;
  if (warm && !warm_started) {
    if (anp && o.material_model == MaterialModel::kNeoHookean) {
      NewtonContactOptions lo = o;
      lo.normal_force = F_total / o.load_steps;
      if (prescribed) lo.approach = first_approach;
      lo.material_model = MaterialModel::kLinear;
      lo.method = ContactMethod::kActiveSet;
      lo.load_steps = 1;
      guess = solve(surface, d, lo);
      result.iterations += guess.iterations;
      result.linear_solves += guess.linear_solves;
    } else {
      std::unique_ptr<LinearContactSolver>& guess_solver = anp ? s.anp_guess : s.linear;
      if (!guess_solver) {
        guess_solver = std::make_unique<LinearContactSolver>(
            s.mesh, anp ? internal::anp_equivalent(s.field, kLockingPoissonsRatio) : s.field);
      }
      SurfaceContactOptions lo;
      lo.normal_force = F_total / o.load_steps;
      if (prescribed) lo.approach = first_approach;
      lo.approach_direction = d;
      guess = guess_solver->solve(surface, lo);
      result.linear_solves += 1;
    }
    if (guess.status == SolveStatus::kConverged) start = &guess;
  }
  if (start != nullptr) {
    for (Eigen::Index i = 0; i < n; ++i)
      u.segment<3>(3 * i) = start->displacement.row(i).transpose();
    delta = start->approach;
    if (warm_started) delta_start = delta;
    std::fill(tied.begin(), tied.end(), 0);
    for (int c : s.candidates) {
      const std::size_t uc = static_cast<std::size_t>(c);
      tied[uc] = start->in_contact[uc];
      lambda(c) = start->traction(c);
      if (warm_started) F_start += lambda(c) * closest(u, delta, c).normal.dot(d);
    }
    if (std::find(tied.begin(), tied.end(), 1) == tied.end()) tie_closest();
  }

  // project the tied nodes onto the displaced surface (exact closest-point projection)
  auto project = [&](Eigen::VectorXd& uu, double dd) {
    for (int c : s.candidates) {
      if (!tied[static_cast<std::size_t>(c)]) continue;
      const SurfacePoint sp = closest(uu, dd, c);
      uu.segment<3>(3 * c) -= sp.signed_distance * sp.normal;
    }
  };

  internal::SparseCholesky cholesky;
  SolveStatus status = SolveStatus::kConverged;
  double force_residual = 0.0;
  const double energy_noise = 1e-13 * s.max_mu * mesh.volume();
  std::vector<TieFrame> frame(un);

  // smoothed: eq. (7) on the true gap g_i = φ(y_i) with λ̃_i = λ_i / k_i, k_i = m⁰_iᵀK_ii m⁰_i
  // at the rest closest point's normal m⁰_i (fixed for the solve, so w depends on (g, λ) only)
  const bool smooth = o.method == ContactMethod::kSmoothed;
  Eigen::VectorXd k_node = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd rest_gap = Eigen::VectorXd::Zero(n);
  double g_min = std::numeric_limits<double>::infinity();
  double ell = 0.0;  // ε = (smoothing · ℓ)²
  if (smooth) {
    const Eigen::SparseMatrix<double>& K = s.stiffness(element);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3 * n);
    for (int c : s.candidates) {
      const SurfacePoint sp = closest(zero, 0.0, c);
      k_node(c) = sp.normal.dot(Eigen::Matrix3d(K.block(3 * c, 3 * c, 3, 3)) * sp.normal);
      rest_gap(c) = sp.signed_distance;
      g_min = std::min(g_min, rest_gap(c));
    }
  }
  const internal::SmoothedProblem problem{
      mesh, s.field,     o.material_model, element,          s.candidates,   k_node, f_ext,
      d,    o.smoothing, o.tolerance,      o.max_iterations, s.length_scale, true,   prescribed};
  auto gap_of = [&](const Eigen::VectorXd& uu, double dd, int c) {
    const SurfacePoint sp = closest(uu, dd, c);
    internal::SmoothedGap g;
    g.g = sp.signed_distance;
    g.m = sp.normal;
    g.md = sp.normal.dot(d);
    g.hessian = distance_hessian(surface, sp.normal, sp.signed_distance + surface.radius);
    return g;
  };

  for (int step = 1; step <= o.load_steps && status == SolveStatus::kConverged; ++step) {
    // prescribed approach: F = 0 drops the −Fδ work term (δ is not an unknown), δ is stepped
    const double F = prescribed ? 0.0 : F_start + (F_total - F_start) * step / o.load_steps;
    if (prescribed)
      delta = internal::stepped_approach(delta_start, *o.approach, step, o.load_steps);
    if (smooth) {
      if (step == 1 && !warm) {
        ell = internal::smoothed_cold_start(
            s.candidates, rest_gap, g_min, k_node, F, o.smoothing,
            prescribed ? std::optional<double>(delta) : std::nullopt, &lambda);
      }
      const int before = result.iterations;
      status = internal::smoothed_load_step(problem, gap_of, F, &u, &delta, &lambda, &ell,
                                            &cholesky, &result, &force_residual);
      result.linearizations += result.iterations - before;  // each re-linearises φ
      continue;
    }
    std::set<std::vector<char>> seen;
    bool cautious = false;
    bool converged = false;
    for (int it = 0; it < o.max_iterations; ++it) {
      ++result.iterations;
      ++result.linearizations;
      project(u, delta);
      // the reduction u = u⁰ + T y: 3 unknowns per free node, (t1_i, t2_i) per tied node, δ last
      // with the column (m_i·d) m_i at tied nodes (their linearised gap stays zero)
      Triplets trip;
      Eigen::Index next = 0;
      for (Eigen::Index i = 0; i < n; ++i) {
        const std::size_t ui = static_cast<std::size_t>(i);
        if (mesh.is_fixed(static_cast<int>(i))) continue;
        if (tied[ui]) {
          const SurfacePoint sp = closest(u, delta, i);
          TieFrame& f = frame[ui];
          f.m = sp.normal;
          internal::canonical_tangents(-f.m, &f.t1, &f.t2);
          f.c = f.m.dot(d);
          f.rho = sp.signed_distance + surface.radius;
          f.first = next;
          for (int k = 0; k < 3; ++k) {
            trip.emplace_back(3 * i + k, next, f.t1(k));
            trip.emplace_back(3 * i + k, next + 1, f.t2(k));
          }
          next += 2;
        } else {
          for (int k = 0; k < 3; ++k) trip.emplace_back(3 * i + k, next + k, 1.0);
          next += 3;
        }
      }
      const Eigen::Index D = next;
      const Eigen::Index ny = next + 1;
      for (int c : s.candidates) {
        const TieFrame& f = frame[static_cast<std::size_t>(c)];
        if (!tied[static_cast<std::size_t>(c)]) continue;
        for (int k = 0; k < 3; ++k) trip.emplace_back(3 * c + k, D, f.c * f.m(k));
      }
      Eigen::SparseMatrix<double> T(3 * n, ny);
      T.setFromTriplets(trip.begin(), trip.end());

      const BodyResponse body =
          compute_body_response(mesh, s.field, o.material_model, element, u, true);
      if (!body.valid) {
        status = SolveStatus::kInvertedElement;
        break;
      }
      const Eigen::VectorXd r = body.force - f_ext;
      Eigen::VectorXd rhs = -(T.transpose() * r);
      rhs(D) += F;
      double carried = 0.0;  // Σλ_i (m_i·d)
      for (int c : s.candidates) {
        const std::size_t uc = static_cast<std::size_t>(c);
        lambda(c) = tied[uc] ? frame[uc].m.dot(r.segment<3>(3 * c)) : 0.0;
        if (tied[uc]) carried += lambda(c) * frame[uc].c;
      }
      // prescribed approach: no δ row; the residual relative to the force carried
      if (prescribed) rhs(D) = 0.0;
      force_residual =
          rhs.lpNorm<Eigen::Infinity>() / (prescribed ? internal::force_scale(carried) : F);
      if (force_residual < std::max(o.tolerance, 1e-4)) {
        // equilibrium on this set: update it (primal–dual active set), as the plane solve
        const double gap_tol = 1e-10 * std::max(std::abs(delta), 1e-9 * s.length_scale);
        const internal::TiedSetUpdate update = internal::update_tied_set(
            s.candidates, lambda, [&](int c) { return closest(u, delta, c).signed_distance; },
            gap_tol, &cautious, &seen, &tied);
        if (update == internal::TiedSetUpdate::kUnchanged) {
          if (force_residual < o.tolerance) {
            converged = true;
            break;
          }
        } else if (update == internal::TiedSetUpdate::kEmpty) {
          status = SolveStatus::kSingularContact;
          break;
        } else {
          continue;  // re-tie and re-evaluate without a step
        }
      }
      // the reduced Hessian of the Lagrangian: Tᵀ K_t T − Σ λ_i J_iᵀ ∇²φ_i J_i, J_i = ∂y_i/∂(a, b,
      // δ) = [t1, t2, (m·d) m − d]; the curvature term only near equilibrium (force residual
      // < 1e-2 F), where λ_i are reactions: just after a set change a newly projected node's λ_i
      // is far from its contact force and could make the Hessian indefinite
      Eigen::SparseMatrix<double> H = T.transpose() * body.tangent * T;
      Triplets curvature;
      const bool with_curvature = force_residual < 1e-2;
      for (int c : s.candidates) {
        const std::size_t uc = static_cast<std::size_t>(c);
        if (!tied[uc] || !with_curvature) continue;
        const TieFrame& f = frame[uc];
        const Eigen::Matrix3d Hphi = distance_hessian(surface, f.m, f.rho);
        Eigen::Matrix3d J;
        J.col(0) = f.t1;
        J.col(1) = f.t2;
        J.col(2) = f.c * f.m - d;
        const Eigen::Matrix3d C = -lambda(c) * (J.transpose() * Hphi * J);
        const std::array<Eigen::Index, 3> idx = {f.first, f.first + 1, D};
        const int used = prescribed ? 2 : 3;  // δ fixed: the tangential block only
        for (int a = 0; a < used; ++a) {
          for (int b = 0; b < used; ++b)
            curvature.emplace_back(idx[static_cast<std::size_t>(a)],
                                   idx[static_cast<std::size_t>(b)], C(a, b));
        }
      }
      if (prescribed) internal::pin_unknown(D, &H, &rhs);
      bool factorized = false;
      if (with_curvature) {
        Eigen::SparseMatrix<double> Hc(ny, ny);
        Hc.setFromTriplets(curvature.begin(), curvature.end());
        ++result.linear_solves;
        factorized = cholesky.factorize(lower(Eigen::SparseMatrix<double>(H + Hc)));
      }
      if (!factorized) {
        // no curvature term yet, or it made the matrix indefinite: the Gauss–Newton Hessian
        ++result.linear_solves;
        if (!cholesky.factorize(lower(H))) {
          status = SolveStatus::kFactorizationFailed;
          break;
        }
      }
      Eigen::VectorXd dy = cholesky.solve(rhs);
      if (prescribed) dy(D) = 0.0;  // exactly: δ is given
      const Eigen::VectorXd du = T * dy;
      const double pi0 = body.energy - F * delta - f_ext.dot(u);
      const double slope = -rhs.dot(dy);
      double alpha = 1.0;
      bool accepted = false;
      Eigen::VectorXd u_trial;
      double delta_trial = delta;
      for (int ls = 0; ls < 30; ++ls, alpha *= 0.5) {
        u_trial = u + alpha * du;
        delta_trial = delta + alpha * dy(D);
        project(u_trial, delta_trial);
        const BodyResponse trial =
            compute_body_response(mesh, s.field, o.material_model, element, u_trial, false);
        if (!trial.valid) continue;
        const double pi = trial.energy - F * delta_trial - f_ext.dot(u_trial);
        if (pi <= pi0 + 1e-4 * alpha * slope + 1e-12 * std::abs(pi0)) {
          accepted = true;
          break;
        }
        // energy changes below the round-off of the energy sum: a lower residual decides
        if (std::abs(pi - pi0) <= energy_noise) {
          Eigen::VectorXd trial_rhs = -(T.transpose() * (trial.force - f_ext));
          trial_rhs(D) = prescribed ? 0.0 : trial_rhs(D) + F;
          if (trial_rhs.lpNorm<Eigen::Infinity>() < rhs.lpNorm<Eigen::Infinity>()) {
            accepted = true;
            break;
          }
        }
      }
      if (!accepted) {
        status = SolveStatus::kInvertedElement;
        break;
      }
      u = u_trial;
      delta = delta_trial;
    }
    if (status == SolveStatus::kConverged && !converged) status = SolveStatus::kMaxIterations;
  }

  // outputs: true gaps, force directions at contact nodes (else the closest point's normal)
  result.status = status;
  result.approach = delta;
  result.residual = force_residual;
  result.equilibrium_residual = force_residual;
  result.displacement.resize(n, 3);
  result.gap.resize(n);
  result.contact_normal.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    result.displacement.row(i) = u.segment<3>(3 * i).transpose();
    const SurfacePoint sp = closest(u, delta, i);
    result.gap(i) = sp.signed_distance;
    result.contact_normal.row(i) = sp.normal.transpose();
  }
  internal::set_contact_flags(s.candidates, lambda, k_node, tied, smooth, &result);
  // prescribed approach: the force along d is the result, F = Σλ_i (m_i·d)
  double F_result = F_total;
  if (prescribed) {
    F_result = 0.0;
    for (int c : s.candidates)
      F_result += result.traction(c) * result.contact_normal.row(c).dot(d.transpose());
  }
  if (status == SolveStatus::kConverged) {
    const internal::PatchGeometry geometry =
        internal::displaced_surface_geometry(surface, d, delta, result);
    internal::measure_patch(mesh, s.patch_stiffness(anp), geometry, o.friction_coefficient,
                            F_result, &result);
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace softgrasp::fem
