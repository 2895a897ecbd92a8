#pragma once
/// @file
/// Closing an open triangle surface (issue 7 item 2b): GraspIt!'s thumb3.wrl is open where the
/// distal link joins the middle phalanx; gmsh needs a closed surface. Each boundary loop is
/// projected on its least-squares plane and triangulated there by ear clipping (no new vertex),
/// a method for loops that are nearly planar and project onto a simple polygon (the cut of a
/// finger segment), which are the only ones accepted.

#include <vector>

#include "softgrasp/fem/mesh/gmsh_mesher.hpp"

namespace softgrasp::fem {

/// The boundary of a triangle surface: edges used by exactly one face.
struct SurfaceBoundary {
  int boundary_edges = 0;      ///< edges used by exactly one face
  int non_manifold_edges = 0;  ///< edges used by three or more faces
  /// The boundary loops, each a cycle of vertex indices in the direction the faces traverse
  /// their boundary edges (so a fan (centroid, b, a) over each edge (a → b) closes the surface
  /// with consistent orientation).
  std::vector<std::vector<int>> loops;
};

/// The boundary edges and loops of `surface` (vertices with identical coordinates merged first,
/// as mesh_with_gmsh does; indices refer to the input vertices of the first copy).
/// @throws InvalidInput for indices out of range, or a boundary vertex with more than one
///   outgoing boundary edge (the loops would be ambiguous).
SurfaceBoundary surface_boundary(const SurfaceTriangles& surface);

/// Options of cap_open_surface.
struct CapOptions {
  /// Largest distance of a loop vertex from the loop's least-squares plane, relative to the
  /// loop's largest vertex distance from its centroid, in [0, 1]: loops less planar are rejected.
  double planarity_tolerance = 0.25;
  /// Loops with fewer vertices are rejected (≥ 3).
  int min_loop_vertices = 3;
};

/// What cap_open_surface did.
struct CappedSurface {
  SurfaceTriangles surface;  ///< closed and consistently oriented (m), the input's vertices
  int boundary_edges = 0;    ///< boundary edges of the input
  int loops = 0;             ///< boundary loops filled
  /// Per loop: its vertex count n, its largest relative out-of-plane distance, and the cap
  /// triangles added (n − 2).
  std::vector<int> loop_vertices;
  std::vector<double> loop_planarity;
  std::vector<int> cap_faces;
};

/// Fills every boundary loop by ear clipping (see the file comment). A loop is accepted when it
/// has at least min_loop_vertices vertices, its relative out-of-plane distance is at most
/// planarity_tolerance and its projection is a simple polygon (ear clipping never gets stuck).
/// The cap triangles traverse each boundary edge opposite to the input face that owns it, so the
/// result is consistently oriented. Vertices with identical coordinates are merged first.
/// @throws InvalidInput "<what>: boundary loop k ..." naming the failed test and its value, for a
///   surface without boundary ("already closed"), a non-manifold edge or out-of-range options;
///   the result is checked closed and consistently oriented.
CappedSurface cap_open_surface(const SurfaceTriangles& surface, const CapOptions& options = {},
                               const char* what = "surface");

}  // namespace softgrasp::fem
