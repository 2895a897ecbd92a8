#include "softgrasp/contact/contact.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Contact, FiniteAreaKeepsOnlyTheConvexBoundary) {
  // A square patch in the plane z = 0 with an interior point and an edge midpoint.
  PointMatrix patch(6, 3);
  patch << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 0, 0.5, 0, 0;
  patch *= 0.01;
  const Contact c = Contact::finite_area(Vec3(0.005, 0.005, 0), Vec3(0, 0, 1), 0.5, 0.002, patch);
  EXPECT_EQ(c.boundary().rows(), 4);
  // Counter-clockwise about n = e_z in (t1, t2) = (e_y, −e_x) coordinates: positive area.
  const ContactFrame& f = c.frame();
  double area = 0.0;
  for (Eigen::Index i = 0; i < 4; ++i) {
    const Vec3 a = c.boundary().row(i).transpose();
    const Vec3 b = c.boundary().row((i + 1) % 4).transpose();
    area += 0.5 * (a.dot(f.t1()) * b.dot(f.t2()) - b.dot(f.t1()) * a.dot(f.t2()));
  }
  EXPECT_NEAR(area, 1e-4, 1e-16);
}

TEST(Contact, ModelNamesRoundTrip) {
  for (ContactModel m :
       {ContactModel::kPointWithFriction, ContactModel::kSoftFinger, ContactModel::kFiniteArea}) {
    EXPECT_EQ(parse_contact_model(contact_model_name(m)), m);
  }
  EXPECT_EQ(message_of([] { parse_contact_model("rigid"); }),
            "model: unknown contact model \"rigid\"; expected one of \"pcwf\", \"sfc\", "
            "\"finite_area\"");
}

TEST(Contact, RejectionsNameTheFieldAndValue) {
  const Vec3 p(0.01, 0, 0);
  const Vec3 n(-1, 0, 0);
  EXPECT_EQ(message_of([&] { Contact::point_with_friction(p, n, -1); }),
            "mu: must be finite and >= 0, got -1");
  EXPECT_EQ(message_of([&] { Contact::point_with_friction(p, Vec3::Zero(), 0.5); }),
            "normal: must be finite and non-zero, got [0, 0, 0]");
  EXPECT_EQ(message_of([&] { Contact::soft_finger(p, n, 0.5, -0.001); }),
            "e_z: must be finite and >= 0 (a length in m), got -0.001");
  EXPECT_EQ(message_of([&] { Contact::soft_finger(Vec3(NAN, 0, 0), n, 0.5, 0.001); }),
            "position: must be finite, got [nan, 0, 0]");
  PointMatrix two(2, 3);
  two << 0, 0, 0, 0, 0.01, 0;
  EXPECT_EQ(message_of([&] { Contact::finite_area(p, n, 0.5, 0.001, two); }),
            "boundary: a finite-area contact needs at least 3 patch points, got 2");
  PointMatrix line(3, 3);
  line << 0, 0, 0, 0, 0.01, 0, 0, 0.02, 0;
  EXPECT_NE(message_of([&] { Contact::finite_area(p, n, 0.5, 0.001, line); }).find("collinear"),
            std::string::npos);
  PointMatrix bad(3, 3);
  bad << 0, 0, 0, 0, 0.01, 0, 0, 0, INFINITY;
  EXPECT_EQ(message_of([&] { Contact::finite_area(p, n, 0.5, 0.001, bad); }),
            "boundary/2: must be finite, got [0, 0, inf]");
}

}  // namespace
}  // namespace softgrasp
