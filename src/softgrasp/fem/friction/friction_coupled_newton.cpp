#include "softgrasp/fem/friction/friction_coupled_newton.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>
#include <vector>

#include "softgrasp/fem/friction/friction_coupled_internal.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"

namespace softgrasp::fem {

namespace {

// The nodes that carry a contact force (λ > 0: the active set; with the smoothed method every
// candidate, most with a vanishing λ), ascending, and their λ.
void contact_set(const PlaneContactResult& r, std::vector<int>* nodes, Eigen::VectorXd* lambda) {
  nodes->clear();
  for (Eigen::Index i = 0; i < r.traction.size(); ++i) {
    if (r.traction(i) > 0.0) nodes->push_back(static_cast<int>(i));
  }
  lambda->resize(static_cast<Eigen::Index>(nodes->size()));
  for (std::size_t b = 0; b < nodes->size(); ++b)
    (*lambda)(static_cast<Eigen::Index>(b)) = r.traction((*nodes)[b]);
}

// Deformed positions X_i + u_i of every node.
void deformed_positions(const TetMesh& mesh, const PlaneContactResult& r,
                        std::vector<Vec3>* positions) {
  positions->resize(static_cast<std::size_t>(mesh.num_nodes()));
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    (*positions)[static_cast<std::size_t>(i)] =
        mesh.nodes().row(i).transpose() + r.displacement.row(i).transpose();
  }
}

void check_no_external_load(const NewtonContactOptions& options) {
  if (options.external_load.size() > 0) {
    throw InvalidInput(fmt::format(
        "NewtonContactOptions.external_load: must be empty for solve_friction_coupled (it carries "
        "the friction loads), got {} x {}",
        options.external_load.rows(), options.external_load.cols()));
  }
}

// The fixed point iterates at the prescribed force: a prescribed approach is refused, not ignored.
void check_no_approach(const NewtonContactOptions& options) {
  if (options.approach) {
    throw InvalidInput(fmt::format(
        "NewtonContactOptions.approach: the friction-coupled solve takes a prescribed force, got "
        "approach {} m; unset it and give normal_force",
        *options.approach));
  }
}

// The fixed point of both overloads. `solve(o)` solves against the rigid body with options o
// (the frictionless start when o.external_load is empty); `make_iteration(base, patch_size)`
// builds the slip iteration of that body from the frictionless solve `base`.
template <class Solve, class MakeIteration>
FrictionCoupledResult coupled_fixed_point(NewtonContactSolver& solver,
                                          const NewtonContactOptions& options,
                                          const SlidingFriction& sliding, Solve solve,
                                          MakeIteration make_iteration) {
  const auto t0 = std::chrono::steady_clock::now();
  const TetMesh& mesh = solver.mesh();
  const Eigen::Index num_nodes = mesh.num_nodes();
  FrictionCoupledResult out;
  out.contact = solve(options);  // the frictionless start; validates the rest
  out.slip_direction = PointMatrix::Zero(num_nodes, 3);
  if (out.contact.status != SolveStatus::kConverged) return out;
  const PlaneContactResult base = out.contact;
  out.frictionless_max_torque = base.patch.max_torque;
  out.frictionless_contact_radius = base.patch.contact_radius;

  const double mu = options.friction_coefficient;
  const double F = options.normal_force;
  const Vec3 lo = mesh.nodes().colwise().minCoeff().transpose();
  const Vec3 hi = mesh.nodes().colwise().maxCoeff().transpose();

  std::vector<Vec3> positions;  // per node
  deformed_positions(mesh, base, &positions);
  std::vector<int> solved;  // the contact nodes of the last solve and their λ
  Eigen::VectorXd lambda;
  contact_set(base, &solved, &lambda);
  const double patch_size = internal::patch_extent(positions, base.patch.nodes,
                                                   base.patch.pressure_center, (hi - lo).norm());
  internal::SlipIteration iteration = make_iteration(base, patch_size);
  std::vector<Vec3> vhat(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) vhat[i] = iteration.slip(positions[i]);

  // each update: the friction loads of the last solve, held fixed, one warm-started Newton solve
  NewtonContactOptions o = options;
  o.load_steps = 1;  // the start is at the force already
  PlaneContactResult previous = base;
  int iterations = base.iterations;
  int linear_solves = base.linear_solves;
  bool settled = false;
  SolveStatus status = SolveStatus::kConverged;
  PointMatrix load = PointMatrix::Zero(num_nodes, 3);
  for (out.updates = 1; out.updates <= sliding.max_updates; ++out.updates) {
    load.setZero();
    for (std::size_t b = 0; b < solved.size(); ++b) {
      const auto i = static_cast<std::size_t>(solved[b]);
      load.row(solved[b]) = (-mu * lambda(static_cast<Eigen::Index>(b)) * vhat[i]).transpose();
    }
    o.external_load = load;
    o.warm_start = &previous;
    PlaneContactResult current = solve(o);
    iterations += current.iterations;
    linear_solves += current.linear_solves;
    if (current.status != SolveStatus::kConverged) {
      status = current.status;
      previous = std::move(current);
      break;
    }
    // new positions, COR (at the COP, or pinned), slip directions and friction loads
    deformed_positions(mesh, current, &positions);
    contact_set(current, &solved, &lambda);
    const double center_change =
        iteration.update_center(positions, solved, lambda, current.approach);
    out.center_residual = iteration.center_residual();
    out.slip_change = 0.0;
    for (int i : solved) {
      const auto k = static_cast<std::size_t>(i);
      out.slip_change = std::max(out.slip_change, (iteration.slip(positions[k]) - vhat[k]).norm());
    }
    for (std::size_t i = 0; i < positions.size(); ++i) vhat[i] = iteration.slip(positions[i]);
    double load_change = 0.0;
    for (Eigen::Index i = 0; i < num_nodes; ++i) {
      const double lam = std::max(current.traction(i), 0.0);
      const Vec3 now = -mu * lam * vhat[static_cast<std::size_t>(i)];
      load_change =
          std::max(load_change, (now - load.row(i).transpose()).lpNorm<Eigen::Infinity>());
    }
    out.load_change = load_change / F;
    iteration.record_slip_change(out.slip_change);
    previous = std::move(current);
    if (iteration.settled(out.slip_change, center_change) && out.load_change <= options.tolerance) {
      settled = true;
      break;
    }
  }
  if (out.updates > sliding.max_updates) out.updates = sliding.max_updates;
  const bool unsettled = status == SolveStatus::kConverged && !settled;
  if (unsettled) status = SolveStatus::kMaxIterations;

  // the last solve, with the summed effort and the fixed point's status
  out.contact = std::move(previous);
  PlaneContactResult& result = out.contact;
  result.iterations = iterations;
  result.linear_solves = linear_solves;
  result.status = status;
  if (status != SolveStatus::kConverged) {
    result.patch = ContactPatch{};
    if (unsettled) result.residual += out.load_change;  // else: the Newton solve's own
  } else {
    result.residual += out.load_change;
    const Vec3& cop = result.patch.pressure_center;
    // the torque axis: the normal into the object at the COP (on a plane −m)
    const Vec3 n = iteration.normal_into_object(cop);
    out.pressure_center_shift = (cop - base.patch.pressure_center).norm();
    out.center_of_rotation = iteration.center();
    out.sticking_node = iteration.pinned();  // indices are node ids here
    for (std::size_t b = 0; b < solved.size(); ++b) {
      const auto i = static_cast<std::size_t>(solved[b]);
      out.slip_direction.row(solved[b]) = vhat[i].transpose();
      internal::add_friction(positions[i], vhat[i], lambda(static_cast<Eigen::Index>(b)), mu, n,
                             cop, &out.force, &out.torque);
    }
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace

FrictionCoupledResult solve_friction_coupled(NewtonContactSolver& solver, const RigidPlane& plane,
                                             const NewtonContactOptions& options,
                                             const SlidingFriction& sliding) {
  validate(sliding);
  check_no_external_load(options);
  check_no_approach(options);
  const Vec3 m = plane.normal.normalized();
  return coupled_fixed_point(
      solver, options, sliding,
      [&](const NewtonContactOptions& o) { return solver.solve(plane, o); },
      [&](const PlaneContactResult& base, double patch_size) {
        return internal::SlipIteration(sliding, m, plane.point, patch_size,
                                       base.patch.pressure_center, base.approach);
      });
}

FrictionCoupledResult solve_friction_coupled(NewtonContactSolver& solver, const RigidSurface& body,
                                             const Vec3& approach_direction,
                                             const NewtonContactOptions& options,
                                             const SlidingFriction& sliding) {
  validate(sliding);
  check_no_external_load(options);
  check_no_approach(options);
  validate(body, "RigidSurface");
  if (!approach_direction.allFinite() || !(approach_direction.norm() > 0.0)) {
    throw InvalidInput(fmt::format(
        "solve_friction_coupled: approach_direction: must be finite and non-zero, got ({}, {}, "
        "{})",
        approach_direction.x(), approach_direction.y(), approach_direction.z()));
  }
  const Vec3 d = approach_direction.normalized();
  if (body.shape == RigidSurfaceShape::kPlane && body.direction.normalized().dot(d) == 1.0) {
    // the plane overload (NewtonContactSolver::solve delegates the same way): the same doubles
    FrictionCoupledResult out =
        solve_friction_coupled(solver, RigidPlane{body.point, body.direction}, options, sliding);
    out.contact.contact_normal = PointMatrix(solver.mesh().num_nodes(), 3);
    out.contact.contact_normal.rowwise() = body.direction.normalized().transpose();
    return out;
  }
  if (options.method == ContactMethod::kSmoothed) {
    throw InvalidInput(fmt::format(
        "NewtonContactOptions.method: solve_friction_coupled against a {} takes active_set only "
        "(not tested with smoothed), got smoothed",
        to_string(body.shape)));
  }
  if (sliding.kind == SlidingFriction::Kind::kTranslation) {
    const Vec3& t = sliding.direction;
    if ((t - d.dot(t) * d).norm() <= 1e-9 * t.norm()) {
      throw InvalidInput(fmt::format(
          "SlidingFriction.direction: must have a component across the approach direction (the "
          "contact plane), got ({}, {}, {}) along d = ({}, {}, {})",
          t.x(), t.y(), t.z(), d.x(), d.y(), d.z()));
    }
  }
  return coupled_fixed_point(
      solver, options, sliding,
      [&](const NewtonContactOptions& o) { return solver.solve(body, d, o); },
      [&](const PlaneContactResult& base, double patch_size) {
        return internal::SlipIteration(sliding, body, d, patch_size, base.patch.pressure_center,
                                       base.approach);
      });
}

namespace {

// The internal forces f_int(u) of a coupled result's displacement.
// @throws InvalidInput if u inverts a tet.
Eigen::VectorXd coupled_internal_forces(const NewtonContactSolver& solver,
                                        const FrictionCoupledResult& result, MaterialModel model) {
  const TetMesh& mesh = solver.mesh();
  const Eigen::VectorXd u = internal::coupled_displacement(mesh, result);
  const BodyResponse body =
      compute_body_response(mesh, solver.material_field(), model, result.contact.element, u, false);
  if (!body.valid) {
    throw InvalidInput(fmt::format(
        "friction_coupled_force_balance: the displacement inverts tet {}", body.inverted_tet));
  }
  return body.force;
}

}  // namespace

double friction_coupled_force_balance(const NewtonContactSolver& solver,
                                      const FrictionCoupledResult& result, const Vec3& plane_normal,
                                      double mu, MaterialModel model) {
  return internal::coupled_force_balance(solver.mesh(), result, plane_normal.normalized(), mu,
                                         coupled_internal_forces(solver, result, model));
}

double friction_coupled_force_balance(const NewtonContactSolver& solver,
                                      const FrictionCoupledResult& result,
                                      const RigidSurface& surface, const Vec3& approach_direction,
                                      double mu, MaterialModel model) {
  validate(surface, "RigidSurface");
  if (!approach_direction.allFinite() || !(approach_direction.norm() > 0.0)) {
    throw InvalidInput(fmt::format(
        "friction_coupled_force_balance: approach_direction: must be finite and non-zero, got "
        "({}, {}, {})",
        approach_direction.x(), approach_direction.y(), approach_direction.z()));
  }
  const TetMesh& mesh = solver.mesh();
  const Eigen::VectorXd internal_forces = coupled_internal_forces(solver, result, model);
  const Eigen::VectorXd u = internal::coupled_displacement(mesh, result);
  // m_i recomputed from the geometry: the normal at the node's closest point of the body moved
  // by δ d
  const Vec3 d = approach_direction.normalized();
  const double delta = result.contact.approach;
  return internal::coupled_force_balance_with(
      mesh, result,
      [&](Eigen::Index i) {
        const Vec3 x = mesh.nodes().row(i).transpose() + u.segment<3>(3 * i);
        return internal::displaced_surface_point(surface, d, delta, x).normal;
      },
      mu, internal_forces);
}

}  // namespace softgrasp::fem
