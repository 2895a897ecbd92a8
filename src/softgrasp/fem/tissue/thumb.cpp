#include "softgrasp/fem/tissue/thumb.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/tissue/thumb_geometry_internal.hpp"

namespace softgrasp::fem {
namespace {

// The coefficients of the outer-surface map (see thumb.hpp).
struct ThumbMap {
  double x_c, a_base, a_tip, a_pad, b, b_pad, c_pad, c_nail, n;

  explicit ThumbMap(const ThumbAnatomy& t)
      : x_c(t.base_fraction * t.length),
        a_base(t.base_fraction * t.length),
        a_tip((1.0 - t.base_fraction) * t.length),
        a_pad(std::sqrt(t.pad_radius_along * t.pad_fraction * t.depth)),
        b(0.5 * t.width),
        b_pad(std::sqrt(t.pad_radius_across * t.pad_fraction * t.depth)),
        c_pad(t.pad_fraction * t.depth),
        c_nail((1.0 - t.pad_fraction) * t.depth),
        n(t.nail_exponent) {}

  Vec3 forward(const Vec3& u) const {
    const double w = u.z() < 0.0 ? u.z() * u.z() : 0.0;
    const double a = (1.0 - w) * (u.x() >= 0.0 ? a_tip : a_base) + w * a_pad;
    const double bb = (1.0 - w) * b + w * b_pad;
    const double z = u.z() < 0.0 ? c_pad * u.z() : c_nail * std::pow(u.z(), 2.0 / n);
    return {x_c + a * u.x(), bb * u.y(), z};
  }

  // The preimage of p (closed form: z gives u_z, then the weights give u_y and u_x).
  Vec3 inverse(const Vec3& p) const {
    const double uz = p.z() < 0.0 ? p.z() / c_pad : std::pow(p.z() / c_nail, 0.5 * n);
    const double w = uz < 0.0 ? uz * uz : 0.0;
    const double dx = p.x() - x_c;
    const double a = (1.0 - w) * (dx >= 0.0 ? a_tip : a_base) + w * a_pad;
    const double bb = (1.0 - w) * b + w * b_pad;
    return {dx / a, p.y() / bb, uz};
  }

  double smallest_semi_axis() const {
    return std::min({a_base, a_tip, a_pad, b, b_pad, c_pad, c_nail});
  }
};

Vec3 bone_center(const ThumbAnatomy& t) { return {t.bone_offset, 0.0, t.bone_height}; }
Vec3 bone_semi_axes(const ThumbAnatomy& t) {
  return {0.5 * t.bone_length, 0.5 * t.bone_width, 0.5 * t.bone_depth};
}

void check_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidInput(fmt::format("thumb anatomy.{}: must be > 0 (m), got {}", field, value));
  }
}

void check_fraction(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0 || value >= 1.0) {
    throw InvalidInput(fmt::format("thumb anatomy.{}: must be in (0, 1), got {}", field, value));
  }
}

int checked_subdivisions(int s, int max, const char* where) {
  if (s < 0 || s > max) {
    throw InvalidInput(fmt::format("{}: subdivisions must be in [0, {}], got {}", where, max, s));
  }
  return s;
}

// Distance from p to the closed surface (brute force over the faces with a bounding-sphere
// prune); returns early once below `enough`.
double distance_to_surface(const SurfaceTriangles& s, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    const Vec3 a = s.vertices.row(s.faces(f, 0)).transpose();
    const Vec3 b = s.vertices.row(s.faces(f, 1)).transpose();
    const Vec3 c = s.vertices.row(s.faces(f, 2)).transpose();
    best = std::min(best, (detail::closest_point_on_triangle(p, a, b, c) - p).norm());
  }
  return best;
}

std::vector<int> skin_layer(const TetMesh& mesh, const SurfaceTriangles& outer,
                            const std::optional<double>& thickness) {
  std::vector<int> layer(static_cast<std::size_t>(mesh.num_tets()), 0);
  if (!thickness) return layer;
  // per-face bounding spheres: a face farther than t + radius cannot be within t
  const Eigen::Index nf = outer.faces.rows();
  PointMatrix centers(nf, 3);
  Eigen::VectorXd radii(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Vec3 a = outer.vertices.row(outer.faces(f, 0)).transpose();
    const Vec3 b = outer.vertices.row(outer.faces(f, 1)).transpose();
    const Vec3 c = outer.vertices.row(outer.faces(f, 2)).transpose();
    const Vec3 m = (a + b + c) / 3.0;
    centers.row(f) = m.transpose();
    radii(f) = std::max({(a - m).norm(), (b - m).norm(), (c - m).norm()});
  }
  const double t = *thickness;
  for (Eigen::Index k = 0; k < mesh.num_tets(); ++k) {
    Vec3 g = Vec3::Zero();
    for (int j = 0; j < 4; ++j) g += mesh.nodes().row(mesh.tets()(k, j)).transpose();
    g /= 4.0;
    for (Eigen::Index f = 0; f < nf; ++f) {
      if ((centers.row(f).transpose() - g).norm() - radii(f) > t) continue;
      const Vec3 a = outer.vertices.row(outer.faces(f, 0)).transpose();
      const Vec3 b = outer.vertices.row(outer.faces(f, 1)).transpose();
      const Vec3 c = outer.vertices.row(outer.faces(f, 2)).transpose();
      if ((detail::closest_point_on_triangle(g, a, b, c) - g).norm() <= t) {
        layer[static_cast<std::size_t>(k)] = 1;
        break;
      }
    }
  }
  return layer;
}

