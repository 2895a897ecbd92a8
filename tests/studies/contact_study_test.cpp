#include "softgrasp/studies/contact_study.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/studies/hertz_reference.hpp"
#include "softgrasp/studies/mujoco_export.hpp"
#include "softgrasp/studies/study_input_error.hpp"

namespace softgrasp::studies {
namespace {

// The Hertz case of docs/fem.md's validation table (as tests/cli/contact_command_test.cpp): R =
// 10 mm, E = 1 MPa, ν = 0.3, μ = 0.5; a 0.23 mm contact-zone size puts ≈ 3 longest tet edges
// across a at F = 0.05 N (4.4k nodes).
constexpr double kRadius = 0.01;
constexpr double kYoungs = 1e6;
constexpr double kPoisson = 0.3;
constexpr double kMu = 0.5;

ContactStudyRequest sphere_request(std::vector<double> forces) {
  ContactStudyRequest r;
  r.finger.kind = FingerKind::kSphere;
  r.finger.radius = kRadius;
  r.material = {kYoungs, kPoisson};
  r.mu = kMu;
  r.resolution = 0.00023;
  r.forces = std::move(forces);
  return r;
}

// Tolerances as the CLI test's (same mesh): the contact radius ≈ 2.4 % and τ_max ≈ 1.8 % below
// Hertz on this mesh (docs/fem.md: −1.3 % at fine meshes, the patch edge inside the elements);
// 5 % still catches node counting (±15 %) or a wrong E* (3 % in a at ν = 0.3).
TEST(ContactStudy, SphereOnPlaneMatchesHertz) {
  int model_calls = 0, sample_calls = 0;
  const ContactStudy s = run_contact_study(
      sphere_request({0.05}), [&](const ContactStudyProgress& p) {
        ASSERT_NE(p.finger, nullptr);
        (p.sample_done ? sample_calls : model_calls)++;
        EXPECT_EQ(p.sample_count, 1u);
      });
  EXPECT_EQ(model_calls, 1);
  EXPECT_EQ(sample_calls, 1);
  ASSERT_TRUE(s.converged()) << s.failure->message;
  ASSERT_EQ(s.samples.size(), 1u);
  const ContactStudySample& x = s.samples[0];
  const fem::HertzContact h = fem::hertz_sphere_on_plane(kRadius, kYoungs, kPoisson, 0.05);
  EXPECT_NEAR(x.result.patch.contact_radius / h.contact_radius, 1.0, 0.05);
  EXPECT_NEAR(x.result.patch.max_torque / (kMu * h.max_torque_per_mu), 1.0, 0.05);
  EXPECT_EQ(x.force, 0.05);
  // the Hertz reference is Hertz's, in plain numbers
  ASSERT_TRUE(x.hertz.has_value());
  EXPECT_FALSE(x.hertz->elliptical);
  EXPECT_EQ(x.hertz->radius, kRadius);
  EXPECT_NEAR(x.hertz->contact_radius, h.contact_radius, 1e-15);
  EXPECT_NEAR(x.hertz->max_torque, kMu * h.max_torque_per_mu, 1e-15);
  // the model: a hemisphere on the plane z = −R, linear solver, one sample, no fits
  EXPECT_EQ(s.finger.description, "hemisphere R = 10 mm, flat face fixed");
  EXPECT_EQ(s.finger.hertz_radius, kRadius);
  EXPECT_NEAR(*s.finger.expected_contact_radius, h.contact_radius, 1e-15);
  EXPECT_EQ(s.plane.point.z(), -kRadius);
  EXPECT_EQ(s.rigid_body.shape, fem::RigidSurfaceShape::kPlane);
  EXPECT_EQ(s.solver, "linear condensed active set");
  ASSERT_NE(s.mesh, nullptr);
  EXPECT_GT(s.mesh->num_nodes(), 1000);
  EXPECT_EQ(s.fits.reason, "a single force: no power-law fit");
  EXPECT_FALSE(s.fits.radius.has_value());
  EXPECT_FALSE(s.mujoco.has_value());
}

// A prescribed approach gives back the force that produced it (1 %: the mesh is graded for
// Hertz's force at that approach, not exactly the same mesh), and the study's force is Σλ.
TEST(ContactStudy, PrescribedApproachRoundTrip) {
  const ContactStudy by_force = run_contact_study(sphere_request({0.05}));
  ASSERT_TRUE(by_force.converged());
  const double delta = by_force.samples[0].result.approach;
  ContactStudyRequest r = sphere_request({});
  r.approach = delta;
  const ContactStudy by_approach = run_contact_study(r);
  ASSERT_TRUE(by_approach.converged());
  ASSERT_EQ(by_approach.samples.size(), 1u);
  const ContactStudySample& x = by_approach.samples[0];
  EXPECT_DOUBLE_EQ(x.result.approach, delta);
  EXPECT_EQ(x.force, x.result.patch.normal_force);
  EXPECT_NEAR(x.force, 0.05, 0.01 * 0.05);
  EXPECT_NEAR(x.result.patch.contact_radius, by_force.samples[0].result.patch.contact_radius,
              0.01 * by_force.samples[0].result.patch.contact_radius);
  // the grading force is Hertz's at δ
  const double f_hertz =
      hertz_force_at_approach(kRadius, fem::ElasticMaterial{kYoungs, kPoisson}, delta);
  EXPECT_NEAR(*by_approach.finger.expected_contact_radius,
              fem::hertz_sphere_on_plane(kRadius, kYoungs, kPoisson, f_hertz).contact_radius,
              1e-15);
}

// A two-force sweep with the MuJoCo export at a force between them: μ_t by hand, and fits.
TEST(ContactStudy, TwoPointSweepMujocoInterpolationByHand) {
  ContactStudyRequest r = sphere_request({0.03, 0.05});
  r.mujoco_force = 0.035;
  const ContactStudy s = run_contact_study(r);
  ASSERT_TRUE(s.converged());
  ASSERT_EQ(s.samples.size(), 2u);
  const double m0 = s.samples[0].result.patch.torsional_friction;
  const double m1 = s.samples[1].result.patch.torsional_friction;
  const double t = (0.035 - 0.03) / (0.05 - 0.03);
  ASSERT_TRUE(s.mujoco.has_value());
  EXPECT_NEAR(s.mujoco->torsional_friction, (1.0 - t) * m0 + t * m1, 1e-15);
  EXPECT_EQ(s.mujoco->normal_force, 0.035);
  EXPECT_EQ(s.mujoco->snippet, mujoco_snippet(kMu, s.mujoco->torsional_friction));
  ASSERT_TRUE(s.fits.radius.has_value());
  ASSERT_TRUE(s.fits.torque.has_value());
  EXPECT_TRUE(s.fits.reason.empty());
  // two points: the exponent is the log slope between them
  const double slope = std::log(s.samples[1].result.patch.contact_radius /
                                s.samples[0].result.patch.contact_radius) /
                       std::log(0.05 / 0.03);
  EXPECT_NEAR(s.fits.radius->exponent, slope, 1e-12);
  EXPECT_NEAR(s.fits.radius->exponent, 1.0 / 3.0, 0.05);
}

TEST(MujocoExport, InterpolationAndSnippet) {
  EXPECT_EQ(interpolate_torsional_friction({1.0, 2.0}, {0.001, 0.003}, 2.0), 0.003);
  EXPECT_DOUBLE_EQ(interpolate_torsional_friction({1.0, 2.0}, {0.001, 0.003}, 1.25), 0.0015);
  EXPECT_THROW(interpolate_torsional_friction({1.0, 2.0}, {0.001, 0.003}, 2.5), InvalidInput);
  EXPECT_THROW(interpolate_torsional_friction({1.0, 2.0}, {0.001}, 1.5), InvalidInput);
  EXPECT_EQ(mujoco_snippet(1.0, 0.00123456789), "<geom condim=\"4\" friction=\"1 0.00123457 0.0001\"/>");
}

// REFERENCES §3: 1/R = 1/R1 + 1/R2 for a ball; √(R1 R') with 1/R' = 1/R1 + 1/Rc for a cylinder.
TEST(HertzReference, TwoBodyRadiusAndApproachForce) {
  EXPECT_EQ(two_body_radius(0.01, fem::RigidSurfaceShape::kPlane, 0.0), 0.01);
  EXPECT_NEAR(two_body_radius(0.01, fem::RigidSurfaceShape::kSphere, 0.01), 0.005, 1e-17);
  EXPECT_NEAR(two_body_radius(0.01, fem::RigidSurfaceShape::kCylinder, 0.01),
              std::sqrt(0.01 * 0.005), 1e-17);
  // Hertz's F(δ) inverts its δ(F)
  const fem::HertzContact h = fem::hertz_sphere_on_plane(0.01, 1e6, 0.3, 0.05);
  EXPECT_NEAR(hertz_force_at_approach(0.01, {1e6, 0.3}, h.approach), 0.05, 1e-12);
  const HertzReference e =
      compute_hertz_reference(0.01, fem::RigidSurfaceShape::kCylinder, 0.01, {1e6, 0.3}, 0.5, 0.05);
  EXPECT_TRUE(e.elliptical);
  EXPECT_EQ(e.radius_across_axis, 1.0 / (1.0 / 0.01 + 1.0 / 0.01));
  EXPECT_NEAR(e.contact_radius, std::sqrt(e.semi_axis_1 * e.semi_axis_2), 1e-18);
}

// The Hertz helpers refuse what would give NaN or a silently wrong radius.
TEST(HertzReference, RejectsRadiiMuAndApproachOutOfRange) {
  const fem::ElasticMaterial m{1e6, 0.3};
  EXPECT_THROW(two_body_radius(-0.01, fem::RigidSurfaceShape::kPlane, 0.0), InvalidInput);
  EXPECT_THROW(two_body_radius(0.01, fem::RigidSurfaceShape::kSphere, -0.02), InvalidInput);
  EXPECT_THROW(two_body_radius(0.01, fem::RigidSurfaceShape::kCylinder, 0.0), InvalidInput);
  EXPECT_THROW(hertz_force_at_approach(0.01, m, -1e-4), InvalidInput);
  EXPECT_THROW(hertz_force_at_approach(0.0, m, 1e-4), InvalidInput);
  EXPECT_THROW(hertz_force_at_approach(0.01, {1e6, 0.5}, 1e-4), InvalidInput);
  EXPECT_THROW(compute_hertz_reference(0.01, fem::RigidSurfaceShape::kPlane, 0.0, m, -0.5, 1.0),
               InvalidInput);
  EXPECT_THROW(
      compute_hertz_reference(0.01, fem::RigidSurfaceShape::kCylinder, -0.02, m, 0.5, 1.0),
      InvalidInput);
  EXPECT_EQ(hertz_force_at_approach(0.01, m, 0.0), 0.0);  // δ = 0: no force (F ∝ δ^{3/2})
}

// Why a fit is missing: every reason is kept (a zero radius and μ = 0 together, a zero torque).
TEST(ContactStudy, SweepFitReasonsAreAllKept) {
  std::vector<ContactStudySample> samples(2);
  samples[0].force = 1.0;
  samples[1].force = 2.0;
  samples[0].result.patch.contact_radius = 0.0;  // no contact at the first force
  samples[1].result.patch.contact_radius = 1e-3;
  samples[0].result.patch.max_torque = 0.0;
  samples[1].result.patch.max_torque = 1e-4;
  SweepFits f = fit_sweep(samples, 0.0);
  EXPECT_FALSE(f.radius);
  EXPECT_FALSE(f.torque);
  EXPECT_EQ(f.reason, "a zero contact radius: no power-law fit; mu = 0: no torque fit");
  f = fit_sweep(samples, 1.0);
  EXPECT_EQ(f.reason, "a zero contact radius: no power-law fit; a zero max torque: no torque fit");
  samples[0].result.patch.contact_radius = 5e-4;
  samples[0].result.patch.max_torque = 2.5e-5;
  f = fit_sweep(samples, 1.0);
  ASSERT_TRUE(f.radius && f.torque);
  EXPECT_EQ(f.reason, "");
  // a = c N^γ through (1, 0.5 mm) and (2, 1 mm): γ = 1; τ: (1, 2.5e-5), (2, 1e-4): exponent 2
  EXPECT_NEAR(f.radius->exponent, 1.0, 1e-12);
  EXPECT_NEAR(f.torque->exponent, 2.0, 1e-12);
}

// Every rejection path of validate names its field, and run_contact_study validates first.
TEST(ContactStudy, RejectsInvalidRequests) {
  struct Case {
    std::function<void(ContactStudyRequest&)> edit;
    std::string message;
  };
  const std::vector<Case> cases = {
      {[](auto& r) { r.finger.radius = -1.0; }, "finger.radius: must be > 0 (m), got -1"},
      // the fits and the MuJoCo interpolation need distinct forces in order
      {[](auto& r) { r.forces = {0.05, 0.05}; },
       "forces: must be strictly increasing (N), got 0.05 after 0.05"},
      {[](auto& r) { r.forces = {0.05, 0.03}; },
       "forces: must be strictly increasing (N), got 0.03 after 0.05"},
      {[](auto& r) { r.finger.kind = FingerKind::kMeshFile; },
       "finger.file: must name a mesh file (.msh) or a closed surface (.stl, .obj, .ply), got an "
       "empty name"},
      {[](auto& r) { r.finger.core_file = "core.stl"; },
       "finger.core_file: only used with a surface file finger, got \"core.stl\""},
      {[](auto& r) { r.finger.fixed_plane = fem::FixedPlane{}; },
       "finger.fixed_plane: only used with a surface file finger"},
      {[](auto& r) {
         r.finger.kind = FingerKind::kSurfaceFile;
         r.finger.file = "outer.stl";
         r.finger.core_file = "core.stl";
         r.finger.fixed_plane = fem::FixedPlane{};
       },
       "finger.fixed_plane: give either core_file or fixed_plane, not both, got core_file "
       "\"core.stl\""},
      {[](auto& r) {
         r.finger.kind = FingerKind::kSurfaceFile;
         r.finger.file = "outer.stl";
       },
       "finger.core_file: required with a surface file finger \"outer.stl\" (the inner surface "
       "whose nodes are fixed), or fixed_plane"},
      {[](auto& r) {
         r.finger.kind = FingerKind::kSurfaceFile;
         r.finger.file = "outer.stl";
         r.finger.fixed_plane = fem::FixedPlane{Vec3::Zero(), Vec3::Zero(), 0.0};
       },
       "finger.fixed_plane: needs a finite point and a finite non-zero normal, got point (0, 0, "
       "0) normal (0, 0, 0)"},
      {[](auto& r) {
         r.finger.kind = FingerKind::kSurfaceFile;
         r.finger.file = "outer.stl";
         r.finger.fixed_plane = fem::FixedPlane{Vec3::Zero(), Vec3::UnitZ(), -1.0};
       },
       "finger.fixed_plane: the tolerance must be >= 0 (m), got -1"},
      {[](auto& r) {
         r.finger.kind = FingerKind::kMeshFile;
         r.finger.file = "finger.msh";
         r.finger.plane_normal = Vec3(0.0, 0.0, 2.0);
       },
       "finger.plane_normal: must be a unit vector, got (0, 0, 2)"},
      {[](auto& r) { r.rigid_body.shape = fem::RigidSurfaceShape::kSphere; },
       "rigid_body.radius: must be > 0 (m), got 0"},
      {[](auto& r) {
         r.rigid_body = {fem::RigidSurfaceShape::kSphere, 0.01, Vec3::UnitX()};
       },
       "rigid_body.axis: must be a finite non-zero vector of a cylinder, got (1, 0, 0)"},
      {[](auto& r) { r.material.poissons_ratio = 0.5; }, "material/poissons_ratio: must be in"},
      {[](auto& r) { r.mu = -0.1; }, "mu: must be >= 0, got -0.1"},
      {[](auto& r) { r.forces = {}; }, "forces: must hold at least one force (N), got none"},
      {[](auto& r) { r.forces = {0.05, 0.0}; }, "forces: must be > 0 (N), got 0"},
      {[](auto& r) { r.approach = -1e-4; }, "approach: must be > 0 (m), got -0.0001"},
      {[](auto& r) {
         r.finger.kind = FingerKind::kMeshFile;
         r.finger.file = "finger.msh";
       },
       "resolution: not used with a mesh file (its elements are given), got 0.00023"},
      {[](auto& r) { r.resolution = 0.0; }, "resolution: must be > 0 (m), got 0"},
      {[](auto& r) { r.resolution = 0.02; },
       "resolution: must be <= finger.radius 0.01 (m), got 0.02"},
      {[](auto& r) { r.max_iterations = -1; },
       "max_iterations: must be >= 0 (0: the default), got -1"},
      {[](auto& r) { r.load_steps = 0; }, "load_steps: must be >= 1, got 0"},
      {[](auto& r) { r.smoothing = 0.2; }, "smoothing: must be in (0, 0.1], got 0.2"},
      {[](auto& r) {
         r.coupled_friction = true;
         r.rigid_body = {fem::RigidSurfaceShape::kSphere, 0.01, std::nullopt};
         r.method = fem::ContactMethod::kSmoothed;
       },
       "coupled_friction: with a curved rigid body takes ContactMethod kActiveSet (the "
       "friction-coupled curved solve), got kSmoothed"},
      {[](auto& r) {
         r.approach = 1e-4;
         r.coupled_friction = true;
       },
       "coupled_friction: takes forces, not a prescribed approach"},
      {[](auto& r) {
         r.approach = 1e-4;
         r.limit_surface = true;
       },
       "limit_surface: takes forces, not a prescribed approach"},
      {[](auto& r) {
         r.approach = 1e-4;
         r.mujoco_force = 0.05;
       },
       "mujoco_force: takes forces, not a prescribed approach"},
      {[](auto& r) { r.mujoco_force = 0.06; },
       "mujoco_force: must lie within the solved forces [0.05, 0.05] (N), got 0.06"},
  };
  for (const Case& c : cases) {
    ContactStudyRequest r = sphere_request({0.05});
    c.edit(r);
    try {
      run_contact_study(r);
      ADD_FAILURE() << "accepted: " << c.message;
    } catch (const InvalidInput& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.message, 0), 0u)
          << "got: " << e.what() << "\nwanted: " << c.message;
    }
  }
  // the field is kept apart for front ends
  ContactStudyRequest r = sphere_request({0.05});
  r.mu = -1.0;
  try {
    validate(r);
    ADD_FAILURE() << "accepted mu = -1";
  } catch (const StudyInputError& e) {
    EXPECT_EQ(e.field(), "mu");
    EXPECT_EQ(e.detail(), "must be >= 0, got -1");
  }
}

