#include "softgrasp/object/friction_table.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::object {

namespace {

std::pair<std::string, std::string> key(const std::string& a, const std::string& b) {
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

}  // namespace

FrictionTable FrictionTable::graspit_defaults() {
  FrictionTable t;
  t.set("glass", "glass", 0.2);
  t.set("metal", "metal", 0.2);
  t.set("plastic", "plastic", 0.3);
  t.set("wood", "wood", 0.4);
  t.set("rubber", "rubber", 2.0);
  t.set("rubber", "glass", 1.0);
  t.set("rubber", "metal", 1.0);
  t.set("rubber", "plastic", 1.0);
  t.set("rubber", "wood", 1.0);
  t.set("rubber", "stone", 1.5);
  t.set("stone", "stone", 0.7);
  return t;
}

std::vector<std::string> FrictionTable::materials() const {
  std::set<std::string> names;
  for (const auto& [pair, mu] : table_) {
    names.insert(pair.first);
    names.insert(pair.second);
  }
  return {names.begin(), names.end()};
}

double FrictionTable::coefficient(const std::string& a, const std::string& b) const {
  const auto known = materials();
  for (const auto* name : {&a, &b}) {
    if (!std::binary_search(known.begin(), known.end(), *name)) {
      throw InvalidInput(fmt::format("friction table: unknown material '{}'; known materials: {}",
                                     *name, fmt::join(known, ", ")));
    }
  }
  const auto it = table_.find(key(a, b));
  if (it == table_.end()) {
    std::vector<std::string> partners;
    for (const auto& [pair, mu] : table_) {
      if (pair.first == a)
        partners.push_back(pair.second);
      else if (pair.second == a)
        partners.push_back(pair.first);
    }
    throw InvalidInput(fmt::format(
        "friction table: no coefficient for the pair ({}, {}); '{}' has entries with: {}; known "
        "materials: {}; add the pair to the table",
        a, b, a, fmt::join(partners, ", "), fmt::join(known, ", ")));
  }
  return it->second;
}

void FrictionTable::set(const std::string& a, const std::string& b, double mu) {
  if (a.empty() || b.empty()) {
    throw InvalidInput(
        fmt::format("friction table: material names must not be empty, got ('{}', '{}')", a, b));
  }
  if (!std::isfinite(mu) || mu < 0.0) {
    throw InvalidInput(fmt::format(
        "friction table: coefficient ({}, {}): must be finite and >= 0, got {}", a, b, mu));
  }
  table_[key(a, b)] = mu;
}

}  // namespace softgrasp::object
