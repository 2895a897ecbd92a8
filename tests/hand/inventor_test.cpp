#include "softgrasp/io/inventor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace softgrasp::io
