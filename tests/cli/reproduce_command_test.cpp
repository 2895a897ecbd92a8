// Tests of `softgrasp reproduce` (apps/softgrasp/reproduce_command.hpp), in-process and coarse.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "testing/cli_runner.hpp"
#include "reproduce_command.hpp"
#include "reproduce_svg.hpp"
#include "svg_plot.hpp"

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

// Characters of UTF-8 text (code points), entities such as "&amp;" counted as one.
std::size_t text_length(const std::string& s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;
    if (s[i] == '&') i = s.find(';', i);
    ++n;
  }
  return n;
}

// Every unrotated <text> of an SVG lies inside its width, estimating a glyph as 0.6 em (wider
// than the average sans-serif glyph, ≈ 0.5 em, so a pass leaves a margin). Returns the texts
// that do not fit.
std::vector<std::string> texts_outside(const std::string& svg) {
  std::smatch m;
  std::regex_search(svg, m, std::regex("<svg[^>]* width=\"([0-9.]+)\""));
  const double width = std::stod(m[1]);
  std::regex_search(svg, m, std::regex("<svg[^>]* font-size=\"([0-9.]+)\""));
  const double base = std::stod(m[1]);
  std::vector<std::string> bad;
  const std::regex text("<text([^>]*)>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator();
       ++it) {
    const std::string attrs = (*it)[1];
    if (attrs.find("rotate") != std::string::npos) continue;
    std::smatch a;
    std::regex_search(attrs, a, std::regex("x=\"([-0-9.]+)\""));
    const double x = std::stod(a[1]);
    double size = base;
    if (std::regex_search(attrs, a, std::regex("font-size=\"([0-9.]+)\""))) size = std::stod(a[1]);
    const double w = 0.6 * size * static_cast<double>(text_length((*it)[2]));
    double left = x;
    if (attrs.find("\"middle\"") != std::string::npos) left = x - w / 2;
    if (attrs.find("\"end\"") != std::string::npos) left = x - w;
    if (left < 0.0 || left + w > width) bad.push_back((*it)[2]);
  }
  return bad;
}

// Fig. 6: the title and the legend fit the picture (they were cut at the right edge).
TEST(CliReproduce, PatchPictureTextFitsItsWidth) {
  grasp::PatchPicture pic;
  pic.location = fem::PadLocation::kIntermediate;
  pic.normal_force = 25.0;
  pic.nodes.resize(3, 2);
  pic.nodes << 0.0, 0.0, 1e-3, 0.0, 0.0, 1e-3;
  pic.pressure = Eigen::Vector3d(1e5, 2e5, 3e5);
  pic.boundary = pic.nodes;
  const std::string svg = render_patch_svg(pic, 5e-3);
  EXPECT_NE(svg.find("boundary vertex"), std::string::npos);
  EXPECT_EQ(texts_outside(svg), std::vector<std::string>{});
  // the checker itself catches a text past the edge
  EXPECT_EQ(texts_outside("<svg width=\"100\" font-size=\"12\"><text x=\"90\">abc</text></svg>"),
            std::vector<std::string>{"abc"});
}

// Fig. 5: two series drawn on the same points stay visible (own dash pattern and marker) and
// the later one's legend names the earlier; a distinct series gets no such note.
TEST(CliReproduce, CoincidingPlotSeriesStayVisible) {
  LinePlot plot;
  plot.title = "t";
  plot.x_label = "x";
  plot.y_label = "y";
  plot.series.push_back({"finite area, L1", {1, 2, 3}, {0.1, 0.2, 0.3}});
  plot.series.push_back({"soft finger, L1", {1, 2, 3}, {0.1, 0.2, 0.3 + 1e-12}});
  plot.series.push_back({"rigid", {1, 2, 3}, {0.0, 0.0, 0.0}});
  const std::string svg = render_svg(plot);
  EXPECT_NE(svg.find("soft finger, L1 (= finite area, L1)</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">rigid</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"8 4\""), std::string::npos);   // series 1
  EXPECT_NE(svg.find("stroke-dasharray=\"2 3\""), std::string::npos);   // series 2
  EXPECT_EQ(svg.find("rigid (="), std::string::npos);
  // markers: 3 filled circles (series 0) + 1 legend, squares likewise for series 1
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = svg.find(what); p != std::string::npos; p = svg.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<circle"), 4u);
  EXPECT_EQ(count("width=\"9\""), 4u);  // the squares of series 1 and its legend
  EXPECT_EQ(texts_outside(svg), std::vector<std::string>{});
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
    // compared in the paper's space: L∞ ratios to flat, the L1 ones beside them
    EXPECT_TRUE(e["epsilon_linf_ratio_to_flat"].is_number());
    EXPECT_TRUE(e["epsilon_l1_ratio_to_flat"].is_number());
  }
  EXPECT_EQ(j["table1"][0]["epsilon_linf_ratio_to_flat"].get<double>(), 1.0);
  EXPECT_NEAR(j["table1"][1]["epsilon_linf_ratio_to_flat"].get<double>(),
              j["table1"][1]["epsilon_linf"].get<double>() /
                  j["table1"][0]["epsilon_linf"].get<double>(),
              1e-15);
  // the pre-registered grid: every cell, its baseline equal to Table I
  const auto& g = j["sensitivity_grid"];
  // 200 setups per pad with offsets (2 models × 2 μ × 2 sets × 25 offsets), 8 for a pad placed
  // by the hand (no offsets); the GraspIt! pads are there when the shared models are
  std::size_t rows = 0;
  for (const auto& pad : g["pads"]) rows += pad["name"] == "graspit-hand" ? 8 : 200;
  EXPECT_EQ(g["pads"][0]["name"], "built-in");
  ASSERT_EQ(g["rows"].size(), rows);
  EXPECT_EQ(g["summary"]["cells"].get<std::size_t>(), 3 * rows);
  const bool models = fs::exists(fs::path(SOFTGRASP_SHARED_DIR) / "graspit-models");
  EXPECT_EQ(g["pads"].size(), models ? 3u : 1u);
  EXPECT_EQ(g["not_in_grid"].size(), models ? 0u : 2u);
  EXPECT_EQ(g["rows"][0]["knobs_moved"].get<int>(), 0);
  for (int l = 0; l < 3; ++l) {
    EXPECT_NEAR(g["rows"][0]["cells"][l]["epsilon_linf"].get<double>(),
                j["table1"][l]["epsilon_linf"].get<double>(),
                1e-9 * j["table1"][l]["epsilon_linf"].get<double>());
  }
  for (const auto& row : g["rows"]) ASSERT_EQ(row["cells"].size(), 3u);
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
  const std::string md = read_text(dir / "report.md");
  EXPECT_NE(md.find("0.893"), std::string::npos);
  EXPECT_NE(md.find("**ε L∞**"), std::string::npos);
  EXPECT_NE(md.find("## Sensitivity grid (pre-registered)"), std::string::npos);
  EXPECT_NE(md.find("| 199 | built-in | soft finger | 2 | graspit20 | z +15 mm opposite | 4 |"),
            std::string::npos);
  EXPECT_EQ(texts_outside(fig6), std::vector<std::string>{});
  EXPECT_EQ(texts_outside(read_text(dir / "fig5.svg")), std::vector<std::string>{});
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
  // the output directory exists already (a second `bash scripts/run.sh`): it is written into
  const fs::path dir = fresh_dir("not_converged");
  fs::create_directories(dir);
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
