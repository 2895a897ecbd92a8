#include "softgrasp/io/urdf.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const fs::path kData = fs::path(SOFTGRASP_SOURCE_DIR) / "tests/hand/data";

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_urdf_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

void expect_invalid(const fs::path& path, const std::string& part) {
  try {
    (void)read_urdf(path);
    FAIL() << "expected InvalidInput with: " << part;
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr(part));
    EXPECT_THAT(e.what(), HasSubstr(path.filename().string()));
  }
}

TEST(ReadUrdf, StructureLimitsAndMimic) {
  const hand::Hand arm = read_urdf(kData / "two_link_arm.urdf");
  EXPECT_EQ(arm.name(), "two_link_arm");
  ASSERT_EQ(arm.links().size(), 5u);
  ASSERT_EQ(arm.joints().size(), 4u);
  ASSERT_EQ(arm.num_dofs(), 2);  // the mimic and the fixed joint add none
  EXPECT_EQ(arm.dofs()[0].name, "shoulder");
  EXPECT_EQ(arm.joints()[3].type, hand::JointType::kFixed);
  // elbow's range [-2, 2] restricted by the mimic: 0.5 e + 0.1 in [-0.5, 1] → e in [-1.2, 1.8]
  EXPECT_NEAR(arm.dofs()[1].lower, -1.2, 1e-15);
  EXPECT_NEAR(arm.dofs()[1].upper, 1.8, 1e-15);
  ASSERT_EQ(arm.dofs()[1].joints.size(), 2u);
  EXPECT_DOUBLE_EQ(arm.dofs()[1].joints[1].ratio, 0.5);
  EXPECT_DOUBLE_EQ(arm.dofs()[1].joints[1].offset, 0.1);
  EXPECT_EQ(arm.fingers(), (std::vector<std::vector<int>>{{0, 1}}));
}

// Hand-derived: the arm moves in the plane z' = 0 of the frame Tz(0.1)·Rx(0.5); link angles add.
TEST(ReadUrdf, ForwardKinematicsMatchesHandDerivedPoses) {
  const hand::Hand arm = read_urdf(kData / "two_link_arm.urdf");
  const double q1 = 0.7, q2 = -0.4, q3 = 0.5 * q2 + 0.1;
  const auto poses = arm.link_poses(Eigen::Isometry3d::Identity(), Eigen::Vector2d(q1, q2));
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(0.5, Vec3::UnitX()).matrix();
  const Vec3 z0(0, 0, 0.1);
  auto planar = [](double r, double angle) {
    return Vec3(r * std::cos(angle), r * std::sin(angle), 0);
  };
  const Vec3 fore = z0 + rx * planar(0.3, q1);
  const Vec3 tip = fore + rx * planar(0.2, q1 + q2);
  const Vec3 tool = tip + rx * planar(0.05, q1 + q2 + q3);
  EXPECT_NEAR((poses[2].translation() - fore).norm(), 0.0, 1e-15);
  EXPECT_NEAR((poses[3].translation() - tip).norm(), 0.0, 1e-15);
  EXPECT_NEAR((poses[4].translation() - tool).norm(), 0.0, 1e-15);
  EXPECT_NEAR(
      (poses[4].linear() - rx * Eigen::AngleAxisd(q1 + q2 + q3, Vec3::UnitZ()).matrix()).norm(),
      0.0, 1e-15);
}

// Geometry in link frames: collision preferred over visual; primitives and the scaled mesh have
// the bounds of their closed forms (the cylinder's polygon touches its radius at 0° and 90°).
TEST(ReadUrdf, GeometryPrimitivesAndMesh) {
  const hand::Hand arm = read_urdf(kData / "two_link_arm.urdf");
  auto bounds = [&](int link) {
    const auto& g = arm.links()[static_cast<std::size_t>(link)].geometry;
    EXPECT_EQ(g.size(), 1u);
    return g.front().bounds();
  };
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> expected;
  expected << -0.1, -0.05, -0.025, 0.1, 0.05, 0.025;
  EXPECT_NEAR((bounds(0) - expected).norm(), 0.0, 1e-15);
  expected << 0.0, -0.02, -0.02, 0.3, 0.02, 0.02;  // cylinder along x after the pitch
  EXPECT_NEAR((bounds(1) - expected).norm(), 0.0, 1e-14);
  expected << 0.1, 0.0, 0.0, 2.1, 1.0, 0.5;  // wedge scaled (2, 1, 0.5), shifted 0.1
  EXPECT_NEAR((bounds(2) - expected).norm(), 0.0, 1e-14);
  expected << -0.01, -0.01, -0.01, 0.01, 0.01, 0.01;
  EXPECT_NEAR((bounds(3) - expected).norm(), 0.0, 1e-14);
  EXPECT_TRUE(arm.links()[4].geometry.empty());
}

TEST(ReadUrdf, ErrorPaths) {
  expect_invalid(kData / "no_such.urdf", "no such file");
  expect_invalid(write("bad.urdf", "<robot name='x'><link name='a'></robot>"), "malformed XML");
  expect_invalid(write("root.urdf", "<model name='x'/>"), "root element must be <robot>");
  const std::string two_links =
      "<robot name='r'><link name='a'/><link name='b'/>"
      "<joint name='j' type='{}'><parent link='a'/><child link='b'/>"
      "<limit lower='0' upper='1' effort='1' velocity='1'/></joint></robot>";
  auto with_type = [&](const std::string& type) {
    std::string s = two_links;
    return s.replace(s.find("{}"), 2, type);
  };
  expect_invalid(write("type.urdf", with_type("hinge")), "unknown joint type 'hinge'");
  expect_invalid(write("floating.urdf", with_type("floating")), "type 'floating' is not supported");
  expect_invalid(
      write("mesh.urdf",
            "<robot name='r'><link name='a'><visual><geometry><mesh filename='meshes/gone.stl'/>"
            "</geometry></visual></link></robot>"),
      "mesh file 'meshes/gone.stl' not found");
  expect_invalid(
      write(
          "package.urdf",
          "<robot name='r'><link name='a'><visual><geometry>"
          "<mesh filename='package://no_such_package/m.stl'/></geometry></visual></link></robot>"),
      "package 'no_such_package' not found");
  expect_invalid(write("limits.urdf",
                       "<robot name='r'><link name='a'/><link name='b'/>"
                       "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
                       "<limit lower='1' upper='0' effort='1' velocity='1'/></joint></robot>"),
                 "joint 'j': limits must be finite with lower <= upper, got [1, 0]");
}

}  // namespace
}  // namespace softgrasp::io
