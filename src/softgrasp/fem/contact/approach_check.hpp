#pragma once
// Private: the first touch of a rigid body moved along d and the check that a prescribed approach
// passes it, shared by the condensed curved solve (surface_contact.cpp) and the Newton solves
// (newton_contact.cpp, newton_surface_contact.cpp).

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem::internal {

// min over `nodes` of touch_approach(surface, d, X_node) (m; +∞ when the body reaches none).
inline double first_touch(const RigidSurface& surface, const Vec3& d, const TetMesh& mesh,
                          const std::vector<int>& nodes) {
  double first = std::numeric_limits<double>::infinity();
  for (int node : nodes) {
    first = std::min(first, touch_approach(surface, d, mesh.nodes().row(node).transpose()));
  }
  return first;
}

// @throws InvalidInput "<field>: δ m does not reach the finger: ..." unless approach > first.
inline void check_approach_reaches(const char* field, double approach, double first,
                                   const char* body) {
  if (!(approach > first)) {
    throw InvalidInput(fmt::format(
        "{}: {} m does not reach the finger: the {} must advance more than {} m along the "
        "approach direction (its first touch)",
        field, approach, body, first));
  }
}

}  // namespace softgrasp::fem::internal
