// The commands of the browser viewer: `export-scene` writes the library's view document
// (softgrasp/io/view_document.hpp, its own tests in tests/io/view_document_test.cpp) with epsilon
// as `softgrasp grasp` reports it, `view --html` wraps one, `reproduce` writes one per case;
// every rejection path.

#include "softgrasp/io/view_document.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "softgrasp/core/error.hpp"
#include "softgrasp/grasp/grip_sweep.hpp"
#include "softgrasp/io/scene_file.hpp"
#include "testing/analysed_view_scene.hpp"
#include "testing/cli_runner.hpp"
#include "web_bundle.hpp"

namespace softgrasp::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::run_cli;

using Analysed = testing::AnalysedViewScene;
const std::string& scene_path() { return testing::coarse_view_scene_path(); }
const Analysed& builtin() { return testing::coarse_view_scene(); }

Vec3 vec3(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

Eigen::Isometry3d pose(const json& j) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = vec3(j["position"]);
  const json& q = j["quaternion"];
  X.linear() = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                  q[3].get<double>())
                   .toRotationMatrix();
  return X;
}

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_viewer_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(ViewDocument, EpsilonEqualsTheGraspCommands) {
  // the same scene through `softgrasp grasp`: the same analysis, bit for bit
  const testing::CliOutcome r = run_cli({"grasp", "--json", "--quiet", scene_path()});
  ASSERT_EQ(r.status, 0) << r.err;
  const json g = json::parse(r.out);
  const json& d = builtin().doc;
  ASSERT_EQ(g["evaluations"].size(), d["models"].size());
  for (std::size_t e = 0; e < d["models"].size(); ++e) {
    EXPECT_EQ(g["evaluations"][e]["model"], d["models"][e]["model"]);
    for (const char* space : {"l1", "linf"}) {
      EXPECT_DOUBLE_EQ(g["evaluations"][e]["quality"][std::string("epsilon_") + space].get<double>(),
                       d["models"][e]["quality"][space]["epsilon"].get<double>());
    }
  }
}

