// The view document (docs/viewer.md; softgrasp/io/view_document.hpp) of the built-in DLR-style
// cube grasp checked against independent facts — forward kinematics, force conservation on the
// pads, hull containment, epsilon as the hull's inradius, eq. 3 along a grip sweep. The commands
// that write and read it (`export-scene`, `view --html`, `serve`): tests/viewer/.

#include "softgrasp/io/view_document.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "softgrasp/grasp/grip_sweep.hpp"
#include "softgrasp/io/scene_file.hpp"
#include "testing/analysed_view_scene.hpp"

namespace softgrasp::io {
namespace {

using json = nlohmann::json;
using ::testing::HasSubstr;

// Bulk arrays in the document keep 7 significant digits (src/softgrasp_io/view/view_document.cpp):
// relative ≤ 5e-7.
constexpr double kRounding = 1e-6;

using Analysed = testing::AnalysedViewScene;
const std::string& scene_path() { return testing::coarse_view_scene_path(); }
const Analysed& builtin() { return testing::coarse_view_scene(); }

Vec3 vec3(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

Eigen::Isometry3d pose(const json& j) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = vec3(j["position"]);
  const json& q = j["quaternion"];
  X.linear() = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                  q[3].get<double>())
                   .toRotationMatrix();
  return X;
}

TEST(ViewDocument, HeaderAndShape) {
  const json& d = builtin().doc;
  EXPECT_EQ(d["format"], "softgrasp.view");
  EXPECT_EQ(d["version"], 1);
  EXPECT_EQ(d["scene"]["source"], scene_path());
  EXPECT_EQ(d["contacts"].size(), 2u);  // the two distal pads pinch the cube
  EXPECT_EQ(d["models"].size(), 4u);    // pcwf, sfc, sfc_fem, finite_area
  EXPECT_EQ(d["pads"].size(), 2u);
  EXPECT_TRUE(d["complete"].get<bool>());
  EXPECT_TRUE(d["sweep"].is_null());
  EXPECT_NO_THROW(validate_view_document(d, "doc"));
}

TEST(ViewDocument, TheBuiltInSceneIsTheExampleFile) {
  const grasp::Scene b = builtin_view_scene();
  const grasp::Scene e =
      io::read_scene_file(std::string(SOFTGRASP_SOURCE_DIR) + "/examples/scene_dlr_cube.json");
  EXPECT_EQ(b.name, e.name);
  EXPECT_EQ(b.hand.name(), e.hand.name());
  EXPECT_EQ(b.object.name(), e.object.name());
  EXPECT_EQ(b.object_pose.matrix(), e.object_pose.matrix());
  EXPECT_EQ(b.joints.close_until_contact, e.joints.close_until_contact);
  EXPECT_EQ(b.grip.total, e.grip.total);
  ASSERT_EQ(b.models.size(), e.models.size());
  for (std::size_t k = 0; k < b.models.size(); ++k) {
    EXPECT_EQ(b.models[k].model, e.models[k].model);
    EXPECT_EQ(b.models[k].e_z, e.models[k].e_z);
  }
  EXPECT_EQ(b.compute_volumes, e.compute_volumes);
  EXPECT_EQ(b.fem.elements_across_contact, e.fem.elements_across_contact);
}

TEST(ViewDocument, LinkPosesAreTheForwardKinematicsOfTheDocumentsDofValues) {
  const Analysed& a = builtin();
  const hand::Hand& hand = a.scene.hand;
  Eigen::VectorXd q(hand.num_dofs());
  for (std::size_t k = 0; k < hand.dofs().size(); ++k) {
    const json& dof = a.doc["hand"]["dofs"][k];
    ASSERT_EQ(dof["name"], hand.dofs()[k].name);
    q(static_cast<Eigen::Index>(k)) = dof["value"].get<double>();
    EXPECT_LE(dof["min"].get<double>(), dof["value"].get<double>());
    EXPECT_GE(dof["max"].get<double>(), dof["value"].get<double>());
  }
  const std::vector<Eigen::Isometry3d> X = hand.link_poses(a.scene.hand_pose, q);
  for (std::size_t l = 0; l < X.size(); ++l) {
    const json& link = a.doc["hand"]["links"][l];
    const Eigen::Isometry3d D = pose(link["pose"]);
    // full-precision doubles and a unit quaternion: round-off
    EXPECT_NEAR((D.matrix() - X[l].matrix()).norm(), 0.0, 1e-12) << link["name"];
    // the first vertex of the link's geometry, placed by FK (7 digits on ~0.2 m: 2e-8 m)
    if (!hand.links()[l].geometry.empty()) {
      const Vec3 v0 = X[l] * Vec3(hand.links()[l].geometry[0].vertices().row(0).transpose());
      const json& vs = link["mesh"]["vertices"];
      EXPECT_NEAR((Vec3(vs[0], vs[1], vs[2]) - v0).norm(), 0.0, 1e-7);
    }
  }
}

TEST(ViewDocument, ContactsAreInTheWorldFrame) {
  const Analysed& a = builtin();
  const Eigen::Isometry3d X_WO = pose(a.doc["object"]["pose"]);
  for (std::size_t i = 0; i < a.analysis.detection.contacts.size(); ++i) {
    const json& c = a.doc["contacts"][i];
    const grasp::DetectedContact& d = a.analysis.detection.contacts[i];
    EXPECT_NEAR((vec3(c["point"]) - X_WO * d.position).norm(), 0.0, 1e-12);
    const Vec3 n = vec3(c["normal"]), t1 = vec3(c["tangent1"]), t2 = vec3(c["tangent2"]);
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_NEAR((t1.cross(t2) - n).norm(), 0.0, 1e-12);  // REFERENCES §1: t1 × t2 = n
    // the normal points into the cube: toward its centre
    EXPECT_GT(n.dot(vec3(a.doc["object"]["centroid"]) - vec3(c["point"])), 0.0);
    // the FEM pressure centre lies on the cube's face (|x| = L/2 in O), 7 digits aside
    const Vec3 cop = X_WO.inverse() * vec3(c["fem"]["pressure_center"]);
    EXPECT_NEAR(std::abs(cop.x()), 0.025, 1e-12);
  }
}

TEST(ViewDocument, PadPressureTimesAreaIsTheNormalForce) {
  const json& d = builtin().doc;
  for (const json& pad : d["pads"]) {
    ASSERT_FALSE(pad["contact"].is_null());
    const json& v = pad["mesh"]["vertices"];
    const json& t = pad["mesh"]["triangles"];
    const json& p = pad["pressure"];
    ASSERT_EQ(v.size(), 3 * p.size());
    ASSERT_EQ(pad["displacement"].size(), v.size());
    // lumped areas from the document's own mesh (a third of each triangle per corner)
    std::vector<double> area(p.size(), 0.0);
    for (std::size_t f = 0; f < t.size(); f += 3) {
      Vec3 x[3];
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = t[f + static_cast<std::size_t>(k)].get<std::size_t>();
        x[k] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      }
      const double third = (x[1] - x[0]).cross(x[2] - x[0]).norm() / 6.0;
      for (int k = 0; k < 3; ++k) area[t[f + static_cast<std::size_t>(k)].get<std::size_t>()] += third;
    }
    double force = 0.0;
    double max_p = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      force += p[i].get<double>() * area[i];
      max_p = std::max(max_p, p[i].get<double>());
    }
    const double f_n = d["contacts"][pad["contact"].get<std::size_t>()]["normal_force"];
    // Σλ_i = f_n on the cube's flat face (exact in the solve); pressures and coordinates keep
    // 7 digits, areas get ~3e-7 from 1e-4 m edges rounded at 2e-8 m: 1e-5 relative is generous
    EXPECT_NEAR(force, f_n, 1e-5 * f_n);
    EXPECT_NEAR(pad["max_pressure"].get<double>(), max_p, kRounding * max_p);
  }
}

