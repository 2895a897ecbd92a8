// The GraspIt! link tip as a pad (studies/link_tip_pad.hpp) and the report's grid around it
// (studies/paper_grid.hpp): the fit recovers a made-up revolved tip exactly and puts every vertex
// of the real link3.iv tip on the fitted surface; the pad's patches lie on the cube faces; what
// cannot be added to the grid is listed, not dropped.
#include "softgrasp/studies/link_tip_pad.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/inventor.hpp"
#include "softgrasp/studies/paper_grid.hpp"

namespace softgrasp::studies {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = fs::path(SOFTGRASP_SHARED_DIR) / "graspit-models";
constexpr double kPi = std::numbers::pi;

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_link_tip_test";
  fs::create_directories(dir);
  return dir / name;
}

// An Inventor file (mm) with a revolved tip along +y from y = 10: a cone from radius `rb` at the
// base to the cap, then a spherical cap of radius R centred at y = 10 + L + (something) — given
// by its centre height yc and the junction height yj — and a tip vertex; plus, when
// `with_cube`, a separate 5 mm cube at the origin that must be ignored.
std::string revolved_iv(double rb, double yj, double yc, double R, bool with_cube) {
  const int n = 24;
  std::vector<std::pair<double, double>> rings = {{10.0, rb}};
  const double gj = std::acos((yj - yc) / R);  // polar angle of the junction from +y
  for (int k = 0; k < 5; ++k) {
    const double g = gj * (1.0 - k / 5.0);
    rings.emplace_back(yc + R * std::cos(g), R * std::sin(g));
  }
  std::string pts;
  std::string idx;
  int v = 0;
  for (const auto& [y, r] : rings) {
    for (int i = 0; i < n; ++i) {
      const double phi = 2 * kPi * i / n;
      pts += fmt::format("{:.12g} {:.12g} {:.12g},\n", r * std::cos(phi), y, r * std::sin(phi));
      ++v;
    }
  }
  const int tip = v++;
  pts += fmt::format("0 {:.12g} 0,\n", yc + R);
  const auto tri = [&](int a, int b, int c) { idx += fmt::format("{}, {}, {}, -1,\n", a, b, c); };
  for (int k = 0; k + 1 < static_cast<int>(rings.size()); ++k) {
    for (int i = 0; i < n; ++i) {
      const int a = k * n + i, b = k * n + (i + 1) % n, c = (k + 1) * n + i,
                d = (k + 1) * n + (i + 1) % n;
      tri(a, c, b);
      tri(b, c, d);
    }
  }
  const int last = (static_cast<int>(rings.size()) - 1) * n;
  for (int i = 0; i < n; ++i) tri(last + i, tip, last + (i + 1) % n);
  for (int i = 1; i + 1 < n; ++i) tri(0, i, i + 1);  // the base polygon
  if (with_cube) {
    const int o = v;
    for (int k = 0; k < 8; ++k) {
      pts += fmt::format("{} {} {},\n", (k & 1) * 5, ((k >> 1) & 1) * 5, ((k >> 2) & 1) * 5);
    }
    const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : f) tri(o + t[0], o + t[1], o + t[2]);
  }
  return "#Inventor V2.0 ascii\nSeparator {\n Coordinate3 { point [\n" + pts +
         "] }\n IndexedFaceSet { coordIndex [\n" + idx + "] }\n}\n";
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = temp_file(name);
  std::ofstream(p) << text;
  return p;
}

TEST(StudiesLinkTip, FitRecoversAMadeUpTipExactly) {
  // cone r 9 → on the cap at y = 30.5; cap R = 8 centred at y = 30 (junction 0.5 mm past it)
  const double R = 8.0, yc = 30.0, yj = 30.5;
  const fs::path file = write("made_up.iv", revolved_iv(9.0, yj, yc, R, true));
  const LinkTipFit fit = fit_link_tip(file);
  // Coin keeps coordinates as 32-bit floats (≈ 2e-9 m at 30 mm) and the centre estimate
  // divides by t_tip − t (≥ 0.3 mm here), amplifying that tenfold: 3e-8 m
  const double tol = 3e-8;
  EXPECT_NEAR(fit.capsule.cap_radius, R * 1e-3, tol);
  EXPECT_NEAR(fit.capsule.junction_x, (yj - yc) * 1e-3, tol);
  EXPECT_NEAR(fit.capsule.shaft_length, (yj - 10.0) * 1e-3, tol);
  EXPECT_NEAR(fit.capsule.base_radius, 9.0e-3, tol);
  EXPECT_EQ(fit.rings, 6);
  EXPECT_EQ(fit.cap_rings, 5);
  EXPECT_EQ(fit.vertices_per_ring, 24);
  EXPECT_LT(fit.cap_residual, tol);
  EXPECT_NEAR((fit.center_in_file - Vec3(0, yc * 1e-3, 0)).norm(), 0.0, tol);
  EXPECT_NEAR(std::abs(fit.axis_in_file.dot(Vec3::UnitY())), 1.0, 1e-12);
  EXPECT_GT(fit.axis_in_file.y(), 0.0);  // toward the tip
  EXPECT_EQ(fit.capsule.thickness, fem::CapsuleFingertipOptions{}.thickness);
}

