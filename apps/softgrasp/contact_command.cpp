#include "contact_command.hpp"
#include "option_parsing.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/contact/force_sweep.hpp"
#include "softgrasp/fem/friction/friction.hpp"
#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/friction/friction_coupled_newton.hpp"
#include "softgrasp/fem/mesh/gmsh_mesher.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/mesh/mesh_readers.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "softgrasp/fem/contact/vtu_writer.hpp"
#include "softgrasp/io/mesh_file.hpp"
#include "softgrasp/studies/power_law_fit.hpp"
#include "staged_files.hpp"
#include "svg_plot.hpp"

namespace softgrasp::cli {
namespace {

using fem::PlaneContactResult;
using fem::SolveStatus;
using Clock = std::chrono::steady_clock;
using studies::PowerLawFit;
using studies::fit_power_law;

constexpr double kDefaultRadius = 0.01;
constexpr double kDefaultYoungs = 0.8e6;
constexpr double kDefaultPoisson = 0.3;
constexpr double kDefaultMu = 1.0;
constexpr double kDefaultForce = 1.0;
constexpr int kMaxForces = 1000;
// MuJoCo's default rolling friction, kept as the third friction value of the snippet.
constexpr double kMujocoRolling = 1e-4;

enum class FingerKind { kSphere, kPad, kFile };

// ---- option parsing ---------------------------------------------------------------------------

// Comma-separated numbers; any field that is not a number → `option`: `usage`, got "text".
std::vector<double> parse_number_list(const std::string& option, const std::string& text,
                                      const std::string& usage) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    try {
      values.push_back(parse_number(option, part, ""));
    } catch (const InvalidInput&) {
      reject(option, fmt::format("{}, got \"{}\"", usage, text));
    }
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

Vec3 parse_vector(const std::string& option, const std::string& text) {
  const std::string usage = "must be three numbers x,y,z";
  const std::vector<double> v = parse_number_list(option, text, usage);
  if (v.size() != 3) reject(option, fmt::format("{}, got \"{}\"", usage, text));
  const Vec3 u(v[0], v[1], v[2]);
  if (!(u.norm() > 0.0)) reject(option, fmt::format("must be non-zero, got \"{}\"", text));
  return u.normalized();
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The rigid body of --surface (placed when the finger is known: tangent to the finger's plane).
struct RigidBodyRequest {
  fem::RigidSurfaceShape shape = fem::RigidSurfaceShape::kPlane;
  double radius = 0.0;       // sphere / cylinder (m)
  std::optional<Vec3> axis;  // cylinder: given axis (unit)
  std::string text = "plane";
};

RigidBodyRequest parse_rigid_body(const std::string& text) {
  RigidBodyRequest b;
  if (text.empty() || text == "plane") return b;
  b.text = text;
  const auto bad = [&] {
    reject("--surface", fmt::format("must be plane, sphere:R or cylinder:R[:ax,ay,az] (R in m, > "
                                    "0), got \"{}\"",
                                    text));
  };
  const auto first = text.find(':');
  if (first == std::string::npos) bad();
  const std::string kind = text.substr(0, first);
  const auto second = text.find(':', first + 1);
  const std::string radius = text.substr(first + 1, second == std::string::npos
                                                        ? std::string::npos
                                                        : second - first - 1);
  if (kind == "sphere" && second == std::string::npos) {
    b.shape = fem::RigidSurfaceShape::kSphere;
  } else if (kind == "cylinder") {
    b.shape = fem::RigidSurfaceShape::kCylinder;
    if (second != std::string::npos) b.axis = parse_vector("--surface", text.substr(second + 1));
  } else {
    bad();
  }
  try {
    b.radius = parse_positive("--surface", radius, " (m)");
  } catch (const InvalidInput&) {
    bad();
  }
  return b;
}

// The rigid body touching the finger where `plane` does: a ball or cylinder tangent to the plane
// at plane.point, on its object side (−m). The cylinder's default axis is e_x (e_y when |m_x| ≥
// 0.9) projected onto the plane.
fem::RigidSurface place_rigid_body(const RigidBodyRequest& b, const fem::RigidPlane& plane) {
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
        reject("--surface", fmt::format("the cylinder axis must not be along the contact normal "
                                        "({}, {}, {}), got \"{}\"",
                                        m.x(), m.y(), m.z(), b.text));
      }
      return fem::RigidSurface::cylinder(plane.point - b.radius * m, axis.normalized(), b.radius);
    }
  }
  throw std::logic_error("place_rigid_body: unknown shape");
}

// --fixed-plane X,Y,Z,NX,NY,NZ[,TOL] (m): a point of the mounting plane, its normal out of the
// body and the distance tolerance (default 1e-9 m); the nodes on or beyond it are fixed.
fem::FixedPlane parse_fixed_plane(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    reject("--fixed-plane", fmt::format("{}, got \"{}\"", why, text));
  };
  const std::vector<double> v = parse_number_list(
      "--fixed-plane", text, "must be X,Y,Z,NX,NY,NZ[,TOL]: 6 or 7 numbers (m)");
  if (v.size() != 6 && v.size() != 7) bad("must be X,Y,Z,NX,NY,NZ[,TOL]: 6 or 7 numbers (m)");
  fem::FixedPlane p;
  p.point = Vec3(v[0], v[1], v[2]);
  p.normal = Vec3(v[3], v[4], v[5]);
  if (!(p.normal.norm() > 0.0)) bad("the normal NX,NY,NZ must be non-zero");
  if (v.size() == 7) {
    if (!(v[6] >= 0.0)) bad("the tolerance TOL must be >= 0 (m)");
    p.tolerance = v[6];
  }
  return p;
}

// The validated request.
struct ContactRequest {
  FingerKind finger = FingerKind::kSphere;
  std::string finger_name = "sphere";
  double radius = kDefaultRadius;
  fem::PadLocation location = fem::PadLocation::kFlat;
  std::string mesh_file;
  bool surface_file = false;  // .stl/.obj/.ply meshed by gmsh (with core_file or fixed_plane)
  std::string core_file;
  std::optional<fem::FixedPlane> fixed_plane;  // --fixed-plane
  RigidBodyRequest body;  // --surface
  Vec3 plane_normal = Vec3::UnitZ();
  fem::ElasticMaterial material{kDefaultYoungs, kDefaultPoisson};
  fem::MaterialModel model = fem::MaterialModel::kLinear;
  fem::ElementKind element = fem::ElementKind::kAuto;  // --element as given
  fem::ElementKind element_used = fem::ElementKind::kLinearTet;  // resolved
  fem::ContactMethod method = fem::ContactMethod::kActiveSet;
  double mu = kDefaultMu;
  std::vector<double> forces{kDefaultForce};
  std::optional<double> approach;  // --approach: δ prescribed, F = Σλ the result
  std::optional<double> resolution;
  std::optional<double> mujoco_force;
  int max_iterations = 0;  // 0: the solver's default
  int load_steps = 1;
  double smoothing = fem::NewtonContactOptions{}.smoothing;
  std::string vtu, plot, csv;
  bool json = false;
  bool coupled_friction = false;
  bool limit_surface = false;

