#pragma once
/// @file
/// Contact detection (issue 4 item 4): the fingers are closed along their DOFs until they touch
/// the object, by conservative advancement — each closing DOF advances by the link-to-object
/// distance over a bound on how fast its links' points move per unit of DOF (so no step can pass
/// through the object), stops when one of its links is within the contact tolerance, or at its
/// limit. One contact per touching link: its point of least distance.
///
/// Distances are one-sided: the link's sample points (a soft pad's undeformed outer surface at
/// ≈ 1 mm spacing, a rigid link's mesh vertices) against the object's exact closest-point query.
/// A sharp object edge can therefore touch a rigid link between its vertices slightly before it is
/// detected; soft pads are sampled densely.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "softgrasp/core/types.hpp"
#include "softgrasp/grasp/scene.hpp"
#include "softgrasp/object/surface_query.hpp"

namespace softgrasp::grasp {

/// A detected contact, in the object frame O.
struct DetectedContact {
  int link = -1;            ///< index into the hand's links
  std::string link_name;  ///< the link's name
  Vec3 position = Vec3::Zero();  ///< on the object's surface (m)
  Vec3 normal = Vec3::UnitZ();   ///< unit normal into the object (n, REFERENCES §1)
  double distance = 0.0;         ///< link-to-object signed distance at detection (m; < 0: overlap)
  Vec3 link_point = Vec3::Zero();  ///< the link's touching point in the link frame (m)
  bool soft = false;               ///< the link carries a soft pad
  /// Soft pads: the tilt θ (deg) of the pad normal at the touching point (hand::pad_location_angle)
  /// and the nearest named location of fem::PadFingertipOptions.
  double pad_angle = 0.0;
  fem::PadLocation pad_location = fem::PadLocation::kFlat;  ///< see pad_angle
  object::LocalSurface surface;  ///< the object's local surface at the contact
  Eigen::Isometry3d link_to_object = Eigen::Isometry3d::Identity();  ///< X_OL
};

/// A finger that closed to a limit without touching.
struct MissedFinger {
  int link = -1;
  std::string link_name;
  double distance = 0.0;  ///< its final distance to the object (m)
};

/// What detect_contacts found.
struct ContactDetectionResult {
  Eigen::VectorXd dof_values;  ///< final DOF values
  std::vector<DetectedContact> contacts;  ///< ordered by link index
  std::vector<MissedFinger> missed;  ///< closing fingers that touched nothing
  /// E.g. a padded link whose own rigid geometry overlaps the object at the final configuration
  /// (the pad is badly placed: it should stand proud of the link by more than its compression).
  std::vector<std::string> warnings;
  int steps = 0;  ///< closing iterations
  double seconds = 0.0;
};

/// Detects the contacts of the scene: closes the fingers when `scene.joints.close_until_contact`,
/// otherwise takes the given DOF values and reports every link within the contact tolerance.
/// @throws InvalidInput when no link touches the object, or a closing finger misses it and
/// `scene.allow_missing_contacts` is false ("finger '<link>' reached its joint limits without
/// touching object '<name>' (closest <d> mm)").
ContactDetectionResult detect_contacts(const Scene& scene);

}  // namespace softgrasp::grasp
