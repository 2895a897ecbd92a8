#include "softgrasp/fem/material/element_kind.hpp"

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

const char* to_string(ElementKind kind) {
  switch (kind) {
    case ElementKind::kAuto:
      return "auto";
    case ElementKind::kLinearTet:
      return "linear-tet";
    case ElementKind::kAveragedNodalPressure:
      return "anp";
  }
  return "unknown";
}

ElementKind parse_element_kind(const std::string& text, const std::string& where) {
  for (ElementKind kind :
       {ElementKind::kAuto, ElementKind::kLinearTet, ElementKind::kAveragedNodalPressure}) {
    if (text == to_string(kind)) return kind;
  }
  throw InvalidInput(fmt::format(
      "{}: must be auto, linear-tet or anp (averaged nodal pressure), got \"{}\"", where, text));
}

ElementKind resolve_element_kind(ElementKind kind, double poissons_ratio) {
  if (kind != ElementKind::kAuto) return kind;
  return poissons_ratio > kLockingPoissonsRatio ? ElementKind::kAveragedNodalPressure
                                                : ElementKind::kLinearTet;
}

std::string locking_warning(ElementKind kind, double poissons_ratio) {
  if (resolve_element_kind(kind, poissons_ratio) != ElementKind::kLinearTet ||
      !(poissons_ratio > kLockingPoissonsRatio)) {
    return {};
  }
  return fmt::format(
      "linear tets lock at nu = {} > {} (contact radius 6-10 % low at nu = 0.49, 26-44 % at "
      "0.499; pressure too high); use the anp element",
      poissons_ratio, kLockingPoissonsRatio);
}

}  // namespace softgrasp::fem