  // the condensed linear solver handles linear material on linear tets with the exact active set
  bool uses_newton() const {
    return model == fem::MaterialModel::kNeoHookean || method == fem::ContactMethod::kSmoothed ||
           element_used == fem::ElementKind::kAveragedNodalPressure;
  }
};

ContactRequest parse_request(const ContactArgs& a) {
  ContactRequest r;
  // finger
  if (a.finger == "sphere") {
    r.finger = FingerKind::kSphere;
  } else if (a.finger == "pad") {
    r.finger = FingerKind::kPad;
  } else if (ends_with(a.finger, ".msh")) {
    r.finger = FingerKind::kFile;
    r.mesh_file = a.finger;
  } else if (ends_with(a.finger, ".stl") || ends_with(a.finger, ".obj") ||
             ends_with(a.finger, ".ply")) {
    r.finger = FingerKind::kFile;
    r.mesh_file = a.finger;
    r.surface_file = true;
  } else {
    reject("--finger", fmt::format("must be sphere, pad, a Gmsh mesh FILE.msh or a closed surface "
                                   "FILE.stl|.obj|.ply, got \"{}\"",
                                   a.finger));
  }
  if (!a.fixed_plane.empty()) {
    if (!r.surface_file) {
      reject("--fixed-plane", fmt::format("only used with a surface --finger FILE.stl|.obj|.ply, "
                                          "got --finger {}",
                                          a.finger));
    }
    if (!a.core.empty()) {
      reject("--fixed-plane", fmt::format("give either --core or --fixed-plane, not both, got "
                                          "--core {} --fixed-plane {}",
                                          a.core, a.fixed_plane));
    }
    r.fixed_plane = parse_fixed_plane(a.fixed_plane);
  }
  if (!a.core.empty()) {
    if (!r.surface_file) {
      reject("--core", fmt::format("only used with a surface --finger FILE.stl|.obj|.ply, got "
                                   "--finger {}",
                                   a.finger));
    }
    r.core_file = a.core;
  } else if (r.surface_file && !r.fixed_plane) {
    reject("--core", fmt::format("required with a surface --finger {} (the inner surface whose "
                                 "nodes are fixed), or --fixed-plane X,Y,Z,NX,NY,NZ[,TOL]",
                                 a.finger));
  }
  r.body = parse_rigid_body(a.surface);
  r.finger_name = r.finger == FingerKind::kFile ? "file" : a.finger;
  if (!a.radius.empty()) {
    if (r.finger != FingerKind::kSphere) {
      reject("--radius", fmt::format("only used with --finger sphere, got --finger {}", a.finger));
    }
    r.radius = parse_positive("--radius", a.radius, " (m)");
  }
  if (!a.location.empty()) {
    if (r.finger != FingerKind::kPad) {
      reject("--location", fmt::format("only used with --finger pad, got --finger {}", a.finger));
    }
    if (a.location != "flat" && a.location != "intermediate" && a.location != "round") {
      reject("--location",
             fmt::format("must be flat, intermediate or round, got \"{}\"", a.location));
    }
    r.location = fem::parse_pad_location(a.location);
  }
  if (!a.plane_normal.empty()) {
    if (r.finger != FingerKind::kFile) {
      reject("--plane-normal",
             fmt::format("only used with --finger FILE.msh, got --finger {}", a.finger));
    }
    r.plane_normal = parse_vector("--plane-normal", a.plane_normal);
  }
  // material
  if (!a.youngs.empty()) r.material.youngs_modulus = parse_positive("--youngs", a.youngs, " (Pa)");
  if (!a.poisson.empty()) {
    const double nu = parse_number("--poisson", a.poisson, "");
    if (!(nu > -1.0 && nu < 0.5)) {
      reject("--poisson", fmt::format("must be in (-1, 0.5), got {}", a.poisson));
    }
    r.material.poissons_ratio = nu;
  }
  if (!a.material.empty()) r.model = fem::parse_material_model(a.material, "--material");
  if (!a.element.empty()) r.element = fem::parse_element_kind(a.element, "--element");
  if (!a.contact_method.empty()) {
    if (a.contact_method == "active-set") {
      r.method = fem::ContactMethod::kActiveSet;
    } else if (a.contact_method == "smoothed") {
      r.method = fem::ContactMethod::kSmoothed;
    } else {
      reject("--contact-method",
             fmt::format("must be active-set or smoothed, got \"{}\"", a.contact_method));
    }
  }
  if (!a.mu.empty()) {
    r.mu = parse_number("--mu", a.mu, "");
    if (!(r.mu >= 0.0)) reject("--mu", fmt::format("must be >= 0, got {}", a.mu));
  }
  // forces
  if (!a.force.empty()) r.forces = {parse_positive("--force", a.force, " (N)")};
  if (!a.forces.empty()) r.forces = parse_force_range("--forces", a.forces, kMaxForces);
  if (!a.approach.empty()) r.approach = parse_positive("--approach", a.approach, " (m)");
  if (!a.resolution.empty()) {
    if (r.finger == FingerKind::kFile && !r.surface_file) {
      reject("--resolution", fmt::format("not used with a mesh file (its elements are given), "
                                         "got {}",
                                         a.resolution));
    }
    r.resolution = parse_positive("--resolution", a.resolution, " (m)");
    if (r.finger == FingerKind::kSphere && *r.resolution > r.radius) {
      reject("--resolution",
             fmt::format("must be <= --radius {} (m), got {}", r.radius, a.resolution));
    }
  }
  // solver controls
  if (!a.max_iterations.empty()) {
    r.max_iterations = parse_count("--max-iterations", a.max_iterations, 1, 100000);
  }
  if (!a.load_steps.empty()) r.load_steps = parse_count("--load-steps", a.load_steps, 1, 1000);
  if (!a.smoothing.empty()) {
    r.smoothing = parse_number("--smoothing", a.smoothing, "");
    if (!(r.smoothing > 0.0 && r.smoothing <= 0.1)) {
      reject("--smoothing", fmt::format("must be in (0, 0.1], got {}", a.smoothing));
    }
  }
  // auto: the locking-free ANP element above ν = 0.45 (planes and curved bodies: the Newton
  // solver takes both)
  r.element_used = fem::resolve_element_kind(r.element, r.material.poissons_ratio);
  if (!r.uses_newton() && !a.load_steps.empty()) {
    reject("--load-steps", fmt::format("only used by the Newton solver (--material neo-hookean "
                                       "or --contact-method smoothed), got {}",
                                       a.load_steps));
  }
  if (r.method != fem::ContactMethod::kSmoothed && !a.smoothing.empty()) {
    reject("--smoothing",
           fmt::format("only used with --contact-method smoothed, got {}", a.smoothing));
  }
  // a prescribed approach gives one force, the result: the options that need forces refuse it
  const auto approach_refuses = [&](const char* option) {
    reject("--approach", fmt::format("--coupled-friction, --limit-surface and --mujoco-force take "
                                     "forces, got {}; give --force instead",
                                     option));
  };
  // exports
  if (!a.mujoco_force.empty()) {
    if (r.approach) approach_refuses("--mujoco-force");
    const double f = parse_positive("--mujoco-force", a.mujoco_force, " (N)");
    const auto [lo, hi] = std::minmax_element(r.forces.begin(), r.forces.end());
    if (f < *lo || f > *hi) {
      reject("--mujoco-force",
             fmt::format("must lie within the solved forces [{}, {}] (N), got {}; widen "
                         "--forces or set --force to it",
                         *lo, *hi, a.mujoco_force));
    }
    r.mujoco_force = f;
  }
  r.vtu = a.vtu;
  r.plot = a.plot;
  r.csv = a.csv;
  if (!r.plot.empty() && !ends_with(r.plot, ".svg")) {
    reject("--plot", fmt::format("must name an .svg file, got \"{}\"", r.plot));
  }
  for (const auto& [option, path] : {std::pair<const char*, const std::string*>{"--vtu", &r.vtu},
                                     {"--plot", &r.plot},
                                     {"--csv", &r.csv}}) {
    if (!path->empty()) check_output_path(option, *path);
  }
  r.json = a.json;
  r.coupled_friction = a.coupled_friction;
  r.limit_surface = a.limit_surface;
  if (r.coupled_friction && r.body.shape != fem::RigidSurfaceShape::kPlane &&
      r.method == fem::ContactMethod::kSmoothed) {
    reject("--coupled-friction",
           fmt::format("with a curved --surface takes --contact-method active-set (the "
                       "friction-coupled curved solve), got smoothed and --surface {}",
                       r.body.text));
  }
  // a prescribed approach works with every solver, material, contact method and --surface
  // (refused here, before the --json advice, so that one message says what is wrong)
  if (r.approach && r.coupled_friction) approach_refuses("--coupled-friction");
  if (r.approach && r.limit_surface) approach_refuses("--limit-surface");
  if ((r.coupled_friction || r.limit_surface) && !r.json) {
    reject(r.coupled_friction ? "--coupled-friction" : "--limit-surface",
           "reports its results in the JSON output: add --json");
  }
  return r;
}

