#include "softgrasp/fem/material/material_field.hpp"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/material/averaged_nodal_pressure.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"

namespace softgrasp::fem {
namespace {

using testing::expect_invalid;

// The box [0, W] × [0, W] × [0, H] as nx × nx × nz cubes of 6 Kuhn tets each (conforming: every
// cube is cut the same way), the layer planes z = k H / nz on mesh faces.
TetMesh box(double W, double H, int nx, int nz, std::vector<int> fixed = {}) {
  const int px = nx + 1;
  auto id = [&](int i, int j, int k) { return i + px * (j + px * k); };
  PointMatrix nodes(px * px * (nz + 1), 3);
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j < px; ++j)
      for (int i = 0; i < px; ++i) nodes.row(id(i, j, k)) << W * i / nx, W * j / nx, H * k / nz;
  constexpr int kPerm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  TetMatrix tets(6 * nx * nx * nz, 4);
  int t = 0;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < nx; ++j) {
      for (int i = 0; i < nx; ++i) {
        for (const auto& perm : kPerm) {
          int v = 0;
          auto corner = [&](int bits) {
            return id(i + (bits & 1), j + ((bits >> 1) & 1), k + (bits >> 2));
          };
          tets(t, 0) = corner(0);
          for (int s = 0; s < 3; ++s) {
            v |= 1 << perm[s];
            tets(t, s + 1) = corner(v);
          }
          if (signed_tet_volume(
                  nodes.row(tets(t, 0)).transpose(), nodes.row(tets(t, 1)).transpose(),
                  nodes.row(tets(t, 2)).transpose(), nodes.row(tets(t, 3)).transpose()) < 0) {
            std::swap(tets(t, 2), tets(t, 3));
          }
          ++t;
        }
      }
    }
  }
  return TetMesh(nodes, tets, std::move(fixed));
}

// Tet t's centroid.
Vec3 centroid(const TetMesh& mesh, Eigen::Index t) {
  Vec3 c = Vec3::Zero();
  for (int a = 0; a < 4; ++a) c += mesh.nodes().row(mesh.tets()(t, a)).transpose() / 4.0;
  return c;
}

// ‖A − B‖_F / ‖B‖_F of two sparse matrices.
double relative_difference(const Eigen::SparseMatrix<double>& A,
                           const Eigen::SparseMatrix<double>& B) {
  return (A - B).norm() / B.norm();
}

const ElasticMaterial kTissue{0.1e6, 0.49};

// A field of copies of one material on the layers of `layer` (0/1 per tet).
MaterialField two_layers(const std::vector<int>& layer, const ElasticMaterial& inner,
                         const ElasticMaterial& outer) {
  return MaterialField{{inner, outer}, layer};
}

// (a) two layers of the same material are the single-material body: the stiffness of both
// elements, the neo-Hookean response at a random displacement (every tet stays valid: |∇u| ≲ 0.1).
// The tolerance 1e-12 is the brief's; the implementation shares one code path (the
// single-material functions are the uniform field), so the numbers agree to round-off or better.
TEST(FemMaterialField, SameMaterialInTwoLayersIsTheSingleMaterialBody) {
  const TetMesh mesh = box(1.0, 1.0, 3, 4, {0, 1, 2, 3});
  std::vector<int> layer(static_cast<std::size_t>(mesh.num_tets()));
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t)
    layer[static_cast<std::size_t>(t)] = centroid(mesh, t).z() > 0.5 ? 1 : 0;
  const MaterialField field = two_layers(layer, kTissue, kTissue);
  for (ElementKind e : {ElementKind::kLinearTet, ElementKind::kAveragedNodalPressure}) {
    EXPECT_LE(relative_difference(assemble_stiffness(mesh, field, e),
                                  assemble_stiffness(mesh, kTissue, e)),
              1e-12)
        << to_string(e);
  }
  EXPECT_LE(relative_difference(assemble_stiffness(mesh, field), assemble_stiffness(mesh, kTissue)),
            1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-0.02, 0.02);
  Eigen::VectorXd u(3 * mesh.num_nodes());
  for (Eigen::Index i = 0; i < u.size(); ++i) u(i) = uni(rng);
  for (MaterialModel model : {MaterialModel::kLinear, MaterialModel::kNeoHookean}) {
    for (ElementKind e : {ElementKind::kLinearTet, ElementKind::kAveragedNodalPressure}) {
      const BodyResponse a = compute_body_response(mesh, field, model, e, u, true);
      const BodyResponse b = compute_body_response(mesh, kTissue, model, e, u, true);
      ASSERT_TRUE(a.valid && b.valid);
      EXPECT_NEAR(a.energy, b.energy, 1e-12 * std::abs(b.energy));
      EXPECT_LE((a.force - b.force).norm(), 1e-12 * b.force.norm());
      EXPECT_LE(relative_difference(a.tangent, b.tangent), 1e-12);
    }
    const BodyResponse anp = compute_anp_body_response(mesh, field, model, u, false);
    EXPECT_NEAR(anp.energy, compute_anp_body_response(mesh, kTissue, model, u, false).energy,
                1e-12 * std::abs(anp.energy));
  }
}

