#include "softgrasp/object/friction_table.hpp"

#include <cmath>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(FrictionTable, GraspItDefaultsBothOrders) {
  const auto t = FrictionTable::graspit_defaults();
  // REFERENCES §5
  const struct {
    const char* a;
    const char* b;
    double mu;
  } expected[] = {{"glass", "glass", 0.2},  {"metal", "metal", 0.2},    {"plastic", "plastic", 0.3},
                  {"wood", "wood", 0.4},    {"rubber", "rubber", 2.0},  {"rubber", "glass", 1.0},
                  {"rubber", "metal", 1.0}, {"rubber", "plastic", 1.0}, {"rubber", "wood", 1.0},
                  {"rubber", "stone", 1.5}, {"stone", "stone", 0.7}};
  for (const auto& e : expected) {
    EXPECT_EQ(t.coefficient(e.a, e.b), e.mu) << e.a << "-" << e.b;
    EXPECT_EQ(t.coefficient(e.b, e.a), e.mu) << e.b << "-" << e.a;
  }
  EXPECT_THAT(t.materials(), ElementsAre("glass", "metal", "plastic", "rubber", "stone", "wood"));
}

TEST(FrictionTable, UnknownMaterialListsKnownOnes) {
  const auto t = FrictionTable::graspit_defaults();
  try {
    (void)t.coefficient("rubber", "ice");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown material 'ice'; known materials: glass, metal, "
                                    "plastic, rubber, stone, wood"));
  }
}

TEST(FrictionTable, UnknownPairNamesPair) {
  const auto t = FrictionTable::graspit_defaults();
  try {
    (void)t.coefficient("glass", "metal");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("no coefficient for the pair (glass, metal)"));
    EXPECT_THAT(e.what(), HasSubstr("'glass' has entries with: glass, rubber"));
    EXPECT_THAT(e.what(), HasSubstr("known materials: glass, metal"));
  }
}

TEST(FrictionTable, SetOverridesAndAddsMaterials) {
  auto t = FrictionTable::graspit_defaults();
  t.set("metal", "glass", 0.15);
  t.set("ice", "rubber", 0.05);
  t.set("plastic", "plastic", 0.0);  // μ = 0 is allowed
  EXPECT_EQ(t.coefficient("glass", "metal"), 0.15);
  EXPECT_EQ(t.coefficient("rubber", "ice"), 0.05);
  EXPECT_EQ(t.coefficient("plastic", "plastic"), 0.0);
  EXPECT_EQ(t.materials().size(), 7u);
  // the defaults are a fresh value each time
  EXPECT_EQ(FrictionTable::graspit_defaults().coefficient("plastic", "plastic"), 0.3);
}

TEST(FrictionTable, SetRejectsBadValues) {
  FrictionTable t;
  EXPECT_TRUE(t.materials().empty());
  try {
    t.set("wood", "metal", -0.1);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("coefficient (wood, metal): must be finite and >= 0, got -0.1"));
  }
  EXPECT_THROW(t.set("wood", "metal", std::numeric_limits<double>::quiet_NaN()), InvalidInput);
  EXPECT_THROW(t.set("wood", "metal", std::numeric_limits<double>::infinity()), InvalidInput);
  EXPECT_THROW(t.set("", "metal", 0.5), InvalidInput);
  EXPECT_TRUE(t.materials().empty());  // nothing was added by the rejected calls
}

}  // namespace
}  // namespace softgrasp::object