// ---- the fingertip model ----------------------------------------------------------------------

struct FingerModel {
  fem::TetMesh mesh;
  fem::RigidPlane plane;
  std::string description;
  std::optional<double> hertz_radius;           // R of the Hertz reference (sphere, pad)
  std::optional<double> expected_contact_radius;  // a of the mesh grading (m)
  std::optional<double> zone_element_size;        // longest edge in the contact zone (m)
  std::optional<fem::PadContactSite> site;
};

// Elements across the expected contact radius a for a requested contact-zone size H.
double elements_across(double a, double h) {
  const double n = a / h;
  if (n > 200.0) {
    reject("--resolution",
           fmt::format("too fine: {} elements across the expected contact radius {} m (at most "
                       "200), got {}",
                       n, a, h));
  }
  return std::max(1.0, n);
}

// A closed surface file as the mesher's input (coordinates in metres, as in .msh files).
fem::SurfaceTriangles read_surface(const std::string& path, const char* what) {
  const object::TriangleMesh m = io::read_mesh_file(path, 1.0, what);
  return {m.vertices(), m.faces()};
}

// --finger FILE.stl|.obj|.ply with --core FILE meshed by gmsh: the input triangles are kept
// unless --resolution H asks for surfaces re-triangulated at H; the interior element size is H,
// else a twentieth of the outer surface's bounding-box diagonal.
fem::TetMesh mesh_surface_files(const ContactRequest& r) {
  fem::GmshMeshOptions o;
  o.fixed_plane = r.fixed_plane;
  const auto read = [](const std::string& path, const char* option) {
    try {
      return read_surface(path, "surface");
    } catch (const InvalidInput& e) {
      reject(option, e.what());
    }
  };
  const fem::SurfaceTriangles outer = read(r.mesh_file, "--finger");
  std::optional<fem::SurfaceTriangles> core;
  if (!r.fixed_plane) core = read(r.core_file, "--core");
  const Eigen::RowVector3d extent =
      outer.vertices.colwise().maxCoeff() - outer.vertices.colwise().minCoeff();
  o.element_size = r.resolution.value_or(extent.norm() / 20.0);
  o.remesh_surface = r.resolution.has_value();
  o.outer_name = r.mesh_file;
  o.core_name = r.core_file;
  try {
    return fem::mesh_with_gmsh(outer, core, o);
  } catch (const InvalidInput& e) {
    reject(r.fixed_plane ? "--fixed-plane" : "--finger", e.what());
  }
}

// The force a prescribed approach δ gives by Hertz (sphere of radius R on a plane), the
// expected force of the mesh grading: F = (4/3) E* √R δ^{3/2}, E* = E/(1 − ν²).
double hertz_force_at_approach(double radius, const fem::ElasticMaterial& m, double delta) {
  const double e_star = m.youngs_modulus / (1.0 - m.poissons_ratio * m.poissons_ratio);
  return 4.0 / 3.0 * e_star * std::sqrt(radius) * std::pow(delta, 1.5);
}

// The Hertz radius of a finger of radius R1 against the --surface body (REFERENCES §3): a plane
// R1; a ball 1/R = 1/R1 + 1/R2; a cylinder √(R1 R') with 1/R' = 1/R1 + 1/Rc (the circular
// approximation of the elliptical contact). Grades the mesh of a prescribed approach.
double two_body_radius(double finger_radius, const RigidBodyRequest& body) {
  switch (body.shape) {
    case fem::RigidSurfaceShape::kPlane:
      return finger_radius;
    case fem::RigidSurfaceShape::kSphere:
      return 1.0 / (1.0 / finger_radius + 1.0 / body.radius);
    case fem::RigidSurfaceShape::kCylinder:
      return std::sqrt(finger_radius / (1.0 / finger_radius + 1.0 / body.radius));
  }
  return finger_radius;
}

