#include "softgrasp/wrench/contact_wrench_set.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {
namespace {

TEST(ContactWrenchSet, ObjectWrenchIsForceAndScaledMoment) {
  const Vec3 f(0, 1, 0);
  const Vec3 p(0.1, 0, 0);
  const Wrench w = object_wrench(f, p, 0.0, Vec3::UnitZ(), Vec3::Zero(), 0.05);
  // τ = r × f = 0.1 e_x × e_y = 0.1 e_z, scaled by 1/ρ = 20.
  EXPECT_NEAR((w - (Wrench() << 0, 1, 0, 0, 0, 2).finished()).norm(), 0.0, 1e-14);
  const Wrench t = object_wrench(Vec3::Zero(), p, 0.01, Vec3::UnitX(), Vec3::Zero(), 0.05);
  EXPECT_NEAR(t[3], 0.2, 1e-15);
}

TEST(ContactWrenchSet, SizesPerModel) {
  const Vec3 p(0.02, 0, 0);
  const Vec3 n(-1, 0, 0);
  WrenchSetOptions options;
  EXPECT_EQ(contact_wrench_set(Contact::point_with_friction(p, n, 0.5), Vec3::Zero(), 0.02, options)
                .rows(),
            8);
  EXPECT_EQ(contact_wrench_set(Contact::soft_finger(p, n, 0.5, 0.001), Vec3::Zero(), 0.02, options)
                .rows(),
            40);
  PointMatrix patch(5, 3);
  patch << 0.02, 0, 0, 0.02, 0.003, 0, 0.02, 0, 0.003, 0.02, -0.003, 0, 0.02, 0, -0.003;
  const WrenchMatrix fa = contact_wrench_set(Contact::finite_area(p, n, 0.5, 0.001, patch),
                                             Vec3::Zero(), 0.02, options);
  EXPECT_EQ(fa.rows(), 40 + 4);  // the centre point is not on the convex boundary
  // Boundary rows are pure unit normal forces at the boundary vertices.
  for (Eigen::Index i = 40; i < fa.rows(); ++i) {
    EXPECT_NEAR((fa.row(i).head<3>().transpose() - n).norm(), 0.0, 1e-15);
  }
}

TEST(ContactWrenchSet, RejectsBadTorqueScale) {
  const Contact c = Contact::point_with_friction(Vec3(0.02, 0, 0), Vec3(-1, 0, 0), 0.5);
  EXPECT_THROW(contact_wrench_set(c, Vec3::Zero(), 0.0), InvalidInput);
  EXPECT_THROW(contact_wrench_set(c, Vec3::Zero(), -1.0), InvalidInput);
  EXPECT_THROW(contact_wrench_set(c, Vec3(NAN, 0, 0), 1.0), InvalidInput);
}

}  // namespace
}  // namespace softgrasp
