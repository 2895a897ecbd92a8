#include "softgrasp/io/inventor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_inventor_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

// Signed volume by the divergence theorem: Σ a·(b×c)/6 (exact for a closed, outward mesh).
double volume(const object::TriangleMesh& m) {
  double v = 0.0;
  for (Eigen::Index f = 0; f < m.num_faces(); ++f) {
    const Vec3 a = m.vertices().row(m.faces()(f, 0)).transpose();
    const Vec3 b = m.vertices().row(m.faces()(f, 1)).transpose();
    const Vec3 c = m.vertices().row(m.faces()(f, 2)).transpose();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

// Coin's Cube node under a Translation: the model matrix is applied, the scale converts units.
TEST(ReadInventor, AppliesTransformsAndScale) {
  const auto path = write("cube.iv",
                          "#Inventor V2.0 ascii\nSeparator { Translation { translation 10 20 30 }"
                          " Cube { width 2 height 4 depth 6 } }\n");
  const object::TriangleMesh m = read_inventor_file(path, 1e-3);
  EXPECT_EQ(m.num_vertices(), 8);
  EXPECT_EQ(m.num_faces(), 12);
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> expected;
  expected << 9e-3, 18e-3, 27e-3, 11e-3, 22e-3, 33e-3;
  EXPECT_NEAR((m.bounds() - expected).norm(), 0.0, 1e-9);  // float coordinates in Coin
  EXPECT_NEAR(volume(m), 48e-9, 1e-15);
}

TEST(ReadInventor, ErrorPaths) {
  try {
    (void)read_inventor_file("/no/such/file.iv");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("/no/such/file.iv: no such file"));
  }
  const auto bad = write("bad.iv", "#Inventor V2.0 ascii\nSeparator { Cube { width } \n");
  try {
    (void)read_inventor_file(bad);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot parse"));
  }
  const auto empty = write("empty.iv", "#Inventor V2.0 ascii\nSeparator { }\n");
  EXPECT_THROW((void)read_inventor_file(empty), InvalidInput);
  EXPECT_THROW((void)read_inventor_file(empty, 0.0), InvalidInput);
}

// Geometry Coin would read past its arrays on (a crash, exit 139, before the check) is refused
// with one line naming the node, the field, the index and the count in scope (issue 17 item 1).
TEST(ReadInventor, IndicesAndCountsPastTheDataAreRefused) {
  const std::string head =
      "#Inventor V2.0 ascii\nSeparator { Coordinate3 { point [ 0 0 0, "
      "1 0 0, 0 1 0, 0 0 1 ] } ";
  const std::pair<const char*, const char*> cases[] = {
      {"IndexedFaceSet { coordIndex [ 0, 1, 99999, -1 ] } }",
       "IndexedFaceSet: coordIndex[2] = 99999 is outside the 4 points in scope"},
      {"IndexedFaceSet { coordIndex [ 0, 1, -7, -1 ] } }", "coordIndex[2] = -7"},
      {"IndexedTriangleStripSet { coordIndex [ 0, 1, 2, 77777, -1 ] } }",
       "IndexedTriangleStripSet: coordIndex[3] = 77777"},
      {"Normal { vector [ 0 0 1 ] } NormalBinding { value PER_VERTEX_INDEXED } IndexedFaceSet { "
       "coordIndex [ 0, 1, 2, -1 ] normalIndex [ 0, 5000000, 0, -1 ] } }",
       "normalIndex[1] = 5000000 is outside the 1 normals in scope"},
      {"FaceSet { numVertices 300000 } }", "FaceSet: uses 300000 points from 0 but only 4"},
      {"FaceSet { startIndex 9 numVertices 3 } }", "startIndex 9 is outside the 4 points"},
      {"QuadMesh { verticesPerColumn 1000 verticesPerRow 1000 } }",
       "QuadMesh: uses 1000000 points"},
  };
  int k = 0;
  for (const auto& [body, message] : cases) {
    const auto path = write("bad_" + std::to_string(k++) + ".iv", head + body + "\n");
    try {
      (void)read_inventor_file(path);
      ADD_FAILURE() << "accepted " << body;
    } catch (const InvalidInput& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
      EXPECT_THAT(e.what(), HasSubstr(path.string()));
    }
  }
  // the vertex property of a shape is its coordinate list
  const auto vp = write("bad_vp.iv",
                        "#Inventor V2.0 ascii\nSeparator { IndexedFaceSet { vertexProperty "
                        "VertexProperty { vertex [ 0 0 0, 1 0 0, 0 1 0 ] } coordIndex [ 0, 1, "
                        "9999, -1 ] } }\n");
  EXPECT_THROW((void)read_inventor_file(vp), InvalidInput);
  // and in-range indices still read
  const auto good = write("good.iv", head +
                                         "IndexedFaceSet { coordIndex [ 0, 2, 1, -1, 0, 1, 3, "
                                         "-1 ] } }\n");
  EXPECT_EQ(read_inventor_file(good).num_faces(), 2);
}

// A graph that contains itself would make any traversal recurse forever, and one that shares
// nodes over and over expands exponentially: both are refused before a traversal.
TEST(ReadInventor, SelfReferencingAndExplodingGraphsAreRefused) {
  const auto self = write("self.iv",
                          "#Inventor V2.0 ascii\nDEF A Separator { Coordinate3 { point [ 0 0 0, 1 "
                          "0 0, 0 1 0 ] } FaceSet { numVertices 3 } USE A }\n");
  try {
    (void)read_inventor_file(self);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("contains itself: Separator 'A'"));
  }
  // 8 levels of 10 uses: 10⁸ instances of one triangle
  std::string text =
      "#Inventor V2.0 ascii\nSeparator { DEF L0 Group { Coordinate3 { point [ 0 "
      "0 0, 1 0 0, 0 1 0 ] } FaceSet { numVertices 3 } }\n";
  for (int level = 1; level <= 8; ++level) {
    text += "DEF L" + std::to_string(level) + " Group {";
    for (int k = 0; k < 10; ++k) text += " USE L" + std::to_string(level - 1);
    text += " }\n";
  }
  text += "}\n";
  try {
    (void)read_inventor_file(write("exploding.iv", text));
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("expands to more than 4000000 node instances"));
  }
}

}  // namespace
}  // namespace softgrasp::io
