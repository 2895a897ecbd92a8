#pragma once
/// @file
/// The contact frame of REFERENCES §1: unit normal n pointing into the object, canonical
/// tangents t1, t2 with t1 × t2 = n, so that linearised cones agree between tools.

#include "softgrasp/core/types.hpp"

namespace softgrasp {

/// Orthonormal contact frame (n, t1, t2). Construct with ContactFrame::from_normal.
class ContactFrame {
 public:
  /// Frame from a normal pointing into the object (any non-zero finite length; it is
  /// normalised). Canonical tangents: a = e_x unless |n_x| ≥ 0.9, then a = e_y;
  /// t1 = (n × a)/|n × a|, t2 = n × t1. Throws InvalidInput for a zero or non-finite normal.
  static ContactFrame from_normal(const Vec3& normal);

  const Vec3& normal() const { return normal_; }
  const Vec3& t1() const { return t1_; }
  const Vec3& t2() const { return t2_; }
  /// Direction in the tangent plane at angle θ (rad) from t1 towards t2.
  Vec3 tangent(double theta) const;

 private:
  ContactFrame(const Vec3& n, const Vec3& t1, const Vec3& t2) : normal_(n), t1_(t1), t2_(t2) {}
  Vec3 normal_, t1_, t2_;
};

}  // namespace softgrasp
