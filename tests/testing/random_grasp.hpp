#pragma once
// Seeded random grasps for property tests (deterministic across runs on one machine).

#include <random>
#include <vector>

#include "softgrasp/contact/contact.hpp"

namespace softgrasp::testing {

/// `count` contacts on an ellipsoid with semi-axes (a, b, c) m, normals along the inward
/// surface normal (so forces do not all pass through the centre), friction mu.
inline std::vector<Contact> random_ellipsoid_contacts(int count, ContactModel model,
                                                      unsigned seed, double mu = 1.0,
                                                      double e_z = 0.004) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Vec3 axes(0.03, 0.02, 0.025);
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    Vec3 d(gauss(rng), gauss(rng), gauss(rng));
    d.normalize();
    const Vec3 p = axes.cwiseProduct(d);
    const Vec3 n = -(p.cwiseQuotient(axes.cwiseProduct(axes))).normalized();
    if (model == ContactModel::kPointWithFriction) {
      contacts.push_back(Contact::point_with_friction(p, n, mu));
    } else if (model == ContactModel::kSoftFinger) {
      contacts.push_back(Contact::soft_finger(p, n, mu, e_z));
    } else {
      const ContactFrame frame = ContactFrame::from_normal(n);
      PointMatrix patch(4, 3);
      for (int k = 0; k < 4; ++k) {
        patch.row(k) = (p + 0.003 * frame.tangent(1.5707963267948966 * k + 0.3)).transpose();
      }
      contacts.push_back(Contact::finite_area(p, n, mu, e_z, patch));
    }
  }
  return contacts;
}

}  // namespace softgrasp::testing
