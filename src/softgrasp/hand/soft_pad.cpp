#include "softgrasp/hand/soft_pad.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/mesh/mesh_readers.hpp"

namespace softgrasp::hand {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The parametric pad's outer surface S(α, β) and its derivatives (fem/fingertip/pad_fingertip.hpp).
struct Ellipsoid {
  double a, b, c;
  Vec3 point(double al, double be) const {
    return {a * std::sin(al) * std::cos(be), b * std::sin(be), -c * std::cos(al) * std::cos(be)};
  }
  Vec3 d_alpha(double al, double be) const {
    return {a * std::cos(al) * std::cos(be), 0.0, c * std::sin(al) * std::cos(be)};
  }
  Vec3 d_beta(double al, double be) const {
    return {-a * std::sin(al) * std::sin(be), b * std::cos(be), c * std::cos(al) * std::sin(be)};
  }
  // outward normal: the gradient of (x/a)² + (y/b)² + (z/c)²
  Vec3 normal(double al, double be) const {
    const Vec3 p = point(al, be);
    return Vec3(p.x() / (a * a), p.y() / (b * b), p.z() / (c * c)).normalized();
  }
};

Ellipsoid ellipsoid_of(const fem::PadFingertipOptions& o) {
  return {o.length, o.half_width, o.depth};
}

bool is_rigid(const Eigen::Isometry3d& x) {
  return x.matrix().allFinite() &&
         (x.linear().transpose() * x.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         x.linear().determinant() > 0.0;
}

// n+1 values from lo to hi including 0 when lo < 0 < hi, steps of at most `step`.
std::vector<double> grid_through_zero(double lo, double hi, double step) {
  std::vector<double> values;
  auto add_range = [&](double from, double to, bool include_first) {
    const int n = std::max(1, static_cast<int>(std::ceil((to - from) / step - 1e-9)));
    for (int i = include_first ? 0 : 1; i <= n; ++i) {
      values.push_back(from + (to - from) * static_cast<double>(i) / n);
    }
  };
  if (lo < 0.0 && hi > 0.0) {
    add_range(lo, 0.0, true);
    add_range(0.0, hi, false);
  } else {
    add_range(lo, hi, true);
  }
  return values;
}

object::TriangleMesh parametric_surface(const fem::PadFingertipOptions& o, double max_edge) {
  const Ellipsoid e = ellipsoid_of(o);
  const double reach = std::max({o.length, o.half_width, o.depth});
  const std::vector<double> alphas =
      grid_through_zero(-o.base_angle * kDeg, o.tip_angle * kDeg, max_edge / reach);
  const std::vector<double> betas =
      grid_through_zero(-o.side_angle * kDeg, o.side_angle * kDeg, max_edge / reach);
  const auto na = static_cast<Eigen::Index>(alphas.size());
  const auto nb = static_cast<Eigen::Index>(betas.size());
  PointMatrix vertices(na * nb, 3);
  for (Eigen::Index i = 0; i < na; ++i) {
    for (Eigen::Index j = 0; j < nb; ++j) {
      vertices.row(i * nb + j) =
          e.point(alphas[static_cast<std::size_t>(i)], betas[static_cast<std::size_t>(j)])
              .transpose();
    }
  }
  // (S_α × S_β) points along −normal for this parametrisation: check once and orient faces so
  // that (b−a)×(c−a) points out of the pad
  const bool flip = e.d_alpha(0.1, 0.1).cross(e.d_beta(0.1, 0.1)).dot(e.normal(0.1, 0.1)) < 0.0;
  object::FaceMatrix faces(2 * (na - 1) * (nb - 1), 3);
  Eigen::Index f = 0;
  for (Eigen::Index i = 0; i + 1 < na; ++i) {
    for (Eigen::Index j = 0; j + 1 < nb; ++j) {
      const int v00 = static_cast<int>(i * nb + j), v10 = static_cast<int>((i + 1) * nb + j);
      const int v01 = v00 + 1, v11 = v10 + 1;
      if (flip) {
        faces.row(f++) << v00, v01, v11;
        faces.row(f++) << v00, v11, v10;
      } else {
        faces.row(f++) << v00, v10, v11;
        faces.row(f++) << v00, v11, v01;
      }
    }
  }
  return object::TriangleMesh(std::move(vertices), std::move(faces));
}

object::TriangleMesh free_boundary_surface(const fem::TetMesh& mesh, const std::string& path) {
  const fem::TriangleMatrix& boundary = mesh.boundary_faces();
  std::vector<int> new_index(static_cast<std::size_t>(mesh.num_nodes()), -1);
  std::vector<Eigen::Index> kept;
  int num_vertices = 0;
  for (Eigen::Index f = 0; f < boundary.rows(); ++f) {
    if (mesh.is_fixed(boundary(f, 0)) && mesh.is_fixed(boundary(f, 1)) &&
        mesh.is_fixed(boundary(f, 2))) {
      continue;
    }
    kept.push_back(f);
    for (int k = 0; k < 3; ++k) {
      int& v = new_index[static_cast<std::size_t>(boundary(f, k))];
      if (v < 0) v = num_vertices++;
    }
  }
  if (kept.empty()) {
    throw InvalidInput(fmt::format("soft pad mesh file {}: every boundary face is fixed", path));
  }
  PointMatrix vertices(num_vertices, 3);
  for (Eigen::Index n = 0; n < mesh.num_nodes(); ++n) {
    const int v = new_index[static_cast<std::size_t>(n)];
    if (v >= 0) vertices.row(v) = mesh.nodes().row(n);
  }
  object::FaceMatrix faces(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      faces(static_cast<Eigen::Index>(i), k) =
          new_index[static_cast<std::size_t>(boundary(kept[i], k))];
    }
  }
  return object::TriangleMesh(std::move(vertices), std::move(faces));
}

object::TriangleMesh mesh_file_surface(const std::string& path) {
  fem::GmshReadOptions options;
  options.require_fixed_group = false;
  return free_boundary_surface(fem::read_gmsh(path, options).mesh, path);
}

// The pad's surface from its in-memory mesh or its mesh file.
object::TriangleMesh mesh_pad_surface(const SoftPad& pad) {
  return pad.mesh ? free_boundary_surface(*pad.mesh, "(in-memory mesh)")
                  : mesh_file_surface(pad.mesh_file);
}

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection §5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double tilt_deg(const Vec3& n) { return std::atan2(n.x(), -n.z()) / kDeg; }

double parametric_angle(const fem::PadFingertipOptions& o, const Vec3& p) {
  const Ellipsoid e = ellipsoid_of(o);
  const double a_lo = -o.base_angle * kDeg, a_hi = o.tip_angle * kDeg;
  const double b_lo = -o.side_angle * kDeg, b_hi = o.side_angle * kDeg;
  auto dist2 = [&](double al, double be) { return (e.point(al, be) - p).squaredNorm(); };
  // grid search (2° steps), then projected Gauss–Newton with backtracking
  double best_a = 0.0, best_b = 0.0, best = std::numeric_limits<double>::infinity();
  const int na = 80, nb = 60;
  for (int i = 0; i <= na; ++i) {
    for (int j = 0; j <= nb; ++j) {
      const double al = a_lo + (a_hi - a_lo) * i / na, be = b_lo + (b_hi - b_lo) * j / nb;
      const double d = dist2(al, be);
      if (d < best) {
        best = d;
        best_a = al;
        best_b = be;
      }
    }
  }
  for (int iter = 0; iter < 50; ++iter) {
    const Vec3 r = e.point(best_a, best_b) - p;
    Eigen::Matrix<double, 3, 2> jac;
    jac.col(0) = e.d_alpha(best_a, best_b);
    jac.col(1) = e.d_beta(best_a, best_b);
    const Eigen::Vector2d step = (jac.transpose() * jac).ldlt().solve(-jac.transpose() * r);
    double t = 1.0;
    bool improved = false;
    for (int k = 0; k < 30 && !improved; ++k, t *= 0.5) {
      const double al = std::clamp(best_a + t * step(0), a_lo, a_hi);
      const double be = std::clamp(best_b + t * step(1), b_lo, b_hi);
      const double d = dist2(al, be);
      if (d < best) {
        best = d;
        best_a = al;
        best_b = be;
        improved = true;
      }
    }
    if (!improved || step.norm() < 1e-13) break;
  }
  return tilt_deg(e.normal(best_a, best_b));
}

}  // namespace

