// Locking-free elements (issue 7 item 1): the averaged nodal pressure (ANP) tet against linear
// tets at ν → 0.5 (REFERENCES §4), its exact gradient and tangent, and the element choice.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/material/averaged_nodal_pressure.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

// A k×k×k block of unit cubes (edge 1 cm), 6 Kuhn tets each, bottom face fixed: interior,
// face, edge and corner nodes have different numbers of tets around them.
TetMesh kuhn_block(int k) {
  const int m = k + 1;
  auto id = [m](int x, int y, int z) { return x + m * (y + m * z); };
  PointMatrix nodes(m * m * m, 3);
  for (int z = 0; z < m; ++z)
    for (int y = 0; y < m; ++y)
      for (int x = 0; x < m; ++x) nodes.row(id(x, y, z)) << 0.01 * x, 0.01 * y, 0.01 * z;
  constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  TetMatrix tets(6 * k * k * k, 4);
  int t = 0;
  for (int z = 0; z < k; ++z)
    for (int y = 0; y < k; ++y)
      for (int x = 0; x < k; ++x)
        for (const auto& perm : kPerm) {
          int c[3] = {x, y, z};
          tets(t, 0) = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            tets(t, s + 1) = id(c[0], c[1], c[2]);
          }
          const Vec3 p0 = nodes.row(tets(t, 0)).transpose();
          if (signed_tet_volume(p0, nodes.row(tets(t, 1)).transpose(),
                                nodes.row(tets(t, 2)).transpose(),
                                nodes.row(tets(t, 3)).transpose()) < 0) {
            std::swap(tets(t, 2), tets(t, 3));
          }
          ++t;
        }
  std::vector<int> fixed;
  for (int y = 0; y < m; ++y)
    for (int x = 0; x < m; ++x) fixed.push_back(id(x, y, 0));
  return TetMesh(nodes, tets, fixed);
}

Eigen::VectorXd random_field(Eigen::Index size, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::VectorXd u(size);
  for (Eigen::Index i = 0; i < size; ++i) u(i) = scale * uni(rng);
  return u;
}

PointMatrix as_rows(const Eigen::VectorXd& u) {
  PointMatrix p(u.size() / 3, 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i) p.row(i) = u.segment<3>(3 * i).transpose();
  return p;
}

TEST(FemLockingElement, NamesParsingAndAutomaticChoice) {
  EXPECT_STREQ(to_string(ElementKind::kAuto), "auto");
  EXPECT_STREQ(to_string(ElementKind::kLinearTet), "linear-tet");
  EXPECT_STREQ(to_string(ElementKind::kAveragedNodalPressure), "anp");
  for (ElementKind k :
       {ElementKind::kAuto, ElementKind::kLinearTet, ElementKind::kAveragedNodalPressure}) {
    EXPECT_EQ(parse_element_kind(to_string(k)), k);
  }
  testing::expect_invalid([] { parse_element_kind("fbar", "--element"); },
                          {"--element", "auto, linear-tet or anp", "\"fbar\""});
  testing::expect_invalid([] { parse_element_kind(""); }, {"element", "\"\""});
  EXPECT_EQ(resolve_element_kind(ElementKind::kAuto, 0.45), ElementKind::kLinearTet);
  EXPECT_EQ(resolve_element_kind(ElementKind::kAuto, 0.4501), ElementKind::kAveragedNodalPressure);
  EXPECT_EQ(resolve_element_kind(ElementKind::kLinearTet, 0.499), ElementKind::kLinearTet);
  EXPECT_EQ(resolve_element_kind(ElementKind::kAveragedNodalPressure, 0.3),
            ElementKind::kAveragedNodalPressure);
  EXPECT_TRUE(locking_warning(ElementKind::kLinearTet, 0.45).empty());
  EXPECT_TRUE(locking_warning(ElementKind::kAuto, 0.49).empty());
  EXPECT_TRUE(locking_warning(ElementKind::kAveragedNodalPressure, 0.49).empty());
  const std::string w = locking_warning(ElementKind::kLinearTet, 0.49);
  EXPECT_NE(w.find("0.49"), std::string::npos) << w;
  EXPECT_NE(w.find("anp"), std::string::npos) << w;
}

