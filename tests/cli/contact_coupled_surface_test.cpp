// `softgrasp contact --coupled-friction --surface sphere:R|cylinder:R` (friction that deforms the
// finger against curved rigid bodies, through the Newton solver also for --material linear),
// end to end through softgrasp::cli::run and against the library calls.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "cli.hpp"
#include "contact_command.hpp"
#include "softgrasp/fem/friction/friction_coupled_newton.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "testing/cli_runner.hpp"

namespace softgrasp::cli {
namespace {

using softgrasp::testing::run_cli;

// R1 = 10 mm, E = 1 MPa, ν = 0.3, μ = 0.5, F = 0.03 N against a 10 mm ball; 0.5 mm elements
// (a coarse mesh, ≈ 1.1 across the one-body Hertz a): enough to compare with the library.
const std::vector<std::string> kBall = {
    "contact",      "--finger", "sphere",    "--radius", "0.01",
    "--youngs",     "1e6",      "--poisson", "0.3",      "--mu",
    "0.5",          "--force",  "0.03",      "--json",   "--coupled-friction",
    "--resolution", "0.0005"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// --material linear: the frictionless sample from the condensed curved solve, the coupled
// torsion from the Newton fixed point on the same mesh warm-started from it. The same calls in
// the library give the same doubles: 1e-12 relative (the JSON keeps 17 digits).
TEST(CliContactCoupledSurface, LinearBallTorsionMatchesTheLibrary) {
  const double R1 = 0.01, R2 = 0.01, E = 1e6, nu = 0.3, mu = 0.5, F = 0.03, h = 0.0005;
  const auto r = run_cli(with(kBall, {"--surface", "sphere:0.01"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  fem::SphereFingertipOptions o;
  o.radius = R1;
  o.contact_radius = std::min(R1, fem::hertz_sphere_on_plane(R1, E, nu, F).contact_radius);
  o.elements_across_contact = std::max(1.0, o.contact_radius / h);
  const fem::TetMesh mesh = fem::make_sphere_fingertip(o);
  const fem::ElasticMaterial material{E, nu};
  fem::LinearContactSolver linear(mesh, material);
  fem::NewtonContactSolver newton(mesh, material);
  const fem::RigidSurface ball = fem::RigidSurface::sphere(Vec3(0, 0, -R1 - R2), R2);
  fem::SurfaceContactOptions lo;
  lo.normal_force = F;
  lo.friction_coefficient = mu;
  const fem::PlaneContactResult start = linear.solve(ball, lo);
  ASSERT_EQ(start.status, fem::SolveStatus::kConverged);
  fem::NewtonContactOptions no;
  no.normal_force = F;
  no.friction_coefficient = mu;
  no.material_model = fem::MaterialModel::kLinear;
  no.element = fem::ElementKind::kLinearTet;
  no.warm_start = &start;
  const fem::FrictionCoupledResult lib =
      fem::solve_friction_coupled(newton, ball, Vec3::UnitZ(), no, fem::SlidingFriction{});
  ASSERT_TRUE(lib.converged());
  EXPECT_EQ(j["solver"]["name"], "linear condensed active set");
  const auto& c = j["coupled_friction"];
  EXPECT_EQ(c["status"], "converged");
  EXPECT_NEAR(c["max_torque"].get<double>(), lib.torque, 1e-12 * lib.torque);
  EXPECT_NEAR(c["contact_radius"].get<double>(), lib.contact.patch.contact_radius,
              1e-12 * lib.contact.patch.contact_radius);
  EXPECT_EQ(c["updates"].get<int>(), lib.updates);
  EXPECT_NEAR(c["e_z"].get<double>(), lib.torque / (mu * F), 1e-12);
  EXPECT_NEAR(c["frictionless_max_torque"].get<double>(), j["max_torque"].get<double>(),
              1e-7 * j["max_torque"].get<double>());  // the Newton start re-converges (1e-9 F)
  // a symmetric patch: the coupling changes τ_max at second order only (< 2 %)
  EXPECT_NEAR(c["max_torque"].get<double>(), j["max_torque"].get<double>(),
              0.02 * j["max_torque"].get<double>());
  EXPECT_LT(c["residual"].get<double>(), 1e-8);
}

// Neo-Hookean against a cylinder (axis x): converged, τ near the frictionless τ_max (< 2 %: the
// coupling's second-order change on a patch symmetric under the half turn), the COP near the
// axis of the half-turn symmetry (< 5 % of a, the plane CLI test's bound).
TEST(CliContactCoupledSurface, NeoHookeanCylinder) {
  const auto r = run_cli(with(kBall, {"--surface", "cylinder:0.01", "--material", "neo-hookean"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["solver"]["name"], "newton");
  EXPECT_EQ(j["rigid_body"]["shape"], "cylinder");
  const auto& c = j["coupled_friction"];
  EXPECT_EQ(c["status"], "converged");
  const double tau0 = j["max_torque"].get<double>();
  EXPECT_NEAR(c["max_torque"].get<double>(), tau0, 0.02 * tau0);
  EXPECT_LT(c["pressure_center_shift"].get<double>(),
            0.05 * c["frictionless_contact_radius"].get<double>());
  EXPECT_LT(c["residual"].get<double>(), 1e-8);
}

// The rejections: the results are JSON only; the curved coupled solve takes the active set.
TEST(CliContactCoupledSurface, Rejections) {
  std::vector<std::string> args = with(kBall, {"--surface", "sphere:0.01"});
  args.erase(std::find(args.begin(), args.end(), "--json"));
  const auto r = run_cli(args);
  EXPECT_EQ(r.status, kExitInvalidInput);
  EXPECT_NE(r.err.find("--coupled-friction: reports its results in the JSON output: add --json"),
            std::string::npos)
      << r.err;
  const auto smoothed =
      run_cli(with(kBall, {"--surface", "sphere:0.01", "--contact-method", "smoothed"}));
  EXPECT_EQ(smoothed.status, kExitInvalidInput);
  EXPECT_NE(smoothed.err.find("--coupled-friction: with a curved --surface takes "
                              "--contact-method active-set"),
            std::string::npos)
      << smoothed.err;
  EXPECT_NE(smoothed.err.find("got smoothed and --surface sphere:0.01"), std::string::npos)
      << smoothed.err;
}

}  // namespace
}  // namespace softgrasp::cli
