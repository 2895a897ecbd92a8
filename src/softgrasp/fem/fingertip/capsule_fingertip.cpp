#include "softgrasp/fem/fingertip/capsule_fingertip.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/mesh/gmsh_mesher.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check(bool ok, const char* field, double value, const char* range) {
  if (!ok) {
    throw InvalidInput(
        fmt::format("capsule fingertip: {}: must be {}, got {}", field, range, value));
  }
}

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

double junction_radius(const CapsuleFingertipOptions& o) {
  return std::sqrt(o.cap_radius * o.cap_radius - o.junction_x * o.junction_x);
}

double base_x(const CapsuleFingertipOptions& o) { return o.junction_x - o.shaft_length; }

// Distance in the meridian plane from (x, r) to the segment (x0, r0)–(x1, r1).
double segment_distance(double x, double r, double x0, double r0, double x1, double r1) {
  const double dx = x1 - x0;
  const double dr = r1 - r0;
  const double t = std::clamp(((x - x0) * dx + (r - r0) * dr) / (dx * dx + dr * dr), 0.0, 1.0);
  return std::hypot(x - (x0 + t * dx), r - (r0 + t * dr));
}

// The closed outer surface: the profile (base centre → base rim → junction → cap → tip)
// revolved about x with rings of about `spacing` between vertices, adjacent rings zipped.
SurfaceTriangles revolved_surface(const CapsuleFingertipOptions& o) {
  const double h = o.surface_spacing;
  const double xb = base_x(o);
  const double rj = junction_radius(o);
  std::vector<std::pair<double, double>> profile;  // (x, ρ)
  const int nb = std::max(2, static_cast<int>(std::ceil(o.base_radius / h)));
  for (int k = 0; k < nb; ++k) profile.emplace_back(xb, o.base_radius * k / nb);
  const double shaft = std::hypot(o.shaft_length, o.base_radius - rj);
  const int ns = std::max(2, static_cast<int>(std::ceil(shaft / h)));
  for (int k = 0; k < ns; ++k) {
    const double t = static_cast<double>(k) / ns;
    profile.emplace_back(xb + t * o.shaft_length, o.base_radius + t * (rj - o.base_radius));
  }
  const double gamma_j = std::atan2(rj, o.junction_x);  // polar angle of the junction from +x
  const int nc = std::max(4, static_cast<int>(std::ceil(o.cap_radius * gamma_j / h)));
  for (int k = 0; k <= nc; ++k) {
    const double g = gamma_j * (1.0 - static_cast<double>(k) / nc);
    profile.emplace_back(o.cap_radius * std::cos(g), k == nc ? 0.0 : o.cap_radius * std::sin(g));
  }
  std::vector<Vec3> vertices;
  std::vector<std::vector<int>> rings;
  for (const auto& [x, rho] : profile) {
    const int n = rho == 0.0
                      ? 1
                      : std::max(6, static_cast<int>(std::ceil(2.0 * std::numbers::pi * rho / h)));
    std::vector<int> ring;
    for (int i = 0; i < n; ++i) {
      const double phi = 2.0 * std::numbers::pi * i / n;
      ring.push_back(static_cast<int>(vertices.size()));
      vertices.emplace_back(x, rho * std::sin(phi), -rho * std::cos(phi));
    }
    rings.push_back(std::move(ring));
  }
  std::vector<Eigen::Vector3i> faces;
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
    const std::vector<int>& a = rings[k];
    const std::vector<int>& b = rings[k + 1];
    const auto na = static_cast<int>(a.size());
    const auto nb_ = static_cast<int>(b.size());
    if (na == 1) {  // the base centre: a fan
      for (int k2 = 0; k2 < nb_; ++k2) faces.emplace_back(a[0], b[(k2 + 1) % nb_], b[k2]);
      continue;
    }
    if (nb_ == 1) {  // the tip: a fan
      for (int k2 = 0; k2 < na; ++k2) faces.emplace_back(a[k2], a[(k2 + 1) % na], b[0]);
      continue;
    }
    // advance along the ring whose next vertex comes first in angle (i/na vs j/nb)
    int i = 0;
    int j = 0;
    while (i < na || j < nb_) {
      if (i < na && (j >= nb_ || (i + 1) * nb_ <= (j + 1) * na)) {
        faces.emplace_back(a[i], a[(i + 1) % na], b[j % nb_]);
        ++i;
      } else {
        faces.emplace_back(a[i % na], b[(j + 1) % nb_], b[j]);
        ++j;
      }
    }
  }
  SurfaceTriangles s;
  s.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    s.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
  }
  s.faces.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    s.faces.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  }
  if (enclosed_volume(s) < 0.0) s.faces.col(1).swap(s.faces.col(2));
  return s;
}

}  // namespace

