// Stiffness and tangent assembly through the per-mesh sparsity pattern (issue 3 item 9): the
// scattered matrices must equal a plain triplet assembly of the same element matrices — same
// pattern, same values bit for bit (both sum each entry's contributions in tet order from 0).

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "fem/fem_test_meshes.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/material/stiffness_pattern.hpp"  // private (src/): free_lower

namespace softgrasp::fem {
namespace {

using Sparse = Eigen::SparseMatrix<double>;

// The reference: every tet's 12×12 block as triplets, summed by setFromTriplets.
template <typename Element>
Sparse triplet_assembly(const TetMesh& mesh, Element element) {
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    const Eigen::Matrix<double, 12, 12> Ke = element(t);
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            triplets.emplace_back(3 * mesh.tets()(t, a) + i, 3 * mesh.tets()(t, b) + j,
                                  Ke(3 * a + i, 3 * b + j));
  }
  Sparse K(3 * mesh.num_nodes(), 3 * mesh.num_nodes());
  K.setFromTriplets(triplets.begin(), triplets.end());
  return K;
}

// Same pattern (outer and inner indices) and exactly the same values.
void expect_identical(const Sparse& A, const Sparse& B) {
  ASSERT_TRUE(A.isCompressed());
  ASSERT_EQ(A.rows(), B.rows());
  ASSERT_EQ(A.nonZeros(), B.nonZeros());
  for (Eigen::Index c = 0; c <= A.cols(); ++c)
    ASSERT_EQ(A.outerIndexPtr()[c], B.outerIndexPtr()[c]) << c;
  for (Eigen::Index k = 0; k < A.nonZeros(); ++k) {
    ASSERT_EQ(A.innerIndexPtr()[k], B.innerIndexPtr()[k]) << k;
    ASSERT_EQ(A.valuePtr()[k], B.valuePtr()[k]) << k;
  }
}

Eigen::Matrix<double, 4, 3> rows_of(const PointMatrix& P, const TetMesh& mesh, Eigen::Index t) {
  Eigen::Matrix<double, 4, 3> x;
  for (int a = 0; a < 4; ++a) x.row(a) = P.row(mesh.tets()(t, a));
  return x;
}

TetMesh small_pad() {
  PadFingertipOptions o;
  o.elements_across_contact = 1.0;
  o.growth = 3.0;
  return make_pad_fingertip(o);
}

// The cube's nodes relabelled i → i ^ 1 (the same tets, other node numbers): the same node count
// with another connectivity, so a pattern cached for one must not serve the other.
TetMesh relabelled_cube() {
  const TetMesh cube = testing::unit_cube();
  PointMatrix nodes(8, 3);
  for (int i = 0; i < 8; ++i) nodes.row(i ^ 1) = cube.nodes().row(i);
  TetMatrix tets = cube.tets();
  for (Eigen::Index k = 0; k < tets.size(); ++k) tets.data()[k] ^= 1;
  return TetMesh(nodes, tets, {0, 1, 2, 3});
}

TEST(FemAssembly, StiffnessEqualsTripletAssembly) {
  const ElasticMaterial material{0.8e6, 0.3};
  const TetMesh pad = small_pad();
  const TetMesh cube = testing::unit_cube();
  const TetMesh other = relabelled_cube();
  // alternate the meshes: each call must use its own mesh's pattern
  for (int round = 0; round < 2; ++round) {
    for (const TetMesh* mesh : {&pad, &cube, &other}) {
      const Sparse K = assemble_stiffness(*mesh, material);
      expect_identical(K, triplet_assembly(*mesh, [&](Eigen::Index t) {
                         return tet_stiffness(rows_of(mesh->nodes(), *mesh, t), material);
                       }));
    }
  }
  // a two-material field: each tet its own modulus
  MaterialField field = uniform_material_field(pad, material);
  field.materials.push_back({3.0e6, 0.45});
  for (std::size_t t = 0; t < field.tet_material.size(); t += 3) field.tet_material[t] = 1;
  expect_identical(assemble_stiffness(pad, field), triplet_assembly(pad, [&](Eigen::Index t) {
                     return tet_stiffness(rows_of(pad.nodes(), pad, t), field.of_tet(t));
                   }));
}

TEST(FemAssembly, NeoHookeanTangentEqualsTripletAssembly) {
  const ElasticMaterial material{0.8e6, 0.3};
  const TetMesh pad = small_pad();
  // displacements of ~1 % of the 4 mm layer (strains of a few %), fixed nodes at rest
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::VectorXd u(3 * pad.num_nodes());
  for (Eigen::Index k = 0; k < u.size(); ++k) u(k) = 4e-5 * uni(rng);
  for (int i : pad.fixed_nodes()) u.segment<3>(3 * i).setZero();
  const BodyResponse body =
      compute_body_response(pad, material, MaterialModel::kNeoHookean, u, true);
  ASSERT_TRUE(body.valid);
  PointMatrix U(pad.num_nodes(), 3);
  for (Eigen::Index i = 0; i < pad.num_nodes(); ++i) U.row(i) = u.segment<3>(3 * i).transpose();
  expect_identical(body.tangent, triplet_assembly(pad, [&](Eigen::Index t) {
                     return tet_response(rows_of(pad.nodes(), pad, t), rows_of(U, pad, t),
                                         material, MaterialModel::kNeoHookean)
                         .tangent;
                   }));
  // the energy-only evaluation gives the same energy and force and assembles nothing
  const BodyResponse energy_only =
      compute_body_response(pad, material, MaterialModel::kNeoHookean, u, false);
  EXPECT_EQ(energy_only.energy, body.energy);
  EXPECT_EQ((energy_only.force - body.force).lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_EQ(energy_only.tangent.nonZeros(), 0);
}

// free_index of the DoFs of the non-fixed nodes, minus the single DoFs in `also_fixed`.
std::vector<int> free_dofs(const TetMesh& mesh, const std::vector<int>& also_fixed,
                           Eigen::Index* num_free) {
  std::vector<int> free_index(static_cast<std::size_t>(3 * mesh.num_nodes()), -1);
  int next = 0;
  for (Eigen::Index d = 0; d < 3 * mesh.num_nodes(); ++d) {
    const bool fixed = mesh.is_fixed(static_cast<int>(d / 3)) ||
                       std::find(also_fixed.begin(), also_fixed.end(), d) != also_fixed.end();
    if (!fixed) free_index[static_cast<std::size_t>(d)] = next++;
  }
  *num_free = next;
  return free_index;
}

// internal::free_lower against a dense extraction of K's free rows and columns, lower triangle:
// the same values exactly (it only copies entries), a compressed matrix with sorted rows, every
// entry on or below the diagonal, and as many entries as K stores in that block.
void expect_free_lower(const Sparse& K, const std::vector<int>& free_index, Eigen::Index num_free) {
  const Sparse L = internal::free_lower(K, free_index, num_free);
  ASSERT_EQ(L.rows(), num_free);
  ASSERT_EQ(L.cols(), num_free);
  ASSERT_TRUE(L.isCompressed());
  std::vector<Eigen::Index> free;  // free DoF k → its DoF
  for (std::size_t d = 0; d < free_index.size(); ++d)
    if (free_index[d] >= 0) free.push_back(static_cast<Eigen::Index>(d));
  ASSERT_EQ(static_cast<Eigen::Index>(free.size()), num_free);
  const Eigen::MatrixXd Kd(K);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(num_free, num_free);
  Eigen::Index stored = 0;
  for (Eigen::Index c = 0; c < num_free; ++c) {
    for (Eigen::Index r = c; r < num_free; ++r) expected(r, c) = Kd(free[r], free[c]);
    for (Sparse::InnerIterator it(K, free[c]); it; ++it) {
      const int fr = free_index[static_cast<std::size_t>(it.row())];
      if (fr >= c) ++stored;
    }
  }
  EXPECT_EQ(L.nonZeros(), stored);
  for (Eigen::Index c = 0; c < num_free; ++c) {
    Eigen::Index last = -1;
    for (Sparse::InnerIterator it(L, c); it; ++it) {
      EXPECT_GE(it.row(), c);
      EXPECT_GT(it.row(), last) << "rows of column " << c << " not increasing";
      last = it.row();
    }
  }
  EXPECT_EQ((Eigen::MatrixXd(L) - expected).lpNorm<Eigen::Infinity>(), 0.0);
}

TEST(FemAssembly, FreeLowerEqualsDenseExtraction) {
  const ElasticMaterial material{0.8e6, 0.3};
  // the cube with fixed nodes at both ends and in the middle of the numbering (0, 3, 7), plus a
  // single fixed DoF (node 5's y) inside a free node
  const TetMesh cube = testing::unit_cube({0, 3, 7});
  Eigen::Index num_free = 0;
  std::vector<int> free_index = free_dofs(cube, {3 * 5 + 1}, &num_free);
  ASSERT_EQ(num_free, 3 * 5 - 1);
  expect_free_lower(assemble_stiffness(cube, material), free_index, num_free);
  // nothing fixed: the whole lower triangle
  const TetMesh loose = testing::unit_cube({});
  free_index = free_dofs(loose, {}, &num_free);
  ASSERT_EQ(num_free, 24);
  expect_free_lower(assemble_stiffness(loose, material), free_index, num_free);
  // the pad (its base fixed) with one more node fixed in the middle of the numbering
  const TetMesh pad = small_pad();
  std::vector<int> fixed = pad.fixed_nodes();
  const int middle = static_cast<int>(pad.num_nodes() / 2);
  ASSERT_FALSE(pad.is_fixed(middle));
  fixed.push_back(middle);
  const TetMesh pinned(pad.nodes(), pad.tets(), fixed);
  free_index = free_dofs(pinned, {}, &num_free);
  ASSERT_EQ(num_free, 3 * (pad.num_nodes() - static_cast<Eigen::Index>(fixed.size())));
  expect_free_lower(assemble_stiffness(pinned, material), free_index, num_free);
}

}  // namespace
}  // namespace softgrasp::fem
