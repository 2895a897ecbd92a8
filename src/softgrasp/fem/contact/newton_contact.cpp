#include "softgrasp/fem/contact/newton_contact.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "softgrasp/fem/contact/contact_patch_internal.hpp"
#include "softgrasp/fem/contact/approach_check.hpp"
#include "softgrasp/fem/contact/newton_contact_impl.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/linalg/sparse_cholesky.hpp"

namespace softgrasp::fem {

const char* to_string(ContactMethod method) {
  switch (method) {
    case ContactMethod::kActiveSet:
      return "active_set";
    case ContactMethod::kSmoothed:
      return "smoothed";
  }
  return "unknown";
}

using internal::anp_equivalent;

namespace internal {

void check_newton_options(const NewtonContactOptions& o, Eigen::Index num_nodes) {
  auto check = [](bool ok, const char* field, double value, const char* range) {
    if (!ok) {
      throw InvalidInput(
          fmt::format("NewtonContactOptions.{}: must be {}, got {}", field, range, value));
    }
  };
  if (o.approach) {
    check(std::isfinite(*o.approach), "approach", *o.approach, "finite (m)");
  } else {
    check(std::isfinite(o.normal_force) && o.normal_force > 0.0, "normal_force", o.normal_force,
          "> 0 (N)");
  }
  check(std::isfinite(o.friction_coefficient) && o.friction_coefficient >= 0.0,
        "friction_coefficient", o.friction_coefficient, ">= 0");
  check(std::isfinite(o.smoothing) && o.smoothing > 0.0 && o.smoothing <= 0.1, "smoothing",
        o.smoothing, "in (0, 0.1]");
  check(o.load_steps >= 1, "load_steps", o.load_steps, ">= 1");
  check(o.max_iterations >= 1, "max_iterations", o.max_iterations, ">= 1");
  check(std::isfinite(o.tolerance) && o.tolerance > 0.0 && o.tolerance <= 1e-3, "tolerance",
        o.tolerance, "in (0, 1e-3]");
  const bool has_load = o.external_load.size() > 0;
  if (has_load && (o.external_load.rows() != num_nodes || !o.external_load.allFinite())) {
    throw InvalidInput(fmt::format(
        "NewtonContactOptions.external_load: must be finite with one row per node ({} x 3), got "
        "{} x {}",
        num_nodes, o.external_load.rows(), o.external_load.cols()));
  }
  if (o.warm_start != nullptr) {
    const PlaneContactResult& w = *o.warm_start;
    if (w.status != SolveStatus::kConverged || w.displacement.rows() != num_nodes ||
        w.traction.size() != num_nodes ||
        w.in_contact.size() != static_cast<std::size_t>(num_nodes)) {
      throw InvalidInput(fmt::format(
          "NewtonContactOptions.warm_start: must be a converged solution of this mesh ({} nodes), "
          "got status {} with {} displacement rows",
          num_nodes, to_string(w.status), w.displacement.rows()));
    }
  }
}

}  // namespace internal

NewtonContactSolver::NewtonContactSolver(TetMesh mesh, const ElasticMaterial& material) {
  validate(material, "NewtonContactSolver: material");
  MaterialField field = uniform_material_field(mesh, material);
  impl_ = std::make_unique<Impl>(std::move(mesh), std::move(field));
}

NewtonContactSolver::NewtonContactSolver(TetMesh mesh, MaterialField field) {
  validate(field, mesh, "NewtonContactSolver: material field");
  impl_ = std::make_unique<Impl>(std::move(mesh), std::move(field));
}

NewtonContactSolver::~NewtonContactSolver() = default;
NewtonContactSolver::NewtonContactSolver(NewtonContactSolver&&) noexcept = default;
NewtonContactSolver& NewtonContactSolver::operator=(NewtonContactSolver&&) noexcept = default;
const TetMesh& NewtonContactSolver::mesh() const { return impl_->mesh; }
const ElasticMaterial& NewtonContactSolver::material() const { return impl_->material; }
const MaterialField& NewtonContactSolver::material_field() const { return impl_->field; }

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// The reduced unknowns y of one Newton iteration: 3 per free node, 2 (the plane's tangents) per
// node tied to the plane, and δ last: du = T dy (the tie itself is kept by projection).
struct Reduction {
  Eigen::SparseMatrix<double> T;  // 3N × ny
  Eigen::Index ny = 0;
  Eigen::Index delta_index = 0;
};

Reduction make_reduction(const TetMesh& mesh, const std::vector<char>& tied, const Vec3& m,
                         const Vec3& t1, const Vec3& t2) {
  Reduction r;
  const Eigen::Index n = mesh.num_nodes();
  Triplets trip;
  Eigen::Index next = 0;
  std::vector<Eigen::Index> tied_nodes;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (mesh.is_fixed(static_cast<int>(i))) continue;
    if (tied[static_cast<std::size_t>(i)]) {
      for (int k = 0; k < 3; ++k) {
        trip.emplace_back(3 * i + k, next, t1(k));
        trip.emplace_back(3 * i + k, next + 1, t2(k));
      }
      tied_nodes.push_back(i);
      next += 2;
    } else {
      for (int k = 0; k < 3; ++k) trip.emplace_back(3 * i + k, next + k, 1.0);
      next += 3;
    }
  }
  r.delta_index = next;
  for (Eigen::Index i : tied_nodes) {
    for (int k = 0; k < 3; ++k) trip.emplace_back(3 * i + k, next, m(k));
  }
  r.ny = next + 1;
  r.T.resize(3 * n, r.ny);
  r.T.setFromTriplets(trip.begin(), trip.end());
  return r;
}