void validate(const CapsuleFingertipOptions& o) {
  check(positive(o.cap_radius), "cap_radius", o.cap_radius, "> 0 (m)");
  check(std::isfinite(o.junction_x) && std::abs(o.junction_x) < o.cap_radius, "junction_x",
        o.junction_x, "in (-cap_radius, cap_radius) (m)");
  check(positive(o.shaft_length), "shaft_length", o.shaft_length, "> 0 (m)");
  check(positive(o.base_radius), "base_radius", o.base_radius, "> 0 (m)");
  const double smallest = std::min({o.cap_radius, o.base_radius, junction_radius(o)});
  check(positive(o.thickness) && o.thickness < smallest, "thickness", o.thickness,
        "in (0, min(cap_radius, base_radius, junction radius)) (m)");
  const double gamma_j = std::atan2(junction_radius(o), o.junction_x) / kDeg;
  // a cap site's normal tilts by θ = 90° − polar angle: on the cap when 90° − θ < γ_j
  const double lowest = 90.0 - gamma_j;
  check(std::isfinite(o.intermediate_angle) && o.intermediate_angle > lowest &&
            o.intermediate_angle < 90.0,
        "intermediate_angle", o.intermediate_angle, "on the cap: in (90 - junction angle, 90) (deg)");
  check(std::isfinite(o.round_angle) && o.round_angle > lowest && o.round_angle < 90.0,
        "round_angle", o.round_angle, "on the cap: in (90 - junction angle, 90) (deg)");
  check(positive(o.fine_size), "fine_size", o.fine_size, "> 0 (m)");
  check(std::isfinite(o.fine_radius) && o.fine_radius >= 0.0, "fine_radius", o.fine_radius,
        ">= 0 (m)");
  check(positive(o.growth), "growth", o.growth, "> 0");
  check(positive(o.element_size) && o.element_size >= o.fine_size, "element_size",
        o.element_size, ">= fine_size (m)");
  check(positive(o.surface_spacing), "surface_spacing", o.surface_spacing, "> 0 (m)");
}

PadContactSite capsule_contact_site(const CapsuleFingertipOptions& o, PadLocation location) {
  validate(o);
  PadContactSite site;
  site.location = location;
  if (location == PadLocation::kFlat) {
    const double rj = junction_radius(o);
    const double xm = base_x(o) + 0.5 * o.shaft_length;
    const double rho = 0.5 * (o.base_radius + rj);
    const double taper = std::atan2(o.base_radius - rj, o.shaft_length);
    site.angle = taper;
    site.point = Vec3(xm, 0.0, -rho);
    site.normal = Vec3(std::sin(taper), 0.0, -std::cos(taper));
    site.radius_along = std::numeric_limits<double>::infinity();
    site.radius_across = rho / std::cos(taper);
  } else {
    const double theta =
        (location == PadLocation::kIntermediate ? o.intermediate_angle : o.round_angle) * kDeg;
    site.angle = theta;
    site.normal = Vec3(std::sin(theta), 0.0, -std::cos(theta));
    site.point = o.cap_radius * site.normal;
    site.radius_along = o.cap_radius;
    site.radius_across = o.cap_radius;
  }
  site.effective_radius = std::sqrt(site.radius_along * site.radius_across);
  site.plane.point = site.point;
  site.plane.normal = -site.normal;
  return site;
}

double capsule_depth(const CapsuleFingertipOptions& o, const Vec3& p) {
  const double r = std::hypot(p.y(), p.z());
  const double rj = junction_radius(o);
  const double shaft =
      segment_distance(p.x(), r, base_x(o), o.base_radius, o.junction_x, rj);
  // the cap arc: polar angles from 0 (tip) to γ_j (junction)
  const double gamma = std::atan2(r, p.x());
  const double gamma_j = std::atan2(rj, o.junction_x);
  const double cap = gamma <= gamma_j ? std::abs(o.cap_radius - std::hypot(p.x(), r))
                                      : std::hypot(p.x() - o.junction_x, r - rj);
  const double distance = std::min(shaft, cap);
  // inside: in front of the shaft's cone line and within the cap's sphere (or behind it)
  const double cone_r = o.base_radius + (std::clamp(p.x(), base_x(o), o.junction_x) - base_x(o)) /
                                            o.shaft_length * (rj - o.base_radius);
  const bool inside = p.x() <= o.junction_x ? r <= cone_r : std::hypot(p.x(), r) <= o.cap_radius;
  return inside ? distance : -distance;
}

TetMesh make_capsule_fingertip(const CapsuleFingertipOptions& o) {
  validate(o);
  const PadContactSite site = capsule_contact_site(o, o.location);
  GmshMeshOptions g;
  g.element_size = o.element_size;
  g.remesh_surface = true;
  g.fixed_plane = FixedPlane{Vec3(base_x(o), 0.0, 0.0), -Vec3::UnitX(), 1e-7 * o.cap_radius};
  g.refinement = RefinementZone{site.point, o.fine_size, o.fine_radius, o.growth};
  g.gmsh_executable = o.gmsh_executable;
  g.outer_name = "capsule fingertip surface";
  const TetMesh base = mesh_with_gmsh(revolved_surface(o), std::nullopt, g);
  // the rigid core: every node at depth ≥ h (1 nm slack for round-off), plus the base face
  std::vector<int> fixed = base.fixed_nodes();
  for (Eigen::Index i = 0; i < base.num_nodes(); ++i) {
    if (capsule_depth(o, base.nodes().row(i).transpose()) >= o.thickness - 1e-9) {
      fixed.push_back(static_cast<int>(i));
    }
  }
  return TetMesh(base.nodes(), base.tets(), std::move(fixed));
}

}  // namespace softgrasp::fem
