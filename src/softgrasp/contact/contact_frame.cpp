#include "softgrasp/contact/contact_frame.hpp"

#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {

ContactFrame ContactFrame::from_normal(const Vec3& normal) {
  const double length = normal.norm();
  if (!normal.allFinite() || !(length > 0.0)) {
    throw InvalidInput(fmt::format(
        "normal: must be finite and non-zero, got [{}, {}, {}]", normal.x(), normal.y(),
        normal.z()));
  }
  const Vec3 n = normal / length;
  const Vec3 a = std::abs(n.x()) >= 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 t1 = n.cross(a).normalized();
  const Vec3 t2 = n.cross(t1);
  return ContactFrame(n, t1, t2);
}

Vec3 ContactFrame::tangent(double theta) const {
  return std::cos(theta) * t1_ + std::sin(theta) * t2_;
}

}  // namespace softgrasp
