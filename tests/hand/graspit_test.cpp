#include "softgrasp/io/graspit.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/inventor.hpp"

namespace softgrasp::io {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

const fs::path kModels = fs::path(SOFTGRASP_SHARED_DIR) / "graspit-models";
const fs::path kDlr = kModels / "models/robots/DLR/DLR.xml";

// The shared GraspIt! files live beside the repository (../shared, or SOFTGRASP_SHARED_DIR at
// configure time); a checkout without them skips these tests, saying so.
#define SKIP_WITHOUT_GRASPIT_MODELS()                                                   \
  if (!fs::exists(kModels)) GTEST_SKIP() << "GraspIt! models not found at " << kModels \
                                         << " (configure with -DSOFTGRASP_SHARED_DIR=...)"

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_graspit_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// DLR: 4 chains of 4 joints (Universal + Revolute + Revolute links: one geometry-free link per
// chain), 12 DOFs; d2 drives joints 2 and 3 (ratio 1.047619), limits [0°, 100°].
TEST(GraspitRobot, DlrHandStructure) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const hand::Hand dlr = read_graspit_robot(kDlr);
  EXPECT_EQ(dlr.name(), "DLR");
  EXPECT_EQ(dlr.links().size(), 17u);
  EXPECT_EQ(dlr.joints().size(), 16u);
  EXPECT_EQ(dlr.num_dofs(), 12);
  EXPECT_EQ(dlr.leaf_links().size(), 4u);
  for (const auto& finger : dlr.fingers()) EXPECT_EQ(finger.size(), 3u);
  const hand::Dof& d2 = dlr.dofs()[2];
  ASSERT_EQ(d2.joints.size(), 2u);
  EXPECT_DOUBLE_EQ(d2.joints[1].ratio, 1.047619);
  EXPECT_NEAR(d2.lower, 0.0, 1e-12);
  EXPECT_NEAR(d2.upper, 100.0 * kDeg, 1e-8);
  EXPECT_EQ(dlr.link_index("chain0_link3"), 4);
  EXPECT_TRUE(dlr.links()[1].geometry.empty());  // chain0_j0, inside the Universal joint
  EXPECT_EQ(dlr.links()[0].geometry.front().num_faces(), 3568);
}

TEST(GraspitRobot, HumanHandStructure) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const hand::Hand human =
      read_graspit_robot(kModels / "models/robots/HumanHand/HumanHand20DOF.xml");
  EXPECT_EQ(human.links().size(), 21u);  // palm + 5 chains × (1 + 3)
  EXPECT_EQ(human.joints().size(), 20u);
  EXPECT_EQ(human.num_dofs(), 20);
  EXPECT_EQ(human.leaf_links().size(), 5u);
}

