#include "softgrasp/fem/mesh/mesh_readers.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>

#include "fem/fem_test_meshes.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;
using testing::temp_dir;
using testing::write_file;

// The unit cube (8 nodes, 6 tets) with its z = 0 face as two triangles, in Gmsh 4.1 text.
// Node tags are 1-based and offset by 100 to check the tag mapping.
std::string cube_msh41() {
  const TetMesh cube = testing::unit_cube();
  std::string s =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n2\n2 2 \"fixed\"\n3 1 \"soft pad\"\n$EndPhysicalNames\n"
      "$Entities\n0 0 1 1\n1 0 0 0 1 1 0 1 2 0\n1 0 0 0 1 1 1 1 1 0\n$EndEntities\n"
      "$Nodes\n1 8 101 108\n3 1 0 8\n";
  for (int i = 0; i < 8; ++i) s += fmt::format("{}\n", 101 + i);
  for (int i = 0; i < 8; ++i) {
    s += fmt::format("{} {} {}\n", cube.nodes()(i, 0), cube.nodes()(i, 1), cube.nodes()(i, 2));
  }
  s += "$EndNodes\n$Elements\n2 8 1 8\n2 1 2 2\n1 101 102 104\n2 101 104 103\n3 1 4 6\n";
  for (int t = 0; t < 6; ++t) {
    s += fmt::format("{} {} {} {} {}\n", 3 + t, 101 + cube.tets()(t, 0), 101 + cube.tets()(t, 1),
                     101 + cube.tets()(t, 2), 101 + cube.tets()(t, 3));
  }
  s += "$EndElements\n";
  return s;
}

std::string cube_msh22() {
  const TetMesh cube = testing::unit_cube();
  std::string s =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n2\n2 2 \"fixed\"\n3 1 \"soft pad\"\n$EndPhysicalNames\n"
      "$Nodes\n8\n";
  for (int i = 0; i < 8; ++i) {
    s += fmt::format("{} {} {} {}\n", i + 1, cube.nodes()(i, 0), cube.nodes()(i, 1),
                     cube.nodes()(i, 2));
  }
  s += "$EndNodes\n$Elements\n8\n1 2 2 2 1 1 2 4\n2 2 2 2 1 1 4 3\n";
  for (int t = 0; t < 6; ++t) {
    s += fmt::format("{} 4 2 1 1 {} {} {} {}\n", 3 + t, 1 + cube.tets()(t, 0),
                     1 + cube.tets()(t, 1), 1 + cube.tets()(t, 2), 1 + cube.tets()(t, 3));
  }
  s += "$EndElements\n";
  return s;
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return s.replace(pos, from.size(), to);
}

