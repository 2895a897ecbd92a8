// The round-ended fingertip of the GraspIt! DLR link (fem/fingertip/capsule_fingertip.hpp):
// volume against the closed form, the rigid core and base, the sites on the surface, the
// grading, determinism, rejections, and a press on the cap where two sites see one sphere.
#include "softgrasp/fem/fingertip/capsule_fingertip.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "testing/tet_edges.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kPi = std::numbers::pi;

// A quick mesh: coarser than the default, same shape.
CapsuleFingertipOptions coarse() {
  CapsuleFingertipOptions o;
  o.fine_size = 1e-3;
  o.element_size = 2.5e-3;
  return o;
}

double junction_radius(const CapsuleFingertipOptions& o) {
  return std::sqrt(o.cap_radius * o.cap_radius - o.junction_x * o.junction_x);
}

// Frustum (shaft) plus the spherical cap beyond x_j: V = πL(r_b² + r_b r_j + r_j²)/3 +
// πH²(3R − H)/3 with H = R − x_j.
double closed_form_volume(const CapsuleFingertipOptions& o) {
  const double rb = o.base_radius;
  const double rj = junction_radius(o);
  const double h = o.cap_radius - o.junction_x;
  return kPi * o.shaft_length * (rb * rb + rb * rj + rj * rj) / 3.0 +
         kPi * h * h * (3.0 * o.cap_radius - h) / 3.0;
}

TEST(FemCapsuleFingertip, VolumeCoreAndBase) {
  CapsuleFingertipOptions o = coarse();
  o.junction_x = 0.5e-3;  // a cap slightly less than a hemisphere, as in link3.iv
  const TetMesh mesh = make_capsule_fingertip(o);
  // gmsh's surface nodes lie on the inscribed input facets, so the mesh is a little smaller;
  // its coarse facets (edge e = 2.5 mm) sit at most e²/(8R) = 0.07 mm inside the surface, about
  // area × 0.07 mm ≈ 1.7 % of the volume
  const double v = closed_form_volume(o);
  EXPECT_LE(mesh.volume(), v);
  EXPECT_GE(mesh.volume(), 0.983 * v);
  const double xb = o.junction_x - o.shaft_length;
  int free_surface = 0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 x = mesh.nodes().row(i).transpose();
    const double depth = capsule_depth(o, x);
    EXPECT_GE(depth, -1e-4) << i;  // no node outside the shape (beyond round-off of the facets)
    const bool fixed = mesh.is_fixed(static_cast<int>(i));
    if (x.x() <= xb + 1e-9 || depth >= o.thickness) {
      EXPECT_TRUE(fixed) << i;
    }
    if (!fixed) {
      EXPECT_LT(depth, o.thickness) << i;
      EXPECT_GT(x.x(), xb) << i;
    }
    free_surface += int(!fixed && std::abs(depth) < 1e-4);
  }
  EXPECT_GT(free_surface, 100);
}

TEST(FemCapsuleFingertip, SitesLieOnTheSurfaceWithTheirNormals) {
  CapsuleFingertipOptions o;
  o.junction_x = 0.2e-3;
  o.base_radius = 11e-3;
  const PadContactSite flat = capsule_contact_site(o, PadLocation::kFlat);
  EXPECT_NEAR(capsule_depth(o, flat.point), 0.0, 1e-12);
  const double taper = std::atan2(o.base_radius - junction_radius(o), o.shaft_length);
  EXPECT_NEAR(flat.angle, taper, 1e-15);
  EXPECT_NEAR(flat.normal.norm(), 1.0, 1e-15);
  EXPECT_TRUE(std::isinf(flat.radius_along));
  // the normal is perpendicular to the shaft's generator (x, z) direction (L, r_j − r_b)
  EXPECT_NEAR(flat.normal.x() * o.shaft_length -
                  flat.normal.z() * (junction_radius(o) - o.base_radius),
              0.0, 1e-15);
  for (PadLocation l : {PadLocation::kIntermediate, PadLocation::kRound}) {
    const PadContactSite s = capsule_contact_site(o, l);
    EXPECT_NEAR(capsule_depth(o, s.point), 0.0, 1e-15);
    EXPECT_NEAR((s.point / o.cap_radius - s.normal).norm(), 0.0, 1e-15);  // a sphere's normal
    EXPECT_EQ(s.radius_along, o.cap_radius);
    EXPECT_EQ(s.plane.normal, -s.normal);
  }
  EXPECT_NEAR(capsule_contact_site(o, PadLocation::kRound).angle, 65.0 * kPi / 180.0, 1e-15);
  // depth spot checks: 1 mm under the cap, and 1 mm under the shaft (measured along the normal)
  const PadContactSite round = capsule_contact_site(o, PadLocation::kRound);
  EXPECT_NEAR(capsule_depth(o, round.point - 1e-3 * round.normal), 1e-3, 1e-15);
  EXPECT_NEAR(capsule_depth(o, flat.point - 1e-3 * flat.normal), 1e-3, 1e-12);
  EXPECT_LT(capsule_depth(o, round.point + 1e-3 * round.normal), 0.0);  // outside
}