Eigen::Isometry3d rz(double a) { return Eigen::Isometry3d(Eigen::AngleAxisd(a, Vec3::UnitZ())); }
Eigen::Isometry3d rx(double a) { return Eigen::Isometry3d(Eigen::AngleAxisd(a, Vec3::UnitX())); }
Eigen::Isometry3d tr(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
// GraspIt!'s DH transform, Rz(θ) Tz(d) Tx(a) Rx(α), from the file's numbers (mm, deg).
Eigen::Isometry3d dh(double theta_deg, double d_mm, double a_mm, double alpha_deg) {
  return rz(theta_deg * kDeg) * tr(0, 0, d_mm * 1e-3) * tr(a_mm * 1e-3, 0, 0) *
         rx(alpha_deg * kDeg);
}

// Chain 0 of DLR.xml written out from the raw numbers: the distal link's geometry (link3.iv, in
// GraspIt!'s link frame) must land where our kinematics puts it.
TEST(GraspitRobot, DlrChainForwardKinematicsFromRawDhNumbers) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const hand::Hand dlr = read_graspit_robot(kDlr);
  Eigen::VectorXd dofs = Eigen::VectorXd::Zero(12);
  const double d0 = 0.3, d1 = -0.2, d2 = 0.9;  // rad
  dofs(0) = d0;
  dofs(1) = d1;
  dofs(2) = d2;
  Eigen::Isometry3d world = tr(0.01, -0.02, 0.03);
  world.linear() = Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()).matrix();
  const auto poses = dlr.link_poses(world, dofs);
  const Eigen::Isometry3d chain =
      tr(-44.5493e-3, 26.5e-3, 19.85e-3) * rx(180 * kDeg) * rz(90 * kDeg);
  const double r = 180.0 / std::numbers::pi;
  const Eigen::Isometry3d graspit_link3 = world * chain * dh(d0 * r + 90, 0, 0, -90) *
                                          dh(d1 * r, 0, 100.35, 90) * dh(d2 * r, 0, 40, 0) *
                                          dh(d2 * r * 1.047619 + 90, 0, 0, 90);
  const object::TriangleMesh raw =
      read_inventor_file(kModels / "models/robots/DLR/iv/link3.iv", 1e-3);
  const int link = dlr.link_index("chain0_link3");
  const object::TriangleMesh& ours = dlr.links()[static_cast<std::size_t>(link)].geometry.front();
  ASSERT_EQ(ours.num_vertices(), raw.num_vertices());
  double worst = 0.0;
  for (Eigen::Index v = 0; v < raw.num_vertices(); ++v) {
    const Vec3 expected = graspit_link3 * Vec3(raw.vertices().row(v).transpose());
    const Vec3 got =
        poses[static_cast<std::size_t>(link)] * Vec3(ours.vertices().row(v).transpose());
    worst = std::max(worst, (expected - got).norm());
  }
  EXPECT_LT(worst, 1e-12);  // the same products in another order: rounding only
}

// cube.xml: a 50 mm cube of plastic; volume 1.25e-4 m³ by the divergence theorem.
TEST(GraspitObject, Cube) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const object::Object cube = read_graspit_object(kModels / "models/objects/cube.xml");
  EXPECT_EQ(cube.name(), "cube");
  EXPECT_EQ(cube.material(), "plastic");
  EXPECT_EQ(cube.mesh().num_vertices(), 8);
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> expected;
  expected << -0.025, -0.025, -0.025, 0.025, 0.025, 0.025;
  EXPECT_NEAR((cube.mesh().bounds() - expected).norm(), 0.0, 1e-12);
  double volume = 0.0;
  for (Eigen::Index f = 0; f < cube.mesh().num_faces(); ++f) {
    const auto& v = cube.mesh().vertices();
    const auto& t = cube.mesh().faces();
    volume += Vec3(v.row(t(f, 0))).dot(Vec3(v.row(t(f, 1))).cross(Vec3(v.row(t(f, 2))))) / 6.0;
  }
  EXPECT_NEAR(volume, 0.05 * 0.05 * 0.05, 1e-15);
}

// dlr_flask.xml references models/objects/flask.xml, which is not in the shared files.
TEST(GraspitWorld, DlrFlaskReportsTheMissingFlask) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const fs::path world = kModels / "worlds/dlr_flask.xml";
  try {
    (void)read_graspit_world(world);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("file 'models/objects/flask.xml' not found"));
  }
  GraspitWorldOptions options;
  options.skip_missing = true;
  const GraspitWorld w = read_graspit_world(world, options);
  EXPECT_EQ(w.missing_files, (std::vector<std::string>{"models/objects/flask.xml"}));
  EXPECT_TRUE(w.bodies.empty());
  ASSERT_EQ(w.robots.size(), 1u);
  EXPECT_EQ(w.robots[0].hand.name(), "DLR");
  EXPECT_NEAR(w.robots[0].dof_values(0), -0.0605386, 1e-15);
  EXPECT_NEAR(w.robots[0].dof_values(2), 0.322379, 1e-15);
  EXPECT_NEAR((w.robots[0].pose.translation() - Vec3(6.19415e-3, 20.5516e-3, 0)).norm(), 0.0,
              1e-15);
  EXPECT_TRUE(w.robots[0].pose.linear().isIdentity(1e-15));
}