// Finite differences of the body energy (force) and force (tangent) of the ANP element.
void expect_consistent_tangent(const TetMesh& mesh, const ElasticMaterial& material,
                               MaterialModel model, const Eigen::VectorXd& u) {
  const BodyResponse r = compute_anp_body_response(mesh, material, model, u, true);
  ASSERT_TRUE(r.valid);
  const Eigen::MatrixXd K = Eigen::MatrixXd(r.tangent);
  // central differences: truncation O(h²) ~ 1e-12 relative at h = 1e-8 m against 1 cm tets,
  // round-off ~ ε·E/h ~ 1e-8 relative; 1e-6 leaves a margin of 100
  const double h = 1e-8;
  double worst_force = 0.0;
  double worst_tangent = 0.0;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    Eigen::VectorXd up = u;
    Eigen::VectorXd um = u;
    up(k) += h;
    um(k) -= h;
    const BodyResponse p = compute_anp_body_response(mesh, material, model, up, false);
    const BodyResponse q = compute_anp_body_response(mesh, material, model, um, false);
    ASSERT_TRUE(p.valid && q.valid);
    worst_force = std::max(worst_force, std::abs((p.energy - q.energy) / (2 * h) - r.force(k)));
    const Eigen::VectorXd column = (p.force - q.force) / (2 * h);
    worst_tangent = std::max(worst_tangent, (column - K.col(k)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst_force, 1e-6 * r.force.lpNorm<Eigen::Infinity>()) << to_string(model);
  EXPECT_LT(worst_tangent, 1e-6 * K.lpNorm<Eigen::Infinity>()) << to_string(model);
  EXPECT_LT((K - K.transpose()).lpNorm<Eigen::Infinity>(), 1e-10 * K.lpNorm<Eigen::Infinity>());
}

TEST(FemLockingElement, AnpForceIsTheEnergyGradientAndTangentItsJacobian) {
  const TetMesh mesh = kuhn_block(2);  // 27 nodes, 48 tets
  for (double nu : {0.3, 0.499}) {
    const ElasticMaterial material{1.0e6, nu};
    for (unsigned seed = 1; seed <= 2; ++seed) {
      // random displacements of 1 mm on 1 cm tets: strains of order 20 %
      const Eigen::VectorXd u = random_field(3 * mesh.num_nodes(), 1e-3, seed);
      expect_consistent_tangent(mesh, material, MaterialModel::kNeoHookean, u);
      expect_consistent_tangent(mesh, material, MaterialModel::kLinear, u);
    }
  }
}

TEST(FemLockingElement, AnpMatchesLinearTetsUnderUniformStrainAndRigidMotion) {
  const TetMesh mesh = kuhn_block(2);
  const ElasticMaterial material{1.0e6, 0.49};
  const Eigen::Index n = mesh.num_nodes();
  // an affine displacement u = A X: every tet has the same J, so J̄_a = J_e and both elements
  // have the same energy and forces (to round-off)
  Eigen::Matrix3d A;
  A << 0.05, 0.02, -0.01, 0.00, -0.03, 0.04, 0.01, 0.02, 0.06;
  Eigen::VectorXd u(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) u.segment<3>(3 * i) = A * mesh.nodes().row(i).transpose();
  for (MaterialModel model : {MaterialModel::kLinear, MaterialModel::kNeoHookean}) {
    const BodyResponse anp =
        compute_body_response(mesh, material, model, ElementKind::kAveragedNodalPressure, u, false);
    const BodyResponse tet =
        compute_body_response(mesh, material, model, ElementKind::kLinearTet, u, false);
    ASSERT_TRUE(anp.valid && tet.valid);
    EXPECT_NEAR(anp.energy, tet.energy, 1e-12 * tet.energy) << to_string(model);
    EXPECT_LT((anp.force - tet.force).norm(), 1e-10 * tet.force.norm()) << to_string(model);
  }
  // the exact volume change of the affine map: V (det(I + A) − 1); V = 8 cm³
  EXPECT_NEAR(compute_volume_change(mesh, as_rows(u)),
              mesh.volume() * ((Eigen::Matrix3d::Identity() + A).determinant() - 1.0),
              1e-12 * mesh.volume());
  EXPECT_NEAR(nodal_volumes(mesh).sum(), mesh.volume(), 1e-15);
  const Eigen::VectorXd ratios = nodal_volume_ratios(mesh, as_rows(u));
  EXPECT_LT((ratios.array() - (Eigen::Matrix3d::Identity() + A).determinant()).abs().maxCoeff(),
            1e-12);
  // a rigid motion (1 rad rotation and a translation): no energy, no force (neo-Hookean)
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(1.0, Vec3(1, -2, 1).normalized()).toRotationMatrix();
  Eigen::VectorXd rigid(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Vec3 X = mesh.nodes().row(i).transpose();
    rigid.segment<3>(3 * i) = Q * X - X + Vec3(0.01, 0.02, -0.03);
  }
  const BodyResponse moved =
      compute_anp_body_response(mesh, material, MaterialModel::kNeoHookean, rigid, false);
  const BodyResponse rest = compute_anp_body_response(mesh, material, MaterialModel::kNeoHookean,
                                                      Eigen::VectorXd::Zero(3 * n), true);
  const double k_scale = Eigen::MatrixXd(rest.tangent).lpNorm<Eigen::Infinity>();
  // energy ~ K u², force ~ K u: round-off of 1e-16 relative against u ~ 1 cm
  EXPECT_LT(std::abs(moved.energy), 1e-12 * k_scale * 1e-4);
  EXPECT_LT(moved.force.lpNorm<Eigen::Infinity>(), 1e-12 * k_scale * 1e-2);
  // at rest the neo-Hookean tangent is the linear ANP stiffness, which has the 6 rigid motions
  // in its null space
  const Eigen::SparseMatrix<double> K =
      assemble_stiffness(mesh, material, ElementKind::kAveragedNodalPressure);
  EXPECT_LT(Eigen::MatrixXd(rest.tangent - K).lpNorm<Eigen::Infinity>(), 1e-12 * k_scale);
  Eigen::VectorXd rotation(3 * n);
  for (Eigen::Index i = 0; i < n; ++i)
    rotation.segment<3>(3 * i) = Vec3(0.3, -0.2, 0.9).cross(Vec3(mesh.nodes().row(i).transpose()));
  EXPECT_LT((K * rotation).lpNorm<Eigen::Infinity>(), 1e-12 * k_scale * 1e-2);
  // rejections
  testing::expect_invalid(
      [&] {
        compute_anp_body_response(mesh, material, MaterialModel::kLinear, Eigen::VectorXd(5),
                                  false);
      },
      {"compute_anp_body_response", "81", "5"});
  testing::expect_invalid(
      [&] {
        compute_anp_body_response(mesh, ElasticMaterial{1e6, 0.5}, MaterialModel::kLinear, u,
                                  false);
      },
      {"poissons_ratio", "0.5"});
  testing::expect_invalid([&] { compute_volume_change(mesh, PointMatrix(3, 3)); },
                          {"compute_volume_change", "27", "3 rows"});
  testing::expect_invalid([&] { nodal_volume_ratios(mesh, PointMatrix(2, 3)); },
                          {"nodal_volume_ratios", "27", "2 rows"});
  // an inverted neighbourhood is reported, not a number
  Eigen::VectorXd crushed = Eigen::VectorXd::Zero(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) crushed(3 * i + 2) = -1.5 * mesh.nodes()(i, 2);
  EXPECT_FALSE(
      compute_anp_body_response(mesh, material, MaterialModel::kNeoHookean, crushed, false).valid);
}

// ---- Hertz at ν → 0.5 ------------------------------------------------------------------------

constexpr double kRadius = 0.01;   // R = 10 mm
constexpr double kYoungs = 1.0e6;  // E = 1 MPa
constexpr double kForce = 0.05;    // F = 0.05 N: a/R ≈ 0.066, small strain
constexpr double kMu = 0.5;

RigidPlane plane_below_pole() {
  RigidPlane p;
  p.point = Vec3(0, 0, -kRadius);
  p.normal = Vec3::UnitZ();
  return p;
}

// The hemisphere graded for the Hertz radius at ν, 3 elements across it (≈ 2.3k nodes: the ANP
// tangent's two-ring stencil makes each factorization ≈ 7× a linear-tet one).
TetMesh hertz_mesh(double nu) {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius = hertz_sphere_on_plane(kRadius, kYoungs, nu, kForce).contact_radius;
  o.elements_across_contact = 3.0;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

// One ν: the default (auto → ANP) neo-Hookean Newton solve, the linear ANP Newton solve and the
// linear-tet condensed solve on the same mesh.
struct LockingCase {
  double nu = 0.0;
  HertzContact hertz;
  std::unique_ptr<NewtonContactSolver> newton;
  PlaneContactResult anp;         // neo-Hookean, ElementKind::kAuto
  PlaneContactResult anp_linear;  // linear material, ElementKind::kAuto
  PlaneContactResult tet;         // LinearContactSolver (linear tets)
  double cap_volume = 0.0;  // π δ_H² R: the volume the plane sweeps into the undeformed ball
};

double error(double value, double reference) { return value / reference - 1.0; }

void print(const char* what, const LockingCase& c, const PlaneContactResult& r,
           const TetMesh& mesh) {
  std::printf(
      "nu %.3f %-24s %s, %d it, %d factorizations, a %+.2f %%, tau_max %+.2f %%, delta %+.2f %%, "
      "p_peak %+.1f %%, dV/V_cap %+.4f, %.1f s\n",
      c.nu, what, to_string(r.status), r.iterations, r.linear_solves,
      100 * error(r.patch.contact_radius, c.hertz.contact_radius),
      100 * error(r.patch.max_torque, kMu * c.hertz.max_torque_per_mu),
      100 * error(r.approach, c.hertz.approach),
      100 * error(r.patch.peak_pressure, c.hertz.peak_pressure),
      compute_volume_change(mesh, r.displacement) / c.cap_volume, r.solve_seconds);
}

class FemLockingHertz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    for (double nu : {0.49, 0.499}) {
      auto c = std::make_unique<LockingCase>();
      c->nu = nu;
      const ElasticMaterial material{kYoungs, nu};
      c->hertz = hertz_sphere_on_plane(kRadius, kYoungs, nu, kForce);
      c->cap_volume = std::numbers::pi * c->hertz.approach * c->hertz.approach * kRadius;
      const TetMesh mesh = hertz_mesh(nu);
      c->newton = std::make_unique<NewtonContactSolver>(mesh, material);
      NewtonContactOptions o;
      o.normal_force = kForce;
      o.friction_coefficient = kMu;
      c->anp = c->newton->solve(plane_below_pole(), o);
      o.material_model = MaterialModel::kLinear;
      c->anp_linear = c->newton->solve(plane_below_pole(), o);
      LinearContactSolver linear(mesh, material);
      PlaneContactOptions lo;
      lo.normal_force = kForce;
      lo.friction_coefficient = kMu;
      c->tet = linear.solve(plane_below_pole(), lo);
      std::printf("nu %.3f: %ld nodes, %ld tets, Hertz a = %.4f mm (a/R = %.3f)\n", nu,
                  static_cast<long>(mesh.num_nodes()), static_cast<long>(mesh.num_tets()),
                  1e3 * c->hertz.contact_radius, c->hertz.contact_radius / kRadius);
      print("anp neo-Hookean (auto)", *c, c->anp, mesh);
      print("anp linear (auto)", *c, c->anp_linear, mesh);
      print("linear tets (condensed)", *c, c->tet, mesh);
      cases().push_back(std::move(c));
    }
  }
  static void TearDownTestSuite() { cases().clear(); }
  static std::vector<std::unique_ptr<LockingCase>>& cases() {
    static std::vector<std::unique_ptr<LockingCase>> all;
    return all;
  }
};

