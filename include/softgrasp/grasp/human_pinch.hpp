#pragma once
/// @file
/// The human-hand pinch (issue 7 item 5): a built-in two-finger "human" hand — the distal
/// segments of a thumb and an index finger, each a link with a soft pad made from the parametric
/// thumb model (fem/tissue/thumb.hpp) — holding a small cube, evaluated through analyze_grasp with
/// rigid point contacts (pcwf), soft fingers with GraspIt!'s analytic mattress-model e_z (sfc)
/// and the FEM finite-area contacts (finite_area), side by side.
///
/// Hand frame (palm, the root link): the cube's centre at the origin; the thumb at x > 0 with
/// its pad facing −x, the index at x < 0 facing +x, both fingers pointing along +z and closing
/// along x by one prismatic DOF each ("thumb_press", "index_press", m). The pad centre of each
/// finger (ThumbModel::pad_point) lies on the x axis, so the contacts sit at the centres of the
/// cube faces x = ±size/2 (an antipodal pair, REFERENCES §2). The index is the thumb turned by a
/// half-turn about z (the same mesh when index_scale = 1), so the pinch is symmetric under
/// (x, y, z) → (−x, −y, z) and the pipeline solves the FEM once.
///
/// Measured with the defaults (level-0 thumb, 286 nodes / 1097 tets, E = 0.1 MPa, ν = 0.49,
/// 2.5 N per finger, 25 mm cube, μ = 1; 7 s on the 2-core machine): FEM contact radius 5.72 mm,
/// FEM e_z 3.49 mm, mattress e_z 3.84 mm (F = 5 N, h = 3 mm); ε_L1 pcwf 0, sfc 0.177,
/// finite_area 0.160; ε_L∞ 0, 0.348, 0.316.

#include <optional>
#include <string>
#include <vector>

#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"
#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/grasp/scene.hpp"

namespace softgrasp::grasp {

/// GraspIt!'s analytic soft contact (the mattress / elastic-foundation model, REFERENCES §3).
struct MattressContact {
  double approach = 0.0;     ///< δ = √(F h / (E π √(R′R″))) (m)
  double semi_axis_1 = 0.0;  ///< a = √(2 δ R′) (m)
  double semi_axis_2 = 0.0;  ///< b = √(2 δ R″) (m)
  double e_z = 0.0;          ///< (8/15) √(ab) (m)
};

/// The mattress model for relative principal radii R′, R″ (m, > 0; a fingertip on a plane: the
/// fingertip's own radii), Young's modulus E (Pa, > 0), normal force F (N, > 0; GraspIt!'s
/// static analysis fixes 5 N) and layer thickness h (m, > 0; GraspIt! hard-wires 3 mm).
/// @throws InvalidInput naming the argument and its value.
MattressContact graspit_mattress_contact(double radius_1, double radius_2, double youngs_modulus,
                                         double force = 5.0, double thickness = 3e-3);
/// graspit_mattress_contact(...).e_z.
double graspit_mattress_e_z(double radius_1, double radius_2, double youngs_modulus,
                            double force = 5.0, double thickness = 3e-3);

/// Options of the human pinch (SI units).
struct HumanPinchOptions {
  /// The thumb (and, scaled by index_scale, the index) pad model; level 0 is the paper-sized
  /// mesh (fast), level 1 resolves the contact better.
  fem::ParametricThumbOptions thumb{};
  /// Index distal segment = the thumb model scaled by this factor (> 0). 1: the same model on
  /// both fingers (a symmetric pinch); we found no cited index/thumb distal-segment size ratio,
  /// so none is assumed by default (the one ratio found is of the nails: "the index fingernail
  /// is 75% of the thumbnail", Boike et al. 2025, J Hand Surg Glob Online,
  /// https://tomesphere.com/paper/PMC12309929.md, abstract sentence 6).
  double index_scale = 1.0;
  /// Tissue: E (Pa) in the range fitted to fingertips with Hertz (REFERENCES §6: 0.07–0.2 MPa),
  /// ν = 0.49 (near-incompressible; the neo-Hookean solver then uses the ANP element).
  fem::ElasticMaterial tissue{1.0e5, 0.49};
  /// Skin layer of both pads: when set, the tets with thumb.tet_layer 1 (the model must have a
  /// skin layer: thumb.skin_thickness) are made of it and the rest of `tissue`
  /// (hand::SoftPad::materials, one field shared by both pads); unset: one tissue. The mattress
  /// e_z still uses `tissue`'s E (GraspIt!'s model has one layer). A skin much stiffer than the
  /// tissue needs smaller load steps (more `load_steps`: a 1 MPa skin over 0.1 MPa fails with
  /// 0.5 N steps, docs/fem.md "Tissue layers"; the tests use 8 steps at 2.5 N for 0.3 MPa).
  std::optional<fem::ElasticMaterial> skin;
  double cube_size = 0.025;           ///< edge length of the cube (m), > 0
  double grip_force = 5.0;            ///< total normal force (N), split equally: 2.5 N per finger
  double friction_coefficient = 1.0;  ///< μ at both contacts (skin is not in GraspIt!'s table)
  /// F of the mattress e_z (N): GraspIt!'s static analysis fixes 5 N whatever the grip.
  double mattress_force = 5.0;
  double mattress_thickness = 3e-3;  ///< GraspIt!'s hard-wired layer thickness h (m)
  int ellipsoid_points = 40;  ///< soft-finger ellipsoid points per contact (WrenchSetOptions)
  bool compute_volumes = false;
  int load_steps = 4;  ///< neo-Hookean load ramp of the FEM solves
};

/// What run_human_pinch returns.
struct HumanPinchReport {
  Scene scene;             ///< the scene that was analysed (hand, cube, models)
  GraspAnalysis analysis;  ///< evaluations in the order pcwf, sfc (mattress e_z), finite_area
  int mesh_nodes = 0;      ///< nodes of the thumb's pad mesh
  int mesh_tets = 0;       ///< tets of the thumb's pad mesh
  /// Per contact (order of analysis.detection.contacts): the mattress e_z from that finger's pad
  /// radii (m), the FEM e_z (m) and the FEM contact radius √(area/π) (m); FEM values 0 when the
  /// solve did not converge.
  std::vector<double> mattress_e_z;
  std::vector<double> fem_e_z;
  std::vector<double> contact_radius;
  /// L1 epsilon of each evaluation (nullopt where it has no quality), order of
  /// analysis.evaluations.
  std::vector<std::optional<double>> epsilon_l1;
  std::vector<std::optional<double>> epsilon_linf;
};

/// The human hand with soft pads from `thumb` (index = thumb scaled by options.index_scale),
/// the cube and the models pcwf, sfc (e_z = the mattress e_z of the thumb's pad radii; with
/// index_scale ≠ 1 the mean of both fingers'), finite_area; the fingers start 2 mm from the cube
/// and close until contact.
/// @throws InvalidInput on out-of-range options, an invalid skin, or a skin with a thumb that has
///   no skin layer ("human pinch.skin: the thumb model has no skin layer ...") or a tet_layer of
///   another size than its mesh's tets.
Scene make_human_pinch_scene(const HumanPinchOptions& options, const fem::ThumbModel& thumb);

/// Builds the thumb (make_parametric_thumb), the scene and runs analyze_grasp. FEM
/// non-convergence shows in the analysis (status per contact), never as an exception.
/// @throws InvalidInput on invalid options or when gmsh is missing.
HumanPinchReport run_human_pinch(const HumanPinchOptions& options = {});

}  // namespace softgrasp::grasp
