#include "softgrasp/studies/paper_reproduction.hpp"

#include <algorithm>
#include <cstddef>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::studies {
namespace {

// Paper Table I (grasp quality, no normalisation stated), flat / intermediate / round.
constexpr double kPaperTable1[] = {0.893, 0.828, 0.778};

}  // namespace

double paper_table1_value(fem::PadLocation location) {
  return kPaperTable1[static_cast<int>(location)];
}

bool is_sweep_force(const grasp::PaperExperimentResult& r, double force) {
  const auto& f = r.options.forces;
  return std::find(f.begin(), f.end(), force) != f.end();
}

std::vector<Table1Row> compute_table1(const grasp::PaperExperimentResult& r) {
  std::vector<Table1Row> rows;
  std::optional<double> flat_l1;
  std::optional<double> flat_linf;
  const double table_force = r.options.table_force;
  for (const auto& loc : r.locations) {
    const int k = loc.index_of(table_force);
    if (k < 0) {
      throw InvalidInput(fmt::format("compute_table1: location {} has no point at the Table I "
                                     "force {} N",
                                     fem::to_string(loc.location), table_force));
    }
    const auto& p = loc.points[static_cast<std::size_t>(k)];
    Table1Row row;
    row.location = loc.location;
    row.normal_force = table_force;
    row.status = p.status;
    row.quality = loc.qualities[static_cast<std::size_t>(k)].finite_area;
    row.paper_value = paper_table1_value(loc.location);
    row.paper_ratio_to_flat = row.paper_value / kPaperTable1[0];
    if (loc.location == fem::PadLocation::kFlat) {
      flat_l1 = row.quality.epsilon_l1;
      flat_linf = row.quality.epsilon_linf;
    }
    rows.push_back(row);
  }
  for (Table1Row& row : rows) {
    if (flat_l1 && *flat_l1 > 0.0 && row.quality.epsilon_l1) {
      row.epsilon_l1_ratio_to_flat = *row.quality.epsilon_l1 / *flat_l1;
    }
    if (flat_linf && *flat_linf > 0.0 && row.quality.epsilon_linf) {
      row.epsilon_linf_ratio_to_flat = *row.quality.epsilon_linf / *flat_linf;
    }
  }
  return rows;
}

std::optional<Table1Trend> compute_table1_trend(const std::vector<Table1Row>& rows,
                                                GwsType space) {
  if (rows.size() != 3) return std::nullopt;
  const auto eps = [space](const Table1Row& row) {
    return space == GwsType::kLinf ? row.quality.epsilon_linf : row.quality.epsilon_l1;
  };
  for (const Table1Row& row : rows) {
    if (!eps(row)) return std::nullopt;
  }
  Table1Trend t;
  t.first = *eps(rows[0]);
  t.second = *eps(rows[1]);
  t.third = *eps(rows[2]);
  t.decreasing = t.first > t.second && t.second > t.third;
  return t;
}

std::optional<Fig5Trend> compute_fig5_trend(const grasp::PaperExperimentResult& r,
                                            GwsType space) {
  const grasp::LocationResult* flat = nullptr;
  for (const auto& l : r.locations) {
    if (l.location == fem::PadLocation::kFlat) {
      flat = &l;
      break;
    }
  }
  if (flat == nullptr) return std::nullopt;
  Fig5Trend t;
  for (std::size_t k = 0; k < flat->points.size(); ++k) {
    const auto& q = flat->qualities[k].finite_area;
    const std::optional<double>& eps = space == GwsType::kLinf ? q.epsilon_linf : q.epsilon_l1;
    if (is_sweep_force(r, flat->points[k].normal_force) && eps) {
      t.curve.emplace_back(flat->points[k].normal_force, *eps);
    }
  }
  if (t.curve.size() < 3) return std::nullopt;
  t.mid = t.curve.size() / 2;
  t.first_half_gain = t.curve[t.mid].second - t.curve.front().second;
  t.second_half_gain = t.curve.back().second - t.curve[t.mid].second;
  t.rising = t.curve.back().second > t.curve.front().second;
  t.levelling_off = t.second_half_gain < t.first_half_gain;
  return t;
}

}  // namespace softgrasp::studies
