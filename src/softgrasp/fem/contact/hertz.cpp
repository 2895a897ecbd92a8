#include "softgrasp/fem/contact/hertz.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"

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

HertzEllipticalContact hertz_elliptical(double radius_1, double radius_2, double youngs_modulus,
                                        double poissons_ratio, double force) {
  for (const double r : {radius_1, radius_2}) {
    if (!std::isfinite(r) || !(r > 0.0)) {
      throw InvalidInput(fmt::format(
          "hertz_elliptical: radii must be > 0 (m), got R1 = {}, R2 = {}", radius_1, radius_2));
    }
  }
  if (!std::isfinite(force) || force < 0.0) {
    throw InvalidInput(fmt::format("hertz_elliptical: force must be >= 0 (N), got {}", force));
  }
  const ElasticMaterial material{youngs_modulus, poissons_ratio};
  validate(material, "hertz_elliptical");
  const double e_star = material.plane_strain_modulus();
  HertzEllipticalContact h;
  // the larger radius has the smaller curvature coefficient A and the longer semi-axis
  const double r_major = std::max(radius_1, radius_2);
  const double r_minor = std::min(radius_1, radius_2);
  const double ratio = r_major / r_minor;  // B/A ≥ 1
  double a_major = 0.0;
  double a_minor = 0.0;
  if (ratio < 1.0 + 1e-9) {
    const HertzContact c = hertz_sphere_on_plane(r_major, youngs_modulus, poissons_ratio, force);
    a_major = a_minor = c.contact_radius;
    h.approach = c.approach;
  } else {
    // B/A as a function of e² increases from 1 (e → 0) to ∞ (e → 1): bisect on e²
    auto ratio_of = [](double e2) {
      const double k = std::sqrt(e2);
      const double K = std::comp_ellint_1(k);
      const double E = std::comp_ellint_2(k);
      return (E / (1.0 - e2) - K) / (K - E);
    };
    double lo = 0.0;
    double hi = 1.0;
    for (int i = 0; i < 200 && hi - lo > 1e-16; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ratio_of(mid) < ratio ? lo : hi) = mid;
    }
    const double e2 = 0.5 * (lo + hi);
    const double k = std::sqrt(e2);
    const double K = std::comp_ellint_1(k);
    const double E = std::comp_ellint_2(k);
    const double A = 1.0 / (2.0 * r_major);
    a_major = std::cbrt(3.0 * force * (K - E) / (2.0 * std::numbers::pi * A * e_star * e2));
    a_minor = a_major * std::sqrt(1.0 - e2);
    h.eccentricity = k;
    const double p0 =
        a_major > 0.0 ? 3.0 * force / (2.0 * std::numbers::pi * a_major * a_minor) : 0.0;
    h.approach = p0 * a_minor * K / e_star;
  }
  h.semi_axis_1 = radius_1 >= radius_2 ? a_major : a_minor;
  h.semi_axis_2 = radius_1 >= radius_2 ? a_minor : a_major;
  h.equivalent_radius = std::sqrt(a_major * a_minor);
  h.peak_pressure =
      a_major > 0.0 ? 3.0 * force / (2.0 * std::numbers::pi * a_major * a_minor) : 0.0;
  return h;
}

}  // namespace softgrasp::fem
