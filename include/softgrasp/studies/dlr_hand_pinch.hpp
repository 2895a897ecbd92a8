#pragma once
/// @file
/// Configurations of the GraspIt! DLR hand (read by io::read_graspit_robot) that pinch the cube
/// between two fingers' distal link tips (studies/link_tip_pad.hpp) at the flat, intermediate or
/// round site: the third pad of the sensitivity grid (issue 16: "where the GraspIt! DLR hand
/// reaches flat / intermediate / round contacts on the cube, those configurations").
///
/// For each location the search finds DOF values of the two fingers and the tip azimuths φ_A,
/// φ_B (the tips are solids of revolution, so the site may face any way about the link axis)
/// such that the sites touch two opposite faces of the cube: the pad normals opposite
/// (n_A = −n_B), the sites L apart along them and on one line with them (no lateral offset).
/// These five conditions leave a family of solutions; the search (Levenberg–Marquardt on the
/// joint values through a smooth map into their limits, deterministic multi-start) picks the one
/// nearest the middle of the joint ranges among those where no vertex of the hand's geometry
/// lies inside the cube (beyond 0.1 mm; the palm and the two fingers' links are checked, the
/// other fingers are taken as moved out of the way). The cube is centred
/// between the sites, its x axis the face normal toward finger A (as grasp/paper_experiment.hpp)
/// and its y axis finger A's across direction.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/hand/hand.hpp"
#include "softgrasp/studies/link_tip_pad.hpp"

namespace softgrasp::studies {

/// Which fingers pinch, and how hard to look.
struct DlrPinchOptions {
  std::string link_a = "chain0_link3";  ///< finger A's distal link (the thumb)
  std::string link_b = "chain2_link3";  ///< finger B's distal link (the middle finger)
  double cube_edge = 0.050;             ///< L (m), > 0
  /// Deterministic starting points, ≥ 1 (400 take ≈ 0.1 s per location; with 40 the flat site
  /// of the DLR hand found only configurations whose link3 knuckle enters the cube).
  int starts = 400;
  double tolerance = 1e-7;              ///< on every condition (m, or rad × 1 m), > 0
};

/// The configuration found for one location, or why there is none.
struct DlrPinch {
  fem::PadLocation location = fem::PadLocation::kFlat;
  bool found = false;
  std::string reason;  ///< why not found
  Eigen::VectorXd dof_values;  ///< every DOF of the hand (rad)
  double azimuth_a = 0.0;      ///< φ_A (rad) of the site about A's tip axis
  double azimuth_b = 0.0;
  double residual = 0.0;       ///< largest condition residual (m)
  /// The cube in the palm frame (m).
  Eigen::Isometry3d cube_in_palm = Eigen::Isometry3d::Identity();
  /// Each tip's capsule finger frame (site at azimuth 0) in the cube frame O: maps the pad's
  /// FEM patch onto the faces (place_link_tip_patch).
  Eigen::Isometry3d tip_a_in_object = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d tip_b_in_object = Eigen::Isometry3d::Identity();
  /// Angle (deg) between the two tips' axes projected on the faces: 0 when the fingers point
  /// the same way along the face.
  double axes_angle_on_face = 0.0;
  int starts_tried = 0;
  int starts_converged = 0;  ///< meeting the conditions, before the collision check
};

/// Searches a configuration per location (`solves` give the sites, in their order).
/// @throws InvalidInput for unknown links, a tip fit that does not match them, or bad options.
std::vector<DlrPinch> find_dlr_pinches(const hand::Hand& hand, const LinkTipFit& tip_a,
                                       const LinkTipFit& tip_b,
                                       const std::vector<LinkTipSolve>& solves,
                                       const DlrPinchOptions& options = {});

/// The grid pad of the found configurations: each location's patch placed by its pinch; a
/// location the hand does not reach has no values and the reason (GridPatch::missing).
GridPad dlr_hand_grid_pad(const std::vector<DlrPinch>& pinches,
                          const std::vector<LinkTipSolve>& solves);

}  // namespace softgrasp::studies