void expect_cube(const TaggedTetMesh& m) {
  EXPECT_EQ(m.mesh.num_nodes(), 8);
  EXPECT_EQ(m.mesh.num_tets(), 6);
  EXPECT_NEAR(m.mesh.volume(), 1.0, 1e-12);
  EXPECT_EQ(m.mesh.fixed_nodes(), (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(m.tet_tags.size(), 6U);
  for (int tag : m.tet_tags) EXPECT_EQ(tag, 1);
}

TEST(FemGmshReader, ReadsVersion41WithPhysicalGroups) {
  const auto dir = temp_dir("gmsh41");
  const TaggedTetMesh m = read_gmsh(write_file(dir / "cube.msh", cube_msh41()));
  expect_cube(m);
  EXPECT_EQ(m.physical_names.at(3L * (1L << 24) + 1), "soft pad");
}

TEST(FemGmshReader, ReadsVersion22WithPhysicalGroups) {
  const auto dir = temp_dir("gmsh22");
  expect_cube(read_gmsh(write_file(dir / "cube.msh", cube_msh22())));
}

TEST(FemGmshReader, FixedGroupIsOptionalWhenAsked) {
  const auto dir = temp_dir("gmsh_nofixed");
  GmshReadOptions o;
  o.fixed_group = "clamp";
  o.require_fixed_group = false;
  const TaggedTetMesh m = read_gmsh(write_file(dir / "cube.msh", cube_msh41()), o);
  EXPECT_TRUE(m.mesh.fixed_nodes().empty());
}

TEST(FemGmshReader, RejectsMissingFile) {
  expect_invalid([] { read_gmsh("/nonexistent/dir/finger.msh"); },
                 {"/nonexistent/dir/finger.msh", "cannot open"});
}

TEST(FemGmshReader, RejectsMissingFixedGroup) {
  const auto dir = temp_dir("gmsh_group");
  GmshReadOptions o;
  o.fixed_group = "core";
  const std::string path = write_file(dir / "cube.msh", cube_msh41());
  expect_invalid([&] { read_gmsh(path, o); },
                 {"cube.msh", "no physical group named 'core'", "'fixed'", "'soft pad'"});
}

TEST(FemGmshReader, RejectsUnsupportedVersionAndBinary) {
  const auto dir = temp_dir("gmsh_version");
  const std::string v3 = write_file(dir / "v3.msh", replace(cube_msh41(), "4.1 0 8", "3.0 0 8"));
  expect_invalid([&] { read_gmsh(v3); }, {"v3.msh:2:", "unsupported", "'3.0'", "4.1 or 2.2"});
  const std::string bin = write_file(dir / "bin.msh", replace(cube_msh41(), "4.1 0 8", "4.1 1 8"));
  expect_invalid([&] { read_gmsh(bin); }, {"bin.msh:2:", "binary"});
}

TEST(FemGmshReader, RejectsBadNumberWithLine) {
  const auto dir = temp_dir("gmsh_number");
  // the first coordinate line is line 25 of the 4.1 text (after 8 tag lines)
  const std::string text = cube_msh41();
  const std::string path = write_file(dir / "bad.msh", replace(text, "\n0 0 0\n", "\n0 zero 0\n"));
  expect_invalid([&] { read_gmsh(path); }, {"bad.msh:25:", "coordinate y", "'zero'"});
}

TEST(FemGmshReader, RejectsUnknownNodeTag) {
  const auto dir = temp_dir("gmsh_tag");
  const std::string path =
      write_file(dir / "tag.msh", replace(cube_msh22(), "3 4 2 1 1 1", "3 4 2 1 1 99"));
  expect_invalid([&] { read_gmsh(path); }, {"tag.msh:", "element 3", "node 99", "not defined"});
}

TEST(FemGmshReader, RejectsInvertedElementWithLine) {
  const auto dir = temp_dir("gmsh_inverted");
  const TetMesh cube = testing::unit_cube();
  const std::string good =
      fmt::format("3 4 2 1 1 {} {} {} {}", 1 + cube.tets()(0, 0), 1 + cube.tets()(0, 1),
                  1 + cube.tets()(0, 2), 1 + cube.tets()(0, 3));
  const std::string bad =
      fmt::format("3 4 2 1 1 {} {} {} {}", 1 + cube.tets()(0, 0), 1 + cube.tets()(0, 1),
                  1 + cube.tets()(0, 3), 1 + cube.tets()(0, 2));
  const std::string path = write_file(dir / "inv.msh", replace(cube_msh22(), good, bad));
  expect_invalid([&] { read_gmsh(path); }, {"inv.msh:24:", "element 3", "inverted"});
  GmshReadOptions o;
  o.reorient = true;
  expect_cube(read_gmsh(path, o));
}

TEST(FemGmshReader, RejectsTruncatedSection) {
  const auto dir = temp_dir("gmsh_truncated");
  const std::string text = cube_msh22();
  const std::string path = write_file(dir / "cut.msh", text.substr(0, text.find("$EndNodes")));
  expect_invalid([&] { read_gmsh(path); }, {"cut.msh:", "end of file"});
}

TEST(FemGmshReader, RejectsFileWithoutTets) {
  const auto dir = temp_dir("gmsh_notets");
  std::string text = cube_msh22();
  text = replace(text, "$Elements\n8\n", "$Elements\n2\n");
  text = text.substr(0, text.find("3 4 2")) + "$EndElements\n";
  const std::string path = write_file(dir / "surf.msh", text);
  expect_invalid([&] { read_gmsh(path); }, {"surf.msh", "no 4-node tetrahedra"});
}

// TetGen files of the unit cube, 1-based, markers 1 on the z = 0 face, region attribute 7.
std::string cube_node(bool markers) {
  const TetMesh cube = testing::unit_cube();
  std::string s = fmt::format("# cube\n8 3 0 {}\n", markers ? 1 : 0);
  for (int i = 0; i < 8; ++i) {
    s += fmt::format("{} {} {} {}", i + 1, cube.nodes()(i, 0), cube.nodes()(i, 1),
                     cube.nodes()(i, 2));
    if (markers) s += cube.nodes()(i, 2) == 0.0 ? " 1" : " 0";
    s += "\n";
  }
  return s;
}

std::string cube_ele() {
  const TetMesh cube = testing::unit_cube();
  std::string s = "6 4 1\n";
  for (int t = 0; t < 6; ++t) {
    s += fmt::format("{} {} {} {} {} 7  # tet\n", t + 1, 1 + cube.tets()(t, 0),
                     1 + cube.tets()(t, 1), 1 + cube.tets()(t, 2), 1 + cube.tets()(t, 3));
  }
  return s;
}

TEST(FemTetgenReader, ReadsNodeAndEleWithMarkers) {
  const auto dir = temp_dir("tetgen");
  TetgenReadOptions o;
  o.fixed_marker = 1;
  const TaggedTetMesh m = read_tetgen(write_file(dir / "c.node", cube_node(true)),
                                      write_file(dir / "c.ele", cube_ele()), o);
  EXPECT_EQ(m.mesh.num_nodes(), 8);
  EXPECT_EQ(m.mesh.fixed_nodes(), (std::vector<int>{0, 1, 2, 3}));
  for (int tag : m.tet_tags) EXPECT_EQ(tag, 7);
}

TEST(FemTetgenReader, RejectsMissingMarkers) {
  const auto dir = temp_dir("tetgen_markers");
  TetgenReadOptions o;
  o.fixed_marker = 1;
  const std::string node = write_file(dir / "c.node", cube_node(false));
  const std::string ele = write_file(dir / "c.ele", cube_ele());
  expect_invalid([&] { read_tetgen(node, ele, o); }, {"c.node:2:", "no boundary markers"});
  EXPECT_TRUE(read_tetgen(node, ele).mesh.fixed_nodes().empty());
}

TEST(FemTetgenReader, RejectsNodeIndexOutOfRange) {
  const auto dir = temp_dir("tetgen_range");
  const std::string node = write_file(dir / "c.node", cube_node(false));
  std::string text = cube_ele();
  text = replace(text, "\n2 1 ", "\n2 9 ");
  const std::string ele = write_file(dir / "c.ele", text);
  expect_invalid([&] { read_tetgen(node, ele); }, {"c.ele:3:", "node 9", "[1, 8]"});
}

TEST(FemTetgenReader, RejectsShortLineAndBadToken) {
  const auto dir = temp_dir("tetgen_token");
  const std::string ele = write_file(dir / "c.ele", cube_ele());
  std::string text = cube_node(false);
  const std::string bad = write_file(dir / "bad.node", replace(text, "\n3 0 1 0\n", "\n3 0 1\n"));
  expect_invalid([&] { read_tetgen(bad, ele); }, {"bad.node:5:", "expected a point line"});
  const std::string nan =
      write_file(dir / "nan.node", replace(text, "\n3 0 1 0\n", "\n3 0 1 nan\n"));
  expect_invalid([&] { read_tetgen(nan, ele); }, {"nan.node:5:", "coordinate z", "finite"});
}

}  // namespace
}  // namespace softgrasp::fem
