#include "softgrasp/io/mesh_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {
namespace {

using ::testing::HasSubstr;

// The unit cube [0,1]^3: 8 corners, 12 outward (counter-clockwise) triangles.
const double kCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                          {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

std::vector<std::array<int, 3>> cube_triangles() {
  std::vector<std::array<int, 3>> t;
  for (const auto& q : kQuads) {
    t.push_back({q[0], q[1], q[2]});
    t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

// Signed volume by the divergence theorem, an independent check of orientation and closure.
double signed_volume(const object::TriangleMesh& mesh) {
  double v = 0.0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 a = mesh.vertices().row(mesh.faces()(f, 0)).transpose();
    const Vec3 b = mesh.vertices().row(mesh.faces()(f, 1)).transpose();
    const Vec3 c = mesh.vertices().row(mesh.faces()(f, 2)).transpose();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

class MeshFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("softgrasp_mesh_file_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path dir_;
};

std::string cube_obj() {
  std::string s = "# unit cube, quads\n";
  for (const auto& c : kCorners)
    s += "v " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) +
         "\n";
  for (const auto& q : kQuads) {
    s += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " +
         std::to_string(q[2] + 1) + " " + std::to_string(q[3] + 1) + "\n";
  }
  return s;
}

std::string cube_off() {
  std::string s = "OFF\n8 6 0\n";
  for (const auto& c : kCorners)
    s += std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + "\n";
  for (const auto& q : kQuads) {
    s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
         " " + std::to_string(q[3]) + "\n";
  }
  return s;
}

std::string cube_ply() {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& c : kCorners)
    s += std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + "\n";
  for (const auto& q : kQuads) {
    s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
         " " + std::to_string(q[3]) + "\n";
  }
  return s;
}

std::string cube_stl_ascii() {
  std::string s = "solid cube\n";
  for (const auto& t : cube_triangles()) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int i : t) {
      const auto& c = kCorners[i];
      s += "   vertex " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " +
           std::to_string(c[2]) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid cube\n";
}

std::string cube_stl_binary() {
  std::string s(80, ' ');  // header must not start with "solid"
  s.replace(0, 6, "binary");
  const auto triangles = cube_triangles();
  const auto count = static_cast<std::uint32_t>(triangles.size());
  s.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : triangles) {
    float record[12] = {};
    for (int k = 0; k < 3; ++k) {
      for (int d = 0; d < 3; ++d) record[3 + 3 * k + d] = static_cast<float>(kCorners[t[k]][d]);
    }
    s.append(reinterpret_cast<const char*>(record), sizeof(record));
    s.append(2, '\0');  // attribute byte count
  }
  return s;
}

void expect_unit_cube(const object::TriangleMesh& mesh, double scale) {
  EXPECT_EQ(mesh.num_vertices(), 8);  // identical vertices joined
  EXPECT_EQ(mesh.num_faces(), 12);    // quads triangulated
  // Corners are exact in float and double, so the volume is exact up to rounding of the sum.
  EXPECT_NEAR(signed_volume(mesh), scale * scale * scale, 1e-12 * scale * scale * scale);
  const auto box = mesh.bounds();
  EXPECT_NEAR(box(1, 0) - box(0, 0), scale, 1e-15);
}

TEST_F(MeshFileTest, ReadsUnitCubeInEveryFormat) {
  expect_unit_cube(read_mesh_file(write("cube.obj", cube_obj())), 1.0);
  expect_unit_cube(read_mesh_file(write("cube.off", cube_off())), 1.0);
  expect_unit_cube(read_mesh_file(write("cube.ply", cube_ply())), 1.0);
  expect_unit_cube(read_mesh_file(write("cube_ascii.stl", cube_stl_ascii())), 1.0);
  expect_unit_cube(read_mesh_file(write("cube_binary.stl", cube_stl_binary())), 1.0);
  expect_unit_cube(read_mesh_file(write("CUBE.OBJ", cube_obj())), 1.0);
}

TEST_F(MeshFileTest, ScalesMillimetresToMetres) {
  expect_unit_cube(read_mesh_file(write("cube.off", cube_off()), 1e-3), 1e-3);
}

TEST_F(MeshFileTest, MergesGroupsIntoOneClosedSurface) {
  // Two OBJ objects (three quads each) sharing the cube's corners: one 8-vertex surface.
  std::string s;
  for (const auto& c : kCorners)
    s += "v " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) +
         "\n";
  for (int q = 0; q < 6; ++q) {
    if (q % 3 == 0) s += "o part" + std::to_string(q / 3) + "\n";
    s += "f " + std::to_string(kQuads[q][0] + 1) + " " + std::to_string(kQuads[q][1] + 1) + " " +
         std::to_string(kQuads[q][2] + 1) + " " + std::to_string(kQuads[q][3] + 1) + "\n";
  }
  expect_unit_cube(read_mesh_file(write("groups.obj", s)), 1.0);
}

TEST_F(MeshFileTest, IsDeterministic) {
  const auto path = write("cube.stl", cube_stl_binary());
  const auto a = read_mesh_file(path);
  const auto b = read_mesh_file(path);
  EXPECT_EQ(a.vertices(), b.vertices());
  EXPECT_EQ(a.faces(), b.faces());
}

void expect_invalid(const std::filesystem::path& path, double scale, const std::string& part) {
  try {
    read_mesh_file(path, scale, "object mesh");
    FAIL() << "expected InvalidInput for " << path;
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("object mesh file " + path.string()));
    EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST_F(MeshFileTest, RejectsMissingFile) {
  expect_invalid(dir_ / "missing.stl", 1.0, "cannot open");
}

TEST_F(MeshFileTest, RejectsDirectory) {
  std::filesystem::create_directories(dir_ / "folder.obj");
  expect_invalid(dir_ / "folder.obj", 1.0, "not a regular file");
}

TEST_F(MeshFileTest, RejectsUnsupportedExtension) {
  expect_invalid(write("points.xyz", "0 0 0\n"), 1.0, "unsupported extension '.xyz'");
  expect_invalid(write("noext", cube_obj()), 1.0, "unsupported extension ''");
}

TEST_F(MeshFileTest, RejectsCorruptFile) {
  expect_invalid(write("bad.off", "OFF\n8 6 0\n0 0 0\n1 0"), 1.0, "cannot parse");
  // Each of these hangs, crashes or silently changes geometry in assimp 5.2 without our checks.
  expect_invalid(write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 3\ngarbage"), 1.0,
                 "cannot parse (PLY header has no 'end_header' line)");
  expect_invalid(write("unterminated.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"), 1.0,
                 "cannot parse (PLY header has no 'end_header' line)");
  const std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  expect_invalid(write("truncated.ply", "ply\nformat binary_little_endian 1.0\n" + header + "ab"),
                 1.0, "PLY binary body truncated in element 'vertex' row 0");
  expect_invalid(write("short.ply", "ply\nformat ascii 1.0\n" + header + "0 0 0\n1 0 0\n"), 1.0,
                 "PLY body ends or is not a number in element 'vertex' row 2");
  expect_invalid(
      write("index.ply", "ply\nformat ascii 1.0\n" + header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
      1.0, "PLY face 0 has vertex index 7 outside [0, 3)");
  expect_invalid(write("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n"), 1.0,
                 "OFF face 0 has vertex index '9' outside [0, 3)");
  expect_invalid(write("bad.obj", "v 1 2 3\nf 1 2 7\n"), 1.0, "cannot parse");
  expect_invalid(write("bad.stl", "solid x\n facet normal 0 0 0\n outer loop\n vertex 1 2"), 1.0,
                 "cannot parse");
}

TEST_F(MeshFileTest, ReadsBinaryPly) {
  // Little- and big-endian bodies of the same triangle; the checks must walk both.
  std::string header =
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::int32_t idx[3] = {0, 1, 2};
  std::string little(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  little += '\3';
  little.append(reinterpret_cast<const char*>(idx), sizeof(idx));
  std::string big = little;
  for (std::size_t i = 0; i < 36; i += 4)
    std::reverse(big.begin() + static_cast<long>(i), big.begin() + static_cast<long>(i + 4));
  for (std::size_t i = 37; i < 49; i += 4)
    std::reverse(big.begin() + static_cast<long>(i), big.begin() + static_cast<long>(i + 4));
  for (const auto& [name, format, body] : {std::tuple{"le.ply", "binary_little_endian", little},
                                           std::tuple{"be.ply", "binary_big_endian", big}}) {
    const auto mesh = read_mesh_file(
        write(name, std::string("ply\nformat ") + format + " 1.0\n" + header + body));
    EXPECT_EQ(mesh.num_vertices(), 3) << name;
    ASSERT_EQ(mesh.num_faces(), 1) << name;
    EXPECT_NEAR(mesh.face_area(0), 0.5, 1e-15) << name;
    EXPECT_NEAR(mesh.face_normal(0).z(), 1.0, 1e-15) << name;
  }
}

TEST_F(MeshFileTest, RejectsFileWithoutTriangles) {
  expect_invalid(write("empty.obj", "# nothing\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"), 1.0, "");
  expect_invalid(write("line.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"), 1.0, "");
  expect_invalid(write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), 1.0,
                 "contains no triangles (1 degenerate ones dropped)");
}

TEST_F(MeshFileTest, RejectsNonPositiveScale) {
  const auto path = write("cube.obj", cube_obj());
  expect_invalid(path, 0.0, "scale must be finite and > 0, got 0");
  expect_invalid(path, -1.0, "scale must be finite and > 0, got -1");
  expect_invalid(path, std::nan(""), "scale must be finite and > 0, got nan");
}

}  // namespace
}  // namespace softgrasp::io
