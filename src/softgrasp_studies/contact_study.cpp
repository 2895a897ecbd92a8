#include "softgrasp/studies/contact_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "softgrasp/fem/friction/friction_coupled_newton.hpp"
#include "softgrasp/fem/mesh/mesh_readers.hpp"
#include "softgrasp/io/mesh_file.hpp"
#include "softgrasp/studies/mujoco_export.hpp"
#include "softgrasp/studies/study_input_error.hpp"

namespace softgrasp::studies {
namespace {

using fem::PlaneContactResult;
using fem::SolveStatus;
using Clock = std::chrono::steady_clock;

[[noreturn]] void reject(const char* field, const std::string& what) {
  throw StudyInputError(field, what);
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

bool finite_vector(const Vec3& v) { return v.allFinite(); }

std::string vector_text(const Vec3& v) { return fmt::format("({}, {}, {})", v.x(), v.y(), v.z()); }

// ---- the fingertip model ----------------------------------------------------------------------

struct FingerModel {
  fem::TetMesh mesh;
  fem::RigidPlane plane;
  FingerModelInfo info;
};

// Elements across the expected contact radius a for a requested contact-zone size H.
double elements_across(double a, double h) {
  const double n = a / h;
  if (n > 200.0) {
    reject("resolution",
           fmt::format("too fine: {} elements across the expected contact radius {} m (at most "
                       "200), got {}",
                       n, a, h));
  }
  return std::max(1.0, n);
}

// A closed surface file as the mesher's input (coordinates in metres, as in .msh files).
fem::SurfaceTriangles read_surface(const std::string& path, const char* field) {
  try {
    const object::TriangleMesh m = io::read_mesh_file(path, 1.0, "surface");
    return {m.vertices(), m.faces()};
  } catch (const InvalidInput& e) {
    reject(field, e.what());
  }
}

// A surface file with its core (or fixed plane) meshed by gmsh: the input triangles are kept
// unless a resolution H asks for surfaces re-triangulated at H; the interior element size is H,
// else a twentieth of the outer surface's bounding-box diagonal.
fem::TetMesh mesh_surface_files(const ContactStudyRequest& r) {
  const FingerSpec& f = r.finger;
  fem::GmshMeshOptions o;
  o.fixed_plane = f.fixed_plane;
  const fem::SurfaceTriangles outer = read_surface(f.file, "finger.file");
  std::optional<fem::SurfaceTriangles> core;
  if (!f.fixed_plane) core = read_surface(f.core_file, "finger.core_file");
  const Eigen::RowVector3d extent =
      outer.vertices.colwise().maxCoeff() - outer.vertices.colwise().minCoeff();
  o.element_size = r.resolution.value_or(extent.norm() / 20.0);
  o.remesh_surface = r.resolution.has_value();
  o.outer_name = f.file;
  o.core_name = f.core_file;
  try {
    return fem::mesh_with_gmsh(outer, core, o);
  } catch (const InvalidInput& e) {
    reject(f.fixed_plane ? "finger.fixed_plane" : "finger.file", e.what());
  }
}

FingerModel make_finger(const ContactStudyRequest& r) {
  const FingerSpec& f = r.finger;
  // the force the mesh is graded for: the largest one, or Hertz's at a prescribed approach
  const double f_max =
      r.approach ? 0.0 : *std::max_element(r.forces.begin(), r.forces.end());
  switch (f.kind) {
    case FingerKind::kSphere: {
      fem::SphereFingertipOptions o;
      o.radius = f.radius;
      const double grading_radius =
          two_body_radius(f.radius, r.rigid_body.shape, r.rigid_body.radius);
      const double f_grade =
          r.approach ? hertz_force_at_approach(grading_radius, r.material, *r.approach) : f_max;
      const double a =
          std::min(f.radius, fem::hertz_sphere_on_plane(f.radius, r.material.youngs_modulus,
                                                        r.material.poissons_ratio, f_grade)
                                 .contact_radius);
      o.contact_radius = a;
      if (r.resolution) o.elements_across_contact = elements_across(a, *r.resolution);
      fem::RigidPlane plane;
      plane.point = Vec3(0.0, 0.0, -f.radius);
      plane.normal = Vec3::UnitZ();
      return {fem::make_sphere_fingertip(o), plane,
              {fmt::format("hemisphere R = {:g} mm, flat face fixed", 1e3 * f.radius), f.radius,
               a, a / o.elements_across_contact, std::nullopt}};
    }
    case FingerKind::kPad: {
      fem::PadFingertipOptions o;
      o.location = f.location;
      o.material = r.material;
      const fem::PadContactSite site = fem::pad_contact_site(o, f.location);
      const double grading_radius =
          two_body_radius(site.effective_radius, r.rigid_body.shape, r.rigid_body.radius);
      const double f_grade =
          r.approach ? hertz_force_at_approach(grading_radius, r.material, *r.approach) : f_max;
      o.expected_force = f_grade;
      const double a = fem::hertz_sphere_on_plane(site.effective_radius, r.material.youngs_modulus,
                                                  r.material.poissons_ratio, f_grade)
                           .contact_radius;
      o.contact_radius = a;
      if (r.resolution) o.elements_across_contact = elements_across(a, *r.resolution);
      return {fem::make_pad_fingertip(o), site.plane,
              {fmt::format("pad ({}: rho1 = {:.3g} mm, rho2 = {:.3g} mm)",
                           fem::to_string(f.location), 1e3 * site.radius_along,
                           1e3 * site.radius_across),
               site.effective_radius, a, a / o.elements_across_contact, site}};
    }
    case FingerKind::kMeshFile:
    case FingerKind::kSurfaceFile: {
      fem::TaggedTetMesh tagged = [&] {
        if (f.kind == FingerKind::kSurfaceFile) {
          return fem::TaggedTetMesh{mesh_surface_files(r), {}, {}};
        }
        try {
          return fem::read_gmsh(f.file);
        } catch (const InvalidInput& e) {
          reject("finger.file", e.what());
        }
      }();
      // the plane touches the node farthest along −m
      const fem::TetMesh& mesh = tagged.mesh;
      const Eigen::VectorXd height = mesh.nodes() * f.plane_normal;
      Eigen::Index lowest = 0;
      height.minCoeff(&lowest);
      fem::RigidPlane plane;
      plane.point = mesh.nodes().row(lowest).transpose();
      plane.normal = f.plane_normal;
      return {std::move(tagged.mesh), plane,
              {fmt::format("mesh {}", f.file), std::nullopt, std::nullopt, std::nullopt,
               std::nullopt}};
    }
  }
  throw std::logic_error("make_finger: unknown finger kind");
}

// The rigid body touching the finger where `plane` does: a ball or cylinder tangent to the plane
// at plane.point, on its object side (−m). The cylinder's default axis is e_x (e_y when |m_x| ≥
// 0.9) projected onto the plane.
fem::RigidSurface place_rigid_body(const RigidBodySpec& b, const fem::RigidPlane& plane) {
  const Vec3 m = plane.normal.normalized();
  switch (b.shape) {
    case fem::RigidSurfaceShape::kPlane:
      return fem::RigidSurface::plane(plane);
    case fem::RigidSurfaceShape::kSphere:
      return fem::RigidSurface::sphere(plane.point - b.radius * m, b.radius);
    case fem::RigidSurfaceShape::kCylinder: {
      Vec3 axis = b.axis.value_or(std::abs(m.x()) >= 0.9 ? Vec3::UnitY() : Vec3::UnitX());
      axis -= axis.dot(m) * m;
      if (!(axis.norm() > 1e-6)) {
        reject("rigid_body.axis",
               fmt::format("the cylinder axis must not be along the contact normal ({}, {}, {})",
                           m.x(), m.y(), m.z()));
      }
      return fem::RigidSurface::cylinder(plane.point - b.radius * m, axis.normalized(), b.radius);
    }
  }
  throw std::logic_error("place_rigid_body: unknown shape");
}

// ---- solving ----------------------------------------------------------------------------------

// One of the two solvers behind a common "solve at force F".
class ContactSolver {
 public:
  ContactSolver(fem::TetMesh mesh, const ContactStudyRequest& r)
      : request_(r), element_(r.element_used()) {
    if (r.uses_newton()) {
      newton_ = std::make_unique<fem::NewtonContactSolver>(std::move(mesh), r.material);
    } else {
      linear_ = std::make_unique<fem::LinearContactSolver>(std::move(mesh), r.material);
    }
  }

  // The plane at force F, or advanced by a prescribed δ (`approach`: Σλ the result).
  PlaneContactResult solve(const fem::RigidPlane& plane, double force,
                           std::optional<double> approach) {
    if (linear_) {
      fem::PlaneContactOptions o;
      if (!approach) o.normal_force = force;
      o.approach = approach;
      o.friction_coefficient = request_.mu;
      if (request_.max_iterations > 0) o.max_iterations = request_.max_iterations;
      return linear_->solve(plane, o);
    }
    fem::NewtonContactOptions o = newton_options(approach ? 1.0 : force);
    o.approach = approach;
    return newton_->solve(plane, o);
  }

  fem::NewtonContactOptions newton_options(double force) const {
    fem::NewtonContactOptions o;
    o.normal_force = force;
    o.friction_coefficient = request_.mu;
    o.material_model = request_.model;
    o.element = element_;
    o.method = request_.method;
    o.smoothing = request_.smoothing;
    o.load_steps = request_.load_steps;
    if (request_.max_iterations > 0) o.max_iterations = request_.max_iterations;
    return o;
  }

  // A curved rigid body moved toward the finger along `direction` at force F, or by a prescribed
  // δ (`approach`: Σλ_i (m_i·d) the result).
  PlaneContactResult solve(const fem::RigidSurface& body, const Vec3& direction, double force,
                           std::optional<double> approach) {
    if (newton_) {
      fem::NewtonContactOptions o = newton_options(approach ? 1.0 : force);
      o.approach = approach;
      return newton_->solve(body, direction, o);
    }
    fem::SurfaceContactOptions o;
    if (!approach) o.normal_force = force;
    o.approach = approach;
    o.friction_coefficient = request_.mu;
    o.approach_direction = direction;
    if (request_.max_iterations > 0) o.max_iterations = request_.max_iterations;
    return linear_->solve(body, o);
  }

  // Torsion about the pressure centre with the friction loads deforming the finger. The Newton
  // solve starts from `frictionless`, the converged frictionless solution at this force.
  fem::FrictionCoupledResult coupled_torsion(const fem::RigidPlane& plane, double force,
                                             const PlaneContactResult& frictionless) {
    if (newton_) {
      fem::NewtonContactOptions o = newton_options(force);
      o.warm_start = &frictionless;
      return fem::solve_friction_coupled(*newton_, plane, o, fem::SlidingFriction{});
    }
    fem::PlaneContactOptions o;
    o.normal_force = force;
    o.friction_coefficient = request_.mu;
    if (request_.max_iterations > 0) o.max_iterations = request_.max_iterations;
    return linear_->solve(plane, o, fem::SlidingFriction{});
  }

  // The same against a curved rigid body moved along `direction`: always the Newton fixed point
  // (the condensed linear curved solve has no friction coupling), with a linear material on the
  // mesh's own Newton solver; `frictionless` (from either solver: the same equations) starts it.
  fem::FrictionCoupledResult coupled_torsion(const fem::RigidSurface& body, const Vec3& direction,
                                             double force, const PlaneContactResult& frictionless) {
    if (!newton_) newton_ = std::make_unique<fem::NewtonContactSolver>(mesh(), request_.material);
    fem::NewtonContactOptions o = newton_options(force);
    o.warm_start = &frictionless;
    return fem::solve_friction_coupled(*newton_, body, direction, o, fem::SlidingFriction{});
  }

  const fem::TetMesh& mesh() const { return linear_ ? linear_->mesh() : newton_->mesh(); }
  std::string name() const { return linear_ ? "linear condensed active set" : "newton"; }
  std::optional<double> factorization_seconds() const {
    if (linear_) return linear_->factorization_seconds();
    return std::nullopt;
  }

 private:
  const ContactStudyRequest& request_;
  fem::ElementKind element_;
  std::unique_ptr<fem::LinearContactSolver> linear_;
  std::unique_ptr<fem::NewtonContactSolver> newton_;
};

// The limit surface of a converged sample: CORs at 0.25–16 contact radii in 8 directions.
LimitSurface compute_limit_surface(const fem::TetMesh& mesh, const PlaneContactResult& result,
                                   double mu) {
  const double scale = std::max(result.patch.contact_radius, 1e-12);
  const std::vector<Vec3> centers = fem::limit_surface_centers(result, scale);
  LimitSurface s;
  s.samples = fem::sample_limit_surface(mesh, result, centers, mu);
  s.ellipsoid = fem::fit_limit_surface(s.samples);
  s.pure_torsion = fem::compute_pure_torsion(mesh, result, mu);
  return s;
}

}  // namespace

fem::ElementKind ContactStudyRequest::element_used() const {
  return fem::resolve_element_kind(element, material.poissons_ratio);
}

bool ContactStudyRequest::uses_newton() const {
  return model == fem::MaterialModel::kNeoHookean || method == fem::ContactMethod::kSmoothed ||
         element_used() == fem::ElementKind::kAveragedNodalPressure;
}

const char* to_string(ContactStudyStatus status) {
  switch (status) {
    case ContactStudyStatus::kConverged:
      return "converged";
    case ContactStudyStatus::kContactNotConverged:
      return "contact_not_converged";
    case ContactStudyStatus::kCoupledFrictionNotConverged:
      return "coupled_friction_not_converged";
  }
  return "unknown";
}

void validate(const ContactStudyRequest& r) {
  const FingerSpec& f = r.finger;
  const bool surface_file = f.kind == FingerKind::kSurfaceFile;
  // the finger
  if (f.kind == FingerKind::kSphere && !finite_positive(f.radius)) {
    reject("finger.radius", fmt::format("must be > 0 (m), got {}", f.radius));
  }
  if ((f.kind == FingerKind::kMeshFile || surface_file) && f.file.empty()) {
    reject("finger.file", "must name a mesh file (.msh) or a closed surface (.stl, .obj, .ply), "
                          "got an empty name");
  }
  if (!surface_file && !f.core_file.empty()) {
    reject("finger.core_file",
           fmt::format("only used with a surface file finger, got \"{}\"", f.core_file));
  }
  if (!surface_file && f.fixed_plane) {
    reject("finger.fixed_plane", "only used with a surface file finger");
  }
  if (surface_file && f.fixed_plane && !f.core_file.empty()) {
    reject("finger.fixed_plane", fmt::format("give either core_file or fixed_plane, not both, "
                                             "got core_file \"{}\"",
                                             f.core_file));
  }
  if (surface_file && !f.fixed_plane && f.core_file.empty()) {
    reject("finger.core_file",
           fmt::format("required with a surface file finger \"{}\" (the inner surface whose "
                       "nodes are fixed), or fixed_plane",
                       f.file));
  }
  if (f.fixed_plane) {
    if (!finite_vector(f.fixed_plane->point) || !finite_vector(f.fixed_plane->normal) ||
        !(f.fixed_plane->normal.norm() > 0.0)) {
      reject("finger.fixed_plane",
             fmt::format("needs a finite point and a finite non-zero normal, got point {} normal "
                         "{}",
                         vector_text(f.fixed_plane->point), vector_text(f.fixed_plane->normal)));
    }
    if (!(f.fixed_plane->tolerance >= 0.0) || !std::isfinite(f.fixed_plane->tolerance)) {
      reject("finger.fixed_plane",
             fmt::format("the tolerance must be >= 0 (m), got {}", f.fixed_plane->tolerance));
    }
  }
  if ((f.kind == FingerKind::kMeshFile || surface_file) &&
      !(finite_vector(f.plane_normal) && std::abs(f.plane_normal.norm() - 1.0) <= 1e-9)) {
    reject("finger.plane_normal", fmt::format("must be a unit vector, got {}",
                                              vector_text(f.plane_normal)));
  }
  // the rigid body
  if (r.rigid_body.shape != fem::RigidSurfaceShape::kPlane) {
    if (!finite_positive(r.rigid_body.radius)) {
      reject("rigid_body.radius", fmt::format("must be > 0 (m), got {}", r.rigid_body.radius));
    }
    if (r.rigid_body.axis && (r.rigid_body.shape != fem::RigidSurfaceShape::kCylinder ||
                              !finite_vector(*r.rigid_body.axis) ||
                              !(r.rigid_body.axis->norm() > 0.0))) {
      reject("rigid_body.axis", fmt::format("must be a finite non-zero vector of a cylinder, got "
                                            "{}",
                                            vector_text(*r.rigid_body.axis)));
    }
  }
  // material and friction
  fem::validate(r.material, "material");
  if (!std::isfinite(r.mu) || !(r.mu >= 0.0)) {
    reject("mu", fmt::format("must be >= 0, got {}", r.mu));
  }
  // forces or approach
  if (r.approach) {
    if (!finite_positive(*r.approach)) {
      reject("approach", fmt::format("must be > 0 (m), got {}", *r.approach));
    }
  } else {
    if (r.forces.empty()) reject("forces", "must hold at least one force (N), got none");
    for (std::size_t i = 0; i < r.forces.size(); ++i) {
      if (!finite_positive(r.forces[i])) {
        reject("forces", fmt::format("must be > 0 (N), got {}", r.forces[i]));
      }
      // the sweep's fits and the MuJoCo interpolation need distinct forces in order
      if (i > 0 && !(r.forces[i] > r.forces[i - 1])) {
        reject("forces", fmt::format("must be strictly increasing (N), got {} after {}",
                                     r.forces[i], r.forces[i - 1]));
      }
    }
  }
  if (r.resolution) {
    if (f.kind == FingerKind::kMeshFile) {
      reject("resolution", fmt::format("not used with a mesh file (its elements are given), got "
                                       "{}",
                                       *r.resolution));
    }
    if (!finite_positive(*r.resolution)) {
      reject("resolution", fmt::format("must be > 0 (m), got {}", *r.resolution));
    }
    if (f.kind == FingerKind::kSphere && *r.resolution > f.radius) {
      reject("resolution",
             fmt::format("must be <= finger.radius {} (m), got {}", f.radius, *r.resolution));
    }
  }
  // solver controls
  if (r.max_iterations < 0) {
    reject("max_iterations", fmt::format("must be >= 0 (0: the default), got {}",
                                         r.max_iterations));
  }
  if (r.load_steps < 1) reject("load_steps", fmt::format("must be >= 1, got {}", r.load_steps));
  if (!(r.smoothing > 0.0 && r.smoothing <= 0.1)) {
    reject("smoothing", fmt::format("must be in (0, 0.1], got {}", r.smoothing));
  }
  if (r.coupled_friction && r.rigid_body.shape != fem::RigidSurfaceShape::kPlane &&
      r.method == fem::ContactMethod::kSmoothed) {
    reject("coupled_friction", "with a curved rigid body takes ContactMethod kActiveSet (the "
                               "friction-coupled curved solve), got kSmoothed");
  }
  // a prescribed approach gives one force, the result
  if (r.approach && r.coupled_friction) {
    reject("coupled_friction", "takes forces, not a prescribed approach");
  }
  if (r.approach && r.limit_surface) {
    reject("limit_surface", "takes forces, not a prescribed approach");
  }
  if (r.mujoco_force) {
    if (r.approach) reject("mujoco_force", "takes forces, not a prescribed approach");
    const auto [lo, hi] = std::minmax_element(r.forces.begin(), r.forces.end());
    if (!(*r.mujoco_force >= *lo && *r.mujoco_force <= *hi)) {
      reject("mujoco_force", fmt::format("must lie within the solved forces [{}, {}] (N), got {}",
                                         *lo, *hi, *r.mujoco_force));
    }
  }
}

SweepFits fit_sweep(const std::vector<ContactStudySample>& samples, double mu) {
  SweepFits fits;
  std::vector<double> f, a, tau;
  for (const ContactStudySample& s : samples) {
    f.push_back(s.force);
    a.push_back(s.result.patch.contact_radius);
    tau.push_back(s.result.patch.max_torque);
  }
  if (samples.size() < 2) {
    fits.reason = "a single force: no power-law fit";
    return fits;
  }
  const auto positive = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x > 0.0; });
  };
  std::vector<std::string> reasons;
  if (positive(a)) {
    fits.radius = fit_power_law(f, a);
  } else {
    reasons.emplace_back("a zero contact radius: no power-law fit");
  }
  if (!(mu > 0.0)) {
    reasons.emplace_back("mu = 0: no torque fit");
  } else if (positive(tau)) {
    fits.torque = fit_power_law(f, tau);
  } else {
    reasons.emplace_back("a zero max torque: no torque fit");
  }
  fits.reason = fmt::format("{}", fmt::join(reasons, "; "));
  return fits;
}

