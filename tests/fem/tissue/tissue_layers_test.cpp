// Tissue layers in the press experiment (tissue_press.hpp, TissuePressOptions::skin): a skin
// equal to the subcutaneous tissue is the single-tissue press bit for bit, a stiffer skin shrinks
// the contact area monotonically in its modulus (bracketed by the all-skin thumb), the layered
// .vtu, and every rejection of a skin without a layer to put it in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"
#include "softgrasp/fem/tissue/tissue_press.hpp"
#include "softgrasp/fem/contact/vtu_writer.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;
using testing::unit_cube;

constexpr double kForce = 1.0;  // N
const ElasticMaterial kSub{0.1e6, 0.49};

// The level-0 parametric thumb with a 1.5 mm skin layer (built once: gmsh).
const ThumbModel& layered_thumb() {
  static const ThumbModel thumb = [] {
    ParametricThumbOptions to;
    to.level = 0;
    to.skin_thickness = 1.5e-3;
    return make_parametric_thumb(to);
  }();
  return thumb;
}

TissuePressOptions press_options() {
  TissuePressOptions o;
  o.forces = {kForce};
  o.material = kSub;
  // 4 load steps at 1 N: with 2, a 1 MPa skin meets an indefinite neo-Hookean tangent
  // (docs/fem.md "Tissue layers")
  o.load_step_force = 0.25;
  o.keep_solutions = true;
  return o;
}

TissuePress press_with_skin(const std::optional<ElasticMaterial>& skin) {
  TissuePressOptions o = press_options();
  o.skin = skin;
  const TissuePress p = press_tissue(layered_thumb(), o);
  EXPECT_TRUE(p.all_converged());
  const TissuePressPoint& q = p.points.at(0);
  std::printf("skin E %.3g MPa (0: none): area %.3f mm², approach %.4f mm, %d iterations, %d "
              "skin tets\n",
              skin ? 1e-6 * skin->youngs_modulus : 0.0, 1e6 * q.contact_area, 1e3 * q.approach,
              q.iterations, p.skin_tets);
  // Σλ = F (force balance of the solve, conserved to the Newton tolerance 1e-9 F)
  EXPECT_LT(q.force_balance, 1e-8);
  return p;
}

TEST(FemTissueLayers, SkinEqualToTheTissueIsBitIdenticalToNoSkin) {
  const ThumbModel& thumb = layered_thumb();
  const int skin = static_cast<int>(std::count(thumb.tet_layer.begin(), thumb.tet_layer.end(), 1));
  ASSERT_GT(skin, 0);
  ASSERT_LT(skin, thumb.mesh.num_tets());
  const TissuePress none = press_with_skin(std::nullopt);
  const TissuePress same = press_with_skin(kSub);
  EXPECT_EQ(none.skin_tets, 0);
  EXPECT_EQ(none.materials.materials.size(), 1u);
  EXPECT_EQ(same.skin_tets, skin);
  ASSERT_EQ(same.materials.materials.size(), 2u);
  EXPECT_EQ(same.materials.tet_material, thumb.tet_layer);
  // copies of one material are the uniform element (material_field.hpp): one code path, so
  // every number is the same double, not merely close
  const TissuePressPoint& a = none.points[0];
  const TissuePressPoint& b = same.points[0];
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.residual, b.residual);
  EXPECT_EQ(a.approach, b.approach);
  EXPECT_EQ(a.contact_area, b.contact_area);
  EXPECT_EQ(a.e_z, b.e_z);
  EXPECT_EQ(a.volume_change, b.volume_change);
  EXPECT_EQ(a.side_bulge, b.side_bulge);
  EXPECT_EQ(a.contact_nodes, b.contact_nodes);
  ASSERT_EQ(none.solutions.size(), 1u);
  ASSERT_EQ(same.solutions.size(), 1u);
  EXPECT_EQ((none.solutions[0].displacement - same.solutions[0].displacement).cwiseAbs().maxCoeff(),
            0.0);
  EXPECT_EQ((none.solutions[0].traction - same.solutions[0].traction).cwiseAbs().maxCoeff(), 0.0);
}

