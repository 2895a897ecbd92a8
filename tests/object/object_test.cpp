#include "softgrasp/object/object.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {
namespace {

using ::testing::HasSubstr;

TEST(Object, FromMeshAndFromPrimitive) {
  const auto mesh = tessellate(Primitive::box(Vec3(1, 2, 3)));
  const Object a("crate", mesh, "wood");
  EXPECT_EQ(a.name(), "crate");
  EXPECT_EQ(a.material(), "wood");
  EXPECT_FALSE(a.primitive().has_value());
  EXPECT_EQ(a.mesh().num_faces(), 12);
  const Object b("ball", mesh);
  EXPECT_EQ(b.material(), "plastic");  // default
  const auto c = Object::from_primitive("can", Primitive::cylinder(0.03, 0.1), "metal", 12);
  ASSERT_TRUE(c.primitive().has_value());
  EXPECT_EQ(c.primitive()->kind, PrimitiveKind::kCylinder);
  EXPECT_EQ(c.mesh().num_vertices(), tessellate(*c.primitive(), 12).num_vertices());
  const Object copy = c;  // copies share the immutable index
  EXPECT_EQ(&copy.mesh_index(), &c.mesh_index());
}

TEST(Object, RejectsEmptyNamesAndInvalidPrimitives) {
  const auto mesh = tessellate(Primitive::box(Vec3(1, 1, 1)));
  EXPECT_THROW(Object("", mesh), InvalidInput);
  try {
    Object("cube", mesh, "");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("object cube: material must not be empty"));
  }
  Primitive bad;  // a hand-filled struct is validated again
  bad.kind = PrimitiveKind::kSphere;
  bad.radius = -1.0;
  EXPECT_THROW(Object::from_primitive("s", bad), InvalidInput);
  EXPECT_THROW(Object::from_primitive("s", Primitive::sphere(1), "plastic", 2), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::object
