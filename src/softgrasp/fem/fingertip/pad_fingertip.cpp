#include "softgrasp/fem/fingertip/pad_fingertip.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "softgrasp/fem/fingertip/bisection_mesh.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/hertz.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check_option(bool ok, const char* field, double value, const char* range) {
  if (!ok) {
    throw InvalidInput(
        fmt::format("PadFingertipOptions.{}: must be {}, got {}", field, range, value));
  }
}

void validate(const PadFingertipOptions& o) {
  auto finite_positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  check_option(finite_positive(o.length), "length", o.length, "> 0 (m)");
  check_option(finite_positive(o.half_width), "half_width", o.half_width, "> 0 (m)");
  check_option(finite_positive(o.depth), "depth", o.depth, "> 0 (m)");
  const double smallest = std::min({o.length, o.half_width, o.depth});
  check_option(finite_positive(o.thickness) && o.thickness < smallest, "thickness", o.thickness,
               "in (0, min(length, half_width, depth)) (m)");
  check_option(std::isfinite(o.base_angle) && o.base_angle >= 0.0 && o.base_angle < 90.0,
               "base_angle", o.base_angle, "in [0, 90) (deg)");
  check_option(std::isfinite(o.tip_angle) && o.tip_angle > 90.0 && o.tip_angle < 150.0, "tip_angle",
               o.tip_angle, "in (90, 150) (deg)");
  check_option(std::isfinite(o.side_angle) && o.side_angle > 0.0 && o.side_angle < 80.0,
               "side_angle", o.side_angle, "in (0, 80) (deg)");
  for (const auto& [name, v] : {std::pair{"flat_angle", o.flat_angle},
                                std::pair{"intermediate_angle", o.intermediate_angle},
                                std::pair{"round_angle", o.round_angle}}) {
    check_option(std::isfinite(v) && v >= 0.0 && v < 90.0, name, v, "in [0, 90) (deg)");
  }
  check_option(std::isfinite(o.contact_radius) && o.contact_radius >= 0.0, "contact_radius",
               o.contact_radius, ">= 0 (m, 0 = Hertz estimate)");
  check_option(finite_positive(o.expected_force), "expected_force", o.expected_force, "> 0 (N)");
  validate(o.material, "PadFingertipOptions.material");
  check_option(std::isfinite(o.elements_across_contact) && o.elements_across_contact >= 1.0 &&
                   o.elements_across_contact <= 200.0,
               "elements_across_contact", o.elements_across_contact, "in [1, 200]");
  check_option(std::isfinite(o.fine_zone_factor) && o.fine_zone_factor >= 1.0, "fine_zone_factor",
               o.fine_zone_factor, ">= 1");
  check_option(finite_positive(o.growth), "growth", o.growth, "> 0");
  check_option(std::isfinite(o.max_element_size) && o.max_element_size >= 0.0, "max_element_size",
               o.max_element_size, ">= 0 (m, 0 = thickness)");
}

double location_angle(const PadFingertipOptions& o, PadLocation location) {
  switch (location) {
    case PadLocation::kFlat:
      return o.flat_angle * kDeg;
    case PadLocation::kIntermediate:
      return o.intermediate_angle * kDeg;
    case PadLocation::kRound:
      return o.round_angle * kDeg;
  }
  return 0.0;
}

// Arc length along α of the outer surface's centre line (β = 0), tabulated for inversion.
class ArcLength {
 public:
  ArcLength(double A, double C, double alpha_min, double alpha_max)
      : alpha_min_(alpha_min), step_((alpha_max - alpha_min) / kIntervals) {
    s_.resize(kIntervals + 1);
    s_[0] = 0.0;
    auto speed = [&](double a) { return std::hypot(A * std::cos(a), C * std::sin(a)); };
    for (int i = 0; i < kIntervals; ++i) {
      // Simpson on each interval
      const double a0 = alpha_min + step_ * i;
      const double ds =
          step_ / 6.0 * (speed(a0) + 4.0 * speed(a0 + 0.5 * step_) + speed(a0 + step_));
      s_[static_cast<std::size_t>(i) + 1] = s_[static_cast<std::size_t>(i)] + ds;
    }
  }
  double total() const { return s_.back(); }
  // α at arc length s (linear interpolation of the table; s is strictly increasing)
  double alpha(double s) const {
    const auto it = std::upper_bound(s_.begin(), s_.end(), s);
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin(), 1)) - 1;
    i = std::min<std::size_t>(i, kIntervals - 1);
    const double t = (s - s_[i]) / (s_[i + 1] - s_[i]);
    return alpha_min_ + step_ * (static_cast<double>(i) + t);
  }

 private:
  static constexpr int kIntervals = 4096;
  double alpha_min_;
  double step_;
  std::vector<double> s_;
};

}  // namespace