// Every hull of the document: facets contain every point, min offset = ε; returns the count.
int check_hulls(const json& d) {
  int hulls = 0;
  for (const json& m : d["models"]) {
    for (const char* space : {"l1", "linf"}) {
      const json& h = m["gws"][space];
      if (h.is_null()) {
        EXPECT_FALSE(m["gws"][std::string("reason_") + space].get<std::string>().empty());
        continue;
      }
      ++hulls;
      double inradius = INFINITY;
      for (const json& f : h["facets"]) {
        Vec6 n;
        for (int k = 0; k < 6; ++k) n(k) = f["normal"][static_cast<std::size_t>(k)];
        const double b = f["offset"];
        inradius = std::min(inradius, b);
        EXPECT_NEAR(n.norm(), 1.0, 1e-6);
        for (const json& p : h["points"]) {
          Vec6 x;
          for (int k = 0; k < 6; ++k) x(k) = p[static_cast<std::size_t>(k)];
          // 7-digit coordinates of unit-scale wrenches: 1e-6 of slack
          EXPECT_LE(n.dot(x), b + 1e-6);
        }
      }
      // ε is the distance from the origin to the nearest facet (the exact hull of the same
      // generating points; the support-function epsilon is exact to its 1e-9 tolerance)
      const double eps = m["quality"][space]["epsilon"];
      if (m["quality"][space]["force_closure"].get<bool>()) {
        EXPECT_NEAR(inradius, eps, 1e-6) << m["model"] << " " << space;
      } else {
        EXPECT_LE(inradius, 1e-9) << m["model"] << " " << space;  // the origin is not interior
      }
    }
  }
  return hulls;
}

