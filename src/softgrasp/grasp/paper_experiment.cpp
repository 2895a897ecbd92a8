#include "softgrasp/grasp/paper_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <utility>

#include "softgrasp/contact/contact.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/hand/dlr_hand.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"

namespace softgrasp::grasp {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void check_positive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InvalidInput(fmt::format("paper experiment: {}: must be positive and finite, got {}",
                                   field, value));
  }
}

void validate(const PaperExperimentOptions& o) {
  check_positive("cube_edge", o.cube_edge);
  if (!(std::isfinite(o.friction_coefficient) && o.friction_coefficient >= 0.0)) {
    throw InvalidInput(fmt::format(
        "paper experiment: friction_coefficient: must be >= 0 and finite, got {}",
        o.friction_coefficient));
  }
  if (!(std::isfinite(o.torque_scale) && o.torque_scale >= 0.0)) {
    throw InvalidInput(fmt::format(
        "paper experiment: torque_scale: must be >= 0 (0: the cube's max radius), got {}",
        o.torque_scale));
  }
  if (o.forces.empty()) {
    throw InvalidInput("paper experiment: forces: at least one force is needed");
  }
  for (double f : o.forces) check_positive("forces", f);
  check_positive("table_force", o.table_force);
  for (double f : o.picture_forces) check_positive("picture_forces", f);
  if (o.locations.empty()) {
    throw InvalidInput("paper experiment: locations: at least one location is needed");
  }
  check_positive("youngs_modulus", o.youngs_modulus);
  if (!(o.poissons_ratio > -1.0 && o.poissons_ratio < 0.5)) {
    throw InvalidInput(fmt::format(
        "paper experiment: poissons_ratio: must be in (-1, 0.5), got {}", o.poissons_ratio));
  }
  if (o.max_iterations < 1) {
    throw InvalidInput(fmt::format("paper experiment: max_iterations: must be >= 1, got {}",
                                   o.max_iterations));
  }
  if (o.load_steps < 1) {
    throw InvalidInput(
        fmt::format("paper experiment: load_steps: must be >= 1, got {}", o.load_steps));
  }
  if (o.max_hull_points < 10) {
    throw InvalidInput(fmt::format("paper experiment: max_hull_points: must be >= 10, got {}",
                                   o.max_hull_points));
  }
}

// The rigid map of one finger's pad frame P into the cube frame O at the pinch, from the hand's
// forward kinematics: x_O = X_OP (x_P − δ m), m the plane's normal toward the finger, which
// undoes the plane's advance δ so that the patch lies on the cube face.
struct FaceMap {
  Eigen::Isometry3d pad_to_object = Eigen::Isometry3d::Identity();
  Vec3 normal_object = Vec3::Zero();  // n into the cube
  Vec3 plane_normal_pad = Vec3::Zero();  // m in P
  double approach = 0.0;

  Vec3 map(const Vec3& x_pad) const {
    return pad_to_object * (x_pad - approach * plane_normal_pad);
  }
};

// The pad's in-plane frame (p, q, n): p the finger axis x projected on the contact plane,
// q = n × p, n the outward pad normal (the direction the finger pushes).
Eigen::Matrix3d pad_plane_frame(const fem::PadContactSite& site) {
  const Vec3 n = site.normal.normalized();
  Vec3 p = Vec3::UnitX() - Vec3::UnitX().dot(n) * n;
  p.normalize();
  Eigen::Matrix3d frame;
  frame.col(0) = p;
  frame.col(1) = n.cross(p);
  frame.col(2) = n;
  return frame;
}

// Finger f0 touches the face x = +L/2 (n = −e_x), finger f1 the face x = −L/2 (n = +e_x).
FaceMap face_map(const hand::Hand& hand, const hand::CubePinch& pinch,
                 const fem::PadContactSite& site, const std::string& distal_link) {
  const std::vector<Eigen::Isometry3d> poses =
      hand.link_poses(Eigen::Isometry3d::Identity(), pinch.dof_values);
  const int link = hand.link_index(distal_link);
  const hand::Link& l = hand.links()[static_cast<std::size_t>(link)];
  SOFTGRASP_CHECK(l.soft_pad.has_value(), "the built-in hand's distal links carry pads");
  FaceMap m;
  m.pad_to_object = pinch.object_pose.inverse() * poses[static_cast<std::size_t>(link)] *
                    l.soft_pad->placement;
  m.normal_object = (m.pad_to_object.linear() * site.normal).normalized();  // the pad pushes along its outward normal
  m.plane_normal_pad = site.plane.normal.normalized();
  return m;
}

