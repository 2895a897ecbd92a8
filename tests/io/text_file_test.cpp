#include "softgrasp/io/text_file.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {
namespace {

using ::testing::HasSubstr;

TEST(TextFile, ReadsBytesExactly) {
  const auto path = std::filesystem::temp_directory_path() / "softgrasp_text_file_test.txt";
  { std::ofstream(path, std::ios::binary) << "a\r\nb\0c"; }
  EXPECT_EQ(read_text_file(path, "test"), std::string("a\r\nb"));
  std::filesystem::remove(path);
}

TEST(TextFile, MissingFileNamesPathAndRole) {
  try {
    read_text_file("/nonexistent/softgrasp/scene.json", "scene");
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene file /nonexistent/softgrasp/scene.json: cannot open"));
  }
}

TEST(TextFile, DirectoryIsRejected) {
  EXPECT_THROW(read_text_file(std::filesystem::temp_directory_path(), "mesh"), InvalidInput);
}

TEST(TextFile, ResolvesRelativeToBase) {
  EXPECT_EQ(resolve_relative("meshes/a.stl", "/models/hand"), "/models/hand/meshes/a.stl");
  EXPECT_EQ(resolve_relative("../b.stl", "/models/hand"), "/models/b.stl");
  EXPECT_EQ(resolve_relative("/abs/c.stl", "/models/hand"), "/abs/c.stl");
}

}  // namespace
}  // namespace softgrasp::io
