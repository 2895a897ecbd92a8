#include "softgrasp/wrench/grasp_matrix.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace softgrasp {
namespace {

std::vector<Contact> opposing(ContactModel model, double r) {
  if (model == ContactModel::kPointWithFriction) {
    return {Contact::point_with_friction(Vec3(-r, 0, 0), Vec3(1, 0, 0), 0.5),
            Contact::point_with_friction(Vec3(r, 0, 0), Vec3(-1, 0, 0), 0.5)};
  }
  return {Contact::soft_finger(Vec3(-r, 0, 0), Vec3(1, 0, 0), 0.5, 0.001),
          Contact::soft_finger(Vec3(r, 0, 0), Vec3(-1, 0, 0), 0.5, 0.001)};
}

TEST(GraspMatrix, OpposingSoftFingersClosedForm) {
  // G Gᵀ = diag(2, 2, 2, 2, 2(r/ρ)², 2(r/ρ)²): forces 2I, torsion 2 e_x e_xᵀ, moments of the
  // tangential forces 2 (r/ρ)² about y and z; cross terms cancel by symmetry.
  const double r = 0.025;
  const auto at_r = compute_grasp_matrix_measures(opposing(ContactModel::kSoftFinger, r),
                                                  Vec3::Zero(), r);
  EXPECT_NEAR(at_r.sigma_min, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(at_r.isotropy, 1.0, 1e-12);
  const auto at_r3 = compute_grasp_matrix_measures(opposing(ContactModel::kSoftFinger, r),
                                                   Vec3::Zero(), r * std::sqrt(3.0));
  EXPECT_NEAR(at_r3.sigma_min, std::sqrt(2.0 / 3.0), 1e-12);
  EXPECT_NEAR(at_r3.sigma_max, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(at_r3.rank, 6);
}

TEST(GraspMatrix, OpposingPointContactsAreRankFive) {
  const auto m = compute_grasp_matrix_measures(opposing(ContactModel::kPointWithFriction, 0.02),
                                               Vec3::Zero(), 0.02);
  EXPECT_EQ(m.rank, 5);
  EXPECT_EQ(m.sigma_min, 0.0);
  EXPECT_EQ(m.isotropy, 0.0);
}

}  // namespace
}  // namespace softgrasp
