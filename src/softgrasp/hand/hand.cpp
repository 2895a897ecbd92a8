#include "softgrasp/hand/hand.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "softgrasp/core/error.hpp"

namespace softgrasp::hand {
namespace {

// "a, b, c, ... (N in all)" for error hints.
template <class Items>
std::string some_names(const Items& items) {
  std::string out;
  const std::size_t shown = std::min<std::size_t>(items.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) {
    out += (i ? ", " : "") + items[i].name;
  }
  if (items.size() > shown) out += fmt::format(", ... ({} in all)", items.size());
  return out;
}

template <class Items>
int find_by_name(const Items& items, const std::string& name, const std::string& hand,
                 const char* what, const char* plural) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  throw InvalidInput(fmt::format("hand '{}': unknown {} '{}' ({}: {})", hand, what, name, plural,
                                 some_names(items)));
}

template <class Items>
void check_names(const Items& items, const std::string& hand, const char* what) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name.empty()) {
      throw InvalidInput(fmt::format("hand '{}': {} {}: name must not be empty", hand, what, i));
    }
    if (!seen.insert(items[i].name).second) {
      throw InvalidInput(
          fmt::format("hand '{}': {} {}: duplicate name '{}'", hand, what, i, items[i].name));
    }
  }
}

bool is_rigid(const Eigen::Isometry3d& x) {
  return x.matrix().allFinite() &&
         (x.linear().transpose() * x.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         x.linear().determinant() > 0.0;
}

}  // namespace