FingerModel make_finger(const ContactRequest& r) {
  const double f_max = *std::max_element(r.forces.begin(), r.forces.end());
  switch (r.finger) {
    case FingerKind::kSphere: {
      fem::SphereFingertipOptions o;
      o.radius = r.radius;
      const double f_grade = r.approach ? hertz_force_at_approach(two_body_radius(r.radius, r.body),
                                                                  r.material, *r.approach)
                                        : f_max;
      const double a = std::min(
          r.radius,
          fem::hertz_sphere_on_plane(r.radius, r.material.youngs_modulus,
                                     r.material.poissons_ratio, f_grade)
              .contact_radius);
      o.contact_radius = a;
      if (r.resolution) o.elements_across_contact = elements_across(a, *r.resolution);
      fem::RigidPlane plane;
      plane.point = Vec3(0.0, 0.0, -r.radius);
      plane.normal = Vec3::UnitZ();
      return {fem::make_sphere_fingertip(o), plane,
              fmt::format("hemisphere R = {:g} mm, flat face fixed", 1e3 * r.radius), r.radius, a,
              a / o.elements_across_contact, std::nullopt};
    }
    case FingerKind::kPad: {
      fem::PadFingertipOptions o;
      o.location = r.location;
      o.material = r.material;
      const fem::PadContactSite site = fem::pad_contact_site(o, r.location);
      const double f_grade =
          r.approach ? hertz_force_at_approach(two_body_radius(site.effective_radius, r.body),
                                               r.material, *r.approach)
                     : f_max;
      o.expected_force = f_grade;
      const double a = fem::hertz_sphere_on_plane(site.effective_radius, r.material.youngs_modulus,
                                                  r.material.poissons_ratio, f_grade)
                           .contact_radius;
      o.contact_radius = a;
      if (r.resolution) o.elements_across_contact = elements_across(a, *r.resolution);
      return {fem::make_pad_fingertip(o), site.plane,
              fmt::format("pad ({}: rho1 = {:.3g} mm, rho2 = {:.3g} mm)", fem::to_string(r.location),
                          1e3 * site.radius_along, 1e3 * site.radius_across),
              site.effective_radius, a, a / o.elements_across_contact, site};
    }
    case FingerKind::kFile: {
      fem::TaggedTetMesh tagged = [&] {
        if (r.surface_file) return fem::TaggedTetMesh{mesh_surface_files(r), {}, {}};
        try {
          return fem::read_gmsh(r.mesh_file);
        } catch (const InvalidInput& e) {
          reject("--finger", e.what());
        }
      }();
      // the plane touches the node farthest along −m
      const fem::TetMesh& mesh = tagged.mesh;
      const Eigen::VectorXd height = mesh.nodes() * r.plane_normal;
      Eigen::Index lowest = 0;
      height.minCoeff(&lowest);
      fem::RigidPlane plane;
      plane.point = mesh.nodes().row(lowest).transpose();
      plane.normal = r.plane_normal;
      return {std::move(tagged.mesh), plane, fmt::format("mesh {}", r.mesh_file), std::nullopt,
              std::nullopt, std::nullopt, std::nullopt};
    }
  }
  throw std::logic_error("make_finger: unknown finger kind");
}

// ---- solving ----------------------------------------------------------------------------------

// One of the two solvers behind a common "solve at force F".
class ContactSolver {
 public:
  ContactSolver(fem::TetMesh mesh, const ContactRequest& r) : request_(r) {
    if (r.uses_newton()) {
      newton_ = std::make_unique<fem::NewtonContactSolver>(std::move(mesh), r.material);
    } else {
      linear_ = std::make_unique<fem::LinearContactSolver>(std::move(mesh), r.material);
    }
  }

  // The plane at force F, or advanced by a prescribed δ (`approach`: Σλ the result).
  PlaneContactResult solve(const fem::RigidPlane& plane, double force,
                           std::optional<double> approach = std::nullopt) {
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
    o.element = request_.element_used;
    o.method = request_.method;
    o.smoothing = request_.smoothing;
    o.load_steps = request_.load_steps;
    if (request_.max_iterations > 0) o.max_iterations = request_.max_iterations;
    return o;
  }

