#include "softgrasp/object/object.hpp"

#include <utility>

#include <fmt/format.h>

#include "mesh_index.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::object {

Object::Object(std::string name, TriangleMesh mesh, std::string material)
    : Object(std::move(name), std::move(mesh), std::nullopt, std::move(material)) {}

Object::Object(std::string name, TriangleMesh mesh, std::optional<Primitive> primitive,
               std::string material)
    : name_(std::move(name)),
      mesh_(std::move(mesh)),
      primitive_(std::move(primitive)),
      material_(std::move(material)) {
  if (name_.empty()) throw InvalidInput("object: name must not be empty");
  if (material_.empty()) {
    throw InvalidInput(fmt::format("object {}: material must not be empty", name_));
  }
  index_ = std::make_shared<const internal::MeshIndex>(mesh_);
}

Object Object::from_primitive(std::string name, const Primitive& primitive, std::string material,
                              int segments) {
  // Primitive is a plain struct: rebuild it through its validating constructor.
  Primitive checked;
  switch (primitive.kind) {
    case PrimitiveKind::kBox:
      checked = Primitive::box(2.0 * primitive.half_extents);
      break;
    case PrimitiveKind::kSphere:
      checked = Primitive::sphere(primitive.radius);
      break;
    case PrimitiveKind::kCylinder:
      checked = Primitive::cylinder(primitive.radius, primitive.height);
      break;
  }
  TriangleMesh mesh = tessellate(checked, segments);
  return Object(std::move(name), std::move(mesh), checked, std::move(material));
}

}  // namespace softgrasp::object
