#include "softgrasp/fem/material/averaged_nodal_pressure.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/material/stiffness_pattern.hpp"

namespace softgrasp::fem {

namespace {

void check_displacement(const TetMesh& mesh, const PointMatrix& displacement, const char* where) {
  if (displacement.rows() != mesh.num_nodes()) {
    throw InvalidInput(fmt::format("{}: displacement must be #N by 3 = {} by 3, got {} rows", where,
                                   mesh.num_nodes(), displacement.rows()));
  }
}

Eigen::Matrix<double, 4, 3> corners(const TetMesh& mesh, Eigen::Index t) {
  Eigen::Matrix<double, 4, 3> X;
  for (int a = 0; a < 4; ++a) X.row(a) = mesh.nodes().row(mesh.tets()(t, a));
  return X;
}

// One tet's volume measure v_e (m³) and its gradient ∂v_e/∂u (12, corner a axis i at 3a+i);
// `h` gets the current shape gradients (rows, 1/m) for the neo-Hookean Hessian.
struct TetVolume {
  double rest = 0.0;     // V_e
  double current = 0.0;  // v_e
  Eigen::Matrix<double, 12, 1> gradient = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Matrix<double, 4, 3> h = Eigen::Matrix<double, 4, 3>::Zero();
  bool valid = true;
};

TetVolume tet_volume(const Eigen::Matrix<double, 4, 3>& X, const Eigen::Matrix<double, 4, 3>& u,
                     MaterialModel model) {
  TetVolume v;
  const Eigen::Matrix<double, 4, 3> g = shape_gradients(X, &v.rest);
  const Eigen::Matrix3d grad_u = u.transpose() * g;  // ∂u_i/∂X_j
  if (model == MaterialModel::kLinear) {
    // linearised: v = V (1 + div u), ∂v/∂u_a = V ∇N_a
    v.current = v.rest * (1.0 + grad_u.trace());
    for (int a = 0; a < 4; ++a) v.gradient.segment<3>(3 * a) = v.rest * g.row(a).transpose();
    return v;
  }
  // v = V det F, ∂v/∂u_a = v F⁻ᵀ∇N_a = v h_a (h_a: the gradient on the deformed tet)
  const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + grad_u;
  const double J = F.determinant();
  if (!(J > 0.0) || !std::isfinite(J)) {
    v.valid = false;
    return v;
  }
  v.current = v.rest * J;
  v.h = g * F.inverse();
  for (int a = 0; a < 4; ++a) v.gradient.segment<3>(3 * a) = v.current * v.h.row(a).transpose();
  return v;
}

}  // namespace

Eigen::VectorXd nodal_volumes(const TetMesh& mesh) {
  Eigen::VectorXd V = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    const double quarter = 0.25 * mesh.tet_volume(t);
    for (int a = 0; a < 4; ++a) V(mesh.tets()(t, a)) += quarter;
  }
  return V;
}

Eigen::VectorXd nodal_volume_ratios(const TetMesh& mesh, const PointMatrix& displacement) {
  check_displacement(mesh, displacement, "nodal_volume_ratios");
  Eigen::VectorXd v = Eigen::VectorXd::Zero(mesh.num_nodes());
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    Vec3 x[4];
    for (int a = 0; a < 4; ++a) {
      const int node = mesh.tets()(t, a);
      x[a] = (mesh.nodes().row(node) + displacement.row(node)).transpose();
    }
    const double quarter = 0.25 * signed_tet_volume(x[0], x[1], x[2], x[3]);
    for (int a = 0; a < 4; ++a) v(mesh.tets()(t, a)) += quarter;
  }
  return v.cwiseQuotient(nodal_volumes(mesh));
}

double compute_volume_change(const TetMesh& mesh, const PointMatrix& displacement) {
  check_displacement(mesh, displacement, "compute_volume_change");
  double change = 0.0;
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    Vec3 x[4];
    for (int a = 0; a < 4; ++a) {
      const int node = mesh.tets()(t, a);
      x[a] = (mesh.nodes().row(node) + displacement.row(node)).transpose();
    }
    change += signed_tet_volume(x[0], x[1], x[2], x[3]) - mesh.tet_volume(t);
  }
  return change;
}