  // A curved rigid body moved toward the finger along `direction` at force F, or by a prescribed
  // δ (`approach`: Σλ_i (m_i·d) the result).
  PlaneContactResult solve(const fem::RigidSurface& body, const Vec3& direction, double force,
                           std::optional<double> approach = std::nullopt) {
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
  // (the condensed linear curved solve has no friction coupling), with --material linear on the
  // mesh's own Newton solver; `frictionless` (from either solver: the same equations) starts it.
  fem::FrictionCoupledResult coupled_torsion(const fem::RigidSurface& body, const Vec3& direction,
                                             double force, const PlaneContactResult& frictionless) {
    if (!newton_) newton_ = std::make_unique<fem::NewtonContactSolver>(mesh(), request_.material);
    fem::NewtonContactOptions o = newton_options(force);
    o.warm_start = &frictionless;
    return fem::solve_friction_coupled(*newton_, body, direction, o, fem::SlidingFriction{});
  }

  const fem::TetMesh& mesh() const { return linear_ ? linear_->mesh() : newton_->mesh(); }
  std::string name() const {
    return linear_ ? "linear condensed active set" : "newton";
  }
  std::optional<double> factorization_seconds() const {
    if (linear_) return linear_->factorization_seconds();
    return std::nullopt;
  }

 private:
  const ContactRequest& request_;
  std::unique_ptr<fem::LinearContactSolver> linear_;
  std::unique_ptr<fem::NewtonContactSolver> newton_;
};

nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// One converged sample with the keys documented in docs/cli.md.
struct Sample {
  double force = 0.0;
  PlaneContactResult result;
  double seconds = 0.0;
  std::optional<fem::FrictionCoupledResult> coupled;  // --coupled-friction
  nlohmann::json limit_surface;                        // --limit-surface, else null
};

// The limit surface of a converged sample (fem/friction/friction.hpp): samples over CORs at 0.25–16
// contact radii in 8 directions, the least-squares ellipsoid and the pure-torsion point.
nlohmann::json limit_surface_json(const fem::TetMesh& mesh, const PlaneContactResult& result,
                                  double mu) {
  const double scale = std::max(result.patch.contact_radius, 1e-12);
  const std::vector<Vec3> centers = fem::limit_surface_centers(result, scale);
  const std::vector<fem::FrictionSample> samples =
      fem::sample_limit_surface(mesh, result, centers, mu);
  nlohmann::json j;
  nlohmann::json list = nlohmann::json::array();
  for (const fem::FrictionSample& f : samples) {
    list.push_back({{"center_of_rotation", {f.center_of_rotation.x(), f.center_of_rotation.y(),
                                            f.center_of_rotation.z()}},
                    {"force_t1", f.force_t1},
                    {"force_t2", f.force_t2},
                    {"torque", f.torque}});
  }
  j["samples"] = list;
  const fem::LimitSurfaceEllipsoid e = fem::fit_limit_surface(samples);
  nlohmann::json shape = nlohmann::json::array();
  for (int row = 0; row < 3; ++row) shape.push_back({e.shape(row, 0), e.shape(row, 1), e.shape(row, 2)});
  j["ellipsoid"] = {{"shape", shape},
                    {"force_scale", e.force_scale},
                    {"torque_scale", e.torque_scale},
                    {"positive_definite", e.positive_definite},
                    {"rms_residual", e.rms_residual},
                    {"max_residual", e.max_residual},
                    {"torque_at_zero_force", e.torque_at_zero_force},
                    {"max_torque", e.max_torque},
                    {"force_at_max_torque", {e.force_at_max_torque.x(), e.force_at_max_torque.y()}}};
  const fem::PureTorsion t = fem::compute_pure_torsion(mesh, result, mu);
  j["pure_torsion"] = {{"center_of_rotation", {t.center_of_rotation.x(), t.center_of_rotation.y(),
                                               t.center_of_rotation.z()}},
                       {"torque", t.torque},
                       {"force_residual", t.force_residual},
                       {"iterations", t.iterations},
                       {"converged", t.converged}};
  return j;
}

nlohmann::json coupled_json(const fem::FrictionCoupledResult& c, double mu, double force) {
  const fem::ContactPatch& p = c.contact.patch;
  return {{"status", fem::to_string(c.contact.status)},
          {"max_torque", c.torque},
          {"e_z", mu > 0.0 ? c.torque / (mu * force) : 0.0},
          {"torsional_friction", c.torque / force},
          {"frictionless_max_torque", c.frictionless_max_torque},
          {"contact_radius", p.contact_radius},
          {"frictionless_contact_radius", c.frictionless_contact_radius},
          {"pressure_center", {p.pressure_center.x(), p.pressure_center.y(), p.pressure_center.z()}},
          {"pressure_center_shift", c.pressure_center_shift},
          {"net_force", {c.force.x(), c.force.y(), c.force.z()}},
          {"sticking_node", c.sticking_node >= 0 ? nlohmann::json(c.sticking_node) : nullptr},
          {"center_residual", c.center_residual},
          {"updates", c.updates},
          {"iterations", c.contact.iterations},
          {"residual", c.contact.residual}};
}

nlohmann::json sample_json(const Sample& s, const ContactRequest& r, const FingerModel& finger) {
  const fem::ContactPatch& p = s.result.patch;
  nlohmann::json j;
  j["normal_force"] = s.force;
  j["contact_area"] = p.area;
  j["contact_radius"] = p.contact_radius;
  j["peak_pressure"] = p.peak_pressure;
  j["pressure_center"] = vec_json(p.pressure_center);
  j["max_torque"] = p.max_torque;
  j["e_z"] = p.e_z;
  j["torsional_friction"] = p.torsional_friction;
  nlohmann::json boundary = nlohmann::json::array();
  nlohmann::json boundary_plane = nlohmann::json::array();
  for (Eigen::Index i = 0; i < p.hull_world.rows(); ++i) {
    boundary.push_back({p.hull_world(i, 0), p.hull_world(i, 1), p.hull_world(i, 2)});
    boundary_plane.push_back({p.hull_plane(i, 0), p.hull_plane(i, 1)});
  }
  j["boundary"] = std::move(boundary);
  j["boundary_plane"] = std::move(boundary_plane);
  j["tangent1"] = vec_json(p.tangent1);
  j["tangent2"] = vec_json(p.tangent2);
  j["contact_nodes"] = p.nodes.size();
  j["approach"] = s.result.approach;
  j["status"] = fem::to_string(s.result.status);
  j["iterations"] = s.result.iterations;
  j["residual"] = s.result.residual;
  j["linear_solves"] = s.result.linear_solves;
  j["element"] = fem::to_string(s.result.element);
  // the condensed linear solver (linear tets only) leaves `warning` empty: derive it here
  if (const std::string w = fem::locking_warning(s.result.element, r.material.poissons_ratio);
      !w.empty()) {
    j["warning"] = w;
  }
  j["seconds"] = s.seconds;
  if (s.coupled) j["coupled_friction"] = coupled_json(*s.coupled, r.mu, s.force);
  if (!s.limit_surface.is_null()) j["limit_surface"] = s.limit_surface;
  if (finger.hertz_radius && r.body.shape == fem::RigidSurfaceShape::kCylinder) {
    // two-body elliptical Hertz: R along the cylinder's axis = the finger's, across = 1/(1/R1 +
    // 1/Rc); a reference only for a finger with one radius (the sphere)
    const double across = 1.0 / (1.0 / *finger.hertz_radius + 1.0 / r.body.radius);
    const fem::HertzEllipticalContact h =
        fem::hertz_elliptical(*finger.hertz_radius, across, r.material.youngs_modulus,
                              r.material.poissons_ratio, s.force);
    j["hertz"] = {{"radius_along_axis", *finger.hertz_radius},
                  {"radius_across_axis", across},
                  {"semi_axes", {h.semi_axis_1, h.semi_axis_2}},
                  {"contact_radius", std::sqrt(h.semi_axis_1 * h.semi_axis_2)},
                  {"approach", h.approach},
                  {"peak_pressure", h.peak_pressure}};
  } else if (finger.hertz_radius) {
    // two bodies: 1/R = 1/R1 + 1/R2 (REFERENCES §3); a plane has 1/R2 = 0
    const double radius = two_body_radius(*finger.hertz_radius, r.body);
    const fem::HertzContact h = fem::hertz_sphere_on_plane(
        radius, r.material.youngs_modulus, r.material.poissons_ratio, s.force);
    j["hertz"] = {{"radius", radius},
                  {"contact_radius", h.contact_radius},
                  {"approach", h.approach},
                  {"peak_pressure", h.peak_pressure},
                  {"max_torque", r.mu * h.max_torque_per_mu},
                  {"e_z", h.e_z}};
  }
  return j;
}

// Linear interpolation of the torsional friction at force f inside the sweep.
double interpolate_torsional_friction(const std::vector<Sample>& samples, double f) {
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].force == f) return samples[i].result.patch.torsional_friction;
  }
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const double f0 = samples[i].force;
    const double f1 = samples[i + 1].force;
    if (f >= f0 && f <= f1 && f1 > f0) {
      const double t = (f - f0) / (f1 - f0);
      return (1.0 - t) * samples[i].result.patch.torsional_friction +
             t * samples[i + 1].result.patch.torsional_friction;
    }
  }
  throw std::logic_error("interpolate_torsional_friction: force outside the sweep");
}

std::string mujoco_snippet(double mu, double mu_tor) {
  return fmt::format("<geom condim=\"4\" friction=\"{:.6g} {:.6g} {:g}\"/>", mu, mu_tor,
                     kMujocoRolling);
}