TEST_F(FemLockingHertz, DefaultElementMatchesHertzWhereLinearTetsLock) {
  // measured (R = 10 mm, E = 1 MPa, F = 0.05 N, 2.3k nodes; a, τ_max = (3π/16)μFa against Hertz):
  //   ν = 0.49:  anp neo-Hookean a −0.84 %, τ −1.75 %; anp linear a −0.9 %;
  //              linear tets a −8.70 %, τ −4.83 %
  //   ν = 0.499: anp neo-Hookean a −1.27 %, τ −2.04 %; anp linear a −1.41 %, τ −1.98 %;
  //              linear tets a −15.91 %, τ −6.23 %
  // 3 % is the target (the ν = 0.3 solves on this mesh family plateau at −1…−2 %,
  // docs/fem.md); linear tets are checked to miss by more than 2× that
  for (const auto& c : cases()) {
    SCOPED_TRACE(c->nu);
    for (const PlaneContactResult* r : {&c->anp, &c->anp_linear}) {
      ASSERT_EQ(r->status, SolveStatus::kConverged) << to_string(r->status);
      EXPECT_EQ(r->element, ElementKind::kAveragedNodalPressure);
      EXPECT_TRUE(r->warning.empty()) << r->warning;
      EXPECT_NEAR(r->patch.contact_radius / c->hertz.contact_radius, 1.0, 0.03);
      EXPECT_NEAR(r->patch.max_torque / (kMu * c->hertz.max_torque_per_mu), 1.0, 0.03);
    }
    // small strain: the neo-Hookean and linear ANP solves agree (a/R = 0.066: to ~(a/R)²)
    EXPECT_NEAR(c->anp.patch.contact_radius / c->anp_linear.patch.contact_radius, 1.0, 0.01);
    EXPECT_NEAR(c->anp.approach / c->anp_linear.approach, 1.0, 0.01);
    ASSERT_EQ(c->tet.status, SolveStatus::kConverged);
    EXPECT_EQ(c->tet.element, ElementKind::kLinearTet);
    EXPECT_LT(c->tet.patch.contact_radius / c->hertz.contact_radius, c->nu < 0.495 ? 0.94 : 0.88);
  }
  // linear tets in the same Newton solver lock the same way, and say so
  const LockingCase& c = *cases().back();
  NewtonContactOptions o;
  o.normal_force = kForce;
  o.friction_coefficient = kMu;
  o.element = ElementKind::kLinearTet;
  const PlaneContactResult tet = c.newton->solve(plane_below_pole(), o);
  print("linear tets neo-Hookean", c, tet, c.newton->mesh());
  ASSERT_EQ(tet.status, SolveStatus::kConverged);
  EXPECT_EQ(tet.element, ElementKind::kLinearTet);
  EXPECT_NE(tet.warning.find("lock"), std::string::npos) << tet.warning;
  EXPECT_LT(tet.patch.contact_radius / c.hertz.contact_radius, 0.88);
}

