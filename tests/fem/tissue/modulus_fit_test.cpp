// One-modulus fit of contact area against force (modulus_fit.hpp): on Hertz's closed form, where
// the answer is known exactly, and on synthetic data of the FEM press experiment itself.
#include "softgrasp/fem/tissue/modulus_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "softgrasp/fem/tissue/tissue_press.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kNu = 0.49;
constexpr double kRadius = 0.01;

std::vector<double> hertz_areas(double modulus, const std::vector<double>& forces) {
  std::vector<double> a;
  for (double f : forces) {
    const double r = hertz_sphere_on_plane(kRadius, modulus, kNu, f).contact_radius;
    a.push_back(std::numbers::pi * r * r);
  }
  return a;
}

ContactAreaData hertz_data(double modulus) {
  ContactAreaData d;
  d.forces = {0.25, 0.5, 1.0, 2.0, 5.0};
  d.areas = hertz_areas(modulus, d.forces);
  return d;
}

TEST(FemModulusFit, RecoversTheHertzModulusInsideAndOutsideTheBracket) {
  // A ∝ E^(−2/3): S(ln E) is a parabola with its minimum 0 at the true E; tolerance 1e-5
  // on the bracket gives E to ~1e-5
  ModulusFitOptions o;
  o.tolerance = 1e-5;
  o.max_evaluations = 80;
  for (double e : {0.12e6, 0.5e6, 0.02e6}) {
    SCOPED_TRACE(e);
    const ModulusFitResult r = fit_modulus(hertz_areas, hertz_data(e), o);
    EXPECT_EQ(r.status, ModulusFitStatus::kConverged) << r.message;
    EXPECT_NEAR(r.modulus / e, 1.0, 2e-5);
    EXPECT_LT(r.max_relative_residual, 2e-5);
    EXPECT_TRUE(r.within_goal);
    EXPECT_EQ(r.relative_residuals.size(), 5u);
    EXPECT_EQ(r.history.size(), static_cast<std::size_t>(r.evaluations));
  }
  EXPECT_STREQ(to_string(ModulusFitStatus::kConverged), "converged");
  EXPECT_STREQ(to_string(ModulusFitStatus::kAtLimit), "at_limit");
  EXPECT_STREQ(to_string(ModulusFitStatus::kMaxEvaluations), "max_evaluations");
  EXPECT_STREQ(to_string(ModulusFitStatus::kModelFailed), "model_failed");
}

TEST(FemModulusFit, ReportsResidualsHonestlyWhenTheModelCannotFit) {
  // one point 60 % too large: the least-squares E balances the log errors; the best a single
  // E can do leaves that point ≥ 25 % off (its log error 0.47 shared over 5 points: 0.38)
  ContactAreaData d = hertz_data(0.1e6);
  d.areas[2] *= 1.6;
  const ModulusFitResult r = fit_modulus(hertz_areas, d);
  EXPECT_EQ(r.status, ModulusFitStatus::kConverged);
  EXPECT_FALSE(r.within_goal);
  EXPECT_GT(r.max_relative_residual, 0.25);
  EXPECT_LT(r.relative_residuals[2], -0.25);
  // the least-squares condition: Σ ln(A_model/A_k) = 0 (S'(ln E) ∝ Σ residuals); to the bracket
  double sum = 0.0;
  for (double x : r.relative_residuals) sum += std::log1p(x);
  EXPECT_NEAR(sum, 0.0, 1e-2);
}

TEST(FemModulusFit, LimitsBudgetAndFailures) {
  ModulusFitOptions o;
  o.max_modulus = 1e6;
  EXPECT_EQ(fit_modulus(hertz_areas, hertz_data(5e6), o).status, ModulusFitStatus::kAtLimit);
  o = {};
  o.max_evaluations = 4;
  EXPECT_EQ(fit_modulus(hertz_areas, hertz_data(0.1e6), o).status,
            ModulusFitStatus::kMaxEvaluations);
  const auto failing = [](double, const std::vector<double>& f) {
    return std::vector<double>(f.size(), std::numeric_limits<double>::quiet_NaN());
  };
  const ModulusFitResult r = fit_modulus(failing, hertz_data(0.1e6));
  EXPECT_EQ(r.status, ModulusFitStatus::kModelFailed);
  EXPECT_TRUE(r.model_areas.empty());
}

TEST(FemModulusFit, Rejections) {
  using testing::expect_invalid;
  const ContactAreaData good = hertz_data(0.1e6);
  expect_invalid([] { fit_modulus(hertz_areas, {}); }, {"no points"});
  expect_invalid([] { fit_modulus(hertz_areas, {{1.0, 2.0}, {1e-5}}); }, {"2 forces but 1 areas"});
  expect_invalid([] { fit_modulus(hertz_areas, {{-1.0}, {1e-5}}); }, {"data.forces[0]", "-1"});
  expect_invalid([] { fit_modulus(hertz_areas, {{1.0}, {0.0}}); }, {"data.areas[0]", "0"});
  ModulusFitOptions o;
  o.lower = 0.3e6;
  expect_invalid([&] { fit_modulus(hertz_areas, good, o); }, {"lower must be < upper"});
  o = {};
  o.tolerance = 0.0;
  expect_invalid([&] { fit_modulus(hertz_areas, good, o); }, {"tolerance"});
  o = {};
  o.min_modulus = 0.1e6;
  expect_invalid([&] { fit_modulus(hertz_areas, good, o); }, {"min_modulus"});
  o = {};
  o.max_evaluations = 2;
  expect_invalid([&] { fit_modulus(hertz_areas, good, o); }, {"max_evaluations", "2"});
}

// The fitter on data made by the FEM press experiment at a known modulus (issue 7 item 4's
// self-test): a coarse ν = 0.49 hemisphere, ANP neo-Hookean; one force per evaluation keeps
// the test fast (each evaluation is a press sweep of the data's forces).
TEST(FemModulusFit, RecoversTheModulusOfSyntheticPressData) {
  SphereFingertipOptions so;
  so.radius = kRadius;
  so.contact_radius = 1.5e-3;
  so.elements_across_contact = 1.5;
  so.growth = 1.0;
  const TetMesh mesh = make_sphere_fingertip(so);
  const double e_true = 0.1e6;
  auto model = [&mesh](double modulus, const std::vector<double>& forces) {
    TissuePressOptions o;
    o.forces = forces;
    o.material = {modulus, kNu};
    std::vector<double> a;
    for (const TissuePressPoint& p :
         press_tissue(mesh, Vec3(0, 0, -kRadius), -Vec3::UnitZ(), o).points) {
      a.push_back(p.status == SolveStatus::kConverged ? p.contact_area
                                                      : std::numeric_limits<double>::quiet_NaN());
    }
    return a;
  };
  ContactAreaData d;
  d.forces = {0.02};
  d.areas = model(e_true, d.forces);
  ModulusFitOptions o;
  o.tolerance = 5e-3;
  const ModulusFitResult r = fit_modulus(model, d, o);
  std::printf("%ld nodes: E = %.6g Pa after %d evaluations (true %.6g), max residual %.2e\n",
              static_cast<long>(mesh.num_nodes()), r.modulus, r.evaluations, e_true,
              r.max_relative_residual);
  EXPECT_EQ(r.status, ModulusFitStatus::kConverged) << r.message;
  // S has its minimum 0 at e_true; the 5e-3 bracket and the area's kinks where nodes enter the
  // patch leave E within 1 % (the target)
  EXPECT_NEAR(r.modulus / e_true, 1.0, 0.01);
  EXPECT_LT(r.max_relative_residual, 0.01);
}

}  // namespace
}  // namespace softgrasp::fem
