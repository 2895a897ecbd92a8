#pragma once
/// @file
/// An object to be grasped: a named surface mesh in the object frame (m), its exact primitive
/// when it is one, and its friction material.

#include <memory>
#include <optional>
#include <string>

#include "softgrasp/object/primitives.hpp"
#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::object {

namespace internal {
class MeshIndex;
}  // namespace internal

/// An immutable object. Copies share the (immutable) surface-query index built on construction.
class Object {
 public:
  /// An object given by its surface mesh (object frame, m).
  /// @param name non-empty; @param material non-empty (a FrictionTable name, not checked here).
  /// @throws InvalidInput "object <name>: name|material must not be empty".
  Object(std::string name, TriangleMesh mesh, std::string material = "plastic");

  /// An object with exact primitive geometry; `mesh()` is `tessellate(primitive, segments)`.
  static Object from_primitive(std::string name, const Primitive& primitive,
                               std::string material = "plastic", int segments = 48);

  const std::string& name() const { return name_; }
  const TriangleMesh& mesh() const { return mesh_; }
  /// The exact geometry when the object is a primitive (then queries are exact).
  const std::optional<Primitive>& primitive() const { return primitive_; }
  const std::string& material() const { return material_; }

  /// The surface-query acceleration structure (used by surface_query.hpp).
  const internal::MeshIndex& mesh_index() const { return *index_; }

 private:
  Object(std::string name, TriangleMesh mesh, std::optional<Primitive> primitive,
         std::string material);

  std::string name_;
  TriangleMesh mesh_;
  std::optional<Primitive> primitive_;
  std::string material_;
  std::shared_ptr<const internal::MeshIndex> index_;
};

}  // namespace softgrasp::object