void check_skin(const std::optional<double>& t, const char* where) {
  if (t && (!std::isfinite(*t) || *t <= 0.0)) {
    throw InvalidInput(fmt::format("{}.skin_thickness: must be > 0 (m), got {}", where, *t));
  }
}

GmshMeshOptions gmsh_options(double h, const std::string& exe, double timeout,
                             const std::string& outer_name) {
  GmshMeshOptions g;
  g.element_size = h;
  g.gmsh_executable = exe;
  g.timeout_seconds = timeout;
  g.outer_name = outer_name;
  g.core_name = "bone surface";
  return g;
}

}  // namespace

void validate(const ThumbAnatomy& t) {
  check_positive(t.length, "length");
  check_positive(t.width, "width");
  check_positive(t.depth, "depth");
  check_fraction(t.pad_fraction, "pad_fraction");
  check_fraction(t.base_fraction, "base_fraction");
  check_positive(t.pad_radius_along, "pad_radius_along");
  check_positive(t.pad_radius_across, "pad_radius_across");
  if (!std::isfinite(t.nail_exponent) || t.nail_exponent < 2.0) {
    throw InvalidInput(
        fmt::format("thumb anatomy.nail_exponent: must be >= 2, got {}", t.nail_exponent));
  }
  check_positive(t.bone_length, "bone_length");
  check_positive(t.bone_width, "bone_width");
  check_positive(t.bone_depth, "bone_depth");
  if (!std::isfinite(t.bone_offset) || !std::isfinite(t.bone_height)) {
    throw InvalidInput(
        fmt::format("thumb anatomy.bone_offset/bone_height: must be finite, got "
                    "{} and {}",
                    t.bone_offset, t.bone_height));
  }
  const ThumbMap m(t);
  if (m.b_pad > m.b) {
    throw InvalidInput(fmt::format(
        "thumb anatomy.pad_radius_across: the pad ellipse sqrt(rho2 C_pad) = {:.4g} mm exceeds "
        "half the width {:.4g} mm (rho2 = {} m); use a smaller radius or a wider pad",
        1e3 * m.b_pad, 1e3 * m.b, t.pad_radius_across));
  }
  if (m.a_pad > std::min(m.a_base, m.a_tip)) {
    throw InvalidInput(fmt::format(
        "thumb anatomy.pad_radius_along: the pad ellipse sqrt(rho1 C_pad) = {:.4g} mm exceeds "
        "the shorter half-length {:.4g} mm (rho1 = {} m)",
        1e3 * m.a_pad, 1e3 * std::min(m.a_base, m.a_tip), t.pad_radius_along));
  }
  // every point of the bone ellipsoid (sampled finely) strictly inside the outer surface
  const double margin = 0.5e-3 / m.smallest_semi_axis();
  const SurfaceTriangles sphere = detail::unit_icosphere(3);
  const Vec3 c = bone_center(t);
  const Vec3 s = bone_semi_axes(t);
  double worst = 0.0;
  Vec3 worst_point = c;
  for (Eigen::Index i = 0; i < sphere.vertices.rows(); ++i) {
    const Vec3 p = c + s.cwiseProduct(sphere.vertices.row(i).transpose());
    const double r = m.inverse(p).norm();
    if (r > worst) {
      worst = r;
      worst_point = p;
    }
  }
  if (worst > 1.0 - margin) {
    throw InvalidInput(fmt::format(
        "thumb anatomy.bone_*: the bone reaches the outer surface at ({:.4g}, {:.4g}, {:.4g}) mm "
        "(normalised radius {:.4g}, must be < {:.4g}); shrink or move the bone",
        1e3 * worst_point.x(), 1e3 * worst_point.y(), 1e3 * worst_point.z(), worst, 1.0 - margin));
  }
}

