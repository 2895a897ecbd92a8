#pragma once
/// @file
/// One contact between a finger and the object, with its contact model (paper §III).

#include <string_view>
#include <vector>

#include "softgrasp/contact/contact_frame.hpp"
#include "softgrasp/core/types.hpp"

namespace softgrasp {

enum class ContactModel {
  kPointWithFriction,  ///< "pcwf": Coulomb cone, no torsion (eq. 1-2)
  kSoftFinger,         ///< "sfc": friction ellipsoid with parameter e_z (eq. 3)
  kFiniteArea,         ///< "finite_area": SFC at the pressure centre + normal forces at the
                       ///< convex boundary of the patch (§III-C, §IV-C)
};

/// The CLI / JSON name of a model ("pcwf", "sfc", "finite_area").
std::string_view contact_model_name(ContactModel model);
/// Inverse of contact_model_name; throws InvalidInput naming the accepted values.
ContactModel parse_contact_model(std::string_view name);

/// A validated contact in the object frame (m). Build with the named constructors; each throws
/// InvalidInput with the offending field ("position", "normal", "mu", "e_z", "boundary").
class Contact {
 public:
  /// Point contact with friction at `position`, normal into the object, μ ≥ 0.
  static Contact point_with_friction(const Vec3& position, const Vec3& normal, double mu);
  /// Soft finger with ellipsoid parameter e_z ≥ 0 (m): τ_z,max = e_z μ f_n.
  static Contact soft_finger(const Vec3& position, const Vec3& normal, double mu, double e_z);
  /// Finite-area soft contact: `position` is the pressure centre; `patch` (#P by 3, m) are points
  /// of the contact patch (at least 3, not collinear in the tangent plane). Only the vertices of
  /// their convex boundary, taken in the tangent plane, are kept.
  static Contact finite_area(const Vec3& position, const Vec3& normal, double mu, double e_z,
                             const PointMatrix& patch);

  ContactModel model() const { return model_; }
  const Vec3& position() const { return position_; }
  const ContactFrame& frame() const { return frame_; }
  double mu() const { return mu_; }
  double e_z() const { return e_z_; }
  /// Vertices of the patch's convex boundary, counter-clockwise about n (#B by 3; empty unless
  /// finite area).
  const PointMatrix& boundary() const { return boundary_; }

 private:
  Contact(ContactModel model, const Vec3& position, const ContactFrame& frame, double mu,
          double e_z, PointMatrix boundary);
  ContactModel model_;
  Vec3 position_;
  ContactFrame frame_;
  double mu_;
  double e_z_;
  PointMatrix boundary_;
};

/// Vertices of the convex boundary of `points` projected onto the tangent plane of `frame`
/// (counter-clockwise about n, starting from the lowest t1 coordinate). Returns row indices.
std::vector<int> convex_boundary_in_plane(const PointMatrix& points, const ContactFrame& frame);

}  // namespace softgrasp
