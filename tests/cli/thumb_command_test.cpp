// `softgrasp thumb`'s option errors and the reproduction's human sections (the human data
// reader is softgrasp_io's: tests/io/human_fingerpad_file_test.cpp).
#include "thumb_command.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "reproduce_human.hpp"
#include <nlohmann/json.hpp>
#include <cmath>
#include <map>
#include "softgrasp/core/error.hpp"

namespace softgrasp::cli {
namespace {

TEST(CliThumbCommand, OptionErrorsNameTheOption) {
  auto run_args = [](std::vector<std::string> args) {
    std::vector<const char*> argv{"softgrasp", "thumb"};
    for (const auto& a : args) argv.push_back(a.c_str());
    std::ostringstream out, err;
    const int rc = run(static_cast<int>(argv.size()), argv.data(), out, err);
    return std::pair{rc, err.str()};
  };
  for (auto [args, part] :
       {std::pair{std::vector<std::string>{"--level", "3"}, std::string("--level")},
        std::pair{std::vector<std::string>{"--nu", "0.5"}, std::string("--nu")},
        std::pair{std::vector<std::string>{"--modulus", "-1"}, std::string("--modulus")},
        std::pair{std::vector<std::string>{"--forces", "1,x"}, std::string("--forces")},
        std::pair{std::vector<std::string>{"--element", "fbar"}, std::string("--element")},
        std::pair{std::vector<std::string>{"--fit", "/nonexistent/h.json"},
                  std::string("cannot open")}}) {
    const auto [rc, err] = run_args(args);
    EXPECT_EQ(rc, kExitInvalidInput) << err;
    EXPECT_NE(err.find(part), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
  }
}

// The reproduction report's section: the level-0 thumb at 5 forces, no fit (the shipped data
// file has no point), pictures written through the writer, the table in the markdown.
TEST(CliThumbCommand, ReproduceSectionRunsTheThumbAndSaysWhyThereIsNoFit) {
  nlohmann::json report;
  std::string md;
  std::map<std::string, std::string> files;
  add_human_thumb_section(
      report, md, [&files](const std::string& n, const std::string& t) { files[n] = t; },
      nullptr);
  ASSERT_TRUE(report.contains("human_thumb")) << report.dump();
  const auto& h = report["human_thumb"];
  ASSERT_EQ(h["points"].size(), 5u);
  for (const auto& p : h["points"]) {
    EXPECT_EQ(p["status"], "converged");
    EXPECT_EQ(p["element"], "anp");
    // Σλ = F to the Newton tolerance (1e-9 F)
    EXPECT_LT(p["force_balance"].get<double>(), 1e-8);
    // nearly incompressible (ν = 0.49): |ΔV|/V far below the ≤ 5 % of human tissue
    EXPECT_LT(std::abs(p["relative_volume_change"].get<double>()), 0.01);
    EXPECT_GT(p["side_bulge"].get<double>(), 0.0);
  }
  // area grows with the force
  for (std::size_t i = 1; i < h["points"].size(); ++i) {
    EXPECT_GT(h["points"][i]["contact_area"].get<double>(),
              h["points"][i - 1]["contact_area"].get<double>());
  }
  EXPECT_EQ(h["fit"]["status"], "no_data");
  EXPECT_NE(md.find("## Human thumb"), std::string::npos);
  EXPECT_NE(md.find("no fit"), std::string::npos);
  for (const char* name : {"human_thumb_cross_section.svg", "human_thumb_contact_area.svg",
                           "human_thumb_force_displacement.svg", "human_thumb_e_z.svg",
                           "human_thumb_pressure_profile.svg"}) {
    ASSERT_EQ(files.count(name), 1u) << name;
    EXPECT_NE(files[name].find("<svg"), std::string::npos) << name;
  }
}

// The human pinch section: rigid point contacts at an antipodal pair cannot resist torsion
// about the pinch axis (ε = 0 exactly, REFERENCES §2), the FEM's finite-area contacts can; the
// two fingertips are the same model turned by a half-turn, so their FEM e_z agree; the mattress
// e_z is REFERENCES §3's closed form for the pad radii ρ₁ = 20 mm, ρ₂ = 10 mm (flat cube face:
// R′ = ρ₁, R″ = ρ₂), E = 0.1 MPa, F = 5 N, h = 3 mm.
TEST(CliThumbCommand, ReproducePinchSectionComparesTheModels) {
  nlohmann::json report;
  std::string md;
  add_human_pinch_section(report, md, nullptr);
  ASSERT_TRUE(report.contains("human_pinch")) << report.dump();
  const auto& h = report["human_pinch"];
  ASSERT_TRUE(h["complete"].get<bool>()) << h.dump();
  ASSERT_EQ(h["contacts"].size(), 2u);
  const double pi = 3.14159265358979323846;
  const double delta = std::sqrt(5.0 * 3e-3 / (1e5 * pi * std::sqrt(0.020 * 0.010)));
  const double mattress = 8.0 / 15.0 * std::sqrt(std::sqrt(2 * delta * 0.020) *
                                                 std::sqrt(2 * delta * 0.010));
  for (const auto& c : h["contacts"]) {
    EXPECT_NEAR(c["mattress_e_z"].get<double>(), mattress, 1e-9 * mattress);
    EXPECT_GT(c["fem_contact_radius"].get<double>(), 1e-3);
  }
  const double e0 = h["contacts"][0]["fem_e_z"].get<double>();
  // mirror-image solves (reused or re-solved): equal to the solver tolerance
  EXPECT_NEAR(h["contacts"][1]["fem_e_z"].get<double>(), e0, 1e-6 * e0);
  std::map<std::string, double> eps;
  for (const auto& e : h["evaluations"]) eps[e["model"]] = e["epsilon_l1"].get<double>();
  EXPECT_EQ(eps.at("pcwf"), 0.0);
  EXPECT_GT(eps.at("finite_area"), 0.0);
  EXPECT_GT(eps.at("sfc"), 0.0);
  EXPECT_NE(md.find("## Human pinch"), std::string::npos);
  EXPECT_NE(md.find("| finite_area |"), std::string::npos);
}

}  // namespace
}  // namespace softgrasp::cli
