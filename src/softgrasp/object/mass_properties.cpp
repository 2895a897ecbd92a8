#include "softgrasp/object/mass_properties.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {

namespace {

// Every undirected edge must be used by exactly two faces, once in each direction.
void require_closed_and_consistent(const TriangleMesh& mesh) {
  // (low vertex, high vertex, face, +1 when the face runs low -> high)
  std::vector<std::tuple<int, int, Eigen::Index, int>> edges;
  edges.reserve(static_cast<std::size_t>(3 * mesh.num_faces()));
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int u = mesh.faces()(f, k), w = mesh.faces()(f, (k + 1) % 3);
      edges.emplace_back(std::min(u, w), std::max(u, w), f, u < w ? 1 : -1);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i])) {
      ++j;
    }
    const auto [u, w, f, s] = edges[i];
    if (j - i != 2) {
      throw InvalidInput(fmt::format(
          "mass properties: mesh is not closed: edge ({}, {}) is shared by {} face(s), first "
          "face {}; a solid needs exactly 2",
          u, w, j - i, f));
    }
    if (std::get<3>(edges[i]) == std::get<3>(edges[i + 1])) {
      throw InvalidInput(fmt::format(
          "mass properties: mesh faces {} and {} are oriented inconsistently along edge ({}, {})",
          f, std::get<2>(edges[i + 1]), u, w));
    }
    i = j;
  }
}

MassProperties from_moments(double volume, const Vec3& centroid, const Eigen::Matrix3d& central) {
  MassProperties m;
  m.volume = volume;
  m.centroid = centroid;
  // I = tr(C) 1 − C for the central second moment C = ∫ (x − c)(x − c)ᵀ dV
  m.inertia_per_density = central.trace() * Eigen::Matrix3d::Identity() - central;
  return m;
}

}  // namespace

MassProperties compute_mass_properties(const TriangleMesh& mesh) {
  require_closed_and_consistent(mesh);
  const auto box = mesh.bounds();
  // reference point inside the bounds keeps the sums well conditioned for far-away meshes
  const Vec3 r0 = 0.5 * (box.row(0) + box.row(1)).transpose();
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 a = mesh.vertices().row(mesh.faces()(f, 0)).transpose() - r0;
    const Vec3 b = mesh.vertices().row(mesh.faces()(f, 1)).transpose() - r0;
    const Vec3 c = mesh.vertices().row(mesh.faces()(f, 2)).transpose() - r0;
    // tetrahedron (r0, a, b, c): V = a·(b×c)/6, ∫x = V s/4, ∫xxᵀ = V/20 (Σ vvᵀ + s sᵀ)
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3 s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  const double diagonal = (box.row(1) - box.row(0)).norm();
  if (volume < 0.0 && -volume > 1e-12 * diagonal * diagonal * diagonal) {
    throw InvalidInput(fmt::format(
        "mass properties: mesh is inside-out (volume {} m^3); reverse the order of every face's "
        "vertices",
        volume));
  }
  if (!(volume > 1e-12 * diagonal * diagonal * diagonal)) {
    throw InvalidInput(fmt::format("mass properties: mesh encloses no volume ({} m^3)", volume));
  }
  const Vec3 c = first / volume;
  Eigen::Matrix3d central = second - volume * c * c.transpose();
  central = 0.5 * (central + central.transpose());
  return from_moments(volume, r0 + c, central);
}

MassProperties compute_mass_properties(const Primitive& p) {
  switch (p.kind) {
    case PrimitiveKind::kBox: {
      const Vec3 size = 2.0 * p.half_extents;
      const double v = size.prod();
      // central second moment of a box: V a²/12 per axis
      return from_moments(v, Vec3::Zero(),
                          (v / 12.0 * size.cwiseProduct(size)).asDiagonal().toDenseMatrix());
    }
    case PrimitiveKind::kSphere: {
      const double r = p.radius;
      const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
      return from_moments(v, Vec3::Zero(), v * r * r / 5.0 * Eigen::Matrix3d::Identity());
    }
    case PrimitiveKind::kCylinder: {
      const double r = p.radius, h = p.height;
      const double v = std::numbers::pi * r * r * h;
      const Vec3 diag(v * r * r / 4.0, v * r * r / 4.0, v * h * h / 12.0);
      return from_moments(v, Vec3::Zero(), diag.asDiagonal().toDenseMatrix());
    }
  }
  SOFTGRASP_CHECK(false, "unknown primitive kind");
}

double max_radius(const TriangleMesh& mesh, const Vec3& reference) {
  return (mesh.vertices().rowwise() - reference.transpose()).rowwise().norm().maxCoeff();
}

double max_radius(const Primitive& p, const Vec3& reference) {
  switch (p.kind) {
    case PrimitiveKind::kBox:
      // the farthest corner: per axis the far side
      return (reference.cwiseAbs() + p.half_extents).norm();
    case PrimitiveKind::kSphere:
      return reference.norm() + p.radius;
    case PrimitiveKind::kCylinder: {
      // farthest point is on a cap rim: radial distance |ρ_ref| + r, axial to the far cap
      const double radial = reference.head<2>().norm() + p.radius;
      const double axial = std::abs(reference.z()) + 0.5 * p.height;
      return std::hypot(radial, axial);
    }
  }
  SOFTGRASP_CHECK(false, "unknown primitive kind");
}

}  // namespace softgrasp::object