void validate(const SoftPad& pad, const std::string& where) {
  if (pad.mesh_file.empty() && !pad.mesh) {
    try {
      (void)fem::pad_contact_site(pad.pad, fem::PadLocation::kFlat);
    } catch (const InvalidInput& e) {
      throw InvalidInput(fmt::format("{}.pad: {}", where, e.what()));
    }
  }
  if (!is_rigid(pad.placement)) {
    throw InvalidInput(fmt::format("{}.placement: must be a finite rigid transform", where));
  }
  fem::validate(pad.material, where + ".material");
  if (pad.materials) {
    if (!pad.mesh) {
      throw InvalidInput(fmt::format(
          "{}.materials: per-tet materials need the in-memory mesh (mesh is unset{})", where,
          pad.mesh_file.empty() ? "" : fmt::format(", mesh_file \"{}\"", pad.mesh_file)));
    }
    fem::validate(*pad.materials, *pad.mesh, where + ".materials");
  }
  if (pad.friction_material.empty()) {
    throw InvalidInput(fmt::format("{}.friction_material: must not be empty", where));
  }
}

object::TriangleMesh pad_surface(const SoftPad& pad, double max_edge) {
  validate(pad);
  if (!std::isfinite(max_edge) || max_edge <= 0.0) {
    throw InvalidInput(fmt::format("pad_surface: max_edge must be > 0 (m), got {}", max_edge));
  }
  const object::TriangleMesh surface = pad.mesh_file.empty() && !pad.mesh
                                           ? parametric_surface(pad.pad, max_edge)
                                           : mesh_pad_surface(pad);
  return surface.transformed(pad.placement);
}

double pad_location_angle(const SoftPad& pad, const Vec3& point_in_link) {
  validate(pad);
  if (!point_in_link.allFinite()) {
    throw InvalidInput(fmt::format("pad_location_angle: point must be finite, got ({}, {}, {})",
                                   point_in_link.x(), point_in_link.y(), point_in_link.z()));
  }
  const Vec3 p = pad.placement.inverse() * point_in_link;
  if (pad.mesh_file.empty() && !pad.mesh) return parametric_angle(pad.pad, p);
  const object::TriangleMesh surface = mesh_pad_surface(pad);
  double best = std::numeric_limits<double>::infinity();
  Eigen::Index best_face = 0;
  for (Eigen::Index f = 0; f < surface.num_faces(); ++f) {
    const auto& v = surface.vertices();
    const auto& t = surface.faces();
    const Vec3 q = closest_on_triangle(p, v.row(t(f, 0)).transpose(), v.row(t(f, 1)).transpose(),
                                       v.row(t(f, 2)).transpose());
    const double d = (q - p).squaredNorm();
    if (d < best) {
      best = d;
      best_face = f;
    }
  }
  return tilt_deg(surface.face_normal(best_face));
}

}  // namespace softgrasp::hand
