#include "softgrasp/wrench/contact_wrench_set.hpp"

#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {

Wrench object_wrench(const Vec3& force, const Vec3& point, double torsion, const Vec3& axis,
                     const Vec3& reference, double torque_scale) {
  Wrench w;
  w.head<3>() = force;
  w.tail<3>() = ((point - reference).cross(force) + torsion * axis) / torque_scale;
  return w;
}

WrenchMatrix contact_wrench_set(const Contact& contact, const Vec3& reference, double torque_scale,
                                const WrenchSetOptions& options) {
  if (!std::isfinite(torque_scale) || !(torque_scale > 0.0)) {
    throw InvalidInput(
        fmt::format("torque_scale: must be finite and > 0 (m), got {}", torque_scale));
  }
  if (!reference.allFinite()) {
    throw InvalidInput(fmt::format("center: must be finite, got [{}, {}, {}]", reference.x(),
                                   reference.y(), reference.z()));
  }
  const ContactFrame& frame = contact.frame();
  const Vec3& n = frame.normal();
  if (contact.model() == ContactModel::kPointWithFriction) {
    const PointMatrix forces =
        friction_cone_edges(frame, contact.mu(), options.cone_edges, options.linearization);
    WrenchMatrix set(forces.rows(), 6);
    for (Eigen::Index i = 0; i < forces.rows(); ++i) {
      set.row(i) = object_wrench(forces.row(i).transpose(), contact.position(), 0.0, n, reference,
                                 torque_scale)
                       .transpose();
    }
    return set;
  }
  const ContactLoadMatrix loads =
      soft_finger_loads(frame, contact.mu(), contact.e_z(), options.ellipsoid_points,
                        options.ellipsoid_pattern, options.linearization);
  const PointMatrix& boundary = contact.boundary();
  WrenchMatrix set(loads.rows() + boundary.rows(), 6);
  for (Eigen::Index i = 0; i < loads.rows(); ++i) {
    set.row(i) = object_wrench(loads.row(i).head<3>().transpose(), contact.position(), loads(i, 3),
                               n, reference, torque_scale)
                     .transpose();
  }
  for (Eigen::Index j = 0; j < boundary.rows(); ++j) {
    set.row(loads.rows() + j) =
        object_wrench(n, boundary.row(j).transpose(), 0.0, n, reference, torque_scale).transpose();
  }
  return set;
}

}  // namespace softgrasp
