#include "softgrasp/fem/material/neo_hookean.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <memory>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/averaged_nodal_pressure.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/material/stiffness_pattern.hpp"

namespace softgrasp::fem {

const char* to_string(MaterialModel model) {
  switch (model) {
    case MaterialModel::kLinear:
      return "linear";
    case MaterialModel::kNeoHookean:
      return "neo-hookean";
  }
  return "unknown";
}

MaterialModel parse_material_model(const std::string& text, const std::string& where) {
  for (MaterialModel model : {MaterialModel::kLinear, MaterialModel::kNeoHookean}) {
    if (text == to_string(model)) return model;
  }
  throw InvalidInput(fmt::format("{}: must be linear or neo-hookean, got \"{}\"", where, text));
}

TetResponse tet_response(const Eigen::Matrix<double, 4, 3>& X, const Eigen::Matrix<double, 4, 3>& u,
                         const ElasticMaterial& material, MaterialModel model, bool with_tangent) {
  TetResponse r;
  double volume = 0.0;
  const Eigen::Matrix<double, 4, 3> g = shape_gradients(X, &volume);
  Eigen::Matrix<double, 12, 1> ue;
  for (int a = 0; a < 4; ++a) ue.segment<3>(3 * a) = u.row(a).transpose();
  if (model == MaterialModel::kLinear) {
    const Eigen::Matrix<double, 12, 12> K = tet_stiffness(X, material);
    r.force = K * ue;
    r.energy = 0.5 * ue.dot(r.force);
    if (with_tangent) r.tangent = K;
    return r;
  }
  const double lambda = material.lame_lambda();
  const double mu = material.shear_modulus();
  // deformation gradient F = I + ∇u, ∇u_ij = Σ_a u_a,i ∂_j N_a
  const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + u.transpose() * g;
  const double J = F.determinant();
  if (!(J > 0.0) || !std::isfinite(J)) {
    r.valid = false;
    return r;
  }
  const double log_j = std::log(J);
  const Eigen::Matrix3d Finv = F.inverse();
  const Eigen::Matrix3d FinvT = Finv.transpose();
  r.energy = volume * (0.5 * mu * ((F.transpose() * F).trace() - 3.0) - mu * log_j +
                       0.5 * lambda * log_j * log_j);
  const Eigen::Matrix3d P = mu * F + (lambda * log_j - mu) * FinvT;
  // force_a = V P ∇N_a
  for (int a = 0; a < 4; ++a) r.force.segment<3>(3 * a) = volume * P * g.row(a).transpose();
  if (!with_tangent) return r;
  // dP = μ dF + (μ − λ ln J) F⁻ᵀ dFᵀ F⁻ᵀ + λ tr(F⁻¹ dF) F⁻ᵀ applied to dF = e_j ∇N_bᵀ and
  // contracted with ∇N_a gives, with h_a = F⁻ᵀ∇N_a (the gradient on the deformed tet),
  // K_ab(i, j) = V [μ (∇N_a·∇N_b) δ_ij + (μ − λ ln J) h_b,i h_a,j + λ h_a,i h_b,j]
  const Eigen::Matrix<double, 4, 3> h = g * Finv;  // rows h_aᵀ = ∇N_aᵀ F⁻¹
  const double c1 = volume * (mu - lambda * log_j);
  const double c2 = volume * lambda;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      const double diagonal = volume * mu * g.row(a).dot(g.row(b));
      for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) {
          r.tangent(3 * a + i, 3 * b + j) =
              c1 * h(b, i) * h(a, j) + c2 * h(a, i) * h(b, j) + (i == j ? diagonal : 0.0);
        }
      }
    }
  }
  return r;
}

BodyResponse compute_body_response(const TetMesh& mesh, const ElasticMaterial& material,
                                   MaterialModel model, const Eigen::VectorXd& u,
                                   bool with_tangent) {
  validate(material, "compute_body_response: material");
  return compute_body_response(mesh, uniform_material_field(mesh, material), model, u,
                               with_tangent);
}

BodyResponse compute_body_response(const TetMesh& mesh, const MaterialField& field,
                                   MaterialModel model, const Eigen::VectorXd& u,
                                   bool with_tangent) {
  validate(field, mesh, "compute_body_response: material field");
  const Eigen::Index n = 3 * mesh.num_nodes();
  if (u.size() != n) {
    throw InvalidInput(
        fmt::format("compute_body_response: u must have 3N = {} entries, got {}", n, u.size()));
  }
  BodyResponse out;
  out.force = Eigen::VectorXd::Zero(n);
  // the tangent is scattered straight into the mesh's pattern (stiffness_pattern.hpp)
  std::shared_ptr<const internal::StiffnessPattern> pattern;
  if (with_tangent) {
    pattern = internal::stiffness_pattern(mesh);
    out.tangent = pattern->matrix;
  }
  double* values = with_tangent ? out.tangent.valuePtr() : nullptr;
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    Eigen::Matrix<double, 4, 3> X;
    Eigen::Matrix<double, 4, 3> ut;
    for (int a = 0; a < 4; ++a) {
      const int node = mesh.tets()(t, a);
      X.row(a) = mesh.nodes().row(node);
      ut.row(a) = u.segment<3>(3 * node).transpose();
    }
    const TetResponse r = tet_response(X, ut, field.of_tet(t), model, with_tangent);
    if (!r.valid) {
      out.valid = false;
      out.inverted_tet = t;
      out.tangent = Eigen::SparseMatrix<double>();
      return out;
    }
    out.energy += r.energy;
    for (int a = 0; a < 4; ++a) {
      out.force.segment<3>(3 * mesh.tets()(t, a)) += r.force.segment<3>(3 * a);
    }
    if (with_tangent) pattern->scatter(t, r.tangent, values);
  }
  return out;
}

BodyResponse compute_body_response(const TetMesh& mesh, const ElasticMaterial& material,
                                   MaterialModel model, ElementKind element,
                                   const Eigen::VectorXd& u, bool with_tangent) {
  if (resolve_element_kind(element, material.poissons_ratio) ==
      ElementKind::kAveragedNodalPressure) {
    return compute_anp_body_response(mesh, material, model, u, with_tangent);
  }
  return compute_body_response(mesh, material, model, u, with_tangent);
}

BodyResponse compute_body_response(const TetMesh& mesh, const MaterialField& field,
                                   MaterialModel model, ElementKind element,
                                   const Eigen::VectorXd& u, bool with_tangent) {
  validate(field, mesh, "compute_body_response: material field");
  if (resolve_element_kind(element, max_poissons_ratio(field)) ==
      ElementKind::kAveragedNodalPressure) {
    return compute_anp_body_response(mesh, field, model, u, with_tangent);
  }
  return compute_body_response(mesh, field, model, u, with_tangent);
}

}  // namespace softgrasp::fem