TEST(FemCapsuleFingertip, GradedTowardTheSiteAndDeterministic) {
  CapsuleFingertipOptions o = coarse();
  o.location = PadLocation::kRound;
  const TetMesh a = make_capsule_fingertip(o);
  const TetMesh b = make_capsule_fingertip(o);
  EXPECT_EQ(a.nodes(), b.nodes());  // one thread, fixed seed: bit for bit
  EXPECT_EQ(a.tets(), b.tets());
  const Vec3 site = capsule_contact_site(o, o.location).point;
  // mean edge of the tets near the site vs far from it
  const auto near = testing::mean_tet_edge(a, [&](const Vec3& c) { return (c - site).norm() < 3e-3; });
  const auto far = testing::mean_tet_edge(a, [&](const Vec3& c) { return (c - site).norm() > 20e-3; });
  ASSERT_GT(near.tets, 50);
  ASSERT_GT(far.tets, 50);
  // gmsh meets its size field only roughly (±40 % per element), hence the loose factors
  EXPECT_LT(near.mean, 1.4 * o.fine_size);
  EXPECT_GT(far.mean, 1.5 * o.fine_size);
}

// The intermediate (35°) and round (65°) sites both sit on the cap sphere, 15° or more from where
// it meets the shaft: the same local shape, so the same contact within the mesh error (1 %,
// from refining fine_size 0.6 → 0.4 mm: e_z moved 0.3 %). COP on the site, centred across.
TEST(FemCapsuleFingertip, TwoSitesOnTheCapSphereGiveTheSameContact) {
  double e_z[2];
  int k = 0;
  for (PadLocation l : {PadLocation::kIntermediate, PadLocation::kRound}) {
    CapsuleFingertipOptions o;
    o.location = l;
    const TetMesh mesh = make_capsule_fingertip(o);
    const PadContactSite site = capsule_contact_site(o, l);
    LinearContactSolver solver(mesh, ElasticMaterial{0.8e6, 0.3});
    PlaneContactOptions po;
    po.normal_force = 5.0;
    const PlaneContactResult r = solver.solve(site.plane, po);
    ASSERT_EQ(r.status, SolveStatus::kConverged);
    e_z[k++] = r.patch.e_z;
    EXPECT_NEAR(r.patch.pressure_center.y(), 0.0, 0.1e-3);
    // the COP lies within the patch radius of the site, on the pressed plane
    EXPECT_LT((r.patch.pressure_center - site.point).norm(), r.patch.contact_radius);
  }
  EXPECT_NEAR(e_z[1] / e_z[0], 1.0, 0.01);
}

TEST(FemCapsuleFingertip, InvalidOptionsNameTheField) {
  const auto refused = [](CapsuleFingertipOptions o, const std::string& field) {
    try {
      validate(o);
      ADD_FAILURE() << "accepted " << field;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("capsule fingertip: " + field), std::string::npos)
          << e.what();
    }
  };
  CapsuleFingertipOptions o;
  o.cap_radius = 0.0;
  refused(o, "cap_radius");
  o = {};
  o.junction_x = o.cap_radius;
  refused(o, "junction_x");
  o = {};
  o.shaft_length = -1.0;
  refused(o, "shaft_length");
  o = {};
  o.base_radius = std::nan("");
  refused(o, "base_radius");
  o = {};
  o.thickness = o.cap_radius;
  refused(o, "thickness");
  o = {};
  o.round_angle = 90.0;
  refused(o, "round_angle");
  o = {};
  o.junction_x = 0.5 * o.cap_radius;  // the cap spans normals tilted 30°..90°: 25° is off it
  o.intermediate_angle = 25.0;
  refused(o, "intermediate_angle");
  o = {};
  o.fine_size = 0.0;
  refused(o, "fine_size");
  o = {};
  o.fine_radius = -1.0;
  refused(o, "fine_radius");
  o = {};
  o.growth = 0.0;
  refused(o, "growth");
  o = {};
  o.element_size = o.fine_size / 2.0;
  refused(o, "element_size");
  o = {};
  o.surface_spacing = 0.0;
  refused(o, "surface_spacing");
  EXPECT_THROW(make_capsule_fingertip(o), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::fem
