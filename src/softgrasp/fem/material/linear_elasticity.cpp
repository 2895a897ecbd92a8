#include "softgrasp/fem/material/linear_elasticity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/averaged_nodal_pressure.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/material/stiffness_pattern.hpp"

namespace softgrasp::fem {

double ElasticMaterial::lame_lambda() const {
  const double nu = poissons_ratio;
  return youngs_modulus * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
}

double ElasticMaterial::shear_modulus() const {
  return youngs_modulus / (2.0 * (1.0 + poissons_ratio));
}

double ElasticMaterial::plane_strain_modulus() const {
  return youngs_modulus / (1.0 - poissons_ratio * poissons_ratio);
}

void validate(const ElasticMaterial& material, const std::string& where) {
  if (!std::isfinite(material.youngs_modulus) || !(material.youngs_modulus > 0.0)) {
    throw InvalidInput(
        fmt::format("{}/youngs_modulus: must be > 0 (Pa), got {}; soft rubber is "
                    "about 0.8e6 Pa",
                    where, material.youngs_modulus));
  }
  if (!std::isfinite(material.poissons_ratio) || !(material.poissons_ratio > -1.0) ||
      !(material.poissons_ratio < 0.5)) {
    throw InvalidInput(fmt::format(
        "{}/poissons_ratio: must be in (-1, 0.5), got {}; 0.5 (incompressible) needs a mixed "
        "formulation, use e.g. 0.45",
        where, material.poissons_ratio));
  }
}

Eigen::Matrix<double, 4, 3> shape_gradients(const Eigen::Matrix<double, 4, 3>& x, double* volume) {
  // columns of J are the edges from corner 0; ∇N_{1..3} are the rows of J^{-1}
  Eigen::Matrix3d J;
  J.col(0) = (x.row(1) - x.row(0)).transpose();
  J.col(1) = (x.row(2) - x.row(0)).transpose();
  J.col(2) = (x.row(3) - x.row(0)).transpose();
  const double det = J.determinant();
  SOFTGRASP_CHECK(det > 0.0, fmt::format("tet with non-positive volume {}", det / 6.0));
  const Eigen::Matrix3d Jinv = J.inverse();
  Eigen::Matrix<double, 4, 3> grad;
  grad.bottomRows<3>() = Jinv;
  grad.row(0) = -Jinv.colwise().sum();
  if (volume != nullptr) *volume = det / 6.0;
  return grad;
}

Eigen::Matrix<double, 12, 12> tet_stiffness(const Eigen::Matrix<double, 4, 3>& x,
                                            const ElasticMaterial& material) {
  double volume = 0.0;
  const Eigen::Matrix<double, 4, 3> g = shape_gradients(x, &volume);
  const double lambda = material.lame_lambda();
  const double mu = material.shear_modulus();
  Eigen::Matrix<double, 12, 12> K;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const Eigen::Matrix3d block = lambda * g.row(a).transpose() * g.row(b) +
                                    mu * g.row(b).transpose() * g.row(a) +
                                    mu * g.row(a).dot(g.row(b)) * Eigen::Matrix3d::Identity();
      K.block<3, 3>(3 * a, 3 * b) = volume * block;
    }
  }
  return K;
}

Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh,
                                               const ElasticMaterial& material) {
  validate(material);
  return assemble_stiffness(mesh, uniform_material_field(mesh, material));
}