// Lower triangle of a symmetric sparse matrix, for the Cholesky.
Eigen::SparseMatrix<double> lower(const Eigen::SparseMatrix<double>& A) {
  return A.triangularView<Eigen::Lower>();
}

}  // namespace

PlaneContactResult NewtonContactSolver::solve(const RigidPlane& plane,
                                              const NewtonContactOptions& o) {
  Impl& s = *impl_;
  const auto t_start = std::chrono::steady_clock::now();
  internal::check_newton_options(o, s.mesh.num_nodes());
  if (!plane.point.allFinite() || !plane.normal.allFinite() || !(plane.normal.norm() > 0.0)) {
    throw InvalidInput(
        "RigidPlane: point and normal must be finite and the normal non-zero; give the plane's "
        "outward normal (from the object toward the finger)");
  }
  const Eigen::Index num_nodes = s.mesh.num_nodes();
  const bool has_load = o.external_load.size() > 0;
  // f_ext as one 3N vector (fixed rows zeroed: they carry reactions, not loads)
  Eigen::VectorXd f_ext = Eigen::VectorXd::Zero(3 * num_nodes);
  if (has_load) {
    for (Eigen::Index i = 0; i < num_nodes; ++i) {
      if (!s.mesh.is_fixed(static_cast<int>(i)))
        f_ext.segment<3>(3 * i) = o.external_load.row(i).transpose();
    }
  }
  const Vec3 m = plane.normal.normalized();
  Vec3 t1;
  Vec3 t2;
  internal::canonical_tangents(-m, &t1, &t2);
  const TetMesh& mesh = s.mesh;
  const Eigen::Index n = mesh.num_nodes();
  const double F_total = o.normal_force;
  const ElementKind element = resolve_element_kind(o.element, s.max_nu);
  const Eigen::SparseMatrix<double>& K = s.stiffness(element);

  // distances d_i = m·(X_i − p) and nodal normal stiffness k_i = mᵀK_ii m
  Eigen::VectorXd d_node(n);
  Eigen::VectorXd k_node(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    d_node(i) = m.dot(mesh.nodes().row(i).transpose() - plane.point);
    k_node(i) = m.dot(Eigen::Matrix3d(K.block(3 * i, 3 * i, 3, 3)) * m);
  }
  double d_min = std::numeric_limits<double>::infinity();
  for (int c : s.candidates) d_min = std::min(d_min, d_node(c));
  // prescribed approach: δ (from `point` along m) past the first touch d_min; the load steps
  // advance the plane from d_min (or a warm start's δ) to it
  const bool prescribed = o.approach.has_value();
  if (prescribed) {
    internal::check_approach_reaches("NewtonContactOptions.approach", *o.approach, d_min,
                                     "plane");
  }
  double delta_start = d_min;

  PlaneContactResult result;
  result.element = element;
  result.warning = locking_warning(element, s.max_nu);
  result.traction = Eigen::VectorXd::Zero(n);
  result.in_contact.assign(static_cast<std::size_t>(n), 0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * n);
  double delta = 0.0;
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(n);  // per node (candidates only)
  std::vector<char> tied(static_cast<std::size_t>(n), 0);
  for (int c : s.candidates) {
    if (d_node(c) <= d_min + 1e-9 * s.length_scale) tied[static_cast<std::size_t>(c)] = 1;
  }
  internal::SparseCholesky cholesky;
  SolveStatus status = SolveStatus::kConverged;
  double force_residual = 0.0;
  const bool smooth = o.method == ContactMethod::kSmoothed;
  // round-off level of the energy: 1e-13 of the shear energy scale μ · volume (the largest μ)
  const double energy_noise = 1e-13 * s.max_mu * mesh.volume();
  // smoothed: ε = (smoothing · ℓ)², ℓ the approach; start from the approach of a point load
  double ell = 0.0;

  // start the neo-Hookean solves from the linear elastic solution of the first load step (the
  // condensed active-set solver: one factorization), which avoids the point load of a
  // one-node active set crushing the elements under it. The ANP solves (linear or not) start from
  // linear tets of the same E* at ν ≤ 0.45, which do not lock: their patch is within a few % of
  // the ANP one, so few active-set updates (each a factorization of the wider ANP tangent) remain
  const bool anp = element == ElementKind::kAveragedNodalPressure;
  const bool warm_started = o.warm_start != nullptr;
  const bool warm = o.material_model == MaterialModel::kNeoHookean || anp || warm_started;
  double F_start = 0.0;  // the load steps go from F_start to F_total
  if (warm_started) {
    const PlaneContactResult& w = *o.warm_start;
    for (Eigen::Index i = 0; i < n; ++i) u.segment<3>(3 * i) = w.displacement.row(i).transpose();
    delta = w.approach;
    delta_start = w.approach;
    for (int c : s.candidates) {
      tied[static_cast<std::size_t>(c)] = w.in_contact[static_cast<std::size_t>(c)];
      lambda(c) = w.traction(c);
      F_start += w.traction(c);
    }
    if (std::find(tied.begin(), tied.end(), 1) == tied.end()) {
      for (int c : s.candidates) {
        if (d_node(c) <= d_min + 1e-9 * s.length_scale) tied[static_cast<std::size_t>(c)] = 1;
      }
    }
  }
  // (a neo-Hookean ANP solve starts from the linear ANP solve: the linear tets' volume changes
  // would give nodal pressures λ ln J̄ far above μ at ν → 0.5 and an indefinite tangent)
  // the first load step: F_total / load_steps, or the approach of the first step
  const double first_approach =
      prescribed ? internal::stepped_approach(d_min, *o.approach, 1, o.load_steps) : 0.0;
  if (warm && !warm_started) {
    PlaneContactResult guess;
    if (anp && o.material_model == MaterialModel::kNeoHookean) {
      NewtonContactOptions lo = o;
      lo.normal_force = F_total / o.load_steps;
      if (prescribed) lo.approach = first_approach;
      lo.material_model = MaterialModel::kLinear;
      lo.method = ContactMethod::kActiveSet;
      lo.load_steps = 1;
      guess = solve(plane, lo);
      result.iterations += guess.iterations;
      result.linear_solves += guess.linear_solves;
    } else {
      std::unique_ptr<LinearContactSolver>& guess_solver = anp ? s.anp_guess : s.linear;
      if (!guess_solver) {
        guess_solver = std::make_unique<LinearContactSolver>(
            s.mesh, anp ? anp_equivalent(s.field, kLockingPoissonsRatio) : s.field);
      }
      PlaneContactOptions lo;
      lo.normal_force = F_total / o.load_steps;
      if (prescribed) lo.approach = first_approach;
      guess = guess_solver->solve(plane, lo);
      result.linear_solves += 1;
    }
    if (guess.status == SolveStatus::kConverged) {
      for (Eigen::Index i = 0; i < n; ++i)
        u.segment<3>(3 * i) = guess.displacement.row(i).transpose();
      delta = guess.approach;
      for (int c : s.candidates) {
        tied[static_cast<std::size_t>(c)] = guess.in_contact[static_cast<std::size_t>(c)];
        lambda(c) = guess.traction(c);
      }
    }
  }

  for (int step = 1; step <= o.load_steps && status == SolveStatus::kConverged; ++step) {
    // prescribed approach: F = 0 drops the −Fδ work term (δ is not an unknown), δ is stepped
    const double F = prescribed ? 0.0 : F_start + (F_total - F_start) * step / o.load_steps;
    if (prescribed)
      delta = internal::stepped_approach(delta_start, *o.approach, step, o.load_steps);
    if (smooth) {
      // eq. (7) at every candidate (newton_contact_impl.hpp), the plane's gap with m·d = 1
      if (step == 1 && !warm) {
        ell = internal::smoothed_cold_start(
            s.candidates, d_node, d_min, k_node, F, o.smoothing,
            prescribed ? std::optional<double>(delta) : std::nullopt, &lambda);
      }
      const internal::SmoothedProblem problem{
          mesh,  s.field,   o.material_model, element,     s.candidates,     k_node,
          f_ext, m,         o.smoothing,      o.tolerance, o.max_iterations, s.length_scale,
          false, prescribed};
      auto gap_of = [&](const Eigen::VectorXd& uu, double dd, int c) {
        internal::SmoothedGap g;
        g.g = m.dot(mesh.nodes().row(c).transpose() + uu.segment<3>(3 * c) - plane.point) - dd;
        g.m = m;
        return g;
      };
      status = internal::smoothed_load_step(problem, gap_of, F, &u, &delta, &lambda, &ell,
                                            &cholesky, &result, &force_residual);
      continue;
    }
    std::set<std::vector<char>> seen;
    bool cautious = false;
    bool converged = false;
    for (int it = 0; it < o.max_iterations; ++it) {
      ++result.iterations;
      // tie the active nodes to the plane
      const Reduction red = make_reduction(mesh, tied, m, t1, t2);
      for (Eigen::Index i = 0; i < n; ++i) {
        if (tied[static_cast<std::size_t>(i)]) {
          u.segment<3>(3 * i) -= (m.dot(u.segment<3>(3 * i)) - (delta - d_node(i))) * m;
        }
      }
      const BodyResponse body =
          compute_body_response(mesh, s.field, o.material_model, element, u, true);
      if (!body.valid) {
        status = SolveStatus::kInvertedElement;
        break;
      }
      Eigen::VectorXd gap(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        gap(i) = m.dot(mesh.nodes().row(i).transpose() + u.segment<3>(3 * i) - plane.point) - delta;
      }
      Eigen::SparseMatrix<double> H = red.T.transpose() * body.tangent * red.T;
      Eigen::VectorXd rhs(red.ny);
      // reactions on the tied nodes, residual of the reduced energy E(u) − Fδ
      rhs = -(red.T.transpose() * (body.force - f_ext));
      rhs(red.delta_index) += F;
      double carried = 0.0;  // Σλ_i
      for (int c : s.candidates) {
        lambda(c) = tied[static_cast<std::size_t>(c)]
                        ? m.dot(body.force.segment<3>(3 * c) - f_ext.segment<3>(3 * c))
                        : 0.0;
        carried += lambda(c);
      }
      // prescribed approach: E(u) on the tied set at the given δ, relative to the force carried
      if (prescribed) internal::pin_unknown(red.delta_index, &H, &rhs);
      force_residual =
          rhs.lpNorm<Eigen::Infinity>() / (prescribed ? internal::force_scale(carried) : F);
      if (force_residual < std::max(o.tolerance, 1e-4)) {
        // equilibrium on this set: update it (primal–dual active set)
        const double gap_tol = 1e-10 * std::max(std::abs(delta), 1e-9 * s.length_scale);
        const internal::TiedSetUpdate update = internal::update_tied_set(
            s.candidates, lambda, [&gap](int c) { return gap(c); }, gap_tol, &cautious, &seen,
            &tied);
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
      // active set: Newton step on E(u) − Fδ with u tied, backtracking line search
      if (!cholesky.factorize(lower(H))) {
        status = SolveStatus::kFactorizationFailed;
        break;
      }
      ++result.linear_solves;
      Eigen::VectorXd dy = cholesky.solve(rhs);
      if (prescribed) dy(red.delta_index) = 0.0;  // exactly: δ is given
      const Eigen::VectorXd du = red.T * dy;
      const double pi0 = body.energy - F * delta - f_ext.dot(u);
      const double slope = -rhs.dot(dy);
      double alpha = 1.0;
      bool accepted = false;
      for (int ls = 0; ls < 30; ++ls, alpha *= 0.5) {
        const BodyResponse trial =
            compute_body_response(mesh, s.field, o.material_model, element, u + alpha * du, false);
        if (!trial.valid) continue;
        const double pi = trial.energy - F * (delta + alpha * dy(red.delta_index)) -
                          f_ext.dot(u + alpha * du);
        if (pi <= pi0 + 1e-4 * alpha * slope + 1e-12 * std::abs(pi0)) {
          accepted = true;
          break;
        }
        // near the solution the energy change drops below the round-off of the energy sum
        // (≈ 1e-16 of Σ μV_e per term, far above F δ · tolerance²: the nearly incompressible
        // ANP solves reach it at residuals ~1e-9); there a decrease of the residual decides
        if (std::abs(pi - pi0) <= energy_noise) {
          Eigen::VectorXd trial_rhs = -(red.T.transpose() * (trial.force - f_ext));
          trial_rhs(red.delta_index) = prescribed ? 0.0 : trial_rhs(red.delta_index) + F;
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
      u += alpha * du;
      delta += alpha * dy(red.delta_index);
    }
    if (status == SolveStatus::kConverged && !converged) status = SolveStatus::kMaxIterations;
  }

  // outputs
  result.status = status;
  result.approach = delta;
  result.residual = force_residual;
  result.equilibrium_residual = force_residual;
  result.displacement.resize(n, 3);
  result.gap.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    result.displacement.row(i) = u.segment<3>(3 * i).transpose();
    result.gap(i) =
        m.dot(mesh.nodes().row(i).transpose() + u.segment<3>(3 * i) - plane.point) - delta;
  }
  internal::set_contact_flags(s.candidates, lambda, k_node, tied, smooth, &result);
  // prescribed approach: the force is the result, F = Σλ_i
  const double F_result = prescribed ? result.traction.sum() : F_total;
  if (status == SolveStatus::kConverged) {
    internal::measure_patch(mesh, s.patch_stiffness(anp), m, plane.point, o.friction_coefficient,
                            F_result, &result);
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace softgrasp::fem
