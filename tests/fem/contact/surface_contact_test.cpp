// LinearContactSolver::solve(RigidSurface, SurfaceContactOptions): curved rigid bodies.
#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

constexpr double kR1 = 0.01;  // fingertip radius R1 = 10 mm, pole at (0, 0, −R1)
const ElasticMaterial kMaterial{1.0e6, 0.3};

TetMesh fingertip(double contact_radius, double elements_across) {
  SphereFingertipOptions o;
  o.radius = kR1;
  o.contact_radius = contact_radius;
  o.elements_across_contact = elements_across;
  return make_sphere_fingertip(o);
}

// The checks every converged curved-contact solution must pass: force balance along d and
// globally, exact complementarity against the true surface, force directions = surface normals.
void expect_exact_surface_contact(const PlaneContactResult& r, const LinearContactSolver& solver,
                                  const RigidSurface& surface, const Vec3& d, double force) {
  ASSERT_EQ(r.status, SolveStatus::kConverged) << to_string(r.status);
  const TetMesh& mesh = solver.mesh();
  // gaps are checked relative to δ, above the round-off of φ at the coordinates' size
  const double rounding =
      1e-14 * (mesh.nodes().cwiseAbs().maxCoeff() + surface.point.norm() +
               (surface.shape == RigidSurfaceShape::kPlane ? 0 : surface.radius));
  const double delta = std::abs(r.approach);
  // Σλ_i (m_i·d) = F is an equation of the condensed system: round-off only
  Vec3 resultant = Vec3::Zero();
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    resultant += r.traction(i) * r.contact_normal.row(i).transpose();
  }
  EXPECT_NEAR(resultant.dot(d), force, 1e-12 * force);
  EXPECT_NEAR(r.patch.normal_force, r.traction.sum(), 1e-12 * force);
  // global balance: the reactions at the fixed nodes carry the resultant contact force
  Eigen::VectorXd u(3 * mesh.num_nodes());
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    u.segment<3>(3 * i) = r.displacement.row(i).transpose();
  }
  const Eigen::VectorXd Ku = solver.stiffness() * u;
  Vec3 reaction = Vec3::Zero();
  for (int i : mesh.fixed_nodes()) reaction -= Ku.segment<3>(3 * i);
  EXPECT_LT((reaction - resultant).norm(), 1e-8 * force);
  EXPECT_LT(r.residual, 1e-9);
  EXPECT_LT(r.equilibrium_residual, 1e-8);
  for (int i : mesh.boundary_nodes()) {
    if (mesh.is_fixed(i)) continue;
    // the true gap, recomputed here from the deformed node and the displaced body
    const Vec3 x = mesh.nodes().row(i).transpose() + r.displacement.row(i).transpose();
    const SurfacePoint sp = closest_surface_point(surface, x - r.approach * d);
    EXPECT_NEAR(sp.signed_distance, r.gap(i), 1e-12 * delta + rounding);
    EXPECT_GE(r.gap(i), -1e-9 * delta - rounding) << "node " << i;
    EXPECT_GE(r.traction(i), 0.0) << "node " << i;
    if (r.traction(i) > 0.0) {
      EXPECT_LE(std::abs(r.gap(i)), 1e-9 * delta + rounding) << "node " << i;
      // the force acts along the surface normal at the node's closest point
      EXPECT_LT((r.contact_normal.row(i).transpose() - sp.normal).norm(), 1e-9) << i;
    }
    EXPECT_EQ(r.in_contact[static_cast<std::size_t>(i)] != 0, r.traction(i) > 0.0) << i;
  }
}

// Deepest penetration (m) of the deformed contact-facing triangles into the body, sampled at
// edge midpoints and centroids: node-to-surface contact lets a flat facet between two contact
// nodes dip into a convex body by about h²/(8 R_s).
double facet_penetration(const PlaneContactResult& r, const TetMesh& mesh,
                         const RigidSurface& surface, const Vec3& d) {
  double worst = 0.0;
  const TriangleMatrix& faces = mesh.boundary_faces();
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    std::array<Vec3, 3> x;
    bool touches = false;
    for (int k = 0; k < 3; ++k) {
      const int v = faces(f, k);
      touches = touches || r.in_contact[static_cast<std::size_t>(v)];
      x[static_cast<std::size_t>(k)] =
          mesh.nodes().row(v).transpose() + r.displacement.row(v).transpose();
    }
    if (!touches) continue;
    for (const Vec3& y : {Vec3(0.5 * (x[0] + x[1])), Vec3(0.5 * (x[1] + x[2])),
                          Vec3(0.5 * (x[2] + x[0])), Vec3((x[0] + x[1] + x[2]) / 3.0)}) {
      worst = std::max(worst, -closest_surface_point(surface, y - r.approach * d).signed_distance);
    }
  }
  return worst;
}

