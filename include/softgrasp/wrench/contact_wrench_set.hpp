#pragma once
/// @file
/// The wrench set of one contact with unit normal force (paper §IV-A), w = [f; τ/ρ].

#include "softgrasp/contact/contact.hpp"
#include "softgrasp/contact/friction_cone.hpp"
#include "softgrasp/contact/linearization.hpp"
#include "softgrasp/contact/soft_finger.hpp"
#include "softgrasp/core/types.hpp"

namespace softgrasp {

/// How continuous contact sets are linearised.
struct WrenchSetOptions {
  int cone_edges = kDefaultConeEdges;             ///< PCWF edges m ≥ 3
  int ellipsoid_points = kDefaultEllipsoidPoints; ///< SFC points k (≥ 5; 20 for kGraspIt20)
  EllipsoidPattern ellipsoid_pattern = EllipsoidPattern::kEven;
  Linearization linearization = Linearization::kInscribed;
};

/// The object wrench of a force `force` (N) applied at `point` (m) plus a torque `torsion`
/// (N·m) about the unit axis `axis`: [f; ((p − c) × f + τ axis)/ρ], with c the reference point
/// and ρ > 0 the torque scale (m).
Wrench object_wrench(const Vec3& force, const Vec3& point, double torsion, const Vec3& axis,
                     const Vec3& reference, double torque_scale);

/// #W by 6 wrench set of `contact` with f_n = 1:
///  - PCWF: the m cone edges;
///  - SFC: the k ellipsoid points (force + torsion about n);
///  - finite area: the SFC points at the pressure centre, then one unit normal force at each
///    vertex of the convex patch boundary (§IV-C).
/// Throws InvalidInput for a non-positive or non-finite torque scale or bad options.
WrenchMatrix contact_wrench_set(const Contact& contact, const Vec3& reference, double torque_scale,
                                const WrenchSetOptions& options = {});

}  // namespace softgrasp
