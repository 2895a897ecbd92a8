#include "softgrasp/fem/contact/plane_contact.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <unordered_map>

#include "softgrasp/fem/contact/contact_patch_internal.hpp"
#include "softgrasp/fem/contact/linear_contact_impl.hpp"
#include "softgrasp/fem/linalg/projected_cg.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/stiffness_pattern.hpp"

namespace softgrasp::fem {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kMaxIterations:
      return "max_iterations";
    case SolveStatus::kFactorizationFailed:
      return "factorization_failed";
    case SolveStatus::kSingularContact:
      return "singular_contact";
    case SolveStatus::kInvertedElement:
      return "inverted_element";
  }
  return "unknown";
}

LinearContactSolver::LinearContactSolver(TetMesh mesh, const ElasticMaterial& material) {
  validate(material, "LinearContactSolver: material");
  MaterialField field = uniform_material_field(mesh, material);
  impl_ = std::make_unique<Impl>(std::move(mesh), std::move(field));
}

LinearContactSolver::LinearContactSolver(TetMesh mesh, MaterialField field) {
  validate(field, mesh, "LinearContactSolver: material field");
  impl_ = std::make_unique<Impl>(std::move(mesh), std::move(field));
}

LinearContactSolver::Impl::Impl(TetMesh m, MaterialField f)
    : mesh(std::move(m)), field(std::move(f)), material(field.materials.front()) {
  Impl& s = *this;
  if (s.mesh.fixed_nodes().empty()) {
    throw InvalidInput(fmt::format(
        "LinearContactSolver: the mesh has no fixed nodes ({} nodes); the body would be free to "
        "move rigidly, fix its core (e.g. a Gmsh physical group \"fixed\")",
        s.mesh.num_nodes()));
  }
  s.K = assemble_stiffness(s.mesh, s.field);
  const Eigen::Index n = s.mesh.num_nodes();
  s.free_index.assign(static_cast<std::size_t>(3 * n), -1);
  int next = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (s.mesh.is_fixed(static_cast<int>(i))) continue;
    for (int k = 0; k < 3; ++k) s.free_index[static_cast<std::size_t>(3 * i + k)] = next++;
  }
  s.num_free = next;
  // K_ff: keep the free rows and columns (lower triangle)
  const Eigen::SparseMatrix<double> Kff = internal::free_lower(s.K, s.free_index, s.num_free);
  const auto t0 = std::chrono::steady_clock::now();
  if (s.num_free > 0) s.cholesky.factorize(Kff);
  s.factor_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  s.candidate_pos.assign(static_cast<std::size_t>(n), -1);
  for (int i : s.mesh.boundary_nodes()) {
    if (s.mesh.is_fixed(i)) continue;
    s.candidate_pos[static_cast<std::size_t>(i)] = static_cast<int>(s.candidates.size());
    s.candidates.push_back(i);
  }
  const Vec3 lo = s.mesh.nodes().colwise().minCoeff().transpose();
  const Vec3 hi = s.mesh.nodes().colwise().maxCoeff().transpose();
  s.length_scale = (hi - lo).norm();
}

LinearContactSolver::~LinearContactSolver() = default;
LinearContactSolver::LinearContactSolver(LinearContactSolver&&) noexcept = default;
LinearContactSolver& LinearContactSolver::operator=(LinearContactSolver&&) noexcept = default;

const TetMesh& LinearContactSolver::mesh() const { return impl_->mesh; }
const ElasticMaterial& LinearContactSolver::material() const { return impl_->material; }
const MaterialField& LinearContactSolver::material_field() const { return impl_->field; }
const Eigen::SparseMatrix<double>& LinearContactSolver::stiffness() const { return impl_->K; }
double LinearContactSolver::factorization_seconds() const { return impl_->factor_seconds; }
const char* LinearContactSolver::sparse_solver_name() { return internal::SparseCholesky::name(); }

// Canonical tangents of REFERENCES §1 for the contact normal n.
void internal::canonical_tangents(const Vec3& n, Vec3* t1, Vec3* t2) {
  const Vec3 a = std::abs(n.x()) >= 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  *t1 = n.cross(a).normalized();
  *t2 = n.cross(*t1);
}

