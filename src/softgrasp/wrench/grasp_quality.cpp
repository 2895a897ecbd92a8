#include "softgrasp/wrench/grasp_quality.hpp"

#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {

Grasp::Grasp(std::vector<Contact> contacts, const Vec3& reference,
             std::optional<double> torque_scale)
    : contacts_(std::move(contacts)), reference_(reference) {
  if (contacts_.empty()) throw InvalidInput("contacts: must not be empty");
  if (!reference.allFinite()) {
    throw InvalidInput(fmt::format("center: must be finite, got [{}, {}, {}]", reference.x(),
                                   reference.y(), reference.z()));
  }
  if (torque_scale) {
    if (!std::isfinite(*torque_scale) || !(*torque_scale > 0.0)) {
      throw InvalidInput(
          fmt::format("torque_scale: must be finite and > 0 (m), got {}", *torque_scale));
    }
    torque_scale_ = *torque_scale;
    torque_scale_given_ = true;
    return;
  }
  for (const Contact& c : contacts_) {
    torque_scale_ = std::max(torque_scale_, (c.position() - reference_).norm());
  }
  if (!(torque_scale_ > 0.0)) {
    throw InvalidInput(
        "torque_scale: every contact is at the center, so the default (largest distance from "
        "center to a contact) is 0; give torque_scale explicitly");
  }
}

std::vector<WrenchMatrix> compute_contact_wrench_sets(const Grasp& grasp,
                                                      const WrenchSetOptions& options) {
  std::vector<WrenchMatrix> sets;
  sets.reserve(grasp.contacts().size());
  for (const Contact& c : grasp.contacts()) {
    sets.push_back(contact_wrench_set(c, grasp.reference(), grasp.torque_scale(), options));
  }
  return sets;
}

GraspQuality compute_grasp_quality(const Grasp& grasp, const QualityOptions& options) {
  GraspQuality q;
  q.torque_scale = grasp.torque_scale();
  q.torque_scale_given = grasp.torque_scale_given();
  const std::vector<WrenchMatrix> sets = compute_contact_wrench_sets(grasp, options.wrench_sets);
  for (const auto& s : sets) q.wrenches_per_contact.push_back(static_cast<int>(s.rows()));
  q.grasp_matrix =
      compute_grasp_matrix_measures(grasp.contacts(), grasp.reference(), grasp.torque_scale());

  // The other linearisation, for the bracket on the continuous epsilon.
  std::vector<WrenchMatrix> other_sets;
  if (options.epsilon_bounds) {
    WrenchSetOptions other = options.wrench_sets;
    other.linearization = other.linearization == Linearization::kInscribed
                              ? Linearization::kCircumscribed
                              : Linearization::kInscribed;
    other_sets = compute_contact_wrench_sets(grasp, other);
  }
  const bool inscribed = options.wrench_sets.linearization == Linearization::kInscribed;
  for (GwsType type : {GwsType::kL1, GwsType::kLinf}) {
    SpaceQuality& space = type == GwsType::kL1 ? q.l1 : q.linf;
    const GraspWrenchSpace gws(sets, type);
    space.epsilon = compute_epsilon(gws, options.depth);
    if (options.compute_volumes) space.volume = compute_volume(gws, options.volume);
    if (options.epsilon_bounds) {
      const EpsilonResult other = compute_epsilon(GraspWrenchSpace(other_sets, type), options.depth);
      space.epsilon_inscribed = inscribed ? space.epsilon.epsilon : other.epsilon;
      space.epsilon_circumscribed = inscribed ? other.epsilon : space.epsilon.epsilon;
    }
  }
  return q;
}

}  // namespace softgrasp
