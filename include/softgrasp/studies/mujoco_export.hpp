#pragma once
/// @file
/// MuJoCo export of a force sweep: the torsional friction coefficient μ_t = τ_max / f_n (m) at a
/// chosen normal force, interpolated along the sweep, and the `condim="4"` geom snippet.

#include <string>
#include <vector>

namespace softgrasp::studies {

/// MuJoCo's default rolling friction, the third friction value of the snippet.
inline constexpr double kMujocoRolling = 1e-4;

/// μ_t (m) at normal force f (N): the sample's value when f is one of `forces`, else linear
/// interpolation between the first pair of consecutive forces that brackets f.
/// `forces` (N) and `torsional_friction` (m) are the sweep's, in the same order.
/// @throws InvalidInput if the sizes differ or no consecutive pair brackets f.
double interpolate_torsional_friction(const std::vector<double>& forces,
                                      const std::vector<double>& torsional_friction, double f);

/// `<geom condim="4" friction="μ μ_t 0.0001"/>` (6 significant digits).
std::string mujoco_snippet(double mu, double torsional_friction);

}  // namespace softgrasp::studies
