#include "softgrasp/object/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {

namespace {

Vec3 row(const PointMatrix& v, int i) { return v.row(i).transpose(); }

}  // namespace

TriangleMesh::TriangleMesh(PointMatrix vertices, FaceMatrix faces)
    : vertices_(std::move(vertices)), faces_(std::move(faces)) {
  if (faces_.rows() == 0) {
    throw InvalidInput(fmt::format(
        "triangle mesh: needs at least one face, got 0 faces ({} vertices)", vertices_.rows()));
  }
  for (Eigen::Index i = 0; i < vertices_.rows(); ++i) {
    if (!vertices_.row(i).allFinite()) {
      throw InvalidInput(fmt::format("triangle mesh: vertex {} must be finite, got ({}, {}, {})", i,
                                     vertices_(i, 0), vertices_(i, 1), vertices_(i, 2)));
    }
  }
  const auto nv = vertices_.rows();
  for (Eigen::Index f = 0; f < faces_.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int index = faces_(f, k);
      if (index < 0 || index >= nv) {
        throw InvalidInput(fmt::format("triangle mesh: face {} index {} must be in [0, {}), got {}",
                                       f, k, nv, index));
      }
    }
    const int a = faces_(f, 0), b = faces_(f, 1), c = faces_(f, 2);
    if (a == b || b == c || a == c) {
      throw InvalidInput(fmt::format(
          "triangle mesh: face {} repeats a vertex index, got ({}, {}, {})", f, a, b, c));
    }
    const Vec3 pa = row(vertices_, a), pb = row(vertices_, b), pc = row(vertices_, c);
    const double longest2 =
        std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
    const double area = 0.5 * (pb - pa).cross(pc - pa).norm();
    if (!(area > 1e-14 * longest2)) {
      throw InvalidInput(fmt::format(
          "triangle mesh: face {} has zero area ({} m^2, longest edge {} m), vertices ({}, {}, {})",
          f, area, std::sqrt(longest2), a, b, c));
    }
  }
}

Vec3 TriangleMesh::face_normal(Eigen::Index f) const {
  const Vec3 a = row(vertices_, faces_(f, 0)), b = row(vertices_, faces_(f, 1)),
             c = row(vertices_, faces_(f, 2));
  return (b - a).cross(c - a).normalized();
}

double TriangleMesh::face_area(Eigen::Index f) const {
  const Vec3 a = row(vertices_, faces_(f, 0)), b = row(vertices_, faces_(f, 1)),
             c = row(vertices_, faces_(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

Eigen::Matrix<double, 2, 3, Eigen::RowMajor> TriangleMesh::bounds() const {
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> box;
  // Faces only reference used vertices, but bounds cover every stored vertex.
  box.row(0) = vertices_.colwise().minCoeff();
  box.row(1) = vertices_.colwise().maxCoeff();
  return box;
}

TriangleMesh TriangleMesh::transformed(const Eigen::Isometry3d& pose) const {
  PointMatrix moved(vertices_.rows(), 3);
  for (Eigen::Index i = 0; i < vertices_.rows(); ++i) {
    moved.row(i) = (pose * Vec3(vertices_.row(i).transpose())).transpose();
  }
  return TriangleMesh(std::move(moved), faces_);
}

TriangleMesh TriangleMesh::scaled(double factor) const {
  if (!std::isfinite(factor) || factor <= 0.0) {
    throw InvalidInput(
        fmt::format("triangle mesh: scale factor must be finite and > 0, got {}", factor));
  }
  return TriangleMesh(vertices_ * factor, faces_);
}

}  // namespace softgrasp::object
