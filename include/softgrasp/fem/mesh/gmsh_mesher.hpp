#pragma once
/// @file
/// Tet meshes of a user's closed fingertip surface made by running Debian's `gmsh` (GPL) as a
/// separate program, never linked (REFERENCES §4): the surface triangles are written to a
/// temporary STL, gmsh meshes the volume between the outer surface and an optional inner (core)
/// surface, and its .msh 4.1 output is read back with read_gmsh. Deterministic: one thread, a
/// fixed random seed and fixed algorithms, so reruns give bit-identical meshes.
///
/// The fixed (Dirichlet) nodes come from one of two choices:
///  * a **core surface**: a second closed surface inside the outer one, the rigid core the pad is
///    glued to; the volume between the two is meshed and every node of the core surface is fixed;
///  * a **fixed plane**: a closed surface with a flat mounting face (e.g. a hemisphere's disc);
///    every node on or beyond the plane is fixed.
/// Exactly one of them must be given (an unconstrained body has no stiffness to solve with).

#include <optional>
#include <string>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// A triangulated surface (m): #V by 3 vertices and #F by 3 vertex indices. To be meshed it must
/// be closed and consistently oriented (every edge shared by exactly two faces, traversed in
/// opposite directions); vertices with identical coordinates are merged first.
struct SurfaceTriangles {
  PointMatrix vertices;
  TriangleMatrix faces;
};

/// The fixed-plane choice: every mesh node x with m·(x − point) ≥ −tolerance is fixed, m =
/// `normal` normalised (pointing out of the body through the mounting face).
struct FixedPlane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< any non-zero length
  double tolerance = 1e-9;      ///< m, ≥ 0
};

/// A graded zone: the target edge length at distance r from `center` is
/// min(element_size, fine_size + growth · max(0, r − radius)); gmsh's background field (a
/// MathEval field) in the surface and the volume pass, sizes from the boundary and from
/// curvature switched off so that the field alone decides.
struct RefinementZone {
  Vec3 center = Vec3::Zero();  ///< m, finite
  double fine_size = 5e-4;     ///< m, > 0 and ≤ element_size
  double radius = 2e-3;        ///< m, ≥ 0: the zone of constant fine_size
  double growth = 0.5;         ///< size increase per metre beyond the zone, > 0
};

/// Options of mesh_with_gmsh.
struct GmshMeshOptions {
  /// Target tet edge length h (m), > 0: Gmsh's Mesh.MeshSizeMax. With `remesh_surface` false the
  /// input triangles are kept as the boundary mesh, so h bounds the interior elements only.
  double element_size = 1e-3;
  /// When true each surface is first re-triangulated by gmsh at size h (ClassifySurfaces +
  /// CreateGeometry with a 40° feature angle, then a 2-D mesh); when false the input triangles
  /// are the boundary faces of the tet mesh.
  bool remesh_surface = false;
  /// The fixed-plane choice (see the file comment); leave empty when a core surface is given.
  std::optional<FixedPlane> fixed_plane;
  /// A zone meshed finer than element_size (e.g. about a contact site); none by default.
  std::optional<RefinementZone> refinement;
  /// The gmsh program: empty searches "gmsh" on PATH; a name with a '/' is used as given.
  std::string gmsh_executable;
  int random_seed = 1;             ///< Gmsh's Mesh.RandomSeed
  double timeout_seconds = 300.0;  ///< gmsh is killed after this (s), > 0
  /// For messages: the name of the outer (and core) surface, e.g. the file it came from.
  std::string outer_name = "outer surface";
  std::string core_name = "core surface";
};

/// The path of the gmsh executable `options.gmsh_executable` designates.
/// @throws InvalidInput "gmsh not found ..." naming PATH (or the given path) when it is missing or
///   not executable.
std::string find_gmsh(const GmshMeshOptions& options = {});

/// Meshes the solid bounded by `outer` (minus the inside of `core`, when given) with linear tets
/// by running gmsh in a fresh temporary directory, which is removed afterwards (also on errors).
/// Node coordinates are in the surfaces' units (m). The fixed nodes are the core surface's nodes
/// (physical group "fixed" of the .msh) or those of `options.fixed_plane`.
/// @throws InvalidInput naming the surface and the offending edge / value for: a surface with
///   fewer than 4 faces, non-finite vertices, indices out of range, a degenerate face, an edge not
///   shared by exactly two faces (an open or non-manifold surface), inconsistent orientation;
///   both or neither of core and fixed_plane; element_size ≤ 0; a refinement zone with a
///   non-finite centre, fine_size outside (0, element_size], radius < 0 or growth ≤ 0; a core
///   not inside the outer
///   surface's bounding box; gmsh missing; gmsh failing or timing out ("gmsh failed (exit N): "
///   with gmsh's first and last error lines); no fixed node; anything read_gmsh or TetMesh reject.
TetMesh mesh_with_gmsh(const SurfaceTriangles& outer, const std::optional<SurfaceTriangles>& core,
                       const GmshMeshOptions& options = {});

/// Enclosed volume (m³) of a closed, consistently oriented surface by the divergence theorem,
/// Σ_f (a·(b × c))/6: positive for outward-oriented faces.
double enclosed_volume(const SurfaceTriangles& surface);

}  // namespace softgrasp::fem
