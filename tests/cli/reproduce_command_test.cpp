// Tests of `softgrasp reproduce` (apps/softgrasp/reproduce_command.hpp), in-process and coarse.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "testing/cli_runner.hpp"
#include "reproduce_command.hpp"

namespace softgrasp::cli {
namespace {

namespace fs = std::filesystem;

using CliRun = softgrasp::testing::CliOutcome;
using softgrasp::testing::run_cli;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_reproduce_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  return dir;
}

std::string read_text(const fs::path& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

bool no_staging_left(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir.parent_path())) {
    if (e.path().filename().string().find(dir.filename().string() + ".tmp-") == 0) return false;
  }
  return true;
}

TEST(CliReproduce, WritesTheReportAndEveryFile) {
  // DIR's parent is missing too (a fresh clone has no out/ for out/reproduce): both are created
  const fs::path dir = fresh_dir("coarse") / "reproduce";
  ASSERT_FALSE(fs::exists(dir.parent_path()));
  const CliRun r = run_cli({"reproduce", "--out", dir.string(), "--forces", "1:9:3", "--force",
                         "5", "--resolution", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("reproduce: flat"), std::string::npos);  // progress lines
  for (const char* name : {"report.json", "report.md", "table1.csv", "fig3.csv", "fig5.csv",
                           "fig3.svg", "fig5.svg", "fig6_flat_5N.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / name)) << name;
  }
  EXPECT_TRUE(no_staging_left(dir));
  const auto j = nlohmann::json::parse(read_text(dir / "report.json"));
  ASSERT_TRUE(j.contains("table1"));
  ASSERT_EQ(j["table1"].size(), 3u);
  for (const auto& e : j["table1"]) {
    for (const char* key : {"location", "normal_force", "epsilon_l1", "volume_l1",
                            "epsilon_linf", "volume_linf", "status"}) {
      EXPECT_TRUE(e.contains(key)) << key;
    }
    EXPECT_EQ(e["normal_force"].get<double>(), 5.0);
    EXPECT_EQ(e["status"], "converged");
  }
  for (const char* loc : {"flat", "intermediate", "round"}) {
    ASSERT_TRUE(j["fig3"].contains(loc));
    for (const char* key : {"forces", "max_torque", "e_z", "contact_radius"}) {
      EXPECT_EQ(j["fig3"][loc][key].size(), 3u) << loc << " " << key;
    }
  }
  for (const char* key : {"forces", "epsilon_l1", "epsilon_linf", "volume_l1"}) {
    EXPECT_EQ(j["fig5"][key].size(), 3u) << key;
    if (std::string(key) != "forces") {
      EXPECT_EQ(j["fig5"]["point_contact"][key].size(), 3u);
    }
  }
  // rigid point contacts: the same at every force
  const auto& pe = j["fig5"]["point_contact"]["epsilon_l1"];
  for (const auto& v : pe) EXPECT_EQ(v, pe[0]);
  EXPECT_TRUE(j["all_converged"].get<bool>());
  EXPECT_EQ(count_lines(read_text(dir / "table1.csv")), 4);
  EXPECT_EQ(count_lines(read_text(dir / "fig3.csv")), 1 + 9);
  EXPECT_EQ(count_lines(read_text(dir / "fig5.csv")), 1 + 3);
  const std::string fig3 = read_text(dir / "fig3.svg");
  EXPECT_NE(fig3.find("<svg"), std::string::npos);
  EXPECT_NE(fig3.find("intermediate"), std::string::npos);
  EXPECT_NE(fig3.find("(N)"), std::string::npos);
  const std::string fig6 = read_text(dir / "fig6_flat_5N.svg");
  EXPECT_NE(fig6.find("class=\"boundary\""), std::string::npos);
  EXPECT_NE(read_text(dir / "report.md").find("0.893"), std::string::npos);
}

void expect_invalid(const std::vector<std::string>& args, const std::string& fragment) {
  const CliRun r = run_cli(args);
  EXPECT_EQ(r.status, kExitInvalidInput) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
}

TEST(CliReproduce, RejectsBadOptionsWithOneLine) {
  const fs::path dir = fresh_dir("bad");
  const std::string out = dir.string();
  expect_invalid({"reproduce", "--out", out, "--forces", "1:5"}, "--forces");
  expect_invalid({"reproduce", "--out", out, "--forces", "a:5:3"}, "--forces");
  expect_invalid({"reproduce", "--out", out, "--forces", "5:1:3"}, "--forces");
  expect_invalid({"reproduce", "--out", out, "--forces", "-1:5:3"}, "--forces");
  expect_invalid({"reproduce", "--out", out, "--force", "-5"}, "--force");
  expect_invalid({"reproduce", "--out", out, "--force", "abc"}, "--force");
  expect_invalid({"reproduce", "--out", out, "--mu", "-1"}, "--mu");
  expect_invalid({"reproduce", "--out", out, "--material", "steel"}, "--material");
  expect_invalid({"reproduce", "--out", out, "--resolution", "0"}, "--resolution");
  // a file where a parent directory would go
  expect_invalid({"reproduce", "--out", "/dev/null/sub/out"},
                 "--out: cannot write \"/dev/null/sub/out\": \"/dev/null\" is not a directory");
  expect_invalid({"reproduce"}, "--out");
  EXPECT_FALSE(fs::exists(dir));
}

TEST(CliReproduce, RejectsAnOutputThatIsAFile) {
  const fs::path dir = fresh_dir("file");
  { std::ofstream f(dir); f << "x"; }
  expect_invalid({"reproduce", "--out", dir.string()}, "not a directory");
  fs::remove(dir);
}

TEST(CliReproduce, NonConvergedTableSolveExitsThree) {
  const fs::path dir = fresh_dir("not_converged");
  const CliRun r = run_cli({"reproduce", "--out", dir.string(), "--forces", "5:5:1", "--resolution",
                         "1.5", "--max-iterations", "1", "--quiet"});
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  ASSERT_TRUE(fs::is_regular_file(dir / "report.json"));
  const auto j = nlohmann::json::parse(read_text(dir / "report.json"));
  EXPECT_FALSE(j["all_converged"].get<bool>());
  EXPECT_NE(j["table1"][0]["status"], "converged");
  EXPECT_TRUE(j["table1"][0]["epsilon_l1"].is_null());
}

}  // namespace
}  // namespace softgrasp::cli