std::string csv_table(const std::vector<Sample>& samples) {
  std::string csv = "normal_force,contact_radius,max_torque,e_z,torsional_friction,status\n";
  for (const Sample& s : samples) {
    const fem::ContactPatch& p = s.result.patch;
    csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{}\n", s.force, p.contact_radius,
                       p.max_torque, p.e_z, p.torsional_friction, fem::to_string(s.result.status));
  }
  return csv;
}

std::string torque_plot(const std::vector<Sample>& samples, const ContactRequest& r,
                        const FingerModel& finger) {
  PlotSeries series;
  series.label = fmt::format("{}, {}, E = {:g} MPa, mu = {:g}", finger.description,
                             fem::to_string(r.model), 1e-6 * r.material.youngs_modulus, r.mu);
  for (const Sample& s : samples) {
    series.x.push_back(s.force);
    series.y.push_back(1e3 * s.result.patch.max_torque);
  }
  LinePlot plot;
  plot.title = "max torsional friction against normal force (paper Fig. 3)";
  plot.x_label = "normal force f_n (N)";
  plot.y_label = "max torque \u03c4_z (N\u00b7mm)";
  plot.series.push_back(std::move(series));
  return render_svg(plot);
}

struct SweepFits {
  std::optional<PowerLawFit> radius;
  std::optional<PowerLawFit> torque;
  std::string reason;
};

SweepFits fit_sweep(const std::vector<Sample>& samples, double mu) {
  SweepFits fits;
  std::vector<double> f, a, tau;
  for (const Sample& s : samples) {
    f.push_back(s.force);
    a.push_back(s.result.patch.contact_radius);
    tau.push_back(s.result.patch.max_torque);
  }
  if (samples.size() < 2) {
    fits.reason = "a single force: no power-law fit";
    return fits;
  }
  if (std::all_of(a.begin(), a.end(), [](double v) { return v > 0.0; })) {
    fits.radius = fit_power_law(f, a);
  } else {
    fits.reason = "a zero contact radius: no power-law fit";
  }
  if (!(mu > 0.0)) {
    fits.reason = "mu = 0: no torque fit";
  } else if (std::all_of(tau.begin(), tau.end(), [](double v) { return v > 0.0; })) {
    fits.torque = fit_power_law(f, tau);
  }
  return fits;
}

nlohmann::json fits_json(const SweepFits& fits, double mu) {
  nlohmann::json j;
  if (fits.radius) {
    j["contact_radius"] = {{"law", "a = c N^gamma"},
                           {"c", fits.radius->coefficient},
                           {"gamma", fits.radius->exponent},
                           {"rms_log_residual", fits.radius->rms_residual}};
  } else {
    j["contact_radius"] = nullptr;
  }
  if (fits.torque) {
    j["max_torque"] = {{"law", "tau_max = k mu N^(1+gamma)"},
                       {"k", fits.torque->coefficient / mu},
                       {"exponent", fits.torque->exponent},
                       {"gamma", fits.torque->exponent - 1.0},
                       {"rms_log_residual", fits.torque->rms_residual}};
  } else {
    j["max_torque"] = nullptr;
  }
  if (!fits.reason.empty()) j["reason"] = fits.reason;
  return j;
}

void print_table(std::ostream& out, const std::vector<Sample>& samples, const ContactRequest& r,
                 const FingerModel& finger, const ContactSolver& solver, const SweepFits& fits,
                 const std::optional<double>& mujoco_tor) {
  const fem::TetMesh& mesh = solver.mesh();
  fmt::print(out, "finger    {}\n", finger.description);
  fmt::print(out, "material  {}, E = {:g} Pa, nu = {:g}; mu = {:g}; contact {}; element {}\n",
             fem::to_string(r.model), r.material.youngs_modulus, r.material.poissons_ratio, r.mu,
             fem::to_string(r.method), fem::to_string(r.element_used));
  fmt::print(out, "mesh      {} nodes, {} tets, {} fixed", mesh.num_nodes(), mesh.num_tets(),
             mesh.fixed_nodes().size());
  if (finger.zone_element_size) {
    fmt::print(out, "; contact-zone element size {:.3g} mm", 1e3 * *finger.zone_element_size);
  }
  fmt::print(out, "\nsolver    {}\n\n", solver.name());
  fmt::print(out, "{:>10} {:>9} {:>11} {:>12} {:>11} {:>12} {:>9} {:>10} {:>6}  {}\n", "f_n [N]",
             "a [mm]", "area [mm2]", "p_max [kPa]", "delta [mm]", "tau [N mm]", "e_z [mm]",
             "mu_t [mm]", "iter", "status");
  for (const Sample& s : samples) {
    const fem::ContactPatch& p = s.result.patch;
    fmt::print(out, "{:>10.4g} {:>9.4f} {:>11.4f} {:>12.4g} {:>11.5f} {:>12.5g} {:>9.4f} {:>10.4f} "
                    "{:>6}  {}\n",
               s.force, 1e3 * p.contact_radius, 1e6 * p.area, 1e-3 * p.peak_pressure,
               1e3 * s.result.approach, 1e3 * p.max_torque, 1e3 * p.e_z,
               1e3 * p.torsional_friction, s.result.iterations, fem::to_string(s.result.status));
  }
  if (fits.radius) {
    fmt::print(out, "\nfit       a = c N^gamma: c = {:.5g} m, gamma = {:.4f} (rms log residual {:.2g})\n",
               fits.radius->coefficient, fits.radius->exponent, fits.radius->rms_residual);
  }
  if (fits.torque) {
    fmt::print(out,
               "          tau_max = k mu N^(1+gamma): k = {:.5g} m, 1+gamma = {:.4f} (rms log "
               "residual {:.2g})\n",
               fits.torque->coefficient / r.mu, fits.torque->exponent, fits.torque->rms_residual);
  }
  if (mujoco_tor) {
    fmt::print(out, "\nmujoco    at f_n = {:g} N: torsional_friction = {:.6g} m\n          {}\n",
               *r.mujoco_force, *mujoco_tor, mujoco_snippet(r.mu, *mujoco_tor));
  }
}

void add_text_option(CLI::App* cmd, const char* name, std::string& target, const char* help) {
  cmd->add_option(name, target, help);
}

}  // namespace