GraspQualityValues missing(const std::string& reason) {
  GraspQualityValues v;
  v.reason = reason;
  return v;
}

void append_reason(std::string& reason, const std::string& more) {
  if (more.empty()) return;
  if (!reason.empty()) reason += "; ";
  reason += more;
}

GraspQualityValues evaluate(const std::vector<Contact>& contacts, double torque_scale,
                            const PaperExperimentOptions& o) {
  GraspQualityValues v;
  try {
    const Grasp grasp(contacts, Vec3::Zero(), torque_scale);
    QualityOptions q;
    q.wrench_sets = o.wrench_sets;
    q.epsilon_bounds = false;
    q.compute_volumes = true;
    q.volume.max_hull_points = o.max_hull_points;
    const GraspQuality r = compute_grasp_quality(grasp, q);
    auto take = [&](const SpaceQuality& s, std::optional<double>& eps,
                    std::optional<double>& vol, const char* name) {
      if (s.epsilon.status == QualityStatus::kFailed) {
        append_reason(v.reason, fmt::format("{} epsilon: {}", name, s.epsilon.reason));
      } else {
        eps = s.epsilon.epsilon;
        if (s.epsilon.status == QualityStatus::kBracketed) {
          append_reason(v.reason, fmt::format("{} epsilon bracketed: {}", name, s.epsilon.reason));
        }
      }
      vol = s.volume.volume;
      if (!vol) append_reason(v.reason, fmt::format("{} volume: {}", name, s.volume.reason));
    };
    take(r.l1, v.epsilon_l1, v.volume_l1, "l1");
    take(r.linf, v.epsilon_linf, v.volume_linf, "linf");
  } catch (const std::exception& e) {
    return missing(fmt::format("quality failed: {}", e.what()));
  }
  return v;
}

// Lumped projected area A_i of each node on the contact-facing boundary (m²).
Eigen::VectorXd lumped_projected_area(const fem::TetMesh& mesh, const PointMatrix& deformed,
                                      const Vec3& n) {
  Eigen::VectorXd area = Eigen::VectorXd::Zero(mesh.num_nodes());
  const auto& faces = mesh.boundary_faces();
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Vec3 a = deformed.row(faces(f, 0)).transpose();
    const Vec3 b = deformed.row(faces(f, 1)).transpose();
    const Vec3 c = deformed.row(faces(f, 2)).transpose();
    const double projected = 0.5 * (b - a).cross(c - a).dot(n);  // > 0 when facing the object
    if (projected <= 0.0) continue;
    for (int k = 0; k < 3; ++k) area(faces(f, k)) += projected / 3.0;
  }
  return area;
}

PatchPicture make_picture(fem::PadLocation location, double force, const fem::TetMesh& mesh,
                          const fem::PadContactSite& site, const fem::PlaneContactResult& r) {
  PatchPicture pic;
  pic.location = location;
  pic.normal_force = force;
  pic.status = r.status;
  if (r.status != fem::SolveStatus::kConverged) return pic;
  const Eigen::Matrix3d frame = pad_plane_frame(site);
  const Vec3 p = frame.col(0);
  const Vec3 q = frame.col(1);
  const Vec3 cop = r.patch.pressure_center;
  const PointMatrix deformed = mesh.nodes() + r.displacement;
  const Eigen::VectorXd area = lumped_projected_area(mesh, deformed, frame.col(2));
  const auto count = static_cast<Eigen::Index>(r.patch.nodes.size());
  pic.nodes.resize(count, 2);
  pic.pressure.resize(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const int i = r.patch.nodes[static_cast<std::size_t>(k)];
    const Vec3 d = deformed.row(i).transpose() - cop;
    pic.nodes(k, 0) = d.dot(p);
    pic.nodes(k, 1) = d.dot(q);
    pic.pressure(k) = area(i) > 0.0 ? r.traction(i) / area(i) : 0.0;
  }
  pic.boundary.resize(r.patch.hull_world.rows(), 2);
  for (Eigen::Index k = 0; k < r.patch.hull_world.rows(); ++k) {
    const Vec3 d = r.patch.hull_world.row(k).transpose() - cop;
    pic.boundary(k, 0) = d.dot(p);
    pic.boundary(k, 1) = d.dot(q);
  }
  return pic;
}

}  // namespace

