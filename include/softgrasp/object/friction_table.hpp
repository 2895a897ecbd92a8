#pragma once
/// @file
/// Static (Coulomb) friction coefficients between named materials, symmetric in the pair.

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace softgrasp::object {

/// A symmetric table μ(a, b) = μ(b, a) of static friction coefficients.
class FrictionTable {
 public:
  /// An empty table.
  FrictionTable() = default;

  /// GraspIt!'s static table (REFERENCES §5): glass–glass 0.2, metal–metal 0.2, plastic–plastic
  /// 0.3, wood–wood 0.4, rubber–rubber 2.0, rubber with glass / metal / plastic / wood 1.0,
  /// rubber–stone 1.5, stone–stone 0.7. Other pairs are absent (set them to use them).
  static FrictionTable graspit_defaults();

  /// μ between materials `a` and `b` (order does not matter).
  /// @throws InvalidInput naming the material and listing the known ones when either is
  /// unknown, or naming the pair and the pairs known for `a` when the pair has no entry.
  double coefficient(const std::string& a, const std::string& b) const;

  /// Sets μ(a, b) = μ(b, a) = mu, adding new material names.
  /// @param mu finite and ≥ 0. @throws InvalidInput on a bad mu or an empty name.
  void set(const std::string& a, const std::string& b, double mu);

  /// The known material names, sorted.
  std::vector<std::string> materials() const;

 private:
  std::map<std::pair<std::string, std::string>, double> table_;  // key: (min, max) name
};

}  // namespace softgrasp::object
