#include "softgrasp/fem/friction/friction.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

FrictionSample compute_rotation_friction(const TetMesh& mesh, const PlaneContactResult& result,
                                         const Vec3& center_of_rotation, double mu) {
  if (result.status != SolveStatus::kConverged) {
    throw InvalidInput(fmt::format(
        "compute_rotation_friction: the contact solve did not converge (status {}); friction "
        "needs a valid patch",
        to_string(result.status)));
  }
  if (!std::isfinite(mu) || mu < 0.0) {
    throw InvalidInput(fmt::format("compute_rotation_friction: mu must be >= 0, got {}", mu));
  }
  if (!center_of_rotation.allFinite()) {
    throw InvalidInput("compute_rotation_friction: the centre of rotation must be finite");
  }
  if (result.displacement.rows() != mesh.num_nodes()) {
    throw InvalidInput(
        fmt::format("compute_rotation_friction: the result has {} nodes, the mesh {}",
                    result.displacement.rows(), mesh.num_nodes()));
  }
  const ContactPatch& p = result.patch;
  const Vec3 n = p.tangent1.cross(p.tangent2);
  const Vec3& cop = p.pressure_center;
  FrictionSample out;
  // the COR and the nodes projected on the contact plane through the COP
  const Vec3 c = center_of_rotation - n.dot(center_of_rotation - cop) * n;
  out.center_of_rotation = c;
  const auto projected = [&](int node) {
    const Vec3 x = mesh.nodes().row(node).transpose() + result.displacement.row(node).transpose();
    return Vec3(x - n.dot(x - cop) * n);
  };
  // a node within round-off (1e-12 of the patch size) of the COR counts as on it: a COP computed
  // as Σλr/Σλ misses a central node by ~1e-20 m, which must not give it a random full μλ
  double size = 0.0;
  for (int node : p.nodes) size = std::max(size, (projected(node) - cop).norm());
  const double on_cor = 1e-12 * size;
  for (int node : p.nodes) {
    const Vec3 r = projected(node);
    const Vec3 v = n.cross(r - c);
    const double speed = v.norm();
    if (!(speed > on_cor)) continue;
    const Vec3 f = mu * result.traction(node) * v / speed;
    out.force += f;
    out.torque += (r - cop).cross(f).dot(n);
  }
  out.force_t1 = out.force.dot(p.tangent1);
  out.force_t2 = out.force.dot(p.tangent2);
  return out;
}

std::vector<FrictionSample> sample_limit_surface(const TetMesh& mesh,
                                                 const PlaneContactResult& result,
                                                 const std::vector<Vec3>& centers, double mu) {
  std::vector<FrictionSample> out;
  out.reserve(centers.size());
  for (const Vec3& c : centers) out.push_back(compute_rotation_friction(mesh, result, c, mu));
  return out;
}

std::vector<Vec3> limit_surface_centers(const PlaneContactResult& result, double scale,
                                        const std::vector<double>& distance_factors,
                                        int directions) {
  if (result.status != SolveStatus::kConverged) {
    throw InvalidInput(
        fmt::format("limit_surface_centers: the contact solve did not converge "
                    "(status {})",
                    to_string(result.status)));
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InvalidInput(fmt::format("limit_surface_centers: scale must be > 0 (m), got {}", scale));
  }
  if (directions < 1) {
    throw InvalidInput(
        fmt::format("limit_surface_centers: directions must be >= 1, got {}", directions));
  }
  if (distance_factors.empty()) {
    throw InvalidInput("limit_surface_centers: distance_factors must not be empty");
  }
  const ContactPatch& p = result.patch;
  std::vector<Vec3> out{p.pressure_center};
  for (double factor : distance_factors) {
    if (!(factor > 0.0) || !std::isfinite(factor)) {
      throw InvalidInput(
          fmt::format("limit_surface_centers: distance factors must be > 0, got {}", factor));
    }
    for (int k = 0; k < directions; ++k) {
      const double theta = 2.0 * std::numbers::pi * k / directions;
      out.push_back(p.pressure_center +
                    factor * scale * (std::cos(theta) * p.tangent1 + std::sin(theta) * p.tangent2));
    }
  }
  return out;
}