SurfaceTriangles thumb_outer_surface(const ThumbAnatomy& anatomy, int subdivisions) {
  validate(anatomy);
  SurfaceTriangles s =
      detail::unit_icosphere(checked_subdivisions(subdivisions, 6, "thumb_outer_surface"));
  const ThumbMap m(anatomy);
  for (Eigen::Index i = 0; i < s.vertices.rows(); ++i) {
    s.vertices.row(i) = m.forward(s.vertices.row(i).transpose()).transpose();
  }
  return s;
}

SurfaceTriangles thumb_bone_surface(const ThumbAnatomy& anatomy, int subdivisions) {
  validate(anatomy);
  SurfaceTriangles s =
      detail::unit_icosphere(checked_subdivisions(subdivisions, 6, "thumb_bone_surface"));
  const Vec3 c = bone_center(anatomy);
  const Vec3 a = bone_semi_axes(anatomy);
  for (Eigen::Index i = 0; i < s.vertices.rows(); ++i) {
    s.vertices.row(i) = (c + a.cwiseProduct(s.vertices.row(i).transpose())).transpose();
  }
  return s;
}

ThumbModel make_parametric_thumb(const ParametricThumbOptions& options) {
  if (options.level < 0 || options.level > 2) {
    throw InvalidInput(
        fmt::format("parametric thumb.level: must be 0, 1 or 2, got {}", options.level));
  }
  if (!std::isfinite(options.element_size) || options.element_size < 0.0) {
    throw InvalidInput(fmt::format("parametric thumb.element_size: must be >= 0 (m), got {}",
                                   options.element_size));
  }
  check_skin(options.skin_thickness, "parametric thumb");
  const ThumbAnatomy& t = options.anatomy;
  SurfaceTriangles outer = thumb_outer_surface(t, options.level + 2);
  SurfaceTriangles bone = thumb_bone_surface(t, options.level + 1);
  const double h =
      options.element_size > 0.0
          ? options.element_size
          : std::array<double, 3>{2e-3, 1.5e-3, 1e-3}[static_cast<std::size_t>(options.level)];
  TetMesh mesh = mesh_with_gmsh(
      outer, bone,
      gmsh_options(h, options.gmsh_executable, options.timeout_seconds, "parametric thumb"));
  std::vector<int> layer = skin_layer(mesh, outer, options.skin_thickness);
  const ThumbMap m(t);
  ThumbModel model{std::move(mesh),     std::move(layer), m.forward(-Vec3::UnitZ()),
                   -Vec3::UnitZ(),      Vec3::UnitZ(),    t.pad_radius_along,
                   t.pad_radius_across, std::move(outer), std::move(bone)};
  return model;
}

bool point_inside_surface(const SurfaceTriangles& s, const Vec3& p) {
  // a fixed direction with irrational-looking components avoids edges and vertices of
  // axis-aligned meshes
  const Vec3 d = Vec3(0.5773502691896258, 0.5163977794943222, 0.6324555320336759).normalized();
  int crossings = 0;
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    const Vec3 a = s.vertices.row(s.faces(f, 0)).transpose();
    const Vec3 b = s.vertices.row(s.faces(f, 1)).transpose();
    const Vec3 c = s.vertices.row(s.faces(f, 2)).transpose();
    // Möller–Trumbore
    const Vec3 e1 = b - a;
    const Vec3 e2 = c - a;
    const Vec3 q = d.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-300) continue;
    const Vec3 r = p - a;
    const double u = r.dot(q) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 w = r.cross(e1);
    const double v = d.dot(w) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(w) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

