#include "softgrasp/studies/thumb_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {
namespace {

constexpr double kSkinLoadStep = 0.25;  // N per load step with a skin layer

// Segments where the plane s·(x − p0) = 0 cuts the triangles `which` of `faces` with positions
// `x`, in the 2-D coordinates (t·(x − p0), −n·(x − p0)).
std::vector<SectionSegment> slice(const PointMatrix& x, const fem::TriangleMatrix& faces,
                                  const std::vector<int>& which, const Vec3& p0, const Vec3& s,
                                  const Vec3& t, const Vec3& n) {
  std::vector<SectionSegment> out;
  for (int f : which) {
    std::vector<Vec3> cut;
    for (int e = 0; e < 3; ++e) {
      const Vec3 a = x.row(faces(f, e)).transpose();
      const Vec3 b = x.row(faces(f, (e + 1) % 3)).transpose();
      const double da = s.dot(a - p0);
      const double db = s.dot(b - p0);
      if ((da < 0.0) != (db < 0.0)) cut.push_back(a + (b - a) * (da / (da - db)));
    }
    if (cut.size() == 2) {
      out.push_back({t.dot(cut[0] - p0), -n.dot(cut[0] - p0), t.dot(cut[1] - p0),
                     -n.dot(cut[1] - p0)});
    }
  }
  return out;
}

}  // namespace

fem::ContactAreaData thumb_fit_data(const io::HumanFingerpadData& data) {
  fem::ContactAreaData d;
  for (const io::HumanDataPoint& p : data.contact_area) {
    if (p.force >= kThumbFitLow && p.force <= kThumbFitHigh) {
      d.forces.push_back(p.force);
      d.areas.push_back(p.value);
    }
  }
  return d;
}

void validate(const ThumbStudyOptions& o) {
  const auto reject = [](const char* field, const std::string& what) {
    throw StudyInputError(field, what);
  };
  if (o.level < 0 || o.level > 2) {
    reject("level", fmt::format("must be 0, 1 or 2, got {}", o.level));
  }
  if (o.forces.empty()) reject("forces", "must hold at least one force (N), got none");
  for (const double f : o.forces) {
    if (!(std::isfinite(f) && f > 0.0)) {
      reject("forces", fmt::format("must be finite and > 0 (N), got {}", f));
    }
  }
  if (!(std::isfinite(o.youngs_modulus) && o.youngs_modulus > 0.0)) {
    reject("youngs_modulus", fmt::format("must be finite and > 0 (Pa), got {}", o.youngs_modulus));
  }
  if (!(o.poissons_ratio > -1.0 && o.poissons_ratio < 0.5)) {
    reject("poissons_ratio", fmt::format("must be in (-1, 0.5), got {}", o.poissons_ratio));
  }
  if (o.skin) {
    try {
      fem::validate(o.skin->material, "skin");
    } catch (const InvalidInput& e) {  // "skin/youngs_modulus: …" → "skin.material: youngs_…"
      reject("skin.material", std::string(e.what()).substr(std::string("skin/").size()));
    }
    if (!(std::isfinite(o.skin->thickness) && o.skin->thickness > 0.0)) {
      reject("skin.thickness",
             fmt::format("must be finite and > 0 (m), got {}", o.skin->thickness));
    }
  }
}

