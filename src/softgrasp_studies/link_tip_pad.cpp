#include "softgrasp/studies/link_tip_pad.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/io/inventor.hpp"

namespace softgrasp::studies {
namespace {

// Vertices closer than this along the axis belong to one ring; a ring's radii and its centre's
// distance from the axis agree within it (CAD tessellations put ring vertices exactly on circles;
// the file's coordinates carry 5-6 digits of mm).
constexpr double kRingTolerance = 2e-6;  // m
// A ring is on the cap sphere when its distance from the centre is R within this.
constexpr double kCapTolerance = 5e-5;  // m

struct Ring {
  double t = 0.0;       // axial coordinate (m)
  double radius = 0.0;  // mean distance from the axis (m)
  double spread = 0.0;  // largest radius − smallest
  int vertices = 0;
};

// Connected components of the mesh's vertices (through its faces).
std::vector<std::vector<int>> components(const object::TriangleMesh& mesh) {
  const auto n = static_cast<int>(mesh.vertices().rows());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int a) {
    while (parent[static_cast<std::size_t>(a)] != a) {
      a = parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    }
    return a;
  };
  for (Eigen::Index f = 0; f < mesh.faces().rows(); ++f) {
    for (int k = 0; k < 2; ++k) {
      const int a = find(mesh.faces()(f, k));
      const int b = find(mesh.faces()(f, k + 1));
      if (a != b) parent[static_cast<std::size_t>(a)] = b;
    }
  }
  std::vector<std::vector<int>> groups(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) groups[static_cast<std::size_t>(find(i))].push_back(i);
  std::erase_if(groups, [](const std::vector<int>& g) { return g.empty(); });
  return groups;
}

// The rings of `points` about the line (c, a), or nullopt when some group of equal t is not a
// circle centred on the line.
std::optional<std::vector<Ring>> rings_about(const std::vector<Vec3>& points, const Vec3& c,
                                             const Vec3& a) {
  std::vector<std::pair<double, Vec3>> tv;
  for (const Vec3& p : points) tv.emplace_back((p - c).dot(a), p);
  std::sort(tv.begin(), tv.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<Ring> rings;
  std::size_t k = 0;
  while (k < tv.size()) {
    std::size_t e = k;
    Vec3 centre = Vec3::Zero();
    while (e < tv.size() && tv[e].first - tv[k].first <= kRingTolerance) centre += tv[e++].second;
    centre /= static_cast<double>(e - k);
    Ring r;
    r.t = tv[k].first;
    r.vertices = static_cast<int>(e - k);
    const Vec3 axis_point = c + ((centre - c).dot(a)) * a;
    if ((centre - axis_point).norm() > kRingTolerance && r.vertices > 1) return std::nullopt;
    double lo = 1e300;
    double hi = 0.0;
    for (std::size_t i = k; i < e; ++i) {
      const Vec3 d = tv[i].second - c;
      const double rho = (d - d.dot(a) * a).norm();
      lo = std::min(lo, rho);
      hi = std::max(hi, rho);
      r.radius += rho;
    }
    r.radius /= static_cast<double>(e - k);
    r.spread = hi - lo;
    if (r.spread > kRingTolerance) return std::nullopt;
    rings.push_back(r);
    k = e;
  }
  return rings;
}

}  // namespace

LinkTipFit fit_link_tip(const std::filesystem::path& file,
                        const fem::CapsuleFingertipOptions& meshing) {
  return fit_link_tip(io::read_inventor_file(file, 1e-3, "graspit link"), file.string(), meshing);
}

LinkTipFit fit_link_tip(const object::TriangleMesh& mesh, const std::string& name,
                        const fem::CapsuleFingertipOptions& meshing) {
  const std::string where = fmt::format("link tip {}", name);
  const std::filesystem::path file = name;
  std::optional<LinkTipFit> best;
  for (const std::vector<int>& group : components(mesh)) {
    if (group.size() < 10) continue;
    std::vector<Vec3> points;
    Vec3 c = Vec3::Zero();
    for (int i : group) {
      points.emplace_back(mesh.vertices().row(i).transpose());
      c += points.back();
    }
    c /= static_cast<double>(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Vec3& p : points) cov += (p - c) * (p - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    for (int k = 0; k < 3; ++k) {
      Vec3 a = eig.eigenvectors().col(k).normalized();
      std::optional<std::vector<Ring>> rings = rings_about(points, c, a);
      if (!rings || rings->size() < 4) continue;
      // the tip: a single vertex at an end (the far end from the file's origin when both are)
      const bool tip_high = rings->back().vertices == 1;
      const bool tip_low = rings->front().vertices == 1;
      if (!tip_high && !tip_low) continue;
      bool high = tip_high;
      if (tip_high && tip_low) high = (c + rings->back().t * a).norm() >= (c + rings->front().t * a).norm();
      if (!high) {
        a = -a;
        for (Ring& r : *rings) r.t = -r.t;
        std::reverse(rings->begin(), rings->end());
      }
      // from the tip down: the cap sphere centred on the axis at t_c through the tip
      const double ta = rings->back().t;
      const std::size_t m = rings->size() - 1;  // rings other than the tip vertex
      double tc = 0.0;
      std::size_t on_cap = 0;
      double residual = 0.0;
      for (std::size_t n = 1; n <= m; ++n) {
        // centre estimate from the n rings nearest the tip: t_c = (t_a² − t² − r²)/(2(t_a − t))
        double sum = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
          const Ring& r = (*rings)[m - 1 - j];
          sum += (ta * ta - r.t * r.t - r.radius * r.radius) / (2.0 * (ta - r.t));
        }
        const double est = sum / static_cast<double>(n);
        double worst = 0.0;
        for (std::size_t j = 0; j < n; ++j) {
          const Ring& r = (*rings)[m - 1 - j];
          worst = std::max(worst, std::abs(std::hypot(r.radius, r.t - est) - (ta - est)) +
                                      r.spread);
        }
        if (worst > kCapTolerance) break;
        tc = est;
        on_cap = n;
        residual = worst;
      }
      if (on_cap < 2 || on_cap + 1 > m) continue;  // needs a cap and a shaft below it
      const Ring& junction = (*rings)[m - on_cap];
      const Ring& base = rings->front();
      if (!(junction.t - base.t > 0.0)) continue;
      // shaft rings between base and junction: distance from the cone line
      double shaft_residual = 0.0;
      for (std::size_t j = 1; j < m - on_cap; ++j) {
        const Ring& r = (*rings)[j];
        const double u = (r.t - base.t) / (junction.t - base.t);
        shaft_residual = std::max(
            shaft_residual, std::abs(r.radius - (base.radius + u * (junction.radius - base.radius))));
      }
      LinkTipFit fit;
      fit.file = file;
      fit.capsule = meshing;
      fit.capsule.cap_radius = ta - tc;
      fit.capsule.junction_x = junction.t - tc;
      fit.capsule.shaft_length = junction.t - base.t;
      fit.capsule.base_radius = base.radius;
      fit.component_vertices = static_cast<int>(group.size());
      fit.rings = static_cast<int>(m);
      fit.cap_rings = static_cast<int>(on_cap);
      for (const Ring& r : *rings) fit.vertices_per_ring = std::max(fit.vertices_per_ring, r.vertices);
      fit.cap_residual = residual;
      fit.shaft_residual = shaft_residual;
      fit.center_in_file = c + tc * a;
      fit.axis_in_file = a;
      // the component whose tip is farthest from the file's origin
      const double reach = (fit.center_in_file + fit.capsule.cap_radius * a).norm();
      if (!best || reach > (best->center_in_file + best->capsule.cap_radius * best->axis_in_file).norm()) {
        best = fit;
      }
      break;
    }
  }
  if (!best) {
    throw InvalidInput(fmt::format(
        "{}: no closed component is a solid of revolution with a round tip (rings of equal "
        "radius about one axis, a tip vertex, a spherical cap and a shaft)",
        where));
  }
  try {
    fem::validate(best->capsule);
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: the fitted shape cannot be meshed: {}", where, e.what()));
  }
  return *best;
}

std::vector<LinkTipSolve> solve_link_tip(const LinkTipFit& fit, const LinkTipPadOptions& o) {
  if (!(std::isfinite(o.normal_force) && o.normal_force > 0.0)) {
    throw InvalidInput(fmt::format("link tip pad: normal_force: must be > 0, got {}", o.normal_force));
  }
  if (!(std::isfinite(o.cube_edge) && o.cube_edge > 0.0)) {
    throw InvalidInput(fmt::format("link tip pad: cube_edge: must be > 0, got {}", o.cube_edge));
  }
  if (o.max_iterations < 1) {
    throw InvalidInput(
        fmt::format("link tip pad: max_iterations: must be >= 1, got {}", o.max_iterations));
  }
  if (!(std::isfinite(o.friction_coefficient) && o.friction_coefficient > 0.0)) {
    throw InvalidInput(fmt::format("link tip pad: friction_coefficient: must be > 0, got {}",
                                   o.friction_coefficient));
  }
  std::vector<LinkTipSolve> solves;
  for (fem::PadLocation location : o.locations) {
    fem::CapsuleFingertipOptions m = fit.capsule;
    m.location = location;
    const fem::TetMesh mesh = fem::make_capsule_fingertip(m);
    LinkTipSolve s;
    s.normal_force = o.normal_force;
    s.site = fem::capsule_contact_site(m, location);
    s.mesh_nodes = static_cast<int>(mesh.num_nodes());
    fem::LinearContactSolver solver(mesh, o.material);
    fem::PlaneContactOptions po;
    po.normal_force = o.normal_force;
    po.friction_coefficient = o.friction_coefficient;
    po.max_iterations = o.max_iterations;
    s.result = solver.solve(s.site.plane, po);
    solves.push_back(std::move(s));
  }
  return solves;
}

GridPatch place_link_tip_patch(const LinkTipSolve& s, const Eigen::Isometry3d& to_a,
                               const Eigen::Isometry3d& to_b) {
  GridPatch g;
  g.location = s.site.location;
  g.angle = s.site.angle;
  g.status = s.result.status;
  g.mesh_nodes = s.mesh_nodes;
  if (s.result.status != fem::SolveStatus::kConverged) return g;
  const fem::ContactPatch& patch = s.result.patch;
  const Vec3 advance = s.result.approach * s.site.plane.normal.normalized();
  g.e_z = patch.e_z;
  g.contact_radius = patch.contact_radius;
  g.pressure_center_a = to_a * (patch.pressure_center - advance);
  g.pressure_center_b = to_b * (patch.pressure_center - advance);
  g.boundary_a.resize(patch.hull_world.rows(), 3);
  g.boundary_b.resize(patch.hull_world.rows(), 3);
  for (Eigen::Index i = 0; i < patch.hull_world.rows(); ++i) {
    const Vec3 x = patch.hull_world.row(i).transpose() - advance;
    g.boundary_a.row(i) = (to_a * x).transpose();
    g.boundary_b.row(i) = (to_b * x).transpose();
  }
  return g;
}

GridPad link_tip_grid_pad(const LinkTipFit& fit, const LinkTipPadOptions& o) {
  return link_tip_grid_pad(fit, solve_link_tip(fit, o), o.cube_edge);
}

GridPad link_tip_grid_pad(const LinkTipFit& fit, const std::vector<LinkTipSolve>& solves,
                          double cube_edge) {
  const auto& c = fit.capsule;
  GridPad pad;
  pad.name = "graspit-link3";
  pad.description = fmt::format(
      "the round tip of {} (shaft radius {:.2f} → {:.2f} mm over {:.1f} mm, cap radius {:.2f} mm; "
      "{} rings of {} vertices, cap residual {:.3f} mm), {:g} mm layer, meshed by gmsh, placed on "
      "the face centres",
      fit.file.filename().string(), c.base_radius * 1e3,
      std::sqrt(c.cap_radius * c.cap_radius - c.junction_x * c.junction_x) * 1e3,
      c.shaft_length * 1e3, c.cap_radius * 1e3, fit.rings, fit.vertices_per_ring,
      fit.cap_residual * 1e3, c.thickness * 1e3);
  pad.mu_independent = true;
  for (const LinkTipSolve& s : solves) {
    pad.normal_force = s.normal_force;
    // pad frame → object: n ↦ −e_x, e_y ↦ e_y, n × e_y ↦ −e_z; the site onto the face centre
    const Vec3 n = s.site.normal.normalized();
    Eigen::Matrix3d pad_axes;
    pad_axes << n, Vec3::UnitY(), n.cross(Vec3::UnitY());
    Eigen::Matrix3d object_axes;
    object_axes << -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitZ();
    Eigen::Isometry3d to_a = Eigen::Isometry3d::Identity();
    to_a.linear() = object_axes * pad_axes.transpose();
    to_a.translation() = Vec3(cube_edge / 2.0, 0.0, 0.0) - to_a.linear() * s.site.point;
    Eigen::Isometry3d mirror = Eigen::Isometry3d::Identity();
    mirror.linear() = Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal();
    pad.patches.push_back(place_link_tip_patch(s, to_a, mirror * to_a));
  }
  return pad;
}

}  // namespace softgrasp::studies