BodyResponse compute_anp_body_response(const TetMesh& mesh, const ElasticMaterial& material,
                                       MaterialModel model, const Eigen::VectorXd& u,
                                       bool with_tangent) {
  validate(material, "compute_anp_body_response: material");
  return compute_anp_body_response(mesh, uniform_material_field(mesh, material), model, u,
                                   with_tangent);
}

BodyResponse compute_anp_body_response(const TetMesh& mesh, const MaterialField& field,
                                       MaterialModel model, const Eigen::VectorXd& u,
                                       bool with_tangent) {
  validate(field, mesh, "compute_anp_body_response: material field");
  const Eigen::Index n_nodes = mesh.num_nodes();
  const Eigen::Index n = 3 * n_nodes;
  if (u.size() != n) {
    throw InvalidInput(
        fmt::format("compute_anp_body_response: u must have 3N = {} entries, got {}", n, u.size()));
  }
  // the shear part of each material: the same material with λ = 0 (E = 2μ, ν = 0)
  std::vector<ElasticMaterial> shear;
  shear.reserve(field.materials.size());
  for (const ElasticMaterial& mat : field.materials) {
    shear.push_back({2.0 * mat.shear_modulus(), 0.0});
  }
  const bool nonlinear = model == MaterialModel::kNeoHookean;
  BodyResponse out;
  auto tet_displacement = [&](Eigen::Index t) {
    Eigen::Matrix<double, 4, 3> ut;
    for (int a = 0; a < 4; ++a) ut.row(a) = u.segment<3>(3 * mesh.tets()(t, a)).transpose();
    return ut;
  };

  // pressure nodes: one per node and λ around it (materials of equal λ share one: their
  // volumetric terms are the same function, so a field of copies of one material is that
  // material's uniform element); node a's first λ class (in tet order) keeps index a, so a
  // one-λ field numbers them as the nodes
  std::vector<int> lambda_class(field.materials.size());
  for (std::size_t k = 0; k < field.materials.size(); ++k) {
    lambda_class[k] = static_cast<int>(k);
    for (std::size_t j = 0; j < k; ++j) {
      if (field.materials[j].lame_lambda() == field.materials[k].lame_lambda()) {
        lambda_class[k] = static_cast<int>(j);
        break;
      }
    }
  }
  auto class_of_tet = [&](Eigen::Index t) {
    return lambda_class[static_cast<std::size_t>(field.tet_material[static_cast<std::size_t>(t)])];
  };
  std::vector<int> first_material(static_cast<std::size_t>(n_nodes), -1);
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    for (int a = 0; a < 4; ++a) {
      int& k = first_material[static_cast<std::size_t>(mesh.tets()(t, a))];
      if (k < 0) k = class_of_tet(t);
    }
  }
  std::vector<int> pressure_material(first_material);
  std::map<std::pair<int, int>, int> extra;  // (node, λ class) → pressure node ≥ #N
  Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor> pid(mesh.num_tets(), 4);
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    const int k = class_of_tet(t);
    for (int a = 0; a < 4; ++a) {
      const int node = mesh.tets()(t, a);
      if (k == first_material[static_cast<std::size_t>(node)]) {
        pid(t, a) = node;
        continue;
      }
      const auto inserted =
          extra.emplace(std::make_pair(node, k), static_cast<int>(pressure_material.size()));
      if (inserted.second) pressure_material.push_back(k);
      pid(t, a) = inserted.first->second;
    }
  }
  const auto n_pressure = static_cast<Eigen::Index>(pressure_material.size());

  // nodal volumes, rest and deformed (per pressure node)
  Eigen::VectorXd V = Eigen::VectorXd::Zero(n_pressure);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n_pressure);
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    const TetVolume tv = tet_volume(corners(mesh, t), tet_displacement(t), model);
    if (!tv.valid) {
      out.valid = false;
      out.inverted_tet = t;
      return out;
    }
    for (int a = 0; a < 4; ++a) {
      V(pid(t, a)) += 0.25 * tv.rest;
      v(pid(t, a)) += 0.25 * tv.current;
    }
  }

  // volumetric energy Σ_a V_a Ψ(J̄_a), nodal pressure p_a = Ψ'(J̄_a), c_a = Ψ''(J̄_a) / V_a
  Eigen::VectorXd p(n_pressure);
  Eigen::VectorXd c(n_pressure);
  for (Eigen::Index a = 0; a < n_pressure; ++a) {
    const int k = pressure_material[static_cast<std::size_t>(a)];
    // a node without tets (k < 0) has V_a = 0 and gives NaN as in the uniform element
    const double lambda = field.materials[static_cast<std::size_t>(std::max(k, 0))].lame_lambda();
    const double J = v(a) / V(a);
    if (nonlinear) {
      if (!(J > 0.0) || !std::isfinite(J)) {
        out.valid = false;
        for (Eigen::Index t = 0; t < mesh.num_tets() && out.inverted_tet < 0; ++t) {
          if ((pid.row(t).array() == static_cast<int>(a)).any()) out.inverted_tet = t;
        }
        return out;
      }
      const double log_j = std::log(J);
      out.energy += V(a) * 0.5 * lambda * log_j * log_j;
      p(a) = lambda * log_j / J;
      c(a) = lambda * (1.0 - log_j) / (J * J * V(a));
    } else {
      out.energy += V(a) * 0.5 * lambda * (J - 1.0) * (J - 1.0);
      p(a) = lambda * (J - 1.0);
      c(a) = lambda / V(a);
    }
  }

  // per tet: the shear response plus p̄_e ∂v_e/∂u (and p̄_e ∂²v_e/∂u² in the tangent)
  out.force = Eigen::VectorXd::Zero(n);
  // the element part is scattered straight into the mesh's pattern (stiffness_pattern.hpp)
  std::shared_ptr<const internal::StiffnessPattern> pattern;
  Eigen::SparseMatrix<double> element_part;
  std::vector<Eigen::Triplet<double>> b_triplets;
  if (with_tangent) {
    pattern = internal::stiffness_pattern(mesh);
    element_part = pattern->matrix;
    b_triplets.reserve(static_cast<std::size_t>(mesh.num_tets()) * 48);
  }
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    const Eigen::Matrix<double, 4, 3> X = corners(mesh, t);
    const Eigen::Matrix<double, 4, 3> ut = tet_displacement(t);
    TetResponse r = tet_response(
        X, ut, shear[static_cast<std::size_t>(field.tet_material[static_cast<std::size_t>(t)])],
        model, with_tangent);
    if (!r.valid) {
      out.valid = false;
      out.inverted_tet = t;
      return out;
    }
    const TetVolume tv = tet_volume(X, ut, model);
    double p_mean = 0.0;
    for (int a = 0; a < 4; ++a) p_mean += 0.25 * p(pid(t, a));
    out.energy += r.energy;
    r.force += p_mean * tv.gradient;
    if (with_tangent && nonlinear) {
      // ∂²v/∂u_{b,i}∂u_{d,k} = v (h_b,i h_d,k − h_d,i h_b,k)
      for (int b = 0; b < 4; ++b) {
        for (int d = 0; d < 4; ++d) {
          const Eigen::Matrix3d block =
              tv.h.row(b).transpose() * tv.h.row(d) - tv.h.row(d).transpose() * tv.h.row(b);
          r.tangent.block<3, 3>(3 * b, 3 * d) += p_mean * tv.current * block;
        }
      }
    }
    for (int a = 0; a < 4; ++a) {
      const int na = mesh.tets()(t, a);
      out.force.segment<3>(3 * na) += r.force.segment<3>(3 * a);
      if (!with_tangent) continue;
      for (int b = 0; b < 4; ++b) {
        const int nb = mesh.tets()(t, b);
        for (int i = 0; i < 3; ++i) {
          // B_a = ∂v_a/∂u = Σ_{e∋a} ¼ ∂v_e/∂u
          b_triplets.emplace_back(pid(t, a), 3 * nb + i, 0.25 * tv.gradient(3 * b + i));
        }
      }
    }
    if (with_tangent) pattern->scatter(t, r.tangent, element_part.valuePtr());
  }
  if (with_tangent) {
    // Bᵀ diag(c) B as a product of two column-major matrices (Bᵀ explicit: 3N × #pressure nodes)
    Eigen::SparseMatrix<double> Bt(n, n_pressure);
    for (auto& e : b_triplets) e = Eigen::Triplet<double>(e.col(), e.row(), e.value());
    Bt.setFromTriplets(b_triplets.begin(), b_triplets.end());
    const Eigen::SparseMatrix<double> cB = (Bt * c.asDiagonal()).transpose();
    out.tangent = Bt * cB;
    out.tangent += element_part;
  }
  return out;
}

}  // namespace softgrasp::fem