TEST(ViewDocument, HullFacetsContainEveryPointAndGiveEpsilon) {
  const json& d = builtin().doc;
  // the L1 hulls of sfc, sfc_fem, finite_area; two point contacts span only 5 dimensions, and
  // every L∞ sum exceeds the 1000-point limit (41² for sfc)
  EXPECT_EQ(check_hulls(d), 3);
  EXPECT_THAT(d["models"][0]["gws"]["reason_l1"].get<std::string>(), HasSubstr("no interior"));
  EXPECT_THAT(d["models"][1]["gws"]["reason_linf"].get<std::string>(),
              HasSubstr("1681 generating points exceed max_hull_points (1000)"));
  // soft fingers with 8-point ellipsoids: the L∞ sum has 9² = 81 points and gets its hull
  grasp::Scene s = builtin().scene;
  s.models = {{grasp::ModelChoice::kSoftFinger, 0.002}};
  s.wrench_sets.ellipsoid_points = 8;
  const json small = make_view_document(s, grasp::analyze_grasp(s), {"test", "test"});
  ASSERT_FALSE(small["models"][0]["gws"]["linf"].is_null()) << small["models"][0]["gws"];
  EXPECT_EQ(check_hulls(small), 2);
}

TEST(ViewDocument, WorstWrenchIsEpsilonTimesTheUnitWorstDirection) {
  for (const json& m : builtin().doc["models"]) {
    for (const char* space : {"l1", "linf"}) {
      const json& q = m["quality"][space];
      const double eps = q["epsilon"];
      Vec6 u, w;
      for (int k = 0; k < 6; ++k) {
        u(k) = q["worst_direction"][static_cast<std::size_t>(k)];
        w(k) = q["worst_wrench"][static_cast<std::size_t>(k)];
      }
      EXPECT_NEAR(u.norm(), 1.0, 1e-9);
      EXPECT_NEAR((w - eps * u).norm(), 0.0, 1e-15);
    }
  }
}

// (the totals and the re-analyses themselves: tests/grasp/grip_sweep_test.cpp)
TEST(ViewDocument, SweepTorquesFollowEquationThree) {
  const Analysed& a = builtin();
  const grasp::GripSweep s = grasp::compute_grip_sweep(a.scene, a.analysis, {4.0, 16.0});
  const json d = make_view_document(a.scene, a.analysis, {"built-in", "test"}, &s);
  const json& w = d["sweep"];
  ASSERT_EQ(w["normal_force"].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const double f_n = w["normal_force"][k].get<double>() / 2.0;  // split over two contacts
    for (std::size_t c = 0; c < 2; ++c) {
      // eq. 3: τ_max = μ f_n e_z (μ = 1, rubber on plastic)
      EXPECT_NEAR(w["max_torque"][k][c].get<double>(), f_n * w["e_z"][k][c].get<double>(),
                  1e-15);
    }
  }
  // a larger patch at the larger force: e_z grows (paper Fig. 3)
  EXPECT_GT(w["e_z"][1][0].get<double>(), w["e_z"][0][0].get<double>());
  EXPECT_EQ(w["epsilon_l1"]["finite_area"].size(), 2u);
  // the document carries the sweep's own numbers, unrounded scalars
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(w["normal_force"][k].get<double>(), s.totals[k]);
    for (std::size_t c = 0; c < 2; ++c) {
      EXPECT_EQ(w["e_z"][k][c].get<double>(), s.analyses[k].fem[c]->solution.e_z);
      EXPECT_EQ(w["max_torque"][k][c].get<double>(), s.analyses[k].fem[c]->solution.max_torque);
    }
    EXPECT_EQ(w["epsilon_l1"]["finite_area"][k].get<double>(),
              s.analyses[k].evaluations[3].quality->l1.epsilon.epsilon);
  }
}

}  // namespace
}  // namespace softgrasp::io