// (b) patch test: a bar of two materials in series (z ∈ [0, L1] material 1, [L1, L1 + L2]
// material 2) in confined compression (rollers on the four sides, bottom held in z) under a
// uniform pressure p on the top. The exact solution is u = (0, 0, w(z)), w piecewise linear with
// strain −p / M_k in layer k (M = λ + 2μ, the constrained modulus), so the top moves by
// δ = p (L1/M1 + L2/M2): the series compliance. It lies in the P1 space with the interface on a
// mesh plane, so both elements reproduce it to the linear solve's round-off (the ANP element
// because each layer keeps its own nodal volume ratio at interface nodes; averaging λ or J̄
// across the interface would not). Checked to 1e-9 relative (conditioning of K at ν = 0.49,
// λ/μ ≈ 50, times the mesh's ≈ 10³ DoFs, far above 1e-16).
TEST(FemMaterialField, TwoMaterialBarInSeriesHasTheSeriesCompliance) {
  const double W = 0.01;
  const double L1 = 0.004;
  const double L2 = 0.008;
  const int nz = 6;  // planes every 2 mm: the interface z = 4 mm is a mesh plane
  const TetMesh mesh = box(W, L1 + L2, 2, nz);
  const ElasticMaterial soft{0.1e6, 0.49};
  const ElasticMaterial stiff{1.0e6, 0.3};
  MaterialField field{{soft, stiff}, {}};
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t)
    field.tet_material.push_back(centroid(mesh, t).z() > L1 ? 1 : 0);
  const double p = 1e3;  // Pa
  const double H = L1 + L2;
  // consistent nodal loads of the top pressure: p A / 3 per corner of each top boundary face
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * mesh.num_nodes());
  const auto& faces = mesh.boundary_faces();
  for (Eigen::Index k = 0; k < faces.rows(); ++k) {
    const Vec3 a = mesh.nodes().row(faces(k, 0)).transpose();
    const Vec3 b = mesh.nodes().row(faces(k, 1)).transpose();
    const Vec3 c = mesh.nodes().row(faces(k, 2)).transpose();
    if (std::abs(a.z() - H) > 1e-12 || std::abs(b.z() - H) > 1e-12 || std::abs(c.z() - H) > 1e-12)
      continue;
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (int v = 0; v < 3; ++v) f(3 * faces(k, v) + 2) -= p * area / 3.0;
  }
  // constrained DoFs: x on x = 0, W; y on y = 0, W; z on z = 0
  std::vector<int> free_index(static_cast<std::size_t>(3 * mesh.num_nodes()), -1);
  int nf = 0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 x = mesh.nodes().row(i).transpose();
    const bool held[3] = {std::abs(x.x()) < 1e-12 || std::abs(x.x() - W) < 1e-12,
                          std::abs(x.y()) < 1e-12 || std::abs(x.y() - W) < 1e-12,
                          std::abs(x.z()) < 1e-12};
    for (int k = 0; k < 3; ++k)
      if (!held[k]) free_index[static_cast<std::size_t>(3 * i + k)] = nf++;
  }
  const double M1 = soft.lame_lambda() + 2.0 * soft.shear_modulus();
  const double M2 = stiff.lame_lambda() + 2.0 * stiff.shear_modulus();
  for (ElementKind e : {ElementKind::kLinearTet, ElementKind::kAveragedNodalPressure}) {
    const Eigen::SparseMatrix<double> K = assemble_stiffness(mesh, field, e);
    std::vector<Eigen::Triplet<double>> trip;
    for (int col = 0; col < K.outerSize(); ++col) {
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
        const int r = free_index[static_cast<std::size_t>(it.row())];
        const int c = free_index[static_cast<std::size_t>(col)];
        if (r >= 0 && c >= 0) trip.emplace_back(r, c, it.value());
      }
    }
    Eigen::SparseMatrix<double> Kff(nf, nf);
    Kff.setFromTriplets(trip.begin(), trip.end());
    Eigen::VectorXd ff(nf);
    for (std::size_t d = 0; d < free_index.size(); ++d)
      if (free_index[d] >= 0) ff(free_index[d]) = f(static_cast<Eigen::Index>(d));
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kff);
    ASSERT_EQ(ldlt.info(), Eigen::Success);
    const Eigen::VectorXd uf = ldlt.solve(ff);
    const double delta = p * (L1 / M1 + L2 / M2);  // series compliance × force / area
    double worst = 0.0;
    double top = 0.0;  // the FE top displacement, −u_z at the last node (on z = H)
    for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
      const double z = mesh.nodes()(i, 2);
      if (std::abs(z - H) < 1e-12) top = -uf(free_index[static_cast<std::size_t>(3 * i + 2)]);
      const double w_exact = z <= L1 ? -p * z / M1 : -p * (L1 / M1 + (z - L1) / M2);
      for (int k = 0; k < 3; ++k) {
        const int fi = free_index[static_cast<std::size_t>(3 * i + k)];
        const double ui = fi >= 0 ? uf(fi) : 0.0;
        worst = std::max(worst, std::abs(ui - (k == 2 ? w_exact : 0.0)));
      }
    }
    EXPECT_LE(worst, 1e-9 * delta) << to_string(e);
    std::printf("%s: top displacement %.6e m, series closed form %.6e m, worst node error %.2e\n",
                to_string(e), top, delta, worst);
  }
  // the ANP tangent at rest of the neo-Hookean model is the linear ANP stiffness
  const BodyResponse r = compute_body_response(mesh, field, MaterialModel::kNeoHookean,
                                               ElementKind::kAveragedNodalPressure,
                                               Eigen::VectorXd::Zero(3 * mesh.num_nodes()), true);
  const Eigen::SparseMatrix<double> K_anp =
      assemble_stiffness(mesh, field, ElementKind::kAveragedNodalPressure);
  EXPECT_LE(relative_difference(r.tangent, K_anp), 1e-12);
}

