#pragma once
/// @file
/// A joint of a kinematic tree: a fixed origin transform followed by a motion along or about a
/// unit axis (revolute, prismatic) or no motion (fixed).

#include <Eigen/Geometry>
#include <string>

#include "softgrasp/core/types.hpp"

namespace softgrasp::hand {

enum class JointType { kRevolute, kPrismatic, kFixed };

/// "revolute", "prismatic", "fixed".
const char* to_string(JointType type);

/// A joint between two links (indices into Hand::links()).
///
/// The child link's frame is X_PC(q) = origin · M(q), M(q) = rotation by q about `axis`
/// (revolute, q in rad), translation by q·axis (prismatic, q in m), identity (fixed).
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  int parent_link = -1;  ///< index of the parent link, in [0, #links)
  int child_link = -1;   ///< index of the child link, in [0, #links), ≠ parent_link
  /// Parent link frame → joint frame at q = 0 (m).
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Vec3 axis = Vec3::UnitZ();  ///< unit motion axis in the joint frame
  double lower = 0.0;         ///< joint limit (rad or m), finite, ≤ upper
  double upper = 0.0;         ///< joint limit (rad or m), finite
};

/// Parent link frame → child link frame at joint value q (rad or m): origin · M(q).
Eigen::Isometry3d joint_transform(const Joint& joint, double q);

}  // namespace softgrasp::hand
