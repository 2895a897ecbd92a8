// `softgrasp contact --coupled-friction` with the Newton solver (--material neo-hookean,
// --element anp), end to end through softgrasp::cli::run.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "cli.hpp"
#include "contact_command.hpp"
#include "testing/cli_runner.hpp"

namespace softgrasp::cli {
namespace {

using softgrasp::testing::run_cli;

// R = 10 mm, E = 1 MPa, ν = 0.3, μ = 0.5, F = 0.05 N (a/R = 0.07); 0.3 mm elements: a coarse
// mesh (≈ 2.3 across a), enough to compare the solvers on one mesh.
const std::vector<std::string> kSphere = {
    "contact",  "--finger", "sphere",    "--radius", "0.01",
    "--youngs", "1e6",      "--poisson", "0.3",      "--mu",
    "0.5",      "--force",  "0.05",      "--json",   "--coupled-friction"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

TEST(CliContactCoupledNewton, NeoHookeanTorsionAboutTheCop) {
  const auto linear = run_cli(with(kSphere, {"--resolution", "0.0003"}));
  ASSERT_EQ(linear.status, 0) << linear.err;
  const auto nh = run_cli(with(kSphere, {"--resolution", "0.0003", "--material", "neo-hookean"}));
  ASSERT_EQ(nh.status, 0) << nh.err;
  const auto jl = nlohmann::json::parse(linear.out);
  const auto j = nlohmann::json::parse(nh.out);
  EXPECT_EQ(j["solver"]["name"], "newton");
  const auto& c = j["coupled_friction"];
  EXPECT_EQ(c["status"], "converged");
  // the coupled solve starts from this very frictionless solve (warm start at the same force):
  // the same τ_max to the Newton tolerance (1e-9 of F; 1e-7 relative leaves room)
  const double tau0 = j["max_torque"].get<double>();
  EXPECT_NEAR(c["frictionless_max_torque"].get<double>(), tau0, 1e-7 * tau0);
  // a symmetric patch: the coupling changes τ_max at second order only (< 2 %); neo-Hookean at
  // a/R = 0.07 is within 1 % of the linear coupled torque (O((a/R)²) large-strain terms)
  const double tau = c["max_torque"].get<double>();
  EXPECT_NEAR(tau, tau0, 0.02 * tau0);
  EXPECT_NEAR(tau, jl["coupled_friction"]["max_torque"].get<double>(), 0.01 * tau);
  EXPECT_NEAR(c["e_z"].get<double>(), tau / (0.5 * 0.05), 1e-12);
  EXPECT_GE(c["updates"].get<int>(), 1);
  EXPECT_LT(c["residual"].get<double>(), 1e-8);
  EXPECT_LT(c["pressure_center_shift"].get<double>(),
            0.05 * c["frictionless_contact_radius"].get<double>());
}

TEST(CliContactCoupledNewton, AnpElement) {
  const auto anp = run_cli(with(kSphere, {"--element", "anp", "--resolution", "0.0005"}));
  ASSERT_EQ(anp.status, 0) << anp.err;
  const auto j = nlohmann::json::parse(anp.out);
  EXPECT_EQ(j["element"], "anp");
  EXPECT_EQ(j["coupled_friction"]["status"], "converged");
  const double tau0 = j["max_torque"].get<double>();
  EXPECT_NEAR(j["coupled_friction"]["max_torque"].get<double>(), tau0, 0.02 * tau0);
  // curved rigid bodies: contact_coupled_surface_test.cpp
}

}  // namespace
}  // namespace softgrasp::cli
