#pragma once
/// @file
/// Human distal thumb models (issue 7 item 2): soft tissue over a rigid distal phalanx whose
/// surface nodes are fixed, meshed into linear tets by gmsh (gmsh_mesher.hpp). Two sources:
///  * make_parametric_thumb: an analytic outer surface with anatomical dimensions (ThumbAnatomy);
///  * make_thumb_from_surface: a user's closed (e.g. capped, surface_capping.hpp) thumb surface
///    with the bone as a given inner surface or as an ellipsoid fitted inside it.
///
/// **Thumb frame** (parametric model; m): x along the distal segment from its proximal end
/// (x = 0, the interphalangeal joint) toward the tip (x = length), y across the segment (the
/// model is mirror-symmetric in y), z out of the nail (dorsal); the pad faces −z. This is the
/// finger frame of pad_fingertip.hpp and hand::SoftPad, so a ThumbModel's mesh can be a pad.
///
/// **Outer surface** (parametric): the image of the unit sphere u (|u| = 1) under
///   x = x_c + a(u) u_x,  y = b(u) u_y,  z = C_pad u_z (u_z < 0) or C_nail u_z^(2/n) (u_z ≥ 0),
/// with x_c = base half-length A_b, A_b + A_t = length, pad weight w = u_z² below the equator
/// (0 above), a = (1 − w)·(A_t or A_b by the sign of u_x) + w·A_pad, b = (1 − w)·W/2 + w·B_pad,
/// A_pad = √(ρ₁ C_pad), B_pad = √(ρ₂ C_pad). The map is a diffeomorphism (triangular Jacobian
/// with positive diagonal), so the mapped icosphere is closed and outward-oriented. At the pad
/// centre (x_c, 0, −C_pad) (u = −e_z) the surface has outward normal −z and principal radii
/// exactly ρ₁ (along x) and ρ₂ (across), as an ellipsoid would; the nail side (z ≥ 0) has the
/// superellipse cross-section |y/b|² + |z/C_nail|^n = 1 (n = nail_exponent ≥ 2: n = 2 is an
/// ellipse, larger n flattens the nail side). The bone is the ellipsoid with semi-axes
/// (bone_length/2, bone_width/2, bone_depth/2) centred at (bone_offset, 0, bone_height).

#include <optional>
#include <string>
#include <vector>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/mesh/gmsh_mesher.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// Dimensions of the parametric distal thumb (m). Sources: anthropometric surveys report the
/// thumb's segment lengths and breadths, but no source available to this project gave the
/// numbers of every field below; where a field says "not found" the value is a plausible adult
/// size chosen by us, not a measurement, and it should be replaced when a measured value is at
/// hand. What was read (URL, sentence) is listed in data/human_fingerpad.json "notes"; none of
/// it is a distal-segment dimension of the thumb, so no default was changed.
struct ThumbAnatomy {
  /// Distal segment length, interphalangeal joint to tip (m), > 0. Chatzıoglou, Pınar & Govsa
  /// 2024 (Anat Cell Biol 57(2):172–182) report a whole-thumb length of 49.5 ± 5.5 mm (51 young
  /// adults); the distal share (≈ 0.6 of it, so ≈ 30 mm) is our estimate: the distal segment
  /// length itself was not found.
  double length = 0.030;
  /// Pad width, the segment's breadth across (y) at its widest (m), > 0. Not found for the
  /// distal segment (Vergara, Agost & Gracia-Ibáñez 2018 measured thumb breadths, but their
  /// values were not available here). The widest thumb width of 11 young adults (10 men) in
  /// dorsal photographs was 2.4 ± 0.20 cm (left) and 2.5 ± 0.16 cm (right) (Int J Exerc Sci
  /// Conf Proc 8(5) art. 15, http://digitalcommons.wku.edu/ijesab/vol8/iss5/15/, abstract
  /// sentence 12), without saying where along the thumb; 20 mm chosen, below that width.
  double width = 0.020;
  /// Pad-to-nail depth (m), > 0: C_pad + C_nail, the segment's thickness along z. Not found;
  /// 15 mm chosen. (Fingertip volume shares, all digits, 35 cadavers: volar soft tissue ≈ 56 %,
  /// dorsal soft tissue ≈ 26 %, bone ≈ 18 %: Murai et al. 1997, J Hand Surg Am 22(5):935,
  /// https://bvbvf1.bib-bvb.de/vufind/PrimoRecord/cdi_proquest_miscellaneous_79324346/Description,
  /// abstract sentence 4.)
  double depth = 0.015;
  /// Share of `depth` on the pad side of the equator z = 0 (C_pad = pad_fraction · depth),
  /// in (0, 1). Not found; 0.6 chosen (the pulp is thicker than the nail bed).
  double pad_fraction = 0.6;
  /// Base half-length A_b (pad centre to the proximal end, along x) as a share of `length`,
  /// in (0, 1); the pad centre is at x = base_fraction · length. Not found; 0.55 chosen.
  double base_fraction = 0.55;
  /// Pad radius of curvature along the segment ρ₁ (m), > 0, at the pad centre. Not found for the
  /// thumb; 20 mm chosen (fingertips are often modelled as spheres of about 10 mm; the thumb pad
  /// is flatter along its length).
  double pad_radius_along = 0.020;
  /// Pad radius of curvature across the segment ρ₂ (m), > 0. Not found; 10 mm chosen.
  double pad_radius_across = 0.010;
  /// Nail-side flattening: the superellipse exponent n ≥ 2 of the dorsal cross-section
  /// (2: elliptical). No published number; 3 chosen (the nail is flatter than the pad).
  double nail_exponent = 3.0;
  /// Distal phalanx (bone) length (m), > 0. Garn et al. 1972 (Radiology 105:375, phalangeal
  /// length standards) tabulate it, but only their abstract was reached
  /// (https://pubs.rsna.org/doi/10.1148/105.2.375), without values; 21 mm chosen. For the
  /// fingers (not the thumb) a slide deck gives "distal phalanx length is 11 mm and its width is
  /// 7 mm at the tuft, and around 3.0 mm at the shaft" (C. Dumontier, "Anatomy and Physiology of
  /// the (fingertip) pulp", https://www.scribd.com/document/325141316/Anatomy-Physiology-Pulp,
  /// slide "Distal phalanx", first sentence); the thumb's own value was not found.
  double bone_length = 0.021;
  /// Bone width (y) (m), > 0; the ellipsoid stands for the shaft and tuft. Not found for the
  /// thumb (fingers: 7 mm at the tuft, 3 mm at the shaft, same slide as bone_length); 9 mm.
  double bone_width = 0.009;
  /// Bone depth (z) (m), > 0. Not found; 6 mm.
  double bone_depth = 0.006;
  /// x of the bone's centre (m); with the defaults the bone spans x ∈ [3, 24] mm, leaving 6 mm
  /// of pulp beyond the tuft. Not found; 13.5 mm chosen.
  double bone_offset = 0.0135;
  /// z of the bone's centre (m): the bone sits toward the nail. Not found; 1 mm chosen, so the
  /// pulp under the bone at the pad centre is C_pad − (bone_depth/2 − bone_height) = 7 mm.
  double bone_height = 0.001;
};

