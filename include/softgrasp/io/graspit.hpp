#pragma once
/// @file
/// GraspIt! files: robot XML (hands), body XML (objects) and world XML (scenes), with Inventor /
/// VRML geometry read through io::read_inventor_file. GraspIt! units are mm and degrees; the
/// results are in m and rad.
///
/// Kinematics (GraspIt! joint.cpp): each <chain> starts at its <transform> in the palm frame
/// (children composed left to right, T = E1 · E2 · …: <translation> mm, <rotation>"deg axis",
/// <rotationMatrix> 9 numbers taken column by column
/// (GraspIt!'s column-major mat3, transposed, in its row-vector convention), <fullTransform>"(w x y
/// z)[x y z]"); each <joint> is the Denavit–Hartenberg transform
///   T = Rz(θ) · Tz(d) · Tx(a) · Rx(α),
/// where the entry naming a DOF ("d<k>[*ratio][+offset]", θ for Revolute, d for Prismatic) holds
/// the joint value q = ratio · dof_k plus the fixed offset (deg or mm). The DOF value is in rad
/// (mm → m for prismatic) and <minValue>/<maxValue> bound q (without the offset). Each <link>
/// follows the joints its dynamicJointType consumes (Revolute, Prismatic: 1, Universal: 2,
/// Ball: 3); a joint followed by no link of its own gets a geometry-free link "<chain>_j<k>".
/// In softgrasp a joint is origin · M(q) with the child frame after the motion, so the fixed part
/// F = Rz(offset)·Tz(d)·Tx(a)·Rx(α) of joint k becomes the origin of joint k+1 (and the link's
/// geometry is stored pre-multiplied by F): link poses equal GraspIt!'s link frames times F.
/// DOF limits are the intersection of the coupled joints' limits divided by their ratios.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "softgrasp/hand/hand.hpp"
#include "softgrasp/object/object.hpp"

namespace softgrasp::io {

/// Reads a GraspIt! robot XML (e.g. models/robots/DLR/DLR.xml): the palm and link body files
/// are looked up in the robot's "iv/" folder (GraspIt!'s convention), then next to the XML.
/// Links are named "palm" and "chain<c>_<link file stem>"; joints "chain<c>_j<k>"; DOFs "d<k>".
/// @throws InvalidInput "graspit robot <path>: <what>" naming the element or missing file.
hand::Hand read_graspit_robot(const std::filesystem::path& xml);

/// Reads a GraspIt! body XML (e.g. models/objects/cube.xml: <geometryFile> .iv/.wrl (Coin3D) or
/// .off/.ply/.obj/.stl (assimp), optional <geometryScaling>, <material>) into an object named after
/// the file's stem, geometry in m; the material is "plastic" (GraspIt!'s most common) when the
/// file names none.
/// @throws InvalidInput "graspit body <path>: <what>".
object::Object read_graspit_object(const std::filesystem::path& xml);

/// Options of read_graspit_world.
struct GraspitWorldOptions {
  /// When true, robots and bodies whose files are missing are skipped and listed in
  /// GraspitWorld::missing_files; when false (default) the first one throws.
  bool skip_missing = false;
};

/// A GraspIt! world: robots with poses and DOF values, bodies with poses.
struct GraspitWorld {
  struct Robot {
    std::filesystem::path file;
    hand::Hand hand;
    Eigen::Isometry3d pose;      ///< palm in the world (m)
    Eigen::VectorXd dof_values;  ///< rad / m, clamped to the DOF limits
  };
  struct Body {
    std::filesystem::path file;
    object::Object body;
    Eigen::Isometry3d pose;  ///< body in the world (m)
    bool graspable = true;   ///< <graspableBody> (true) or <obstacle> (false)
  };
  std::vector<Robot> robots;
  std::vector<Body> bodies;
  std::vector<std::string> missing_files;  ///< with skip_missing: files not found
};

/// Reads a GraspIt! world XML. <filename> entries are resolved against the world file's folder,
/// its parent (the GraspIt! root, as in shared/graspit-models/worlds/…) and $GRASPIT.
/// @throws InvalidInput "graspit world <path>: <what>" (a missing model names the file and the
///   places searched).
GraspitWorld read_graspit_world(const std::filesystem::path& xml,
                                const GraspitWorldOptions& options = {});

}  // namespace softgrasp::io