namespace internal {

// Area of the part of triangle (p[0..2]) where the linearly interpolated φ is negative.
double negative_part_area(const std::array<Eigen::Vector2d, 3>& p,
                          const std::array<double, 3>& phi) {
  std::vector<Eigen::Vector2d> poly;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3;
    if (phi[i] < 0.0) poly.push_back(p[i]);
    if ((phi[i] < 0.0) != (phi[j] < 0.0)) {
      const double t = phi[i] / (phi[i] - phi[j]);
      poly.push_back(p[i] + t * (p[j] - p[i]));
    }
  }
  double area = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * std::abs(area);
}

namespace {
double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

// Andrew's monotone chain: indices into pts of the convex hull, counter-clockwise.
std::vector<std::size_t> convex_hull_2d(const std::vector<Eigen::Vector2d>& pts) {
  std::vector<std::size_t> order(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return pts[a].x() < pts[b].x() || (pts[a].x() == pts[b].x() && pts[a].y() < pts[b].y());
  });
  if (pts.size() < 3) return order;
  std::vector<std::size_t> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    while (k >= 2 && cross2(pts[hull[k - 2]], pts[hull[k - 1]], pts[order[i]]) <= 0.0) --k;
    hull[k++] = order[i];
  }
  for (std::size_t i = order.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(pts[hull[k - 2]], pts[hull[k - 1]], pts[order[i - 1]]) <= 0.0) --k;
    hull[k++] = order[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace internal

namespace internal {

void measure_patch(const TetMesh& mesh, const Eigen::SparseMatrix<double>& K, const Vec3& m,
                   const Vec3& plane_point, double mu, double F, PlaneContactResult* result) {
  const double delta = result->approach;
  PatchGeometry geometry;
  geometry.normal = [&m](int) { return m; };
  geometry.project = [&](const Vec3& x) {
    // onto the displaced plane m·(x − point) = δ
    SurfacePoint sp;
    sp.point = x - (m.dot(x - plane_point) - delta) * m;
    sp.normal = m;
    return sp;
  };
  measure_patch(mesh, K, geometry, mu, F, result);
}

void measure_patch(const TetMesh& mesh, const Eigen::SparseMatrix<double>& K,
                   const PatchGeometry& geometry, double mu, double F, PlaneContactResult* result) {
  PlaneContactResult& r = *result;
  const Eigen::Index n = mesh.num_nodes();
  ContactPatch& p = r.patch;
  PointMatrix deformed = mesh.nodes() + r.displacement;
  Vec3 cop = Vec3::Zero();
  double total = 0.0;
  for (Eigen::Index node = 0; node < n; ++node) {
    if (!r.in_contact[static_cast<std::size_t>(node)]) continue;
    p.nodes.push_back(static_cast<int>(node));
    cop += r.traction(node) * deformed.row(node).transpose();
    total += r.traction(node);
  }
  std::sort(p.nodes.begin(), p.nodes.end());
  cop /= total;
  // onto the displaced rigid surface; the patch frame is its tangent plane there
  const SurfacePoint foot = geometry.project(cop);
  cop = foot.point;
  const Vec3 normal_into_object = -foot.normal;
  internal::canonical_tangents(normal_into_object, &p.tangent1, &p.tangent2);
  p.pressure_center = cop;
  p.normal_force = total;
  auto in_plane = [&](Eigen::Index node) {
    const Vec3 d = deformed.row(node).transpose() - cop;
    return Eigen::Vector2d(d.dot(p.tangent1), d.dot(p.tangent2));
  };
  // torsional friction about the COP (full sliding): τ_max = μ Σλ_i |r_i − COP|, r_i − COP
  // measured in the tangent plane
  double arm = 0.0;
  for (int node : p.nodes) arm += r.traction(node) * in_plane(node).norm();
  p.max_torque = mu * arm;
  p.torsional_friction = p.max_torque / F;
  p.e_z = mu > 0.0 ? p.max_torque / (mu * F) : 0.0;
  // convex boundary
  std::vector<Eigen::Vector2d> pts;
  for (int node : p.nodes) pts.push_back(in_plane(node));
  const std::vector<std::size_t> hull = convex_hull_2d(pts);
  p.hull_world.resize(static_cast<Eigen::Index>(hull.size()), 3);
  p.hull_plane.resize(static_cast<Eigen::Index>(hull.size()), 2);
  for (std::size_t h = 0; h < hull.size(); ++h) {
    const int node = p.nodes[hull[h]];
    p.hull_nodes.push_back(node);
    p.hull_world.row(static_cast<Eigen::Index>(h)) = deformed.row(node);
    p.hull_plane.row(static_cast<Eigen::Index>(h)) = pts[hull[h]].transpose();
  }
  // area: the patch edge is where φ = k g − λ changes sign, interpolated linearly on the
  // surface triangles; k is the node's diagonal normal stiffness m_iᵀK_ii m_i (N/m)
  auto phi = [&](int node) {
    const Eigen::Matrix3d Kii = Eigen::Matrix3d(K.block(3 * node, 3 * node, 3, 3));
    const Vec3 mi = geometry.normal(node);
    return mi.dot(Kii * mi) * r.gap(node) - r.traction(node);
  };
  Eigen::VectorXd lumped = Eigen::VectorXd::Zero(n);
  const TriangleMatrix& faces = mesh.boundary_faces();
  for (Eigen::Index f_i = 0; f_i < faces.rows(); ++f_i) {
    const std::array<int, 3> v = {faces(f_i, 0), faces(f_i, 1), faces(f_i, 2)};
    if (!r.in_contact[static_cast<std::size_t>(v[0])] &&
        !r.in_contact[static_cast<std::size_t>(v[1])] &&
        !r.in_contact[static_cast<std::size_t>(v[2])]) {
      continue;
    }
    const Vec3 x0 = deformed.row(v[0]).transpose();
    const Vec3 x1 = deformed.row(v[1]).transpose();
    const Vec3 x2 = deformed.row(v[2]).transpose();
    const Vec3 face_normal = (x1 - x0).cross(x2 - x0);
    const Vec3 m_face = geometry.normal(v[0]) + geometry.normal(v[1]) + geometry.normal(v[2]);
    if (face_normal.dot(m_face) >= 0.0) continue;  // faces away from the rigid surface
    const std::array<Eigen::Vector2d, 3> q = {in_plane(v[0]), in_plane(v[1]), in_plane(v[2])};
    const std::array<double, 3> ph = {phi(v[0]), phi(v[1]), phi(v[2])};
    p.area += negative_part_area(q, ph);
    const double full = negative_part_area(q, {-1.0, -1.0, -1.0});
    for (int node : v) lumped(node) += full / 3.0;
    // the same region on the triangle itself, in the triangle's own plane
    const Vec3 e1 = (x1 - x0).normalized();
    const Vec3 e2 = face_normal.normalized().cross(e1);
    auto local = [&](const Vec3& x) { return Eigen::Vector2d((x - x0).dot(e1), (x - x0).dot(e2)); };
    p.surface_area += negative_part_area({local(x0), local(x1), local(x2)}, ph);
  }
  p.contact_radius = std::sqrt(p.area / 3.14159265358979323846);
  for (int node : p.nodes) {
    if (lumped(node) > 0.0)
      p.peak_pressure = std::max(p.peak_pressure, r.traction(node) / lumped(node));
  }
}

}  // namespace internal

PlaneContactResult LinearContactSolver::solve(const RigidPlane& plane,
                                              const PlaneContactOptions& options) {
  Impl& s = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  // input checks
  const bool prescribed_approach = options.approach.has_value();
  if (prescribed_approach && !std::isfinite(*options.approach)) {
    throw InvalidInput(fmt::format("PlaneContactOptions.approach: must be finite (m), got {}",
                                   *options.approach));
  }
  if (!prescribed_approach &&
      (!std::isfinite(options.normal_force) || !(options.normal_force > 0.0))) {
    throw InvalidInput(fmt::format(
        "PlaneContactOptions.normal_force: must be > 0 (N), got {}; the finger must press on "
        "the plane",
        options.normal_force));
  }
  if (!std::isfinite(options.friction_coefficient) || options.friction_coefficient < 0.0) {
    throw InvalidInput(fmt::format("PlaneContactOptions.friction_coefficient: must be >= 0, got {}",
                                   options.friction_coefficient));
  }
  if (options.max_iterations < 1) {
    throw InvalidInput(fmt::format("PlaneContactOptions.max_iterations: must be >= 1, got {}",
                                   options.max_iterations));
  }
  if (!plane.point.allFinite() || !plane.normal.allFinite() || !(plane.normal.norm() > 0.0)) {
    throw InvalidInput(fmt::format(
        "RigidPlane: point and normal must be finite and the normal non-zero (point ({}, {}, {}), "
        "normal ({}, {}, {}))",
        plane.point.x(), plane.point.y(), plane.point.z(), plane.normal.x(), plane.normal.y(),
        plane.normal.z()));
  }
  const Vec3 m = plane.normal.normalized();
  double F = prescribed_approach ? 0.0 : options.normal_force;  // Σλ_i once solved
  PlaneContactResult result;
  const Eigen::Index n = s.mesh.num_nodes();
  result.displacement = PointMatrix::Zero(n, 3);
  result.traction = Eigen::VectorXd::Zero(n);
  result.gap = Eigen::VectorXd::Zero(n);
  result.in_contact.assign(static_cast<std::size_t>(n), 0);
  if (!s.cholesky.ok() || s.candidates.empty()) {
    result.status = SolveStatus::kFactorizationFailed;
    return result;
  }
  if ((m - s.cached_normal).norm() > 1e-14) {
    s.normal_loads.reset(s.num_free);
    s.cached_normal = m;
  }

  // initial distances d_i = m·(X_i − p) of the candidates; start from the closest node(s)
  const std::size_t nc = s.candidates.size();
  Eigen::VectorXd d(static_cast<Eigen::Index>(nc));
  for (std::size_t c = 0; c < nc; ++c) {
    d(static_cast<Eigen::Index>(c)) =
        m.dot(s.mesh.nodes().row(s.candidates[c]).transpose() - plane.point);
  }
  const double d_min = d.minCoeff();
  if (prescribed_approach && !(*options.approach > d_min)) {
    throw InvalidInput(fmt::format(
        "PlaneContactOptions.approach: {} m does not reach the finger: the plane must advance "
        "more than {} m (the closest node's distance at zero approach)",
        *options.approach, d_min));
  }
  std::vector<int> active;  // positions in candidates, sorted
  for (std::size_t c = 0; c < nc; ++c) {
    if (d(static_cast<Eigen::Index>(c)) <= d_min + 1e-9 * s.length_scale) {
      active.push_back(static_cast<int>(c));
    }
  }

  // primal–dual active set: on A solve G_AA λ_A − δ1 = −d_A, 1ᵀλ_A = F (prescribed approach:
  // G_AA λ_A = δ1 − d_A); then A ← {i ∈ A : λ_i > 0} ∪ {i ∉ A : g_i < 0}
  Eigen::VectorXd
      lambda_active;  // λ on solved_set, the last set the condensed system was solved on
  std::vector<int> solved_set;
  Eigen::VectorXd g(static_cast<Eigen::Index>(nc));
  double delta = prescribed_approach ? *options.approach : 0.0;
  std::set<std::vector<int>> seen;
  bool cautious = false;
  // sets larger than options.direct_set_limit: projected CG, one full solve per product
  // (projected_cg.hpp), warm-started from the last λ, to a loose tolerance (1e-4 δ) until the
  // set settles, then a tight one (1e-8 δ, or its round-off floor up to 1e-6 δ)
  bool iterative = false, tight = false;
  internal::ProjectedCgProblem cg;
  for (result.iterations = 1; result.iterations <= options.max_iterations; ++result.iterations) {
    std::vector<int> nodes;
    for (int c : active) nodes.push_back(s.candidates[static_cast<std::size_t>(c)]);
    if (!iterative && active.size() > options.direct_set_limit) {
      iterative = true;
      cg = s.plane_cg_problem(m, d, &result.linear_solves);
      cg.floor = 1e-9 * s.length_scale;
      if (prescribed_approach) {
        cg.approach = *options.approach;
      } else {
        cg.force = F;
      }
    }
    double gap_tol = 0.0;
    if (iterative) {
      Eigen::VectorXd previous = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nc));
      for (std::size_t b = 0; b < solved_set.size(); ++b) {
        previous(solved_set[b]) = lambda_active(static_cast<Eigen::Index>(b));
      }
      cg.set = active;
      Eigen::VectorXd x0(static_cast<Eigen::Index>(active.size()));
      for (std::size_t b = 0; b < active.size(); ++b) {
        x0(static_cast<Eigen::Index>(b)) = previous(active[b]);
      }
      cg.tolerance = tight ? 1e-8 : 1e-4;  // relative to δ (projected_cg.hpp)
      cg.stall_tolerance = tight ? 1e-6 : 1e-4;
      const internal::ProjectedCgResult cr = internal::projected_cg(cg, std::move(x0));
      lambda_active = cr.x;
      solved_set = active;
      delta = cr.delta;
      // the tight solve's stall above its floor (or its budget) is final: kMaxIterations with the
      // residual; a loose solve only guides the set (its residual widens the gap test)
      if (!cr.converged && tight) break;
      g = d.array() - delta;
      g += cr.Gx;
      gap_tol = 10.0 * std::max(cg.tolerance * std::max(std::abs(delta), cg.floor),
                                cr.gap_residual);
    } else {
      s.ensure_columns(nodes, m, &result.linear_solves);
      const Eigen::Index na = static_cast<Eigen::Index>(active.size());
      const Eigen::Index nx = prescribed_approach ? na : na + 1;  // + δ when the force is given
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nx, nx);
      Eigen::VectorXd rhs(nx);
      for (Eigen::Index b = 0; b < na; ++b) {
        const Eigen::Index jb = s.normal_loads.column(nodes[static_cast<std::size_t>(b)]);
        for (Eigen::Index a = 0; a < na; ++a) {
          M(a, b) =
              s.normal_loads.gram()(s.normal_loads.column(nodes[static_cast<std::size_t>(a)]), jb);
        }
        if (prescribed_approach) {
          rhs(b) = *options.approach - d(active[static_cast<std::size_t>(b)]);
          continue;
        }
        M(b, na) = -1.0;
        M(na, b) = 1.0;
        rhs(b) = -d(active[static_cast<std::size_t>(b)]);
      }
      if (!prescribed_approach) rhs(na) = F;
      M.topLeftCorner(na, na) =
          0.5 * (M.topLeftCorner(na, na) + M.topLeftCorner(na, na).transpose()).eval();
      const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
      const Eigen::VectorXd x = lu.solve(rhs);
      if (!x.allFinite() || (M * x - rhs).norm() > 1e-8 * (rhs.norm() + 1e-300)) {
        result.status = SolveStatus::kSingularContact;
        break;
      }
      lambda_active = x.head(na);
      solved_set = active;
      delta = prescribed_approach ? *options.approach : x(na);
      // gaps of all candidates
      g = d.array() - delta;
      g += s.candidate_normal_displacement(nodes, lambda_active, m, &result.linear_solves);
      gap_tol = 1e-10 * std::max(std::abs(delta), 1e-9 * s.length_scale);
    }
    std::vector<int> next = next_active_set(active, lambda_active, g, gap_tol, cautious);
    if (next == active) {
      if (!iterative || tight) {
        result.status = SolveStatus::kConverged;
        break;
      }
      tight = true;  // the set settled under the loose CG solve: solve it tightly, check again
      continue;
    }
    if (next.empty()) {  // all λ ≤ 0 (not with Σλ = F > 0): keep the closest node
      next.push_back(active.front());
    }
    // a repeated active set means PDAS cycles: from then on drop one node per iteration
    if (!seen.insert(active).second) cautious = true;
    active.swap(next);
  }
  if (result.iterations > options.max_iterations) result.iterations = options.max_iterations;
  result.approach = delta;
  if (prescribed_approach) F = lambda_active.size() > 0 ? lambda_active.sum() : 0.0;

  // displacement from one solve with the contact forces; tractions, gaps, residuals
  Eigen::VectorXd f = Eigen::VectorXd::Zero(s.num_free);
  for (std::size_t b = 0; b < solved_set.size(); ++b) {
    const int node = s.candidates[static_cast<std::size_t>(solved_set[b])];
    const double lam = lambda_active(static_cast<Eigen::Index>(b));
    result.traction(node) = lam;
    result.in_contact[static_cast<std::size_t>(node)] = 1;
    for (int k = 0; k < 3; ++k) {
      const int fi = s.free_index[static_cast<std::size_t>(3 * node + k)];
      if (fi >= 0) f(fi) += lam * m(k);
    }
  }
  const Eigen::VectorXd u_free = s.cholesky.solve(f);
  ++result.linear_solves;
  s.set_plane_state(u_free, m, plane.point, delta, &result);
  // a failed prescribed-approach solve may carry no force: scale its residuals by 1 N, not 0
  s.set_residuals(f, F > 0.0 ? F : 1.0, delta, &result);

  // contact patch
  if (result.status == SolveStatus::kConverged) {
    internal::measure_patch(s.mesh, s.K, m, plane.point, options.friction_coefficient, F, &result);
  }
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace softgrasp::fem
