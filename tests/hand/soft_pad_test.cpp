#include "softgrasp/hand/soft_pad.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::hand {
namespace {

using ::testing::HasSubstr;
constexpr double kDeg = std::numbers::pi / 180.0;

SoftPad placed_pad() {
  SoftPad pad;
  pad.placement.translation() = Vec3(0.02, -0.01, 0.005);
  pad.placement.linear() = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).matrix();
  return pad;
}

// Every vertex lies on the ellipsoid (x/A)² + (y/B)² + (z/C)² = 1 (rounding only), faces point
// out (along the ellipsoid's gradient), the flat point (0, 0, −C) is a vertex, and the area
// matches a fine midpoint-rule integral of |S_α × S_β| (an inscribed mesh with 1 mm edges on radii
// ≥ 3.5 mm under-estimates it by at most ~(h/R)²/12 ≈ 1 %).
TEST(SoftPad, ParametricSurfaceIsTheEllipsoidPatch) {
  const SoftPad pad = placed_pad();
  const fem::PadFingertipOptions& o = pad.pad;
  const object::TriangleMesh surface = pad_surface(pad, 1e-3);
  const object::TriangleMesh local = surface.transformed(pad.placement.inverse());
  const double a = o.length, b = o.half_width, c = o.depth;
  bool has_flat_point = false;
  for (Eigen::Index v = 0; v < local.num_vertices(); ++v) {
    const Vec3 p = local.vertices().row(v).transpose();
    EXPECT_NEAR(std::pow(p.x() / a, 2) + std::pow(p.y() / b, 2) + std::pow(p.z() / c, 2), 1.0,
                1e-12);
    has_flat_point = has_flat_point || (p - Vec3(0, 0, -c)).norm() < 1e-15;
  }
  EXPECT_TRUE(has_flat_point);
  double area = 0.0;
  for (Eigen::Index f = 0; f < local.num_faces(); ++f) {
    const Vec3 centroid =
        (local.vertices().row(local.faces()(f, 0)) + local.vertices().row(local.faces()(f, 1)) +
         local.vertices().row(local.faces()(f, 2)))
            .transpose() /
        3.0;
    const Vec3 gradient(centroid.x() / (a * a), centroid.y() / (b * b), centroid.z() / (c * c));
    EXPECT_GT(local.face_normal(f).dot(gradient.normalized()), 0.9);
    area += local.face_area(f);
  }
  double exact = 0.0;
  const int n = 800;
  const double a0 = -o.base_angle * kDeg, a1 = o.tip_angle * kDeg;
  const double b0 = -o.side_angle * kDeg, b1 = o.side_angle * kDeg;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double al = a0 + (a1 - a0) * (i + 0.5) / n, be = b0 + (b1 - b0) * (j + 0.5) / n;
      const Vec3 sa(a * std::cos(al) * std::cos(be), 0.0, c * std::sin(al) * std::cos(be));
      const Vec3 sb(-a * std::sin(al) * std::sin(be), b * std::cos(be),
                    c * std::cos(al) * std::sin(be));
      exact += sa.cross(sb).norm() * (a1 - a0) * (b1 - b0) / (n * n);
    }
  }
  EXPECT_LT(area, exact);
  EXPECT_NEAR(area / exact, 1.0, 0.01);
}

