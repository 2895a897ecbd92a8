#pragma once
/// @file
/// A grasp scene (issue 4 item 3): a hand at a pose with its joint values (or "close until
/// contact"), an object at a pose with its material, the grip force, the contact models to
/// evaluate side by side, and the grasp-quality settings. A validated value type; the JSON
/// schema that produces it is read by io::read_scene_file (docs/scene.md).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "softgrasp/hand/hand.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/object/friction_table.hpp"
#include "softgrasp/object/object.hpp"
#include "softgrasp/wrench/contact_wrench_set.hpp"

namespace softgrasp::grasp {

/// A contact model to evaluate (REFERENCES §1, paper §III).
enum class ModelChoice {
  kPoint,       ///< "pcwf": point contact with friction at every contact
  kSoftFinger,  ///< "sfc": soft finger with the scene's given e_z at every contact
  kSoftFingerFem,  ///< "sfc_fem": soft finger at the FEM pressure centre with the FEM's e_z
  kFiniteArea,     ///< "finite_area": the paper's finite-area contact from the FEM patch
};
/// "pcwf", "sfc", "sfc_fem", "finite_area".
const char* to_string(ModelChoice model);
/// Inverse of to_string. @throws InvalidInput listing the accepted names.
ModelChoice parse_model_choice(const std::string& name);

/// One evaluation of the grasp: a model for the soft-pad contacts. Contacts on rigid links
/// (no soft pad) always use the point model, except under kSoftFinger, where the given e_z
/// applies to every contact.
struct ModelRequest {
  ModelChoice model = ModelChoice::kFiniteArea;  ///< the model of the soft-pad contacts
  double e_z = 0.0;  ///< kSoftFinger only: e_z (m) ≥ 0
};

/// How the joints are set.
struct JointSetting {
  /// Start (or final, when not closing) DOF values; empty: every DOF at its lower limit
  /// clamped to 0 when 0 is within the limits.
  Eigen::VectorXd dof_values;
  /// Close the fingers along their DOFs until they touch the object (issue 4 item 4).
  bool close_until_contact = false;
  /// Per DOF, the closing direction: +1 toward the upper limit, −1 toward the lower, 0 held.
  /// Empty: every DOF that moves a finger with a soft pad (or, without pads, any finger) closes
  /// toward its upper limit.
  std::vector<int> close_directions;
};

/// Grip force: a total split equally over the contacts, or per contact link.
struct GripForce {
  double total = 10.0;  ///< N > 0, used when per_link is empty
  /// Normal force (N > 0) per contact link name; every contact link must be listed.
  std::map<std::string, double> per_link;
};

/// FEM settings of the soft-pad contacts.
struct SceneFemOptions {
  fem::MaterialModel model = fem::MaterialModel::kLinear;
  /// Mesh grading: elements across the expected contact radius (fem::PadFingertipOptions).
  double elements_across_contact = 5.0;
  int max_iterations = 60;
  int load_steps = 4;  ///< neo-Hookean only
};

/// A validated scene.
struct Scene {
  Scene(hand::Hand hand_model, object::Object grasped_object)
      : hand(std::move(hand_model)), object(std::move(grasped_object)) {}

  std::string name = "scene";  ///< the scene's name in reports
  hand::Hand hand;
  Eigen::Isometry3d hand_pose = Eigen::Isometry3d::Identity();  ///< X_W,root (m)
  JointSetting joints;
  object::Object object;
  Eigen::Isometry3d object_pose = Eigen::Isometry3d::Identity();  ///< X_WO (m)
  object::FrictionTable friction = object::FrictionTable::graspit_defaults();
  /// Friction material of links without a soft pad (a pad names its own).
  std::string link_material = "plastic";
  /// Overrides the friction table for every contact when set (μ ≥ 0).
  std::optional<double> friction_coefficient;
  GripForce grip;
  /// The evaluations, in order (default: pcwf, sfc_fem, finite_area).
  std::vector<ModelRequest> models = {{ModelChoice::kPoint, 0.0},
                                      {ModelChoice::kSoftFingerFem, 0.0},
                                      {ModelChoice::kFiniteArea, 0.0}};
  /// Per contact link: a model forced for that link's contact in every evaluation.
  std::map<std::string, ModelRequest> link_models;
  /// ρ (m) > 0; 0: the object's max radius about its centroid (REFERENCES §1).
  double torque_scale = 0.0;
  WrenchSetOptions wrench_sets;
  bool compute_volumes = true;
  std::int64_t max_hull_points = 1000;  ///< largest Qhull point set for one volume
  /// A link counts as touching when its distance to the object is below this (m) > 0.
  double contact_tolerance = 1e-5;
  /// Fingers that close without touching are an error unless this is set.
  bool allow_missing_contacts = false;
  SceneFemOptions fem;
};

/// Checks the scene's cross-field rules (DOF vector size and limits, close directions, forces,
/// models, link names in per_link and link_models). @throws InvalidInput naming the field.
void validate(const Scene& scene);

}  // namespace softgrasp::grasp
