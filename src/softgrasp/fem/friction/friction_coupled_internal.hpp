#pragma once
// Private: the slip-direction / centre-of-rotation fixed point of the friction-coupled solves,
// shared by LinearContactSolver's (friction_coupled.cpp) and the Newton one
// (friction_coupled_newton.cpp). Positions are indexed by whatever the caller uses (candidate
// index, node id); a "solved set" lists the indices that carry λ, with λ_b = lambda(b) for
// solved[b]. The rigid body is a plane (both solvers) or a curved RigidSurface (the Newton
// solver): on a curved body each node's slip lies in its own tangent plane.

#include <fmt/format.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem::internal {

// The λ-weighted mean Σλ_b x_b / Σλ_b of the solved set's positions (not yet on the surface);
// empty when Σλ_b is not > 0 (an empty solved set included) or the mean is not finite: then the
// pressure has no centre. Both callers solve at a prescribed F = Σλ > 0 (a prescribed approach is
// refused), so this is a guard, and update_center turns it into an unsettled fixed point.
inline std::optional<Vec3> pressure_mean(const std::vector<Vec3>& positions,
                                         const std::vector<int>& solved,
                                         const Eigen::VectorXd& lambda) {
  Vec3 c = Vec3::Zero();
  double total = 0.0;
  for (std::size_t b = 0; b < solved.size(); ++b) {
    const double lam = lambda(static_cast<Eigen::Index>(b));
    c += lam * positions[static_cast<std::size_t>(solved[b])];
    total += lam;
  }
  if (!(total > 0.0)) return std::nullopt;
  c /= total;
  if (!c.allFinite()) return std::nullopt;
  return c;
}

// The closest point (and outward normal) of a rigid surface moved by δ d to x, as the patch
// measures see it (contact_patch_internal.hpp, displaced_surface_geometry).
inline SurfacePoint displaced_surface_point(const RigidSurface& body, const Vec3& d, double delta,
                                            const Vec3& x) {
  SurfacePoint sp = closest_surface_point(body, x - delta * d, d);
  sp.point += delta * d;
  return sp;
}

// The fixed point's state: the sliding motion, the COR (with the sticking-node pin) and the
// regularisation length ε = regularization × patch size (see SlidingFriction).
//
// On a curved body (the second constructor) the positions' surface points are the closest
// points of the body moved by δ d; the rotation is about n_c, the normal into the object at the
// COR's closest surface point (the COR lies on the displaced surface), and a node's slip is the
// rigid motion's velocity at its deformed position projected on its own tangent plane (normal
// m_i at its closest surface point), regularised with its tangential length as on the plane.
class SlipIteration {
 public:
  // m: the plane's unit outward normal; patch_size: the frictionless patch's extent from its
  // COP (m, > 0); the COR starts at `frictionless_cop` (COR at the COP) or at the given COR.
  SlipIteration(const SlidingFriction& sliding, const Vec3& m, const Vec3& plane_point,
                double patch_size, const Vec3& frictionless_cop, double delta)
      : sliding_(sliding), m_(m), n_(-m), plane_point_(plane_point), patch_size_(patch_size) {
    if (rotation()) {
      cor_ = sliding.center_at_pressure_center
                 ? frictionless_cop
                 : project_on_plane(sliding.center_of_rotation, delta);
    }
  }

  // A curved rigid body (validated) moved by δ d (d unit) toward the finger; the COR starts at
  // `frictionless_cop` (on the displaced surface) or at the given COR's closest surface point.
  SlipIteration(const SlidingFriction& sliding, const RigidSurface& body, const Vec3& d,
                double patch_size, const Vec3& frictionless_cop, double delta)
      : sliding_(sliding),
        patch_size_(patch_size),
        curved_(true),
        body_(body),
        d_(d),
        delta_(delta) {
    if (rotation()) {
      cor_ = sliding.center_at_pressure_center ? frictionless_cop
                                               : surface_point(sliding.center_of_rotation).point;
      n_ = -surface_point(cor_).normal;
    }
  }

