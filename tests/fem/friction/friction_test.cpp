#include "softgrasp/fem/friction/friction.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

TEST(FemFriction, RotationAboutTheCopAndFarAway) {
  const ElasticMaterial material{1e6, 0.3};
  const double force = 0.05;
  const double mu = 0.5;
  SphereFingertipOptions so;
  so.contact_radius = hertz_sphere_on_plane(0.01, 1e6, 0.3, force).contact_radius;
  so.elements_across_contact = 3.0;
  so.growth = 0.6;
  LinearContactSolver solver(make_sphere_fingertip(so), material);
  RigidPlane plane;
  plane.point = Vec3(0, 0, -0.01);
  PlaneContactOptions options;
  options.normal_force = force;
  options.friction_coefficient = mu;
  const PlaneContactResult r = solver.solve(plane, options);
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  const ContactPatch& p = r.patch;
  // COR at the COP: pure torsion, τ = τ_max, no net force (up to the mesh's asymmetry)
  const FrictionSample at_cop = compute_rotation_friction(solver.mesh(), r, p.pressure_center, mu);
  EXPECT_NEAR(at_cop.torque, p.max_torque, 1e-12 * p.max_torque);
  EXPECT_LT(at_cop.force.norm(), 0.05 * mu * force);  // measured 3 % on this coarse mesh
  EXPECT_NEAR(at_cop.force.dot(p.tangent1.cross(p.tangent2)), 0.0, 1e-15);
  // COR far away along t2: the patch translates along ±t1, |f| → μF and τ → 0
  const Vec3 far = p.pressure_center + 1e3 * p.tangent2;
  const FrictionSample sliding = compute_rotation_friction(solver.mesh(), r, far, mu);
  EXPECT_NEAR(sliding.force.norm(), mu * force, 1e-6 * mu * force);
  EXPECT_NEAR(std::abs(sliding.force_t1), mu * force, 1e-6 * mu * force);
  EXPECT_LT(std::abs(sliding.torque), 1e-5 * p.max_torque);
  // limit-surface samples lie inside the ellipsoid f²/(μF)² + τ²/τ_max² ≤ 1 (REFERENCES §3: the
  // ellipsoid over-estimates by at most ~6 %), and on it at both ends
  std::vector<Vec3> cors;
  for (double s : {0.0, 0.25, 0.5, 1.0, 2.0, 4.0}) {
    cors.push_back(p.pressure_center + s * p.contact_radius * p.tangent2);
  }
  const std::vector<FrictionSample> samples = sample_limit_surface(solver.mesh(), r, cors, mu);
  ASSERT_EQ(samples.size(), cors.size());
  for (const FrictionSample& s : samples) {
    const double e =
        std::pow(s.force.norm() / (mu * force), 2) + std::pow(s.torque / p.max_torque, 2);
    std::printf("COR %.2f a: f_t %.4f muF, tau %.4f tau_max, ellipse %.4f\n",
                (s.center_of_rotation - p.pressure_center).norm() / p.contact_radius,
                s.force.norm() / (mu * force), s.torque / p.max_torque, e);
    EXPECT_LE(e, 1.0 + 2e-3);
    EXPECT_GT(e, 0.85);
  }
  // rejections
  PlaneContactResult bad = r;
  bad.status = SolveStatus::kMaxIterations;
  testing::expect_invalid([&] { compute_rotation_friction(solver.mesh(), bad, far, mu); },
                          {"did not converge", "max_iterations"});
  testing::expect_invalid([&] { compute_rotation_friction(solver.mesh(), r, far, -1.0); },
                          {"mu", "-1"});
}

}  // namespace
}  // namespace softgrasp::fem
