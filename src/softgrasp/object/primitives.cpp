#include "softgrasp/object/primitives.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {

namespace {

void require_positive(double value, const std::string& field) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw InvalidInput(fmt::format("{}: must be finite and > 0 (m), got {}", field, value));
  }
}

// Growable vertex/face lists for the tessellations.
struct Builder {
  std::vector<Vec3> v;
  std::vector<Eigen::Vector3i> f;
  int add(const Vec3& p) {
    v.push_back(p);
    return static_cast<int>(v.size()) - 1;
  }
  void tri(int a, int b, int c) { f.emplace_back(a, b, c); }
  // Quad a-b-c-d counter-clockwise from outside.
  void quad(int a, int b, int c, int d) {
    tri(a, b, c);
    tri(a, c, d);
  }
  TriangleMesh build() const {
    PointMatrix vertices(static_cast<Eigen::Index>(v.size()), 3);
    for (std::size_t i = 0; i < v.size(); ++i) {
      vertices.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
    }
    FaceMatrix faces(static_cast<Eigen::Index>(f.size()), 3);
    for (std::size_t i = 0; i < f.size(); ++i) {
      faces.row(static_cast<Eigen::Index>(i)) = f[i].transpose();
    }
    return TriangleMesh(std::move(vertices), std::move(faces));
  }
};

TriangleMesh tessellate_box(const Vec3& h) {
  Builder b;
  for (int i = 0; i < 8; ++i) {
    b.add(Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  }
  // corners: bit 0 = +x, bit 1 = +y, bit 2 = +z
  b.quad(0, 2, 3, 1);  // -z
  b.quad(4, 5, 7, 6);  // +z
  b.quad(0, 1, 5, 4);  // -y
  b.quad(2, 6, 7, 3);  // +y
  b.quad(0, 4, 6, 2);  // -x
  b.quad(1, 3, 7, 5);  // +x
  return b.build();
}

TriangleMesh tessellate_sphere(double r, int segments) {
  const int bands = (segments + 1) / 2;
  Builder b;
  const int south = b.add(Vec3(0, 0, -r));
  // rings from south to north, ring i at polar angle from the south pole π·i/bands
  std::vector<int> first(static_cast<std::size_t>(bands), 0);
  for (int i = 1; i < bands; ++i) {
    const double theta = std::numbers::pi * i / bands;
    first[static_cast<std::size_t>(i)] = static_cast<int>(b.v.size());
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / segments;
      b.add(Vec3(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                 -r * std::cos(theta)));
    }
  }
  const int north = b.add(Vec3(0, 0, r));
  const auto at = [&](int ring, int j) {
    return first[static_cast<std::size_t>(ring)] + (j % segments);
  };
  for (int j = 0; j < segments; ++j) {
    b.tri(south, at(1, j + 1), at(1, j));
    for (int i = 1; i + 1 < bands; ++i)
      b.quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    b.tri(north, at(bands - 1, j), at(bands - 1, j + 1));
  }
  return b.build();
}

TriangleMesh tessellate_cylinder(double r, double height, int segments) {
  const double width = 2.0 * r * std::sin(std::numbers::pi / segments);
  const int rows = std::max(1, std::min(4096, static_cast<int>(std::lround(height / width))));
  Builder b;
  const int bottom = b.add(Vec3(0, 0, -0.5 * height));
  const int top = b.add(Vec3(0, 0, 0.5 * height));
  const int first = static_cast<int>(b.v.size());
  for (int i = 0; i <= rows; ++i) {
    const double z = -0.5 * height + height * i / rows;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / segments;
      b.add(Vec3(r * std::cos(phi), r * std::sin(phi), i == rows ? 0.5 * height : z));
    }
  }
  const auto at = [&](int row, int j) { return first + row * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    b.tri(bottom, at(0, j + 1), at(0, j));
    for (int i = 0; i < rows; ++i) b.quad(at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    b.tri(top, at(rows, j), at(rows, j + 1));
  }
  return b.build();
}

}  // namespace

const char* to_string(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::kBox:
      return "box";
    case PrimitiveKind::kSphere:
      return "sphere";
    case PrimitiveKind::kCylinder:
      return "cylinder";
  }
  return "unknown";
}

Primitive Primitive::box(const Vec3& size) {
  require_positive(size.x(), "box size.x");
  require_positive(size.y(), "box size.y");
  require_positive(size.z(), "box size.z");
  Primitive p;
  p.kind = PrimitiveKind::kBox;
  p.half_extents = 0.5 * size;
  return p;
}

Primitive Primitive::sphere(double radius) {
  require_positive(radius, "sphere radius");
  Primitive p;
  p.kind = PrimitiveKind::kSphere;
  p.radius = radius;
  p.half_extents = Vec3::Constant(radius);
  return p;
}

Primitive Primitive::cylinder(double radius, double height) {
  require_positive(radius, "cylinder radius");
  require_positive(height, "cylinder height");
  Primitive p;
  p.kind = PrimitiveKind::kCylinder;
  p.radius = radius;
  p.height = height;
  p.half_extents = Vec3(radius, radius, 0.5 * height);
  return p;
}

TriangleMesh tessellate(const Primitive& primitive, int segments) {
  if (segments < 3 || segments > 4096) {
    throw InvalidInput(fmt::format("tessellate segments: must be in [3, 4096], got {}", segments));
  }
  switch (primitive.kind) {
    case PrimitiveKind::kBox:
      return tessellate_box(primitive.half_extents);
    case PrimitiveKind::kSphere:
      return tessellate_sphere(primitive.radius, segments);
    case PrimitiveKind::kCylinder:
      return tessellate_cylinder(primitive.radius, primitive.height, segments);
  }
  SOFTGRASP_CHECK(false, "unknown primitive kind");
}

}  // namespace softgrasp::object