ThumbModel make_thumb_from_surface(SurfaceTriangles outer, const ThumbFromSurfaceOptions& o) {
  const char* where = "thumb from surface";
  check_skin(o.skin_thickness, where);
  if (!std::isfinite(o.bone_scale) || o.bone_scale <= 0.0 || o.bone_scale >= 1.0) {
    throw InvalidInput(
        fmt::format("{}.bone_scale: must be in (0, 1), got {}", where, o.bone_scale));
  }
  if (!std::isfinite(o.bone_clearance) || o.bone_clearance < 0.0) {
    throw InvalidInput(
        fmt::format("{}.bone_clearance: must be >= 0 (m), got {}", where, o.bone_clearance));
  }
  checked_subdivisions(o.bone_subdivisions, 5, "thumb from surface.bone_subdivisions");
  if (!o.pad_direction.allFinite() || o.pad_direction.norm() == 0.0) {
    throw InvalidInput(
        fmt::format("{}.pad_direction: must be finite and non-zero, got ({}, {}, {})", where,
                    o.pad_direction.x(), o.pad_direction.y(), o.pad_direction.z()));
  }
  if (!std::isfinite(o.element_size) || o.element_size <= 0.0) {
    throw InvalidInput(
        fmt::format("{}.element_size: must be > 0 (m), got {}", where, o.element_size));
  }
  detail::check_closed_oriented(outer, o.outer_name);
  const double volume = enclosed_volume(outer);
  if (!(volume > 0.0)) {
    throw InvalidInput(fmt::format("{}: enclosed volume must be > 0 (outward faces), got {} m^3",
                                   o.outer_name, volume));
  }

  SurfaceTriangles bone;
  if (o.bone) {
    bone = *o.bone;
    detail::check_closed_oriented(bone, "bone surface");
    for (Eigen::Index i = 0; i < bone.vertices.rows(); ++i) {
      if (!point_inside_surface(outer, bone.vertices.row(i).transpose())) {
        const auto v = bone.vertices.row(i);
        throw InvalidInput(fmt::format(
            "{}.bone: vertex {} ({:.4g}, {:.4g}, {:.4g}) mm is not inside the outer surface", where,
            i, 1e3 * v(0), 1e3 * v(1), 1e3 * v(2)));
      }
    }
  } else {
    // volume moments by the divergence theorem (tets from the origin)
    Vec3 first = Vec3::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (Eigen::Index f = 0; f < outer.faces.rows(); ++f) {
      const Vec3 a = outer.vertices.row(outer.faces(f, 0)).transpose();
      const Vec3 b = outer.vertices.row(outer.faces(f, 1)).transpose();
      const Vec3 c = outer.vertices.row(outer.faces(f, 2)).transpose();
      const double v = a.dot(b.cross(c)) / 6.0;
      first += v * (a + b + c) / 4.0;
      const Vec3 sum = a + b + c;
      second += v / 20.0 *
                (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
    }
    const Vec3 centroid = first / volume;
    const Eigen::Matrix3d cov = second / volume - centroid * centroid.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Matrix3d axes = eig.eigenvectors();
    if (axes.determinant() < 0.0) axes.col(0) = -axes.col(0);
    // an ellipsoid with semi-axes s has covariance eigenvalues s²/5
    const Vec3 semi = (5.0 * eig.eigenvalues().cwiseMax(0.0)).cwiseSqrt();
    const SurfaceTriangles sphere = detail::unit_icosphere(o.bone_subdivisions);
    double scale = o.bone_scale;
    bool fits = false;
    for (int attempt = 0; attempt < 40 && !fits; ++attempt, scale *= 0.9) {
      bone = sphere;
      fits = true;
      for (Eigen::Index i = 0; i < bone.vertices.rows() && fits; ++i) {
        const Vec3 p =
            centroid + axes * (scale * semi).cwiseProduct(sphere.vertices.row(i).transpose());
        bone.vertices.row(i) = p.transpose();
        fits = point_inside_surface(outer, p) && distance_to_surface(outer, p) >= o.bone_clearance;
      }
    }
    if (!fits) {
      throw InvalidInput(fmt::format(
          "{}: no ellipsoidal bone fits inside {} with {} m clearance; give the bone surface",
          where, o.outer_name, o.bone_clearance));
    }
  }

  // the pad: the outer vertex farthest along pad_direction, its area-weighted normal
  const Vec3 dir = o.pad_direction.normalized();
  Eigen::Index pad = 0;
  (outer.vertices * dir).maxCoeff(&pad);
  Vec3 normal = Vec3::Zero();
  for (Eigen::Index f = 0; f < outer.faces.rows(); ++f) {
    if (outer.faces(f, 0) != pad && outer.faces(f, 1) != pad && outer.faces(f, 2) != pad) continue;
    const Vec3 a = outer.vertices.row(outer.faces(f, 0)).transpose();
    const Vec3 b = outer.vertices.row(outer.faces(f, 1)).transpose();
    const Vec3 c = outer.vertices.row(outer.faces(f, 2)).transpose();
    normal += (b - a).cross(c - a);
  }
  normal.normalize();

  TetMesh mesh = mesh_with_gmsh(
      outer, bone,
      gmsh_options(o.element_size, o.gmsh_executable, o.timeout_seconds, o.outer_name));
  std::vector<int> layer = skin_layer(mesh, outer, o.skin_thickness);
  const Vec3 pad_point = outer.vertices.row(pad).transpose();
  ThumbModel model{std::move(mesh),  std::move(layer), pad_point, normal, -normal, 0.0, 0.0,
                   std::move(outer), std::move(bone)};
  return model;
}

}  // namespace softgrasp::fem
