#pragma once
/// @file
/// A round-ended fingertip, the shape of the GraspIt! DLR hand's distal link (`link3.iv`: a
/// slightly tapered shaft closed by a spherical cap): a soft layer of given thickness over a
/// rigid core, meshed with gmsh (fem/mesh/gmsh_mesher.hpp) and graded toward one contact site.
///
/// Geometry (finger frame, as fem/fingertip/pad_fingertip.hpp: x along the finger toward the
/// tip, y across, z out of the back, the contact side facing −z). The outer surface is the
/// solid of revolution about the x axis of the meridian profile
///  - a cone (the shaft) from radius r_b at x_b = x_j − L_s (the base, a flat mounting face) to
///    the junction (x_j, r_j), r_j = √(R² − x_j²) on the cap;
///  - the spherical cap of radius R centred at the origin, from the junction to the tip (R, 0, 0).
/// The core is everything deeper than h below the curved surface; its nodes and the base's are
/// fixed (the layer is glued to a rigid core that reaches the mounting face).
///
/// Contact sites (our choice; a plane touches where the surface normal is n):
///  - flat: the shaft's mid-length on the −z side; its normal tilts by the taper angle
///    atan((r_b − r_j)/L_s) toward +x; radii of curvature ∞ along the finger, ρ/cos(taper) across;
///  - intermediate / round: on the cap where the normal tilts by intermediate_angle / round_angle
///    from −z toward +x (n = (sin θ, 0, −cos θ), point R n); both radii R.

#include <string>

#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// Dimensions and meshing of a round-ended fingertip (SI units).
struct CapsuleFingertipOptions {
  double cap_radius = 0.0106;    ///< R (m), > 0
  double junction_x = 0.0;       ///< x_j (m), |x_j| < R: where the shaft meets the cap
  double shaft_length = 0.020;   ///< L_s (m), > 0
  double base_radius = 0.0110;   ///< r_b (m), > 0
  double thickness = 0.004;      ///< h (m), in (0, min(R, r_b, r_j))
  double intermediate_angle = 35.0;  ///< θ (deg) of the intermediate site, on the cap
  double round_angle = 65.0;         ///< θ (deg) of the round site, on the cap, < 90
  PadLocation location = PadLocation::kFlat;  ///< where the mesh is graded
  double fine_size = 6e-4;      ///< tet edge (m) within fine_radius of the site, > 0
  double fine_radius = 6e-3;    ///< m, ≥ 0
  double growth = 0.5;          ///< edge growth per metre beyond the fine zone, > 0
  double element_size = 2e-3;   ///< largest tet edge (m), ≥ fine_size
  double surface_spacing = 3.5e-4;  ///< edge of the smooth surface handed to gmsh (m), > 0
  std::string gmsh_executable;  ///< empty: "gmsh" on PATH
};

/// Checks the options. @throws InvalidInput "capsule fingertip: <field>: ..." naming the value.
void validate(const CapsuleFingertipOptions& options);

/// The contact site of a location (see the file comment); radius_along is +∞ at the flat site.
/// @throws InvalidInput on invalid options or a cap angle off the cap.
PadContactSite capsule_contact_site(const CapsuleFingertipOptions& options,
                                    PadLocation location);

/// Depth (m) of a point below the curved outer surface (shaft and cap; the base face is not
/// counted): the distance to the meridian profile, positive inside.
double capsule_depth(const CapsuleFingertipOptions& options, const Vec3& point);

/// Meshes the fingertip with gmsh, graded toward the site of `options.location`: the nodes on
/// the base face (x = x_b) and those at depth ≥ h (capsule_depth) are fixed.
/// @throws InvalidInput on invalid options, a missing gmsh or a failed meshing.
TetMesh make_capsule_fingertip(const CapsuleFingertipOptions& options);

}  // namespace softgrasp::fem