TEST(GraspitWorld, BodiesWithTransforms) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const fs::path cube = kModels / "models/objects/cube.xml";
  const fs::path world = write(
      "world.xml", "<world><obstacle><filename>" + cube.string() +
                       "</filename><transform><fullTransform>(0.7071067811865476 0 0 "
                       "0.7071067811865476)[10 0 -5]</fullTransform></transform></obstacle>"
                       "<graspableBody><filename>" +
                       cube.string() +
                       "</filename><transform><translation>10 0 0</translation><rotation>90 z"
                       "</rotation></transform></graspableBody>"
                       "<graspableBody><filename>" +
                       cube.string() +
                       "</filename><transform><rotationMatrix>0 1 0 -1 0 0 0 0 1</rotationMatrix>"
                       "</transform></graspableBody></world>");
  const GraspitWorld w = read_graspit_world(world);
  ASSERT_EQ(w.bodies.size(), 3u);
  EXPECT_FALSE(w.bodies[0].graspable);
  EXPECT_TRUE(w.bodies[1].graspable);
  // fullTransform (w x y z)[mm]: +90° about z, then the translation
  EXPECT_NEAR((w.bodies[0].pose * Vec3(1, 0, 0) - Vec3(0.01, 1, -0.005)).norm(), 0.0, 1e-12);
  // children compose left to right: T = Tx(10 mm) · Rz(90°)
  EXPECT_NEAR((w.bodies[1].pose * Vec3(1, 0, 0) - Vec3(0.01, 1, 0)).norm(), 0.0, 1e-15);
  // rotationMatrix numbers are the rotation's columns: e_x ↦ (0, 1, 0)
  EXPECT_NEAR((w.bodies[2].pose * Vec3(1, 0, 0) - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
}

TEST(GraspitRobot, ErrorPaths) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  auto expect_invalid = [](const fs::path& path, const std::string& part) {
    try {
      (void)read_graspit_robot(path);
      FAIL() << part;
    } catch (const InvalidInput& e) {
      EXPECT_THAT(e.what(), HasSubstr(part));
    }
  };
  expect_invalid("/no/such/robot.xml", "graspit robot /no/such/robot.xml: no such file");
  expect_invalid(write("bad.xml", "<robot><palm>p.xml</robot>"), "malformed XML");
  const std::string cube_iv = (kModels / "models/objects/cube.iv").string();
  write("palm.xml", "<root><geometryFile>" + cube_iv + "</geometryFile></root>");
  const std::string robot =
      "<robot><palm>palm.xml</palm><dof type='r'/><chain><transform><translation>0 0 0"
      "</translation></transform><joint type='{}'><theta>d0</theta><d>0</d><a>10</a>"
      "<alpha>0</alpha><minValue>0</minValue><maxValue>90</maxValue></joint>"
      "<link dynamicJointType='Revolute'>{}</link></chain></robot>";
  auto make = [&](const std::string& type, const std::string& link) {
    std::string s = robot;
    s.replace(s.find("{}"), 2, type);
    s.replace(s.find("{}"), 2, link);
    return s;
  };
  expect_invalid(write("type.xml", make("Spherical", "palm.xml")),
                 "unknown joint type 'Spherical'");
  expect_invalid(write("link.xml", make("Revolute", "gone.xml")), "gone.xml: no such file");
  // a DOF index past int: one line, exit 2 (std::stoi threw out_of_range: an internal error)
  std::string huge = make("Revolute", "palm.xml");
  huge.replace(huge.find("<theta>d0</theta>"), 17, "<theta>d99999999999</theta>");
  expect_invalid(write("huge_dof.xml", huge), "DOF index out of range in 'd99999999999'");
  const hand::Hand ok = read_graspit_robot(write("ok.xml", make("Revolute", "palm.xml")));
  EXPECT_EQ(ok.num_dofs(), 1);
  EXPECT_NEAR(ok.dofs()[0].upper, 90 * kDeg, 1e-15);
}

}  // namespace
}  // namespace softgrasp::io
