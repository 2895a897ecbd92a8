#include "softgrasp/core/error.hpp"

#include <gtest/gtest.h>

namespace softgrasp {
namespace {

TEST(Error, InvalidInputIsInvalidArgument) {
  try {
    throw InvalidInput("contacts/0/mu: must be >= 0, got -1");
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "contacts/0/mu: must be >= 0, got -1");
    return;
  }
  FAIL() << "InvalidInput must derive from std::invalid_argument";
}

TEST(Error, CheckThrowsLogicErrorWithCondition) {
  try {
    SOFTGRASP_CHECK(1 + 1 == 3, "arithmetic");
  } catch (const std::logic_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("1 + 1 == 3"), std::string::npos) << what;
    EXPECT_NE(what.find("arithmetic"), std::string::npos) << what;
    return;
  }
  FAIL() << "SOFTGRASP_CHECK must throw";
}

}  // namespace
}  // namespace softgrasp
