#include "softgrasp/fem/fingertip/pad_fingertip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

constexpr PadLocation kLocations[] = {PadLocation::kFlat, PadLocation::kIntermediate,
                                      PadLocation::kRound};

double ellipsoid(const Vec3& x, double a, double b, double c) {
  return std::pow(x.x() / a, 2) + std::pow(x.y() / b, 2) + std::pow(x.z() / c, 2);
}

TEST(FemPadFingertip, SitesHaveTheDocumentedCurvatures) {
  const PadFingertipOptions o;
  const PadContactSite flat = pad_contact_site(o, PadLocation::kFlat);
  const PadContactSite mid = pad_contact_site(o, PadLocation::kIntermediate);
  const PadContactSite round = pad_contact_site(o, PadLocation::kRound);
  // flat: the pole of the C axis, radii A²/C and B²/C
  EXPECT_NEAR(flat.radius_along, 0.024 * 0.024 / 0.008, 1e-12);
  EXPECT_NEAR(flat.radius_across, 0.011 * 0.011 / 0.008, 1e-12);
  EXPECT_LT((flat.point - Vec3(0, 0, -0.008)).norm(), 1e-15);
  for (const PadContactSite* s : {&flat, &mid, &round}) {
    std::printf(
        "%s: theta %.1f deg, point (%.3f, %.3f, %.3f) mm, rho1 %.3f mm, rho2 %.3f mm, "
        "R_e %.3f mm\n",
        to_string(s->location), s->angle * 180 / 3.141592653589793, 1e3 * s->point.x(),
        1e3 * s->point.y(), 1e3 * s->point.z(), 1e3 * s->radius_along, 1e3 * s->radius_across,
        1e3 * s->effective_radius);
    // on the outer ellipsoid, normal = normalised gradient, plane tangent and facing the finger
    EXPECT_NEAR(ellipsoid(s->point, 0.024, 0.011, 0.008), 1.0, 1e-12);
    const Vec3 grad(s->point.x() / (0.024 * 0.024), 0.0, s->point.z() / (0.008 * 0.008));
    EXPECT_LT((grad.normalized() - s->normal).norm(), 1e-12);
    EXPECT_LT((s->plane.normal + s->normal).norm(), 1e-15);
    // ρ₁ against a finite-difference curvature of the section ellipse
    const double t = 1e-4;
    auto section = [&](double dtheta) {
      const double th = s->angle + dtheta;
      const double D = std::hypot(0.024 * std::sin(th), 0.008 * std::cos(th));
      return Vec3(0.024 * 0.024 * std::sin(th) / D, 0, -0.008 * 0.008 * std::cos(th) / D);
    };
    EXPECT_NEAR((section(t) - section(-t)).norm() / (2 * t), s->radius_along,
                1e-6 * s->radius_along);
  }
  // increasing curvature: flat > intermediate > round in both directions
  EXPECT_GT(flat.effective_radius, 2.5 * mid.effective_radius);
  EXPECT_GT(mid.effective_radius, 1.5 * round.effective_radius);
  EXPECT_GT(flat.radius_along, mid.radius_along);
  EXPECT_GT(mid.radius_along, round.radius_along);
  EXPECT_GT(flat.radius_across, mid.radius_across);
  EXPECT_GT(mid.radius_across, round.radius_across);
  EXPECT_EQ(parse_pad_location("round"), PadLocation::kRound);
  expect_invalid([] { parse_pad_location("tip"); }, {"tip", "flat, intermediate, round"});
}

TEST(FemPadFingertip, MeshIsALayerOverAFixedCore) {
  PadFingertipOptions o;
  o.location = PadLocation::kIntermediate;
  o.expected_force = 0.2;
  o.elements_across_contact = 3.0;
  o.growth = 1.0;
  const TetMesh a = make_pad_fingertip(o);
  const TetMesh b = make_pad_fingertip(o);
  std::printf("pad mesh: %ld nodes, %ld tets, %zu fixed\n", static_cast<long>(a.num_nodes()),
              static_cast<long>(a.num_tets()), a.fixed_nodes().size());
  EXPECT_EQ(a.nodes(), b.nodes());  // deterministic
  EXPECT_EQ(a.tets(), b.tets());
  ASSERT_FALSE(a.fixed_nodes().empty());
  for (int i : a.fixed_nodes()) {
    EXPECT_NEAR(ellipsoid(a.nodes().row(i).transpose(), 0.020, 0.007, 0.004), 1.0, 1e-12);
  }
  // the contact point is a mesh node on the outer surface, with fine elements around it
  const PadContactSite site = pad_contact_site(o, o.location);
  double nearest = 1.0;
  for (int i : a.boundary_nodes()) {
    nearest = std::min(nearest, (a.nodes().row(i).transpose() - site.point).norm());
  }
  const double a_est = hertz_sphere_on_plane(site.effective_radius, 0.8e6, 0.3, 0.2).contact_radius;
  EXPECT_LT(nearest, 0.3 * a_est / o.elements_across_contact);
  expect_invalid(
      [] {
        PadFingertipOptions bad;
        bad.thickness = 0.009;
        make_pad_fingertip(bad);
      },
      {"PadFingertipOptions.thickness", "0.009"});
  expect_invalid(
      [] {
        PadFingertipOptions bad;
        bad.round_angle = 95;
        pad_contact_site(bad, PadLocation::kRound);
      },
      {"round_angle", "95"});
}

TEST(FemPadFingertip, LowForceContactAgainstHertzAtEachLocation) {
  // Hertz with the documented local radii (equivalent radius √(ρ₁ρ₂)): a ≪ h and a ≪ ρ
  const ElasticMaterial material{0.8e6, 0.3};
  const double force = 0.02;
  for (PadLocation loc : kLocations) {
    PadFingertipOptions o;
    o.location = loc;
    o.expected_force = force;
    o.elements_across_contact = 4.0;  // coarser than the default, for test time
    o.growth = 1.0;
    const PadContactSite site = pad_contact_site(o, loc);
    LinearContactSolver solver(make_pad_fingertip(o), material);
    PlaneContactOptions options;
    options.normal_force = force;
    const PlaneContactResult r = solver.solve(site.plane, options);
    ASSERT_EQ(r.status, SolveStatus::kConverged) << to_string(loc);
    const HertzContact hz = hertz_sphere_on_plane(site.effective_radius, material.youngs_modulus,
                                                  material.poissons_ratio, force);
    std::printf(
        "%s: %ld nodes, %zu contact, a %.4f mm vs Hertz %.4f (%+.1f %%), tau/mu %+.1f %%, "
        "%.2f s + %.2f s\n",
        to_string(loc), static_cast<long>(solver.mesh().num_nodes()), r.patch.nodes.size(),
        1e3 * r.patch.contact_radius, 1e3 * hz.contact_radius,
        100 * (r.patch.contact_radius / hz.contact_radius - 1),
        100 * (r.patch.max_torque / hz.max_torque_per_mu - 1), solver.factorization_seconds(),
        r.solve_seconds);
    // √(ab) of the elliptical patch against the equivalent-radius circle; measured −1 to −3 %
    EXPECT_NEAR(r.patch.contact_radius / hz.contact_radius, 1.0, 0.05) << to_string(loc);
  }
}

}  // namespace
}  // namespace softgrasp::fem