/// Options of make_parametric_thumb.
struct ParametricThumbOptions {
  ThumbAnatomy anatomy{};
  /// Resolution, 0 (coarse, close to the paper's 332 nodes / 1007 tets), 1 or 2 (finer): the
  /// outer surface is an icosphere subdivided level + 2 times (162 / 642 / 2562 vertices), the
  /// bone level + 1 times (42 / 162 / 642), and the tet size is `element_size` or, when 0,
  /// 2 / 1.5 / 1 mm. With the default anatomy: level 0 has 286 nodes / 1097 tets (42 fixed),
  /// level 1 ≈ 1.2k nodes, level 2 ≈ 5.5k nodes.
  int level = 0;
  /// Tets whose centroid is within this distance (m, > 0) of the outer surface form the skin
  /// layer (ThumbModel::tet_layer = 1); unset: a single layer (every tet 0). Used by
  /// TissuePressOptions::skin, HumanPinchOptions::skin and `softgrasp thumb --skin-thickness`.
  /// No whole-skin (epidermis + dermis) thickness of the fingertip was found; the stratum
  /// corneum alone of a finger pad is ≈ 300 µm by OCT (J R Soc Interface 10:20120467, 2013,
  /// https://pmc.ncbi.nlm.nih.gov/articles/PMC3565724/figure/RSIF20120467F1, caption sentence 4).
  /// At level 0 (2 mm tets) the layer holds 5 / 42 / 285 / 473 of the 1 097 tets at 0.3 / 0.5 /
  /// 1 / 1.5 mm (a thin skin is resolved only coarsely there) and none at 1 µm.
  std::optional<double> skin_thickness;
  double element_size = 0.0;       ///< gmsh's Mesh.MeshSizeMax (m) ≥ 0; 0: by level (above)
  std::string gmsh_executable;     ///< as GmshMeshOptions::gmsh_executable
  double timeout_seconds = 300.0;  ///< as GmshMeshOptions::timeout_seconds
};