  // The finger's in-plane sliding direction at a deformed position for the current COR;
  // rotation: regularised v/√(|v|² + ε²) (zero at the COR), translation: unit.
  Vec3 slip(const Vec3& position) const {
    if (curved_) return curved_slip(position);
    Vec3 v;
    if (rotation()) {
      const Vec3 r = position - cor_;
      v = n_.cross(r - n_.dot(r) * n_);
    } else {
      v = sliding_.direction - n_.dot(sliding_.direction) * n_;
    }
    if (!rotation()) return v.normalized();
    const double eps = sliding_.regularization * patch_size_;
    return v / std::sqrt(v.squaredNorm() + eps * eps);
  }

  Vec3 project_on_plane(const Vec3& x, double delta) const {
    return Vec3(x - (m_.dot(x - plane_point_) - delta) * m_);
  }

  // The unit normal into the object at x's surface point: −m on a plane; on a curved body
  // −m(x) at x's closest point of the displaced surface (the contact normal at the COP).
  Vec3 normal_into_object(const Vec3& x) const {
    return curved_ ? Vec3(-surface_point(x).normal) : n_;
  }

  // After a solve: moves the COR to the COP of the solved set (or to the pinned node; or keeps
  // the prescribed COR on the displaced plane) and records center_residual. Returns the COR's
  // displacement (m). When some slip flipped in two updates in a row (record_slip_change), the
  // COR ↔ COP map jumps across a node: that node sticks and the COR is pinned to it for good.
  // A solved set without a pressure centre (Σλ ≤ 0, pressure_mean) keeps the COR, sets
  // center_residual to +∞ and returns +∞, so the iteration never settles on it (the callers end
  // with kMaxIterations and that residual, not with a COR at a made-up centre).
  double update_center(const std::vector<Vec3>& positions, const std::vector<int>& solved,
                       const Eigen::VectorXd& lambda, double delta) {
    delta_ = delta;
    const Vec3 previous = cor_;
    if (rotation() && sliding_.center_at_pressure_center) {
      const std::optional<Vec3> mean = pressure_mean(positions, solved, lambda);
      if (!mean) {
        center_residual_ = std::numeric_limits<double>::infinity();
        return std::numeric_limits<double>::infinity();
      }
      const Vec3 cop = on_surface(*mean, delta);
      if (pinned_ < 0 && flips_ >= 2) {
        const Vec3 middle = 0.5 * (cop + cor_);
        double best = std::numeric_limits<double>::infinity();
        for (int c : solved) {
          const double dist = (positions[static_cast<std::size_t>(c)] - middle).norm();
          if (dist < best) {
            best = dist;
            pinned_ = c;
          }
        }
      }
      cor_ = pinned_ >= 0 ? on_surface(positions[static_cast<std::size_t>(pinned_)], delta) : cop;
      center_residual_ = (cop - cor_).norm() / patch_size_;
    } else if (rotation()) {
      cor_ = on_surface(sliding_.center_of_rotation, delta);
    }
    if (curved_ && rotation()) n_ = -surface_point(cor_).normal;
    return (cor_ - previous).norm();
  }

  // The largest change of v̂ over the solved set in this update (rad): counts full flips (> 1).
  void record_slip_change(double change) { flips_ = change > 1.0 ? flips_ + 1 : 0; }

  // Settled when the slips and the COR moved less than the tolerance (COR: × the patch size).
  bool settled(double slip_change, double center_change) const {
    return slip_change <= sliding_.tolerance && center_change <= sliding_.tolerance * patch_size_;
  }

  const Vec3& center() const { return cor_; }
  int pinned() const { return pinned_; }  // index of the sticking node, or −1
  double center_residual() const { return center_residual_; }

 private:
  bool rotation() const { return sliding_.kind == SlidingFriction::Kind::kRotation; }

  // curved: the closest point of the body displaced by the current δ
  SurfacePoint surface_point(const Vec3& x) const {
    return displaced_surface_point(body_, d_, delta_, x);
  }

  // x on the displaced plane or (curved) x's closest point of the displaced body
  Vec3 on_surface(const Vec3& x, double delta) const {
    return curved_ ? surface_point(x).point : project_on_plane(x, delta);
  }

