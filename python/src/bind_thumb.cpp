// studies (submodule softgrasp.studies), the human thumb experiment (`softgrasp thumb`):
// ThumbStudyOptions → run_thumb_experiment → ThumbExperiment (the thumb model, the press
// results per force: fem::TissuePress, the modulus fit: fem::ModulusFitResult), and the human
// fingerpad data reader io::read_human_fingerpad. The run releases the GIL; a progress
// callable, when given, takes it back for each line.

#include <exception>
#include <optional>
#include <ostream>
#include <streambuf>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "bind.hpp"
#include "softgrasp/fem/tissue/modulus_fit.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"
#include "softgrasp/fem/tissue/tissue_press.hpp"
#include "softgrasp/io/human_fingerpad_file.hpp"
#include "softgrasp/studies/thumb_study.hpp"

namespace softgrasp::python {
namespace {

using namespace softgrasp::studies;
using Release = py::call_guard<py::gil_scoped_release>;

// An ostream buffer that hands each complete line (without '\n') to a Python callable, taking
// the GIL for the call. The first exception the callable raises is kept (later lines are
// dropped) and rethrown by the binding once the run is over: an exception thrown through the
// ostream would only set its badbit.
class LineCallbackBuffer : public std::streambuf {
 public:
  explicit LineCallbackBuffer(py::object callback) : callback_(std::move(callback)) {}
  /// Sends the last line when it has no '\n'.
  void finish() {
    if (!line_.empty()) emit();
  }
  std::exception_ptr error;

 protected:
  int_type overflow(int_type ch) override {
    if (traits_type::eq_int_type(ch, traits_type::eof())) return traits_type::not_eof(ch);
    const char c = traits_type::to_char_type(ch);
    if (c == '\n') {
      emit();
    } else {
      line_.push_back(c);
    }
    return ch;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i) overflow(traits_type::to_int_type(s[i]));
    return n;
  }