TEST_F(FemLockingHertz, VolumeChangeVanishesAsOneOverTheBulkModulus) {
  // ΔV = ∫ tr ε = ∫ p / κ over the body: as ν → 0.5 the stresses converge and κ = E/(3(1 − 2ν))
  // grows, so ΔV(0.499) / ΔV(0.49) → κ(0.49)/κ(0.499) = 0.002/0.02 = 0.1. Measured (ΔV / V_cap,
  // V_cap = π δ_H² R): anp −0.2634 and −0.0271 (ratio 0.103); linear tets −0.2717 and −0.0343
  // (ratio 0.126: their locked pressure field is not converged); linear tets at ν = 0.3 on the
  // same mesh: −4.72 (compressible: the body loses more volume than the plane sweeps into it)
  const LockingCase& c49 = *cases()[0];
  const LockingCase& c499 = *cases()[1];
  const double dv49 = compute_volume_change(c49.newton->mesh(), c49.anp.displacement);
  const double dv499 = compute_volume_change(c499.newton->mesh(), c499.anp.displacement);
  EXPECT_LT(dv49, 0.0);
  EXPECT_LT(dv499, 0.0);
  // 10 %: E* differs by 1 % between the two ν and the meshes differ slightly (graded for each a)
  EXPECT_NEAR((dv499 / c499.cap_volume) / (dv49 / c49.cap_volume), 0.1, 0.01);
  EXPECT_LT(std::abs(dv499), 0.05 * c499.cap_volume);
  // the pressed fingertip keeps its volume: every node's J̄ within 1e-3 of 1 at ν = 0.499
  const Eigen::VectorXd J = nodal_volume_ratios(c499.newton->mesh(), c499.anp.displacement);
  EXPECT_LT((J.array() - 1.0).abs().maxCoeff(), 1e-3);
  // the compressible reference: linear tets at ν = 0.3 on the ν = 0.499 mesh
  LinearContactSolver compressible(c499.newton->mesh(), ElasticMaterial{kYoungs, 0.3});
  PlaneContactOptions lo;
  lo.normal_force = kForce;
  const PlaneContactResult r = compressible.solve(plane_below_pole(), lo);
  ASSERT_EQ(r.status, SolveStatus::kConverged);
  const double dv3 = compute_volume_change(c499.newton->mesh(), r.displacement);
  std::printf(
      "dV / V_cap: nu 0.3 linear tets %+.4f; nu 0.49 anp %+.4f tets %+.4f; nu 0.499 anp "
      "%+.4f tets %+.4f\n",
      dv3 / c499.cap_volume, dv49 / c49.cap_volume,
      compute_volume_change(c49.newton->mesh(), c49.tet.displacement) / c49.cap_volume,
      dv499 / c499.cap_volume,
      compute_volume_change(c499.newton->mesh(), c499.tet.displacement) / c499.cap_volume);
  EXPECT_LT(std::abs(dv499), 0.02 * std::abs(dv3));
}