/// A thumb model: the tet mesh (bone nodes fixed) and what a contact solve needs to place it.
struct ThumbModel {
  TetMesh mesh;  ///< tissue between the outer surface and the bone (m); bone nodes fixed
  /// Per tet: 0 subcutaneous tissue, 1 skin (ParametricThumbOptions::skin_thickness); all 0
  /// when no skin layer was asked for.
  std::vector<int> tet_layer;
  Vec3 pad_point = Vec3::Zero();     ///< pad centre on the outer surface (m)
  Vec3 pad_normal = -Vec3::UnitZ();  ///< outward unit normal at pad_point
  Vec3 nail_normal = Vec3::UnitZ();  ///< outward unit normal of the nail side (dorsal)
  double pad_radius_along = 0.0;     ///< ρ₁ (m) at pad_point, along the segment (0: unknown)
  double pad_radius_across = 0.0;    ///< ρ₂ (m) at pad_point, across (0: unknown)
  SurfaceTriangles outer;            ///< the closed outer surface that was meshed (m)
  SurfaceTriangles bone;             ///< the closed bone surface (m), its nodes fixed
};

/// Checks the anatomy: every length finite and > 0, fractions in (0, 1), nail_exponent ≥ 2,
/// B_pad = √(ρ₂ C_pad) ≤ width/2 and A_pad = √(ρ₁ C_pad) ≤ min(A_b, A_t) (the pad ellipse
/// fits the body), and the bone strictly inside the outer surface: every vertex of a fine
/// (642-vertex) bone ellipsoid has a preimage under the outer map (closed form) of norm below
/// 1 − 0.5 mm / (the smallest semi-axis of the map), i.e. roughly ≥ 0.5 mm inside.
/// @throws InvalidInput "thumb anatomy.<field>: ..." with the value.
void validate(const ThumbAnatomy& anatomy);

/// The analytic outer surface (closed, outward-oriented) of `anatomy` at icosphere subdivision
/// `subdivisions` (0..6): 10·4^s + 2 vertices, 20·4^s faces; the pad centre is vertex 1.
/// @throws InvalidInput as validate, or subdivisions out of range.
SurfaceTriangles thumb_outer_surface(const ThumbAnatomy& anatomy, int subdivisions);

/// The bone ellipsoid surface (closed, outward-oriented) at icosphere subdivision `subdivisions`.
/// @throws InvalidInput as thumb_outer_surface.
SurfaceTriangles thumb_bone_surface(const ThumbAnatomy& anatomy, int subdivisions);

/// Builds the parametric thumb (see the file comment) and meshes it with gmsh. Deterministic
/// (bit-identical reruns). Counts with the defaults: see ParametricThumbOptions::level.
/// @throws InvalidInput on invalid options (level not in 0..2, element_size < 0, skin_thickness
///   ≤ 0) or anything mesh_with_gmsh throws (gmsh missing, ...).
ThumbModel make_parametric_thumb(const ParametricThumbOptions& options = {});

/// Options of make_thumb_from_surface.
struct ThumbFromSurfaceOptions {
  /// The bone as a closed inner surface (m); unset: an ellipsoid on the outer surface's
  /// principal axes (centroid and covariance of its volume by the divergence theorem), with
  /// semi-axes `bone_scale` times those of the outer surface's equivalent ellipsoid (same second
  /// moments), shrunk further until every bone vertex is at least `bone_clearance` inside.
  std::optional<SurfaceTriangles> bone;
  double bone_scale = 0.5;         ///< in (0, 1)
  double bone_clearance = 1.5e-3;  ///< m, ≥ 0
  int bone_subdivisions = 2;       ///< icosphere subdivisions of the fitted bone, 0..5
  /// The pad's outward direction in the surface's frame (any non-zero length): pad_point is the
  /// outer vertex farthest along it, pad_normal the area-weighted normal of the faces around it.
  Vec3 pad_direction = -Vec3::UnitZ();
  double element_size = 2e-3;                ///< gmsh's Mesh.MeshSizeMax (m), > 0
  std::optional<double> skin_thickness;      ///< as ParametricThumbOptions::skin_thickness
  std::string gmsh_executable;               ///< as GmshMeshOptions
  double timeout_seconds = 300.0;            ///< as GmshMeshOptions
  std::string outer_name = "thumb surface";  ///< for messages
};

/// Meshes a closed, consistently oriented thumb surface (m) with a bone inside (given, or fitted:
/// see ThumbFromSurfaceOptions::bone). nail_normal is −pad_normal; the pad radii are 0 (unknown).
/// @throws InvalidInput for an open or inconsistently oriented surface, a given bone not inside
///   the outer surface (a bone vertex outside, by ray parity), out-of-range options, or anything
///   mesh_with_gmsh throws.
ThumbModel make_thumb_from_surface(SurfaceTriangles outer,
                                   const ThumbFromSurfaceOptions& options = {});

/// True when `point` lies inside the closed surface (ray-parity along a fixed irrational
/// direction; points within 1e-12 of the surface's size of a face are undefined).
bool point_inside_surface(const SurfaceTriangles& surface, const Vec3& point);

}  // namespace softgrasp::fem
