#include "softgrasp/hand/dlr_hand.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "softgrasp/core/error.hpp"

namespace softgrasp::hand {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kBaseLower = -20.0 * kDeg, kBaseUpper = 70.0 * kDeg;
constexpr double kMiddleLower = 0.0, kMiddleUpper = 100.0 * kDeg;

void check_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidInput(fmt::format("DlrHandOptions.{}: must be > 0, got {}", field, value));
  }
}

void validate(const DlrHandOptions& o) {
  check_positive(o.proximal_length, "proximal_length");
  check_positive(o.middle_length, "middle_length");
  check_positive(o.pad_offset, "pad_offset");
  check_positive(o.distal_ratio, "distal_ratio");
  check_positive(o.base_separation, "base_separation");
  if (!std::isfinite(o.mount_tilt) || o.mount_tilt < 0.0 || o.mount_tilt >= 90.0) {
    throw InvalidInput(
        fmt::format("DlrHandOptions.mount_tilt: must be in [0, 90) (deg), got {}", o.mount_tilt));
  }
}

// Closed axis-aligned box [lo, hi] (m), 12 outward counter-clockwise triangles.
object::TriangleMesh make_box(const Vec3& lo, const Vec3& hi) {
  PointMatrix v(8, 3);
  for (int i = 0; i < 8; ++i) {
    v.row(i) << ((i & 1) ? hi.x() : lo.x()), ((i & 2) ? hi.y() : lo.y()),
        ((i & 4) ? hi.z() : lo.z());
  }
  object::FaceMatrix f(12, 3);
  f << 0, 2, 1, 1, 2, 3,  // z = lo
      4, 5, 6, 5, 7, 6,   // z = hi
      0, 1, 4, 1, 5, 4,   // y = lo
      2, 6, 3, 3, 6, 7,   // y = hi
      0, 4, 2, 2, 4, 6,   // x = lo
      1, 3, 5, 3, 7, 5;   // x = hi
  return object::TriangleMesh(std::move(v), std::move(f));
}

Eigen::Matrix3d rot_y(double angle) { return Eigen::AngleAxisd(angle, Vec3::UnitY()).matrix(); }

// Finger i's link axes at q = 0 before the mount tilt: x along +z (palm), z away from the centre.
Eigen::Matrix3d straight_axes(int finger) {
  Eigen::Matrix3d r;
  if (finger == 0) {
    r.col(0) = Vec3::UnitZ();
    r.col(1) = -Vec3::UnitY();
    r.col(2) = Vec3::UnitX();
  } else {
    r.col(0) = Vec3::UnitZ();
    r.col(1) = Vec3::UnitY();
    r.col(2) = -Vec3::UnitX();
  }
  return r;
}

Eigen::Isometry3d translation(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Vec3(x, y, z);
  return t;
}

}  // namespace

Hand make_dlr_two_finger_hand(const DlrHandOptions& o) {
  validate(o);
  SoftPad pad;
  pad.pad = o.pad;
  pad.material = o.pad.material;
  pad.placement = translation(o.pad_offset, 0.0, 0.0);
  validate(pad, "DlrHandOptions.pad");

  const double s = 0.5 * o.base_separation;
  std::vector<Link> links;
  std::vector<Joint> joints;
  std::vector<Dof> dofs;
  links.push_back(Link{"palm",
                       {make_box(Vec3(-s - 0.015, -0.015, -0.03), Vec3(s + 0.015, 0.015, 0.0))},
                       std::nullopt});
  for (int i = 0; i < 2; ++i) {
    const std::string f = fmt::format("f{}", i);
    const int proximal = static_cast<int>(links.size());
    // the boxes stay behind the pad's outer surface (z ≥ −C + 2 mm on the palmar side)
    links.push_back(
        Link{f + "_proximal",
             {make_box(Vec3(-0.012, -0.012, -0.006), Vec3(o.proximal_length, 0.012, 0.012))},
             std::nullopt});
    links.push_back(
        Link{f + "_middle",
             {make_box(Vec3(-0.008, -0.011, -0.006), Vec3(o.middle_length, 0.011, 0.010))},
             std::nullopt});
    links.push_back(Link{f + "_distal",
                         {make_box(Vec3(-0.008, -0.009, -0.004), Vec3(o.pad_offset, 0.009, 0.010))},
                         pad});
    Eigen::Isometry3d mount = translation(i == 0 ? s : -s, 0.0, 0.0);
    mount.linear() = straight_axes(i) * rot_y(-o.mount_tilt * kDeg);
    const int j0 = static_cast<int>(joints.size());
    joints.push_back(Joint{f + "_base", JointType::kRevolute, 0, proximal, mount, Vec3::UnitY(),
                           kBaseLower, kBaseUpper});
    joints.push_back(Joint{f + "_middle", JointType::kRevolute, proximal, proximal + 1,
                           translation(o.proximal_length, 0.0, 0.0), Vec3::UnitY(), kMiddleLower,
                           kMiddleUpper});
    joints.push_back(Joint{f + "_distal", JointType::kRevolute, proximal + 1, proximal + 2,
                           translation(o.middle_length, 0.0, 0.0), Vec3::UnitY(),
                           o.distal_ratio * kMiddleLower, o.distal_ratio * kMiddleUpper});
    dofs.push_back(Dof{f + "_base", kBaseLower, kBaseUpper, {DofCoupling{j0, 1.0, 0.0}}});
    dofs.push_back(Dof{f + "_middle",
                       kMiddleLower,
                       kMiddleUpper,
                       {DofCoupling{j0 + 1, 1.0, 0.0}, DofCoupling{j0 + 2, o.distal_ratio, 0.0}}});
  }
  return Hand("dlr_two_finger", std::move(links), std::move(joints), std::move(dofs));
}

