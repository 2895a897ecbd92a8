#include "softgrasp/fem/tissue/pressure_profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

const char* to_string(PressureShape shape) {
  return shape == PressureShape::kHertz ? "hertz" : "paraboloid";
}

double ring_average(PressureShape shape, double r0, double r1, double a) {
  SOFTGRASP_CHECK(r1 > r0 && r0 >= 0.0 && a > 0.0, "ring_average: bad ring");
  const double area = r1 * r1 - r0 * r0;  // over π
  const double c0 = std::min(r0, a);
  const double c1 = std::min(r1, a);
  if (c1 <= c0) return 0.0;
  const double s0 = 1.0 - c0 * c0 / (a * a);
  const double s1 = 1.0 - c1 * c1 / (a * a);
  if (shape == PressureShape::kParaboloid) {
    // ∫ (1 − r²/a²) 2r dr = a² (s0² − s1²) / 2
    return a * a * (s0 * s0 - s1 * s1) / 2.0 / area;
  }
  // ∫ √(1 − r²/a²) 2r dr = (2/3) a² (s0^{3/2} − s1^{3/2})
  return 2.0 / 3.0 * a * a * (std::pow(s0, 1.5) - std::pow(s1, 1.5)) / area;
}

double cumulative_fraction(PressureShape shape, double r, double a) {
  if (r >= a) return 1.0;
  const double s = 1.0 - r * r / (a * a);
  return shape == PressureShape::kParaboloid ? 1.0 - s * s : 1.0 - std::pow(s, 1.5);
}

namespace {

struct Cumulative {
  std::vector<double> r;  // sorted node radii
  std::vector<double> c;  // (Σ_{j<i} f_j + f_i/2) / F
};

double cumulative_residual(PressureShape shape, const Cumulative& cum, double a) {
  double r2 = 0.0;
  for (std::size_t i = 0; i < cum.r.size(); ++i) {
    const double d = cum.c[i] - cumulative_fraction(shape, cum.r[i], a);
    r2 += d * d;
  }
  return std::sqrt(r2 / static_cast<double>(cum.r.size()));
}

// Golden-section search of a in [lo, hi] for the smallest cumulative residual.
PressureShapeFit fit_shape(PressureShape shape, const Cumulative& cum, const PressureProfile& p,
                           double total, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = lo;
  double b = hi;
  double c = b - g * (b - a);
  double d = a + g * (b - a);
  double fc = cumulative_residual(shape, cum, c);
  double fd = cumulative_residual(shape, cum, d);
  // 60 golden steps shrink the bracket by 0.618^60 ≈ 3e-13: a to round-off
  for (int it = 0; it < 60; ++it) {
    if (fc <= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = cumulative_residual(shape, cum, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = cumulative_residual(shape, cum, d);
    }
  }
  PressureShapeFit fit;
  fit.shape = shape;
  fit.contact_radius = fc <= fd ? c : d;
  fit.residual = std::min(fc, fd);
  const double area = std::numbers::pi * fit.contact_radius * fit.contact_radius;
  fit.peak_pressure = shape == PressureShape::kParaboloid ? 2.0 * total / area
                                                          : 1.5 * total / area;
  for (std::size_t k = 0; k < p.ring_inner.size(); ++k) {
    fit.ring_model.push_back(fit.peak_pressure * ring_average(shape, p.ring_inner[k],
                                                              p.ring_outer[k],
                                                              fit.contact_radius));
  }
  return fit;
}

}  // namespace

PressureProfile compute_pressure_profile(const std::vector<double>& radius,
                                         const std::vector<double>& force, double outer_radius,
                                         int rings) {
  if (radius.size() != force.size()) {
    throw InvalidInput(fmt::format("pressure profile: {} radii but {} forces", radius.size(),
                                   force.size()));
  }
  if (!(outer_radius > 0.0) || !std::isfinite(outer_radius)) {
    throw InvalidInput(
        fmt::format("pressure profile: outer_radius must be finite and > 0, got {}", outer_radius));
  }
  if (rings < 2) {
    throw InvalidInput(fmt::format("pressure profile: rings must be >= 2, got {}", rings));
  }
  PressureProfile p;
  p.ring_inner.resize(static_cast<std::size_t>(rings));
  p.ring_outer.resize(static_cast<std::size_t>(rings));
  p.ring_pressure.assign(static_cast<std::size_t>(rings), 0.0);
  const double w = outer_radius / rings;
  for (int k = 0; k < rings; ++k) {
    p.ring_inner[static_cast<std::size_t>(k)] = k * w;
    p.ring_outer[static_cast<std::size_t>(k)] = (k + 1) * w;
  }
  double total = 0.0;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    if (!(radius[i] >= 0.0) || !std::isfinite(radius[i])) {
      throw InvalidInput(fmt::format("pressure profile: radius[{}] must be finite and >= 0, got {}",
                                     i, radius[i]));
    }
    if (!(force[i] >= 0.0) || !std::isfinite(force[i])) {
      throw InvalidInput(fmt::format("pressure profile: force[{}] must be finite and >= 0, got {}",
                                     i, force[i]));
    }
    const int k = std::min(rings - 1, static_cast<int>(radius[i] / w));
    p.ring_pressure[static_cast<std::size_t>(k)] += force[i];
    total += force[i];
  }
  if (!(total > 0.0)) {
    throw InvalidInput("pressure profile: no contact force (every force is 0)");
  }
  for (std::size_t k = 0; k < p.ring_pressure.size(); ++k) {
    p.ring_pressure[k] /= std::numbers::pi * (p.ring_outer[k] * p.ring_outer[k] -
                                              p.ring_inner[k] * p.ring_inner[k]);
  }
  // the cumulative force distribution over the sorted radii
  std::vector<std::size_t> order(radius.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&radius](std::size_t x, std::size_t y) { return radius[x] < radius[y]; });
  Cumulative cum;
  double below = 0.0;
  for (std::size_t i : order) {
    cum.r.push_back(radius[i]);
    cum.c.push_back((below + 0.5 * force[i]) / total);
    below += force[i];
  }
  p.paraboloid = fit_shape(PressureShape::kParaboloid, cum, p, total, 0.5 * outer_radius,
                           1.5 * outer_radius);
  p.hertz = fit_shape(PressureShape::kHertz, cum, p, total, 0.5 * outer_radius, 1.5 * outer_radius);
  p.better = p.hertz.residual < p.paraboloid.residual ? PressureShape::kHertz
                                                      : PressureShape::kParaboloid;
  return p;
}

}  // namespace softgrasp::fem