const char* to_string(PadMaterial material) {
  return material == PadMaterial::kLinear ? "linear" : "neo-hookean";
}

bool LocationResult::all_converged() const {
  return std::all_of(points.begin(), points.end(), [](const ExperimentPoint& p) {
    return p.status == fem::SolveStatus::kConverged;
  });
}

int LocationResult::index_of(double force) const {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].normal_force == force) return static_cast<int>(i);
  }
  return -1;
}

bool PaperExperimentResult::all_converged() const {
  return std::all_of(locations.begin(), locations.end(),
                     [](const LocationResult& l) { return l.all_converged(); });
}

PaperExperimentResult run_paper_experiment(const PaperExperimentOptions& options,
                                           ProgressCallback progress, void* progress_context) {
  validate(options);
  PaperExperimentResult result;
  result.options = options;
  const double rho =
      options.torque_scale > 0.0 ? options.torque_scale : options.cube_edge * std::sqrt(3.0) / 2.0;
  result.options.torque_scale = rho;
  result.torque_scale = rho;
  const double mu = options.friction_coefficient;

  // every force solved, ascending (the linear solver reuses flexibility columns upward)
  std::vector<double> solve_forces = options.forces;
  solve_forces.push_back(options.table_force);
  for (double f : options.picture_forces) solve_forces.push_back(f);
  std::sort(solve_forces.begin(), solve_forces.end());
  solve_forces.erase(std::unique(solve_forces.begin(), solve_forces.end()), solve_forces.end());
  std::sort(result.options.forces.begin(), result.options.forces.end());
  const double largest = solve_forces.back();

  const fem::ElasticMaterial material{options.youngs_modulus, options.poissons_ratio};
  const Vec3 center_a(options.cube_edge / 2.0, 0.0, 0.0);
  const Vec3 center_b(-options.cube_edge / 2.0, 0.0, 0.0);
  // rigid point contacts at the face centres: the same for every force (unit normal forces)
  const std::vector<Contact> point_contacts = {
      Contact::point_with_friction(center_a, -Vec3::UnitX(), mu),
      Contact::point_with_friction(center_b, Vec3::UnitX(), mu)};

  for (fem::PadLocation location : options.locations) {
    const auto fem_start = Clock::now();
    LocationResult loc;
    loc.location = location;
    fem::PadFingertipOptions pad = options.pad;
    pad.location = location;
    pad.expected_force = largest;
    pad.material = material;
    fem::TetMesh mesh = fem::make_pad_fingertip(pad);
    loc.site = fem::pad_contact_site(pad, location);
    loc.mesh_nodes = static_cast<int>(mesh.num_nodes());
    loc.mesh_tets = static_cast<int>(mesh.num_tets());
    // the built-in hand pinching the cube at this pad location (hand::dlr_cube_pinch)
    hand::DlrHandOptions hand_options = options.hand;
    hand_options.pad = options.pad;
    const hand::Hand hand = hand::make_dlr_two_finger_hand(hand_options);
    const hand::CubePinch pinch = hand::dlr_cube_pinch(hand_options, location, options.cube_edge);
    loc.dof_values = pinch.dof_values;
    loc.cube_pose = pinch.object_pose;
    FaceMap map_a = face_map(hand, pinch, loc.site, "f0_distal");
    FaceMap map_b = face_map(hand, pinch, loc.site, "f1_distal");
    // the pinch puts each pad's site on its face centre with the face normal
    SOFTGRASP_CHECK((map_a.map(loc.site.point) - center_a).norm() < 1e-9 &&
                        (map_b.map(loc.site.point) - center_b).norm() < 1e-9 &&
                        (map_a.normal_object + Vec3::UnitX()).norm() < 1e-9,
                    fmt::format("the built-in hand's pinch does not touch the face centres: "
                                "A at ({:.6g}, {:.6g}, {:.6g}) n ({:.3g}, {:.3g}, {:.3g}), B at "
                                "({:.6g}, {:.6g}, {:.6g})",
                                map_a.map(loc.site.point).x(), map_a.map(loc.site.point).y(),
                                map_a.map(loc.site.point).z(), map_a.normal_object.x(),
                                map_a.normal_object.y(), map_a.normal_object.z(),
                                map_b.map(loc.site.point).x(), map_b.map(loc.site.point).y(),
                                map_b.map(loc.site.point).z()));

    std::optional<fem::LinearContactSolver> linear;
    std::optional<fem::NewtonContactSolver> newton;
    if (options.material == PadMaterial::kLinear) {
      linear.emplace(mesh, material);
      loc.factorization_seconds = linear->factorization_seconds();
    } else {
      newton.emplace(mesh, material);
    }
    result.fem_seconds += seconds_since(fem_start);

    for (std::size_t k = 0; k < solve_forces.size(); ++k) {
      const double force = solve_forces[k];
      const auto solve_start = Clock::now();
      fem::PlaneContactResult r;
      if (linear) {
        fem::PlaneContactOptions po;
        po.normal_force = force;
        po.friction_coefficient = mu;
        po.max_iterations = options.max_iterations;
        r = linear->solve(loc.site.plane, po);
      } else {
        fem::NewtonContactOptions no;
        no.normal_force = force;
        no.friction_coefficient = mu;
        no.material_model = fem::MaterialModel::kNeoHookean;
        no.load_steps = options.load_steps;
        no.max_iterations = options.max_iterations;
        r = newton->solve(loc.site.plane, no);
      }
      const double solve_seconds = seconds_since(solve_start);
      result.fem_seconds += solve_seconds;

      ExperimentPoint pt;
      pt.normal_force = force;
      pt.status = r.status;
      pt.iterations = r.iterations;
      pt.residual = r.residual;
      pt.solve_seconds = solve_seconds;
      QualityPoint qp;
      qp.normal_force = force;
      const auto quality_start = Clock::now();
      qp.point = evaluate(point_contacts, rho, options);
      if (r.status == fem::SolveStatus::kConverged) {
        const fem::ContactPatch& patch = r.patch;
        map_a.approach = r.approach;
        map_b.approach = r.approach;
        pt.max_torque = patch.max_torque;
        pt.e_z = patch.e_z;
        pt.contact_radius = patch.contact_radius;
        pt.contact_nodes = static_cast<int>(patch.nodes.size());
        pt.boundary_vertices = static_cast<int>(patch.hull_world.rows());
        pt.pressure_center = map_a.map(patch.pressure_center);
        pt.boundary.resize(patch.hull_world.rows(), 3);
        pt.boundary_b.resize(patch.hull_world.rows(), 3);
        for (Eigen::Index i = 0; i < patch.hull_world.rows(); ++i) {
          const Vec3 x = patch.hull_world.row(i).transpose();
          pt.boundary.row(i) = map_a.map(x).transpose();
          pt.boundary_b.row(i) = map_b.map(x).transpose();
        }
        pt.pressure_center_b = map_b.map(patch.pressure_center);
        const Vec3& cop_b = pt.pressure_center_b;
        const PointMatrix& boundary_b = pt.boundary_b;
        qp.soft_finger = evaluate(
            {Contact::soft_finger(pt.pressure_center, map_a.normal_object, mu, pt.e_z),
             Contact::soft_finger(cop_b, map_b.normal_object, mu, pt.e_z)},
            rho, options);
        try {
          const std::vector<Contact> finite = {
              Contact::finite_area(pt.pressure_center, map_a.normal_object, mu, pt.e_z,
                                   pt.boundary),
              Contact::finite_area(cop_b, map_b.normal_object, mu, pt.e_z, boundary_b)};
          qp.finite_area = evaluate(finite, rho, options);
        } catch (const InvalidInput& e) {
          qp.finite_area = missing(fmt::format(
              "finite-area contact not built ({} boundary vertices): {}", pt.boundary_vertices,
              e.what()));
        }
      } else {
        const std::string why = fmt::format("FEM solve not converged at {} N: status {}", force,
                                            fem::to_string(r.status));
        qp.finite_area = missing(why);
        qp.soft_finger = missing(why);
      }
      result.quality_seconds += seconds_since(quality_start);
      if (location == fem::PadLocation::kFlat &&
          std::find(options.picture_forces.begin(), options.picture_forces.end(), force) !=
              options.picture_forces.end()) {
        result.pictures.push_back(make_picture(location, force, mesh, loc.site, r));
      }
      if (progress != nullptr) {
        progress(progress_context,
                 fmt::format("{} {}/{}: f_n = {:g} N, {}, {} nodes, {:.2f} s solve",
                             fem::to_string(location), k + 1, solve_forces.size(), force,
                             fem::to_string(r.status), loc.mesh_nodes, solve_seconds));
      }
      loc.points.push_back(std::move(pt));
      loc.qualities.push_back(std::move(qp));
    }
    result.locations.push_back(std::move(loc));
  }
  return result;
}

}  // namespace softgrasp::grasp
