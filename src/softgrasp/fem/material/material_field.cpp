#include "softgrasp/fem/material/material_field.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

MaterialField uniform_material_field(const TetMesh& mesh, const ElasticMaterial& material) {
  MaterialField field;
  field.materials.push_back(material);
  field.tet_material.assign(static_cast<std::size_t>(mesh.num_tets()), 0);
  return field;
}

void validate(const MaterialField& field, const TetMesh& mesh, const std::string& where) {
  if (field.materials.empty()) {
    throw InvalidInput(
        fmt::format("{}/materials: must hold at least one material, got none", where));
  }
  for (std::size_t k = 0; k < field.materials.size(); ++k) {
    validate(field.materials[k], fmt::format("{}/materials/{}", where, k));
  }
  if (field.tet_material.size() != static_cast<std::size_t>(mesh.num_tets())) {
    throw InvalidInput(fmt::format("{}/tet_material: must have one entry per tet ({}), got {}",
                                   where, mesh.num_tets(), field.tet_material.size()));
  }
  const auto count = static_cast<int>(field.materials.size());
  for (std::size_t t = 0; t < field.tet_material.size(); ++t) {
    const int k = field.tet_material[t];
    if (k < 0 || k >= count) {
      throw InvalidInput(
          fmt::format("{}/tet_material/{}: must be in [0, {}), got {}", where, t, count, k));
    }
  }
}

namespace {

// max over the materials used by some tet of f(material)
template <typename Value>
double max_over_used(const MaterialField& field, Value value) {
  std::vector<char> used(field.materials.size(), 0);
  for (int k : field.tet_material) used[static_cast<std::size_t>(k)] = 1;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < field.materials.size(); ++k) {
    if (used[k]) best = std::max(best, value(field.materials[k]));
  }
  // a mesh without tets: the first material stands for the field
  return used.empty() || best == -std::numeric_limits<double>::infinity()
             ? value(field.materials.front())
             : best;
}

}  // namespace

double max_poissons_ratio(const MaterialField& field) {
  return max_over_used(field, [](const ElasticMaterial& m) { return m.poissons_ratio; });
}

double max_shear_modulus(const MaterialField& field) {
  return max_over_used(field, [](const ElasticMaterial& m) { return m.shear_modulus(); });
}

}  // namespace softgrasp::fem
