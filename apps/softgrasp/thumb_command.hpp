#pragma once
/// @file
/// `softgrasp thumb`: the parametric human thumb (fem/tissue/thumb.hpp) pressed by a rigid plane at
/// 0–10 N with the locking-free neo-Hookean element (fem/tissue/tissue_press.hpp), optionally after
/// fitting the tissue modulus to measured contact areas (fem/tissue/modulus_fit.hpp), with .vtu/.pvd,
/// SVG pictures and a JSON summary (docs/cli.md). The numbers come from
/// studies::run_thumb_experiment and the human data from io::read_human_fingerpad; this command
/// parses the options, draws the pictures and writes the files.

#include <iosfwd>
#include <string>

#include "softgrasp/io/human_fingerpad_file.hpp"
#include "softgrasp/studies/thumb_study.hpp"

namespace CLI {
class App;
}

namespace softgrasp::cli {

// The data file is softgrasp_io's (io/human_fingerpad_file.hpp), the experiment
// softgrasp_studies' (studies/thumb_study.hpp); the command parses, calls and prints.
using io::HumanFingerpadData;
using io::read_human_fingerpad;
using studies::run_thumb_experiment;
using studies::ThumbExperiment;
using studies::ThumbSkin;
using studies::ThumbStudyOptions;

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

CLI::App* add_thumb_subcommand(CLI::App& app, ThumbArgs& args);

/// Runs the command. Returns kExitOk, or kExitNotConverged (3) when a press did not converge
/// (the outputs are still written; the summary names the status and residual of each force).
/// @throws InvalidInput (exit 2) naming the option and value, before anything is written.
int run_thumb(const ThumbArgs& args, std::ostream& out, std::ostream& err);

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