Hand::Hand(std::string name, std::vector<Link> links, std::vector<Joint> joints,
           std::vector<Dof> dofs)
    : name_(std::move(name)),
      links_(std::move(links)),
      joints_(std::move(joints)),
      dofs_(std::move(dofs)) {
  if (name_.empty()) throw InvalidInput("hand: name must not be empty");
  if (links_.empty()) throw InvalidInput(fmt::format("hand '{}': needs at least one link", name_));
  check_names(links_, name_, "link");
  check_names(joints_, name_, "joint");
  check_names(dofs_, name_, "dof");
  const int num_links = static_cast<int>(links_.size());

  // joints: indices, transforms, axes, limits; one parent joint per link
  parent_joint_.assign(links_.size(), -1);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    Joint& joint = joints_[j];
    const std::string where = fmt::format("hand '{}': joint '{}'", name_, joint.name);
    for (const auto& [field, index] :
         {std::pair{"parent_link", joint.parent_link}, std::pair{"child_link", joint.child_link}}) {
      if (index < 0 || index >= num_links) {
        throw InvalidInput(
            fmt::format("{}: {} must be in [0, {}), got {}", where, field, num_links, index));
      }
    }
    if (joint.parent_link == joint.child_link) {
      throw InvalidInput(
          fmt::format("{}: parent_link and child_link are both {}", where, joint.parent_link));
    }
    int& parent = parent_joint_[static_cast<std::size_t>(joint.child_link)];
    if (parent >= 0) {
      throw InvalidInput(fmt::format("{}: link '{}' already has parent joint '{}'", where,
                                     links_[static_cast<std::size_t>(joint.child_link)].name,
                                     joints_[static_cast<std::size_t>(parent)].name));
    }
    parent = static_cast<int>(j);
    if (!is_rigid(joint.origin)) {
      throw InvalidInput(fmt::format("{}: origin must be a finite rigid transform", where));
    }
    if (joint.type != JointType::kFixed) {
      const double norm = joint.axis.norm();
      if (!joint.axis.allFinite() || std::abs(norm - 1.0) > 1e-6) {
        throw InvalidInput(fmt::format("{}: axis must be a unit vector, got ({}, {}, {})", where,
                                       joint.axis.x(), joint.axis.y(), joint.axis.z()));
      }
      joint.axis /= norm;
    }
    if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || joint.lower > joint.upper) {
      throw InvalidInput(fmt::format("{}: limits must be finite with lower <= upper, got [{}, {}]",
                                     where, joint.lower, joint.upper));
    }
  }

  // tree: one root, everything reachable from it (parent before child order)
  std::vector<int> roots;
  for (int l = 0; l < num_links; ++l) {
    if (parent_joint_[static_cast<std::size_t>(l)] < 0) roots.push_back(l);
  }
  if (roots.size() != 1) {
    std::string names;
    for (std::size_t i = 0; i < roots.size() && i < 8; ++i) {
      names += (i ? ", " : "") + links_[static_cast<std::size_t>(roots[i])].name;
    }
    throw InvalidInput(fmt::format(
        "hand '{}': needs exactly one root link (a link that is no joint's child), got {}{}{}",
        name_, roots.size(), roots.empty() ? "" : ": ", names));
  }
  root_ = roots.front();
  std::vector<std::vector<int>> child_joints(links_.size());
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    child_joints[static_cast<std::size_t>(joints_[j].parent_link)].push_back(static_cast<int>(j));
  }
  std::vector<int> stack{root_};
  std::vector<bool> reached(links_.size(), false);
  reached[static_cast<std::size_t>(root_)] = true;
  while (!stack.empty()) {
    const int link = stack.back();
    stack.pop_back();
    for (int j : child_joints[static_cast<std::size_t>(link)]) {
      joint_order_.push_back(j);
      const int child = joints_[static_cast<std::size_t>(j)].child_link;
      reached[static_cast<std::size_t>(child)] = true;
      stack.push_back(child);
    }
  }
  for (int l = 0; l < num_links; ++l) {
    if (!reached[static_cast<std::size_t>(l)]) {
      throw InvalidInput(
          fmt::format("hand '{}': link '{}' is not connected to the root link '{}' "
                      "(the joints form a cycle)",
                      name_, links_[static_cast<std::size_t>(l)].name,
                      links_[static_cast<std::size_t>(root_)].name));
    }
  }

  // DOFs: limits, couplings, each movable joint driven exactly once
  joint_dof_.assign(joints_.size(), -1);
  joint_ratio_.assign(joints_.size(), 0.0);
  joint_offset_.assign(joints_.size(), 0.0);
  for (std::size_t d = 0; d < dofs_.size(); ++d) {
    const Dof& dof = dofs_[d];
    const std::string where = fmt::format("hand '{}': dof '{}'", name_, dof.name);
    if (!std::isfinite(dof.lower) || !std::isfinite(dof.upper) || dof.lower > dof.upper) {
      throw InvalidInput(fmt::format("{}: limits must be finite with lower <= upper, got [{}, {}]",
                                     where, dof.lower, dof.upper));
    }
    if (dof.joints.empty()) throw InvalidInput(fmt::format("{}: drives no joint", where));
    for (const DofCoupling& c : dof.joints) {
      if (c.joint < 0 || c.joint >= static_cast<int>(joints_.size())) {
        throw InvalidInput(fmt::format("{}: coupled joint index must be in [0, {}), got {}", where,
                                       joints_.size(), c.joint));
      }
      const Joint& joint = joints_[static_cast<std::size_t>(c.joint)];
      if (joint.type == JointType::kFixed) {
        throw InvalidInput(fmt::format("{}: drives joint '{}', which is fixed", where, joint.name));
      }
      if (!std::isfinite(c.ratio) || c.ratio == 0.0 || !std::isfinite(c.offset)) {
        throw InvalidInput(fmt::format(
            "{}: coupling to joint '{}' needs a finite non-zero ratio and a finite offset, got "
            "ratio {}, offset {}",
            where, joint.name, c.ratio, c.offset));
      }
      int& driver = joint_dof_[static_cast<std::size_t>(c.joint)];
      if (driver >= 0) {
        throw InvalidInput(fmt::format("{}: joint '{}' is already driven by dof '{}'", where,
                                       joint.name, dofs_[static_cast<std::size_t>(driver)].name));
      }
      driver = static_cast<int>(d);
      joint_ratio_[static_cast<std::size_t>(c.joint)] = c.ratio;
      joint_offset_[static_cast<std::size_t>(c.joint)] = c.offset;
    }
  }
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joints_[j].type != JointType::kFixed && joint_dof_[j] < 0) {
      throw InvalidInput(fmt::format("hand '{}': {} joint '{}' is driven by no dof", name_,
                                     to_string(joints_[j].type), joints_[j].name));
    }
  }

  for (const Link& link : links_) {
    if (link.soft_pad) validate(*link.soft_pad, fmt::format("link '{}'.soft_pad", link.name));
  }
}

