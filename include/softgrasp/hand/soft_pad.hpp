#pragma once
/// @file
/// A soft fingertip pad mounted on a link: its FEM model (the parametric pad of
/// fem/fingertip/pad_fingertip.hpp or a Gmsh tet mesh), its placement in the link frame, its material, and
/// queries the contact pipeline needs (the undeformed outer surface, the pad location angle).

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"
#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::hand {

/// A soft pad on a link. The pad's finger frame (fem/fingertip/pad_fingertip.hpp: x along the finger toward
/// the tip, y across, z out of the back of the finger, the pad facing −z) is placed in the link
/// frame by `placement`.
struct SoftPad {
  /// The parametric pad (used when mesh_file is empty).
  fem::PadFingertipOptions pad{};
  /// A Gmsh .msh tet mesh of the pad in the finger frame (m, physical group "fixed" on the rigid
  /// core); used instead of `pad` when non-empty.
  std::string mesh_file;
  /// An in-memory tet mesh of the pad in the finger frame (m; fixed nodes on the rigid core),
  /// e.g. a fem::ThumbModel's mesh; used instead of `pad` and `mesh_file` when set. Shared, not
  /// copied, by copies of the pad.
  std::shared_ptr<const fem::TetMesh> mesh;
  /// Pad finger frame → link frame (m).
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  fem::ElasticMaterial material{0.8e6, 0.3};  ///< the pad's rubber (paper §IV-D: E = 0.8 MPa)
  /// Per-tet materials of the in-memory `mesh` (e.g. skin over subcutaneous tissue on a
  /// fem::ThumbModel's tet_layer), used by the pad's FEM instead of `material` when set; only
  /// with `mesh` (one entry per tet of it). Shared, not copied, by copies of the pad.
  std::shared_ptr<const fem::MaterialField> materials;
  std::string friction_material = "rubber";   ///< name in the friction table
};

/// Checks the pad (options through fem::pad_contact_site, finite rigid placement, material,
/// materials: only with `mesh` and valid for it — fem::validate(MaterialField), e.g. a field with
/// another tet count than the mesh —, non-empty friction material). Does not read mesh_file.
/// @param where field path for messages, e.g. "link 'distal'/soft_pad".
/// @throws InvalidInput "<where>.<field>: ..." (materials: "<where>.materials...").
void validate(const SoftPad& pad, const std::string& where = "soft_pad");

/// The pad's undeformed outer (contact) surface in the link frame (m), an open patch with
/// outward normals (faces counter-clockwise seen from outside the pad).
/// Parametric pad: the ellipsoid patch S(α, β) of fem/fingertip/pad_fingertip.hpp on a grid with
/// α = 0 and β = 0 as grid lines (so the flat point (0, 0, −C) is a vertex) and edges of at
/// most `max_edge` (m, > 0) along the parameter lines. Mesh file or in-memory mesh: the tet mesh's boundary faces
/// that have at least one free (not fixed) node, i.e. everything but the glued core face.
/// @throws InvalidInput on an invalid pad or max_edge, or an unreadable mesh file.
object::TriangleMesh pad_surface(const SoftPad& pad, double max_edge = 1e-3);

/// The along-finger tilt θ (deg) of the pad's outward surface normal n at the surface point
/// closest to `point_in_link` (link frame, m): θ = atan2(n_x, −n_z) in the pad finger frame, so
/// 0 at the flat middle of the pad, 90 at the tip, as fem::PadFingertipOptions::flat_angle,
/// intermediate_angle, round_angle. Parametric pad: the exact closest point on the ellipsoid
/// patch (grid search then Gauss–Newton on (α, β), clamped to the patch). Mesh file: the normal of
/// the closest boundary face of pad_surface.
/// @throws InvalidInput as pad_surface, or for a non-finite point.
double pad_location_angle(const SoftPad& pad, const Vec3& point_in_link);

}  // namespace softgrasp::hand
