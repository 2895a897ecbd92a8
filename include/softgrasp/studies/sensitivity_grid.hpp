#pragma once
/// @file
/// The pre-registered sensitivity grid of the Table I comparison (issue 16): how far the knobs
/// the paper does not state move our grasp quality, and whether any setting reaches the paper's
/// values (0.893 / 0.828 / 0.778) or ratios (1 : 0.927 : 0.871) within a tolerance.
///
/// The grid is fixed in advance (the defaults below), never tuned toward the paper: every cell is
/// computed and reported. A setup is every knob but the pad location:
///  - the pad geometry: the built-in pad of the experiment, and further pads given as their FEM
///    patches (the report adds the GraspIt! DLR link tip, studies/link_tip_pad.hpp);
///  - contact model: soft finger (SFC at the COP with the FEM e_z) or finite area (§IV-C);
///  - μ ∈ {1, 2};
///  - the soft-finger ellipsoid linearisation: our 40-point set or GraspIt!'s 20-point set;
///  - contact offsets along each face axis (object y or z) of ±5, ±10, ±15 mm, both contacts
///    shifted together or in opposite senses, or none.
/// The torque scale is the experiment's (ρ = 43.3 mm for the 50 mm cube). The baseline, the
/// report's own setting, is the first pad, finite area, the first μ, the 40-point set and no
/// offset; a setup's "knobs moved" counts where it differs from the baseline. A match that needs two or more knobs
/// moved together is flagged: with enough knobs any target is reached, so it is no evidence.
///
/// The patches are FEM solves at the Table I force, reused for every setup: with a linear pad
/// the normal contact problem is frictionless and e_z = τ_max/(μ f_n) does not depend on μ
/// (tested), and an offset moves the patch rigidly on the face.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "softgrasp/contact/linearization.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/grasp/paper_experiment.hpp"

