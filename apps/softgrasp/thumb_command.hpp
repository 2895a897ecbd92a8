#pragma once
/// @file
/// `softgrasp thumb`: the parametric human thumb (fem/tissue/thumb.hpp) pressed by a rigid plane at
/// 0–10 N with the locking-free neo-Hookean element (fem/tissue/tissue_press.hpp), optionally after
/// fitting the tissue modulus to measured contact areas (fem/tissue/modulus_fit.hpp), with .vtu/.pvd,
/// SVG pictures and a JSON summary (docs/cli.md), and the reader of the human fingerpad data
/// file (data/human_fingerpad.json).

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "softgrasp/fem/tissue/modulus_fit.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"
#include "softgrasp/fem/tissue/tissue_press.hpp"

namespace CLI {
class App;
}

namespace softgrasp::cli {

/// One measured value of the human data file, with its provenance.
struct HumanDataPoint {
  double force = 0.0;  ///< N
  double value = 0.0;  ///< contact area (m²) or displacement (m)
  std::string series;  ///< points of one series have increasing forces
  std::string source;  ///< a key of the file's "sources"
  std::string where;   ///< table / figure / page
  std::string finger;
  bool flat_plate = true;
  std::string read;  ///< "table", "text" or "digitised from figure N"
};

/// The human fingerpad data file (format "softgrasp-human-fingerpad-1", docs/fem.md).
struct HumanFingerpadData {
  std::vector<HumanDataPoint> contact_area;        ///< value = area (m²)
  std::vector<HumanDataPoint> force_displacement;  ///< value = displacement (m)
  std::map<std::string, std::string> sources;      ///< key → "authors (year), journal"
  std::vector<std::string> not_found;              ///< what could not be found
};

/// Reads and validates the file: its format tag, units {N, m^2, m}, every source with authors,
/// year and journal, every point with finite force > 0 and value > 0, a known source, a
/// non-empty where and finger, a boolean flat_plate, read ∈ {table, text, digitised from figure
/// N}, and strictly increasing forces within each series.
/// @throws InvalidInput "FILE:/pointer: what (value)" on the first violation.
HumanFingerpadData read_human_fingerpad(const std::string& path);

/// The raw option strings of `softgrasp thumb`.
struct ThumbArgs {
  std::string level;
  std::string forces;
  std::string modulus;
  std::string nu;
  std::string element;
  std::string out;
  std::string fit;
  std::string skin_modulus;    ///< --skin-modulus E (Pa)
  std::string skin_nu;         ///< --skin-nu NU (default: --nu)
  std::string skin_thickness;  ///< --skin-thickness T (m)
  bool quiet = false;
};

/// A skin layer over the thumb's subcutaneous tissue: the tets whose centroid is within
/// `thickness` (m, > 0) of the outer surface (fem::ParametricThumbOptions::skin_thickness) are
/// made of `material`.
struct ThumbSkin {
  fem::ElasticMaterial material{1e6, 0.49};
  double thickness = 1.5e-3;
};

CLI::App* add_thumb_subcommand(CLI::App& app, ThumbArgs& args);

/// Runs the command. Returns kExitOk, or kExitNotConverged (3) when a press did not converge
/// (the outputs are still written; the summary names the status and residual of each force).
/// @throws InvalidInput (exit 2) naming the option and value, before anything is written.
int run_thumb(const ThumbArgs& args, std::ostream& out, std::ostream& err);

/// What the thumb command and the reproduction report share: a thumb pressed at `forces`,
/// optionally after a modulus fit to the contact-area points of `data` in [0.25, 5] N.
struct ThumbExperiment {
  explicit ThumbExperiment(fem::ThumbModel model) : thumb(std::move(model)) {}
  fem::ThumbModel thumb;
  fem::TissuePressOptions options;  ///< the press options used (modulus: the fitted one if fit)
  fem::TissuePress press;
  bool fit_attempted = false;  ///< data given
  std::string fit_note;        ///< why no fit, or the fit's message
  fem::ContactAreaData fit_data;
  fem::ModulusFitResult fit;
  std::optional<ThumbSkin> skin;  ///< the skin layer used (unset: one tissue)
  double seconds = 0.0;
};

/// Builds the level-`level` parametric thumb and runs the experiment (progress lines on `err`
/// unless null). With `skin`, the thumb gets a skin layer of that thickness and material over
/// the tissue (modulus, nu); a fit then fits the subcutaneous modulus with the skin held.
/// @throws InvalidInput as fem::make_parametric_thumb and fem::press_tissue (e.g. a skin so thin
///   that no tet is in it: "tissue press: skin: the mesh has no skin layer ...").
ThumbExperiment run_thumb_experiment(int level, const std::vector<double>& forces,
                                     double modulus, double nu, fem::ElementKind element,
                                     const HumanFingerpadData* data, bool keep_solutions,
                                     std::ostream* err,
                                     const std::optional<ThumbSkin>& skin = std::nullopt);

/// The pictures of an experiment (SVG texts): cross-section (Fig. 7 view), contact area vs
/// load, force vs displacement, e_z vs load, pressure profile vs the fits.
struct ThumbPictures {
  std::string cross_section;
  std::string contact_area;
  std::string force_displacement;
  std::string e_z;
  std::string pressure_profile;
};
ThumbPictures render_thumb_pictures(const ThumbExperiment& e, const HumanFingerpadData* data);

/// The JSON summary text of an experiment.
std::string thumb_summary_json(const ThumbExperiment& e, const HumanFingerpadData* data);

}  // namespace softgrasp::cli
