#include "softgrasp/io/scene_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

const char* kMinimal = R"({
  "softgrasp_scene": 1,
  "hand": {"builtin": "dlr_two_finger"},
  "object": {"primitive": "box", "size": [0.05, 0.05, 0.05]}
})";

grasp::Scene parse(const std::string& text) { return parse_scene(text, "s.json", "/tmp"); }

// kMinimal with one more top-level member `extra` (a JSON "key": value fragment).
std::string with(const std::string& extra) {
  std::string s = kMinimal;
  s.insert(s.rfind('}'), ",\n  " + extra + "\n");
  return s;
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(SceneFile, MinimalSceneTakesTheDocumentedDefaults) {
  const grasp::Scene s = parse(kMinimal);
  EXPECT_EQ(s.hand.name(), "dlr_two_finger");
  ASSERT_TRUE(s.object.primitive().has_value());
  EXPECT_NEAR(s.object.primitive()->half_extents.x(), 0.025, 1e-15);
  EXPECT_EQ(s.object.material(), "plastic");
  ASSERT_EQ(s.models.size(), 3u);
  EXPECT_EQ(s.models[2].model, grasp::ModelChoice::kFiniteArea);
  EXPECT_DOUBLE_EQ(s.grip.total, 10.0);
  EXPECT_FALSE(s.joints.close_until_contact);
  // DOFs at 0 clamped to their limits (all of the built-in hand's ranges contain 0)
  EXPECT_EQ(s.joints.dof_values, Eigen::VectorXd::Zero(4));
}

TEST(SceneFile, ThreeRotationFormsAgree) {
  // 90° about z in each form maps x to y
  for (const char* pose : {R"("object_pose": {"rpy_deg": [0, 0, 90]})",
                           R"("object_pose": {"quaternion": [0.7071067811865476, 0, 0, 0.7071067811865476]})",
                           R"("object_pose": {"axis_angle_deg": [0, 0, 2, 90]})"}) {
    const grasp::Scene s = parse(with(pose));
    EXPECT_NEAR((s.object_pose.linear() * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-15)
        << pose;
  }
  // rpy composes as R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes): y --Rx(90°)--> z --Rz(90°)--> z
  const grasp::Scene s = parse(with(R"("object_pose": {"rpy_deg": [90, 0, 90], "position": [1, 2, 3]})"));
  EXPECT_NEAR((s.object_pose.linear() * Vec3::UnitY() - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_EQ(s.object_pose.translation(), Vec3(1, 2, 3));
}

TEST(SceneFile, JointsForcesModelsAndPads) {
  const grasp::Scene s = parse(with(R"("joints": {"values": {"f0_base": 0.3, "f1_middle": 0.5},
                "close_until_contact": true, "close": {"f0_base": 1, "f1_base": -1}},
    "grip_force": {"per_link": {"f0_distal": 3, "f1_distal": 4}},
    "models": ["pcwf", {"model": "sfc", "e_z": 0.002}],
    "link_models": {"f1_distal": "pcwf"},
    "soft_pads": [{"link": "f0_distal", "youngs": 2e6, "pad": {"thickness": 0.003}}],
    "friction": {"mu": 0.8, "table": [{"a": "rubber", "b": "ice", "mu": 0.05}]},
    "fem": {"material": "neo-hookean", "elements_across_contact": 3},
    "quality": {"cone_edges": 6, "volumes": false, "torque_scale": 0.04})"));
  EXPECT_DOUBLE_EQ(s.joints.dof_values(s.hand.dof_index("f0_base")), 0.3);
  EXPECT_DOUBLE_EQ(s.joints.dof_values(s.hand.dof_index("f1_middle")), 0.5);
  EXPECT_TRUE(s.joints.close_until_contact);
  EXPECT_EQ(s.joints.close_directions[static_cast<std::size_t>(s.hand.dof_index("f1_base"))], -1);
  EXPECT_EQ(s.joints.close_directions[static_cast<std::size_t>(s.hand.dof_index("f0_middle"))], 0);
  EXPECT_DOUBLE_EQ(s.grip.per_link.at("f1_distal"), 4.0);
  ASSERT_EQ(s.models.size(), 2u);
  EXPECT_DOUBLE_EQ(s.models[1].e_z, 0.002);
  EXPECT_EQ(s.link_models.at("f1_distal").model, grasp::ModelChoice::kPoint);
  const auto& pad = s.hand.links()[static_cast<std::size_t>(s.hand.link_index("f0_distal"))].soft_pad;
  ASSERT_TRUE(pad.has_value());
  EXPECT_DOUBLE_EQ(pad->material.youngs_modulus, 2e6);
  EXPECT_DOUBLE_EQ(pad->pad.thickness, 0.003);
  EXPECT_DOUBLE_EQ(*s.friction_coefficient, 0.8);
  EXPECT_DOUBLE_EQ(s.friction.coefficient("ice", "rubber"), 0.05);
  EXPECT_EQ(s.fem.model, fem::MaterialModel::kNeoHookean);
  EXPECT_EQ(s.wrench_sets.cone_edges, 6);
  EXPECT_FALSE(s.compute_volumes);
  EXPECT_DOUBLE_EQ(s.torque_scale, 0.04);
}

TEST(SceneFile, MeshObjectRelativeToTheSceneFile) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_scene_file_test";
  fs::create_directories(dir / "meshes");
  // a unit tetrahedron in mm, outward faces
  std::ofstream(dir / "meshes" / "tet.obj") << "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\n"
                                               "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  std::ofstream(dir / "scene.json")
      << R"({"softgrasp_scene": 1, "hand": {"builtin": "dlr_two_finger"},
             "object": {"mesh": "meshes/tet.obj", "scale": 0.001, "material": "wood", "name": "tet"}})";
  const grasp::Scene s = read_scene_file(dir / "scene.json");
  EXPECT_EQ(s.object.name(), "tet");
  EXPECT_EQ(s.object.material(), "wood");
  EXPECT_EQ(s.object.mesh().num_faces(), 4);
  EXPECT_NEAR(s.object.mesh().bounds()(1, 0), 0.01, 1e-15);
  fs::remove_all(dir);
}

TEST(SceneFile, ErrorsNameTheFieldAndValue) {
  EXPECT_THAT(error_of("{"), HasSubstr("s.json: malformed JSON"));
  // nesting is bounded at parse time (issue 17: 70 000 levels crashed the error path)
  EXPECT_THAT(error_of(R"({"name": )" + std::string(70000, '[') + std::string(70000, ']') + "}"),
              HasSubstr("s.json: JSON nested deeper than 100 levels"));
  // 100 levels are fine for the parser (the field is then refused for its type, cut short)
  const std::string hundred = std::string(99, '[') + std::string(99, ']');
  const std::string message = error_of(R"({"softgrasp_scene": )" + hundred + "}");
  EXPECT_THAT(message, Not(HasSubstr("nested deeper")));
  EXPECT_LT(message.size(), 200u) << message;
  EXPECT_THAT(error_of(R"({"hand": {"builtin": "dlr_two_finger"}})"),
              HasSubstr("s.json:/softgrasp_scene: missing required field"));
  EXPECT_THAT(error_of(R"({"softgrasp_scene": 2})"), HasSubstr("unsupported version 2"));
  EXPECT_THAT(error_of(with(R"("grip_froce": 3)")),
              HasSubstr("s.json:/grip_froce: unknown field"));
  EXPECT_THAT(error_of(with(R"("joints": {"values": {"f0_base": 2}})")),
              HasSubstr("dof 'f0_base': value 2 outside its limits"));
  EXPECT_THAT(error_of(with(R"("joints": {"values": {"thumb": 0}})")),
              HasSubstr("s.json:/joints/values/thumb: hand 'dlr_two_finger': unknown dof 'thumb'"));
  EXPECT_THAT(error_of(with(R"("joints": {"close": {"f0_base": 2}})")),
              HasSubstr("s.json:/joints/close/f0_base: must be -1, 0 or 1, got 2"));
  EXPECT_THAT(error_of(with(R"("soft_pads": [{"link": "palm2"}])")),
              HasSubstr("s.json:/soft_pads/0/link: hand 'dlr_two_finger': unknown link 'palm2'"));
  EXPECT_THAT(error_of(with(R"("models": ["rigid"])")),
              HasSubstr("s.json:/models/0: contact model: unknown name 'rigid'"));
  EXPECT_THAT(error_of(with(R"("models": ["sfc"])")), HasSubstr("sfc needs an e_z"));
  EXPECT_THAT(error_of(with(R"("grip_force": -1)")),
              HasSubstr("grip_force.total: must be > 0 and finite (N), got -1"));
  EXPECT_THAT(error_of(with(R"("object_pose": {"rpy_deg": [0, 0, 1], "quaternion": [1, 0, 0, 0]})")),
              HasSubstr("s.json:/object_pose: give at most one of"));
  EXPECT_THAT(error_of(with(R"("fem": {"material": "rubber"})")),
              HasSubstr("s.json:/fem/material: must be linear or neo-hookean, got \"rubber\""));
  EXPECT_THAT(error_of(R"({"softgrasp_scene": 1, "hand": {"builtin": "shadow"},
                          "object": {"primitive": "box", "size": [1, 1, 1]}})"),
              HasSubstr("s.json:/hand/builtin: unknown built-in hand 'shadow'"));
  EXPECT_THAT(error_of(R"({"softgrasp_scene": 1, "hand": {"builtin": "dlr_two_finger"},
                          "object": {"primitive": "box", "size": [1, -1, 1]}})"),
              HasSubstr("s.json:/object"));
  EXPECT_THAT(error_of(R"({"softgrasp_scene": 1, "hand": {"builtin": "dlr_two_finger"},
                          "object": {"mesh": "no/such/file.stl"}})"),
              HasSubstr("/tmp/no/such/file.stl"));
  EXPECT_THAT(error_of(R"({"softgrasp_scene": 1, "hand": {"urdf": "missing.urdf"},
                          "object": {"primitive": "sphere", "radius": 0.02}})"),
              HasSubstr("missing.urdf"));
  // Out-of-range quality and FEM settings are rejected at read time, not left to the models.
  EXPECT_THAT(error_of(with(R"("quality": {"cone_edges": 2})")),
              HasSubstr("s.json:/quality/cone_edges: must be >= 3, got 2"));
  EXPECT_THAT(error_of(with(R"("quality": {"cone_edges": 4294967299})")),
              HasSubstr("s.json:/quality/cone_edges: integer out of range, got 4294967299"));
  EXPECT_THAT(error_of(with(R"("quality": {"ellipsoid_points": 4})")),
              HasSubstr("s.json:/quality/ellipsoid_points: must be >= 5, got 4"));
  EXPECT_THAT(error_of(with(R"("quality": {"max_hull_points": 9})")),
              HasSubstr("s.json:/quality/max_hull_points: must be >= 10, got 9"));
  EXPECT_THAT(error_of(with(R"("fem": {"load_steps": 0})")),
              HasSubstr("s.json:/fem/load_steps: must be >= 1, got 0"));
  EXPECT_THAT(error_of(with(R"("friction": {"table": [{"a": "rubber", "b": "ice", "mu": -1}]})")),
              HasSubstr("s.json:/friction/table/0"));
}

}  // namespace
}  // namespace softgrasp::io