// Stiffening the skin (0.1 → 0.3 → 1 MPa over 0.1 MPa) stiffens the body: at the same force
// the area and the approach fall monotonically; and the 1 MPa skin thumb stays softer than a
// thumb made entirely of 1 MPa tissue (the stiffer material everywhere bounds it).
TEST(FemTissueLayers, StifferSkinShrinksTheContactAreaMonotonically) {
  std::vector<double> areas, approaches;
  std::optional<TissuePress> stiff;
  for (double e : {0.1e6, 0.3e6, 1.0e6}) {
    TissuePress p = press_with_skin(ElasticMaterial{e, 0.49});
    areas.push_back(p.points[0].contact_area);
    approaches.push_back(p.points[0].approach);
    stiff = std::move(p);
  }
  for (std::size_t k = 1; k < areas.size(); ++k) {
    EXPECT_LT(areas[k], areas[k - 1]) << k;
    EXPECT_LT(approaches[k], approaches[k - 1]) << k;
  }
  TissuePressOptions o = press_options();
  o.material = {1.0e6, 0.49};
  const TissuePress all_skin = press_tissue(layered_thumb(), o);
  ASSERT_TRUE(all_skin.all_converged());
  EXPECT_GT(areas.back(), all_skin.points[0].contact_area);
  EXPECT_GT(approaches.back(), all_skin.points[0].approach);
  std::printf("all 1 MPa: area %.3f mm², approach %.4f mm\n", 1e6 * all_skin.points[0].contact_area,
              1e3 * all_skin.points[0].approach);

  // the layered .vtu: each tet's von Mises with its own layer's material (against tet_stresses
  // of that material, to the 17 digits written), and its layer index
  const ThumbModel& thumb = layered_thumb();
  const std::string path = (testing::temp_dir("tissue_layers") / "stiff.vtu").string();
  write_vtu(path, thumb.mesh, stiff->materials, stiff->solutions.at(0));
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto values = [&](const std::string& name) {
    std::istringstream is(text.substr(text.find('>', text.find("Name=\"" + name + "\"")) + 1));
    std::vector<double> v(static_cast<std::size_t>(thumb.mesh.num_tets()));
    for (double& x : v) is >> x;
    return v;
  };
  const std::vector<double> vm = values("von_mises");
  const std::vector<double> layer = values("material");
  const PointMatrix& u = stiff->solutions[0].displacement;
  const Eigen::VectorXd vm_sub = von_mises(tet_stresses(thumb.mesh, kSub, u));
  const Eigen::VectorXd vm_skin = von_mises(tet_stresses(thumb.mesh, {1.0e6, 0.49}, u));
  for (Eigen::Index t = 0; t < thumb.mesh.num_tets(); ++t) {
    const auto k = static_cast<std::size_t>(t);
    ASSERT_EQ(layer[k], thumb.tet_layer[k]) << t;
    const double expected = thumb.tet_layer[k] == 1 ? vm_skin(t) : vm_sub(t);
    ASSERT_NEAR(vm[k], expected, 1e-12 * (1.0 + expected)) << t;
  }
  EXPECT_THROW(write_vtu(path, thumb.mesh, MaterialField{{kSub}, {0}}, stiff->solutions[0]),
               InvalidInput);
}

TEST(FemTissueLayers, RejectsASkinWithoutASkinLayer) {
  // the unit cube's bottom nodes fixed, pressed on its top face z = 1 (outward normal +z)
  const TetMesh cube = unit_cube();
  const Vec3 top(0.5, 0.5, 1.0);
  TissuePressOptions o;
  o.forces = {0.01};
  o.skin = ElasticMaterial{1e6, 0.49};
  expect_invalid([&] { press_tissue(cube, top, Vec3::UnitZ(), o); },
                 {"tissue press: skin", "no skin layer", "tet_layer is empty"});
  o.tet_layer = {0, 1, 0, 1, 0};
  expect_invalid([&] { press_tissue(cube, top, Vec3::UnitZ(), o); },
                 {"tissue press: tet_layer", "one entry per tet (6)", "got 5"});
  o.tet_layer = {0, 1, 0, 2, 0, 0};
  expect_invalid([&] { press_tissue(cube, top, Vec3::UnitZ(), o); },
                 {"tissue press: tet_layer[3]", "0 (subcutaneous) or 1 (skin)", "got 2"});
  o.tet_layer = {0, 0, 0, 0, 0, 0};
  expect_invalid([&] { press_tissue(cube, top, Vec3::UnitZ(), o); },
                 {"tissue press: skin", "no skin layer", "no tet has tet_layer 1"});
  o.tet_layer = {0, 1, 0, 1, 0, 0};
  o.skin = ElasticMaterial{-1.0, 0.49};
  expect_invalid([&] { press_tissue(cube, top, Vec3::UnitZ(), o); },
                 {"tissue press: skin", "-1"});
  o.skin = ElasticMaterial{1e6, 0.5};
  expect_invalid([&] { press_tissue(cube, top, Vec3::UnitZ(), o); },
                 {"tissue press: skin", "0.5"});
  // a thumb model made without skin_thickness: every tet 0, so the ThumbModel overload rejects
  const ThumbModel plain{unit_cube(), std::vector<int>(6, 0), top, Vec3::UnitZ(), -Vec3::UnitZ(),
                        0.0, 0.0, {}, {}};
  o.skin = ElasticMaterial{1e6, 0.49};
  o.tet_layer.clear();
  expect_invalid([&] { press_tissue(plain, o); }, {"tissue press: skin", "no tet has tet_layer 1"});
  // without a skin, tet_layer is ignored (even a malformed one)
  o.skin.reset();
  o.tet_layer = {7};
  const TissuePress p = press_tissue(cube, top, Vec3::UnitZ(), o);
  EXPECT_EQ(p.points.size(), 1u);
  EXPECT_EQ(p.skin_tets, 0);
}

}  // namespace
}  // namespace softgrasp::fem
