#include "softgrasp/contact/contact_frame.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {
namespace {

TEST(ContactFrame, IsRightHandedOrthonormal) {
  for (const Vec3& n : {Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(-1, 2, 3), Vec3(0.95, 0.1, 0)}) {
    const ContactFrame f = ContactFrame::from_normal(n);
    EXPECT_NEAR((f.normal() - n.normalized()).norm(), 0.0, 1e-15);
    EXPECT_NEAR(f.t1().norm(), 1.0, 1e-15);
    EXPECT_NEAR(f.t1().dot(f.normal()), 0.0, 1e-15);
    EXPECT_NEAR((f.t1().cross(f.t2()) - f.normal()).norm(), 0.0, 1e-15);
  }
}

TEST(ContactFrame, CanonicalTangentsOfReferences) {
  // n = e_z: a = e_x, t1 = e_z × e_x = e_y, t2 = e_z × e_y = −e_x.
  const ContactFrame z = ContactFrame::from_normal(Vec3(0, 0, 2));
  EXPECT_NEAR((z.t1() - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((z.t2() - Vec3(-1, 0, 0)).norm(), 0.0, 1e-15);
  // |n_x| ≥ 0.9: a = e_y, t1 = e_x × e_y = e_z.
  const ContactFrame x = ContactFrame::from_normal(Vec3(1, 0, 0));
  EXPECT_NEAR((x.t1() - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((x.tangent(M_PI / 2) - x.t2()).norm(), 0.0, 1e-15);
}

// Normals of any finite, non-zero length give the same frame (issue 17 item 4: 1e155 overflowed
// |n|² and was treated as the zero vector; 1e-170 underflowed and was refused).
TEST(ContactFrame, ExtremeNormalLengthsGiveTheUnitFrame) {
  const ContactFrame unit = ContactFrame::from_normal(Vec3(0.6, 0.0, -0.8));
  for (double length : {1e155, 1e300, 1e-170, 1e-300}) {
    const ContactFrame f = ContactFrame::from_normal(length * Vec3(0.6, 0.0, -0.8));
    EXPECT_NEAR((f.normal() - unit.normal()).norm(), 0.0, 1e-15) << length;
    EXPECT_NEAR((f.t1() - unit.t1()).norm(), 0.0, 1e-15) << length;
  }
}

TEST(ContactFrame, RejectsZeroAndNonFiniteNormals) {
  EXPECT_THROW(ContactFrame::from_normal(Vec3::Zero()), InvalidInput);
  EXPECT_THROW(ContactFrame::from_normal(Vec3(std::nan(""), 0, 1)), InvalidInput);
  EXPECT_THROW(ContactFrame::from_normal(Vec3(std::numeric_limits<double>::infinity(), 0, 1)),
               InvalidInput);
}

}  // namespace
}  // namespace softgrasp
