// The nodal fields a pad contact solve keeps for the viewer (PadContactSolution::
// displacement_in_pad and traction): their shapes, conservation of the normal force, and their
// agreement with the solution's own contact points.

#include <gtest/gtest.h>

#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/grasp/pad_contact.hpp"

namespace softgrasp::grasp {
namespace {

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

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Vec3(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  X.translation() = Vec3(0.03, -0.01, 0.2);
  return X;
}

// The flat-location plane mapped into O by X_OP, `gap` away from the pad.
PadContactProblem plane_problem(const Eigen::Isometry3d& X_OP, double gap) {
  const fem::PadContactSite site = fem::pad_contact_site(coarse_pad(), fem::PadLocation::kFlat);
  PadContactProblem p;
  p.pad_to_object = X_OP;
  const Vec3 m_O = X_OP.linear() * site.plane.normal;
  p.surface = fem::RigidSurface::plane({X_OP * site.point - gap * m_O, m_O});
  p.contact_point = X_OP * site.point;
  p.normal_force = 5.0;
  p.friction_coefficient = 1.0;
  return p;
}

TEST(GraspPadContactFields, TractionSumsToTheNormalForceOnAPlane) {
  const fem::TetMesh& mesh = coarse_mesh();
  const PadContactSolution s = solve_pad_contact(mesh, plane_problem(some_pose(), 2e-4));
  ASSERT_TRUE(s.converged());
  ASSERT_EQ(s.traction.size(), mesh.num_nodes());
  ASSERT_EQ(s.displacement_in_pad.rows(), mesh.num_nodes());
  // Σλ_i = F is a constraint of the solve (eq. 9, solved exactly by the active set): round-off
  EXPECT_NEAR(s.traction.sum(), 5.0, 1e-9 * 5.0);
  // λ ≥ 0, and non-zero only at the patch's nodes
  std::vector<char> in_patch(static_cast<std::size_t>(mesh.num_nodes()), 0);
  for (int i : s.patch_in_pad.nodes) in_patch[static_cast<std::size_t>(i)] = 1;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    EXPECT_GE(s.traction(i), 0.0);
    if (!in_patch[static_cast<std::size_t>(i)]) {
      EXPECT_EQ(s.traction(i), 0.0) << "node " << i;
    }
  }
}

TEST(GraspPadContactFields, DisplacementHoldsTheCoreAndGivesTheContactPoints) {
  const fem::TetMesh& mesh = coarse_mesh();
  const PadContactSolution s = solve_pad_contact(mesh, plane_problem(some_pose(), 0.0));
  ASSERT_TRUE(s.converged());
  for (int i : mesh.fixed_nodes()) {
    EXPECT_EQ(s.displacement_in_pad.row(i).norm(), 0.0) << "fixed node " << i;
  }
  // the deformed contact nodes are X_i + u_i (the same sums: exact)
  for (std::size_t k = 0; k < s.patch_in_pad.nodes.size(); ++k) {
    const int i = s.patch_in_pad.nodes[k];
    const Vec3 x = mesh.nodes().row(i).transpose() + s.displacement_in_pad.row(i).transpose();
    EXPECT_EQ((x - s.contact_points_in_pad.row(static_cast<Eigen::Index>(k)).transpose()).norm(),
              0.0);
  }
  // the contact nodes moved back by the approach: u·d = −δ at every contact node of a plane
  // (g = 0 there, up to the solver's gap tolerance ~1e-10 of δ)
  const Vec3 d = s.approach_direction_in_pad;
  for (int i : s.patch_in_pad.nodes) {
    const Vec3 y = mesh.nodes().row(i).transpose() + s.displacement_in_pad.row(i).transpose();
    EXPECT_NEAR(d.dot(y - s.surface_in_pad.point) - s.approach, 0.0, 1e-9 * s.approach);
  }
}

TEST(GraspPadContactFields, EmptyWithoutConvergenceAndKeptOnReuse) {
  PadContactProblem p = plane_problem(some_pose(), 0.0);
  p.max_iterations = 1;
  const PadContactSolution failed = solve_pad_contact(coarse_mesh(), p);
  ASSERT_FALSE(failed.converged());
  EXPECT_EQ(failed.traction.size(), 0);
  EXPECT_EQ(failed.displacement_in_pad.rows(), 0);

  // the same pad-frame problem at another object pose: the nodal fields carry over unchanged
  const PadContactProblem a = plane_problem(some_pose(), 0.0);
  Eigen::Isometry3d other = Eigen::Isometry3d::Identity();
  other.translation() = Vec3(0.1, 0.0, 0.0);
  const PadContactProblem b = plane_problem(other * some_pose(), 0.0);
  const PadContactSolution s = solve_pad_contact(coarse_mesh(), a);
  const auto reused = reuse_pad_contact(coarse_mesh(), s, a, b);
  ASSERT_TRUE(reused.has_value());
  EXPECT_EQ(reused->traction, s.traction);
  EXPECT_EQ(reused->displacement_in_pad, s.displacement_in_pad);
}

}  // namespace
}  // namespace softgrasp::grasp