namespace internal {

namespace {

std::shared_ptr<const StiffnessPattern> build_pattern(const TetMesh& mesh) {
  const auto n = static_cast<std::size_t>(mesh.num_nodes());
  const TetMatrix& tets = mesh.tets();
  // node b's neighbours a (itself included), sorted and unique
  std::vector<std::vector<int>> adjacent(n);
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    for (int b = 0; b < 4; ++b) {
      for (int a = 0; a < 4; ++a) adjacent[static_cast<std::size_t>(tets(t, b))].push_back(tets(t, a));
    }
  }
  std::vector<Eigen::Index> node_start(n + 1, 0);  // Σ of the degrees of the nodes before
  for (std::size_t b = 0; b < n; ++b) {
    std::vector<int>& list = adjacent[b];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    node_start[b + 1] = node_start[b] + static_cast<Eigen::Index>(list.size());
  }
  auto pattern = std::make_shared<StiffnessPattern>();
  const auto dofs = static_cast<Eigen::Index>(3 * n);
  const Eigen::Index nnz = 9 * node_start[n];
  // column 3b + j starts at 9 S_b + 3 j deg_b and holds rows 3a + i, a ∈ adjacent[b] ascending
  Eigen::SparseMatrix<double>& M = pattern->matrix;
  M.resize(dofs, dofs);
  M.resizeNonZeros(nnz);
  int* outer = M.outerIndexPtr();
  int* inner = M.innerIndexPtr();
  for (std::size_t b = 0; b < n; ++b) {
    const std::vector<int>& list = adjacent[b];
    const auto degree = static_cast<Eigen::Index>(list.size());
    for (Eigen::Index j = 0; j < 3; ++j) {
      const Eigen::Index start = 9 * node_start[b] + 3 * j * degree;
      outer[3 * b + static_cast<std::size_t>(j)] = static_cast<int>(start);
      for (Eigen::Index p = 0; p < degree; ++p) {
        for (int i = 0; i < 3; ++i) {
          inner[start + 3 * p + i] = 3 * list[static_cast<std::size_t>(p)] + i;
        }
      }
    }
  }
  outer[dofs] = static_cast<int>(nnz);
  std::fill(M.valuePtr(), M.valuePtr() + nnz, 0.0);
  pattern->offsets.resize(static_cast<std::size_t>(48 * tets.rows()));
  for (Eigen::Index t = 0; t < tets.rows(); ++t) {
    for (int b = 0; b < 4; ++b) {
      const auto nb = static_cast<std::size_t>(tets(t, b));
      const std::vector<int>& list = adjacent[nb];
      const auto degree = static_cast<Eigen::Index>(list.size());
      for (int a = 0; a < 4; ++a) {
        const auto p = static_cast<Eigen::Index>(
            std::lower_bound(list.begin(), list.end(), tets(t, a)) - list.begin());
        for (int j = 0; j < 3; ++j) {
          pattern->offsets[static_cast<std::size_t>(48 * t + 12 * a + 3 * b + j)] =
              static_cast<int>(9 * node_start[nb] + 3 * j * degree + 3 * p);
        }
      }
    }
  }
  return pattern;
}

struct CachedPattern {
  Eigen::Index num_nodes = 0;
  TetMatrix tets;
  std::shared_ptr<const StiffnessPattern> pattern;
};

}  // namespace

std::shared_ptr<const StiffnessPattern> stiffness_pattern(const TetMesh& mesh) {
  // the last few meshes of this thread, most recent first; a hit compares the whole tet array
  thread_local std::vector<CachedPattern> cache;
  constexpr std::size_t kCapacity = 4;
  const TetMatrix& tets = mesh.tets();
  for (std::size_t k = 0; k < cache.size(); ++k) {
    const CachedPattern& c = cache[k];
    if (c.num_nodes == mesh.num_nodes() && c.tets.rows() == tets.rows() &&
        std::memcmp(c.tets.data(), tets.data(), sizeof(int) * static_cast<std::size_t>(tets.size())) ==
            0) {
      if (k > 0) std::rotate(cache.begin(), cache.begin() + static_cast<std::ptrdiff_t>(k),
                             cache.begin() + static_cast<std::ptrdiff_t>(k) + 1);
      return cache.front().pattern;
    }
  }
  CachedPattern entry{mesh.num_nodes(), tets, build_pattern(mesh)};
  cache.insert(cache.begin(), std::move(entry));
  if (cache.size() > kCapacity) cache.pop_back();
  return cache.front().pattern;
}

