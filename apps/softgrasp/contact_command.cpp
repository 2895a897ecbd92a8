#include "contact_command.hpp"
#include "option_parsing.hpp"

#include <algorithm>
#include <filesystem>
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
#include "softgrasp/fem/contact/vtu_writer.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/studies/contact_study.hpp"
#include "softgrasp/studies/study_input_error.hpp"
#include "staged_files.hpp"
#include "svg_plot.hpp"

// The study itself (finger model, rigid body, solver, samples, fits, MuJoCo export, Hertz
// references) is studies::run_contact_study (include/softgrasp/studies/contact_study.hpp); this
// file parses the options into its request and formats its results.
namespace softgrasp::cli {
namespace {

using fem::PlaneContactResult;
using studies::ContactStudy;
using studies::ContactStudySample;

constexpr int kMaxForces = 1000;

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

// The rigid body of --surface (placed by the study when the finger is known: tangent to the
// finger's plane) and the option's text, for the JSON inputs and messages.
struct RigidBodyRequest {
  studies::RigidBodySpec spec;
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
    b.spec.shape = fem::RigidSurfaceShape::kSphere;
  } else if (kind == "cylinder") {
    b.spec.shape = fem::RigidSurfaceShape::kCylinder;
    if (second != std::string::npos) {
      b.spec.axis = parse_vector("--surface", text.substr(second + 1));
    }
  } else {
    bad();
  }
  try {
    b.spec.radius = parse_positive("--surface", radius, " (m)");
  } catch (const InvalidInput&) {
    bad();
  }
  return b;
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

// The validated request: the study's and what only the CLI uses (names, output files).
struct ContactRequest {
  studies::ContactStudyRequest study;
  std::string finger_name = "sphere";  // inputs.finger: sphere, pad or file
  std::string surface_text = "plane";  // --surface as given
  std::string vtu, plot, csv;
  bool json = false;
};

ContactRequest parse_request(const ContactArgs& a) {
  ContactRequest r;
  studies::ContactStudyRequest& q = r.study;
  studies::FingerSpec& finger = q.finger;
  // finger
  if (a.finger == "sphere") {
    finger.kind = studies::FingerKind::kSphere;
  } else if (a.finger == "pad") {
    finger.kind = studies::FingerKind::kPad;
  } else if (ends_with(a.finger, ".msh")) {
    finger.kind = studies::FingerKind::kMeshFile;
    finger.file = a.finger;
  } else if (ends_with(a.finger, ".stl") || ends_with(a.finger, ".obj") ||
             ends_with(a.finger, ".ply")) {
    finger.kind = studies::FingerKind::kSurfaceFile;
    finger.file = a.finger;
  } else {
    reject("--finger", fmt::format("must be sphere, pad, a Gmsh mesh FILE.msh or a closed surface "
                                   "FILE.stl|.obj|.ply, got \"{}\"",
                                   a.finger));
  }
  const bool surface_file = finger.kind == studies::FingerKind::kSurfaceFile;
  const bool file_finger = surface_file || finger.kind == studies::FingerKind::kMeshFile;
  if (!a.fixed_plane.empty()) {
    if (!surface_file) {
      reject("--fixed-plane", fmt::format("only used with a surface --finger FILE.stl|.obj|.ply, "
                                          "got --finger {}",
                                          a.finger));
    }
    if (!a.core.empty()) {
      reject("--fixed-plane", fmt::format("give either --core or --fixed-plane, not both, got "
                                          "--core {} --fixed-plane {}",
                                          a.core, a.fixed_plane));
    }
    finger.fixed_plane = parse_fixed_plane(a.fixed_plane);
  }
  if (!a.core.empty()) {
    if (!surface_file) {
      reject("--core", fmt::format("only used with a surface --finger FILE.stl|.obj|.ply, got "
                                   "--finger {}",
                                   a.finger));
    }
    finger.core_file = a.core;
  } else if (surface_file && !finger.fixed_plane) {
    reject("--core", fmt::format("required with a surface --finger {} (the inner surface whose "
                                 "nodes are fixed), or --fixed-plane X,Y,Z,NX,NY,NZ[,TOL]",
                                 a.finger));
  }
  const RigidBodyRequest body = parse_rigid_body(a.surface);
  q.rigid_body = body.spec;
  r.surface_text = body.text;
  r.finger_name = file_finger ? "file" : a.finger;
  if (!a.radius.empty()) {
    if (finger.kind != studies::FingerKind::kSphere) {
      reject("--radius", fmt::format("only used with --finger sphere, got --finger {}", a.finger));
    }
    finger.radius = parse_positive("--radius", a.radius, " (m)");
  }
  if (!a.location.empty()) {
    if (finger.kind != studies::FingerKind::kPad) {
      reject("--location", fmt::format("only used with --finger pad, got --finger {}", a.finger));
    }
    if (a.location != "flat" && a.location != "intermediate" && a.location != "round") {
      reject("--location",
             fmt::format("must be flat, intermediate or round, got \"{}\"", a.location));
    }
    finger.location = fem::parse_pad_location(a.location);
  }
  if (!a.plane_normal.empty()) {
    if (!file_finger) {
      reject("--plane-normal",
             fmt::format("only used with --finger FILE.msh, got --finger {}", a.finger));
    }
    finger.plane_normal = parse_vector("--plane-normal", a.plane_normal);
  }
  // material
  if (!a.youngs.empty()) q.material.youngs_modulus = parse_positive("--youngs", a.youngs, " (Pa)");
  if (!a.poisson.empty()) {
    const double nu = parse_number("--poisson", a.poisson, "");
    if (!(nu > -1.0 && nu < 0.5)) {
      reject("--poisson", fmt::format("must be in (-1, 0.5), got {}", a.poisson));
    }
    q.material.poissons_ratio = nu;
  }
  if (!a.material.empty()) q.model = fem::parse_material_model(a.material, "--material");
  if (!a.element.empty()) q.element = fem::parse_element_kind(a.element, "--element");
  if (!a.contact_method.empty()) {
    if (a.contact_method == "active-set") {
      q.method = fem::ContactMethod::kActiveSet;
    } else if (a.contact_method == "smoothed") {
      q.method = fem::ContactMethod::kSmoothed;
    } else {
      reject("--contact-method",
             fmt::format("must be active-set or smoothed, got \"{}\"", a.contact_method));
    }
  }
  if (!a.mu.empty()) {
    q.mu = parse_number("--mu", a.mu, "");
    if (!(q.mu >= 0.0)) reject("--mu", fmt::format("must be >= 0, got {}", a.mu));
  }
  // forces
  if (!a.force.empty()) q.forces = {parse_positive("--force", a.force, " (N)")};
  if (!a.forces.empty()) q.forces = parse_force_range("--forces", a.forces, kMaxForces);
  if (!a.approach.empty()) q.approach = parse_positive("--approach", a.approach, " (m)");
  if (!a.resolution.empty()) {
    if (finger.kind == studies::FingerKind::kMeshFile) {
      reject("--resolution", fmt::format("not used with a mesh file (its elements are given), "
                                         "got {}",
                                         a.resolution));
    }
    q.resolution = parse_positive("--resolution", a.resolution, " (m)");
    if (finger.kind == studies::FingerKind::kSphere && *q.resolution > finger.radius) {
      reject("--resolution",
             fmt::format("must be <= --radius {} (m), got {}", finger.radius, a.resolution));
    }
  }
  // solver controls
  if (!a.max_iterations.empty()) {
    q.max_iterations = parse_count("--max-iterations", a.max_iterations, 1, 100000);
  }
  if (!a.load_steps.empty()) q.load_steps = parse_count("--load-steps", a.load_steps, 1, 1000);
  if (!a.smoothing.empty()) {
    q.smoothing = parse_number("--smoothing", a.smoothing, "");
    if (!(q.smoothing > 0.0 && q.smoothing <= 0.1)) {
      reject("--smoothing", fmt::format("must be in (0, 0.1], got {}", a.smoothing));
    }
  }
  // auto: the locking-free ANP element above ν = 0.45 (planes and curved bodies: the Newton
  // solver takes both; ContactStudyRequest::element_used)
  if (!q.uses_newton() && !a.load_steps.empty()) {
    reject("--load-steps", fmt::format("only used by the Newton solver (--material neo-hookean "
                                       "or --contact-method smoothed), got {}",
                                       a.load_steps));
  }
  if (q.method != fem::ContactMethod::kSmoothed && !a.smoothing.empty()) {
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
    if (q.approach) approach_refuses("--mujoco-force");
    const double f = parse_positive("--mujoco-force", a.mujoco_force, " (N)");
    const auto [lo, hi] = std::minmax_element(q.forces.begin(), q.forces.end());
    if (f < *lo || f > *hi) {
      reject("--mujoco-force",
             fmt::format("must lie within the solved forces [{}, {}] (N), got {}; widen "
                         "--forces or set --force to it",
                         *lo, *hi, a.mujoco_force));
    }
    q.mujoco_force = f;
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
  q.coupled_friction = a.coupled_friction;
  q.limit_surface = a.limit_surface;
  if (q.coupled_friction && q.rigid_body.shape != fem::RigidSurfaceShape::kPlane &&
      q.method == fem::ContactMethod::kSmoothed) {
    reject("--coupled-friction",
           fmt::format("with a curved --surface takes --contact-method active-set (the "
                       "friction-coupled curved solve), got smoothed and --surface {}",
                       r.surface_text));
  }
  // a prescribed approach works with every solver, material, contact method and --surface
  // (refused here, before the --json advice, so that one message says what is wrong)
  if (q.approach && q.coupled_friction) approach_refuses("--coupled-friction");
  if (q.approach && q.limit_surface) approach_refuses("--limit-surface");
  if ((q.coupled_friction || q.limit_surface) && !r.json) {
    reject(q.coupled_friction ? "--coupled-friction" : "--limit-surface",
           "reports its results in the JSON output: add --json");
  }
  return r;
}

// A study input error as the CLI's one-line message: the request field becomes its option (the
// only place that knows both names); the --surface messages quote the option's text.
[[noreturn]] void reject_study_input(const studies::StudyInputError& e, const ContactRequest& r) {
  static const std::pair<const char*, const char*> kOptions[] = {
      {"finger.file", "--finger"},       {"finger.core_file", "--core"},
      {"finger.fixed_plane", "--fixed-plane"}, {"finger.radius", "--radius"},
      {"finger.plane_normal", "--plane-normal"}, {"resolution", "--resolution"},
      {"forces", "--forces"},            {"approach", "--approach"},
      {"mu", "--mu"},                    {"mujoco_force", "--mujoco-force"},
      {"max_iterations", "--max-iterations"}, {"load_steps", "--load-steps"},
      {"smoothing", "--smoothing"}};
  if (e.field() == "rigid_body.axis") {
    reject("--surface", fmt::format("{}, got \"{}\"", e.detail(), r.surface_text));
  }
  for (const auto& [field, option] : kOptions) {
    if (e.field() == field) reject(option, e.detail());
  }
  throw e;  // no option of its own (e.g. material): the library's message
}

// ---- the report -------------------------------------------------------------------------------

nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json limit_surface_json(const studies::LimitSurface& s) {
  nlohmann::json j;
  nlohmann::json list = nlohmann::json::array();
  for (const fem::FrictionSample& f : s.samples) {
    list.push_back({{"center_of_rotation", {f.center_of_rotation.x(), f.center_of_rotation.y(),
                                            f.center_of_rotation.z()}},
                    {"force_t1", f.force_t1},
                    {"force_t2", f.force_t2},
                    {"torque", f.torque}});
  }
  j["samples"] = list;
  const fem::LimitSurfaceEllipsoid& e = s.ellipsoid;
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
  const fem::PureTorsion& t = s.pure_torsion;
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

nlohmann::json sample_json(const ContactStudySample& s, const ContactRequest& r) {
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
  if (const std::string w =
          fem::locking_warning(s.result.element, r.study.material.poissons_ratio);
      !w.empty()) {
    j["warning"] = w;
  }
  j["seconds"] = s.seconds;
  if (s.coupled) j["coupled_friction"] = coupled_json(*s.coupled, r.study.mu, s.force);
  if (s.limit_surface) j["limit_surface"] = limit_surface_json(*s.limit_surface);
  if (s.hertz && s.hertz->elliptical) {
    const studies::HertzReference& h = *s.hertz;
    j["hertz"] = {{"radius_along_axis", h.radius_along_axis},
                  {"radius_across_axis", h.radius_across_axis},
                  {"semi_axes", {h.semi_axis_1, h.semi_axis_2}},
                  {"contact_radius", h.contact_radius},
                  {"approach", h.approach},
                  {"peak_pressure", h.peak_pressure}};
  } else if (s.hertz) {
    const studies::HertzReference& h = *s.hertz;
    j["hertz"] = {{"radius", h.radius},
                  {"contact_radius", h.contact_radius},
                  {"approach", h.approach},
                  {"peak_pressure", h.peak_pressure},
                  {"max_torque", h.max_torque},
                  {"e_z", h.e_z}};
  }
  return j;
}

std::string csv_table(const std::vector<ContactStudySample>& samples) {
  std::string csv = "normal_force,contact_radius,max_torque,e_z,torsional_friction,status\n";
  for (const ContactStudySample& s : samples) {
    const fem::ContactPatch& p = s.result.patch;
    csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{}\n", s.force, p.contact_radius,
                       p.max_torque, p.e_z, p.torsional_friction, fem::to_string(s.result.status));
  }
  return csv;
}

std::string torque_plot(const ContactStudy& study, const ContactRequest& r) {
  PlotSeries series;
  series.label = fmt::format("{}, {}, E = {:g} MPa, mu = {:g}", study.finger.description,
                             fem::to_string(r.study.model),
                             1e-6 * r.study.material.youngs_modulus, r.study.mu);
  for (const ContactStudySample& s : study.samples) {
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

nlohmann::json fits_json(const studies::SweepFits& fits, double mu) {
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

std::string json_report(const ContactStudy& study, const ContactRequest& r) {
  const studies::ContactStudyRequest& q = r.study;
  const studies::FingerSpec& finger = q.finger;
  const bool curved = study.rigid_body.shape != fem::RigidSurfaceShape::kPlane;
  nlohmann::json j;
  nlohmann::json samples_json = nlohmann::json::array();
  for (const ContactStudySample& s : study.samples) samples_json.push_back(sample_json(s, r));
  if (study.samples.size() == 1) j = samples_json[0];
  j["samples"] = samples_json;
  if (study.samples.size() > 1) j["fit"] = fits_json(study.fits, q.mu);
  const bool file_finger = finger.kind == studies::FingerKind::kMeshFile ||
                           finger.kind == studies::FingerKind::kSurfaceFile;
  nlohmann::json inputs;
  inputs["finger"] = r.finger_name;
  inputs["radius"] =
      finger.kind == studies::FingerKind::kSphere ? nlohmann::json(finger.radius) : nullptr;
  inputs["location"] = finger.kind == studies::FingerKind::kPad
                           ? nlohmann::json(fem::to_string(finger.location))
                           : nullptr;
  inputs["mesh_file"] = file_finger ? nlohmann::json(finger.file) : nullptr;
  inputs["core_file"] = finger.kind == studies::FingerKind::kSurfaceFile && !finger.fixed_plane
                            ? nlohmann::json(finger.core_file)
                            : nullptr;
  inputs["fixed_plane"] =
      finger.fixed_plane
          ? nlohmann::json{{"point", vec_json(finger.fixed_plane->point)},
                           {"normal", vec_json(finger.fixed_plane->normal.normalized())},
                           {"tolerance", finger.fixed_plane->tolerance}}
          : nlohmann::json(nullptr);
  inputs["surface"] = r.surface_text;
  inputs["youngs_modulus"] = q.material.youngs_modulus;
  inputs["poissons_ratio"] = q.material.poissons_ratio;
  inputs["material"] = fem::to_string(q.model);
  inputs["element"] = fem::to_string(q.element);
  inputs["contact_method"] = fem::to_string(q.method);
  inputs["mu"] = q.mu;
  inputs["forces"] = q.approach ? nlohmann::json(nullptr) : nlohmann::json(q.forces);
  inputs["approach"] = optional_json(q.approach);
  inputs["resolution"] = optional_json(q.resolution);
  inputs["max_iterations"] =
      q.max_iterations > 0 ? nlohmann::json(q.max_iterations) : nlohmann::json(nullptr);
  inputs["load_steps"] = q.load_steps;
  inputs["smoothing"] =
      q.method == fem::ContactMethod::kSmoothed ? nlohmann::json(q.smoothing) : nullptr;
  j["inputs"] = std::move(inputs);
  const fem::TetMesh& mesh = *study.mesh;
  j["mesh"] = {{"nodes", mesh.num_nodes()},
               {"tets", mesh.num_tets()},
               {"fixed_nodes", mesh.fixed_nodes().size()},
               {"boundary_nodes", mesh.boundary_nodes().size()},
               {"expected_contact_radius", optional_json(study.finger.expected_contact_radius)},
               {"contact_zone_element_size", optional_json(study.finger.zone_element_size)}};
  const fem::RigidPlane& plane = study.plane;
  const fem::RigidSurface& body = study.rigid_body;
  j["plane"] = {{"point", vec_json(plane.point)}, {"normal", vec_json(plane.normal.normalized())}};
  j["rigid_body"] = {{"shape", fem::to_string(body.shape)},
                     {"point", vec_json(body.point)},
                     {"direction", vec_json(body.direction.normalized())},
                     {"radius", curved ? nlohmann::json(body.radius) : nullptr}};
  if (const auto& site = study.finger.pad_site) {
    j["pad_site"] = {{"point", vec_json(site->point)},
                     {"normal", vec_json(site->normal)},
                     {"radius_along", site->radius_along},
                     {"radius_across", site->radius_across},
                     {"effective_radius", site->effective_radius}};
  }
  j["solver"] = {{"name", study.solver},
                 {"sparse_solver", study.sparse_solver},
                 {"factorization_seconds", optional_json(study.factorization_seconds)},
                 {"seconds", study.seconds}};
  if (study.mujoco) {
    j["mujoco"] = {{"normal_force", study.mujoco->normal_force},
                   {"torsional_friction", study.mujoco->torsional_friction},
                   {"mu", q.mu},
                   {"snippet", study.mujoco->snippet}};
  }
  return j.dump(2) + "\n";
}

void print_table(std::ostream& out, const ContactStudy& study, const ContactRequest& r) {
  const studies::ContactStudyRequest& q = r.study;
  const fem::TetMesh& mesh = *study.mesh;
  const studies::SweepFits& fits = study.fits;
  fmt::print(out, "finger    {}\n", study.finger.description);
  fmt::print(out, "material  {}, E = {:g} Pa, nu = {:g}; mu = {:g}; contact {}; element {}\n",
             fem::to_string(q.model), q.material.youngs_modulus, q.material.poissons_ratio, q.mu,
             fem::to_string(q.method), fem::to_string(study.element));
  fmt::print(out, "mesh      {} nodes, {} tets, {} fixed", mesh.num_nodes(), mesh.num_tets(),
             mesh.fixed_nodes().size());
  if (study.finger.zone_element_size) {
    fmt::print(out, "; contact-zone element size {:.3g} mm",
               1e3 * *study.finger.zone_element_size);
  }
  fmt::print(out, "\nsolver    {}\n\n", study.solver);
  fmt::print(out, "{:>10} {:>9} {:>11} {:>12} {:>11} {:>12} {:>9} {:>10} {:>6}  {}\n", "f_n [N]",
             "a [mm]", "area [mm2]", "p_max [kPa]", "delta [mm]", "tau [N mm]", "e_z [mm]",
             "mu_t [mm]", "iter", "status");
  for (const ContactStudySample& s : study.samples) {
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
               fits.torque->coefficient / q.mu, fits.torque->exponent, fits.torque->rms_residual);
  }
  if (study.mujoco) {
    fmt::print(out, "\nmujoco    at f_n = {:g} N: torsional_friction = {:.6g} m\n          {}\n",
               study.mujoco->normal_force, study.mujoco->torsional_friction,
               study.mujoco->snippet);
  }
}

// The non-convergence line of the study's failure (exit 3), with the CLI's advice.
// The library's failure message and the CLI's advice on what to change.
std::string not_converged_message(const ContactStudy& study, const ContactRequest& r) {
  const studies::ContactStudyFailure& f = *study.failure;
  std::string advice;
  if (study.status == studies::ContactStudyStatus::kContactNotConverged) {
    advice = f.approach ? fmt::format("; try more --max-iterations{}",
                                      r.study.uses_newton() ? " or --load-steps" : "")
                        : "; try more --max-iterations, a finer --resolution, --load-steps or "
                          "a smaller force";
  }
  return "softgrasp: contact: " + f.message + advice + "\n";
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
  const studies::ContactStudyRequest& q = r.study;
  const auto progress = [&](const studies::ContactStudyProgress& p) {
    if (!p.sample_done) {
      // warnings (after the model is built, so that a rejection stays one line)
      if (const std::string w = fem::locking_warning(q.element_used(), q.material.poissons_ratio);
          !w.empty()) {
        fmt::print(err, "softgrasp: warning: --poisson {}: {}\n", q.material.poissons_ratio, w);
      }
      const studies::FingerModelInfo& finger = *p.finger;
      if (finger.expected_contact_radius && finger.hertz_radius &&
          q.model == fem::MaterialModel::kLinear &&
          *finger.expected_contact_radius > 0.25 * *finger.hertz_radius) {
        fmt::print(err, "softgrasp: warning: expected a/R = {:.2f} at the largest force: beyond "
                        "small strain; consider --material neo-hookean\n",
                   *finger.expected_contact_radius / *finger.hertz_radius);
      }
      return;
    }
    if (p.sample_count > 1) {
      fmt::print(err, "contact: {}/{} forces, F = {:g} N, {:.1f} s\n", p.samples_done,
                 p.sample_count, p.force, p.seconds);
    }
  };
  ContactStudy study = [&] {
    try {
      return studies::run_contact_study(q, progress);
    } catch (const studies::StudyInputError& e) {
      reject_study_input(e, r);
    }
  }();
  if (!study.converged()) {
    err << not_converged_message(study, r);
    return kExitNotConverged;
  }

  // the report, complete before anything is written
  std::string report;
  if (r.json) {
    report = json_report(study, r);
  } else {
    std::ostringstream table;
    print_table(table, study, r);
    report = table.str();
  }

  // files: all or nothing
  const std::vector<ContactStudySample>& samples = study.samples;
  StagedFiles files;
  if (!r.csv.empty()) files.write_text("--csv", r.csv, csv_table(samples));
  if (!r.plot.empty()) files.write_text("--plot", r.plot, torque_plot(study, r));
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
        fem::write_vtu(temporary, *study.mesh, q.material, *result);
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