// Errors of model building: a contact zone resolved too finely, unreadable files, a cylinder
// axis along the contact normal; each names its field.
TEST(ContactStudy, RejectsModelsThatCannotBeBuilt) {
  const auto field_of = [](const ContactStudyRequest& r) -> std::string {
    try {
      run_contact_study(r);
    } catch (const StudyInputError& e) {
      return e.field() + ": " + e.detail();
    }
    return "accepted";
  };
  ContactStudyRequest fine = sphere_request({0.05});
  fine.resolution = 1e-6;
  EXPECT_EQ(field_of(fine).rfind("resolution: too fine: ", 0), 0u) << field_of(fine);
  ContactStudyRequest missing = sphere_request({0.05});
  missing.finger.kind = FingerKind::kMeshFile;
  missing.finger.file = "/nonexistent/finger.msh";
  missing.resolution.reset();
  EXPECT_EQ(field_of(missing).rfind("finger.file: ", 0), 0u) << field_of(missing);
  ContactStudyRequest surface = missing;
  surface.finger.kind = FingerKind::kSurfaceFile;
  surface.finger.file = "/nonexistent/outer.stl";
  surface.finger.core_file = "/nonexistent/core.stl";
  EXPECT_EQ(field_of(surface).rfind("finger.file: ", 0), 0u) << field_of(surface);
  ContactStudyRequest axis = sphere_request({0.05});
  axis.rigid_body = {fem::RigidSurfaceShape::kCylinder, 0.01, Vec3::UnitZ()};
  EXPECT_EQ(field_of(axis),
            "rigid_body.axis: the cylinder axis must not be along the contact normal (0, 0, 1)");
}

// Non-convergence is a status naming the force, never an exception (1 iteration cannot settle
// the active set of a fine mesh; as the CLI's exit-3 test).
TEST(ContactStudy, NonConvergenceIsAStatus) {
  ContactStudyRequest r;
  r.forces = {0.05};
  r.resolution = 0.0005;
  r.max_iterations = 1;
  const ContactStudy s = run_contact_study(r);
  EXPECT_FALSE(s.converged());
  EXPECT_EQ(s.status, ContactStudyStatus::kContactNotConverged);
  ASSERT_TRUE(s.failure.has_value());
  EXPECT_EQ(s.failure->force, 0.05);
  EXPECT_EQ(s.failure->solve_status, fem::SolveStatus::kMaxIterations);
  EXPECT_EQ(s.failure->iterations, 1);
  EXPECT_EQ(s.failure->message.rfind("solver did not converge at F = 0.05 N: status ", 0), 0u)
      << s.failure->message;
  EXPECT_TRUE(s.samples.empty());
  EXPECT_NE(s.mesh, nullptr);
  EXPECT_EQ(std::string(to_string(s.status)), "contact_not_converged");
}

}  // namespace
}  // namespace softgrasp::studies
