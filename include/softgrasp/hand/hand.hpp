#pragma once
/// @file
/// A hand: a tree of links connected by joints, driven by degrees of freedom (DOFs) through
/// linear joint coupling (as in GraspIt!: q_joint = ratio · dof + offset), with link geometry and
/// optional soft pads. Forward kinematics gives the world pose of every link.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "softgrasp/hand/joint.hpp"
#include "softgrasp/hand/soft_pad.hpp"
#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::hand {

/// A rigid link.
struct Link {
  std::string name;
  std::vector<object::TriangleMesh> geometry;  ///< surfaces in the link frame (m)
  std::optional<SoftPad> soft_pad;             ///< the soft fingertip on this link, if any
};

/// One joint driven by a DOF: q_joint = ratio · dof + offset.
struct DofCoupling {
  int joint = -1;       ///< index into Hand::joints(), a revolute or prismatic joint
  double ratio = 1.0;   ///< finite, ≠ 0
  double offset = 0.0;  ///< rad or m, finite
};

/// A degree of freedom (an actuator): its limits and the joints it drives.
struct Dof {
  std::string name;
  double lower = 0.0;               ///< rad or m, finite, ≤ upper
  double upper = 0.0;               ///< rad or m, finite
  std::vector<DofCoupling> joints;  ///< at least one
};

/// An immutable, validated hand model.
///
/// Invariants (checked on construction, InvalidInput naming the item and value otherwise):
/// at least one link; names non-empty and unique among links, among joints and among DOFs;
/// joint link indices in range and parent ≠ child; each link the child of at most one joint;
/// exactly one root link (child of none) from which every link is reached; finite origins with
/// rotation parts orthonormal to 1e-6; movable joints with unit axes (to 1e-6; stored
/// normalised); finite limits with lower ≤ upper; every revolute or prismatic joint driven by
/// exactly one DOF, fixed joints by none; couplings with finite non-zero ratio and finite
/// offset; soft pads valid (see validate(SoftPad)). Joint limits are informative: forward
/// kinematics enforces the DOF limits (importers intersect them with the coupled joints'
/// limits).
class Hand {
 public:
  /// @throws InvalidInput on any violated invariant.
  Hand(std::string name, std::vector<Link> links, std::vector<Joint> joints, std::vector<Dof> dofs);

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Dof>& dofs() const { return dofs_; }
  Eigen::Index num_dofs() const { return static_cast<Eigen::Index>(dofs_.size()); }
  /// Index of the root link (the palm).
  int root_link() const { return root_; }

  /// @throws InvalidInput "hand '<name>': unknown link '<x>' (links: a, b, c, ...)".
  int link_index(const std::string& name) const;
  /// @throws InvalidInput "hand '<name>': unknown dof '<x>' (dofs: ...)".
  int dof_index(const std::string& name) const;
  /// @throws InvalidInput "hand '<name>': unknown joint '<x>' (joints: ...)".
  int joint_index(const std::string& name) const;

  /// Joint values q (rad or m), one per joint (fixed joints 0), from DOF values.
  /// @throws InvalidInput as link_poses.
  Eigen::VectorXd joint_values(const Eigen::VectorXd& dof_values) const;

  /// Forward kinematics: the world pose X_WL of every link (same order as links()), the root at
  /// `base_pose`.
  /// @param dof_values one value per DOF (rad or m), each within its limits.
  /// @throws InvalidInput "hand '<name>': dof values: expected <n> values, got <m>" or
  ///   "dof '<name>': value <v> outside its limits [<lo>, <hi>]" (also for NaN).
  std::vector<Eigen::Isometry3d> link_poses(const Eigen::Isometry3d& base_pose,
                                            const Eigen::VectorXd& dof_values) const;

  /// The leaf links (no child joint, the root excepted unless it is the only link), ascending.
  std::vector<int> leaf_links() const;
  /// Per leaf link (order of leaf_links()), the ascending DOF indices whose motion moves it
  /// (the DOFs driving the movable joints on its path to the root): closing these closes the
  /// finger.
  std::vector<std::vector<int>> fingers() const;

  /// Each DOF value clamped to its limits (NaN → lower limit).
  /// @throws InvalidInput on a wrong vector size.
  Eigen::VectorXd clamp_to_limits(const Eigen::VectorXd& dof_values) const;

  /// Index of the joint whose child is `link`, or −1 for the root.
  int parent_joint(int link) const { return parent_joint_.at(static_cast<std::size_t>(link)); }

 private:
  void check_size(const Eigen::VectorXd& dof_values) const;

  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<Dof> dofs_;
  int root_ = 0;
  std::vector<int> parent_joint_;  // per link, −1 for the root
  std::vector<int> joint_order_;   // joints sorted parent before child
  std::vector<int> joint_dof_;     // per joint, the driving DOF (−1 for fixed)
  std::vector<double> joint_ratio_, joint_offset_;
};

}  // namespace softgrasp::hand
