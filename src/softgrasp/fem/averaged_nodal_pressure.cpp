#include "softgrasp/fem/averaged_nodal_pressure.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/linear_elasticity.hpp"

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
  const Eigen::Index n_nodes = mesh.num_nodes();
  const Eigen::Index n = 3 * n_nodes;
  if (u.size() != n) {
    throw InvalidInput(
        fmt::format("compute_anp_body_response: u must have 3N = {} entries, got {}", n, u.size()));
  }
  const double lambda = material.lame_lambda();
  // the shear part: the same material with λ = 0 (E = 2μ, ν = 0)
  const ElasticMaterial shear{2.0 * material.shear_modulus(), 0.0};
  const bool nonlinear = model == MaterialModel::kNeoHookean;
  BodyResponse out;
  auto tet_displacement = [&](Eigen::Index t) {
    Eigen::Matrix<double, 4, 3> ut;
    for (int a = 0; a < 4; ++a) ut.row(a) = u.segment<3>(3 * mesh.tets()(t, a)).transpose();
    return ut;
  };

  // nodal volumes, rest and deformed
  Eigen::VectorXd V = Eigen::VectorXd::Zero(n_nodes);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n_nodes);
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    const TetVolume tv = tet_volume(corners(mesh, t), tet_displacement(t), model);
    if (!tv.valid) {
      out.valid = false;
      out.inverted_tet = t;
      return out;
    }
    for (int a = 0; a < 4; ++a) {
      V(mesh.tets()(t, a)) += 0.25 * tv.rest;
      v(mesh.tets()(t, a)) += 0.25 * tv.current;
    }
  }

  // volumetric energy Σ_a V_a Ψ(J̄_a), nodal pressure p_a = Ψ'(J̄_a), c_a = Ψ''(J̄_a) / V_a
  Eigen::VectorXd p(n_nodes);
  Eigen::VectorXd c(n_nodes);
  for (Eigen::Index a = 0; a < n_nodes; ++a) {
    const double J = v(a) / V(a);
    if (nonlinear) {
      if (!(J > 0.0) || !std::isfinite(J)) {
        out.valid = false;
        for (Eigen::Index t = 0; t < mesh.num_tets() && out.inverted_tet < 0; ++t) {
          if ((mesh.tets().row(t).array() == static_cast<int>(a)).any()) out.inverted_tet = t;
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
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<Eigen::Triplet<double>> b_triplets;
  if (with_tangent) {
    triplets.reserve(static_cast<std::size_t>(mesh.num_tets()) * 144);
    b_triplets.reserve(static_cast<std::size_t>(mesh.num_tets()) * 48);
  }
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    const Eigen::Matrix<double, 4, 3> X = corners(mesh, t);
    const Eigen::Matrix<double, 4, 3> ut = tet_displacement(t);
    TetResponse r = tet_response(X, ut, shear, model, with_tangent);
    if (!r.valid) {
      out.valid = false;
      out.inverted_tet = t;
      return out;
    }
    const TetVolume tv = tet_volume(X, ut, model);
    double p_mean = 0.0;
    for (int a = 0; a < 4; ++a) p_mean += 0.25 * p(mesh.tets()(t, a));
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
          b_triplets.emplace_back(na, 3 * nb + i, 0.25 * tv.gradient(3 * b + i));
          for (int j = 0; j < 3; ++j) {
            triplets.emplace_back(3 * na + i, 3 * nb + j, r.tangent(3 * a + i, 3 * b + j));
          }
        }
      }
    }
  }
  if (with_tangent) {
    // Bᵀ diag(c) B as a product of two column-major matrices (Bᵀ explicit: 3N × N)
    Eigen::SparseMatrix<double> Bt(n, n_nodes);
    for (auto& e : b_triplets) e = Eigen::Triplet<double>(e.col(), e.row(), e.value());
    Bt.setFromTriplets(b_triplets.begin(), b_triplets.end());
    const Eigen::SparseMatrix<double> cB = (Bt * c.asDiagonal()).transpose();
    Eigen::SparseMatrix<double> element_part(n, n);
    element_part.setFromTriplets(triplets.begin(), triplets.end());
    out.tangent = Bt * cB;
    out.tangent += element_part;
  }
  return out;
}

}  // namespace softgrasp::fem
