#include "softgrasp/contact/friction_cone.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp {
namespace {

TEST(FrictionCone, InscribedEdgesLieOnTheCone) {
  const ContactFrame f = ContactFrame::from_normal(Vec3(0.2, -0.3, 1.0));
  const PointMatrix edges = friction_cone_edges(f, 0.7, 8, Linearization::kInscribed);
  ASSERT_EQ(edges.rows(), 8);
  for (int k = 0; k < 8; ++k) {
    const Vec3 e = edges.row(k).transpose();
    const double fn = e.dot(f.normal());
    EXPECT_NEAR(fn, 1.0, 1e-15);  // unit normal force
    EXPECT_NEAR((e - fn * f.normal()).norm(), 0.7, 1e-15);  // |f_t| = μ f_n (eq. 1, equality)
  }
  // Edge 0 along t1, edge 2 along t2 (REFERENCES §1 placement).
  EXPECT_NEAR((edges.row(0).transpose() - (f.normal() + 0.7 * f.t1())).norm(), 0.0, 1e-15);
  EXPECT_NEAR((edges.row(2).transpose() - (f.normal() + 0.7 * f.t2())).norm(), 0.0, 1e-15);
}

TEST(FrictionCone, CircumscribedPolygonTouchesTheConeAtEdgeMidpoints) {
  const ContactFrame f = ContactFrame::from_normal(Vec3(0, 0, 1));
  const int m = 6;
  const PointMatrix edges = friction_cone_edges(f, 0.5, m, Linearization::kCircumscribed);
  for (int k = 0; k < m; ++k) {
    const Vec3 mid = 0.5 * (edges.row(k) + edges.row((k + 1) % m)).transpose();
    EXPECT_NEAR((mid - mid.dot(f.normal()) * f.normal()).norm(), 0.5, 1e-14);
  }
}

TEST(FrictionCone, ZeroFrictionReducesToTheNormal) {
  const ContactFrame f = ContactFrame::from_normal(Vec3(1, 1, 0));
  const PointMatrix edges = friction_cone_edges(f, 0.0, 5, Linearization::kInscribed);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR((edges.row(k).transpose() - f.normal()).norm(), 0.0, 1e-15);
  }
}

TEST(FrictionCone, RejectsBadInput) {
  const ContactFrame f = ContactFrame::from_normal(Vec3(0, 0, 1));
  EXPECT_THROW(friction_cone_edges(f, -0.1, 8, Linearization::kInscribed), InvalidInput);
  EXPECT_THROW(friction_cone_edges(f, std::nan(""), 8, Linearization::kInscribed), InvalidInput);
  EXPECT_THROW(friction_cone_edges(f, 0.5, 2, Linearization::kInscribed), InvalidInput);
}

}  // namespace
}  // namespace softgrasp
