// The human fingerpad data file reader (io/human_fingerpad_file.hpp; data/human_fingerpad.json).
#include "softgrasp/io/human_fingerpad_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {
namespace {

namespace fs = std::filesystem;

std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_human_fingerpad_file_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

void expect_invalid(const std::string& path, std::initializer_list<std::string> parts) {
  try {
    read_human_fingerpad(path);
    ADD_FAILURE() << "no exception for " << path;
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << what;
  }
}

// A valid file with two contact-area points of one series; `point2` replaces the second point.
std::string file_with(const std::string& point2 = R"({"force": 1.0, "area": 8e-5, "source": "s",
  "where": "Table 1", "finger": "index", "flat_plate": true, "read": "table"})",
                      const std::string& units = R"({"force": "N", "area": "m^2", "displacement": "m"})") {
  return R"({"format": "softgrasp-human-fingerpad-1", "units": )" + units + R"(,
  "sources": {"s": {"authors": "A B", "year": 2000, "journal": "J X 1:1"}},
  "contact_area": [{"force": 0.5, "area": 5e-5, "source": "s", "where": "Table 1",
                    "finger": "index", "flat_plate": true, "read": "table"}, )" +
         point2 + R"(],
  "force_displacement": [], "not_found": ["x"]})";
}

TEST(IoHumanFingerpadFile, TheShippedFileIsValidAndHonest) {
  const HumanFingerpadData d =
      read_human_fingerpad(std::string(SOFTGRASP_SOURCE_DIR) + "/data/human_fingerpad.json");
  // no numeric value could be found (see its not_found notes): the lists are empty, the sources
  // and the reasons are there
  EXPECT_TRUE(d.contact_area.empty());
  EXPECT_TRUE(d.force_displacement.empty());
  EXPECT_GE(d.sources.size(), 3u);
  EXPECT_EQ(d.sources.count("pawluk1999"), 1u);
  EXPECT_GE(d.not_found.size(), 2u);
}

TEST(IoHumanFingerpadFile, ReadsPointsWithTheirSources) {
  const HumanFingerpadData d = read_human_fingerpad(write("good.json", file_with()));
  ASSERT_EQ(d.contact_area.size(), 2u);
  EXPECT_EQ(d.contact_area[1].force, 1.0);
  EXPECT_EQ(d.contact_area[1].value, 8e-5);
  EXPECT_EQ(d.contact_area[1].series, "s");
  EXPECT_EQ(d.contact_area[1].read, "table");
  EXPECT_EQ(d.sources.at("s"), "A B (2000), J X 1:1");
  const HumanFingerpadData g = read_human_fingerpad(write("digitised.json", file_with(
      R"({"force": 2.0, "area": 9e-5, "source": "s", "where": "Fig. 3", "finger": "thumb",
          "flat_plate": false, "read": "digitised from figure 3"})")));
  EXPECT_FALSE(g.contact_area[1].flat_plate);
}

TEST(IoHumanFingerpadFile, Rejections) {
  expect_invalid(write("missing.json", "{"), {"malformed JSON"});
  expect_invalid((fs::temp_directory_path() / "softgrasp_no_such.json").string(), {"cannot open"});
  expect_invalid(write("decreasing.json", file_with(R"({"force": 0.4, "area": 8e-5,
    "source": "s", "where": "T1", "finger": "index", "flat_plate": true, "read": "table"})")),
                 {"/contact_area/1/force", "must increase", "0.4 after 0.5"});
  expect_invalid(write("unknown_source.json", file_with(R"({"force": 1.0, "area": 8e-5,
    "source": "q", "where": "T1", "finger": "index", "flat_plate": true, "read": "table"})")),
                 {"/contact_area/1/source", "\"q\""});
  expect_invalid(write("no_source.json", file_with(R"({"force": 1.0, "area": 8e-5,
    "where": "T1", "finger": "index", "flat_plate": true, "read": "table"})")),
                 {"/contact_area/1", "missing \"source\""});
  expect_invalid(write("bad_read.json", file_with(R"({"force": 1.0, "area": 8e-5,
    "source": "s", "where": "T1", "finger": "index", "flat_plate": true, "read": "typical"})")),
                 {"/contact_area/1/read", "\"typical\""});
  expect_invalid(write("bad_area.json", file_with(R"({"force": 1.0, "area": -1,
    "source": "s", "where": "T1", "finger": "index", "flat_plate": true, "read": "table"})")),
                 {"/contact_area/1/area", "-1"});
  expect_invalid(write("bad_flat.json", file_with(R"({"force": 1.0, "area": 1e-5,
    "source": "s", "where": "T1", "finger": "index", "flat_plate": "yes", "read": "table"})")),
                 {"/contact_area/1/flat_plate"});
  expect_invalid(write("mm.json", file_with(
      R"({"force": 1.0, "area": 8e-5, "source": "s", "where": "T1", "finger": "index",
          "flat_plate": true, "read": "table"})",
      R"({"force": "N", "area": "mm^2", "displacement": "m"})")),
                 {"/units/area", "m^2", "mm^2"});
}

}  // namespace
}  // namespace softgrasp::io