// The field overloads check the field at every entry point.
TEST(FemMaterialField, RejectsInvalidFields) {
  const TetMesh mesh = testing::unit_cube();  // 6 tets
  const MaterialField good = uniform_material_field(mesh, kTissue);
  EXPECT_NO_THROW(validate(good, mesh));
  MaterialField f = good;
  f.materials.clear();
  expect_invalid([&] { validate(f, mesh, "layers"); }, {"layers/materials", "none"});
  f = good;
  f.materials.push_back({-1.0, 0.3});
  expect_invalid([&] { validate(f, mesh, "layers"); }, {"layers/materials/1/youngs_modulus", "-1"});
  f = good;
  f.materials[0].poissons_ratio = 0.5;
  expect_invalid([&] { validate(f, mesh, "layers"); },
                 {"layers/materials/0/poissons_ratio", "0.5"});
  f = good;
  f.tet_material.pop_back();
  expect_invalid([&] { validate(f, mesh, "layers"); }, {"layers/tet_material", "(6)", "got 5"});
  f = good;
  f.tet_material[3] = 1;
  expect_invalid([&] { validate(f, mesh, "layers"); },
                 {"layers/tet_material/3", "[0, 1)", "got 1"});
  f.tet_material[3] = -2;
  expect_invalid([&] { validate(f, mesh, "layers"); }, {"layers/tet_material/3", "got -2"});
  // every entry point, with its own prefix
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(3 * mesh.num_nodes());
  expect_invalid([&] { assemble_stiffness(mesh, f); }, {"assemble_stiffness: material field"});
  expect_invalid([&] { assemble_stiffness(mesh, f, ElementKind::kAuto); },
                 {"assemble_stiffness: material field"});
  expect_invalid([&] { compute_body_response(mesh, f, MaterialModel::kLinear, u, false); },
                 {"compute_body_response: material field"});
  expect_invalid(
      [&] { compute_body_response(mesh, f, MaterialModel::kLinear, ElementKind::kAuto, u, false); },
      {"compute_body_response: material field"});
  expect_invalid([&] { compute_anp_body_response(mesh, f, MaterialModel::kNeoHookean, u, false); },
                 {"compute_anp_body_response: material field"});
  expect_invalid([&] { NewtonContactSolver(mesh, f); }, {"NewtonContactSolver: material field"});
  expect_invalid([&] { LinearContactSolver(mesh, f); }, {"LinearContactSolver: material field"});
  // a field that does not fit another mesh (6 vs 24 tets)
  const TetMesh other = box(1.0, 1.0, 1, 4, {0, 1, 2, 3});
  expect_invalid([&] { NewtonContactSolver(other, good); }, {"tet_material", "(24)", "got 6"});
  // the wrong u size, and no fixed nodes, as with one material
  expect_invalid(
      [&] {
        compute_body_response(mesh, good, MaterialModel::kLinear, Eigen::VectorXd::Zero(5), false);
      },
      {"u must have 3N = 24 entries, got 5"});
  expect_invalid(
      [&] {
        compute_anp_body_response(mesh, good, MaterialModel::kLinear, Eigen::VectorXd::Zero(5),
                                  false);
      },
      {"u must have 3N = 24 entries, got 5"});
  const TetMesh loose = testing::unit_cube({});
  const MaterialField loose_field = uniform_material_field(loose, kTissue);
  expect_invalid([&] { NewtonContactSolver(loose, loose_field); }, {"no fixed nodes"});
  expect_invalid([&] { LinearContactSolver(loose, loose_field); }, {"no fixed nodes"});
}

