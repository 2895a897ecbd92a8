#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "softgrasp/fem/fingertip/bisection_mesh.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {
namespace {

// Cube [−1,1]³ → unit ball; faces go to the sphere.
Vec3 cube_to_ball(const Vec3& p) {
  const double x2 = p.x() * p.x();
  const double y2 = p.y() * p.y();
  const double z2 = p.z() * p.z();
  return {p.x() * std::sqrt(1.0 - y2 / 2.0 - z2 / 2.0 + y2 * z2 / 3.0),
          p.y() * std::sqrt(1.0 - z2 / 2.0 - x2 / 2.0 + z2 * x2 / 3.0),
          p.z() * std::sqrt(1.0 - x2 / 2.0 - y2 / 2.0 + x2 * y2 / 3.0)};
}

void check_option(bool ok, const char* field, double value, const char* range) {
  if (!ok) {
    throw InvalidInput(
        fmt::format("SphereFingertipOptions.{}: must be {}, got {}", field, range, value));
  }
}

}  // namespace

TetMesh make_sphere_fingertip(const SphereFingertipOptions& o) {
  check_option(std::isfinite(o.radius) && o.radius > 0.0, "radius", o.radius, "> 0 (m)");
  check_option(
      std::isfinite(o.contact_radius) && o.contact_radius > 0.0 && o.contact_radius <= o.radius,
      "contact_radius", o.contact_radius, "in (0, radius] (m)");
  check_option(std::isfinite(o.elements_across_contact) && o.elements_across_contact >= 1.0 &&
                   o.elements_across_contact <= 200.0,
               "elements_across_contact", o.elements_across_contact, "in [1, 200]");
  check_option(std::isfinite(o.fine_zone_factor) && o.fine_zone_factor >= 1.0, "fine_zone_factor",
               o.fine_zone_factor, ">= 1");
  check_option(std::isfinite(o.growth) && o.growth > 0.0, "growth", o.growth, "> 0");
  check_option(std::isfinite(o.max_element_size) && o.max_element_size >= 0.0, "max_element_size",
               o.max_element_size, ">= 0 (m, 0 = R/2)");

  const double h_contact = o.contact_radius / o.elements_across_contact;
  const double h_max = o.max_element_size > 0.0 ? o.max_element_size : 0.5 * o.radius;
  const double r_fine = o.fine_zone_factor * o.contact_radius;
  const Vec3 pole(0.0, 0.0, -o.radius);
  // target longest edge at a point: h_contact in the surface layer of the contact zone, growing
  // linearly with the distance beyond the zone and with the depth below the surface
  auto target = [&](const Vec3& x) {
    const double beyond = std::max(0.0, (x - pole).norm() - r_fine);
    const double depth = std::max(0.0, o.radius - x.norm());
    return std::min(h_max, h_contact + o.growth * (beyond + depth));
  };

  // Kuhn lattice of [−1,1]²×[−1,0], cells of size 1/2, refined by conforming bisection until
  // every tet's longest edge meets the target size at its corner nearest the pole
  const double radius = o.radius;
  internal::BisectionMesh mesh(
      [radius](const Vec3& ref) -> Vec3 { return radius * cube_to_ball(ref); });
  std::vector<internal::TaggedTet> tets =
      mesh.kuhn_lattice(Vec3(-1.0, -1.0, -1.0), {4, 4, 2}, Vec3(0.5, 0.5, 0.5));
  mesh.refine(tets, target, "sphere fingertip");

  // export: positively oriented tets; the flat face z = 0 (exact in the dyadic reference
  // coordinates) is fixed
  PointMatrix nodes(static_cast<Eigen::Index>(mesh.num_vertices()), 3);
  std::vector<int> fixed;
  for (std::size_t i = 0; i < mesh.num_vertices(); ++i) {
    Vec3 p = mesh.phys(static_cast<int>(i));
    if (mesh.ref(static_cast<int>(i)).z() == 0.0) {
      p.z() = 0.0;
      fixed.push_back(static_cast<int>(i));
    }
    nodes.row(static_cast<Eigen::Index>(i)) = p.transpose();
  }
  TetMatrix tet_matrix = mesh.tet_matrix(tets);
  return TetMesh(std::move(nodes), std::move(tet_matrix), std::move(fixed));
}

}  // namespace softgrasp::fem
