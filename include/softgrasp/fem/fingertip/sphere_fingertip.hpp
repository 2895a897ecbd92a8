#pragma once
/// @file
/// Parametric hemispherical fingertip (issue 3 `sphere`), meshed without an external mesher and
/// graded toward the pole, for Hertz validation.

#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// Geometry and mesh grading of the hemisphere. The body is {|x| ≤ R, z ≤ 0}: its flat face
/// z = 0 is fixed and its pole, the contact point, is at (0, 0, −R); a plane pressing on it has
/// the outward normal +e_z.
struct SphereFingertipOptions {
  double radius = 0.01;  ///< R (m), > 0.
  /// Expected contact radius a (m), in (0, R]: sets the element size at the pole. Use a Hertz
  /// estimate (hertz_sphere_on_plane) for the largest force to be applied.
  double contact_radius = 0.001;
  /// Longest tet edge in the contact zone is ≤ a / elements_across_contact (in [1, 200]). The
  /// surface triangles are smaller than the longest tet edge: the default 7 gives about 11 surface
  /// edges across a (mean edge length), the ≥ 10 that 3 % radius checks need (REFERENCES §4).
  double elements_across_contact = 7.0;
  /// The contact zone is the ball of radius fine_zone_factor·a about the pole (≥ 1).
  double fine_zone_factor = 1.3;
  /// Outside the contact zone the target edge grows by `growth` per metre of distance (> 0).
  double growth = 0.35;
  /// Largest edge (m); 0 means R/2.
  double max_element_size = 0.0;
};

/// Meshes the hemisphere deterministically: a Kuhn (6 tets per cube) lattice of the half cube
/// [−1,1]²×[−1,0] is refined by conforming newest-vertex bisection (Maubach's rule, 3 similarity
/// classes, so no slivers appear) until every tet's longest edge meets the target size, and is
/// then mapped onto the half ball by the cube-to-ball map
/// x' = x √(1 − y²/2 − z²/2 + y²z²/3) (and cyclically), which sends the cube's faces onto the
/// sphere and the face z = 0 onto the flat disc. Nodes on z = 0 are fixed.
/// @throws InvalidInput on out-of-range options.
TetMesh make_sphere_fingertip(const SphereFingertipOptions& options = {});

}  // namespace softgrasp::fem