// The field's summaries for kAuto and the locking warning go by the materials in use.
TEST(FemMaterialField, LargestPoissonsRatioAndShearModulusOfTheMaterialsInUse) {
  const TetMesh mesh = testing::unit_cube();
  MaterialField f{{{1e6, 0.3}, {2e6, 0.49}, {9e6, 0.499}}, {0, 1, 0, 1, 0, 0}};
  validate(f, mesh);
  EXPECT_EQ(max_poissons_ratio(f), 0.49);  // material 2 is unused
  EXPECT_EQ(max_shear_modulus(f), (ElasticMaterial{2e6, 0.49}.shear_modulus()));
  // kAuto: ANP as soon as one material in use is above 0.45
  EXPECT_LE(relative_difference(assemble_stiffness(mesh, f, ElementKind::kAuto),
                                assemble_stiffness(mesh, f, ElementKind::kAveragedNodalPressure)),
            0.0);
}

// (c) the parametric thumb (level 0, skin_thickness 1.5 mm) pressed by a plane at 1 N,
// neo-Hookean with the ANP element, E_sub = 0.1 MPa, ν = 0.49: a skin 10× stiffer than the
// subcutaneous tissue shrinks the contact area, a 10× softer one enlarges it. Independent
// brackets: the stiff-skin thumb is softer than a thumb made entirely of the skin material
// (its area lies between the two uniform thumbs'), and its two-layer solve with equal moduli is
// the single-material solve (test (a) on the full contact problem).
TEST(FemMaterialField, ThumbSkinStiffnessChangesTheContactArea) {
  ParametricThumbOptions to;
  to.level = 0;
  to.skin_thickness = 1.5e-3;
  const ThumbModel thumb = make_parametric_thumb(to);
  int skin = 0;
  for (int l : thumb.tet_layer) skin += l;
  ASSERT_GT(skin, 0);
  ASSERT_LT(skin, thumb.mesh.num_tets());
  std::printf("thumb: %ld nodes, %ld tets, %d skin tets\n",
              static_cast<long>(thumb.mesh.num_nodes()), static_cast<long>(thumb.mesh.num_tets()),
              skin);
  const ElasticMaterial sub{0.1e6, 0.49};
  const ElasticMaterial stiff_skin{1.0e6, 0.49};
  const ElasticMaterial soft_skin{0.01e6, 0.49};
  RigidPlane plane;
  plane.point = thumb.pad_point;
  plane.normal = -thumb.pad_normal;
  NewtonContactOptions o;
  o.normal_force = 1.0;
  o.material_model = MaterialModel::kNeoHookean;
  o.element = ElementKind::kAveragedNodalPressure;
  // 4 load steps: with 2 the stiff-skin solve meets an indefinite neo-Hookean tangent
  // (kFactorizationFailed) while the uniform thumbs converge
  o.load_steps = 4;
  auto press = [&](NewtonContactSolver solver, const char* name) {
    const PlaneContactResult r = solver.solve(plane, o);
    EXPECT_EQ(r.status, SolveStatus::kConverged) << name;
    EXPECT_EQ(r.element, ElementKind::kAveragedNodalPressure);
    std::printf("%-22s area %.3f mm², approach %.3f mm, %d Newton iterations\n", name,
                r.patch.area * 1e6, r.approach * 1e3, r.iterations);
    return r;
  };
  const PlaneContactResult single = press(NewtonContactSolver(thumb.mesh, sub), "single 0.1 MPa");
  const PlaneContactResult same =
      press(NewtonContactSolver(thumb.mesh, two_layers(thumb.tet_layer, sub, sub)), "skin = sub");
  const PlaneContactResult stiff = press(
      NewtonContactSolver(thumb.mesh, two_layers(thumb.tet_layer, sub, stiff_skin)), "skin 1 MPa");
  const PlaneContactResult soft =
      press(NewtonContactSolver(thumb.mesh, two_layers(thumb.tet_layer, sub, soft_skin)),
            "skin 0.01 MPa");
  const PlaneContactResult all_stiff =
      press(NewtonContactSolver(thumb.mesh, stiff_skin), "single 1 MPa");
  // equal layers: the same solve (1e-12 of the brief; one code path, round-off at most)
  EXPECT_NEAR(same.patch.area, single.patch.area, 1e-12 * single.patch.area);
  EXPECT_NEAR(same.approach, single.approach, 1e-12 * single.approach);
  EXPECT_EQ(same.iterations, single.iterations);
  EXPECT_LE((same.displacement - single.displacement).norm(), 1e-12 * single.displacement.norm());
  std::printf("equal layers vs one material: |du|/|u| = %.3g, area difference %.3g m^2\n",
              (same.displacement - single.displacement).norm() / single.displacement.norm(),
              same.patch.area - single.patch.area);
  // the skin's stiffness moves the area the way the layer's modulus does
  EXPECT_LT(stiff.patch.area, single.patch.area);
  EXPECT_GT(soft.patch.area, single.patch.area);
  EXPECT_GT(stiff.patch.area, all_stiff.patch.area);
  EXPECT_LT(stiff.approach, single.approach);
  EXPECT_GT(soft.approach, single.approach);
  EXPECT_GT(stiff.approach, all_stiff.approach);
}

}  // namespace
}  // namespace softgrasp::fem