TEST(FemSurfaceContact, SphereOnSphereMatchesTwoBodyHertz) {
  // rigid ball R2 = 10 mm touching the pole: 1/R = 1/R1 + 1/R2 = 1/(5 mm) (REFERENCES §3);
  // a/R = 0.09 (a/R1 = 0.045)
  const double R2 = 0.01, R = 1.0 / (1.0 / kR1 + 1.0 / R2);
  const double force = 0.03, mu = 0.5;
  const HertzContact hertz =
      hertz_sphere_on_plane(R, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force);
  LinearContactSolver solver(fingertip(hertz.contact_radius, 4.0), kMaterial);
  const RigidSurface ball = RigidSurface::sphere(Vec3(0, 0, -kR1 - R2), R2);
  SurfaceContactOptions options;
  options.normal_force = force;
  options.friction_coefficient = mu;
  options.approach_direction = Vec3::UnitZ();
  const PlaneContactResult r = solver.solve(ball, options);
  expect_exact_surface_contact(r, solver, ball, Vec3::UnitZ(), force);
  const ContactPatch& p = r.patch;
  const double penetration = facet_penetration(r, solver.mesh(), ball, Vec3::UnitZ());
  std::printf(
      "sphere R2 %.0f mm: %ld nodes, %zu in contact, %d linearisations, %d iterations, %d solves, "
      "factor %.2f s, solve %.2f s\n  a %.4f mm (Hertz %.4f, %+.2f %%), tau_max %+.2f %%, delta "
      "%+.2f %%, surface/projected area %.5f, facet penetration %.2e delta\n",
      1e3 * R2, static_cast<long>(solver.mesh().num_nodes()), p.nodes.size(), r.linearizations,
      r.iterations, r.linear_solves, solver.factorization_seconds(), r.solve_seconds,
      1e3 * p.contact_radius, 1e3 * hertz.contact_radius,
      100 * (p.contact_radius / hertz.contact_radius - 1),
      100 * (p.max_torque / (mu * hertz.max_torque_per_mu) - 1),
      100 * (r.approach / hertz.approach - 1), p.surface_area / p.area, penetration / r.approach);
  EXPECT_GE(r.linearizations, 2);
  EXPECT_LE(r.linearizations, 8);
  // the plane solve on this mesh resolution (4 elements across a) is −1.1 % (docs/fem.md); the
  // curved body adds the exact-sphere vs paraboloid difference, O((a/R)²) ≈ 1 %: 3 % is the
  // issue's target
  EXPECT_NEAR(p.contact_radius / hertz.contact_radius, 1.0, 0.03);
  EXPECT_NEAR(p.max_torque / (mu * hertz.max_torque_per_mu), 1.0, 0.03);
  // facets between contact nodes dip into the ball by ≈ h²/(8 R2): small against δ
  EXPECT_LT(penetration, 0.01 * r.approach);
  // the COP on the axis, on the displaced ball's surface; the patch frame is its tangent plane
  EXPECT_LT(std::hypot(p.pressure_center.x(), p.pressure_center.y()), 0.02 * hertz.contact_radius);
  EXPECT_NEAR(p.pressure_center.z(), -kR1 + r.approach, 1e-12);
  EXPECT_NEAR(p.tangent1.cross(p.tangent2).dot(-Vec3::UnitZ()), 1.0, 1e-12);
  // the contact region on the curved surface is larger than its projection by O((a/R2)²)
  EXPECT_GT(p.surface_area, p.area);
  EXPECT_LT(p.surface_area, 1.01 * p.area);
}

