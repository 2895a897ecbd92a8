#include "softgrasp/fem/hertz.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/linear_elasticity.hpp"

namespace softgrasp::fem {

HertzContact hertz_sphere_on_plane(double radius, double youngs_modulus, double poissons_ratio,
                                   double force) {
  if (!std::isfinite(radius) || !(radius > 0.0)) {
    throw InvalidInput(fmt::format("hertz: radius must be > 0 (m), got {}", radius));
  }
  if (!std::isfinite(force) || force < 0.0) {
    throw InvalidInput(fmt::format("hertz: force must be >= 0 (N), got {}", force));
  }
  const ElasticMaterial material{youngs_modulus, poissons_ratio};
  validate(material, "hertz");
  HertzContact h;
  const double e_star = material.plane_strain_modulus();
  h.contact_radius = std::cbrt(3.0 * force * radius / (4.0 * e_star));
  h.approach = h.contact_radius * h.contact_radius / radius;
  h.peak_pressure =
      h.contact_radius > 0.0
          ? 3.0 * force / (2.0 * std::numbers::pi * h.contact_radius * h.contact_radius)
          : 0.0;
  h.e_z = 3.0 * std::numbers::pi * h.contact_radius / 16.0;
  h.max_torque_per_mu = h.e_z * force;
  return h;
}

}  // namespace softgrasp::fem
