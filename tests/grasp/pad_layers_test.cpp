// Per-tet pad materials through the grasp pipeline (hand::SoftPad::materials,
// PadContactProblem::materials, HumanPinchOptions::skin): rejections, a field of copies of one
// material is the single-material pad solve bit for bit, and the human pinch with a skin layer
// solves its pads with the field (its FEM contact equals a direct layered pad solve and differs
// from the single-tissue one).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"
#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/grasp/human_pinch.hpp"
#include "softgrasp/grasp/pad_contact.hpp"
#include "softgrasp/hand/soft_pad.hpp"

namespace softgrasp::grasp {
namespace {

void expect_invalid(const std::function<void()>& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

// The unit cube [0,1]³ as 6 Kuhn tets (positively oriented), bottom nodes fixed.
fem::TetMesh unit_cube() {
  PointMatrix nodes(8, 3);
  for (int i = 0; i < 8; ++i) nodes.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  fem::TetMatrix tets(6, 4);
  for (int t = 0; t < 6; ++t) {
    int v = 0;
    tets(t, 0) = 0;
    for (int s = 0; s < 3; ++s) {
      v |= 1 << kPerm[t][s];
      tets(t, s + 1) = v;
    }
    if (fem::signed_tet_volume(nodes.row(tets(t, 0)).transpose(), nodes.row(tets(t, 1)).transpose(),
                               nodes.row(tets(t, 2)).transpose(),
                               nodes.row(tets(t, 3)).transpose()) < 0) {
      std::swap(tets(t, 2), tets(t, 3));
    }
  }
  return fem::TetMesh(nodes, tets, {0, 1, 2, 3});
}

const fem::ElasticMaterial kTissue{1.0e5, 0.49};
const fem::ElasticMaterial kSkin{0.3e6, 0.49};

TEST(PadLayers, SoftPadRejectsMaterialsThatDoNotFitItsMesh) {
  hand::SoftPad pad;
  pad.materials = std::make_shared<fem::MaterialField>(
      fem::MaterialField{{kTissue, kSkin}, {0, 1, 0, 1, 0, 0}});
  // without an in-memory mesh
  pad.mesh_file = "pad.msh";
  expect_invalid([&] { hand::validate(pad, "link 'tip'/soft_pad"); },
                 {"link 'tip'/soft_pad.materials", "in-memory mesh", "pad.msh"});
  pad.mesh_file.clear();
  expect_invalid([&] { hand::validate(pad); }, {"soft_pad.materials", "in-memory mesh"});
  // field tets ≠ mesh tets
  pad.mesh = std::make_shared<const fem::TetMesh>(unit_cube());
  pad.materials = std::make_shared<fem::MaterialField>(
      fem::MaterialField{{kTissue, kSkin}, {0, 1, 0, 1, 0}});
  expect_invalid([&] { hand::validate(pad); },
                 {"soft_pad.materials/tet_material", "one entry per tet (6)", "got 5"});
  // an invalid material of the field
  pad.materials = std::make_shared<fem::MaterialField>(
      fem::MaterialField{{kTissue, {-2.0, 0.3}}, {0, 1, 0, 1, 0, 0}});
  expect_invalid([&] { hand::validate(pad); },
                 {"soft_pad.materials/materials/1/youngs_modulus", "-2"});
  // a valid field passes
  pad.materials = std::make_shared<fem::MaterialField>(
      fem::MaterialField{{kTissue, kSkin}, {0, 1, 0, 1, 0, 0}});
  EXPECT_NO_THROW(hand::validate(pad));
}

TEST(PadLayers, PadContactRejectsMaterialsOfAnotherMesh) {
  PadContactProblem p;
  p.surface = fem::RigidSurface::plane(fem::RigidPlane{Vec3(0.5, 0.5, 1.0), -Vec3::UnitZ()});
  p.contact_point = Vec3(0.5, 0.5, 1.0);
  p.materials = std::make_shared<fem::MaterialField>(fem::MaterialField{{kTissue}, {0, 0, 0}});
  expect_invalid([&] { solve_pad_contact(unit_cube(), p); },
                 {"pad contact: materials/tet_material", "(6)", "got 3"});
}

TEST(PadLayers, HumanPinchRejectsASkinWithoutASkinLayer) {
  HumanPinchOptions o;
  o.skin = kSkin;
  fem::ThumbModel plain{unit_cube(), std::vector<int>(6, 0), Vec3(0.5, 0.5, 0.0), -Vec3::UnitZ(),
                        Vec3::UnitZ(), 0.01, 0.01, {}, {}};
  expect_invalid([&] { make_human_pinch_scene(o, plain); },
                 {"human pinch.skin", "no skin layer", "skin_thickness"});
  plain.tet_layer = {0, 1};
  expect_invalid([&] { make_human_pinch_scene(o, plain); },
                 {"human pinch.skin", "one entry per tet (6)", "got 2"});
  plain.tet_layer = {0, 1, 0, 0, 0, 0};
  o.skin = fem::ElasticMaterial{1e6, 0.5};
  expect_invalid([&] { make_human_pinch_scene(o, plain); }, {"human pinch.skin", "0.5"});
}

// The level-0 thumb with a 1.5 mm skin (gmsh), pressed at the pinch's 2.5 N per finger on a
// plane along its pad normal, neo-Hookean ANP: (1) a field of two copies of the tissue is the
// single-material solve exactly; (2) the human pinch with a 0.3 MPa skin solves both pads with
// the layered field: its FEM contact radius and e_z equal the direct layered solve's (the same
// problem up to the round-off of the hand's transforms: 1e-6 relative, as the mirror-image test
// of human_pinch_test) and are smaller than the single-tissue solve's.
TEST(PadLayers, HumanPinchWithASkinSolvesThePadsWithTheLayers) {
  HumanPinchOptions o;
  o.thumb.level = 0;
  o.thumb.skin_thickness = 1.5e-3;
  o.skin = kSkin;
  o.load_steps = 8;  // 0.3125 N per step
  const fem::ThumbModel thumb = fem::make_parametric_thumb(o.thumb);
  ASSERT_GT(std::count(thumb.tet_layer.begin(), thumb.tet_layer.end(), 1), 0);
  const Scene scene = make_human_pinch_scene(o, thumb);
  const auto& links = scene.hand.links();
  ASSERT_TRUE(links[1].soft_pad && links[2].soft_pad);
  ASSERT_TRUE(links[1].soft_pad->materials);
  EXPECT_EQ(links[1].soft_pad->materials, links[2].soft_pad->materials);  // one shared field
  EXPECT_EQ(links[1].soft_pad->materials->tet_material, thumb.tet_layer);
  EXPECT_EQ(links[1].soft_pad->materials->materials[1].youngs_modulus, kSkin.youngs_modulus);

  // direct pad solves on the plane through the pad point, outward normal +z (toward the pad)
  PadContactProblem p;
  p.material = kTissue;
  p.model = fem::MaterialModel::kNeoHookean;
  p.surface = fem::RigidSurface::plane(fem::RigidPlane{thumb.pad_point, Vec3::UnitZ()});
  p.contact_point = thumb.pad_point;
  p.normal_force = 0.5 * o.grip_force;
  p.friction_coefficient = o.friction_coefficient;
  p.max_iterations = scene.fem.max_iterations;
  p.load_steps = o.load_steps;
  const PadContactSolution single = solve_pad_contact(thumb.mesh, p);
  p.materials = std::make_shared<fem::MaterialField>(
      fem::MaterialField{{kTissue, kTissue}, thumb.tet_layer});
  const PadContactSolution copies = solve_pad_contact(thumb.mesh, p);
  p.materials = links[1].soft_pad->materials;
  const PadContactSolution layered = solve_pad_contact(thumb.mesh, p);
  ASSERT_TRUE(single.converged() && copies.converged() && layered.converged());
  std::printf("pad at %.2f N: contact radius single %.4f mm, two copies %.4f mm, skin %.4f mm\n",
              p.normal_force, 1e3 * single.contact_radius, 1e3 * copies.contact_radius,
              1e3 * layered.contact_radius);
  // (1) bit-identical
  EXPECT_EQ(copies.iterations, single.iterations);
  EXPECT_EQ(copies.approach, single.approach);
  EXPECT_EQ(copies.contact_radius, single.contact_radius);
  EXPECT_EQ(copies.e_z, single.e_z);
  EXPECT_EQ((copies.displacement_in_pad - single.displacement_in_pad).cwiseAbs().maxCoeff(), 0.0);
  // the skin stiffens the pad
  EXPECT_LT(layered.contact_radius, single.contact_radius);
  EXPECT_LT(layered.approach, single.approach);

  // (2) the pipeline
  const GraspAnalysis a = analyze_grasp(scene);
  ASSERT_EQ(a.detection.contacts.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(a.fem[i].has_value());
    const PadContactSolution& s = a.fem[i]->solution;
    ASSERT_TRUE(s.converged()) << i;
    std::printf("pinch contact %zu (%s): radius %.4f mm, e_z %.4f mm%s\n", i,
                a.detection.contacts[i].link_name.c_str(), 1e3 * s.contact_radius, 1e3 * s.e_z,
                s.reused ? " (reused)" : "");
    EXPECT_NEAR(s.contact_radius, layered.contact_radius, 1e-6 * layered.contact_radius) << i;
    EXPECT_NEAR(s.e_z, layered.e_z, 1e-6 * layered.e_z) << i;
  }
  EXPECT_TRUE(a.complete());
}

}  // namespace
}  // namespace softgrasp::grasp
