#pragma once
/// @file
/// Grasp wrench spaces (paper §IV-A, eq. 4; conventions of REFERENCES §1) and their quality:
/// epsilon (the largest ball about the origin inside the space: the worst-case disturbance the
/// grasp resists with unit normal forces) and volume.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "softgrasp/core/types.hpp"
#include "softgrasp/geometry/polytope_depth.hpp"

namespace softgrasp {

enum class GwsType {
  /// conv(∪ W_i): the normal forces sum to 1 (Ferrari–Canny's L1 space).
  kL1,
  /// W_1' ⊕ … ⊕ W_n', W_i' = conv({0} ∪ W_i): each normal force in [0, 1] (L∞).
  kLinf,
};
std::string_view gws_type_name(GwsType type);  ///< "l1" or "linf"

/// A grasp wrench space given by its contacts' wrench sets (each #W_i by 6, unit normal
/// force). Validated on construction: at least one contact, each set non-empty and finite.
class GraspWrenchSpace {
 public:
  GraspWrenchSpace(std::vector<WrenchMatrix> contact_sets, GwsType type);

  GwsType type() const { return type_; }
  const std::vector<WrenchMatrix>& contact_sets() const { return sets_; }
  /// Support function h(u) = max over the space of u·w; writes a maximiser into `point`.
  /// For L∞ it is Σ_i max(0, max_j u·w_ij): the Minkowski sum is never enumerated.
  double support(const Vec6& u, Vec6& point) const;
  /// Dimension of the space (affine dimension; 6 when it has an interior).
  int dimension() const { return dimension_; }
  /// For a space without interior: a unit direction normal to its span in which it does not
  /// reach past the origin (zero when dimension() == 6).
  const Vec6& span_normal() const { return span_normal_; }
  /// Number of generating points brute force would hull: Σ|W_i| (L1) or Π(|W_i|+1) (L∞),
  /// saturated at INT64_MAX.
  std::int64_t generating_point_count() const;
  /// The generating points themselves (brute force). Throws InvalidInput above max_points.
  WrenchMatrix enumerate_generating_points(std::int64_t max_points) const;

 private:
  std::vector<WrenchMatrix> sets_;
  GwsType type_;
  int dimension_ = 0;
  Vec6 span_normal_ = Vec6::Zero();
};

enum class QualityStatus {
  kExact,       ///< converged to tolerance
  kBracketed,   ///< stopped early; the true value is in [value, upper_bound]
  kFailed,      ///< the hull computation failed (see reason)
};
std::string_view quality_status_name(QualityStatus status);

struct EpsilonResult {
  QualityStatus status = QualityStatus::kExact;
  /// Distance from the origin to the boundary of the GWS (0 when not force closure).
  double epsilon = 0.0;
  /// Certified upper bound (= epsilon up to the tolerance when kExact).
  double upper_bound = 0.0;
  /// Unit wrench direction u* of least support (h(u*) = epsilon): the weakest direction.
  Vec6 worst_direction = Vec6::Zero();
  bool force_closure = false;
  /// Why the grasp is not force closure, or why the value is not exact; empty otherwise.
  std::string reason;
  int iterations = 0;
};

/// Exact epsilon through the support function (the expanding-polytope iteration of
/// geometry/polytope_depth.hpp); never enumerates the Minkowski sum.
EpsilonResult compute_epsilon(const GraspWrenchSpace& gws, const DepthOptions& options = {});

/// Epsilon from a Qhull hull of all generating points: the baseline for tests and benchmarks.
/// Throws InvalidInput when the point count exceeds max_points.
EpsilonResult compute_epsilon_brute_force(const GraspWrenchSpace& gws,
                                          std::int64_t max_points = 2'000'000);

struct VolumeOptions {
  /// Largest point set handed to one Qhull run; above it the L∞ volume is reported as
  /// intractable (null with the reason) instead of running for minutes.
  std::int64_t max_hull_points = 1000;
};

struct VolumeResult {
  /// 6-D volume (in the units of [f; τ/ρ]); nullopt when not computed (see reason).
  std::optional<double> volume;
  std::string reason;
  /// Points in the largest Qhull run.
  std::int64_t hull_points = 0;
};

/// Exact volume. L1: one Qhull run over the union. L∞: the Minkowski sum is pruned to hull
/// vertices contact by contact (vert(A ⊕ B) ⊆ vert(A) ⊕ vert(B)), each stage hulled in its
/// affine span. 0 (with the reason) for a space without interior.
VolumeResult compute_volume(const GraspWrenchSpace& gws, const VolumeOptions& options = {});

/// Volume from one Qhull run over all generating points: the baseline.
VolumeResult compute_volume_brute_force(const GraspWrenchSpace& gws,
                                        std::int64_t max_points = 2'000'000);

}  // namespace softgrasp