CLI::App* add_contact_subcommand(CLI::App& app, ContactArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "contact",
      "Soft fingertip (FEM) pressed on a rigid plane: contact patch, pressure, max torsional "
      "friction and e_z at one force or a force sweep (paper Fig. 3)");
  add_text_option(cmd, "--finger", a.finger,
                  "sphere | pad | FILE.msh (Gmsh mesh, physical group \"fixed\") | "
                  "FILE.stl|.obj|.ply (closed surface, m, meshed by gmsh; needs --core or "
                  "--fixed-plane); default sphere");
  add_text_option(cmd, "--core", a.core,
                  "with --finger FILE.stl|.obj|.ply: the inner closed surface (rigid core, its "
                  "nodes fixed); the volume between is meshed by gmsh");
  add_text_option(cmd, "--fixed-plane", a.fixed_plane,
                  "with --finger FILE.stl|.obj|.ply instead of --core: X,Y,Z,NX,NY,NZ[,TOL] (m), "
                  "a point of the flat mounting face and its normal out of the body; the nodes "
                  "within TOL of it or beyond are fixed (default TOL 1e-9)");
  add_text_option(cmd, "--surface", a.surface,
                  "rigid body: plane | sphere:R | cylinder:R[:ax,ay,az] (m), tangent to the "
                  "finger's contact plane; default plane");
  add_text_option(cmd, "--radius", a.radius, "sphere radius R (m); default 0.01");
  add_text_option(cmd, "--location", a.location, "pad location: flat | intermediate | round; "
                                                 "default flat");
  add_text_option(cmd, "--plane-normal", a.plane_normal,
                  "mesh file only: plane normal x,y,z from the object toward the finger; the "
                  "plane touches the finger's extreme node; default 0,0,1");
  add_text_option(cmd, "--youngs", a.youngs, "Young's modulus E (Pa) > 0; default 0.8e6");
  add_text_option(cmd, "--poisson", a.poisson, "Poisson's ratio nu in (-1, 0.5); default 0.3");
  add_text_option(cmd, "--material", a.material, "linear | neo-hookean; default linear");
  add_text_option(cmd, "--element", a.element,
                  "auto | linear-tet | anp (averaged nodal pressure, locking-free); default auto: "
                  "anp when nu > 0.45");
  add_text_option(cmd, "--contact-method", a.contact_method,
                  "active-set | smoothed (paper eq. 7); default active-set");
  add_text_option(cmd, "--mu", a.mu, "friction coefficient mu >= 0; default 1");
  CLI::Option* force = cmd->add_option("--force", a.force, "normal force F (N) > 0; default 1");
  CLI::Option* forces =
      cmd->add_option("--forces", a.forces, "force sweep F0:F1:N (N forces, both ends included)");
  force->excludes(forces);
  CLI::Option* approach = cmd->add_option(
      "--approach", a.approach,
      "prescribed approach D (m) > 0 instead of a force: the rigid body advances by D from first "
      "touch, the normal force is the result (every solver and --surface)");
  approach->excludes(force);
  approach->excludes(forces);
  add_text_option(cmd, "--resolution", a.resolution,
                  "element size in the contact zone (m); default: a/7 (sphere), a/5 (pad) with a "
                  "the Hertz estimate at the largest force");
  add_text_option(cmd, "--max-iterations", a.max_iterations,
                  "solver iterations (active set, or Newton per load step)");
  add_text_option(cmd, "--load-steps", a.load_steps, "Newton load steps (>= 1); default 1");
  add_text_option(cmd, "--smoothing", a.smoothing,
                  "eq. 7 smoothing, epsilon = (s delta)^2, in (0, 0.1]; default 1e-5");
  cmd->add_flag("--json", a.json, "print one JSON object");
  cmd->add_flag("--coupled-friction", a.coupled_friction,
                "also solve torsion about the pressure centre with the friction loads deforming "
                "the finger (JSON key coupled_friction; curved --surface: the Newton solver)");
  cmd->add_flag("--limit-surface", a.limit_surface,
                "also sample the limit surface (f_t1, f_t2, tau) over centres of rotation, fit "
                "the ellipsoid, find the pure-torsion point (JSON key limit_surface)");
  add_text_option(cmd, "--vtu", a.vtu, "write the (last) solution as a ParaView .vtu file");
  add_text_option(cmd, "--plot", a.plot, "write an SVG plot of max tau_z against f_n");
  add_text_option(cmd, "--csv", a.csv, "write the sweep table as CSV");
  add_text_option(cmd, "--mujoco-force", a.mujoco_force,
                  "report torsional_friction and a MuJoCo condim=4 snippet at this force (N)");
  return cmd;
}

