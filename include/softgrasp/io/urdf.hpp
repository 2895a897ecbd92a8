#pragma once
/// @file
/// Hands from URDF robot descriptions, read with urdfdom.

#include <filesystem>

#include "softgrasp/hand/hand.hpp"

namespace softgrasp::io {

/// Reads a URDF file into a Hand (named after <robot name>), links and joints in file order.
///
/// Joints: revolute and prismatic (limits from <limit>, required), continuous (revolute with
/// limits [−π, π]), fixed. Each revolute, continuous or prismatic joint without <mimic> gets a
/// DOF of its own name (its limits, intersected with those of the joints mimicking it); a
/// <mimic joint multiplier offset> joint is coupled to its master's DOF, q = multiplier·q_master
/// + offset (chains of mimics compose). Axes are normalised.
/// Geometry per link: its <collision> elements, or its <visual> ones when it has none, each placed
/// by its <origin>: box (full sizes), cylinder (axis z, centred, 48 segments), sphere
/// (24 × 48 quads), mesh through io::read_mesh_file with <mesh scale> applied; a mesh filename is
/// resolved as "package://pkg/rest" (the nearest directory named pkg among the URDF's ancestors
/// and their children, then the entries of $ROS_PACKAGE_PATH), "file://abs", absolute, or relative
/// to the URDF's directory. URDF units are metres and radians already.
/// @throws InvalidInput "urdf file <path>: <what>" for a missing file, malformed XML (tinyxml2's
///   message with the line), a root other than <robot>, an unknown or unsupported joint type
///   (floating, planar), a missing mesh file (named), an invalid mimic, a model urdfdom rejects,
///   or anything hand::Hand rejects.
hand::Hand read_urdf(const std::filesystem::path& path);

}  // namespace softgrasp::io
