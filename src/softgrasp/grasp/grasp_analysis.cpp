#include "softgrasp/grasp/grasp_analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/mesh/mesh_readers.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/object/mass_properties.hpp"

namespace softgrasp::grasp {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool needs_fem(const ModelRequest& m) {
  return m.model == ModelChoice::kSoftFingerFem || m.model == ModelChoice::kFiniteArea;
}

// The tangent plane of the object's local surface (the fallback for shapes the solve lacks).
fem::RigidSurface tangent_plane(const object::LocalSurface& s) {
  return fem::RigidSurface::plane(fem::RigidPlane{s.point, s.normal});
}

// The object's local surface as a rigid body for the FEM (object frame).
fem::RigidSurface rigid_surface(const object::LocalSurface& s, std::string& kind,
                                std::vector<std::string>& warnings, const std::string& link) {
  using Kind = object::LocalSurface::Kind;
  if (s.kind != Kind::kPlane && s.radius < 0.0) {
    warnings.push_back(fmt::format(
        "contact on '{}': the object's surface is concave there (radius {:.3g} mm); the pad is "
        "pressed on its tangent plane",
        link, -1e3 * s.radius));
    kind = "plane";
    return tangent_plane(s);
  }
  switch (s.kind) {
    case Kind::kSphere:
      kind = "sphere";
      return fem::RigidSurface::sphere(s.point - s.radius * s.normal, s.radius);
    case Kind::kCylinder:
      kind = "cylinder";
      return fem::RigidSurface::cylinder(s.point - s.radius * s.normal, s.axis, s.radius);
    case Kind::kSaddleOrOther:
      warnings.push_back(fmt::format(
          "contact on '{}': the object's surface is neither flat, spherical nor cylindrical there "
          "(principal radii {:.3g} and {:.3g} mm); the pad is pressed on its tangent plane",
          link, 1e3 * s.radius_1, 1e3 * s.radius_2));
      [[fallthrough]];
    case Kind::kPlane:
      break;
  }
  kind = "plane";
  return tangent_plane(s);
}

// The pad's tet mesh for a contact at tilt θ (deg): the parametric pad graded there, or the
// user's .msh file.
fem::TetMesh pad_mesh(const hand::SoftPad& pad, const DetectedContact& c, double force,
                      const SceneFemOptions& o, std::vector<std::string>& warnings) {
  if (pad.mesh) return *pad.mesh;
  if (!pad.mesh_file.empty()) return fem::read_gmsh(pad.mesh_file).mesh;
  fem::PadFingertipOptions options = pad.pad;
  options.material = pad.material;
  options.expected_force = force;
  options.elements_across_contact = o.elements_across_contact;
  options.location = c.pad_location;
  const double angle = std::clamp(c.pad_angle, 0.0, 89.0);
  if (std::abs(angle - c.pad_angle) > 1.0) {
    warnings.push_back(fmt::format(
        "contact on '{}': pad tilt {:.1f} deg is outside the graded range [0, 89]; the mesh is "
        "graded at {:.1f} deg",
        c.link_name, c.pad_angle, angle));
  }
  switch (c.pad_location) {
    case fem::PadLocation::kFlat:
      options.flat_angle = angle;
      break;
    case fem::PadLocation::kIntermediate:
      options.intermediate_angle = angle;
      break;
    case fem::PadLocation::kRound:
      options.round_angle = angle;
      break;
  }
  return fem::make_pad_fingertip(options);
}

// Two pads that mesh and solve alike (their placement on the link does not matter).
bool same_pad(const hand::SoftPad& a, const hand::SoftPad& b) {
  const fem::PadFingertipOptions& x = a.pad;
  const fem::PadFingertipOptions& y = b.pad;
  return a.mesh == b.mesh && a.materials == b.materials && a.mesh_file == b.mesh_file &&
         a.material.youngs_modulus == b.material.youngs_modulus &&
         a.material.poissons_ratio == b.material.poissons_ratio && x.length == y.length &&
         x.half_width == y.half_width && x.depth == y.depth && x.thickness == y.thickness &&
         x.base_angle == y.base_angle && x.tip_angle == y.tip_angle &&
         x.side_angle == y.side_angle && x.flat_angle == y.flat_angle &&
         x.intermediate_angle == y.intermediate_angle && x.round_angle == y.round_angle &&
         x.contact_radius == y.contact_radius &&
         x.elements_across_contact == y.elements_across_contact &&
         x.fine_zone_factor == y.fine_zone_factor && x.growth == y.growth &&
         x.max_element_size == y.max_element_size;
}

// A solved soft contact kept for reuse by an equivalent one (the mirror finger of a pinch).
struct SolvedPad {
  const hand::SoftPad* pad = nullptr;
  fem::PadLocation location = fem::PadLocation::kFlat;
  double angle = 0.0;
  std::shared_ptr<const fem::TetMesh> mesh;
  PadContactProblem problem;
  std::size_t solve = 0;  // index into GraspAnalysis::fem
};

}  // namespace