int run_contact(const ContactArgs& args, std::ostream& out, std::ostream& err) {
  const ContactRequest r = parse_request(args);
  const Clock::time_point start = Clock::now();
  FingerModel finger = make_finger(r);

  // warnings (after validation, so a rejection stays one line)
  if (const std::string w = fem::locking_warning(r.element_used, r.material.poissons_ratio);
      !w.empty()) {
    fmt::print(err, "softgrasp: warning: --poisson {}: {}\n", r.material.poissons_ratio, w);
  }
  if (finger.expected_contact_radius && finger.hertz_radius &&
      r.model == fem::MaterialModel::kLinear &&
      *finger.expected_contact_radius > 0.25 * *finger.hertz_radius) {
    fmt::print(err, "softgrasp: warning: expected a/R = {:.2f} at the largest force: beyond small "
                    "strain; consider --material neo-hookean\n",
               *finger.expected_contact_radius / *finger.hertz_radius);
  }

  const fem::RigidPlane plane = finger.plane;
  const fem::RigidSurface body = place_rigid_body(r.body, plane);
  const bool curved = body.shape != fem::RigidSurfaceShape::kPlane;
  ContactSolver solver(std::move(finger.mesh), r);
  std::vector<Sample> samples;
  const std::size_t count = r.forces.size();
  for (std::size_t i = 0; i < count; ++i) {
    const double f = r.forces[i];
    const Clock::time_point t0 = Clock::now();
    Sample s{f,
             curved ? solver.solve(body, plane.normal, f, r.approach)
                    : solver.solve(plane, f, r.approach),
             0.0, std::nullopt, nullptr};
    s.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (r.approach && s.result.status != SolveStatus::kConverged) {
      fmt::print(err,
                 "softgrasp: contact: solver did not converge at approach {:g} m: status {}, {} "
                 "iterations, residual {:.3g}; try more --max-iterations{}\n",
                 *r.approach, fem::to_string(s.result.status), s.result.iterations,
                 s.result.residual, r.uses_newton() ? " or --load-steps" : "");
      return kExitNotConverged;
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
    if (s.result.status != SolveStatus::kConverged) {
      fmt::print(err,
                 "softgrasp: contact: solver did not converge at F = {:g} N: status {}, {} "
                 "iterations, residual {:.3g}; try more --max-iterations, a finer --resolution, "
                 "--load-steps or a smaller force\n",
                 f, fem::to_string(s.result.status), s.result.iterations, s.result.residual);
      return kExitNotConverged;
    }
    if (r.coupled_friction) {
      s.coupled = curved ? solver.coupled_torsion(body, plane.normal, f, s.result)
                         : solver.coupled_torsion(plane, f, s.result);
      if (!s.coupled->converged()) {
        fmt::print(err,
                   "softgrasp: contact: friction-coupled torsion did not converge at F = {:g} N: "
                   "status {}, {} updates, slip change {:.3g}, residual {:.3g}\n",
                   f, fem::to_string(s.coupled->contact.status), s.coupled->updates,
                   s.coupled->slip_change, s.coupled->contact.residual);
        return kExitNotConverged;
      }
    }
    if (r.limit_surface) s.limit_surface = limit_surface_json(solver.mesh(), s.result, r.mu);
    samples.push_back(std::move(s));
    if (count > 1) {
      fmt::print(err, "contact: {}/{} forces, F = {:g} N, {:.1f} s\n", i + 1, count, f,
                 std::chrono::duration<double>(Clock::now() - start).count());
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  const SweepFits fits = fit_sweep(samples, r.mu);
  std::optional<double> mujoco_tor;
  if (r.mujoco_force) mujoco_tor = interpolate_torsional_friction(samples, *r.mujoco_force);

  // the report, complete before anything is written
  std::string report;
  if (r.json) {
    nlohmann::json j;
    nlohmann::json samples_json = nlohmann::json::array();
    for (const Sample& s : samples) samples_json.push_back(sample_json(s, r, finger));
    if (samples.size() == 1) j = samples_json[0];
    j["samples"] = samples_json;
    if (samples.size() > 1) j["fit"] = fits_json(fits, r.mu);
    nlohmann::json inputs;
    inputs["finger"] = r.finger_name;
    inputs["radius"] = r.finger == FingerKind::kSphere ? nlohmann::json(r.radius) : nullptr;
    inputs["location"] = r.finger == FingerKind::kPad ? nlohmann::json(fem::to_string(r.location))
                                                      : nullptr;
    inputs["mesh_file"] = r.finger == FingerKind::kFile ? nlohmann::json(r.mesh_file) : nullptr;
    inputs["core_file"] =
        r.surface_file && !r.fixed_plane ? nlohmann::json(r.core_file) : nullptr;
    inputs["fixed_plane"] =
        r.fixed_plane ? nlohmann::json{{"point", vec_json(r.fixed_plane->point)},
                                       {"normal", vec_json(r.fixed_plane->normal.normalized())},
                                       {"tolerance", r.fixed_plane->tolerance}}
                      : nlohmann::json(nullptr);
    inputs["surface"] = r.body.text;
    inputs["youngs_modulus"] = r.material.youngs_modulus;
    inputs["poissons_ratio"] = r.material.poissons_ratio;
    inputs["material"] = fem::to_string(r.model);
    inputs["element"] = fem::to_string(r.element);
    inputs["contact_method"] = fem::to_string(r.method);
    inputs["mu"] = r.mu;
    inputs["forces"] = r.approach ? nlohmann::json(nullptr) : nlohmann::json(r.forces);
    inputs["approach"] = optional_json(r.approach);
    inputs["resolution"] = optional_json(r.resolution);
    inputs["max_iterations"] =
        r.max_iterations > 0 ? nlohmann::json(r.max_iterations) : nlohmann::json(nullptr);
    inputs["load_steps"] = r.load_steps;
    inputs["smoothing"] =
        r.method == fem::ContactMethod::kSmoothed ? nlohmann::json(r.smoothing) : nullptr;
    j["inputs"] = std::move(inputs);
    const fem::TetMesh& mesh = solver.mesh();
    j["mesh"] = {{"nodes", mesh.num_nodes()},
                 {"tets", mesh.num_tets()},
                 {"fixed_nodes", mesh.fixed_nodes().size()},
                 {"boundary_nodes", mesh.boundary_nodes().size()},
                 {"expected_contact_radius", optional_json(finger.expected_contact_radius)},
                 {"contact_zone_element_size", optional_json(finger.zone_element_size)}};
    j["plane"] = {{"point", vec_json(plane.point)}, {"normal", vec_json(plane.normal.normalized())}};
    j["rigid_body"] = {{"shape", fem::to_string(body.shape)},
                       {"point", vec_json(body.point)},
                       {"direction", vec_json(body.direction.normalized())},
                       {"radius", curved ? nlohmann::json(body.radius) : nullptr}};
    if (finger.site) {
      j["pad_site"] = {{"point", vec_json(finger.site->point)},
                       {"normal", vec_json(finger.site->normal)},
                       {"radius_along", finger.site->radius_along},
                       {"radius_across", finger.site->radius_across},
                       {"effective_radius", finger.site->effective_radius}};
    }
    j["solver"] = {{"name", solver.name()},
                   {"sparse_solver", fem::LinearContactSolver::sparse_solver_name()},
                   {"factorization_seconds", optional_json(solver.factorization_seconds())},
                   {"seconds", seconds}};
    if (mujoco_tor) {
      j["mujoco"] = {{"normal_force", *r.mujoco_force},
                     {"torsional_friction", *mujoco_tor},
                     {"mu", r.mu},
                     {"snippet", mujoco_snippet(r.mu, *mujoco_tor)}};
    }
    report = j.dump(2) + "\n";
  } else {
    std::ostringstream table;
    print_table(table, samples, r, finger, solver, fits, mujoco_tor);
    report = table.str();
  }

  // files: all or nothing
  StagedFiles files;
  if (!r.csv.empty()) files.write_text("--csv", r.csv, csv_table(samples));
  if (!r.plot.empty()) files.write_text("--plot", r.plot, torque_plot(samples, r, finger));
  if (!r.vtu.empty()) {
    // FILE: the last solution; a sweep adds FILE's stem + _000.vtu ... per force and stem.pvd
    std::vector<std::pair<std::string, const PlaneContactResult*>> vtus;
    std::vector<std::pair<double, std::string>> steps;
    const std::filesystem::path base(r.vtu);
    vtus.emplace_back(r.vtu, &samples.back().result);
    if (samples.size() > 1) {
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const std::string name = fmt::format("{}_{:03d}.vtu", base.stem().string(), i);
        vtus.emplace_back((base.parent_path() / name).string(), &samples[i].result);
        steps.emplace_back(samples[i].force, name);
      }
      const std::filesystem::path pvd = std::filesystem::path(base).replace_extension(".pvd");
      files.write_text("--vtu", pvd.string(), fem::pvd_collection(steps));
    }
    for (const auto& [path, result] : vtus) {
      const std::string temporary = files.stage("--vtu", path);
      try {
        fem::write_vtu(temporary, solver.mesh(), r.material, *result);
      } catch (const InvalidInput&) {
        reject("--vtu", fmt::format("cannot write \"{}\"; check the permissions", path));
      }
    }
  }
  files.commit();
  out << report;
  return kExitOk;
}

}  // namespace softgrasp::cli