TEST(StudiesLinkTip, FileWithoutARoundTipIsRefused) {
  const fs::path tip_and_cube = write("tip_and_cube.iv", revolved_iv(9.0, 30.5, 30.0, 8.0, true));
  const std::string only_cube =
      "#Inventor V2.0 ascii\nSeparator { Cube { width 5 height 5 depth 5 } }\n";
  try {
    fit_link_tip(write("cube.iv", only_cube));
    ADD_FAILURE() << "a cube has no round tip";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no closed component is a solid of revolution"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("cube.iv"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_link_tip(temp_file("missing.iv")), InvalidInput);
  // a layer the fitted tip cannot hold
  fem::CapsuleFingertipOptions thick;
  thick.thickness = 8.5e-3;  // more than the 8 mm cap
  EXPECT_THROW(fit_link_tip(tip_and_cube, thick), InvalidInput);
}

// The real GraspIt! DLR distal link: every vertex of its tip lies on the fitted surface.
TEST(StudiesLinkTip, DlrLink3TipVerticesLieOnTheFittedSurface) {
  const fs::path file = dlr_link_tip_file(kModels);
  if (!fs::exists(file)) GTEST_SKIP() << "GraspIt! models not found at " << kModels;
  const LinkTipFit fit = fit_link_tip(file);
  EXPECT_EQ(fit.vertices_per_ring, 20);
  EXPECT_EQ(fit.rings, 6);
  // the ring radii read from the file (10.984 mm at the base, 10.636 mm where the cap starts)
  EXPECT_NEAR(fit.capsule.base_radius, 10.984e-3, 1e-6);
  EXPECT_NEAR(fit.capsule.cap_radius, 10.638e-3, 1e-6);
  const object::TriangleMesh mesh = io::read_inventor_file(file, 1e-3);
  int on_tip = 0;
  for (Eigen::Index i = 0; i < mesh.vertices().rows(); ++i) {
    const Vec3 v = mesh.vertices().row(i).transpose() - fit.center_in_file;
    const double x = v.dot(fit.axis_in_file);
    if (x < -fit.capsule.shaft_length + fit.capsule.junction_x - 1e-6) continue;  // the knuckle
    const double radial = (v - x * fit.axis_in_file).norm();
    const double depth = fem::capsule_depth(fit.capsule, Vec3(x, 0.0, -radial));
    // the base polygon's vertices are its rim: on the shaft line too
    EXPECT_NEAR(depth, 0.0, 1e-6) << "vertex " << i;
    ++on_tip;
  }
  EXPECT_EQ(on_tip, 121);  // 6 rings of 20 and the tip vertex
}

// The pad's patches lie on the cube faces, B mirroring A, the site at the face centre.
TEST(StudiesLinkTip, GridPadPatchesLieOnTheFaces) {
  fem::CapsuleFingertipOptions meshing;
  meshing.fine_size = 1e-3;
  meshing.element_size = 2.5e-3;
  meshing.thickness = 3e-3;
  const LinkTipFit fit =
      fit_link_tip(write("made_up2.iv", revolved_iv(9.0, 30.5, 30.0, 8.0, false)), meshing);
  LinkTipPadOptions o;
  o.locations = {fem::PadLocation::kFlat, fem::PadLocation::kRound};
  const GridPad pad = link_tip_grid_pad(fit, o);
  ASSERT_EQ(pad.patches.size(), 2u);
  EXPECT_EQ(pad.normal_force, 5.0);
  for (const GridPatch& p : pad.patches) {
    ASSERT_EQ(p.status, fem::SolveStatus::kConverged);
    EXPECT_GT(p.e_z, 0.0);
    EXPECT_NEAR(p.pressure_center_a.x(), 0.025, 1e-12);
    EXPECT_NEAR(p.pressure_center_b.x(), -0.025, 1e-12);
    EXPECT_EQ(p.pressure_center_a.tail<2>(), p.pressure_center_b.tail<2>());
    // centred across the finger (y), near the face centre along it
    EXPECT_NEAR(p.pressure_center_a.y(), 0.0, 0.2e-3);
    EXPECT_LT(std::abs(p.pressure_center_a.z()), p.contact_radius);
    for (Eigen::Index i = 0; i < p.boundary_a.rows(); ++i) {
      EXPECT_NEAR(p.boundary_a(i, 0), 0.025, 1e-12);
      EXPECT_NEAR(p.boundary_b(i, 0), -0.025, 1e-12);
    }
  }
  LinkTipPadOptions bad;
  bad.normal_force = 0.0;
  EXPECT_THROW(link_tip_grid_pad(fit, bad), InvalidInput);
  bad = {};
  bad.cube_edge = -1.0;
  EXPECT_THROW(link_tip_grid_pad(fit, bad), InvalidInput);
  bad = {};
  bad.max_iterations = 0;
  EXPECT_THROW(link_tip_grid_pad(fit, bad), InvalidInput);
}

// The report's grid lists what it leaves out, with the reason.
TEST(StudiesLinkTip, PaperGridListsWhatIsLeftOut) {
  grasp::PaperExperimentResult r;
  r.options.cube_edge = 0.05;
  r.options.forces = {5.0};
  r.options.table_force = 5.0;
  r.torque_scale = 0.0433;
  grasp::LocationResult loc;
  loc.location = fem::PadLocation::kFlat;
  grasp::ExperimentPoint p;
  p.normal_force = 5.0;
  p.status = fem::SolveStatus::kMaxIterations;  // no values: the grid is cheap
  loc.points.push_back(p);
  loc.qualities.emplace_back();
  r.locations.push_back(loc);
  SensitivityGridOptions small;
  small.offsets = {0.01};
  const PaperGrid none = run_paper_grid(r, std::nullopt, small);
  EXPECT_EQ(none.grid.pads.size(), 1u);
  // the baseline is the report's μ: first in the grid's list, the registered values after it
  EXPECT_EQ(none.grid.options.friction_coefficients, (std::vector<double>{1.0, 2.0}));
  grasp::PaperExperimentResult r_half = r;
  r_half.options.friction_coefficient = 0.5;
  const PaperGrid half = run_paper_grid(r_half, std::nullopt, small);
  EXPECT_EQ(half.grid.options.friction_coefficients, (std::vector<double>{0.5, 1.0, 2.0}));
  EXPECT_EQ(half.grid.rows.front().setup.friction_coefficient, 0.5);
  EXPECT_EQ(half.grid.rows.front().knobs_moved, 0);
  grasp::PaperExperimentResult r_zero = r;
  r_zero.options.friction_coefficient = 0.0;
  const PaperGrid zero = run_paper_grid(r_zero, std::nullopt, small);
  EXPECT_NE(zero.not_in_grid.back().find("μ = 0"), std::string::npos);
  ASSERT_EQ(none.not_in_grid.size(), 2u);
  EXPECT_NE(none.not_in_grid[0].find("no GraspIt! models folder"), std::string::npos);
  EXPECT_NE(none.not_in_grid[1].find("GraspIt! DLR hand"), std::string::npos);
  const PaperGrid missing = run_paper_grid(r, temp_file("nowhere"), small);
  ASSERT_EQ(missing.not_in_grid.size(), 2u);
  EXPECT_NE(missing.not_in_grid[0].find("link3.iv not found"), std::string::npos);
  EXPECT_FALSE(missing.link_tip.has_value());
  // a link file that is not a round tip: the reason is kept, and the hand needs the pad
  const fs::path fake = temp_file("fake_models");
  fs::create_directories(dlr_link_tip_file(fake).parent_path());
  std::ofstream(dlr_link_tip_file(fake)) << "#Inventor V2.0 ascii\nSeparator { Cube { } }\n";
  const PaperGrid not_round = run_paper_grid(r, fake, small);
  ASSERT_EQ(not_round.not_in_grid.size(), 2u);
  EXPECT_NE(not_round.not_in_grid[0].find("no closed component"), std::string::npos)
      << not_round.not_in_grid[0];
  EXPECT_NE(not_round.not_in_grid[1].find("needs the link3 pad"), std::string::npos);
}

}  // namespace
}  // namespace softgrasp::studies
