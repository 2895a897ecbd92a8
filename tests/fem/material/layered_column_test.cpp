// A two-layer column of linear tets under a uniform end load against the 1-D closed form of two
// springs in series (issue 7 item 2: tissue layers through a MaterialField).
//
// The column [0, a] × [0, b] × [0, h₁ + h₂] has layer 1 (E₁) below z = h₁ and layer 2 (E₂) above,
// ν = 0 in both, its bottom nodes fixed, its lateral faces free and its top loaded by a uniform
// traction F/A along +z. The exact solution is u = (0, 0, w(z)) with w piecewise linear,
// w(z) = F/A · z/E₁ below h₁ and F/A · (h₁/E₁ + (z − h₁)/E₂) above: with ν = 0 (λ = 0) the stress
// is σ_zz = E w' = F/A alone (no lateral stress, so the free lateral faces are traction free and
// no lateral contraction exists to be restrained by the fixed bottom), constant in each layer
// (equilibrium) and continuous across the interface. Since the interface z = h₁ is a node plane,
// this w lies in the P1 space, and the Galerkin solution with the consistent nodal loads is the
// exact solution: the two can differ by round-off only.

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <vector>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {
namespace {

struct Column {
  double a = 0.0, b = 0.0;    // cross-section (m)
  double h1 = 0.0, h2 = 0.0;  // layer heights (m)
  int nx = 0, ny = 0, nz1 = 0, nz2 = 0;
};

// The column as boxes of 6 Kuhn tets each (the same diagonal in every box, so conforming), node
// (i, j, k) at index i + (nx+1)(j + (ny+1) k); layer 1 takes the nz1 boxes below h₁, layer 2 the
// nz2 above (cells of other heights, so the layers are meshed differently). Bottom nodes fixed.
TetMesh column_mesh(const Column& c) {
  std::vector<double> zs = testing::evenly_spaced(0.0, c.h1, c.nz1);
  const std::vector<double> upper = testing::evenly_spaced(c.h1, c.h1 + c.h2, c.nz2);
  zs.insert(zs.end(), upper.begin() + 1, upper.end());
  return testing::kuhn_grid(testing::evenly_spaced(0.0, c.a, c.nx),
                            testing::evenly_spaced(0.0, c.b, c.ny), zs,
                            [](int, int, int k) { return k == 0; });
}

struct ColumnSolution {
  PointMatrix u;     // #N×3 (m)
  double top_area;   // Σ area of the loaded faces (m²)
  Vec3 total_load;   // Σ nodal loads (N)
};

// K u = f on the free DoFs (sparse LDLᵀ) with the consistent loads of the uniform traction F/A
// along +z on the top faces: a linear triangle's ∫ N_i dA is a third of its area per corner.
ColumnSolution solve_column(const TetMesh& mesh, const MaterialField& field, double top_z,
                            double force, double area) {
  const Eigen::Index n = mesh.num_nodes();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * n);
  ColumnSolution out{PointMatrix::Zero(n, 3), 0.0, Vec3::Zero()};
  const TriangleMatrix& faces = mesh.boundary_faces();
  for (Eigen::Index k = 0; k < faces.rows(); ++k) {
    const auto x = [&](int c) { return Vec3(mesh.nodes().row(faces(k, c)).transpose()); };
    if (x(0).z() != top_z || x(1).z() != top_z || x(2).z() != top_z) continue;
    const double face_area = 0.5 * (x(1) - x(0)).cross(x(2) - x(0)).norm();
    out.top_area += face_area;
    for (int c = 0; c < 3; ++c) f(3 * faces(k, c) + 2) += force / area * face_area / 3.0;
  }
  for (Eigen::Index i = 0; i < n; ++i) out.total_load += f.segment<3>(3 * i);

  const Eigen::SparseMatrix<double> K = assemble_stiffness(mesh, field);
  std::vector<int> free_index(static_cast<std::size_t>(3 * n), -1);
  int num_free = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (mesh.is_fixed(static_cast<int>(i))) continue;
    for (int axis = 0; axis < 3; ++axis)
      free_index[static_cast<std::size_t>(3 * i + axis)] = num_free++;
  }
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index col = 0; col < K.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int r = free_index[static_cast<std::size_t>(it.row())];
      const int c = free_index[static_cast<std::size_t>(col)];
      if (r >= 0 && c >= 0) triplets.emplace_back(r, c, it.value());
    }
  }
  Eigen::SparseMatrix<double> K_ff(num_free, num_free);
  K_ff.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::VectorXd f_free(num_free);
  for (Eigen::Index d = 0; d < 3 * n; ++d) {
    const int fi = free_index[static_cast<std::size_t>(d)];
    if (fi >= 0) f_free(fi) = f(d);
  }
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(K_ff);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  const Eigen::VectorXd u_free = ldlt.solve(f_free);
  for (Eigen::Index d = 0; d < 3 * n; ++d) {
    const int fi = free_index[static_cast<std::size_t>(d)];
    if (fi >= 0) out.u(d / 3, d % 3) = u_free(fi);
  }
  return out;
}