TEST(FemSurfaceContact, LargeSphereTendsToThePlane) {
  const TetMesh mesh =
      fingertip(hertz_sphere_on_plane(kR1, kMaterial.youngs_modulus, kMaterial.poissons_ratio, 0.5)
                    .contact_radius,
                2.0);
  LinearContactSolver solver(mesh, kMaterial);
  RigidPlane plane;
  plane.point = Vec3(0, 0, -kR1);
  PlaneContactOptions plane_options;
  plane_options.normal_force = 0.5;
  const PlaneContactResult ref = solver.solve(plane, plane_options);
  ASSERT_EQ(ref.status, SolveStatus::kConverged);
  SurfaceContactOptions options;
  options.normal_force = 0.5;
  // the plane through the curved-surface path: the same problem, to round-off
  const PlaneContactResult flat = solver.solve(RigidSurface::plane(plane), options);
  expect_exact_surface_contact(flat, solver, RigidSurface::plane(plane), Vec3::UnitZ(), 0.5);
  EXPECT_EQ(flat.patch.nodes, ref.patch.nodes);
  EXPECT_NEAR(flat.approach, ref.approach, 1e-10 * ref.approach);
  EXPECT_NEAR(flat.patch.area, ref.patch.area, 1e-9 * ref.patch.area);
  EXPECT_NEAR(flat.patch.max_torque, ref.patch.max_torque, 1e-9 * ref.patch.max_torque);
  // a 1 km ball: curvature effects of relative order R1/R2 = 1e-5
  const double R2 = 1000.0;
  const RigidSurface ball = RigidSurface::sphere(Vec3(0, 0, -kR1 - R2), R2);
  const PlaneContactResult big = solver.solve(ball, options);
  expect_exact_surface_contact(big, solver, ball, Vec3::UnitZ(), 0.5);
  std::printf("1 km ball vs plane: delta %.3e, area %.3e, tau %.3e relative; %d linearisations\n",
              big.approach / ref.approach - 1, big.patch.area / ref.patch.area - 1,
              big.patch.max_torque / ref.patch.max_torque - 1, big.linearizations);
  EXPECT_EQ(big.patch.nodes, ref.patch.nodes);
  EXPECT_NEAR(big.approach / ref.approach, 1.0, 1e-4);
  EXPECT_NEAR(big.patch.area / ref.patch.area, 1.0, 1e-4);
  EXPECT_NEAR(big.patch.max_torque / ref.patch.max_torque, 1.0, 1e-4);
}

TEST(FemSurfaceContact, CylinderPatchIsTheEllipseOfHertz) {
  // rigid cylinder Rc = 10 mm with its axis along x, touching the pole: relative radii
  // R_x = R1 = 10 mm along the axis, R_y = (1/R1 + 1/Rc)⁻¹ = 5 mm across, so elliptical Hertz
  // gives a patch elongated along the axis, a_x/a_y ≈ 1.5
  const double Rc = 0.01, Ry = 1.0 / (1.0 / kR1 + 1.0 / Rc);
  const double force = 0.03;
  const HertzEllipticalContact hertz =
      hertz_elliptical(kR1, Ry, kMaterial.youngs_modulus, kMaterial.poissons_ratio, force);
  LinearContactSolver solver(fingertip(hertz.semi_axis_1, 5.0), kMaterial);
  const RigidSurface cylinder = RigidSurface::cylinder(Vec3(0, 0, -kR1 - Rc), Vec3::UnitX(), Rc);
  SurfaceContactOptions options;
  options.normal_force = force;
  const PlaneContactResult r = solver.solve(cylinder, options);
  expect_exact_surface_contact(r, solver, cylinder, Vec3::UnitZ(), force);
  const ContactPatch& p = r.patch;
  // semi-axes from the pressure's second moments: for p0 √(1 − x²/a² − y²/b²),
  // ∫p x² / ∫p = a²/5 and ∫p y² / ∫p = b²/5, so a/b = √(Σλx² / Σλy²) (nodal forces are
  // consistent integrals of the pressure: O(h²) error)
  double sxx = 0.0, syy = 0.0, total = 0.0;
  for (int node : p.nodes) {
    const Vec3 x = solver.mesh().nodes().row(node).transpose() +
                   r.displacement.row(node).transpose() - p.pressure_center;
    sxx += r.traction(node) * x.x() * x.x();
    syy += r.traction(node) * x.y() * x.y();
    total += r.traction(node);
  }
  const double a_fem = std::sqrt(5 * sxx / total), b_fem = std::sqrt(5 * syy / total);
  double extent_x = 0.0, extent_y = 0.0;
  for (Eigen::Index h = 0; h < p.hull_world.rows(); ++h) {
    extent_x = std::max(extent_x, std::abs(p.hull_world(h, 0) - p.pressure_center.x()));
    extent_y = std::max(extent_y, std::abs(p.hull_world(h, 1) - p.pressure_center.y()));
  }
  std::printf(
      "cylinder Rc %.0f mm: %ld nodes, %zu in contact, %d linearisations, %d solves, solve %.2f s\n"
      "  Hertz a %.4f b %.4f mm (a/b %.4f, sqrt(ab) %.4f); FEM moments a %.4f b %.4f (a/b %.4f, "
      "%+.2f %%), sqrt(area/pi) %.4f (%+.2f %%), hull extents %.4f / %.4f mm\n",
      1e3 * Rc, static_cast<long>(solver.mesh().num_nodes()), p.nodes.size(), r.linearizations,
      r.linear_solves, r.solve_seconds, 1e3 * hertz.semi_axis_1, 1e3 * hertz.semi_axis_2,
      hertz.semi_axis_1 / hertz.semi_axis_2, 1e3 * hertz.equivalent_radius, 1e3 * a_fem,
      1e3 * b_fem, a_fem / b_fem,
      100 * ((a_fem / b_fem) / (hertz.semi_axis_1 / hertz.semi_axis_2) - 1), 1e3 * p.contact_radius,
      100 * (p.contact_radius / hertz.equivalent_radius - 1), 1e3 * extent_x, 1e3 * extent_y);
  // elongated along the axis
  EXPECT_GT(extent_x, 1.2 * extent_y);
  EXPECT_NEAR((a_fem / b_fem) / (hertz.semi_axis_1 / hertz.semi_axis_2), 1.0, 0.03);
  EXPECT_NEAR(p.contact_radius / hertz.equivalent_radius, 1.0, 0.03);
  EXPECT_LT(std::hypot(p.pressure_center.x(), p.pressure_center.y()), 0.02 * hertz.semi_axis_2);
}