TEST_F(FemLockingHertz, ForceBalanceNoPenetrationAndComplementarity) {
  for (const auto& c : cases()) {
    SCOPED_TRACE(c->nu);
    const TetMesh& mesh = c->newton->mesh();
    const PlaneContactResult& r = c->anp;
    ASSERT_EQ(r.status, SolveStatus::kConverged);
    // Σλ = F is Newton's δ equation, solved to the tolerance 1e-9 F
    EXPECT_NEAR(r.traction.sum(), kForce, 1e-9 * kForce);
    // the internal forces of the converged state: on free nodes they balance the contact forces
    // λ_i m; summed over all nodes they vanish (the ANP energy is translation invariant), so the
    // fixed nodes' reactions carry −F m
    Eigen::VectorXd u(3 * mesh.num_nodes());
    for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i)
      u.segment<3>(3 * i) = r.displacement.row(i).transpose();
    const BodyResponse body =
        compute_body_response(mesh, ElasticMaterial{kYoungs, c->nu}, MaterialModel::kNeoHookean,
                              ElementKind::kAveragedNodalPressure, u, false);
    ASSERT_TRUE(body.valid);
    Vec3 reaction = Vec3::Zero();
    double worst_free = 0.0;
    for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
      const Vec3 f = body.force.segment<3>(3 * i);
      if (mesh.is_fixed(static_cast<int>(i))) {
        reaction += f;
      } else {
        worst_free = std::max(worst_free, (f - r.traction(i) * Vec3::UnitZ()).norm());
      }
    }
    // residual tolerance 1e-9 F per DoF; the sum over ~2k nodes stays below 1e-7 F
    EXPECT_LT(worst_free, 1e-8 * kForce);
    EXPECT_LT((reaction + kForce * Vec3::UnitZ()).norm(), 1e-7 * kForce);
    const double delta = r.approach;
    for (int i : mesh.boundary_nodes()) {
      if (mesh.is_fixed(i)) continue;
      EXPECT_GE(r.gap(i), -1e-9 * delta) << i;
      EXPECT_GE(r.traction(i), 0.0) << i;
      if (r.traction(i) > 0.0) {
        EXPECT_LE(std::abs(r.gap(i)), 1e-9 * delta) << i;
      }
    }
  }
}

}  // namespace
}  // namespace softgrasp::fem