ThumbExperiment run_thumb_experiment(const ThumbStudyOptions& options,
                                     const io::HumanFingerpadData* data, std::ostream* err) {
  validate(options);
  const auto t0 = std::chrono::steady_clock::now();
  const int level = options.level;
  const std::optional<ThumbSkin>& skin = options.skin;
  fem::ParametricThumbOptions to;
  to.level = level;
  if (skin) to.skin_thickness = skin->thickness;
  ThumbExperiment e(fem::make_parametric_thumb(to));
  e.skin = skin;
  const int skin_tets = static_cast<int>(
      std::count(e.thumb.tet_layer.begin(), e.thumb.tet_layer.end(), 1));
  if (err != nullptr) {
    fmt::print(*err, "thumb: level {}: {} nodes, {} tets, {} fixed (bone) nodes{}\n", level,
               e.thumb.mesh.num_nodes(), e.thumb.mesh.num_tets(),
               e.thumb.mesh.fixed_nodes().size(),
               skin ? fmt::format(", {} skin tets", skin_tets) : std::string());
  }
  if (skin && skin_tets == 0) {
    throw StudyInputError(
        "skin.thickness",
        fmt::format("{} m puts no tet of the level-{} thumb in the skin layer (no tet centroid "
                    "that close to the surface); use a larger thickness",
                    skin->thickness, level));
  }
  fem::TissuePressOptions base;
  base.material = {options.youngs_modulus, options.poissons_ratio};
  base.element = options.element;
  if (skin) {
    base.skin = skin->material;
    base.tet_layer = e.thumb.tet_layer;
    // a stiff skin over soft tissue needs smaller load steps: at 0.5 N a 1 MPa skin over
    // 0.1 MPa meets an indefinite neo-Hookean tangent (docs/fem.md "Tissue layers")
    base.load_step_force = kSkinLoadStep;
  }
  // the fit: contact-area points in [0.25, 5] N
  if (data != nullptr) {
    e.fit_attempted = true;
    e.fit_data = thumb_fit_data(*data);
    if (e.fit_data.forces.empty()) {
      e.fit_note = fmt::format(
          "no fit: the data file has no contact-area point in [{}, {}] N ({} points in all)",
          kThumbFitLow, kThumbFitHigh, data->contact_area.size());
    } else {
      int evaluation = 0;
      auto model = [&](double E, const std::vector<double>& f) {
        fem::TissuePressOptions o = base;
        o.forces = f;
        o.material.youngs_modulus = E;
        std::vector<double> a;
        for (const auto& p : fem::press_tissue(e.thumb.mesh, e.thumb.pad_point,
                                               e.thumb.pad_normal, o).points) {
          a.push_back(p.status == fem::SolveStatus::kConverged
                          ? p.contact_area
                          : std::numeric_limits<double>::quiet_NaN());
        }
        if (err != nullptr) {
          fmt::print(*err, "thumb: fit evaluation {}: E = {:.4g} Pa\n", ++evaluation, E);
        }
        return a;
      };
      e.fit = fem::fit_modulus(model, e.fit_data);
      e.fit_note = e.fit.message;
      if (e.fit.status != fem::ModulusFitStatus::kModelFailed) {
        base.material.youngs_modulus = e.fit.modulus;
      }
    }
    if (err != nullptr) fmt::print(*err, "thumb: {}\n", e.fit_note);
  }
  base.forces = options.forces;
  base.keep_solutions = options.keep_solutions;
  if (err != nullptr) {
    base.progress = [err, &base](std::size_t i, const fem::TissuePressPoint& p) {
      fmt::print(*err,
                 "thumb: {:>2}/{}: F = {:g} N: {} ({} it, residual {:.1e}), area {:.1f} mm², "
                 "delta {:.3f} mm, {:.1f} s\n",
                 i + 1, base.forces.size(), p.force, fem::to_string(p.status), p.iterations,
                 p.residual, 1e6 * p.contact_area, 1e3 * p.approach, p.solve_seconds);
    };
  }
  e.press = fem::press_tissue(e.thumb.mesh, e.thumb.pad_point, e.thumb.pad_normal, base);
  base.progress = nullptr;
  e.options = base;
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

std::size_t thumb_profile_point(const fem::TissuePress& press) {
  std::size_t best = std::string::npos;
  for (std::size_t i = 0; i < press.points.size(); ++i) {
    const auto& p = press.points[i];
    if (p.status != fem::SolveStatus::kConverged || p.profile.ring_pressure.empty()) continue;
    if (best == std::string::npos) {
      best = i;
      continue;
    }
    const double fb = press.points[best].force;
    const bool in_b = fb <= kThumbFitHigh;
    const bool in_i = p.force <= kThumbFitHigh;
    if ((in_i && (!in_b || p.force > fb)) || (!in_i && !in_b && p.force > fb)) best = i;
  }
  return best;
}

ThumbCrossSection thumb_cross_section(const ThumbExperiment& e, std::size_t k) {
  if (k >= e.press.solutions.size()) {
    throw InvalidInput(fmt::format(
        "thumb cross-section: point {} has no kept solution ({} kept); run with keep_solutions",
        k, e.press.solutions.size()));
  }
  if (e.press.points[k].status != fem::SolveStatus::kConverged) {
    throw InvalidInput(fmt::format("thumb cross-section: point {} (F = {:g} N) did not converge "
                                   "(status {}): its displacement is no solution",
                                   k, e.press.points[k].force,
                                   fem::to_string(e.press.points[k].status)));
  }
  const fem::TetMesh& mesh = e.thumb.mesh;
  const Vec3 n = e.thumb.pad_normal.normalized();
  // the section across the segment: normal s = the segment axis (e_x) made orthogonal to n
  Vec3 s = Vec3::UnitX() - Vec3::UnitX().dot(n) * n;
  s.normalize();
  const Vec3 t = n.cross(s);
  const Vec3 p0 = e.thumb.pad_point;
  const fem::PlaneContactResult& r = e.press.solutions[k];
  const PointMatrix rest = mesh.nodes();
  const PointMatrix deformed = rest + r.displacement;
  std::vector<int> soft;
  std::vector<int> bone;
  const auto& faces = mesh.boundary_faces();
  for (int f = 0; f < faces.rows(); ++f) {
    const bool fixed = mesh.is_fixed(faces(f, 0)) && mesh.is_fixed(faces(f, 1)) &&
                       mesh.is_fixed(faces(f, 2));
    (fixed ? bone : soft).push_back(f);
  }
  ThumbCrossSection c;
  c.rest = slice(rest, faces, soft, p0, s, t, n);
  c.deformed = slice(deformed, faces, soft, p0, s, t, n);
  c.bone = slice(rest, faces, bone, p0, s, t, n);
  return c;
}

}  // namespace softgrasp::studies
