// CLI golden and rejection tests, run in-process through softgrasp::cli::run.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "testing/cli_runner.hpp"

namespace softgrasp::cli {
namespace {

using Outcome = softgrasp::testing::CliOutcome;
using softgrasp::testing::run_cli;

std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "softgrasp_cli_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

const std::string kExample = std::string(SOFTGRASP_SOURCE_DIR) + "/examples/cube_two_soft_fingers.json";

// REFERENCES §2 cube case: ε_L1 = c = 0.046188, ε_L∞ = 2c/√(1+c²) = 0.092278 (continuous).
TEST(CliQuality, GoldenCubeCaseJson) {
  const Outcome r = run_cli({"quality", kExample, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double c = 0.002 / (0.025 * std::sqrt(3.0));
  const double linf = 2 * c / std::sqrt(1 + c * c);
  // Inscribed 40-point ellipsoid: within 0.1 % below the continuous value (measured 0.04 %).
  EXPECT_LE(j["epsilon_l1"].get<double>(), c);
  EXPECT_GE(j["epsilon_l1"].get<double>(), 0.999 * c);
  EXPECT_LE(j["epsilon_linf"].get<double>(), linf);
  EXPECT_GE(j["epsilon_linf"].get<double>(), 0.999 * linf);
  EXPECT_LE(j["epsilon_l1_bounds"][0].get<double>(), c);
  EXPECT_GE(j["epsilon_l1_bounds"][1].get<double>(), c);
  EXPECT_TRUE(j["force_closure"].get<bool>());
  EXPECT_EQ(j["torque_scale_source"], "given");
  EXPECT_NEAR(j["torque_scale"].get<double>(), 0.025 * std::sqrt(3.0), 1e-15);
  EXPECT_EQ(j["wrenches_per_contact"], nlohmann::json::array({40, 40}));
  EXPECT_EQ(j["worst_direction_l1"].size(), 6u);
  // The worst L1 direction is (almost) pure torsion about the grasp axis x.
  EXPECT_GT(std::abs(j["worst_direction_l1"][3].get<double>()), 0.99);
  EXPECT_GT(j["volume_l1"].get<double>(), 0.0);
  for (const char* key : {"epsilon_l1", "volume_l1", "epsilon_linf", "volume_linf",
                          "force_closure", "torque_scale", "worst_direction_l1",
                          "worst_direction_linf", "wrenches_per_contact", "sigma_min", "isotropy"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

TEST(CliQuality, TableAndOptions) {
  const Outcome r = run_cli({"quality", kExample, "--ellipsoid-points", "20", "--linearization",
                             "circumscribed"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("circumscribed wrenches each: 20, 20"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("force closure     yes"), std::string::npos) << r.out;
  const Outcome g = run_cli({"quality", kExample, "--ellipsoid-pattern", "graspit20", "--json"});
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_EQ(nlohmann::json::parse(g.out)["wrenches_per_contact"][0], 20);
}

TEST(CliQuality, DefaultTorqueScaleAndRankDeficientGrasp) {
  const std::string file = write_temp("pcwf.json", R"({"contacts": [
    {"position": [-0.02, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "pcwf"},
    {"position": [0.02, 0, 0], "normal": [-1, 0, 0], "mu": 0.5, "model": "pcwf"}]})");
  const Outcome r = run_cli({"quality", file, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["epsilon_l1"], 0.0);
  EXPECT_EQ(j["epsilon_linf"], 0.0);
  EXPECT_EQ(j["volume_l1"], 0.0);
  EXPECT_FALSE(j["force_closure"].get<bool>());
  EXPECT_NE(j["reason_l1"].get<std::string>().find("span only 5"), std::string::npos);
  EXPECT_EQ(j["torque_scale_source"], "max_contact_distance");
  EXPECT_NEAR(j["torque_scale"].get<double>(), 0.02, 1e-15);
}

TEST(CliQuality, FiniteAreaContact) {
  const std::string file = write_temp("fa.json", R"({"object": {"center": [0, 0, 0]},
    "contacts": [
    {"position": [-0.025, 0, 0], "normal": [1, 0, 0], "mu": 1, "model": "finite_area",
     "e_z": 0.002, "boundary": [[-0.025, 0.003, 0], [-0.025, -0.003, 0], [-0.025, 0, 0.003],
                                [-0.025, 0, -0.003], [-0.025, 0, 0]]},
    {"position": [0.025, 0, 0], "normal": [-1, 0, 0], "mu": 1, "model": "sfc", "e_z": 0.002}]})");
  const Outcome r = run_cli({"quality", file, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["wrenches_per_contact"], nlohmann::json::array({44, 40}));
}

// A directory given as the contacts file: one line, exit 2 (it was exit 1, an "internal error"
// from the stream).
TEST(CliQuality, DirectoryAsTheInputFileIsRefused) {
  const std::string dir = ::testing::TempDir();
  const Outcome r = run_cli({"quality", dir});
  EXPECT_EQ(r.status, kExitInvalidInput) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find("cannot open file (is a directory)"), std::string::npos) << r.err;
}

struct Rejection {
  const char* name;
  const char* text;     // file contents (nullptr: no file)
  const char* expected; // substring of the one-line message after the file name
};

class CliRejects : public ::testing::TestWithParam<Rejection> {};

TEST_P(CliRejects, WithOneLineNamingFieldAndValue) {
  const Rejection& c = GetParam();
  std::string text = c.text ? c.text : "";
  if (std::string(c.name) == "deep") {  // {"contacts": [[[…70 000 levels…]]]}
    text = R"({"contacts": )" + std::string(70000, '[') + std::string(70000, ']') + "}";
  }
  const std::string file = c.text ? write_temp(std::string(c.name) + ".json", text)
                                  : std::string("/nonexistent/grasp.json");
  const Outcome r = run_cli({"quality", file});
  EXPECT_EQ(r.status, kExitInvalidInput);
  EXPECT_TRUE(r.out.empty()) << r.out;  // nothing half-written
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
}

#define CONTACT(body) R"({"contacts": [)" body R"(]})"
INSTANTIATE_TEST_SUITE_P(
    Quality, CliRejects,
    ::testing::Values(
        Rejection{"missing_file", nullptr, "cannot open file"},
        Rejection{"malformed", R"({"contacts": [)", "malformed JSON: parse error at line 1"},
        // 70 000 levels crashed the error path (a recursive dump of the value): bounded at parse
        Rejection{"deep", "(made in the test)", "JSON nested deeper than 100 levels"},
        // nlohmann keeps the last of two equal keys silently: refused
        Rejection{"duplicate_key",
                  CONTACT(R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "mu": 0.7, "model": "pcwf"})"),
                  "duplicate key \"mu\" in one object"},
        Rejection{"nan", CONTACT(R"({"position": [NaN, 0, 0]})"), "malformed JSON"},
        Rejection{
            "overflow",
            CONTACT(
                R"({"position": [1e999, 0, 0], "normal": [-1, 0, 0], "mu": 0.5, "model": "pcwf"})"),
            "malformed JSON"},
        Rejection{"missing_contacts", R"({"object": {}})", ":/contacts: missing required field"},
        Rejection{"empty", R"({"contacts": []})", ":/contacts: must contain at least one contact"},
        Rejection{"missing_mu",
                  CONTACT(R"({"position": [0, 0, 0], "normal": [1, 0, 0], "model": "pcwf"})"),
                  ":/contacts/0/mu: missing required field"},
        Rejection{
            "negative_mu",
            CONTACT(R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": -1, "model": "pcwf"})"),
            ":/contacts/0/mu: must be finite and >= 0, got -1"},
        Rejection{
            "zero_normal",
            CONTACT(
                R"({"position": [0.1, 0, 0], "normal": [0, 0, 0], "mu": 0.5, "model": "pcwf"})"),
            ":/contacts/0/normal: must be finite and non-zero, got [0, 0, 0]"},
        Rejection{
            "negative_ez",
            CONTACT(
                R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "sfc", "e_z": -0.002})"),
            ":/contacts/0/e_z: must be finite and >= 0 (a length in m), got -0.002"},
        Rejection{
            "missing_ez",
            CONTACT(R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "sfc"})"),
            ":/contacts/0/e_z: missing required field"},
        Rejection{
            "unknown_model",
            CONTACT(
                R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "rigid"})"),
            ":/contacts/0/model: unknown contact model \"rigid\""},
        Rejection{
            "wrong_type",
            CONTACT(
                R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": "high", "model": "pcwf"})"),
            ":/contacts/0/mu: must be a number, got \"high\""},
        Rejection{
            "short_vector",
            CONTACT(R"({"position": [0.1, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "pcwf"})"),
            ":/contacts/0/position: must be an array of 3 numbers, got [0.1,0]"},
        Rejection{
            "unknown_field",
            CONTACT(
                R"({"position": [0.1, 0, 0], "nromal": [1, 0, 0], "mu": 0.5, "model": "pcwf"})"),
            ":/contacts/0/nromal: unknown field"},
        Rejection{
            "missing_boundary",
            CONTACT(
                R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "finite_area", "e_z": 0.001})"),
            ":/contacts/0/boundary: missing required field"},
        Rejection{
            "short_boundary",
            CONTACT(
                R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "finite_area", "e_z": 0.001, "boundary": [[0.1, 0, 0]]})"),
            ":/contacts/0/boundary: a finite-area contact needs at least 3 patch points, got 1"},
        Rejection{
            "ez_on_pcwf",
            CONTACT(
                R"({"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "pcwf", "e_z": 0.001})"),
            ":/contacts/0/e_z: not used by model \"pcwf\""},
        Rejection{
            "bad_torque_scale",
            R"({"object": {"torque_scale": -1}, "contacts": [{"position": [0.1, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "pcwf"}]})",
            ":/object/torque_scale: must be > 0 (m), got -1"},
        Rejection{
            "contact_at_center",
            CONTACT(R"({"position": [0, 0, 0], "normal": [1, 0, 0], "mu": 0.5, "model": "pcwf"})"),
            ":/object/torque_scale: every contact is at the center"}),
    [](const ::testing::TestParamInfo<Rejection>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(CliQuality, RejectsBadOptionsWithOneLine) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"quality", kExample, "--cone-edges", "2"},
           {"quality", kExample, "--linearization", "outer"},
           {"quality", kExample, "--ellipsoid-points", "x"},
           {"quality"},
           {"frobnicate"}}) {
    const Outcome r = run_cli(args);
    EXPECT_EQ(r.status, kExitInvalidInput) << args.back();
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
  const Outcome g = run_cli({"quality", kExample, "--ellipsoid-pattern", "graspit20",
                             "--ellipsoid-points", "40"});
  EXPECT_EQ(g.status, kExitInvalidInput);
  EXPECT_NE(g.err.find("exactly 20 points, got 40"), std::string::npos) << g.err;
}

TEST(CliQuality, HelpAndVersionSucceed) {
  EXPECT_EQ(run_cli({"--version"}).status, 0);
  const Outcome h = run_cli({"quality", "--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--cone-edges"), std::string::npos);
}

}  // namespace
}  // namespace softgrasp::cli
