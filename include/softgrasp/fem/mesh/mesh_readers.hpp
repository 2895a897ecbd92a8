#pragma once
/// @file
/// Readers for tetrahedral volume meshes written by Gmsh (.msh 4.1 and 2.2, ASCII) and TetGen
/// (.node/.ele). Every error names the file, the line and the offending value.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// A tet mesh with the integer tag of each tet (Gmsh: the first physical tag of the tet's
/// entity, 0 when untagged; TetGen: the region attribute, 0 when absent).
struct TaggedTetMesh {
  TetMesh mesh;
  std::vector<int> tet_tags;
  /// Gmsh physical names by (dimension, tag) packed as dimension * 2^24 + tag; empty for TetGen.
  std::map<long, std::string> physical_names;
};

/// Options of read_gmsh.
struct GmshReadOptions {
  /// Name of the physical group (any dimension: points, curves, surfaces or volumes) whose nodes
  /// are fixed, e.g. the surface where the pad is glued to its rigid core. Empty: no fixed nodes.
  std::string fixed_group = "fixed";
  /// When true a missing fixed_group is an error; when false the mesh has no fixed nodes.
  bool require_fixed_group = true;
  /// When true tets with negative signed volume have two nodes swapped; when false (default) they
  /// are rejected as inverted. Gmsh writes positively oriented tets.
  bool reorient = false;
};

/// Reads a Gmsh ASCII mesh, format 4.1 or 2.2. Keeps the 4-node tetrahedra (type 4); other
/// element types only contribute fixed nodes through the fixed group. Nodes used by no tet are
/// dropped and the rest renumbered in file order. Coordinates are taken as metres.
/// @throws InvalidInput "<file>:<line>: <what> (<value>); <hint>" on unreadable files, binary or
///   unsupported versions, malformed sections, unknown node tags, a missing fixed group, and
///   anything TetMesh rejects (then naming the tet's element tag and line).
TaggedTetMesh read_gmsh(const std::string& path, const GmshReadOptions& options = {});

/// Options of read_tetgen.
struct TetgenReadOptions {
  /// Nodes whose boundary marker equals this value are fixed (requires markers in the .node
  /// file); nullopt: no fixed nodes.
  std::optional<int> fixed_marker;
  /// As GmshReadOptions::reorient.
  bool reorient = false;
};

/// Reads a TetGen mesh from `node_path` (.node) and `ele_path` (.ele); indices may start at 0 or 1
/// (taken from the first node's number); '#' starts a comment. Only the 4 corner nodes of each tet
/// are used (the 6 midside nodes of -o2 output are ignored).
/// @throws InvalidInput "<file>:<line>: <what> (<value>); <hint>".
TaggedTetMesh read_tetgen(const std::string& node_path, const std::string& ele_path,
                          const TetgenReadOptions& options = {});

}  // namespace softgrasp::fem
