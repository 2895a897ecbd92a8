#include "softgrasp/studies/hertz_reference.hpp"

#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/hertz.hpp"

namespace softgrasp::studies {
namespace {

void require_positive(double value, const char* field) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InvalidInput(fmt::format("{}: must be finite and > 0, got {}", field, value));
  }
}

}  // namespace

double two_body_radius(double finger_radius, fem::RigidSurfaceShape shape, double body_radius) {
  require_positive(finger_radius, "two_body_radius: finger_radius (m)");
  if (shape != fem::RigidSurfaceShape::kPlane) {
    require_positive(body_radius, "two_body_radius: body_radius (m)");
  }
  switch (shape) {
    case fem::RigidSurfaceShape::kPlane:
      return finger_radius;
    case fem::RigidSurfaceShape::kSphere:
      return 1.0 / (1.0 / finger_radius + 1.0 / body_radius);
    case fem::RigidSurfaceShape::kCylinder:
      return std::sqrt(finger_radius / (1.0 / finger_radius + 1.0 / body_radius));
  }
  return finger_radius;
}

double hertz_force_at_approach(double radius, const fem::ElasticMaterial& m, double delta) {
  require_positive(radius, "hertz_force_at_approach: radius (m)");
  fem::validate(m, "hertz_force_at_approach: material");
  require_finite_nonnegative(delta, "hertz_force_at_approach: delta", " (m)");
  return 4.0 / 3.0 * m.plane_strain_modulus() * std::sqrt(radius) * std::pow(delta, 1.5);
}

HertzReference compute_hertz_reference(double finger_radius, fem::RigidSurfaceShape shape,
                                       double body_radius, const fem::ElasticMaterial& material,
                                       double mu, double force) {
  require_finite_nonnegative(mu, "compute_hertz_reference: mu");
  require_positive(finger_radius, "compute_hertz_reference: finger_radius (m)");
  if (shape != fem::RigidSurfaceShape::kPlane) {
    require_positive(body_radius, "compute_hertz_reference: body_radius (m)");
  }
  HertzReference r;
  if (shape == fem::RigidSurfaceShape::kCylinder) {
    // two-body elliptical Hertz: R along the cylinder's axis = the finger's, across = 1/(1/R1 +
    // 1/Rc); a reference only for a finger with one radius (the sphere)
    const double across = 1.0 / (1.0 / finger_radius + 1.0 / body_radius);
    const fem::HertzEllipticalContact h = fem::hertz_elliptical(
        finger_radius, across, material.youngs_modulus, material.poissons_ratio, force);
    r.elliptical = true;
    r.radius_along_axis = finger_radius;
    r.radius_across_axis = across;
    r.semi_axis_1 = h.semi_axis_1;
    r.semi_axis_2 = h.semi_axis_2;
    r.contact_radius = std::sqrt(h.semi_axis_1 * h.semi_axis_2);
    r.approach = h.approach;
    r.peak_pressure = h.peak_pressure;
    return r;
  }
  // two bodies: 1/R = 1/R1 + 1/R2 (REFERENCES §3); a plane has 1/R2 = 0
  r.radius = two_body_radius(finger_radius, shape, body_radius);
  const fem::HertzContact h = fem::hertz_sphere_on_plane(r.radius, material.youngs_modulus,
                                                         material.poissons_ratio, force);
  r.contact_radius = h.contact_radius;
  r.approach = h.approach;
  r.peak_pressure = h.peak_pressure;
  r.max_torque = mu * h.max_torque_per_mu;
  r.e_z = h.e_z;
  return r;
}

}  // namespace softgrasp::studies
