#include "softgrasp/studies/mujoco_export.hpp"

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {

double interpolate_torsional_friction(const std::vector<double>& forces,
                                      const std::vector<double>& torsional_friction, double f) {
  if (forces.size() != torsional_friction.size()) {
    throw InvalidInput(fmt::format("interpolate_torsional_friction: {} forces but {} torsional "
                                   "friction values",
                                   forces.size(), torsional_friction.size()));
  }
  for (std::size_t i = 0; i < forces.size(); ++i) {
    if (forces[i] == f) return torsional_friction[i];
  }
  for (std::size_t i = 0; i + 1 < forces.size(); ++i) {
    const double f0 = forces[i];
    const double f1 = forces[i + 1];
    if (f >= f0 && f <= f1 && f1 > f0) {
      const double t = (f - f0) / (f1 - f0);
      return (1.0 - t) * torsional_friction[i] + t * torsional_friction[i + 1];
    }
  }
  throw InvalidInput(fmt::format("interpolate_torsional_friction: no two consecutive forces "
                                 "bracket f = {} N",
                                 f));
}

std::string mujoco_snippet(double mu, double torsional_friction) {
  return fmt::format("<geom condim=\"4\" friction=\"{:.6g} {:.6g} {:g}\"/>", mu,
                     torsional_friction, kMujocoRolling);
}

}  // namespace softgrasp::studies