  // curved: the rigid motion's velocity at the position, on the node's own tangent plane
  Vec3 curved_slip(const Vec3& position) const {
    const Vec3 mi = surface_point(position).normal;
    Vec3 v = rotation() ? Vec3(n_.cross(position - cor_)) : sliding_.direction;
    v -= mi.dot(v) * mi;
    if (!rotation()) {
      const double length = v.norm();
      return length > 0.0 ? Vec3(v / length) : Vec3::Zero();
    }
    const double eps = sliding_.regularization * patch_size_;
    const double length2 = v.squaredNorm() + eps * eps;
    return length2 > 0.0 ? Vec3(v / std::sqrt(length2)) : Vec3::Zero();
  }

  SlidingFriction sliding_;
  Vec3 m_ = Vec3::UnitZ();
  Vec3 n_ = -Vec3::UnitZ();  // into the object (REFERENCES §1); curved: at the COR
  Vec3 plane_point_ = Vec3::Zero();
  double patch_size_;
  bool curved_ = false;
  RigidSurface body_;  // curved only
  Vec3 d_ = Vec3::UnitZ();
  double delta_ = 0.0;  // curved: the body's current approach
  Vec3 cor_ = Vec3::Zero();
  int pinned_ = -1;
  int flips_ = 0;  // consecutive updates in which some slip direction flipped
  double center_residual_ = 0.0;
};

// The extent of the frictionless patch from its COP: max |x_b − COP| over `indices`, at least
// 1e-12 × length_scale (m).
inline double patch_extent(const std::vector<Vec3>& positions, const std::vector<int>& indices,
                           const Vec3& cop, double length_scale) {
  double size = 0.0;
  for (int c : indices)
    size = std::max(size, (positions[static_cast<std::size_t>(c)] - cop).norm());
  return std::max(size, 1e-12 * length_scale);
}

// Adds node b's friction on the object, μλ_b v̂_b, to `force` and its moment about n through the
// COP, ((r_b − COP) × f)·n with r_b the position projected on the plane through the COP, to
// `torque`.
inline void add_friction(const Vec3& position, const Vec3& slip, double lambda, double mu,
                         const Vec3& n, const Vec3& cop, Vec3* force, double* torque) {
  const Vec3 f = mu * lambda * slip;
  const Vec3 r = position - n.dot(position - cop) * n;
  *force += f;
  *torque += (r - cop).cross(f).dot(n);
}

// The result's displacement stacked as 3N (DoF 3·node + axis).
// @throws InvalidInput when the result does not belong to `mesh`.
inline Eigen::VectorXd coupled_displacement(const TetMesh& mesh,
                                            const FrictionCoupledResult& result) {
  const Eigen::Index n = mesh.num_nodes();
  if (result.contact.displacement.rows() != n || result.slip_direction.rows() != n ||
      result.contact.traction.size() != n) {
    throw InvalidInput(
        fmt::format("friction_coupled_force_balance: the result has {} nodes, the mesh {}",
                    result.contact.displacement.rows(), n));
  }
  Eigen::VectorXd u(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) u.segment<3>(3 * i) = result.contact.displacement.row(i);
  return u;
}

// The whole finger's balance |Σ R + Σλ_i (m_i − μ v̂_i)| / Σλ, the reaction R at the fixed nodes
// being the internal forces there (3N, evaluated at the result's displacement); m_i =
// normal_of(i), the unit outward normal of the rigid body at node i.
template <class NormalOf>
inline double coupled_force_balance_with(const TetMesh& mesh, const FrictionCoupledResult& result,
                                         NormalOf normal_of, double mu,
                                         const Eigen::VectorXd& internal_force) {
  Vec3 reaction = Vec3::Zero();
  Vec3 load = Vec3::Zero();
  double total = 0.0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    const double lam = result.contact.traction(i);
    load += lam * (normal_of(i) - mu * result.slip_direction.row(i).transpose());
    total += lam;
    if (mesh.is_fixed(static_cast<int>(i))) reaction += internal_force.segment<3>(3 * i);
  }
  return (reaction + load).norm() / std::max(total, 1e-300);
}

// The plane: m_i = m.
inline double coupled_force_balance(const TetMesh& mesh, const FrictionCoupledResult& result,
                                    const Vec3& m, double mu,
                                    const Eigen::VectorXd& internal_force) {
  return coupled_force_balance_with(
      mesh, result, [&m](Eigen::Index) -> const Vec3& { return m; }, mu, internal_force);
}

}  // namespace softgrasp::fem::internal
