#include "softgrasp/contact/friction_cone.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {

PointMatrix friction_cone_edges(const ContactFrame& frame, double mu, int edges,
                                Linearization linearization) {
  require_finite_nonnegative(mu, "mu");
  if (edges < 3) {
    throw InvalidInput(fmt::format("cone edges: must be at least 3, got {}", edges));
  }
  const double step = 2.0 * std::numbers::pi / edges;
  const double scale =
      linearization == Linearization::kCircumscribed ? 1.0 / std::cos(step / 2.0) : 1.0;
  PointMatrix forces(edges, 3);
  for (int k = 0; k < edges; ++k) {
    forces.row(k) = (frame.normal() + scale * mu * frame.tangent(step * k)).transpose();
  }
  return forces;
}

}  // namespace softgrasp