LimitSurfaceEllipsoid fit_limit_surface(const std::vector<FrictionSample>& samples) {
  if (samples.size() < 6) {
    throw InvalidInput(fmt::format(
        "fit_limit_surface: an ellipsoid needs at least 6 samples, got {}", samples.size()));
  }
  LimitSurfaceEllipsoid e;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const FrictionSample& s = samples[i];
    if (!std::isfinite(s.force_t1) || !std::isfinite(s.force_t2) || !std::isfinite(s.torque)) {
      throw InvalidInput(fmt::format("fit_limit_surface: sample {} is not finite", i));
    }
    e.force_scale = std::max(e.force_scale, std::hypot(s.force_t1, s.force_t2));
    e.torque_scale = std::max(e.torque_scale, std::abs(s.torque));
  }
  if (!(e.force_scale > 0.0) || !(e.torque_scale > 0.0)) {
    throw InvalidInput(
        fmt::format("fit_limit_surface: the samples need non-zero forces and "
                    "torques, got largest |f_t| {} N, |tau| {} N m",
                    e.force_scale, e.torque_scale));
  }
  // x_iᵀ A x_i = 1, unknowns (A11, A22, A33, A12, A13, A23)
  const auto n = static_cast<Eigen::Index>(samples.size());
  Eigen::MatrixXd M(n, 6);
  std::vector<Eigen::Vector3d> x(samples.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    const FrictionSample& s = samples[static_cast<std::size_t>(i)];
    const Eigen::Vector3d v(s.force_t1 / e.force_scale, s.force_t2 / e.force_scale,
                            s.torque / e.torque_scale);
    x[static_cast<std::size_t>(i)] = v;
    M.row(i) << v(0) * v(0), v(1) * v(1), v(2) * v(2), 2 * v(0) * v(1), 2 * v(0) * v(2),
        2 * v(1) * v(2);
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M);
  if (qr.rank() < 6) {
    throw InvalidInput(
        fmt::format("fit_limit_surface: the {} samples determine only {} of the 6 "
                    "ellipsoid coefficients; sample CORs in several directions "
                    "and distances",
                    samples.size(), qr.rank()));
  }
  const Eigen::VectorXd a = qr.solve(Eigen::VectorXd::Ones(n));
  e.shape << a(0), a(3), a(4), a(3), a(1), a(5), a(4), a(5), a(2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(e.shape);
  e.positive_definite = eig.eigenvalues().minCoeff() > 0.0;
  double ss = 0.0;
  for (const Eigen::Vector3d& v : x) {
    const double q = v.dot(e.shape * v);
    const double r = (q > 0.0 ? std::sqrt(q) : 0.0) - 1.0;
    ss += r * r;
    e.max_residual = std::max(e.max_residual, std::abs(r));
  }
  e.rms_residual = std::sqrt(ss / static_cast<double>(x.size()));
  if (e.positive_definite) {
    e.torque_at_zero_force = e.torque_scale / std::sqrt(e.shape(2, 2));
    const Eigen::Vector3d w = e.shape.inverse().col(2);  // A⁻¹ e_τ
    const double norm = std::sqrt(w(2));
    e.max_torque = e.torque_scale * norm;
    e.force_at_max_torque = e.force_scale * w.head<2>() / norm;
  }
  return e;
}

PureTorsion compute_pure_torsion(const TetMesh& mesh, const PlaneContactResult& result, double mu,
                                 int max_iterations, double tolerance) {
  if (max_iterations < 1) {
    throw InvalidInput(
        fmt::format("compute_pure_torsion: max_iterations must be >= 1, got {}", max_iterations));
  }
  if (!(tolerance > 0.0)) {
    throw InvalidInput(
        fmt::format("compute_pure_torsion: tolerance must be > 0, got {}", tolerance));
  }
  const ContactPatch& p = result.patch;
  PureTorsion out;
  out.center_of_rotation = p.pressure_center;
  FrictionSample s = compute_rotation_friction(mesh, result, p.pressure_center, mu);
  const double force_unit = mu * p.normal_force;
  if (!(force_unit > 0.0)) {  // no friction: nothing to balance
    out.converged = true;
    return out;
  }
  // patch size for the difference step
  double size = p.contact_radius;
  for (Eigen::Index i = 0; i < p.hull_world.rows(); ++i) {
    size = std::max(size, (p.hull_world.row(i).transpose() - p.pressure_center).norm());
  }
  if (!(size > 0.0)) size = 1.0;
  const double h = 1e-6 * size;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  // (t1, t2) offset from the COP
  const auto point = [&](const Eigen::Vector2d& q) {
    return Vec3(p.pressure_center + q(0) * p.tangent1 + q(1) * p.tangent2);
  };
  const auto force = [&](const FrictionSample& f) {
    return Eigen::Vector2d(f.force_t1, f.force_t2);
  };
  out.force_residual = force(s).norm() / force_unit;
  while (out.force_residual > tolerance && out.iterations < max_iterations) {
    Eigen::Matrix2d J;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d dq = Eigen::Vector2d::Zero();
      dq(k) = h;
      J.col(k) = (force(compute_rotation_friction(mesh, result, point(c + dq), mu)) -
                  force(compute_rotation_friction(mesh, result, point(c - dq), mu))) /
                 (2.0 * h);
    }
    Eigen::Vector2d step = -J.fullPivLu().solve(force(s));
    if (!step.allFinite()) break;
    // backtrack on |f_t| (the force is only piecewise smooth where the COR crosses a node)
    double t = 1.0;
    FrictionSample trial = compute_rotation_friction(mesh, result, point(c + step), mu);
    while (force(trial).norm() >= force(s).norm() && t > 1e-4) {
      t *= 0.5;
      trial = compute_rotation_friction(mesh, result, point(c + t * step), mu);
    }
    c += t * step;
    s = trial;
    ++out.iterations;
    out.force_residual = force(s).norm() / force_unit;
  }
  out.center_of_rotation = s.center_of_rotation;
  out.torque = s.torque;
  out.converged = out.force_residual <= tolerance;
  return out;
}

}  // namespace softgrasp::fem
