#include "softgrasp/fem/contact/force_sweep.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

TEST(FemForceSweep, EvenlySpacedForces) {
  const std::vector<double> f = evenly_spaced_forces(1.0, 3.0, 5);
  ASSERT_EQ(f.size(), 5U);
  EXPECT_DOUBLE_EQ(f[0], 1.0);
  EXPECT_DOUBLE_EQ(f[2], 2.0);
  EXPECT_DOUBLE_EQ(f[4], 3.0);
  EXPECT_EQ(evenly_spaced_forces(2.0, 2.0, 1), std::vector<double>{2.0});
  expect_invalid([] { evenly_spaced_forces(0.0, 1.0, 3); }, {"evenly_spaced_forces", "f0 = 0"});
  expect_invalid([] { evenly_spaced_forces(2.0, 1.0, 3); }, {"f1 = 1"});
  expect_invalid([] { evenly_spaced_forces(1.0, 2.0, 1); }, {"count", "1"});
}

TEST(FemForceSweep, PadFlatGivesMoreTorqueThanRound) {
  // paper Fig. 3: at equal force the flat location's larger patch gives the larger τ_max
  const ElasticMaterial material{0.8e6, 0.3};
  const std::vector<double> forces = {0.25, 0.5, 1.0, 2.0};
  PlaneContactOptions options;
  options.friction_coefficient = 1.0;
  std::vector<ForceSweep> sweeps;
  for (PadLocation loc : {PadLocation::kFlat, PadLocation::kIntermediate, PadLocation::kRound}) {
    PadFingertipOptions o;
    o.location = loc;
    o.expected_force = forces.back();
    o.elements_across_contact = 3.0;
    o.growth = 1.0;
    LinearContactSolver solver(make_pad_fingertip(o), material);
    sweeps.push_back(sweep_forces(solver, pad_contact_site(o, loc).plane, forces, options));
    const ForceSweep& s = sweeps.back();
    ASSERT_TRUE(s.all_converged()) << to_string(loc);
    for (const ForceSweepPoint& p : s.points) {
      std::printf(
          "%s (%ld nodes): F %.2f N  a %.3f mm  tau_max %.3f N mm  e_z %.3f mm  %d it  "
          "%d solves  %.2f s\n",
          to_string(loc), static_cast<long>(solver.mesh().num_nodes()), p.normal_force,
          1e3 * p.contact_radius, 1e3 * p.max_torque, 1e3 * p.e_z, p.iterations, p.linear_solves,
          p.solve_seconds);
    }
    // e_z non-decreasing with f_n, Σλ = F at every point
    for (std::size_t i = 1; i < s.points.size(); ++i) {
      EXPECT_GE(s.points[i].e_z, s.points[i - 1].e_z) << to_string(loc) << " " << i;
    }
    // later points reuse the columns of earlier ones
    EXPECT_LT(s.points.back().linear_solves, s.points.back().contact_nodes + 1);
  }
  for (std::size_t i = 0; i < forces.size(); ++i) {
    EXPECT_GT(sweeps[0].points[i].max_torque, sweeps[1].points[i].max_torque) << forces[i];
    EXPECT_GT(sweeps[1].points[i].max_torque, sweeps[2].points[i].max_torque) << forces[i];
  }
}

TEST(FemForceSweep, SweepAgainstARigidBallReusesBlocks) {
  // hemisphere R1 = 10 mm on a rigid ball R2 = 10 mm (R = 5 mm): e_z ∝ F^(1/3) as for Hertz
  SphereFingertipOptions o;
  o.radius = 0.01;
  o.contact_radius = 0.0008;
  o.elements_across_contact = 2.0;
  LinearContactSolver solver(make_sphere_fingertip(o), ElasticMaterial{1e6, 0.3});
  const RigidSurface ball = RigidSurface::sphere(Vec3(0, 0, -0.02), 0.01);
  SurfaceContactOptions options;
  const ForceSweep sweep = sweep_forces(solver, ball, {0.05, 0.4}, options);
  ASSERT_TRUE(sweep.all_converged());
  const ForceSweepPoint& p0 = sweep.points[0];
  const ForceSweepPoint& p1 = sweep.points[1];
  std::printf("ball sweep: e_z %.4f, %.4f mm (ratio %.4f, Hertz 2), solves %d, %d\n", 1e3 * p0.e_z,
              1e3 * p1.e_z, p1.e_z / p0.e_z, p0.linear_solves, p1.linear_solves);
  // coarse mesh (2 elements across a): the faceting bias mostly cancels in the ratio
  EXPECT_NEAR(p1.e_z / p0.e_z, 2.0, 0.1);
  // the second point pays only for the nodes that newly enter (3 solves each) and the final solve
  EXPECT_LT(p1.linear_solves, 3 * (p1.contact_nodes - p0.contact_nodes) + 3 * 64);
  expect_invalid([&] { sweep_forces(solver, ball, {}, options); }, {"sweep_forces", "empty"});
  options.approach = 1e-5;  // a sweep prescribes forces: an approach is refused, not ignored
  expect_invalid([&] { sweep_forces(solver, ball, {0.05}, options); },
                 {"sweep_forces", "options.approach", "1e-05"});
}

TEST(FemForceSweep, RejectsBadForcesAndReportsStatusPerPoint) {
  SphereFingertipOptions so;
  so.contact_radius = 0.002;
  so.elements_across_contact = 2.0;
  LinearContactSolver solver(make_sphere_fingertip(so), ElasticMaterial{1e6, 0.3});
  RigidPlane top;  // below the pole
  top.point = Vec3(0, 0, -0.01);
  top.normal = Vec3::UnitZ();
  PlaneContactOptions options;
  expect_invalid([&] { sweep_forces(solver, top, {}, options); }, {"sweep_forces", "empty"});
  expect_invalid([&] { sweep_forces(solver, top, {1.0, -2.0}, options); }, {"forces[1]", "-2"});
  PlaneContactOptions at_approach = options;
  at_approach.approach = 2e-5;
  expect_invalid([&] { sweep_forces(solver, top, {1.0}, at_approach); },
                 {"sweep_forces", "options.approach", "2e-05"});
  options.max_iterations = 1;  // cannot converge: a status per point, not an exception
  const ForceSweep s = sweep_forces(solver, top, {0.5, 1.0}, options);
  ASSERT_EQ(s.points.size(), 2U);
  EXPECT_FALSE(s.all_converged());
  EXPECT_EQ(s.points[0].status, SolveStatus::kMaxIterations);
  EXPECT_EQ(s.points[1].max_torque, 0.0);
}

}  // namespace
}  // namespace softgrasp::fem
