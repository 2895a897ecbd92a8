#pragma once
/// @file
/// A built-in two-finger hand modelled on the fingers of the DLR Hand II (the paper's
/// experiment, Fig. 4): two planar fingers facing each other, each with a base flexion DOF and a
/// middle DOF that drives the middle joint and, coupled 1.047619 : 1, the distal joint; soft pads
/// (fem::PadFingertipOptions, E = 0.8 MPa) on the distal links.
///
/// Dimensions (mm), from the GraspIt! DLR model (shared/graspit-models/models/robots/DLR/DLR.xml
/// and its link geometry): base-flexion axis → middle axis 100.35 (DH a of joint 1), middle axis →
/// distal axis 40 (DH a of joint 2), distal coupling ratio 1.047619 (joint 3's theta
/// "d2*1.047619"), limits base [−20°, 70°], middle [0°, 100°] (distal then [0°, 104.76°]); the
/// distal link of DLR link3.iv reaches 46.5 mm beyond the distal axis and is 22 mm wide, so the
/// pad's centre sits 22.5 mm along the distal link (tip at 46.5 mm) and its half-width is the
/// default 11 mm. The abduction joint of the real finger is left out (the pinch is planar); the
/// finger mount (each finger splayed outward by `mount_tilt`, bases `base_separation` apart) is our
/// choice, so that a 50 mm cube is pinched at all three pad locations within the joint limits.
/// Published DLR Hand II link lengths are not used. With the defaults a 50 mm cube is pinched at
/// (base, middle) = (21.2°, 1.85°) flat, (5.7°, 26.5°) intermediate, (−6.9°, 47.3°) round, its
/// centre 163 / 169 / 142 mm above the palm (dlr_cube_pinch; tests/hand/dlr_hand_test.cpp).
///
/// Frames. Palm (root link "palm"): fingers extend along +z, finger "f0" at x > 0, finger "f1" at
/// x < 0, both in the plane y = 0, closing toward x = 0. Finger links ("f<i>_proximal",
/// "f<i>_middle", "f<i>_distal"): x along the finger toward the tip, z out of the back of the
/// finger (away from the other finger), y the flexion axis (positive DOF values close). The
/// distal link's frame is the pad's finger frame shifted by `pad_offset` along x. DOFs:
/// "f<i>_base", "f<i>_middle".

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/hand/hand.hpp"

namespace softgrasp::hand {

/// Parameters of the built-in hand (SI units; angles in degrees).
struct DlrHandOptions {
  fem::PadFingertipOptions pad{};    ///< the distal pads (paper: E = 0.8 MPa)
  double proximal_length = 0.10035;  ///< base axis → middle axis (m), > 0
  double middle_length = 0.040;      ///< middle axis → distal axis (m), > 0
  double pad_offset = 0.0225;        ///< distal axis → pad centre along the distal link (m), > 0
  double distal_ratio = 1.047619;    ///< distal joint = ratio · middle DOF, > 0
  double base_separation = 0.050;    ///< distance between the two finger bases (m), > 0
  double mount_tilt = 25.0;          ///< outward splay of each finger at q = 0 (deg), [0, 90)
};

/// The two-finger DLR-style hand: 7 links (palm, 3 per finger), 6 revolute joints, 4 DOFs.
/// Link geometry: boxes (palm, proximal, middle, distal core) that stay behind the pad surface.
/// @throws InvalidInput on out-of-range options.
Hand make_dlr_two_finger_hand(const DlrHandOptions& options = {});

/// A symmetric pinch of an axis-aligned cube (centre on the z axis of the palm) between the two
/// distal pads, touching each pad at the given location (θ of fem::PadFingertipOptions).
struct CubePinch {
  Eigen::VectorXd dof_values;  ///< f0_base, f0_middle, f1_base, f1_middle (rad)
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  ///< cube centre, palm frame
  std::array<Vec3, 2> contact_points;   ///< on the pads' outer surfaces, palm frame (m)
  std::array<Vec3, 2> contact_normals;  ///< into the cube (the pads' outward normals), palm frame
};

/// Solves the pinch for make_dlr_two_finger_hand(options): the distal orientation follows from
/// the pad normal at θ facing the cube face; the middle DOF (smallest root in its range) from the
/// contact point lying on the face x = ±cube_size/2.
/// @throws InvalidInput if cube_size ≤ 0 or no configuration within the limits touches.
CubePinch dlr_cube_pinch(const DlrHandOptions& options, fem::PadLocation location,
                         double cube_size = 0.05);

}  // namespace softgrasp::hand