TEST(ViewCli, ExportSceneThenViewHtml) {
  const std::string doc_path = temp_path("builtin.json");
  const std::string html_path = temp_path("builtin.html");
  fs::remove(doc_path);
  fs::remove(html_path);
  testing::CliOutcome r = run_cli({"export-scene", scene_path(), "--out", doc_path, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote"));
  EXPECT_FALSE(fs::exists(doc_path + ".partial"));
  const json doc = json::parse(read_text(doc_path));
  // the CLI's document is the library's, timings aside
  json expected = builtin().doc;
  json got = doc;
  for (json* j : {&expected, &got}) {
    j->erase("timing");
    j->erase("generator");
  }
  EXPECT_EQ(got, expected);

  r = run_cli({"view", doc_path, "--html", html_path});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string page = read_text(html_path);
  EXPECT_THAT(page, Not(HasSubstr(std::string(kDocumentMarker))));
  EXPECT_THAT(page, Not(HasSubstr(std::string(kBundleMarker))));
  // the inlined document parses back to the file's
  const std::string head = "window.SOFTGRASP_VIEW = ";
  const std::size_t at = page.find(head);
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = page.find(";</script>", at);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(json::parse(page.substr(at + head.size(), end - at - head.size())), doc);
  EXPECT_THAT(page, HasSubstr("<script>" + std::string(web_viewer_script()).substr(0, 20)));
}

TEST(ViewCli, ExportSceneSweepIsTheLibrarysGripSweep) {
  const std::string doc_path = temp_path("sweep.json");
  fs::remove(doc_path);
  const testing::CliOutcome r =
      run_cli({"export-scene", scene_path(), "--out", doc_path, "--quiet", "--sweep", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("sweep of 2"));
  const json doc = json::parse(read_text(doc_path));
  // the scene's 10 N from 0.1 to 2.5 times, re-analysed as the library does
  const Analysed& a = builtin();
  const grasp::GripSweep s = grasp::compute_grip_sweep(
      a.scene, a.analysis, grasp::grip_sweep_totals(a.scene.grip.total, 2));
  const json expected = io::make_view_document(a.scene, a.analysis, {scene_path(), "test"}, &s);
  EXPECT_EQ(doc["sweep"], expected["sweep"]);
  EXPECT_EQ(doc["sweep"]["normal_force"], json::array({1.0, 25.0}));
}

TEST(ViewCli, StaticPageEscapesScriptEnds) {
  json doc = {{"format", "softgrasp.view"}, {"name", "</script><!-- x"}};
  const std::string page = static_page(doc);
  const std::size_t at = page.find("window.SOFTGRASP_VIEW = ");
  const std::size_t end = page.find(";</script>", at);
  const std::string inlined = page.substr(at, end - at);
  EXPECT_THAT(inlined, Not(HasSubstr("</")));
  EXPECT_THAT(inlined, Not(HasSubstr("<!--")));
  // the JSON still parses to the same string (\/ and \u0021 are JSON escapes of / and !)
  const std::string text = inlined.substr(std::string("window.SOFTGRASP_VIEW = ").size());
  EXPECT_EQ(json::parse(text), doc);
  EXPECT_THAT(served_page(), HasSubstr("<script src=\"/assets/viewer.js\"></script>"));
  EXPECT_THAT(served_page(), Not(HasSubstr(std::string(kDocumentMarker))));
}

// A rejected command: exit 2 and one line on stderr containing `what`.
void expect_rejected(const std::vector<std::string>& args, const std::string& what) {
  const testing::CliOutcome r = run_cli(args);
  EXPECT_EQ(r.status, kExitInvalidInput) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(what));
}

TEST(ViewCli, ViewRejectsWhatIsNotAViewDocument) {
  const std::string html = temp_path("rejected.html");
  const std::string missing = temp_path("no_such_file.json");
  fs::remove(missing);
  expect_rejected({"view", missing, "--html", html}, missing + ": cannot open file");

  const std::string bad = temp_path("bad.json");
  write_text(bad, "{\"format\": ");
  expect_rejected({"view", bad, "--html", html}, bad + ": malformed JSON");
  write_text(bad, "[1, 2]");
  expect_rejected({"view", bad, "--html", html}, bad + ":/: must be a JSON object");
  write_text(bad, R"({"version": 1})");
  expect_rejected({"view", bad, "--html", html}, bad + ":/format: missing required field");
  write_text(bad, R"({"format": "softgrasp_scene", "version": 1})");
  expect_rejected({"view", bad, "--html", html},
                  bad + ":/format: expected \"softgrasp.view\", got \"softgrasp_scene\"");
  write_text(bad, R"({"format": "softgrasp.view", "version": 2})");
  expect_rejected({"view", bad, "--html", html}, bad + ":/version: expected 1");

  // a real document with one field removed, or of the wrong type
  json doc = builtin().doc;
  doc.erase("models");
  write_text(bad, doc.dump());
  expect_rejected({"view", bad, "--html", html}, bad + ":/models: missing required field");
  doc = builtin().doc;
  doc["hand"].erase("dofs");
  write_text(bad, doc.dump());
  expect_rejected({"view", bad, "--html", html}, bad + ":/hand/dofs: missing required field");
  doc = builtin().doc;
  doc["contacts"] = "none";
  write_text(bad, doc.dump());
  expect_rejected({"view", bad, "--html", html}, bad + ":/contacts: must be an array");

  // an unwritable output (a file where its directory must go; a missing directory is created),
  // checked before reading anything
  write_text(temp_path("plain_file"), "x");
  expect_rejected({"view", bad, "--html", temp_path("plain_file/x.html")},
                  "--html: cannot write");
  EXPECT_FALSE(fs::exists(html));
}

TEST(ViewCli, ExportSceneRejectsBadArguments) {
  const std::string out = temp_path("rejected.json");
  fs::remove(out);
  expect_rejected({"export-scene", "--out", out, "--sweep", "1"}, "--sweep: must be in [2, 20]");
  expect_rejected({"export-scene", "--out", out, "--sweep", "21"}, "--sweep: must be in [2, 20]");
  write_text(temp_path("plain_file"), "x");
  expect_rejected({"export-scene", "--out", temp_path("plain_file/x.json")},
                  "--out: cannot write");
  const std::string missing = temp_path("no_such_scene.json");
  fs::remove(missing);
  expect_rejected({"export-scene", missing, "--out", out}, "no_such_scene.json");
  expect_rejected({"export-scene"}, "--out is required");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace softgrasp::cli

namespace softgrasp::cli {
namespace {

TEST(ViewCli, ReproduceWritesAViewPagePerCase) {
  const fs::path dir = fs::path(temp_path("reproduce"));
  fs::remove_all(dir);
  const testing::CliOutcome r = run_cli({"reproduce", "--out", dir.string(), "--forces", "1:9:2",
                                         "--force", "5", "--resolution", "2", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = read_text((dir / "report.md").string());
  for (const char* loc : {"flat", "intermediate", "round"}) {
    const std::string name = std::string(loc) + ".html";
    EXPECT_THAT(md, HasSubstr("](" + name + ")"));
    const std::string page = read_text((dir / name).string());
    const std::string head = "window.SOFTGRASP_VIEW = ";
    const std::size_t at = page.find(head);
    ASSERT_NE(at, std::string::npos) << name;
    const std::size_t end = page.find(";</script>", at);
    const json doc = json::parse(page.substr(at + head.size(), end - at - head.size()));
    EXPECT_NO_THROW(io::validate_view_document(doc, name));
    // the pinch of that case: both pads on opposite faces of the cube at the Table I force
    ASSERT_EQ(doc["contacts"].size(), 2u) << name;
    const Eigen::Isometry3d X_WO = pose(doc["object"]["pose"]);
    for (const json& c : doc["contacts"]) {
      EXPECT_EQ(c["normal_force"].get<double>(), 5.0);
      EXPECT_EQ(c["pad_location"], loc);
      // on a face x = ±L/2 of the 50 mm cube (contact detection's tolerance, 1e-5 m)
      EXPECT_NEAR(std::abs((X_WO.inverse() * vec3(c["point"])).x()), 0.025, 1e-5);
    }
  }
}

}  // namespace
}  // namespace softgrasp::cli
