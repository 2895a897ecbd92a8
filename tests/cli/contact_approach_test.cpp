// `softgrasp contact --approach D` through the Newton solver (--material neo-hookean,
// --contact-method smoothed) and against curved rigid bodies (--surface sphere:R|cylinder:R),
// run in-process through softgrasp::cli::run: against the library on the documented mesh, the
// round trip through --force, and the options that still refuse a prescribed approach.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "testing/cli_runner.hpp"

namespace softgrasp::cli {
namespace {

using softgrasp::testing::run_cli;

const std::vector<std::string> kSphere = {
    "contact",   "--finger", "sphere", "--radius", "0.01",         "--youngs", "1e6",
    "--poisson", "0.3",      "--mu",   "0.5",      "--resolution", "0.0003"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// The JSON of a neo-Hookean run at --approach D against a 10 mm ball equals
// NewtonContactSolver::solve(ball, d, options with approach D) on the mesh docs/cli.md describes
// (the hemisphere graded for the Hertz force at D, two-body radius 1/R = 1/R1 + 1/R2): the same
// code on the same doubles, so 1e-12 relative (the JSON keeps 17 digits). normal_force is the
// force along the approach direction, Σλ_i (m_i·d).
TEST(CliContactApproach, NeoHookeanBallMatchesTheLibrary) {
  const double R1 = 0.01, R2 = 0.01, E = 1e6, nu = 0.3, mu = 0.5, h = 0.0003, D = 4e-5;
  const auto r = run_cli(with(kSphere, {"--approach", "4e-5", "--surface", "sphere:0.01",
                                        "--material", "neo-hookean", "--json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double R = 1.0 / (1.0 / R1 + 1.0 / R2);
  const double e_star = E / (1.0 - nu * nu);
  const double f_grade = 4.0 / 3.0 * e_star * std::sqrt(R) * std::pow(D, 1.5);
  fem::SphereFingertipOptions o;
  o.radius = R1;
  o.contact_radius = std::min(R1, fem::hertz_sphere_on_plane(R1, E, nu, f_grade).contact_radius);
  o.elements_across_contact = std::max(1.0, o.contact_radius / h);
  fem::NewtonContactSolver solver(fem::make_sphere_fingertip(o), fem::ElasticMaterial{E, nu});
  fem::NewtonContactOptions no;
  no.approach = D;
  no.friction_coefficient = mu;
  no.material_model = fem::MaterialModel::kNeoHookean;
  const Vec3 d = Vec3::UnitZ();
  const fem::RigidSurface ball = fem::RigidSurface::sphere(Vec3(0, 0, -R1 - R2), R2);
  const fem::PlaneContactResult lib = solver.solve(ball, d, no);
  ASSERT_EQ(lib.status, fem::SolveStatus::kConverged);
  double F = 0.0;
  for (Eigen::Index i = 0; i < lib.traction.size(); ++i)
    F += lib.traction(i) * lib.contact_normal.row(i).dot(d.transpose());
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["solver"]["name"], "newton");
  EXPECT_EQ(j["inputs"]["approach"].get<double>(), D);
  EXPECT_TRUE(j["inputs"]["forces"].is_null());
  EXPECT_EQ(j["approach"].get<double>(), D);
  EXPECT_NEAR(j["normal_force"].get<double>(), F, 1e-12 * F);
  EXPECT_NEAR(j["contact_radius"].get<double>(), lib.patch.contact_radius,
              1e-12 * lib.patch.contact_radius);
  EXPECT_NEAR(j["max_torque"].get<double>(), lib.patch.max_torque, 1e-12 * lib.patch.max_torque);
  EXPECT_EQ(j["contact_nodes"].get<std::size_t>(), lib.patch.nodes.size());
  // the Hertz reference is evaluated at the resulting force
  const fem::HertzContact hz = fem::hertz_sphere_on_plane(R, E, nu, F);
  EXPECT_NEAR(j["hertz"]["contact_radius"].get<double>(), hz.contact_radius,
              1e-12 * hz.contact_radius);
}

// --force F, then --approach at the δ it reports gives F back, for the Newton paths and the
// curved bodies. The two runs' meshes are graded for slightly different forces (the approach
// run estimates its force by Hertz from δ), so they agree to the discretisation error, not to
// round-off: 1 % (measured +0.07 to +0.13 %).
TEST(CliContactApproach, RoundTripThroughTheForce) {
  const std::vector<std::vector<std::string>> cases = {
      {"--material", "neo-hookean"},
      {"--contact-method", "smoothed"},
      {"--surface", "sphere:0.01"},
      {"--surface", "cylinder:0.01", "--contact-method", "smoothed"},
  };
  for (const auto& extra : cases) {
    std::string name;
    for (const std::string& e : extra) name += (name.empty() ? "" : " ") + e;
    SCOPED_TRACE(name);
    const auto by_force = run_cli(with(with(kSphere, extra), {"--force", "0.03", "--json"}));
    ASSERT_EQ(by_force.status, 0) << by_force.err;
    const auto jf = nlohmann::json::parse(by_force.out);
    const double delta = jf["approach"].get<double>();
    const auto by_approach = run_cli(
        with(with(kSphere, extra), {"--approach", fmt::format("{:.17g}", delta), "--json"}));
    ASSERT_EQ(by_approach.status, 0) << by_approach.err;
    const auto ja = nlohmann::json::parse(by_approach.out);
    EXPECT_EQ(ja["status"], "converged");
    EXPECT_EQ(ja["approach"].get<double>(), delta);
    const double F = ja["normal_force"].get<double>();
    std::printf("%s: F back %.6f N (%+.3f %%)\n", name.c_str(), F, 100.0 * (F / 0.03 - 1.0));
    EXPECT_NEAR(F, 0.03, 0.01 * 0.03);
    EXPECT_NEAR(ja["contact_radius"].get<double>(), jf["contact_radius"].get<double>(),
                0.01 * jf["contact_radius"].get<double>());
  }
}

// The options that need forces still refuse --approach, with one line naming it.
TEST(CliContactApproach, RefusedWhereForcesAreNeeded) {
  struct Case {
    std::vector<std::string> args;
    const char* expected;
  };
  const std::vector<Case> cases = {
      {{"--approach", "5e-5", "--coupled-friction", "--json"},
       "--approach: --coupled-friction, --limit-surface and --mujoco-force take forces, got "
       "--coupled-friction"},
      {{"--approach", "5e-5", "--coupled-friction", "--json", "--surface", "sphere:0.01",
        "--material", "neo-hookean"},
       "take forces, got --coupled-friction"},
      {{"--approach", "5e-5", "--limit-surface", "--json"}, "take forces, got --limit-surface"},
      {{"--approach", "5e-5", "--mujoco-force", "1"}, "take forces, got --mujoco-force"},
      {{"--approach", "5e-5", "--forces", "0.01:0.05:3"}, "--forces excludes --approach"},
      {{"--approach", "0", "--material", "neo-hookean"}, "--approach: must be > 0 (m), got 0"},
      {{"--approach", "inf", "--surface", "sphere:0.01"}, "--approach: must be a finite number"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(with(kSphere, c.args));
    EXPECT_EQ(r.status, kExitInvalidInput) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace softgrasp::cli
