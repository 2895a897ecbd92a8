#pragma once
/// @file
/// How a continuous friction cone or soft-finger ellipsoid is replaced by a finite point set.

namespace softgrasp {

/// Inscribed sets lie inside the continuous set (under-estimate: a lower bound on epsilon);
/// circumscribed sets contain it (over-estimate: an upper bound). REFERENCES §1.
enum class Linearization { kInscribed, kCircumscribed };

/// Point pattern on the soft-finger ellipsoid (paper Fig. 1).
enum class EllipsoidPattern {
  /// k points spread evenly over latitude rings, poles (pure ±τ_z) and equator (τ_z = 0)
  /// included; default k = 40 as in the paper's Fig. 1.
  kEven,
  /// GraspIt!'s 20 points: latitudes ±90°, ±45°, 0° with 1/5/8/5/1 directions (REFERENCES §5).
  kGraspIt20,
};

}  // namespace softgrasp