int Hand::link_index(const std::string& name) const {
  return find_by_name(links_, name, name_, "link", "links");
}
int Hand::dof_index(const std::string& name) const {
  return find_by_name(dofs_, name, name_, "dof", "dofs");
}
int Hand::joint_index(const std::string& name) const {
  return find_by_name(joints_, name, name_, "joint", "joints");
}

void Hand::check_size(const Eigen::VectorXd& dof_values) const {
  if (dof_values.size() != num_dofs()) {
    throw InvalidInput(fmt::format("hand '{}': dof values: expected {} values, got {}", name_,
                                   num_dofs(), dof_values.size()));
  }
}

Eigen::VectorXd Hand::joint_values(const Eigen::VectorXd& dof_values) const {
  check_size(dof_values);
  for (std::size_t d = 0; d < dofs_.size(); ++d) {
    const double v = dof_values(static_cast<Eigen::Index>(d));
    if (!(v >= dofs_[d].lower && v <= dofs_[d].upper)) {
      throw InvalidInput(fmt::format("dof '{}': value {} outside its limits [{}, {}]",
                                     dofs_[d].name, v, dofs_[d].lower, dofs_[d].upper));
    }
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints_.size()));
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    if (joint_dof_[j] >= 0) {
      q(static_cast<Eigen::Index>(j)) =
          joint_ratio_[j] * dof_values(joint_dof_[j]) + joint_offset_[j];
    }
  }
  return q;
}

std::vector<Eigen::Isometry3d> Hand::link_poses(const Eigen::Isometry3d& base_pose,
                                                const Eigen::VectorXd& dof_values) const {
  if (!is_rigid(base_pose)) {
    throw InvalidInput(fmt::format("hand '{}': base pose must be a finite rigid transform", name_));
  }
  const Eigen::VectorXd q = joint_values(dof_values);
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  poses[static_cast<std::size_t>(root_)] = base_pose;
  for (int j : joint_order_) {
    const Joint& joint = joints_[static_cast<std::size_t>(j)];
    poses[static_cast<std::size_t>(joint.child_link)] =
        poses[static_cast<std::size_t>(joint.parent_link)] * joint_transform(joint, q(j));
  }
  return poses;
}

std::vector<int> Hand::leaf_links() const {
  std::vector<bool> has_child(links_.size(), false);
  for (const Joint& joint : joints_) has_child[static_cast<std::size_t>(joint.parent_link)] = true;
  std::vector<int> leaves;
  for (std::size_t l = 0; l < links_.size(); ++l) {
    if (!has_child[l] && (static_cast<int>(l) != root_ || links_.size() == 1)) {
      leaves.push_back(static_cast<int>(l));
    }
  }
  return leaves;
}

std::vector<std::vector<int>> Hand::fingers() const {
  std::vector<std::vector<int>> result;
  for (int leaf : leaf_links()) {
    std::set<int> dofs;
    for (int j = parent_joint(leaf); j >= 0;
         j = parent_joint(joints_[static_cast<std::size_t>(j)].parent_link)) {
      if (joint_dof_[static_cast<std::size_t>(j)] >= 0) {
        dofs.insert(joint_dof_[static_cast<std::size_t>(j)]);
      }
    }
    result.emplace_back(dofs.begin(), dofs.end());
  }
  return result;
}

Eigen::VectorXd Hand::clamp_to_limits(const Eigen::VectorXd& dof_values) const {
  check_size(dof_values);
  Eigen::VectorXd out(dof_values.size());
  for (std::size_t d = 0; d < dofs_.size(); ++d) {
    const double v = dof_values(static_cast<Eigen::Index>(d));
    out(static_cast<Eigen::Index>(d)) =
        std::isnan(v) ? dofs_[d].lower : std::clamp(v, dofs_[d].lower, dofs_[d].upper);
  }
  return out;
}

}  // namespace softgrasp::hand