CubePinch dlr_cube_pinch(const DlrHandOptions& o, fem::PadLocation location, double cube_size) {
  validate(o);
  if (!std::isfinite(cube_size) || cube_size <= 0.0) {
    throw InvalidInput(fmt::format("dlr_cube_pinch: cube_size must be > 0 (m), got {}", cube_size));
  }
  const fem::PadContactSite site = fem::pad_contact_site(o.pad, location);
  const double theta = site.angle, tau = o.mount_tilt * kDeg, k = o.distal_ratio;
  const double s = 0.5 * o.base_separation;
  // planar finger in its straight frame: (u, w) = (along +z of the palm, away from the centre);
  // a link at angle φ (about y) has its x axis along (cos φ, −sin φ)
  auto base_of = [&](double q2) { return theta + tau - (1.0 + k) * q2; };
  auto contact_uw = [&](double q2) {
    const double q1 = base_of(q2);
    const double a1 = q1 - tau, a2 = q1 + q2 - tau;
    const double px = o.pad_offset + site.point.x(), pz = site.point.z();
    // distal at angle θ: pad point (px, pz) rotated by R_y(θ)
    const double u = o.proximal_length * std::cos(a1) + o.middle_length * std::cos(a2) +
                     px * std::cos(theta) + pz * std::sin(theta);
    const double w = -o.proximal_length * std::sin(a1) - o.middle_length * std::sin(a2) -
                     px * std::sin(theta) + pz * std::cos(theta);
    return std::pair{u, w};
  };
  const double target_w = -(s - 0.5 * cube_size);
  auto residual = [&](double q2) { return contact_uw(q2).second - target_w; };
  auto feasible = [&](double q2) {
    const double q1 = base_of(q2);
    return q1 >= kBaseLower && q1 <= kBaseUpper;
  };
  // first sign change of the residual over feasible middle angles, then bisection
  const int samples = 2000;
  double lo = 0.0, hi = 0.0;
  bool found = false;
  for (int n = 0; n < samples && !found; ++n) {
    const double a = kMiddleLower + (kMiddleUpper - kMiddleLower) * n / samples;
    const double b = kMiddleLower + (kMiddleUpper - kMiddleLower) * (n + 1) / samples;
    if (feasible(a) && feasible(b) && residual(a) * residual(b) <= 0.0) {
      lo = a;
      hi = b;
      found = true;
    }
  }
  if (!found) {
    throw InvalidInput(fmt::format(
        "dlr_cube_pinch: no finger configuration within the joint limits touches a {} m cube at "
        "the {} pad location (theta {} deg); change the cube size or DlrHandOptions",
        cube_size, fem::to_string(location), theta / kDeg));
  }
  for (int iter = 0; iter < 100; ++iter) {
    const double mid = 0.5 * (lo + hi);
    if (residual(lo) * residual(mid) <= 0.0) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  const double q2 = 0.5 * (lo + hi), q1 = base_of(q2);
  const auto [u, w] = contact_uw(q2);
  CubePinch pinch;
  pinch.dof_values = Eigen::Vector4d(q1, q2, q1, q2);
  pinch.object_pose.translation() = Vec3(0.0, 0.0, u);
  pinch.contact_points = {Vec3(s + w, 0.0, u), Vec3(-s - w, 0.0, u)};
  pinch.contact_normals = {-Vec3::UnitX(), Vec3::UnitX()};
  return pinch;
}

}  // namespace softgrasp::hand
