#pragma once
/// @file
/// Point contact with friction (PCWF): the Coulomb cone of paper eq. (1)-(2), linearised.

#include "softgrasp/contact/contact_frame.hpp"
#include "softgrasp/contact/linearization.hpp"
#include "softgrasp/core/types.hpp"

namespace softgrasp {

/// Default number of cone edges (GraspIt! and Dex-Net use 8).
inline constexpr int kDefaultConeEdges = 8;

/// Contact forces on the edges of the linearised friction cone f_x² + f_y² ≤ μ² f_n² with unit
/// normal force: row k is n + s μ (cos θ_k t1 + sin θ_k t2), θ_k = 2πk/m, where s = 1 for an
/// inscribed polygon and s = 1/cos(π/m) for a circumscribed one. Returns #m by 3 (N).
/// Throws InvalidInput when μ is negative or not finite, or m < 3.
PointMatrix friction_cone_edges(const ContactFrame& frame, double mu, int edges,
                                Linearization linearization);

}  // namespace softgrasp
