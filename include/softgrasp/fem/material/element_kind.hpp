#pragma once
/// @file
/// Element technology of the FEM solves: plain linear tets, which lock as ν → 0.5 (REFERENCES §4:
/// the Hertz contact radius 6–10 % low at ν = 0.49, 26–44 % at 0.499), or the averaged nodal
/// pressure tet (Bonet & Burton 1998), which keeps the linear nodes (and so the paper's per-node
/// contact) and removes the locking (docs/fem.md, "Locking-free elements").

#include <string>

namespace softgrasp::fem {

/// Which element formulation a solve uses.
enum class ElementKind {
  /// kAveragedNodalPressure when ν > kLockingPoissonsRatio, else kLinearTet.
  kAuto,
  /// Plain P1 tets: every energy term per element.
  kLinearTet,
  /// Averaged nodal pressure (ANP): the λ (volumetric) term of the energy is evaluated on the
  /// nodal volume ratio J̄_a = v_a / V_a (v_a, V_a a quarter of the deformed and rest volumes of
  /// the tets around node a) instead of each tet's J, so there is one volume constraint per node
  /// (not ≈ 5 per node) as ν → 0.5; the shear terms stay per tet.
  kAveragedNodalPressure,
};

/// Above this Poisson's ratio linear tets lock visibly and kAuto picks the ANP element.
inline constexpr double kLockingPoissonsRatio = 0.45;

/// "auto", "linear-tet", "anp".
const char* to_string(ElementKind kind);

/// Parses "auto", "linear-tet" or "anp".
/// @param where the field named in the message, e.g. "--element".
/// @throws InvalidInput "<where>: must be auto, linear-tet or anp, got \"...\"".
ElementKind parse_element_kind(const std::string& text, const std::string& where = "element");

/// The concrete element of `kind` for Poisson's ratio ν: kAuto becomes kAveragedNodalPressure
/// when ν > kLockingPoissonsRatio, else kLinearTet; the others are returned unchanged.
ElementKind resolve_element_kind(ElementKind kind, double poissons_ratio);

/// A one-line warning when `kind` (resolved) is kLinearTet and ν > kLockingPoissonsRatio (the
/// tets lock: contact radius too small, pressure too high); empty otherwise.
std::string locking_warning(ElementKind kind, double poissons_ratio);

}  // namespace softgrasp::fem
