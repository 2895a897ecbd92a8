#include "softgrasp/grasp/pad_contact.hpp"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"

namespace softgrasp::grasp {
namespace {

using ::testing::HasSubstr;

fem::PadFingertipOptions coarse_pad() {
  fem::PadFingertipOptions o;
  o.elements_across_contact = 2.0;
  o.growth = 1.0;
  o.expected_force = 5.0;
  return o;
}

const fem::TetMesh& coarse_mesh() {
  static const fem::TetMesh mesh = fem::make_pad_fingertip(coarse_pad());
  return mesh;
}

// A rigid pose: rotation about a skew axis and a translation.
Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  X.translation() = Vec3(0.03, -0.01, 0.2);
  return X;
}

// The pad's flat-location plane mapped into O by X_OP.
PadContactProblem plane_problem(const Eigen::Isometry3d& X_OP, double gap) {
  const fem::PadContactSite site = fem::pad_contact_site(coarse_pad(), fem::PadLocation::kFlat);
  PadContactProblem p;
  p.pad_to_object = X_OP;
  const Vec3 m_O = X_OP.linear() * site.plane.normal;  // outward normal of the object face
  // the face as the object's surface in O, `gap` away from the pad (toward the object)
  p.surface = fem::RigidSurface::plane({X_OP * site.point - gap * m_O, m_O});
  p.contact_point = X_OP * site.point;
  p.normal_force = 5.0;
  p.friction_coefficient = 1.0;
  return p;
}

TEST(GraspPadContact, PlaneMatchesTheDirectSolveAndLiesOnTheFace) {
  // the same problem solved directly in the pad frame
  const fem::PadContactSite site = fem::pad_contact_site(coarse_pad(), fem::PadLocation::kFlat);
  fem::LinearContactSolver direct(coarse_mesh(), {0.8e6, 0.3});
  fem::PlaneContactOptions po;
  po.normal_force = 5.0;
  const fem::PlaneContactResult ref = direct.solve(site.plane, po);
  ASSERT_EQ(ref.status, fem::SolveStatus::kConverged);

  const Eigen::Isometry3d X_OP = some_pose();
  const PadContactSolution s = solve_pad_contact(coarse_mesh(), plane_problem(X_OP, 0.0));
  ASSERT_TRUE(s.converged());
  // the RigidSurface solve against a plane converges to the same exact complementarity
  // solution as the plane solve: agreement to the solvers' round-off (1e-9 relative)
  EXPECT_NEAR(s.e_z, ref.patch.e_z, 1e-9 * ref.patch.e_z);
  EXPECT_NEAR(s.max_torque, ref.patch.max_torque, 1e-9 * ref.patch.max_torque);
  // the plane through the analytic site point sits s ≈ µm off the nearest node: same total advance
  EXPECT_GT(s.touch_shift, 0.0);
  EXPECT_NEAR(s.approach + s.touch_shift, ref.approach, 1e-9 * ref.approach);
  // COP and every boundary vertex on the undisplaced face (m·(x − x₀) = 0), up to round-off
  // of coordinates of size 0.2 m (1e-12 m)
  const Vec3 m_O = X_OP.linear() * site.plane.normal;
  const Vec3 x0 = X_OP * site.point;
  EXPECT_NEAR(m_O.dot(s.pressure_center - x0), 0.0, 1e-12);
  ASSERT_GE(s.boundary.rows(), 3);
  for (Eigen::Index i = 0; i < s.boundary.rows(); ++i) {
    EXPECT_NEAR(m_O.dot(s.boundary.row(i).transpose() - x0), 0.0, 1e-12);
  }
  // the normal points into the object: −m
  EXPECT_NEAR((s.normal + m_O).norm(), 0.0, 1e-12);
  // the COP maps like a point: X_OP · COP_pad shifted back by δ along −m
  const Vec3 expected = X_OP * ref.patch.pressure_center - ref.approach * m_O;
  EXPECT_NEAR((s.pressure_center - expected).norm(), 0.0, 1e-9);
}

TEST(GraspPadContact, InitialGapOrOverlapIsRemoved) {
  const Eigen::Isometry3d X_OP = some_pose();
  const PadContactSolution touching = solve_pad_contact(coarse_mesh(), plane_problem(X_OP, 0.0));
  for (double gap : {1e-3, -2e-4}) {
    const PadContactSolution s = solve_pad_contact(coarse_mesh(), plane_problem(X_OP, gap));
    ASSERT_TRUE(s.converged()) << gap;
    // the same physical contact, the face moved by `gap`: e_z identical, COP moved along m
    EXPECT_NEAR(s.e_z, touching.e_z, 1e-9 * touching.e_z) << gap;
    EXPECT_NEAR((s.pressure_center - touching.pressure_center + gap * -touching.normal).norm(),
                0.0, 1e-9)
        << gap;
  }
}

TEST(GraspPadContact, SphereSurfacePatchLiesOnTheSphere) {
  const fem::PadContactSite site = fem::pad_contact_site(coarse_pad(), fem::PadLocation::kFlat);
  const Eigen::Isometry3d X_OP = some_pose();
  PadContactProblem p = plane_problem(X_OP, 0.0);
  const double R = 0.03;
  const Vec3 m_O = X_OP.linear() * site.plane.normal;
  const Vec3 centre = X_OP * site.point - R * m_O;
  p.surface = fem::RigidSurface::sphere(centre, R);
  const PadContactSolution s = solve_pad_contact(coarse_mesh(), p);
  ASSERT_TRUE(s.converged());
  // on the sphere: the solver's geometry tolerance (1e-10 of δ) and round-off
  EXPECT_NEAR((s.pressure_center - centre).norm(), R, 1e-9);
  for (Eigen::Index i = 0; i < s.contact_points.rows(); ++i) {
    EXPECT_NEAR((s.contact_points.row(i).transpose() - centre).norm(), R, 1e-8);
  }
  EXPECT_NEAR((s.normal - (centre - s.pressure_center).normalized()).norm(), 0.0, 1e-9);
  // a convex rigid body concentrates the load: smaller patch than the plane at the same force
  const PadContactSolution flat = solve_pad_contact(coarse_mesh(), plane_problem(X_OP, 0.0));
  EXPECT_LT(s.contact_radius, flat.contact_radius);
}

TEST(GraspPadContact, FiniteAreaReducesToSoftFingerAsThePatchShrinks) {
  // finite-area contacts whose boundary is scaled toward the COP by s: the boundary normal
  // forces add wrenches within O(s) of the SFC's own normal force, so epsilon → the SFC value
  const PadContactSolution s = solve_pad_contact(coarse_mesh(), plane_problem(some_pose(), 0.0));
  ASSERT_TRUE(s.converged());
  const Vec3 cop = s.pressure_center;
  // a pinch of a 40 mm thick object: the opposing contact is the translate by L n, pushing −n
  const double L = 0.04;
  const Vec3 centre = cop + 0.5 * L * s.normal;
  auto opposing = [&](const Contact& c, const PointMatrix& boundary) {
    PointMatrix moved = boundary;
    moved.rowwise() += L * s.normal.transpose();
    if (c.model() == ContactModel::kFiniteArea) {
      return Contact::finite_area(cop + L * s.normal, -s.normal, c.mu(), c.e_z(), moved);
    }
    return Contact::soft_finger(cop + L * s.normal, -s.normal, c.mu(), c.e_z());
  };
  const Contact sfc = s.soft_finger_contact();
  QualityOptions q;
  q.epsilon_bounds = false;
  q.compute_volumes = false;
  const double rho = 0.05;
  const double eps_sfc =
      compute_grasp_quality(Grasp({sfc, opposing(sfc, {})}, centre, rho), q).l1.epsilon.epsilon;
  ASSERT_GT(eps_sfc, 0.0);
  double previous_gap = std::numeric_limits<double>::infinity();
  for (double scale : {1.0, 0.1, 0.01}) {
    PointMatrix boundary = s.boundary;
    for (Eigen::Index i = 0; i < boundary.rows(); ++i) {
      boundary.row(i) = (cop + scale * (boundary.row(i).transpose() - cop)).transpose();
    }
    const Contact fa = Contact::finite_area(cop, s.normal, s.friction_coefficient, s.e_z, boundary);
    const double eps =
        compute_grasp_quality(Grasp({fa, opposing(fa, boundary)}, centre, rho), q)
            .l1.epsilon.epsilon;
    const double gap = std::abs(eps - eps_sfc);
    EXPECT_LT(gap, previous_gap + 1e-15) << scale;
    previous_gap = gap;
  }
  // at s = 0.01 the boundary is ~0.05 mm across: within 1e-3 relative of the SFC value
  EXPECT_LT(previous_gap, 1e-3 * eps_sfc);
}

TEST(GraspPadContact, RejectsBadInput) {
  PadContactProblem p = plane_problem(some_pose(), 0.0);
  p.normal_force = -1.0;
  EXPECT_THAT([&] { solve_pad_contact(coarse_mesh(), p); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("normal_force")));
  p = plane_problem(some_pose(), 0.0);
  p.friction_coefficient = std::nan("");
  EXPECT_THROW(solve_pad_contact(coarse_mesh(), p), InvalidInput);
  p = plane_problem(some_pose(), 0.0);
  p.surface = fem::RigidSurface::sphere(Vec3::Zero(), 0.01);
  p.model = fem::MaterialModel::kNeoHookean;
  EXPECT_THAT([&] { solve_pad_contact(coarse_mesh(), p); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("needs the linear material")));
  p = plane_problem(some_pose(), 0.0);
  p.max_iterations = 0;
  EXPECT_THROW(solve_pad_contact(coarse_mesh(), p), InvalidInput);
}

TEST(GraspPadContact, NonConvergenceIsAStatusNotANumber) {
  PadContactProblem p = plane_problem(some_pose(), 0.0);
  p.max_iterations = 1;
  const PadContactSolution s = solve_pad_contact(coarse_mesh(), p);
  EXPECT_FALSE(s.converged());
  EXPECT_EQ(s.e_z, 0.0);
  EXPECT_THAT([&] { (void)s.finite_area_contact(); },
              ::testing::ThrowsMessage<InvalidInput>(HasSubstr("did not converge")));
}

}  // namespace
}  // namespace softgrasp::grasp
