#include "softgrasp/contact/contact_frame.hpp"

#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {

ContactFrame ContactFrame::from_normal(const Vec3& normal) {
  // scaled by its largest component first: |n|² of (1e155, 0, 0) overflows to ∞ (the normal
  // became (0, 0, 0)) and that of (1e-170, 0, 0) underflows to 0 (refused as zero)
  const double largest = normal.cwiseAbs().maxCoeff();
  if (!normal.allFinite() || !(largest > 0.0)) {
    throw InvalidInput(fmt::format(
        "normal: must be finite and non-zero, got [{}, {}, {}]", normal.x(), normal.y(),
        normal.z()));
  }
  const Vec3 scaled = normal / largest;
  const Vec3 n = scaled / scaled.norm();
  const Vec3 a = std::abs(n.x()) >= 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 t1 = n.cross(a).normalized();
  const Vec3 t2 = n.cross(t1);
  return ContactFrame(n, t1, t2);
}

Vec3 ContactFrame::tangent(double theta) const {
  return std::cos(theta) * t1_ + std::sin(theta) * t2_;
}

}  // namespace softgrasp