Eigen::SparseMatrix<double> free_lower(const Eigen::SparseMatrix<double>& K,
                                       const std::vector<int>& free_index, Eigen::Index num_free) {
  // free_index increases over the free DoFs, so filtering keeps each column's rows sorted
  std::vector<int> outer(static_cast<std::size_t>(num_free) + 1, 0);
  std::vector<int> inner;
  std::vector<double> values;
  inner.reserve(static_cast<std::size_t>(K.nonZeros() / 2 + K.cols()));
  values.reserve(inner.capacity());
  for (Eigen::Index col = 0; col < K.outerSize(); ++col) {
    const int fc = free_index[static_cast<std::size_t>(col)];
    if (fc < 0) continue;
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int fr = free_index[static_cast<std::size_t>(it.row())];
      if (fr >= fc) {
        inner.push_back(fr);
        values.push_back(it.value());
      }
    }
    outer[static_cast<std::size_t>(fc) + 1] = static_cast<int>(inner.size());
  }
  return Eigen::Map<const Eigen::SparseMatrix<double>>(num_free, num_free,
                                                       static_cast<Eigen::Index>(inner.size()),
                                                       outer.data(), inner.data(), values.data());
}

}  // namespace internal

Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh, const MaterialField& field) {
  validate(field, mesh, "assemble_stiffness: material field");
  const std::shared_ptr<const internal::StiffnessPattern> pattern = internal::stiffness_pattern(mesh);
  Eigen::SparseMatrix<double> K = pattern->matrix;
  double* values = K.valuePtr();
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    Eigen::Matrix<double, 4, 3> x;
    for (int a = 0; a < 4; ++a) x.row(a) = mesh.nodes().row(mesh.tets()(t, a));
    pattern->scatter(t, tet_stiffness(x, field.of_tet(t)), values);
  }
  return K;
}

Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh, const ElasticMaterial& material,
                                               ElementKind element) {
  validate(material);
  return assemble_stiffness(mesh, uniform_material_field(mesh, material), element);
}

Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh, const MaterialField& field,
                                               ElementKind element) {
  validate(field, mesh, "assemble_stiffness: material field");
  if (resolve_element_kind(element, max_poissons_ratio(field)) ==
      ElementKind::kAveragedNodalPressure) {
    return compute_anp_body_response(mesh, field, MaterialModel::kLinear,
                                     Eigen::VectorXd::Zero(3 * mesh.num_nodes()), true)
        .tangent;
  }
  return assemble_stiffness(mesh, field);
}

Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> tet_stresses(
    const TetMesh& mesh, const ElasticMaterial& material, const PointMatrix& displacement) {
  validate(material);
  SOFTGRASP_CHECK(displacement.rows() == mesh.num_nodes(), "displacement must be #N by 3");
  const double lambda = material.lame_lambda();
  const double mu = material.shear_modulus();
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> stress(mesh.num_tets(), 6);
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    Eigen::Matrix<double, 4, 3> x;
    Eigen::Matrix<double, 4, 3> u;
    for (int a = 0; a < 4; ++a) {
      x.row(a) = mesh.nodes().row(mesh.tets()(t, a));
      u.row(a) = displacement.row(mesh.tets()(t, a));
    }
    const Eigen::Matrix<double, 4, 3> g = shape_gradients(x, nullptr);
    const Eigen::Matrix3d grad_u = u.transpose() * g;  // ∂u_i/∂x_j
    const Eigen::Matrix3d eps = 0.5 * (grad_u + grad_u.transpose());
    const Eigen::Matrix3d sigma =
        lambda * eps.trace() * Eigen::Matrix3d::Identity() + 2.0 * mu * eps;
    stress.row(t) << sigma(0, 0), sigma(1, 1), sigma(2, 2), sigma(1, 2), sigma(0, 2), sigma(0, 1);
  }
  return stress;
}

Eigen::VectorXd von_mises(const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>& s) {
  Eigen::VectorXd vm(s.rows());
  for (Eigen::Index t = 0; t < s.rows(); ++t) {
    const double dxy = s(t, 0) - s(t, 1);
    const double dyz = s(t, 1) - s(t, 2);
    const double dzx = s(t, 2) - s(t, 0);
    vm(t) = std::sqrt(0.5 * (dxy * dxy + dyz * dyz + dzx * dzx) +
                      3.0 * (s(t, 3) * s(t, 3) + s(t, 4) * s(t, 4) + s(t, 5) * s(t, 5)));
  }
  return vm;
}

}  // namespace softgrasp::fem
