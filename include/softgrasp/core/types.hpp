#pragma once
/// @file
/// Small fixed-size and bulk array types shared by every module (SI units throughout).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace softgrasp {

using Vec3 = Eigen::Vector3d;
/// A wrench [f; τ/ρ] in the object frame: force (N) and torque (N·m) divided by the torque
/// scale ρ (m), so that all six components share the unit of force.
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Wrench = Vec6;

/// #W by 6 wrenches, one per row (row-major, zero-copy with numpy C order).
using WrenchMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
/// #P by 3 points or directions, one per row.
using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

}  // namespace softgrasp
