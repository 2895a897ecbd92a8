// The contacts file reader (io/quality_file.hpp) and the quality / grasp report documents
// (io/quality_report.hpp, io/grasp_report.hpp) called directly, as the Python module calls them;
// the CLI's end-to-end and rejection tests are tests/cli/quality_command_test.cpp.
#include "softgrasp/io/quality_file.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/grasp_report.hpp"
#include "softgrasp/io/json_fields.hpp"
#include "softgrasp/io/quality_report.hpp"
#include "softgrasp/io/scene_file.hpp"

namespace softgrasp::io {
namespace {

const nlohmann::json kTwoSoftFingers = nlohmann::json::parse(R"({
  "object": {"center": [0, 0, 0], "torque_scale": 0.025},
  "contacts": [
    {"position": [0.025, 0, 0], "normal": [-1, 0, 0], "mu": 1.0, "model": "sfc", "e_z": 0.002},
    {"position": [-0.025, 0, 0], "normal": [1, 0, 0], "mu": 1.0, "model": "sfc", "e_z": 0.002}]
})");

TEST(IoQualityFile, ParsesContactsAndObject) {
  const Grasp g = parse_grasp_json(kTwoSoftFingers, "doc");
  ASSERT_EQ(g.contacts().size(), 2u);
  EXPECT_EQ(g.contacts()[1].model(), ContactModel::kSoftFinger);
  EXPECT_DOUBLE_EQ(g.contacts()[0].position().x(), 0.025);
}

TEST(IoQualityFile, MessagesNameTheLabelAndPointer) {
  nlohmann::json bad = kTwoSoftFingers;
  bad["contacts"][1]["mu"] = -1;
  try {
    parse_grasp_json(bad, "spec");
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("spec:/contacts/1/mu: must be finite and >= 0, got -1", 0),
              0u)
        << e.what();
  }
  EXPECT_THROW(read_grasp_file("/nonexistent/contacts.json"), InvalidInput);
}

// The JSON parse bound and the message excerpt (issue 17 item 1).
TEST(IoJsonFields, NestingIsBoundedAndValuesAreCut) {
  EXPECT_NO_THROW(
      parse_json(std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']'), "t"));
  // values inside the 100th level are fine; a container there is the 101st level
  EXPECT_NO_THROW(parse_json(
      std::string(kMaxJsonDepth, '[') + "1, 2" + std::string(kMaxJsonDepth, ']'), "t"));
  EXPECT_THROW(parse_json(
                   std::string(kMaxJsonDepth, '[') + "1, {}" + std::string(kMaxJsonDepth, ']'), "t"),
               InvalidInput);
  try {
    parse_json(std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']'), "t");
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "t: JSON nested deeper than 100 levels");
  }
  std::istringstream deep("{\"a\": " + std::string(70000, '[') + std::string(70000, ']') + "}");
  EXPECT_THROW(parse_json(deep, "stream"), InvalidInput);
  EXPECT_THROW(parse_json(std::string("{"), "t"), InvalidInput);
  // a key once per object; the same key in different objects is fine
  EXPECT_NO_THROW(
      parse_json(std::string(R"({"a": 1, "b": {"a": 2}, "c": [{"a": 3}, {"a": 4}]})"), "t"));
  try {
    parse_json(std::string(R"({"a": 1, "b": [{"x": 1, "x": 2}]})"), "t");
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "t: duplicate key \"x\" in one object (a key may appear once)");
  }
  // excerpts: short values whole, long ones cut to the limit, never inside a UTF-8 character
  EXPECT_EQ(json_excerpt(nlohmann::json::parse("[1, 2]")), "[1,2]");
  const std::string cut = json_excerpt(nlohmann::json(std::string(500, 'x')));
  EXPECT_EQ(cut.size(), 60u);
  EXPECT_EQ(cut.substr(cut.size() - 3), "...");
  const std::string umlauts =
      json_excerpt(nlohmann::json(std::string(100, 'a') + "\u00e4\u00e4"), 105);
  EXPECT_EQ(umlauts.substr(umlauts.size() - 3), "...");
  // the cut (105 − 3 = byte 102) fell inside the first ä: backed off to before it
  EXPECT_EQ(umlauts, "\"" + std::string(100, 'a') + "...");
  EXPECT_EQ(nlohmann::json::parse("\"" + umlauts.substr(1, umlauts.size() - 4) + "\"").is_string(),
            true);  // still valid UTF-8
}

TEST(IoQualityReport, TheDocumentHasTheDocumentedKeys) {
  const Grasp g = parse_grasp_json(kTwoSoftFingers, "doc");
  QualityOptions options;
  const GraspQuality q = compute_grasp_quality(g, options);
  const nlohmann::json j = quality_to_json(q, g, options);
  EXPECT_EQ(j["contacts"], 2);
  EXPECT_EQ(j["torque_scale_source"], "given");
  EXPECT_EQ(j["linearization"], "inscribed");
  EXPECT_EQ(j["force_closure"], q.l1.epsilon.force_closure);
  EXPECT_EQ(j["epsilon_l1"].get<double>(), q.l1.epsilon.epsilon);
  EXPECT_EQ(j["epsilon_linf"].get<double>(), q.linf.epsilon.epsilon);
  EXPECT_EQ(j["worst_direction_l1"].size(), 6u);
  EXPECT_EQ(linearization_name(Linearization::kCircumscribed), "circumscribed");
}

TEST(IoGraspReport, TheDocumentOfTheExampleScene) {
  const grasp::Scene scene =
      read_scene_file(std::string(SOFTGRASP_SOURCE_DIR) + "/examples/scene_dlr_cube.json");
  const grasp::GraspAnalysis a = grasp::analyze_grasp(scene);
  const nlohmann::json j = grasp_analysis_to_json(scene, a);
  EXPECT_EQ(j["scene"], scene.name);
  EXPECT_EQ(j["contacts"].size(), a.detection.contacts.size());
  EXPECT_EQ(j["evaluations"].size(), a.evaluations.size());
  EXPECT_EQ(j["complete"], a.complete());
  for (std::size_t k = 0; k < a.evaluations.size(); ++k) {
    if (!a.evaluations[k].quality) continue;
    // each evaluation's quality is the quality document with the scene's torque-scale source
    EXPECT_EQ(j["evaluations"][k]["quality"]["torque_scale_source"], a.torque_scale_source);
    EXPECT_EQ(j["evaluations"][k]["quality"]["epsilon_l1"].get<double>(),
              a.evaluations[k].quality->l1.epsilon.epsilon);
  }
}

}  // namespace
}  // namespace softgrasp::io