// At the sites of fem::pad_contact_site the angle is the site's θ; a point moved off the surface
// along the normal has the same closest point, hence the same angle (Gauss–Newton to 1e-12).
TEST(SoftPad, LocationAngleAtTheThreeSites) {
  const SoftPad pad = placed_pad();
  for (const auto& [location, angle] :
       {std::pair{fem::PadLocation::kFlat, 0.0}, std::pair{fem::PadLocation::kIntermediate, 35.0},
        std::pair{fem::PadLocation::kRound, 65.0}}) {
    const fem::PadContactSite site = fem::pad_contact_site(pad.pad, location);
    EXPECT_NEAR(pad_location_angle(pad, pad.placement * site.point), angle, 1e-6);
    const Vec3 outside = site.point + 0.002 * site.normal;
    EXPECT_NEAR(pad_location_angle(pad, pad.placement * outside), angle, 1e-6);
  }
  // beyond the patch's base end the closest point is on its boundary α = −base_angle, where
  // tan θ = (C/A) tan α (the normal (sin α/A, 0, −cos α/C))
  const fem::PadFingertipOptions& o = pad.pad;
  const double theta = std::atan(o.depth / o.length * std::tan(-o.base_angle * kDeg)) / kDeg;
  EXPECT_NEAR(pad_location_angle(pad, pad.placement * Vec3(-0.05, 0.0, -0.01)), theta, 1e-6);
}

// A Gmsh pad: the unit cube with its z = 0 face fixed; the outer surface is the 10 other boundary
// triangles and the angle is that of the closest face's normal.
TEST(SoftPad, MeshFilePad) {
  const auto dir = fem::testing::temp_dir("hand_soft_pad");
  const fem::TetMesh cube = fem::testing::unit_cube();
  std::string s =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 2 \"fixed\"\n"
      "$EndPhysicalNames\n$Nodes\n8\n";
  for (int i = 0; i < 8; ++i) {
    s += fmt::format("{} {} {} {}\n", i + 1, cube.nodes()(i, 0), cube.nodes()(i, 1),
                     cube.nodes()(i, 2));
  }
  s += "$EndNodes\n$Elements\n8\n1 2 2 2 1 1 2 4\n2 2 2 2 1 1 4 3\n";
  for (int t = 0; t < 6; ++t) {
    s += fmt::format("{} 4 2 1 1 {} {} {} {}\n", 3 + t, 1 + cube.tets()(t, 0),
                     1 + cube.tets()(t, 1), 1 + cube.tets()(t, 2), 1 + cube.tets()(t, 3));
  }
  s += "$EndElements\n";
  SoftPad pad;
  pad.mesh_file = fem::testing::write_file(dir / "pad.msh", s);
  pad.placement.translation() = Vec3(0.0, 0.0, 1.0);
  const object::TriangleMesh surface = pad_surface(pad);
  EXPECT_EQ(surface.num_faces(), 10);
  EXPECT_NEAR(surface.bounds()(0, 2), 1.0, 1e-15);  // shifted by the placement
  EXPECT_NEAR(pad_location_angle(pad, Vec3(3.0, 0.5, 1.5)), 90.0, 1e-12);
  EXPECT_NEAR(pad_location_angle(pad, Vec3(-2.0, 0.5, 1.5)), -90.0, 1e-12);
  EXPECT_NEAR(std::abs(pad_location_angle(pad, Vec3(0.5, 0.5, 4.0))), 180.0, 1e-12);

  pad.mesh_file = (dir / "missing.msh").string();
  try {
    (void)pad_surface(pad);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("missing.msh"));
  }
}

TEST(SoftPad, RejectsInvalidPads) {
  SoftPad pad;
  pad.pad.thickness = 0.02;
  EXPECT_THROW(validate(pad), InvalidInput);
  try {
    validate(pad, "link 'd'.soft_pad");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_THAT(e.what(), HasSubstr("link 'd'.soft_pad.pad: PadFingertipOptions.thickness"));
  }
  pad = SoftPad{};
  pad.placement.linear() *= 1.5;
  EXPECT_THROW(validate(pad), InvalidInput);
  pad = SoftPad{};
  pad.material.youngs_modulus = -1.0;
  EXPECT_THROW(validate(pad), InvalidInput);
  pad = SoftPad{};
  pad.friction_material.clear();
  EXPECT_THROW(validate(pad), InvalidInput);
  EXPECT_THROW((void)pad_surface(SoftPad{}, 0.0), InvalidInput);
  EXPECT_THROW((void)pad_location_angle(SoftPad{}, Vec3(std::nan(""), 0, 0)), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::hand