 private:
  void emit() {
    std::string line;
    line.swap(line_);
    if (error) return;
    py::gil_scoped_acquire acquire;
    try {
      callback_(line);
    } catch (...) {
      error = std::current_exception();
    }
  }
  py::object callback_;
  std::string line_;
};

void bind_human_data(py::module_& m) {
  namespace d = doc::human_fingerpad_file;
  using P = io::HumanDataPoint;
  py::class_<P>(m, "HumanDataPoint", d::HumanDataPoint)
      .def_readonly("force", &P::force, d::HumanDataPoint_force)
      .def_readonly("value", &P::value, d::HumanDataPoint_value)
      .def_readonly("series", &P::series, d::HumanDataPoint_series)
      .def_readonly("source", &P::source, d::HumanDataPoint_source)
      .def_readonly("where", &P::where, d::HumanDataPoint_where)
      .def_readonly("finger", &P::finger, "The finger measured (non-empty).")
      .def_readonly("flat_plate", &P::flat_plate, "Pressed by a flat plate.")
      .def_readonly("read", &P::read, d::HumanDataPoint_read)
      .def("__repr__", [](const P& p) {
        return fmt::format("HumanDataPoint(force={:g}, value={:g}, series='{}', source='{}')",
                           p.force, p.value, p.series, p.source);
      });
  using H = io::HumanFingerpadData;
  py::class_<H>(m, "HumanFingerpadData", d::HumanFingerpadData)
      .def_readonly("contact_area", &H::contact_area,
                    (std::string("HumanDataPoint list; ") + d::HumanFingerpadData_contact_area)
                        .c_str())
      .def_readonly("force_displacement", &H::force_displacement,
                    (std::string("HumanDataPoint list; ") +
                     d::HumanFingerpadData_force_displacement)
                        .c_str())
      .def_readonly("sources", &H::sources,
                    (std::string("dict: ") + d::HumanFingerpadData_sources).c_str())
      .def_readonly("not_found", &H::not_found, d::HumanFingerpadData_not_found)
      .def("__repr__", [](const H& h) {
        return fmt::format(
            "HumanFingerpadData({} contact-area points, {} force-displacement points, {} sources)",
            h.contact_area.size(), h.force_displacement.size(), h.sources.size());
      });
  m.def("read_human_fingerpad", &io::read_human_fingerpad, py::arg("path"), Release(),
        (std::string(d::read_human_fingerpad) + "\nReleases the GIL.").c_str());
}

void bind_press(py::module_& m) {
  namespace d = doc::tissue_press;
  using O = fem::TissuePressOptions;
  py::class_<O>(m, "TissuePressOptions",
                (std::string(d::TissuePressOptions) +
                 "\nRead-only here: the press options a ThumbExperiment used.")
                    .c_str())
      .def_readonly("forces", &O::forces, d::TissuePressOptions_forces)
      .def_readonly("material", &O::material, d::TissuePressOptions_material)
      .def_readonly("skin", &O::skin, d::TissuePressOptions_skin)
      .def_readonly("tet_layer", &O::tet_layer, d::TissuePressOptions_tet_layer)
      .def_readonly("material_model", &O::material_model, "The fem.MaterialModel.")
      .def_readonly("element", &O::element, d::TissuePressOptions_element)
      .def_readonly("friction_coefficient", &O::friction_coefficient,
                    d::TissuePressOptions_friction_coefficient)
      .def_readonly("load_step_force", &O::load_step_force, d::TissuePressOptions_load_step_force)
      .def_readonly("warm_start", &O::warm_start, d::TissuePressOptions_warm_start)
      .def_readonly("max_iterations", &O::max_iterations, d::TissuePressOptions_max_iterations)
      .def_readonly("tolerance", &O::tolerance, d::TissuePressOptions_tolerance)
      .def_readonly("profile_rings", &O::profile_rings, d::TissuePressOptions_profile_rings)
      .def_readonly("bulge_zone_factor", &O::bulge_zone_factor,
                    d::TissuePressOptions_bulge_zone_factor)
      .def_readonly("keep_solutions", &O::keep_solutions, d::TissuePressOptions_keep_solutions);

  using P = fem::TissuePressPoint;
  py::class_<P>(m, "TissuePressPoint", d::TissuePressPoint)
      .def_readonly("force", &P::force, d::TissuePressPoint_force)
      .def_readonly("status", &P::status, "The fem.SolveStatus; the measures are 0 unless kConverged.")
      .def_readonly("iterations", &P::iterations, d::TissuePressPoint_iterations)
      .def_readonly("residual", &P::residual, d::TissuePressPoint_residual)
      .def_readonly("element", &P::element, d::TissuePressPoint_element)
      .def_readonly("approach", &P::approach, d::TissuePressPoint_approach)
      .def_readonly("contact_area", &P::contact_area, d::TissuePressPoint_contact_area)
      .def_readonly("contact_radius", &P::contact_radius, d::TissuePressPoint_contact_radius)
      .def_readonly("peak_pressure", &P::peak_pressure, d::TissuePressPoint_peak_pressure)
      .def_readonly("max_torque", &P::max_torque, d::TissuePressPoint_max_torque)
      .def_readonly("e_z", &P::e_z, d::TissuePressPoint_e_z)
      .def_readonly("contact_nodes", &P::contact_nodes, "Nodes in contact.")
      .def_readonly("force_balance", &P::force_balance, d::TissuePressPoint_force_balance)
      .def_readonly("volume_change", &P::volume_change, d::TissuePressPoint_volume_change)
      .def_readonly("relative_volume_change", &P::relative_volume_change,
                    d::TissuePressPoint_relative_volume_change)
      .def_readonly("side_bulge", &P::side_bulge, d::TissuePressPoint_side_bulge)
      .def_readonly("side_bulge_node", &P::side_bulge_node, d::TissuePressPoint_side_bulge_node)
      .def_readonly("solve_seconds", &P::solve_seconds, "Wall time of this force's solve (s).")
      .def("__repr__", [](const P& p) {
        return fmt::format("TissuePressPoint(force={:g}, {}, contact_area={:g}, approach={:g})",
                           p.force, fem::to_string(p.status), p.contact_area, p.approach);
      });

  using T = fem::TissuePress;
  py::class_<T>(m, "TissuePress", d::TissuePress)
      .def_readonly("points", &T::points, d::TissuePress_points)
      .def_readonly("skin_tets", &T::skin_tets, d::TissuePress_skin_tets)
      .def_readonly("solutions", &T::solutions,
                    (std::string("fem.PlaneContactResult list. ") + d::TissuePress_solutions)
                        .c_str())
      .def_readonly("plane", &T::plane, d::TissuePress_plane)
      .def("all_converged", &T::all_converged, "True when every point converged.")
      .def(
          "column",
          [](const T& press, const std::string& name) {
            py::list values;
            for (const auto& p : press.points) values.append(py::cast(p).attr(name.c_str()));
            return py::array(values);
          },
          py::arg("name"),
          "One TissuePressPoint field of every point as a numpy array, e.g. column(\"e_z\").")
      .def("__repr__", [](const T& press) {
        return fmt::format("TissuePress({} points, all converged: {})", press.points.size(),
                           press.all_converged());
      });
}

void bind_fit(py::module_& m) {
  namespace d = doc::modulus_fit;
  using C = fem::ContactAreaData;
  py::class_<C>(m, "ContactAreaData", d::ContactAreaData)
      .def_readonly("forces", &C::forces, "Forces F_k (N).")
      .def_readonly("areas", &C::areas, "Measured contact areas A_k (m²).");
  using S = fem::ModulusFitStatus;
  py::enum_<S>(m, "ModulusFitStatus", d::ModulusFitStatus)
      .value("kConverged", S::kConverged, d::ModulusFitStatus_kConverged)
      .value("kAtLimit", S::kAtLimit, d::ModulusFitStatus_kAtLimit)
      .value("kMaxEvaluations", S::kMaxEvaluations, d::ModulusFitStatus_kMaxEvaluations)
      .value("kModelFailed", S::kModelFailed, d::ModulusFitStatus_kModelFailed);
  m.def("to_string", py::overload_cast<S>(&fem::to_string), py::arg("status"), d::to_string);
  using R = fem::ModulusFitResult;
  py::class_<R>(m, "ModulusFitResult", d::ModulusFitResult)
      .def_readonly("status", &R::status, "The ModulusFitStatus: why the fit stopped.")
      .def_readonly("modulus", &R::modulus, d::ModulusFitResult_modulus)
      .def_readonly("rms_log_residual", &R::rms_log_residual, d::ModulusFitResult_rms_log_residual)
      .def_readonly("model_areas", &R::model_areas, d::ModulusFitResult_model_areas)
      .def_readonly("relative_residuals", &R::relative_residuals,
                    d::ModulusFitResult_relative_residuals)
      .def_readonly("max_relative_residual", &R::max_relative_residual,
                    d::ModulusFitResult_max_relative_residual)
      .def_readonly("within_goal", &R::within_goal, d::ModulusFitResult_within_goal)
      .def_readonly("evaluations", &R::evaluations, "Model evaluations (force sweeps) made.")
      .def_readonly("history", &R::history, d::ModulusFitResult_history)
      .def_readonly("message", &R::message, d::ModulusFitResult_message);
}

void bind_thumb_model(py::module_& m) {
  namespace d = doc::thumb;
  using T = fem::ThumbModel;
  py::class_<T>(m, "ThumbModel", d::ThumbModel)
      .def_readonly("mesh", &T::mesh, d::ThumbModel_mesh)
      .def_readonly("tet_layer", &T::tet_layer, d::ThumbModel_tet_layer)
      .def_readonly("pad_point", &T::pad_point, d::ThumbModel_pad_point)
      .def_readonly("pad_normal", &T::pad_normal, d::ThumbModel_pad_normal)
      .def_readonly("nail_normal", &T::nail_normal, d::ThumbModel_nail_normal)
      .def_readonly("pad_radius_along", &T::pad_radius_along, d::ThumbModel_pad_radius_along)
      .def_readonly("pad_radius_across", &T::pad_radius_across, d::ThumbModel_pad_radius_across)
      .def("__repr__", [](const T& t) {
        return fmt::format("ThumbModel({} nodes, {} tets, {} fixed)", t.mesh.num_nodes(),
                           t.mesh.num_tets(), t.mesh.fixed_nodes().size());
      });
}

// A (K, 4) array of segments (u0, v0, u1, v1), m.
py::array_t<double> segment_array(const std::vector<SectionSegment>& segments) {
  py::array_t<double> a({static_cast<py::ssize_t>(segments.size()), py::ssize_t{4}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < segments.size(); ++i) {
    for (py::ssize_t c = 0; c < 4; ++c) v(static_cast<py::ssize_t>(i), c) = segments[i][c];
  }
  return a;
}

void bind_thumb_study(py::module_& m) {
  namespace d = doc::thumb_study;
  m.attr("kThumbFitLow") = kThumbFitLow;
  m.attr("kThumbFitHigh") = kThumbFitHigh;
  py::class_<ThumbSkin>(m, "ThumbSkin", d::ThumbSkin)
      .def(kwargs_init<ThumbSkin>("ThumbSkin"))
      .def_readwrite("material", &ThumbSkin::material, "The skin's fem.ElasticMaterial.")
      .def_readwrite("thickness", &ThumbSkin::thickness, "Skin thickness (m), > 0.")
      .def("__repr__", [](const ThumbSkin& s) {
        return fmt::format("ThumbSkin(E={:g} Pa, nu={:g}, thickness={:g} m)",
                           s.material.youngs_modulus, s.material.poissons_ratio, s.thickness);
      });
  using O = ThumbStudyOptions;
  py::class_<O>(m, "ThumbStudyOptions", d::ThumbStudyOptions)
      .def(kwargs_init<O>("ThumbStudyOptions"))
      .def_readwrite("level", &O::level, d::ThumbStudyOptions_level)
      .def_readwrite("forces", &O::forces, d::ThumbStudyOptions_forces)
      .def_readwrite("youngs_modulus", &O::youngs_modulus, d::ThumbStudyOptions_youngs_modulus)
      .def_readwrite("poissons_ratio", &O::poissons_ratio, d::ThumbStudyOptions_poissons_ratio)
      .def_readwrite("element", &O::element, "The fem.ElementKind (kAuto: ANP since ν > 0.45).")
      .def_readwrite("skin", &O::skin, (std::string("A ThumbSkin or None. ") +
                                        d::ThumbStudyOptions_skin).c_str())
      .def_readwrite("keep_solutions", &O::keep_solutions, d::ThumbStudyOptions_keep_solutions)
      .def("__repr__", [](const O& o) {
        return fmt::format(
            "ThumbStudyOptions(level={}, forces=[{}], youngs_modulus={:g}, poissons_ratio={:g}, "
            "element={}, skin={}, keep_solutions={})",
            o.level, fmt::join(o.forces, ", "), o.youngs_modulus, o.poissons_ratio,
            fem::to_string(o.element), o.skin ? "ThumbSkin" : "None",
            o.keep_solutions ? "True" : "False");
      });

  using E = ThumbExperiment;
  py::class_<E>(m, "ThumbExperiment", d::ThumbExperiment)
      .def_readonly("thumb", &E::thumb, "The ThumbModel pressed.")
      .def_readonly("options", &E::options, d::ThumbExperiment_options)
      .def_readonly("press", &E::press, "The TissuePress: one TissuePressPoint per force.")
      .def_readonly("fit_attempted", &E::fit_attempted, d::ThumbExperiment_fit_attempted)
      .def_readonly("fit_note", &E::fit_note, d::ThumbExperiment_fit_note)
      .def_readonly("fit_data", &E::fit_data, "The ContactAreaData fitted (thumb_fit_data).")
      .def_readonly("fit", &E::fit, "The ModulusFitResult (meaningful when fit_data has points).")
      .def_readonly("skin", &E::skin, d::ThumbExperiment_skin)
      .def_readonly("seconds", &E::seconds, "Wall time of the run (s).")
      .def("__repr__", [](const E& e) {
        return fmt::format("ThumbExperiment({} nodes, {} forces, all converged: {}, E = {:g} Pa)",
                           e.thumb.mesh.num_nodes(), e.press.points.size(),
                           e.press.all_converged(), e.options.material.youngs_modulus);
      });

  m.def("thumb_fit_data", &thumb_fit_data, py::arg("data"), d::thumb_fit_data);
  m.def(
      "run_thumb_experiment",
      [](const ThumbStudyOptions& options, const io::HumanFingerpadData* data,
         const py::object& progress) {
        // copies: the Python objects may change while the GIL is released
        const ThumbStudyOptions o = options;
        std::optional<io::HumanFingerpadData> data_copy;
        if (data != nullptr) data_copy = *data;
        std::optional<LineCallbackBuffer> buffer;
        std::optional<std::ostream> stream;
        if (!progress.is_none()) {
          buffer.emplace(progress);
          stream.emplace(&*buffer);
        }
        std::optional<ThumbExperiment> e;
        {
          py::gil_scoped_release release;
          e.emplace(run_thumb_experiment(o, data_copy ? &*data_copy : nullptr,
                                         stream ? &*stream : nullptr));
          if (buffer) buffer->finish();
        }
        if (buffer && buffer->error) std::rethrow_exception(buffer->error);
        return std::move(*e);
      },
      py::arg("options") = ThumbStudyOptions{}, py::arg("data") = py::none(),
      py::arg("progress") = py::none(),
      (std::string(d::run_thumb_experiment) +
       "\ndata: None or a HumanFingerpadData (read_human_fingerpad). progress: None (no output) "
       "or a callable taking each progress line (str, no newline; called with the GIL). "
       "Releases the GIL.")
          .c_str());
  m.def(
      "thumb_profile_point",
      [](const fem::TissuePress& press) -> std::optional<std::size_t> {
        const std::size_t k = thumb_profile_point(press);
        if (k == std::string::npos) return std::nullopt;
        return k;
      },
      py::arg("press"),
      (std::string(d::thumb_profile_point) + "\nNone in place of std::string::npos.").c_str());
  using X = ThumbCrossSection;
  py::class_<X>(m, "ThumbCrossSection", d::ThumbCrossSection)
      .def_property_readonly(
          "rest", [](const X& x) { return segment_array(x.rest); },
          (std::string(d::ThumbCrossSection_rest) + "; (K, 4) rows (u0, v0, u1, v1).").c_str())
      .def_property_readonly(
          "deformed", [](const X& x) { return segment_array(x.deformed); },
          (std::string(d::ThumbCrossSection_deformed) + "; (K, 4) rows (u0, v0, u1, v1).")
              .c_str())
      .def_property_readonly(
          "bone", [](const X& x) { return segment_array(x.bone); },
          (std::string(d::ThumbCrossSection_bone) + "; (K, 4) rows (u0, v0, u1, v1).").c_str());
  m.def("thumb_cross_section", &thumb_cross_section, py::arg("experiment"), py::arg("k"),
        d::thumb_cross_section);
}

}  // namespace

void bind_thumb(py::module_& m) {
  bind_human_data(m);
  bind_press(m);
  bind_fit(m);
  bind_thumb_model(m);
  bind_thumb_study(m);
}

}  // namespace softgrasp::python
