#include "softgrasp/hand/joint.hpp"

namespace softgrasp::hand {

const char* to_string(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
  }
  return "?";
}

Eigen::Isometry3d joint_transform(const Joint& joint, double q) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointType::kRevolute:
      motion.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      motion.translation() = q * joint.axis;
      break;
    case JointType::kFixed:
      break;
  }
  return joint.origin * motion;
}

}  // namespace softgrasp::hand