// Both orders of the two moduli: the soft layer at the bottom (skin-like, 0.3 MPa under 1.2 MPa)
// and at the top, so that a field whose indices were ignored or swapped fails one of them.
TEST(FemLayeredColumn, TopAndInterfaceDisplacementMatchSpringsInSeries) {
  Column c;
  c.a = 4e-3;
  c.b = 6e-3;
  c.h1 = 1.5e-3;
  c.h2 = 4.5e-3;
  c.nx = 2;
  c.ny = 3;
  c.nz1 = 2;
  c.nz2 = 3;
  const TetMesh mesh = column_mesh(c);
  const double A = c.a * c.b;
  const double F = 2.0;  // N
  const double top_z = mesh.nodes().col(2).maxCoeff();
  ASSERT_NEAR(top_z, c.h1 + c.h2, 1e-15 * top_z);
  for (const auto& [E1, E2] : {std::pair{0.3e6, 1.2e6}, std::pair{1.2e6, 0.3e6}}) {
    SCOPED_TRACE(::testing::Message() << "E1 = " << E1 << ", E2 = " << E2);
    MaterialField field;
    field.materials = {ElasticMaterial{E1, 0.0}, ElasticMaterial{E2, 0.0}};
    for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
      double zc = 0.0;
      for (int k = 0; k < 4; ++k) zc += 0.25 * mesh.nodes()(mesh.tets()(t, k), 2);
      field.tet_material.push_back(zc < c.h1 ? 0 : 1);
    }
    const ColumnSolution s = solve_column(mesh, field, top_z, F, A);
    // the loaded faces tile the top and the consistent loads sum to F (round-off: 1e-15)
    EXPECT_NEAR(s.top_area, A, 1e-15 * A);
    EXPECT_NEAR((s.total_load - Vec3(0.0, 0.0, F)).norm(), 0.0, 1e-14 * F);

    // δ = F/A (h₁/E₁ + h₂/E₂) at the top and F/A h₁/E₁ at the interface; every node on the
    // piecewise-linear w(z), with no lateral displacement. The discrete solution is the exact
    // one (see the file comment), so the tolerance is round-off of the sparse solve: ε ≈ 2e-16
    // times K_ff's condition number, at most of order 1e4 here (180 tets in boxes of aspect
    // ratio ≤ 2.7, modulus ratio 4), is far under 1e-10 relative to δ; swapping the two layers'
    // moduli changes δ by a factor 1.86.
    const double delta = F / A * (c.h1 / E1 + c.h2 / E2);
    const double w_interface = F / A * c.h1 / E1;
    const double tol = 1e-10 * delta;
    int top_nodes = 0, interface_nodes = 0;
    for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
      const double z = mesh.nodes()(i, 2);
      const double w = z <= c.h1 ? F / A * z / E1 : F / A * (c.h1 / E1 + (z - c.h1) / E2);
      EXPECT_NEAR(s.u(i, 0), 0.0, tol) << "node " << i;
      EXPECT_NEAR(s.u(i, 1), 0.0, tol) << "node " << i;
      EXPECT_NEAR(s.u(i, 2), w, tol) << "node " << i << " at z = " << z;
      if (z == top_z) {
        ++top_nodes;
        EXPECT_NEAR(s.u(i, 2), delta, tol) << "top node " << i;
      }
      if (z == c.h1) {
        ++interface_nodes;
        EXPECT_NEAR(s.u(i, 2), w_interface, tol) << "interface node " << i;
      }
    }
    EXPECT_EQ(top_nodes, (c.nx + 1) * (c.ny + 1));
    EXPECT_EQ(interface_nodes, (c.nx + 1) * (c.ny + 1));
  }
}

}  // namespace
}  // namespace softgrasp::fem
