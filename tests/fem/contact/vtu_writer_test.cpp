#include "softgrasp/fem/contact/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "fem/fem_test_meshes.hpp"

namespace softgrasp::fem {
namespace {

struct ArrayInfo {
  std::string type;
  int components = 1;
  std::size_t values = 0;
};

// Re-reads the file: the piece sizes and, per named DataArray, its type and number of values.
std::map<std::string, ArrayInfo> read_structure(const std::string& path, long* points,
                                                long* cells) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::smatch m;
  EXPECT_TRUE(
      std::regex_search(text, m, std::regex("NumberOfPoints=\"(\\d+)\" NumberOfCells=\"(\\d+)\"")));
  *points = std::stol(m[1]);
  *cells = std::stol(m[2]);
  EXPECT_NE(text.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE(text.find("</VTKFile>"), std::string::npos);
  std::map<std::string, ArrayInfo> arrays;
  const std::regex array(
      "<DataArray type=\"(\\w+)\"( Name=\"(\\w+)\")?( NumberOfComponents=\"(\\d)\")? "
      "format=\"ascii\">([^<]*)</DataArray>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), array);
       it != std::sregex_iterator(); ++it) {
    ArrayInfo info;
    info.type = (*it)[1];
    if ((*it)[5].matched) info.components = std::stoi((*it)[5]);
    std::istringstream values((*it)[6]);
    std::string v;
    while (values >> v) ++info.values;
    arrays[(*it)[3].matched ? std::string((*it)[3]) : std::string("Points")] = info;
  }
  return arrays;
}

TEST(FemVtuWriter, WritesMeshAndContactFields) {
  const TetMesh cube = testing::unit_cube();
  const ElasticMaterial material{1e6, 0.3};
  LinearContactSolver solver(cube, material);
  PlaneContactOptions options;
  options.normal_force = 1.0;
  RigidPlane top;
  top.point = Vec3(0, 0, 1);
  top.normal = -Vec3::UnitZ();
  const PlaneContactResult r = solver.solve(top, options);
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  const auto dir = testing::temp_dir("vtu");
  const std::string path = (dir / "cube.vtu").string();
  write_vtu(path, cube, material, r);
  long points = 0, cells = 0;
  const auto arrays = read_structure(path, &points, &cells);
  EXPECT_EQ(points, 8);
  EXPECT_EQ(cells, 6);
  EXPECT_EQ(arrays.at("Points").values, 24U);
  EXPECT_EQ(arrays.at("connectivity").values, 24U);
  EXPECT_EQ(arrays.at("offsets").values, 6U);
  EXPECT_EQ(arrays.at("types").type, "UInt8");
  EXPECT_EQ(arrays.at("displacement").components, 3);
  EXPECT_EQ(arrays.at("displacement").values, 24U);
  for (const char* name : {"traction", "gap", "contact", "fixed"}) {
    EXPECT_EQ(arrays.at(name).values, 8U) << name;
  }
  EXPECT_EQ(arrays.at("contact").type, "Int32");
  EXPECT_EQ(arrays.at("von_mises").values, 6U);
  // cell types are all 10 (VTK_TETRA)
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto types = text.find("Name=\"types\"");
  const std::string block = text.substr(types, text.find("</DataArray>", types) - types);
  EXPECT_EQ(std::count(block.begin(), block.end(), '\n') - 1, 6);
  EXPECT_EQ(block.find(" 5\n"), std::string::npos);
}

TEST(FemVtuWriter, WritesBareMeshAndRejectsBadPath) {
  const TetMesh cube = testing::unit_cube();
  const auto dir = testing::temp_dir("vtu_bare");
  write_vtu((dir / "bare.vtu").string(), cube);
  long points = 0, cells = 0;
  const auto arrays = read_structure((dir / "bare.vtu").string(), &points, &cells);
  EXPECT_EQ(points, 8);
  EXPECT_EQ(arrays.count("displacement"), 0U);
  EXPECT_EQ(arrays.at("fixed").values, 8U);
  testing::expect_invalid([&] { write_vtu("/nonexistent/dir/x.vtu", cube); },
                          {"/nonexistent/dir/x.vtu", "cannot open"});
}

}  // namespace
}  // namespace softgrasp::fem
