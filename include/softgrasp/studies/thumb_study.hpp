#pragma once
/// @file
/// The human thumb experiment (issue 7; what `softgrasp thumb` and the reproduction's "Human
/// thumb" section compute): the parametric thumb (fem/tissue/thumb.hpp) pressed by a rigid plane
/// along its pad normal with the locking-free neo-Hookean element (fem/tissue/tissue_press.hpp),
/// optionally after fitting the tissue modulus to measured contact areas in [0.25, 5] N
/// (fem/tissue/modulus_fit.hpp), and the thumb's cross-section across the pad (Fig. 7 view).

#include <array>
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/tissue/modulus_fit.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"
#include "softgrasp/fem/tissue/tissue_press.hpp"
#include "softgrasp/io/human_fingerpad_file.hpp"
#include "softgrasp/studies/study_input_error.hpp"

namespace softgrasp::studies {

/// Lower end (N) of the force range whose measured contact areas the modulus fit uses.
inline constexpr double kThumbFitLow = 0.25;
/// Upper end (N) of the fit's force range; also the largest force of the drawn pressure profile.
inline constexpr double kThumbFitHigh = 5.0;

/// A skin layer over the thumb's subcutaneous tissue: the tets whose centroid is within
/// `thickness` (m, > 0) of the outer surface (fem::ParametricThumbOptions::skin_thickness) are
/// made of `material`.
struct ThumbSkin {
  fem::ElasticMaterial material{1e6, 0.49};
  double thickness = 1.5e-3;
};

/// Inputs of the thumb experiment (SI units); the defaults are `softgrasp thumb`'s.
struct ThumbStudyOptions {
  int level = 0;  ///< parametric thumb mesh level 0 (coarse) … 2
  /// Press forces (N), at least one, each > 0 and finite.
  std::vector<double> forces = {0.25, 0.5, 1.0, 2.0, 3.5, 5.0, 7.5, 10.0};
  /// Tissue E (Pa), > 0; with data, the fitted E replaces it (the fit searches its own bracket,
  /// fem::ModulusFitOptions, from 0.07–0.2 MPa).
  double youngs_modulus = 1e5;
  double poissons_ratio = 0.49;  ///< tissue ν in (−1, 0.5)
  fem::ElementKind element = fem::ElementKind::kAuto;
  /// A skin layer over the tissue (unset: one tissue); a fit then fits the subcutaneous
  /// modulus with the skin held.
  std::optional<ThumbSkin> skin;
  bool keep_solutions = true;  ///< keep each force's displacement field (pictures, VTU)
};

/// What the thumb command and the reproduction report share: a thumb pressed at `forces`,
/// optionally after a modulus fit to the contact-area points of the data in [0.25, 5] N.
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

/// Checks the options before any meshing or solve.
/// @throws StudyInputError "<field>: <what>, got <value>" naming "level", "forces",
///   "youngs_modulus", "poissons_ratio", "skin.material" or "skin.thickness".
void validate(const ThumbStudyOptions& options);

/// The contact-area points of `data` with forces in [kThumbFitLow, kThumbFitHigh] N, in file
/// order: what the modulus fit is fitted to.
fem::ContactAreaData thumb_fit_data(const io::HumanFingerpadData& data);

/// Builds the level-`options.level` parametric thumb and runs the experiment: with `data`, the
/// modulus fit to thumb_fit_data(data) first (no fit, said so in fit_note, when it has no point
/// in range), then the press at `options.forces`. Progress lines go to `progress` unless null.
/// Non-convergence is a status per force, never an exception.
/// @throws StudyInputError as validate, and "skin.thickness: T m puts no tet of the level-L thumb in the skin layer ..." for a skin so
///   thin that no tet centroid is in it.
ThumbExperiment run_thumb_experiment(const ThumbStudyOptions& options,
                                     const io::HumanFingerpadData* data = nullptr,
                                     std::ostream* progress = nullptr);

/// The converged press point whose pressure profile is shown: the largest converged force ≤
/// kThumbFitHigh with a profile, else the largest converged one with a profile; std::string::npos
/// when none.
std::size_t thumb_profile_point(const fem::TissuePress& press);

/// A segment (u0, v0, u1, v1) in the cross-section's 2-D coordinates (m).
using SectionSegment = std::array<double, 4>;

/// The thumb's cross-section across the pad (paper Fig. 7 view) at press point `k`: the plane
/// through the pad point whose normal s is e_x made orthogonal to the pad normal n cuts the
/// boundary triangles; a cut point x maps to (t·(x − p), −n·(x − p)) with t = n × s, so v grows
/// into the plane's pressing direction and the plane sits at v = the point's approach.
struct ThumbCrossSection {
  std::vector<SectionSegment> rest;      ///< the soft tissue's outline, undeformed
  std::vector<SectionSegment> deformed;  ///< the same outline, deformed at point k
  std::vector<SectionSegment> bone;      ///< the fixed (bone) surface, undeformed
};

/// The cross-section at press point `k`.
/// @throws InvalidInput unless k < e.press.solutions.size() (the solutions were kept) and point
///   k converged.
ThumbCrossSection thumb_cross_section(const ThumbExperiment& e, std::size_t k);

}  // namespace softgrasp::studies
