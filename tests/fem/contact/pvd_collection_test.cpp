// pvd_collection (vtu_writer.hpp): the ParaView series file of a force sweep.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/vtu_writer.hpp"

namespace softgrasp::fem {
namespace {

TEST(FemPvdCollection, ListsEveryStepInOrder) {
  const std::string text = pvd_collection({{0.5, "a_000.vtu"}, {1.25, "a_001.vtu"}});
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  const auto first =
      text.find("<DataSet timestep=\"0.5\" group=\"\" part=\"0\" file=\"a_000.vtu\"/>");
  const auto second =
      text.find("<DataSet timestep=\"1.25\" group=\"\" part=\"0\" file=\"a_001.vtu\"/>");
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos) << text;
  EXPECT_LT(first, second);
  EXPECT_NE(text.find("</Collection>\n</VTKFile>\n"), std::string::npos);
}

TEST(FemPvdCollection, Rejections) {
  EXPECT_THROW(pvd_collection({}), InvalidInput);
  EXPECT_THROW(pvd_collection({{std::nan(""), "a.vtu"}}), InvalidInput);
  EXPECT_THROW(pvd_collection({{1.0, ""}}), InvalidInput);
  EXPECT_THROW(pvd_collection({{1.0, "a\"b.vtu"}}), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::fem
