// Configurations of the GraspIt! DLR hand pinching the cube between two link3 tips
// (studies/dlr_hand_pinch.hpp), checked from the hand's own forward kinematics: the contact
// normals opposite and tilted by the site angle from the link axes, the sites on opposite faces,
// no hand geometry inside the cube; an impossible cube is reported, not faked. Skips without the
// shared GraspIt! models.
#include "softgrasp/studies/dlr_hand_pinch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/graspit.hpp"
#include "softgrasp/studies/paper_grid.hpp"

namespace softgrasp::studies {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = fs::path(SOFTGRASP_SHARED_DIR) / "graspit-models";

#define SKIP_WITHOUT_GRASPIT_MODELS() \
  if (!fs::exists(dlr_hand_file(kModels))) GTEST_SKIP() << "GraspIt! models not found at " << kModels

struct PinchCase {
  hand::Hand hand;
  LinkTipFit a, b;
  std::vector<LinkTipSolve> sites;  // sites only (no FEM): the search needs the sites
};

PinchCase pinch_case() {
  PinchCase s{io::read_graspit_robot(dlr_hand_file(kModels)), {}, {}, {}};
  const auto surface = [&](const char* name) {
    return s.hand.links()[static_cast<std::size_t>(s.hand.link_index(name))].geometry.at(0);
  };
  s.a = fit_link_tip(surface("chain0_link3"), "chain0_link3");
  s.b = fit_link_tip(surface("chain2_link3"), "chain2_link3");
  for (fem::PadLocation l : {fem::PadLocation::kFlat, fem::PadLocation::kIntermediate,
                             fem::PadLocation::kRound}) {
    LinkTipSolve site;
    site.normal_force = 5.0;
    site.site = fem::capsule_contact_site(s.a.capsule, l);
    s.sites.push_back(site);
  }
  return s;
}

TEST(StudiesDlrHandPinch, ReachesEveryLocationWithOpposedSitesAndNoCollision) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const PinchCase s = pinch_case();
  // the link geometry's tip is the link3.iv tip: the same shape (Coin's float coordinates)
  EXPECT_NEAR(s.a.capsule.cap_radius, fit_link_tip(dlr_link_tip_file(kModels)).capsule.cap_radius,
              1e-8);
  const double edge = 0.05;
  const std::vector<DlrPinch> pinches = find_dlr_pinches(s.hand, s.a, s.b, s.sites);
  ASSERT_EQ(pinches.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const DlrPinch& p = pinches[k];
    const fem::PadContactSite& site = s.sites[k].site;
    ASSERT_TRUE(p.found) << fem::to_string(site.location) << ": " << p.reason;
    EXPECT_EQ(p.location, site.location);
    EXPECT_LE(p.residual, 1e-7);
    // the sites on the faces' centres with the faces' normals (object frame)
    const Vec3 pa = p.tip_a_in_object * site.point;
    const Vec3 pb = p.tip_b_in_object * site.point;
    EXPECT_NEAR((pa - Vec3(edge / 2, 0, 0)).norm(), 0.0, 1e-6);
    EXPECT_NEAR((pb - Vec3(-edge / 2, 0, 0)).norm(), 0.0, 1e-6);
    EXPECT_NEAR((p.tip_a_in_object.linear() * site.normal + Vec3::UnitX()).norm(), 0.0, 2e-6);
    EXPECT_NEAR((p.tip_b_in_object.linear() * site.normal - Vec3::UnitX()).norm(), 0.0, 2e-6);
    // from the hand's own kinematics: the normal (−x of the cube, in the palm) makes the site's
    // angle with link A's tip axis: n · a = sin θ
    const auto poses = s.hand.link_poses(Eigen::Isometry3d::Identity(), p.dof_values);
    const Vec3 axis_a = poses[static_cast<std::size_t>(s.hand.link_index("chain0_link3"))].linear() *
                        s.a.axis_in_file;
    const Vec3 n_a = p.cube_in_palm.linear() * -Vec3::UnitX();
    EXPECT_NEAR(n_a.dot(axis_a), std::sin(site.angle), 2e-6);
    // the palm and both fingers stay out of the cube (0.1 mm, the search's threshold)
    const Eigen::Isometry3d to_cube = p.cube_in_palm.inverse();
    for (const char* name : {"palm", "chain0_link1", "chain0_link2", "chain0_link3",
                             "chain2_link1", "chain2_link2", "chain2_link3"}) {
      const int l = s.hand.link_index(name);
      for (const auto& m : s.hand.links()[static_cast<std::size_t>(l)].geometry) {
        for (Eigen::Index i = 0; i < m.vertices().rows(); ++i) {
          const Vec3 v =
              to_cube * (poses[static_cast<std::size_t>(l)] * Vec3(m.vertices().row(i).transpose()));
          EXPECT_GE(v.cwiseAbs().maxCoeff(), edge / 2 - 1e-4) << name << " vertex " << i;
        }
      }
    }
    // within the DOF limits
    for (Eigen::Index d = 0; d < s.hand.num_dofs(); ++d) {
      EXPECT_GE(p.dof_values(d), s.hand.dofs()[static_cast<std::size_t>(d)].lower);
      EXPECT_LE(p.dof_values(d), s.hand.dofs()[static_cast<std::size_t>(d)].upper);
    }
  }
  // deterministic
  const std::vector<DlrPinch> again = find_dlr_pinches(s.hand, s.a, s.b, s.sites);
  EXPECT_EQ(again[1].dof_values, pinches[1].dof_values);
}

TEST(StudiesDlrHandPinch, ACubeTooBigIsNotReachedAndSaysWhy) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const PinchCase s = pinch_case();
  DlrPinchOptions o;
  o.cube_edge = 0.6;  // wider than the hand can open
  o.starts = 20;
  const std::vector<DlrPinch> pinches = find_dlr_pinches(s.hand, s.a, s.b, {s.sites[1]}, o);
  ASSERT_EQ(pinches.size(), 1u);
  EXPECT_FALSE(pinches[0].found);
  EXPECT_NE(pinches[0].reason.find("no configuration"), std::string::npos) << pinches[0].reason;
  // its grid pad has no patch there, with the reason in every cell
  const GridPad pad = dlr_hand_grid_pad(pinches, {s.sites[1]});
  ASSERT_EQ(pad.patches.size(), 1u);
  EXPECT_NE(pad.patches[0].missing.find("does not reach"), std::string::npos);
  EXPECT_FALSE(pad.offsets);
}

TEST(StudiesDlrHandPinch, BadOptionsAndLinksAreRefused) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const PinchCase s = pinch_case();
  DlrPinchOptions o;
  o.cube_edge = 0.0;
  EXPECT_THROW(find_dlr_pinches(s.hand, s.a, s.b, s.sites, o), InvalidInput);
  o = {};
  o.starts = 0;
  EXPECT_THROW(find_dlr_pinches(s.hand, s.a, s.b, s.sites, o), InvalidInput);
  o = {};
  o.link_a = "chain0_link2";  // not a fingertip
  EXPECT_THROW(find_dlr_pinches(s.hand, s.a, s.b, s.sites, o), InvalidInput);
  o = {};
  o.link_b = "no_such_link";
  EXPECT_THROW(find_dlr_pinches(s.hand, s.a, s.b, s.sites, o), InvalidInput);
}

}  // namespace
}  // namespace softgrasp::studies
