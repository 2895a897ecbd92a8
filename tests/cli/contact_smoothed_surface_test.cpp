// `softgrasp contact --contact-method smoothed --surface cylinder:R` (the smoothed eq. 7 against a
// curved rigid body, issue 3 item 4), run in-process through softgrasp::cli::run and checked
// against the library call and the active set.

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "testing/cli_runner.hpp"

namespace softgrasp::cli {
namespace {

using softgrasp::testing::run_cli;

// The JSON equals NewtonContactSolver::solve(cylinder, d, smoothed options) on the mesh the CLI
// documents (hemisphere graded for the one-body Hertz radius at --resolution; the cylinder
// touches the pole from below along e_x, moving along +z): the same code on the same doubles,
// 1e-12 relative (17 digits in the JSON). The active set (--contact-method active-set, here the
// condensed linear curved solve: the same equations) agrees to the smoothing's 1e-5 deviation
// measured in test_fem_newton_surface_smoothed (≤ 3e-6).
TEST(CliContactSmoothedSurface, CylinderMatchesTheLibraryAndTheActiveSet) {
  const double R1 = 0.01, R2 = 0.01, E = 1e6, nu = 0.3, F = 0.03, h = 0.0005;
  auto args = [](const std::string& method) {
    std::istringstream in(
        "contact --finger sphere --radius 0.01 --youngs 1e6 --poisson 0.3 --force 0.03 "
        "--resolution 0.0005 --surface cylinder:0.01 --json --contact-method " +
        method);
    std::vector<std::string> a;
    for (std::string word; in >> word;) a.push_back(word);
    return a;
  };
  const auto r = run_cli(args("smoothed"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["inputs"]["contact_method"], "smoothed");
  EXPECT_EQ(j["rigid_body"]["shape"], "cylinder");
  EXPECT_EQ(j["solver"]["name"], "newton");
  fem::SphereFingertipOptions o;
  o.radius = R1;
  o.contact_radius = std::min(R1, fem::hertz_sphere_on_plane(R1, E, nu, F).contact_radius);
  o.elements_across_contact = std::max(1.0, o.contact_radius / h);
  fem::NewtonContactSolver solver(fem::make_sphere_fingertip(o), fem::ElasticMaterial{E, nu});
  fem::NewtonContactOptions no;
  no.normal_force = F;
  no.friction_coefficient = j["inputs"]["mu"].get<double>();
  no.material_model = fem::MaterialModel::kLinear;
  no.method = fem::ContactMethod::kSmoothed;
  const fem::RigidSurface cylinder =
      fem::RigidSurface::cylinder(Vec3(0, 0, -R1 - R2), Vec3::UnitX(), R2);
  const fem::PlaneContactResult lib = solver.solve(cylinder, Vec3::UnitZ(), no);
  ASSERT_EQ(lib.status, fem::SolveStatus::kConverged);
  EXPECT_EQ(j["mesh"]["nodes"], solver.mesh().num_nodes());
  const std::vector<std::pair<const char*, double>> expected = {
      {"approach", lib.approach},
      {"contact_area", lib.patch.area},
      {"max_torque", lib.patch.max_torque},
      {"peak_pressure", lib.patch.peak_pressure}};
  for (const auto& [key, value] : expected) {
    EXPECT_NEAR(j[key].get<double>(), value, 1e-12 * std::abs(value)) << key;
  }
  EXPECT_EQ(j["iterations"], lib.iterations);
  const auto exact = run_cli(args("active-set"));
  ASSERT_EQ(exact.status, 0) << exact.err;
  const auto x = nlohmann::json::parse(exact.out);
  for (const char* key : {"approach", "contact_area", "max_torque"}) {
    EXPECT_NEAR(j[key].get<double>() / x[key].get<double>(), 1.0, 1e-5) << key;
  }
}

}  // namespace
}  // namespace softgrasp::cli