ContactStudy run_contact_study(const ContactStudyRequest& r,
                               const std::function<void(const ContactStudyProgress&)>& progress) {
  validate(r);
  const Clock::time_point start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  FingerModel finger = make_finger(r);
  const std::size_t count = r.approach ? 1 : r.forces.size();

  ContactStudy study;
  study.finger = std::move(finger.info);
  study.plane = finger.plane;
  study.element = r.element_used();
  if (progress) {
    ContactStudyProgress p;
    p.finger = &study.finger;
    p.sample_count = count;
    p.seconds = elapsed();
    progress(p);
  }
  study.rigid_body = place_rigid_body(r.rigid_body, study.plane);
  const fem::RigidPlane& plane = study.plane;
  const fem::RigidSurface& body = study.rigid_body;
  const bool curved = body.shape != fem::RigidSurfaceShape::kPlane;
  ContactSolver solver(std::move(finger.mesh), r);
  study.solver = solver.name();
  study.sparse_solver = fem::LinearContactSolver::sparse_solver_name();
  // the study ends here: the mesh and timings, whether or not every sample converged
  const auto finish = [&](ContactStudy& s) {
    s.mesh = std::make_shared<const fem::TetMesh>(solver.mesh());
    s.factorization_seconds = solver.factorization_seconds();
    return std::move(s);
  };
  const auto fail = [&](ContactStudyStatus status, ContactStudyFailure failure) {
    study.status = status;
    study.failure = std::move(failure);
    study.seconds = elapsed();
    return finish(study);
  };

  for (std::size_t i = 0; i < count; ++i) {
    // with a prescribed approach the force is the result (the solves ignore f)
    const double f = r.approach ? 0.0 : r.forces[i];
    const Clock::time_point t0 = Clock::now();
    ContactStudySample s;
    s.force = f;
    s.result = curved ? solver.solve(body, plane.normal, f, r.approach)
                      : solver.solve(plane, f, r.approach);
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s.result.status != SolveStatus::kConverged) {
      ContactStudyFailure failure;
      failure.approach = r.approach;
      failure.force = r.approach ? 0.0 : f;
      failure.solve_status = s.result.status;
      failure.iterations = s.result.iterations;
      failure.residual = s.result.residual;
      failure.message =
          r.approach
              ? fmt::format("solver did not converge at approach {:g} m: status {}, {} "
                            "iterations, residual {:.3g}",
                            *r.approach, fem::to_string(s.result.status), s.result.iterations,
                            s.result.residual)
              : fmt::format("solver did not converge at F = {:g} N: status {}, {} iterations, "
                            "residual {:.3g}",
                            f, fem::to_string(s.result.status), s.result.iterations,
                            s.result.residual);
      return fail(ContactStudyStatus::kContactNotConverged, std::move(failure));
    }
    if (r.approach) {
      // F, the result: Σλ on a plane, the force along d = m against a curved body, Σλ_i (m_i·d)
      s.force = s.result.patch.normal_force;
      if (curved) {
        const Vec3 d = plane.normal.normalized();
        s.force = 0.0;
        for (Eigen::Index node = 0; node < s.result.traction.size(); ++node)
          s.force += s.result.traction(node) * s.result.contact_normal.row(node).dot(d.transpose());
      }
    }
    if (r.coupled_friction) {
      s.coupled = curved ? solver.coupled_torsion(body, plane.normal, f, s.result)
                         : solver.coupled_torsion(plane, f, s.result);
      if (!s.coupled->converged()) {
        ContactStudyFailure failure;
        failure.force = f;
        failure.solve_status = s.coupled->contact.status;
        failure.iterations = s.coupled->contact.iterations;
        failure.residual = s.coupled->contact.residual;
        failure.updates = s.coupled->updates;
        failure.slip_change = s.coupled->slip_change;
        failure.message = fmt::format(
            "friction-coupled torsion did not converge at F = {:g} N: status {}, {} updates, "
            "slip change {:.3g}, residual {:.3g}",
            f, fem::to_string(s.coupled->contact.status), s.coupled->updates,
            s.coupled->slip_change, s.coupled->contact.residual);
        return fail(ContactStudyStatus::kCoupledFrictionNotConverged, std::move(failure));
      }
    }
    if (r.limit_surface) s.limit_surface = compute_limit_surface(solver.mesh(), s.result, r.mu);
    if (study.finger.hertz_radius) {
      s.hertz = compute_hertz_reference(*study.finger.hertz_radius, r.rigid_body.shape,
                                        r.rigid_body.radius, r.material, r.mu, s.force);
    }
    study.samples.push_back(std::move(s));
    if (progress) {
      ContactStudyProgress p;
      p.sample_done = true;
      p.finger = &study.finger;
      p.samples_done = i + 1;
      p.sample_count = count;
      p.force = f;
      p.seconds = elapsed();
      progress(p);
    }
  }
  study.seconds = elapsed();

  study.fits = fit_sweep(study.samples, r.mu);
  if (r.mujoco_force) {
    std::vector<double> forces, torsional_friction;
    for (const ContactStudySample& s : study.samples) {
      forces.push_back(s.force);
      torsional_friction.push_back(s.result.patch.torsional_friction);
    }
    MujocoExport e;
    e.normal_force = *r.mujoco_force;
    e.torsional_friction =
        interpolate_torsional_friction(forces, torsional_friction, *r.mujoco_force);
    e.snippet = mujoco_snippet(r.mu, e.torsional_friction);
    study.mujoco = std::move(e);
  }
  return finish(study);
}

}  // namespace softgrasp::studies