const char* to_string(PadLocation location) {
  switch (location) {
    case PadLocation::kFlat:
      return "flat";
    case PadLocation::kIntermediate:
      return "intermediate";
    case PadLocation::kRound:
      return "round";
  }
  return "unknown";
}

PadLocation parse_pad_location(const std::string& name) {
  for (PadLocation l : {PadLocation::kFlat, PadLocation::kIntermediate, PadLocation::kRound}) {
    if (name == to_string(l)) return l;
  }
  throw InvalidInput(fmt::format(
      "pad location: unknown name '{}'; expected one of flat, intermediate, round", name));
}

PadContactSite pad_contact_site(const PadFingertipOptions& o, PadLocation location) {
  validate(o);
  const double A = o.length;
  const double B = o.half_width;
  const double C = o.depth;
  PadContactSite site;
  site.location = location;
  site.angle = location_angle(o, location);
  const double s = std::sin(site.angle);
  const double c = std::cos(site.angle);
  // the point of the ellipse y = 0 whose outward normal is (sin θ, 0, −cos θ)
  const double D = std::sqrt(A * A * s * s + C * C * c * c);
  site.point = Vec3(A * A * s / D, 0.0, -C * C * c / D);
  site.normal = Vec3(s, 0.0, -c);
  // principal radii: the section ellipse's radius of curvature, and |∇F| B²/2 across
  site.radius_along = A * A * C * C / (D * D * D);
  site.radius_across = B * B / D;
  site.effective_radius = std::sqrt(site.radius_along * site.radius_across);
  site.plane.point = site.point;
  site.plane.normal = -site.normal;
  return site;
}

TetMesh make_pad_fingertip(const PadFingertipOptions& o) {
  const PadContactSite site = pad_contact_site(o, o.location);  // validates
  const double A = o.length;
  const double B = o.half_width;
  const double C = o.depth;
  const double h = o.thickness;
  const double alpha_min = -o.base_angle * kDeg;
  const double alpha_max = o.tip_angle * kDeg;
  const double beta_max = o.side_angle * kDeg;

  // element size in the contact zone from the expected contact radius
  const double a = o.contact_radius > 0.0
                       ? o.contact_radius
                       : hertz_sphere_on_plane(site.effective_radius, o.material.youngs_modulus,
                                               o.material.poissons_ratio, o.expected_force)
                             .contact_radius;
  const double h_contact = a / o.elements_across_contact;
  const double h_max = o.max_element_size > 0.0 ? o.max_element_size : h;
  const double r_fine = o.fine_zone_factor * a;
  auto target = [&](const Vec3& x) {
    const double beyond = std::max(0.0, (x - site.point).norm() - r_fine);
    return std::min(h_max, h_contact + o.growth * beyond);
  };

  // reference box: (arc length along α at β = 0) × (B β) × (depth into the layer), so that
  // reference lengths are close to physical ones; map onto the layer between the core
  // ellipsoid (A−h, B−h, C−h) and the outer one (A, B, C)
  const ArcLength arc(A, C, alpha_min, alpha_max);
  auto map = [&arc, A, B, C, h](const Vec3& ref) {
    const double alpha = arc.alpha(ref.x());
    const double beta = ref.y() / B;
    const double inward = h - ref.z();  // 0 on the outer surface, h on the core
    const double ax = A - inward;
    const double ay = B - inward;
    const double az = C - inward;
    return Vec3(ax * std::sin(alpha) * std::cos(beta), ay * std::sin(beta),
                -az * std::cos(alpha) * std::cos(beta));
  };
  internal::BisectionMesh mesh(map);
  const double width = 2.0 * B * beta_max;
  const int n_along = std::max(1, static_cast<int>(std::lround(arc.total() / h)));
  const int n_across = std::max(1, static_cast<int>(std::lround(width / h)));
  std::vector<internal::TaggedTet> tets =
      mesh.kuhn_lattice(Vec3(0.0, -0.5 * width, 0.0), {n_along, n_across, 1},
                        Vec3(arc.total() / n_along, width / n_across, h));
  mesh.refine(tets, target, "pad fingertip");

  // export: the core (reference depth coordinate exactly 0, dyadic) is fixed
  PointMatrix nodes(static_cast<Eigen::Index>(mesh.num_vertices()), 3);
  std::vector<int> fixed;
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    nodes.row(static_cast<Eigen::Index>(i)) = mesh.phys(static_cast<int>(i)).transpose();
    if (mesh.ref(static_cast<int>(i)).z() == 0.0) fixed.push_back(static_cast<int>(i));
  }
  TetMatrix tet_matrix = mesh.tet_matrix(tets);
  return TetMesh(std::move(nodes), std::move(tet_matrix), std::move(fixed));
}

}  // namespace softgrasp::fem