namespace softgrasp::studies {

/// The contact model of a grid setup.
enum class GridContactModel { kFiniteArea, kSoftFinger };
/// "finite_area", "soft_finger".
const char* to_string(GridContactModel model);

/// The face axis the contacts are offset along (object frame; the faces are x = ±L/2).
enum class OffsetAxis { kNone, kY, kZ };
/// "none", "y", "z".
const char* to_string(OffsetAxis axis);

/// Whether both contacts move by +d, or finger A by +d and finger B by −d.
enum class OffsetSense { kTogether, kOpposite };
/// "together", "opposite".
const char* to_string(OffsetSense sense);

/// One soft-finger ellipsoid linearisation of the grid.
struct EllipsoidSet {
  std::string name;  ///< e.g. "even40", "graspit20"
  EllipsoidPattern pattern = EllipsoidPattern::kEven;
  int points = 40;
};

/// The registered grid. Defaults are the registration of issue 16; change them only for a new,
/// separately reported grid.
struct SensitivityGridOptions {
  /// μ values, > 0; the first is the baseline's (the report's μ = 1).
  std::vector<double> friction_coefficients = {1.0, 2.0};
  /// Linearisations; the first is the baseline's.
  std::vector<EllipsoidSet> ellipsoid_sets = {{"even40", EllipsoidPattern::kEven, 40},
                                              {"graspit20", EllipsoidPattern::kGraspIt20, 20}};
  /// Offset magnitudes d (m), > 0; each is used with both signs on both axes in both senses.
  std::vector<double> offsets = {0.005, 0.010, 0.015};
  /// A value or ratio "matches" when |ours / paper − 1| ≤ tolerance, in (0, 1).
  double tolerance = 0.05;
  /// Largest Qhull point set of one L1 volume, ≥ 10.
  std::int64_t max_hull_points = 500;
  /// Worker threads for the cells (each cell is independent, so the result does not depend on
  /// it); 0 means std::thread::hardware_concurrency().
  int threads = 0;
};

/// One pad's FEM patch at one location, both contacts in the object frame O of
/// grasp/paper_experiment.hpp (finger A on the face x = +L/2 pushing along −x, B on x = −L/2).
struct GridPatch {
  fem::PadLocation location = fem::PadLocation::kFlat;
  double angle = 0.0;  ///< the site's normal tilt θ (rad), for the report
  fem::SolveStatus status = fem::SolveStatus::kMaxIterations;
  double e_z = 0.0;    ///< m; valid when converged
  double contact_radius = 0.0;  ///< √(area/π) (m), for the report
  int mesh_nodes = 0;           ///< of the FEM mesh, for the report
  Vec3 pressure_center_a = Vec3::Zero();
  PointMatrix boundary_a;  ///< #B by 3 (m), on the face x = +L/2
  Vec3 pressure_center_b = Vec3::Zero();
  PointMatrix boundary_b;  ///< on x = −L/2
  /// Why this location has no patch at all (e.g. a hand that does not reach it); empty when
  /// the patch exists (then `status` tells whether it converged).
  std::string missing;
};

/// A pad geometry of the grid: its patches, one per location, in the grid's location order.
struct GridPad {
  std::string name;         ///< short, e.g. "built-in", "graspit-link3"
  std::string description;  ///< one line for the report
  double normal_force = 0.0;  ///< f_n (N) of the patches
  bool mu_independent = true;  ///< false when the patches were solved with friction (neo-Hookean)
  /// Whether the offset knob applies: false for a pad placed by a hand configuration, which
  /// fixes where the contacts are (its rows have no offset).
  bool offsets = true;
  std::vector<GridPatch> patches;
};

/// The built-in pad's patches: the experiment's points at its Table I force.
/// @throws InvalidInput when a location has no point at the Table I force.
GridPad built_in_grid_pad(const grasp::PaperExperimentResult& r);

/// Every knob of a grid row but the location.
struct GridSetup {
  std::size_t pad = 0;  ///< index into the grid's pads
  GridContactModel model = GridContactModel::kFiniteArea;
  double friction_coefficient = 1.0;
  EllipsoidSet ellipsoid;
  OffsetAxis axis = OffsetAxis::kNone;
  double offset = 0.0;  ///< d (m), signed; 0 with kNone
  OffsetSense sense = OffsetSense::kTogether;
};

/// The quality of one setup at one location. `quality.volume_linf` stays nullopt: the L∞ volume
/// of two finite-area contacts is beyond the hull-point limit (see the report's Table I).
struct GridCell {
  fem::PadLocation location = fem::PadLocation::kFlat;
  grasp::GraspQualityValues quality;
  /// Every boundary vertex and COP of both contacts lies on its face (|y|, |z| ≤ L/2) after
  /// the offset; false flags a cell whose patch would hang over a cube edge.
  bool on_face = true;
  double paper_value = 0.0;  ///< the paper's Table I value of the location
  bool linf_matches_paper = false;  ///< ε L∞ within the tolerance of paper_value
  bool l1_matches_paper = false;    ///< ε L1 within the tolerance of paper_value
  /// ε / ε of the setup's flat cell (nullopt when either is missing or the flat one is ≤ 0).
  std::optional<double> linf_ratio_to_flat;
  std::optional<double> l1_ratio_to_flat;
  double paper_ratio_to_flat = 0.0;
};

/// One setup over the experiment's locations (in the experiment's order).
struct GridRow {
  GridSetup setup;
  int knobs_moved = 0;  ///< knobs that differ from the baseline (pad, model, μ, ellipsoid, offset)
  std::vector<GridCell> cells;
  /// Every cell's value within the tolerance of the paper's (L∞, L1).
  bool linf_values_match = false;
  bool l1_values_match = false;
  /// Every non-flat cell's ratio to flat within the tolerance of the paper's ratio (needs a
  /// flat location and at least one other).
  bool linf_ratios_match = false;
  bool l1_ratios_match = false;
  bool any_match() const {
    return linf_values_match || l1_values_match || linf_ratios_match || l1_ratios_match;
  }
};

/// The computed grid.
struct SensitivityGrid {
  SensitivityGridOptions options;
  double normal_force = 0.0;   ///< f_n (N), the Table I force of the experiment
  double torque_scale = 0.0;   ///< ρ (m)
  double cube_edge = 0.0;      ///< L (m)
  std::vector<GridPad> pads;   ///< as given
  std::vector<GridRow> rows;   ///< baseline first, then pad × model × μ × ellipsoid × offset
  double seconds = 0.0;        ///< wall time of the cells
  /// Cells (one location of one setup) whose ε L∞ / ε L1 matches the paper's value.
  int linf_cell_matches() const;
  int l1_cell_matches() const;
};

/// Computes every cell of the grid over `pads` (at least one; all with the same locations in
/// the same order and the same normal force). A location whose solve did not converge gives
/// cells with no values and the reason.
/// @param torque_scale ρ (m), > 0; @param cube_edge L (m), > 0.
/// @throws InvalidInput on invalid options or pads.
SensitivityGrid compute_sensitivity_grid(const std::vector<GridPad>& pads, double torque_scale,
                                         double cube_edge,
                                         const SensitivityGridOptions& options = {});

/// The grid of the built-in pad alone: compute_sensitivity_grid({built_in_grid_pad(r)}, …).
SensitivityGrid compute_sensitivity_grid(const grasp::PaperExperimentResult& r,
                                         const SensitivityGridOptions& options = {});

/// The quality of one setup at one location from a patch, without the grid: the contacts of
/// `patch` (both fingers) shifted by the setup's offset, evaluated in both spaces (the setup's
/// pad index is not used), the L1 volume only `with_volume`. Exposed for tests and single-cell
/// studies.
///
/// The grid computes no volume for a "together" offset: moving the whole grasp by t maps each
/// wrench [f; τ/ρ] to [f; (τ + t × f)/ρ], a shear of determinant 1, so the L1 volume is the
/// unshifted setup's (tested).
grasp::GraspQualityValues evaluate_grid_setup(const GridPatch& patch, const GridSetup& setup,
                                              double torque_scale,
                                              std::int64_t max_hull_points = 500,
                                              bool with_volume = true);

}  // namespace softgrasp::studies