bool GraspAnalysis::complete() const {
  for (const auto& f : fem) {
    if (f && !f->solution.converged()) return false;
  }
  return std::all_of(evaluations.begin(), evaluations.end(),
                     [](const ModelEvaluation& e) { return e.quality.has_value(); });
}

GraspAnalysis analyze_grasp(const Scene& scene, AnalysisProgress progress, void* context) {
  auto report = [&](const std::string& line) {
    if (progress != nullptr) progress(context, line);
  };
  GraspAnalysis a;
  a.detection = detect_contacts(scene);
  a.warnings = a.detection.warnings;
  const auto& contacts = a.detection.contacts;
  const std::size_t n = contacts.size();
  report(fmt::format("contacts: {} detected in {} steps ({:.2f} s)", n, a.detection.steps,
                     a.detection.seconds));

  // forces and friction per contact
  for (const DetectedContact& c : contacts) {
    if (scene.grip.per_link.empty()) {
      a.normal_forces.push_back(scene.grip.total / static_cast<double>(n));
    } else {
      const auto it = scene.grip.per_link.find(c.link_name);
      if (it == scene.grip.per_link.end()) {
        throw InvalidInput(fmt::format(
            "scene '{}': grip_force.per_link: no force for contact link '{}'", scene.name,
            c.link_name));
      }
      a.normal_forces.push_back(it->second);
    }
    const hand::Link& link = scene.hand.links()[static_cast<std::size_t>(c.link)];
    const std::string& finger_material =
        link.soft_pad ? link.soft_pad->friction_material : scene.link_material;
    if (scene.friction_coefficient) {
      a.friction_coefficients.push_back(*scene.friction_coefficient);
      continue;
    }
    try {
      a.friction_coefficients.push_back(
          scene.friction.coefficient(scene.object.material(), finger_material));
    } catch (const InvalidInput& e) {
      throw InvalidInput(fmt::format(
          "scene '{}': contact on '{}' ({} on object material '{}'): {}; set friction.mu or "
          "friction.table", scene.name, c.link_name, finger_material, scene.object.material(),
          e.what()));
    }
  }

  // the model of contact i in evaluation e
  auto model_of = [&](std::size_t i, const ModelRequest& requested) {
    const auto it = scene.link_models.find(contacts[i].link_name);
    ModelRequest m = it != scene.link_models.end() ? it->second : requested;
    if (!contacts[i].soft && needs_fem(m)) m.model = ModelChoice::kPoint;
    if (!contacts[i].soft && m.model == ModelChoice::kSoftFinger &&
        it == scene.link_models.end() && requested.model != ModelChoice::kSoftFinger) {
      m.model = ModelChoice::kPoint;
    }
    return m;
  };

  // FEM of every soft contact some evaluation needs
  a.fem.resize(n);
  std::vector<SolvedPad> solved;
  for (std::size_t i = 0; i < n; ++i) {
    const DetectedContact& c = contacts[i];
    if (!c.soft) continue;
    const bool needed = std::any_of(scene.models.begin(), scene.models.end(),
                                    [&](const ModelRequest& m) { return needs_fem(model_of(i, m)); });
    if (!needed) continue;
    const auto start = Clock::now();
    const hand::SoftPad& pad = *scene.hand.links()[static_cast<std::size_t>(c.link)].soft_pad;
    SoftContactSolve s;
    s.contact = static_cast<int>(i);
    PadContactProblem p;
    p.material = pad.material;
    p.materials = pad.materials;
    p.model = scene.fem.model;
    p.pad_to_object = c.link_to_object * pad.placement;
    p.surface = rigid_surface(c.surface, s.surface, a.warnings, c.link_name);
    if (p.model == fem::MaterialModel::kNeoHookean && s.surface != "plane") {
      a.warnings.push_back(fmt::format(
          "contact on '{}': the neo-Hookean solver takes planes only; the pad is pressed on the "
          "{}'s tangent plane",
          c.link_name, s.surface));
      p.surface = tangent_plane(c.surface);
      s.surface = "plane";
    }
    p.contact_point = c.position;
    p.normal_force = a.normal_forces[i];
    p.friction_coefficient = a.friction_coefficients[i];
    p.max_iterations = scene.fem.max_iterations;
    p.load_steps = scene.fem.load_steps;
    // an equivalent contact already solved (same pad, grading and pad-frame problem)?
    for (const SolvedPad& e : solved) {
      if (!same_pad(*e.pad, pad) || e.location != c.pad_location ||
          std::abs(e.angle - c.pad_angle) > 1e-6) {
        continue;
      }
      if (auto reused = reuse_pad_contact(*e.mesh, a.fem[e.solve]->solution, e.problem, p)) {
        s.mesh_nodes = a.fem[e.solve]->mesh_nodes;
        s.mesh_tets = a.fem[e.solve]->mesh_tets;
        s.pad_mesh = e.mesh;
        s.solution = std::move(*reused);
        break;
      }
    }
    if (!s.solution.reused) {
      auto mesh = std::make_shared<const fem::TetMesh>(
          pad_mesh(pad, c, a.normal_forces[i], scene.fem, a.warnings));
      s.mesh_nodes = static_cast<int>(mesh->num_nodes());
      s.mesh_tets = static_cast<int>(mesh->num_tets());
      s.solution = solve_pad_contact(*mesh, p);
      s.pad_mesh = mesh;
      solved.push_back({&pad, c.pad_location, c.pad_angle, mesh, p, i});
    }
    const double seconds = seconds_since(start);
    a.fem_seconds += seconds;
    report(fmt::format("fem: contact {} ('{}', {} pad at {:.1f} deg) on a {}: f_n = {:g} N, {}, "
                       "{} nodes, {:.2f} s{}",
                       i, c.link_name, fem::to_string(c.pad_location), c.pad_angle, s.surface,
                       a.normal_forces[i], fem::to_string(s.solution.status), s.mesh_nodes,
                       seconds, s.solution.reused ? " (the same problem as an earlier contact)" : ""));
    a.fem[i] = std::move(s);
  }

  // torque reference and scale
  const auto quality_start = Clock::now();
  const object::MassProperties mass = scene.object.primitive()
                                          ? object::compute_mass_properties(*scene.object.primitive())
                                          : object::compute_mass_properties(scene.object.mesh());
  a.reference_point = mass.centroid;
  if (scene.torque_scale > 0.0) {
    a.torque_scale = scene.torque_scale;
    a.torque_scale_source = "scene";
  } else {
    a.torque_scale = scene.object.primitive()
                         ? object::max_radius(*scene.object.primitive(), mass.centroid)
                         : object::max_radius(scene.object.mesh(), mass.centroid);
    a.torque_scale_source = "object max radius";
  }

  QualityOptions q;
  q.wrench_sets = scene.wrench_sets;
  q.compute_volumes = scene.compute_volumes;
  q.volume.max_hull_points = scene.max_hull_points;
  for (const ModelRequest& requested : scene.models) {
    ModelEvaluation e;
    e.request = requested;
    try {
      for (std::size_t i = 0; i < n; ++i) {
        const DetectedContact& c = contacts[i];
        const double mu = a.friction_coefficients[i];
        const ModelRequest m = model_of(i, requested);
        switch (m.model) {
          case ModelChoice::kPoint:
            e.contacts.push_back(Contact::point_with_friction(c.position, c.normal, mu));
            break;
          case ModelChoice::kSoftFinger:
            e.contacts.push_back(Contact::soft_finger(c.position, c.normal, mu, m.e_z));
            break;
          case ModelChoice::kSoftFingerFem:
          case ModelChoice::kFiniteArea: {
            const PadContactSolution& s = a.fem[i]->solution;
            if (!s.converged()) {
              throw InvalidInput(fmt::format(
                  "contact {} ('{}'): the FEM solve did not converge (status {}, residual {:.3g})",
                  i, c.link_name, fem::to_string(s.status), s.residual));
            }
            e.contacts.push_back(m.model == ModelChoice::kFiniteArea ? s.finite_area_contact()
                                                                      : s.soft_finger_contact());
            break;
          }
        }
      }
      const Grasp grasp(e.contacts, a.reference_point, a.torque_scale);
      e.quality = compute_grasp_quality(grasp, q);
    } catch (const std::exception& ex) {
      e.reason = ex.what();
    }
    report(fmt::format("quality: {}: {}", to_string(requested.model),
                       e.quality ? fmt::format("epsilon_l1 = {:.4g}", e.quality->l1.epsilon.epsilon)
                                 : e.reason));
    a.evaluations.push_back(std::move(e));
  }
  a.quality_seconds = seconds_since(quality_start);
  return a;
}

}  // namespace softgrasp::grasp
