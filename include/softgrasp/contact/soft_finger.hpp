#pragma once
/// @file
/// Soft finger contact (SFC): the friction ellipsoid of paper eq. (3),
/// f_x² + f_y² + τ_z²/e_z² ≤ μ² f_n², so τ_z,max = e_z μ f_n with e_z a length (m).

#include <Eigen/Core>

#include "softgrasp/contact/contact_frame.hpp"
#include "softgrasp/contact/linearization.hpp"
#include "softgrasp/core/types.hpp"

namespace softgrasp {

/// Default number of ellipsoid points (paper Fig. 1).
inline constexpr int kDefaultEllipsoidPoints = 40;

/// #k by 4 contact loads, one per row: [f_x f_y f_z] (N, world frame) and τ_z (N·m, about n).
using ContactLoadMatrix = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;

/// Unit directions on the sphere, #k by 3, with (x, y) along (t1, t2) and z the torsion axis.
/// kEven: the poles (0,0,±1), an equator ring starting at +x, and latitude rings in between
/// with point counts proportional to the cosine of their latitude, mirror-symmetric in z.
/// Requires k ≥ 5 (kEven) or k = 20 (kGraspIt20); throws InvalidInput otherwise.
PointMatrix ellipsoid_directions(int points, EllipsoidPattern pattern);

/// The factor s ≥ 1 by which conv(directions) must be scaled to contain the unit ball:
/// 1 / (distance from the origin to the boundary of the hull). Directions must be unit vectors
/// whose hull contains the origin in its interior.
double circumscription_scale(const PointMatrix& directions);

/// The linearised ellipsoid with unit normal force: row i is f = n + s μ (x_i t1 + y_i t2),
/// τ_z = s μ e_z z_i, with s = 1 (inscribed) or circumscription_scale (circumscribed).
/// Throws InvalidInput for μ or e_z negative or not finite, or a bad point count.
ContactLoadMatrix soft_finger_loads(const ContactFrame& frame, double mu, double e_z, int points,
                                    EllipsoidPattern pattern, Linearization linearization);

}  // namespace softgrasp
