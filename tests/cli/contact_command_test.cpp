// `softgrasp contact` golden, export and rejection tests, run in-process through
// softgrasp::cli::run. Meshes are coarse (a few thousand nodes) so the file runs in seconds.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "testing/cli_runner.hpp"
#include "contact_command.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "svg_plot.hpp"

namespace softgrasp::cli {
namespace {

namespace fs = std::filesystem;

using Outcome = softgrasp::testing::CliOutcome;
using softgrasp::testing::run_cli;

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_contact_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has_partial_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().string().find(".partial") != std::string::npos) return true;
  }
  return false;
}

// The Hertz case of docs/fem.md's validation table: R = 10 mm, E = 1 MPa, ν = 0.3, μ = 0.5,
// F = 0.05 N (a = 0.699 mm, a/R = 0.07). --resolution 0.23 mm puts 3 longest tet edges
// (≈ 4.5 surface edges) across a: 4.4k nodes, ≈ 1.5 s.
constexpr double kRadius = 0.01;
constexpr double kYoungs = 1e6;
constexpr double kPoisson = 0.3;
constexpr double kMu = 0.5;
const std::vector<std::string> kSphere = {"contact", "--finger", "sphere", "--radius", "0.01",
                                          "--youngs", "1e6", "--poisson", "0.3", "--mu", "0.5",
                                          "--resolution", "0.00023"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// Tolerance: docs/fem.md measures the contact radius ≈ 1.3 % below Hertz at fine meshes (finite
// body, exact sphere profile) and −1.1 % at 4 elements across a; the patch edge is located inside
// the elements, so the coarse mesh here adds about 1 % more (measured −2.4 %, τ_max −1.8 %).
// 5 % leaves twice that margin while still catching node counting (±15 % at 3 nodes across a,
// REFERENCES §4) or a wrong modulus (E* off by (1−ν²) is 3 % in a, with ν = 0.3).
TEST(CliContact, SphereContactRadiusMatchesHertz) {
  const Outcome r = run_cli(with(kSphere, {"--force", "0.05", "--json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no progress lines for a single force
  const auto j = nlohmann::json::parse(r.out);
  const fem::HertzContact h = fem::hertz_sphere_on_plane(kRadius, kYoungs, kPoisson, 0.05);
  const double a = j["contact_radius"].get<double>();
  EXPECT_NEAR(a / h.contact_radius, 1.0, 0.05) << a;
  EXPECT_NEAR(j["max_torque"].get<double>() / (kMu * h.max_torque_per_mu), 1.0, 0.05);
  EXPECT_NEAR(j["hertz"]["contact_radius"].get<double>(), h.contact_radius, 1e-15);
  EXPECT_NEAR(a, std::sqrt(j["contact_area"].get<double>() / std::numbers::pi), 1e-15);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["normal_force"].get<double>(), 0.05, 1e-15);
  const double tau = j["max_torque"].get<double>();
  EXPECT_NEAR(j["e_z"].get<double>(), tau / (kMu * 0.05), 1e-12);
  EXPECT_NEAR(j["torsional_friction"].get<double>(), tau / 0.05, 1e-12);
  for (const char* key :
       {"normal_force", "contact_area", "contact_radius", "peak_pressure", "pressure_center",
        "max_torque", "e_z", "torsional_friction", "boundary", "approach", "status", "iterations",
        "residual", "mesh", "inputs", "samples", "solver", "plane", "contact_nodes"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_FALSE(j.contains("fit"));
  EXPECT_EQ(j["samples"].size(), 1u);
  EXPECT_GT(j["mesh"]["nodes"].get<int>(), 1000);
  EXPECT_GT(j["mesh"]["tets"].get<int>(), j["mesh"]["nodes"].get<int>());
  EXPECT_EQ(j["inputs"]["finger"], "sphere");
  EXPECT_EQ(j["inputs"]["material"], "linear");
  EXPECT_EQ(j["inputs"]["contact_method"], "active_set");
  EXPECT_EQ(j["inputs"]["youngs_modulus"], kYoungs);
  EXPECT_EQ(j["inputs"]["forces"], nlohmann::json::array({0.05}));
  // the boundary lies on the advanced plane z = −R + δ, around the pole
  const double plane_z = -kRadius + j["approach"].get<double>();
  ASSERT_GE(j["boundary"].size(), 3u);
  for (const auto& p : j["boundary"]) {
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR(p[2].get<double>(), plane_z, 1e-9);
    EXPECT_LT(std::hypot(p[0].get<double>(), p[1].get<double>()), 1.5 * h.contact_radius);
  }
  EXPECT_NEAR(j["pressure_center"][0].get<double>(), 0.0, 0.05 * h.contact_radius);
  EXPECT_NEAR(j["pressure_center"][2].get<double>(), plane_z, 1e-9);
  // peak nodal pressure is noisy (docs/fem.md: +5 to +12 % of p0): loose
  EXPECT_NEAR(j["peak_pressure"].get<double>() / h.peak_pressure, 1.0, 0.3);
}

// --approach: the approach a --force run found gives that force back. The two runs' meshes are
// graded for slightly different contact radii (the approach run estimates its force by Hertz from
// δ, which includes the finite body's compliance), so they agree to the discretisation error,
// not to round-off: 1 % (measured 1.4e-4 at the default resolution).
TEST(CliContact, PrescribedApproachGivesBackTheForce) {
  const Outcome by_force = run_cli(with(kSphere, {"--force", "0.05", "--json"}));
  ASSERT_EQ(by_force.status, 0) << by_force.err;
  const auto jf = nlohmann::json::parse(by_force.out);
  const double delta = jf["approach"].get<double>();
  const Outcome by_approach =
      run_cli(with(kSphere, {"--approach", fmt::format("{:.17g}", delta), "--json"}));
  ASSERT_EQ(by_approach.status, 0) << by_approach.err;
  const auto ja = nlohmann::json::parse(by_approach.out);
  EXPECT_EQ(ja["status"], "converged");
  EXPECT_DOUBLE_EQ(ja["approach"].get<double>(), delta);
  EXPECT_DOUBLE_EQ(ja["inputs"]["approach"].get<double>(), delta);
  EXPECT_TRUE(ja["inputs"]["forces"].is_null());
  EXPECT_NEAR(ja["normal_force"].get<double>(), 0.05, 0.01 * 0.05);
  EXPECT_NEAR(ja["contact_radius"].get<double>(), jf["contact_radius"].get<double>(),
              0.01 * jf["contact_radius"].get<double>());
}

TEST(CliContact, SphereSweepFollowsPowerLawAndExports) {
  const fs::path dir = temp_dir("sweep");
  const std::string csv = (dir / "sweep.csv").string();
  const std::string svg = (dir / "sweep.svg").string();
  const std::string vtu = (dir / "sweep.vtu").string();
  const Outcome r = run_cli(with(kSphere, {"--forces", "0.01:0.05:5", "--json", "--csv", csv,
                                           "--plot", svg, "--vtu", vtu, "--mujoco-force",
                                           "0.035"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["samples"].size(), 5u);
  EXPECT_FALSE(j.contains("contact_radius"));  // a sweep reports per sample
  // progress: one line per force on stderr
  for (int i = 1; i <= 5; ++i) {
    EXPECT_NE(r.err.find(fmt::format("contact: {}/5 forces, F = ", i)), std::string::npos) << r.err;
  }
  double last_ez = 0.0;
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& s = j["samples"][i];
    EXPECT_NEAR(s["normal_force"].get<double>(), 0.01 * static_cast<double>(i + 1), 1e-15);
    EXPECT_EQ(s["status"], "converged");
    EXPECT_GE(s["e_z"].get<double>(), last_ez) << i;  // e_z non-decreasing (Hertz: ∝ F^(1/3))
    last_ez = s["e_z"].get<double>();
    for (const char* key : {"contact_radius", "max_torque", "boundary", "approach", "iterations"}) {
      EXPECT_TRUE(s.contains(key)) << key;
    }
  }
  // Hertz: a ∝ N^(1/3), τ_max ∝ N^(4/3); the mesh is graded for the largest force, so the
  // smallest forces have fewer elements across a (measured γ = 0.326)
  const auto& fit = j["fit"];
  EXPECT_NEAR(fit["contact_radius"]["gamma"].get<double>(), 1.0 / 3.0, 0.02);
  EXPECT_LT(fit["contact_radius"]["rms_log_residual"].get<double>(), 0.02);
  EXPECT_NEAR(fit["max_torque"]["exponent"].get<double>(), 4.0 / 3.0, 0.02);
  EXPECT_NEAR(fit["max_torque"]["gamma"].get<double>(),
              fit["max_torque"]["exponent"].get<double>() - 1.0, 1e-15);
  // k·μ·N^(1+γ) reproduces τ_max at the middle force to the fit's residual
  const double k = fit["max_torque"]["k"].get<double>();
  const double tau_fit = k * kMu * std::pow(0.03, fit["max_torque"]["exponent"].get<double>());
  EXPECT_NEAR(tau_fit / j["samples"][2]["max_torque"].get<double>(), 1.0, 0.02);

  // MuJoCo export: 0.035 N lies halfway between samples 2 and 3
  const double mu_tor = 0.5 * (j["samples"][2]["torsional_friction"].get<double>() +
                               j["samples"][3]["torsional_friction"].get<double>());
  EXPECT_NEAR(j["mujoco"]["torsional_friction"].get<double>(), mu_tor, 1e-12 * mu_tor);
  EXPECT_EQ(j["mujoco"]["snippet"].get<std::string>(),
            fmt::format("<geom condim=\"4\" friction=\"0.5 {:.6g} 0.0001\"/>", mu_tor));

  // CSV: header + one row per force, the same numbers as the JSON
  std::istringstream lines(read_text(csv));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "normal_force,contact_radius,max_torque,e_z,torsional_friction,status");
  int rows = 0;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 6u) << line;
    const auto& s = j["samples"][static_cast<std::size_t>(rows)];
    EXPECT_NEAR(std::stod(cells[0]), s["normal_force"].get<double>(), 1e-12);
    EXPECT_NEAR(std::stod(cells[1]) / s["contact_radius"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(std::stod(cells[2]) / s["max_torque"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(std::stod(cells[3]) / s["e_z"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(std::stod(cells[4]) / s["torsional_friction"].get<double>(), 1.0, 1e-9);
    EXPECT_EQ(cells[5], "converged");
    ++rows;
  }
  EXPECT_EQ(rows, 5);

  // SVG: one polyline with 5 points, axis labels with units
  const std::string text = read_text(svg);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_NE(text.find("normal force f_n (N)"), std::string::npos);
  EXPECT_NE(text.find("(N\u00b7mm)"), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("<polyline[^>]*points=\"([^\"]*)\"")));
  std::istringstream pts(m[1].str());
  int points = 0;
  for (std::string p; pts >> p; ++points) {
    EXPECT_TRUE(std::regex_match(p, std::regex("[0-9.]+,[0-9.]+"))) << p;
  }
  EXPECT_EQ(points, 5);

  // VTU of the last solution
  const std::string v = read_text(vtu);
  EXPECT_NE(v.find("<VTKFile"), std::string::npos);
  EXPECT_NE(v.find("displacement"), std::string::npos);
  EXPECT_FALSE(has_partial_files(dir));
}

// Paper Fig. 3: at equal force the flat location (√(ρ₁ρ₂) = 33 mm) has a larger patch and more
// torsional friction than the round one (4.4 mm). 1 mm elements: 3.8k / 1.8k nodes.
TEST(CliContact, PadFlatGivesMoreTorqueThanRound) {
  double torque[2] = {0.0, 0.0};
  double radius[2] = {0.0, 0.0};
  const char* locations[2] = {"flat", "round"};
  for (int i = 0; i < 2; ++i) {
    const Outcome r = run_cli({"contact", "--finger", "pad", "--location", locations[i],
                               "--force", "0.5", "--resolution", "0.001", "--json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["inputs"]["location"], locations[i]);
    EXPECT_EQ(j["status"], "converged");
    torque[i] = j["max_torque"].get<double>();
    radius[i] = j["contact_radius"].get<double>();
    // circular Hertz with √(ρ₁ρ₂): within 15 % on this coarse mesh (the flat patch is elliptical)
    EXPECT_NEAR(radius[i] / j["hertz"]["contact_radius"].get<double>(), 1.0, 0.15) << locations[i];
    EXPECT_NEAR(j["pad_site"]["effective_radius"].get<double>(), i == 0 ? 0.0330 : 0.00436,
                1e-4);
  }
  EXPECT_GT(torque[0], 1.5 * torque[1]);
  EXPECT_GT(radius[0], radius[1]);
}

// A Gmsh 2.2 file of the built-in hemisphere (its flat face as the "fixed" surface group) gives
// the same answer as --finger sphere on the same mesh.
TEST(CliContact, GmshFileMatchesBuiltInSphere) {
  fem::SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius = fem::hertz_sphere_on_plane(kRadius, kYoungs, kPoisson, 0.05).contact_radius;
  o.elements_across_contact = 2.0;
  const fem::TetMesh mesh = fem::make_sphere_fingertip(o);
  std::string s =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n2\n2 1 \"fixed\"\n3 2 \"soft\"\n$EndPhysicalNames\n";
  s += fmt::format("$Nodes\n{}\n", mesh.num_nodes());
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    s += fmt::format("{} {:.17g} {:.17g} {:.17g}\n", i + 1, mesh.nodes()(i, 0), mesh.nodes()(i, 1),
                     mesh.nodes()(i, 2));
  }
  std::vector<std::string> elements;
  const auto& faces = mesh.boundary_faces();
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    if (mesh.is_fixed(faces(f, 0)) && mesh.is_fixed(faces(f, 1)) && mesh.is_fixed(faces(f, 2))) {
      elements.push_back(fmt::format("2 2 1 1 {} {} {}", faces(f, 0) + 1, faces(f, 1) + 1,
                                     faces(f, 2) + 1));
    }
  }
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    elements.push_back(fmt::format("4 2 2 2 {} {} {} {}", mesh.tets()(t, 0) + 1,
                                   mesh.tets()(t, 1) + 1, mesh.tets()(t, 2) + 1,
                                   mesh.tets()(t, 3) + 1));
  }
  s += fmt::format("$EndNodes\n$Elements\n{}\n", elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) s += fmt::format("{} {}\n", e + 1, elements[e]);
  s += "$EndElements\n";
  const fs::path file = temp_dir("gmsh") / "hemisphere.msh";
  std::ofstream(file) << s;

  const std::vector<std::string> common = {"--youngs", "1e6", "--mu", "0.5", "--force", "0.05",
                                           "--json"};
  const Outcome from_file = run_cli(with({"contact", "--finger", file.string()}, common));
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  const Outcome built_in = run_cli(with(
      {"contact", "--finger", "sphere", "--resolution", fmt::format("{:.17g}", o.contact_radius / 2)},
      common));
  ASSERT_EQ(built_in.status, 0) << built_in.err;
  const auto jf = nlohmann::json::parse(from_file.out);
  const auto js = nlohmann::json::parse(built_in.out);
  EXPECT_EQ(jf["mesh"]["nodes"], js["mesh"]["nodes"]);
  EXPECT_EQ(jf["mesh"]["fixed_nodes"], js["mesh"]["fixed_nodes"]);
  EXPECT_EQ(jf["inputs"]["finger"], "file");
  EXPECT_EQ(jf["inputs"]["mesh_file"], file.string());
  EXPECT_TRUE(jf["mesh"]["expected_contact_radius"].is_null());
  EXPECT_NEAR(jf["plane"]["point"][2].get<double>(), -kRadius, 1e-12);
  for (const char* key : {"contact_radius", "max_torque", "approach"}) {
    EXPECT_NEAR(jf[key].get<double>() / js[key].get<double>(), 1.0, 1e-8) << key;
  }
}

TEST(CliContact, TableOutputWithSmoothedNewton) {
  const Outcome r = run_cli({"contact", "--youngs", "1e6", "--force", "0.05", "--resolution",
                             "0.0005", "--contact-method", "smoothed", "--mujoco-force", "0.05"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* text : {"hemisphere R = 10 mm", "contact smoothed", "solver    newton",
                           "converged", "tau [N mm]", "<geom condim=\"4\" friction=\"1 "}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
}

TEST(CliContact, NonConvergenceExitsWithStatus3AndWritesNothing) {
  const fs::path dir = temp_dir("noconv");
  const std::string csv = (dir / "out.csv").string();
  const Outcome r =
      run_cli(with(kSphere, {"--force", "0.05", "--max-iterations", "1", "--json", "--csv", csv}));
  EXPECT_EQ(r.status, kExitNotConverged);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  for (const char* text : {"did not converge at F = 0.05 N", "status max_iterations",
                           "1 iterations", "residual"}) {
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_TRUE(fs::is_empty(dir));
}

struct Rejection {
  const char* name;
  std::vector<std::string> args;  // after "contact"
  const char* expected;           // substring naming the option and the value
};

class CliContactRejects : public ::testing::TestWithParam<Rejection> {};

TEST_P(CliContactRejects, WithOneLineNamingOptionAndValue) {
  const Rejection& c = GetParam();
  const fs::path dir = temp_dir(std::string("reject_") + c.name);
  // a valid output path too: nothing may be written on rejection
  const std::string csv = (dir / "out.csv").string();
  std::vector<std::string> args = {"contact"};
  args.insert(args.end(), c.args.begin(), c.args.end());
  if (std::find(c.args.begin(), c.args.end(), "--csv") == c.args.end()) {
    args.insert(args.end(), {"--csv", csv});
  }
  const Outcome r = run_cli(args);
  EXPECT_EQ(r.status, kExitInvalidInput) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_EQ(r.err.rfind("softgrasp: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
}

INSTANTIATE_TEST_SUITE_P(
    Contact, CliContactRejects,
    ::testing::Values(
        Rejection{"negative_force", {"--force", "-1"}, "--force: must be > 0 (N), got -1"},
        Rejection{"zero_force", {"--force", "0"}, "--force: must be > 0 (N), got 0"},
        Rejection{"text_force", {"--force", "1N"}, "--force: must be a finite number (N), got \"1N\""},
        Rejection{"nan_force", {"--force", "nan"}, "--force: must be a finite number (N), got \"nan\""},
        Rejection{"poisson_half", {"--poisson", "0.5"}, "--poisson: must be in (-1, 0.5), got 0.5"},
        Rejection{"poisson_minus_one", {"--poisson", "-1"}, "--poisson: must be in (-1, 0.5), got -1"},
        Rejection{"youngs_zero", {"--youngs", "0"}, "--youngs: must be > 0 (Pa), got 0"},
        Rejection{"youngs_negative", {"--youngs", "-2e5"}, "--youngs: must be > 0 (Pa), got -2e5"},
        Rejection{"radius_negative", {"--radius", "-0.01"}, "--radius: must be > 0 (m), got -0.01"},
        Rejection{"mu_negative", {"--mu", "-0.1"}, "--mu: must be >= 0, got -0.1"},
        Rejection{"range_two_fields", {"--forces", "1:2"}, "need three fields separated by ':'), got \"1:2\""},
        Rejection{"range_four_fields", {"--forces", "1:2:3:4"}, "got \"1:2:3:4\""},
        Rejection{"range_text", {"--forces", "a:b:3"}, "a field is not a number), got \"a:b:3\""},
        Rejection{"range_reversed", {"--forces", "1:0.5:3"}, "F1 must be >= F0), got \"1:0.5:3\""},
        Rejection{"range_zero_start", {"--forces", "0:1:3"}, "F0 must be > 0), got \"0:1:3\""},
        Rejection{"range_zero_count", {"--forces", "1:2:0"}, "--forces: must be F0:F1:N"},
        Rejection{"range_one_count", {"--forces", "1:2:1"}, "N = 1 needs F0 = F1), got \"1:2:1\""},
        Rejection{"force_and_range", {"--force", "1", "--forces", "1:2:3"}, "--force excludes --forces"},
        Rejection{"negative_approach", {"--approach", "-1e-5"}, "--approach: must be > 0 (m), got -1e-5"},
        Rejection{"approach_and_force", {"--approach", "5e-5", "--force", "1"}, "--force excludes --approach"},
        Rejection{"approach_coupled", {"--approach", "5e-5", "--coupled-friction", "--json"},
                  "--coupled-friction, --limit-surface and --mujoco-force take forces"},
        Rejection{"unknown_location", {"--finger", "pad", "--location", "side"},
                  "--location: must be flat, intermediate or round, got \"side\""},
        Rejection{"location_on_sphere", {"--location", "flat"},
                  "--location: only used with --finger pad, got --finger sphere"},
        Rejection{"radius_on_pad", {"--finger", "pad", "--radius", "0.01"},
                  "--radius: only used with --finger sphere, got --finger pad"},
        Rejection{"unknown_finger", {"--finger", "cube"},
                  "--finger: must be sphere, pad, a Gmsh mesh FILE.msh or a closed surface "
                  "FILE.stl|.obj|.ply, got \"cube\""},
        Rejection{"missing_file", {"--finger", "/nonexistent/finger.msh"},
                  "--finger: /nonexistent/finger.msh: cannot open"},
        Rejection{"unknown_material", {"--material", "rubber"},
                  "--material: must be linear or neo-hookean, got \"rubber\""},
        Rejection{"unknown_element", {"--element", "fbar"},
                  "--element: must be auto, linear-tet or anp (averaged nodal pressure), got \"fbar\""},
        Rejection{"unknown_method", {"--contact-method", "penalty"},
                  "--contact-method: must be active-set or smoothed, got \"penalty\""},
        Rejection{"zero_resolution", {"--resolution", "0"}, "--resolution: must be > 0 (m), got 0"},
        Rejection{"resolution_too_fine", {"--force", "0.05", "--resolution", "1e-6"},
                  "--resolution: too fine"},
        Rejection{"resolution_above_radius", {"--resolution", "0.02"},
                  "--resolution: must be <= --radius 0.01 (m), got 0.02"},
        Rejection{"mujoco_outside", {"--forces", "0.1:0.2:2", "--mujoco-force", "0.5"},
                  "--mujoco-force: must lie within the solved forces [0.1, 0.2] (N), got 0.5"},
        Rejection{"plot_not_svg", {"--plot", "fig3.png"}, "--plot: must name an .svg file, got \"fig3.png\""},
        // missing parent directories are created; a file in their place is refused
        Rejection{"csv_file_in_the_way", {"--csv", "/dev/null/dir/out.csv"},
                  "--csv: cannot write \"/dev/null/dir/out.csv\": \"/dev/null\" is not a "
                  "directory"},
        Rejection{"vtu_file_in_the_way", {"--vtu", "/dev/null/dir/out.vtu"},
                  "--vtu: cannot write \"/dev/null/dir/out.vtu\""},
        Rejection{"max_iterations_zero", {"--max-iterations", "0"},
                  "--max-iterations: must be an integer in [1, 100000], got \"0\""},
        Rejection{"smoothing_without_method", {"--smoothing", "1e-4"},
                  "--smoothing: only used with --contact-method smoothed, got 1e-4"},
        Rejection{"smoothing_too_large", {"--contact-method", "smoothed", "--smoothing", "0.5"},
                  "--smoothing: must be in (0, 0.1], got 0.5"},
        Rejection{"load_steps_linear", {"--load-steps", "3"},
                  "--load-steps: only used by the Newton solver"},
        Rejection{"plane_normal_on_sphere", {"--plane-normal", "0,0,1"},
                  "--plane-normal: only used with --finger FILE.msh"},
        Rejection{"unknown_option", {"--forse", "1"}, "--forse"}),
    [](const ::testing::TestParamInfo<Rejection>& p) { return std::string(p.param.name); });

TEST(CliContact, RejectsMeshFileWithoutFixedGroupAndBadPlaneNormal) {
  const fs::path file = temp_dir("nofixed") / "free.msh";
  std::ofstream(file) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n"
                         "3 0 1 0\n4 0 0 1\n$EndNodes\n$Elements\n1\n1 4 2 1 1 1 2 3 4\n"
                         "$EndElements\n";
  const Outcome r = run_cli({"contact", "--finger", file.string()});
  EXPECT_EQ(r.status, kExitInvalidInput);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find("--finger: " + file.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fixed"), std::string::npos) << r.err;
  const Outcome n = run_cli({"contact", "--finger", file.string(), "--plane-normal", "0,0,0"});
  EXPECT_EQ(n.status, kExitInvalidInput);
  EXPECT_NE(n.err.find("--plane-normal: must be non-zero, got \"0,0,0\""), std::string::npos)
      << n.err;
  const Outcome t = run_cli({"contact", "--finger", file.string(), "--plane-normal", "0,1"});
  EXPECT_NE(t.err.find("--plane-normal: must be three numbers x,y,z, got \"0,1\""),
            std::string::npos)
      << t.err;
}

// --coupled-friction: torsion about the COP with the friction loads deforming the finger;
// --limit-surface: (f_t, τ) samples, the ellipsoid fit and the pure-torsion point.
TEST(CliContact, CoupledFrictionAndLimitSurfaceInTheJson) {
  const Outcome r =
      run_cli(with(kSphere, {"--force", "0.05", "--json", "--coupled-friction", "--limit-surface"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const fem::HertzContact h = fem::hertz_sphere_on_plane(kRadius, kYoungs, kPoisson, 0.05);
  const double hertz_tau = kMu * h.max_torque_per_mu;
  const auto& c = j["coupled_friction"];
  EXPECT_EQ(c["status"], "converged");
  // the frictionless reference is this very solve
  EXPECT_NEAR(c["frictionless_max_torque"].get<double>(), j["max_torque"].get<double>(),
              1e-12 * hertz_tau);
  // a symmetric patch: coupling changes τ_max only at second order (< 2 %), Hertz to 5 %
  const double tau = c["max_torque"].get<double>();
  EXPECT_NEAR(tau, j["max_torque"].get<double>(), 0.02 * hertz_tau);
  EXPECT_NEAR(tau / hertz_tau, 1.0, 0.05);
  EXPECT_NEAR(c["e_z"].get<double>(), tau / (kMu * 0.05), 1e-12);
  EXPECT_LT(c["pressure_center_shift"].get<double>(), 0.05 * h.contact_radius);
  const auto& ls = j["limit_surface"];
  EXPECT_EQ(ls["samples"].size(), 49u);  // the COP + 6 distances × 8 directions
  EXPECT_TRUE(ls["ellipsoid"]["positive_definite"].get<bool>());
  // REFERENCES §3: the exact limit curve lies inside the ellipse by at most ~6 %
  EXPECT_LT(ls["ellipsoid"]["rms_residual"].get<double>(), 0.06);
  EXPECT_TRUE(ls["pure_torsion"]["converged"].get<bool>());
  EXPECT_NEAR(ls["pure_torsion"]["torque"].get<double>() / j["max_torque"].get<double>(), 1.0,
              0.02);  // the COR with zero net force sits near the COP of a symmetric patch
  // rejections: the coupled solve takes the active set on curved bodies and speaks JSON
  // (Newton solver: contact_coupled_newton_test.cpp, curved: contact_coupled_surface_test.cpp)
  const Outcome nh = run_cli(with(kSphere, {"--surface", "sphere:0.02", "--coupled-friction",
                                            "--contact-method", "smoothed", "--json"}));
  EXPECT_EQ(nh.status, kExitInvalidInput);
  EXPECT_NE(nh.err.find("--coupled-friction: with a curved --surface takes --contact-method "
                        "active-set"),
            std::string::npos)
      << nh.err;
  const Outcome nj = run_cli(with(kSphere, {"--limit-surface"}));
  EXPECT_EQ(nj.status, kExitInvalidInput);
  EXPECT_NE(nj.err.find("--limit-surface: reports its results in the JSON output: add --json"),
            std::string::npos)
      << nj.err;
}

TEST(CliContact, HelpListsTheOptions) {
  const Outcome h = run_cli({"contact", "--help"});
  EXPECT_EQ(h.status, 0);
  for (const char* option : {"--finger", "--forces", "--mujoco-force", "--plot", "--resolution",
                             "--coupled-friction", "--limit-surface"}) {
    EXPECT_NE(h.out.find(option), std::string::npos) << option;
  }
}

TEST(CliContact, ElementAutoPicksAnpAboveNu045AndLinearTetsWarn) {
  // a coarse hemisphere (0.5 mm elements, ≈ 1.3 across a) at ν = 0.49: only the choice and its
  // reporting are checked here (accuracy: tests/fem/material/locking_test.cpp)
  const std::vector<std::string> base = {"contact", "--youngs", "1e6", "--poisson", "0.49",
                                         "--force", "0.05", "--resolution", "0.0005", "--json"};
  const Outcome a = run_cli(base);
  ASSERT_EQ(a.status, 0) << a.err;
  const nlohmann::json ja = nlohmann::json::parse(a.out);
  EXPECT_EQ(ja["element"], "anp");
  EXPECT_FALSE(ja.contains("warning"));
  EXPECT_EQ(ja["inputs"]["element"], "auto");
  EXPECT_EQ(ja["solver"]["name"], "newton");
  EXPECT_EQ(a.err.find("warning"), std::string::npos) << a.err;
  const Outcome t = run_cli(with(base, {"--element", "linear-tet"}));
  ASSERT_EQ(t.status, 0) << t.err;
  const nlohmann::json jt = nlohmann::json::parse(t.out);
  EXPECT_EQ(jt["element"], "linear-tet");
  EXPECT_EQ(jt["inputs"]["element"], "linear-tet");
  EXPECT_EQ(jt["solver"]["name"], "linear condensed active set");
  EXPECT_NE(jt.value("warning", std::string()).find("lock"), std::string::npos) << t.out;
  EXPECT_NE(t.err.find("softgrasp: warning: --poisson 0.49: linear tets lock"), std::string::npos)
      << t.err;
  // the locking-free patch is larger than the locked one
  EXPECT_GT(ja["contact_radius"].get<double>(), 1.02 * jt["contact_radius"].get<double>());
}

TEST(CliContactHelpers, SvgPlotTicksAndPoints) {
  EXPECT_DOUBLE_EQ(nice_tick_step(1.0), 0.2);
  EXPECT_DOUBLE_EQ(nice_tick_step(7.0), 2.0);
  EXPECT_DOUBLE_EQ(nice_tick_step(0.03), 0.01);
  LinePlot plot;
  plot.title = "a < b & c";
  plot.x_label = "f_n (N)";
  plot.y_label = "tau (N mm)";
  plot.series.push_back({"s", {0.5, 1.0, 2.0}, {0.3, 0.8, 1.9}});
  const std::string svg = render_svg(plot);
  EXPECT_NE(svg.find("a &lt; b &amp; c"), std::string::npos);
  EXPECT_NE(svg.find(">2.0</text>"), std::string::npos) << svg;  // x axis ends at 2.0
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '<') - std::count(svg.begin(), svg.end(), '>'), 0);
  plot.series[0].y.pop_back();
  EXPECT_THROW(render_svg(plot), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::cli