TEST(FemSurfaceContact, RejectsBadInputAndReportsNonConvergence) {
  LinearContactSolver solver(testing::unit_cube(), kMaterial);
  // a ball wider than the cube's top face (node-to-surface contact: a smaller ball would pass
  // between the four corner nodes)
  const RigidSurface ball = RigidSurface::sphere(Vec3(0.5, 0.5, 3.5), 2.0);
  SurfaceContactOptions options;
  options.approach_direction = -Vec3::UnitZ();
  options.normal_force = 1e4;  // δ ≈ 1 % of the cube
  expect_invalid([&] { solver.solve(RigidSurface::sphere(Vec3::Zero(), 0.0), options); },
                 {"RigidSurface.radius"});
  SurfaceContactOptions bad = options;
  bad.normal_force = 0.0;
  expect_invalid([&] { solver.solve(ball, bad); }, {"normal_force", "> 0"});
  bad = options;
  bad.approach_direction = Vec3::Zero();
  expect_invalid([&] { solver.solve(ball, bad); }, {"approach_direction", "non-zero"});
  bad = options;
  bad.friction_coefficient = -1.0;
  expect_invalid([&] { solver.solve(ball, bad); }, {"friction_coefficient", "-1"});
  bad = options;
  bad.max_linearizations = 0;
  expect_invalid([&] { solver.solve(ball, bad); }, {"max_linearizations", ">= 1"});
  bad = options;
  bad.max_iterations = 0;
  expect_invalid([&] { solver.solve(ball, bad); }, {"max_iterations"});
  bad = options;
  bad.geometry_tolerance = 0.1;
  expect_invalid([&] { solver.solve(ball, bad); }, {"geometry_tolerance", "1e-3"});
  // a ball pressed on the cube's free top face converges ...
  const PlaneContactResult r = solver.solve(ball, options);
  expect_exact_surface_contact(r, solver, ball, -Vec3::UnitZ(), options.normal_force);
  EXPECT_EQ(r.patch.nodes.size(), 4U);  // the four top corners, symmetric about the ball
  // ... but not within one linearisation (the normals must be updated): a status, no numbers
  bad = options;
  bad.max_linearizations = 1;
  const PlaneContactResult one = solver.solve(RigidSurface::sphere(Vec3(0.3, 0.6, 3.5), 2.0), bad);
  EXPECT_EQ(one.status, SolveStatus::kMaxIterations);
  EXPECT_TRUE(one.patch.nodes.empty());
}

}  // namespace
}  // namespace softgrasp::fem
