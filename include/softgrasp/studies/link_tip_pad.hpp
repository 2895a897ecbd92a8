#pragma once
/// @file
/// The pad shape of a GraspIt! link as a second pad geometry of the sensitivity grid (issue 16):
/// the round tip of the DLR hand's distal link (`models/robots/DLR/iv/link3.iv`) fitted as a
/// fem::CapsuleFingertipOptions shape, meshed by gmsh with the built-in pad's soft layer, pressed
/// on the cube face at each location and mapped onto both faces as a GridPatch.
///
/// The fit reads the Inventor file (mm → m) and looks for a closed component that is a solid of
/// revolution: its vertices lie on rings (equal axial coordinate, equal distance from the axis),
/// with a single vertex at the tip. The rings nearest the tip that lie on one sphere centred on
/// the axis (within 0.05 mm) form the cap; the shaft is the cone from the last cap ring to the
/// base ring. The file's tessellation (a 20-gon per ring in link3.iv, facets ≈ 3.4 mm wide) is
/// far coarser than a contact patch, so the smooth shape through its vertices is meshed, not the
/// facets.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/fingertip/capsule_fingertip.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/object/triangle_mesh.hpp"
#include "softgrasp/studies/sensitivity_grid.hpp"

namespace softgrasp::studies {

/// The fitted tip of one link file.
struct LinkTipFit {
  std::filesystem::path file;
  /// The fitted shape (m) with the thickness and meshing of the options passed to fit_link_tip.
  fem::CapsuleFingertipOptions capsule;
  int component_vertices = 0;  ///< vertices of the tip component
  int rings = 0;               ///< rings of the component (the tip vertex not counted)
  int cap_rings = 0;           ///< of which on the cap sphere
  int vertices_per_ring = 0;   ///< the most in one ring (20 in link3.iv)
  double cap_residual = 0.0;   ///< largest |distance − R| of a cap ring vertex (m)
  double shaft_residual = 0.0; ///< largest distance of a shaft ring from the cone line (m)
  /// The finger frame of the capsule in the file's frame (m): origin at the cap's centre, x
  /// toward the tip.
  Vec3 center_in_file = Vec3::Zero();
  Vec3 axis_in_file = Vec3::UnitX();
};

/// Fits the round tip of a GraspIt! link file (.iv or .wrl, mm). `meshing` supplies the layer
/// thickness, the cap site angles and the mesh sizes; its geometry fields are replaced.
/// @throws InvalidInput "link tip <file>: ..." for an unreadable file or one without a round tip,
///   or a thickness the fitted shape cannot hold.
LinkTipFit fit_link_tip(const std::filesystem::path& file,
                        const fem::CapsuleFingertipOptions& meshing = {});

/// The same fit on a link's surface already read (m, e.g. a hand::Link's geometry, in its link
/// frame); `name` labels messages and LinkTipFit::file.
LinkTipFit fit_link_tip(const object::TriangleMesh& surface, const std::string& name,
                        const fem::CapsuleFingertipOptions& meshing = {});

/// How the fitted pad is pressed for the grid (the experiment's settings by default).
struct LinkTipPadOptions {
  double normal_force = 5.0;                 ///< f_n (N), > 0: the Table I force
  fem::ElasticMaterial material{0.8e6, 0.3};  ///< the paper's pad rubber
  double friction_coefficient = 1.0;         ///< for τ_max; e_z does not depend on it
  int max_iterations = 60;                   ///< active-set iterations, ≥ 1
  double cube_edge = 0.050;                  ///< L (m), > 0
  std::vector<fem::PadLocation> locations = {fem::PadLocation::kFlat,
                                             fem::PadLocation::kIntermediate,
                                             fem::PadLocation::kRound};
};

/// One FEM solve of the fitted pad at one location, in the capsule's finger frame.
struct LinkTipSolve {
  double normal_force = 0.0;  ///< f_n (N)
  fem::PadContactSite site;
  fem::PlaneContactResult result;  ///< status, approach, patch (COP, convex boundary, e_z)
  int mesh_nodes = 0;
};

/// One solve per location (a mesh graded at its site, the linear contact solver).
/// @throws InvalidInput on invalid options or a failed meshing.
std::vector<LinkTipSolve> solve_link_tip(const LinkTipFit& fit,
                                         const LinkTipPadOptions& options = {});

/// A solve's patch as a GridPatch, both contacts placed by `pad_to_object_a` / `_b` (capsule
/// finger frame → object frame O, rigid); the plane's advance is undone so that the patch lies
/// on the face the site is mapped to.
GridPatch place_link_tip_patch(const LinkTipSolve& solve,
                               const Eigen::Isometry3d& pad_to_object_a,
                               const Eigen::Isometry3d& pad_to_object_b);

/// The solves placed directly on the cube: each site at the centre of the face x = +L/2 with
/// the contact normal −x and the pad's across direction y along the object's y; finger B the
/// mirror image through x = 0 (the symmetric pinch of paper Fig. 4). A non-converged solve
/// gives a patch with its status.
/// @throws InvalidInput on invalid options or a failed meshing.
GridPad link_tip_grid_pad(const LinkTipFit& fit, const LinkTipPadOptions& options = {});
GridPad link_tip_grid_pad(const LinkTipFit& fit, const std::vector<LinkTipSolve>& solves,
                          double cube_edge);

}  // namespace softgrasp::studies
