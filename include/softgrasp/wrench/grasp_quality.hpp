#pragma once
/// @file
/// Everything `softgrasp quality` reports for a list of contacts on an object: the contact
/// wrench sets, both grasp wrench spaces with epsilon (and its linearisation bracket) and
/// volume, and the grasp-matrix measures.

#include <optional>
#include <string>
#include <vector>

#include "softgrasp/contact/contact.hpp"
#include "softgrasp/wrench/contact_wrench_set.hpp"
#include "softgrasp/wrench/grasp_matrix.hpp"
#include "softgrasp/wrench/grasp_wrench_space.hpp"

namespace softgrasp {

/// Contacts on one object, with the torque reference point c (m) and an optional torque scale
/// ρ (m). Validated on construction (at least one contact; finite c; ρ > 0 when given).
class Grasp {
 public:
  Grasp(std::vector<Contact> contacts, const Vec3& reference,
        std::optional<double> torque_scale = std::nullopt);

  const std::vector<Contact>& contacts() const { return contacts_; }
  const Vec3& reference() const { return reference_; }
  /// ρ: the given value, or else the largest distance from c to a contact position.
  double torque_scale() const { return torque_scale_; }
  bool torque_scale_given() const { return torque_scale_given_; }

 private:
  std::vector<Contact> contacts_;
  Vec3 reference_;
  double torque_scale_ = 0.0;
  bool torque_scale_given_ = false;
};

struct QualityOptions {
  WrenchSetOptions wrench_sets;
  /// Also evaluate epsilon with both linearisations to bracket the continuous value.
  bool epsilon_bounds = true;
  bool compute_volumes = true;
  DepthOptions depth;
  VolumeOptions volume;
};

struct SpaceQuality {
  EpsilonResult epsilon;
  VolumeResult volume;
  /// Epsilon with the inscribed and the circumscribed sets: the continuous epsilon lies between.
  std::optional<double> epsilon_inscribed;
  std::optional<double> epsilon_circumscribed;
};

struct GraspQuality {
  double torque_scale = 0.0;
  bool torque_scale_given = false;
  std::vector<int> wrenches_per_contact;
  SpaceQuality l1;
  SpaceQuality linf;
  GraspMatrixMeasures grasp_matrix;
};

/// The wrench sets of every contact of `grasp` (each #W_i by 6).
std::vector<WrenchMatrix> compute_contact_wrench_sets(const Grasp& grasp,
                                                      const WrenchSetOptions& options);

GraspQuality compute_grasp_quality(const Grasp& grasp, const QualityOptions& options = {});

}  // namespace softgrasp
