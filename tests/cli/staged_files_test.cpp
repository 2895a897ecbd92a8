// Output files of the CLI (staged_files.hpp): missing parent directories are created for the
// outputs and removed again when they are not committed; a file where a directory must go is
// refused with one line naming the path, before anything is created.

#include "staged_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::cli {
namespace {

namespace fs = std::filesystem;

fs::path fresh_root(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / "softgrasp_staged_files_test" / name;
  fs::remove_all(root);
  fs::create_directories(root);
  return root;
}

std::string read_text(const fs::path& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(StagedFiles, CreatesMissingParentsOnCommit) {
  const fs::path root = fresh_root("commit");
  const fs::path file = root / "out" / "sub" / "table.csv";
  {
    StagedFiles files;
    files.write_text("--csv", file.string(), "a,b\n");
    EXPECT_FALSE(fs::exists(file));  // only the .partial until commit
    files.commit();
  }
  EXPECT_EQ(read_text(file), "a,b\n");
}

TEST(StagedFiles, RemovesTheParentsItCreatedWhenNotCommitted) {
  const fs::path root = fresh_root("rollback");
  fs::create_directories(root / "kept");
  {
    StagedFiles files;
    files.write_text("--csv", (root / "kept" / "new" / "deeper" / "t.csv").string(), "x");
    files.write_text("--plot", (root / "other" / "p.svg").string(), "<svg/>");
    EXPECT_TRUE(fs::is_directory(root / "kept" / "new" / "deeper"));
  }  // no commit: an error path
  EXPECT_TRUE(fs::is_directory(root / "kept"));  // existed before: left alone
  EXPECT_FALSE(fs::exists(root / "kept" / "new"));
  EXPECT_FALSE(fs::exists(root / "other"));
}

TEST(StagedFiles, RefusesAFileWhereADirectoryMustGo) {
  const fs::path root = fresh_root("file_in_the_way");
  { std::ofstream(root / "plain") << "x"; }
  const std::string path = (root / "plain" / "sub" / "t.csv").string();
  try {
    check_output_path("--csv", path);
    FAIL() << "accepted " << path;
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "--csv: cannot write \"" + path + "\": \"" +
                                         (root / "plain").string() + "\" is not a directory");
  }
  StagedFiles files;
  EXPECT_THROW(files.stage("--csv", path), InvalidInput);
  EXPECT_THROW(check_output_path("--csv", root.string()), InvalidInput);  // a directory itself
  EXPECT_FALSE(fs::exists(root / "plain" / "sub"));
}

TEST(StagedFiles, CreateParentDirectoriesReturnsOnlyTheMissingOnes) {
  const fs::path root = fresh_root("created");
  const fs::path file = root / "a" / "b" / "f.txt";
  const std::vector<std::string> created = create_parent_directories("--out", file.string());
  ASSERT_EQ(created.size(), 2u);
  EXPECT_EQ(created[0], (root / "a").string());
  EXPECT_EQ(created[1], (root / "a" / "b").string());
  EXPECT_TRUE(create_parent_directories("--out", file.string()).empty());  // now all there
  { std::ofstream(root / "a" / "b" / "keep.txt") << "x"; }
  remove_created_directories(created);  // not empty: kept
  EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
}

}  // namespace
}  // namespace softgrasp::cli
