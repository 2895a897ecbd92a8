#include "softgrasp/io/human_fingerpad_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/json_fields.hpp"

namespace softgrasp::io {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& file, const std::string& pointer, const std::string& what) {
  throw InvalidInput(fmt::format("{}:{}: {}", file, pointer, what));
}

const json& member(const std::string& file, const json& j, const std::string& pointer,
                   const char* key) {
  if (!j.is_object() || !j.contains(key)) bad(file, pointer, fmt::format("missing \"{}\"", key));
  return j.at(key);
}

std::string text(const std::string& file, const json& j, const std::string& pointer,
                 const char* key) {
  const json& v = member(file, j, pointer, key);
  if (!v.is_string() || v.get<std::string>().empty()) {
    bad(file, pointer + "/" + key,
        fmt::format("must be a non-empty string, got {}", json_excerpt(v)));
  }
  return v.get<std::string>();
}

double positive(const std::string& file, const json& j, const std::string& pointer,
                const char* key) {
  const json& v = member(file, j, pointer, key);
  if (!v.is_number() || !(v.get<double>() > 0.0) || !std::isfinite(v.get<double>())) {
    bad(file, pointer + "/" + key,
        fmt::format("must be a finite number > 0, got {}", json_excerpt(v)));
  }
  return v.get<double>();
}

std::vector<HumanDataPoint> read_points(const std::string& file, const json& root,
                                        const char* list, const char* value_key,
                                        const std::map<std::string, std::string>& sources) {
  const std::string base = std::string("/") + list;
  const json& arr = member(file, root, "", list);
  if (!arr.is_array()) bad(file, base, "must be an array");
  std::vector<HumanDataPoint> points;
  std::map<std::string, double> last_force;  // per series
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const json& p = arr[i];
    const std::string at = fmt::format("{}/{}", base, i);
    HumanDataPoint q;
    q.force = positive(file, p, at, "force");
    q.value = positive(file, p, at, value_key);
    q.source = text(file, p, at, "source");
    if (sources.count(q.source) == 0) {
      bad(file, at + "/source", fmt::format("\"{}\" is not a key of /sources", q.source));
    }
    q.where = text(file, p, at, "where");
    q.finger = text(file, p, at, "finger");
    const json& flat = member(file, p, at, "flat_plate");
    if (!flat.is_boolean())
      bad(file, at + "/flat_plate", "must be true or false, got " + json_excerpt(flat));
    q.flat_plate = flat.get<bool>();
    q.read = text(file, p, at, "read");
    if (q.read != "table" && q.read != "text" && q.read.rfind("digitised from figure ", 0) != 0) {
      bad(file, at + "/read",
          fmt::format("must be \"table\", \"text\" or \"digitised from figure N\", got \"{}\"",
                      q.read));
    }
    q.series = p.contains("series") ? text(file, p, at, "series") : q.source;
    const auto it = last_force.find(q.series);
    if (it != last_force.end() && !(q.force > it->second)) {
      bad(file, at + "/force",
          fmt::format("forces of series \"{}\" must increase, got {} after {}", q.series, q.force,
                      it->second));
    }
    last_force[q.series] = q.force;
    points.push_back(std::move(q));
  }
  return points;
}

}  // namespace

HumanFingerpadData read_human_fingerpad(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InvalidInput(fmt::format("{}: cannot open the file (is a directory)", path));
  }
  std::ifstream in(path);
  if (!in) throw InvalidInput(fmt::format("{}: cannot open the file", path));
  const json root = parse_json(in, path);
  if (text(path, root, "", "format") != "softgrasp-human-fingerpad-1") {
    bad(path, "/format",
        fmt::format("must be \"softgrasp-human-fingerpad-1\", got {}",
                    json_excerpt(root.at("format"))));
  }
  const json& units = member(path, root, "", "units");
  for (auto [key, unit] : {std::pair{"force", "N"}, std::pair{"area", "m^2"},
                           std::pair{"displacement", "m"}}) {
    if (text(path, units, "/units", key) != unit) {
      bad(path, std::string("/units/") + key,
          fmt::format("must be \"{}\" (SI), got {}", unit, json_excerpt(units.at(key))));
    }
  }
  HumanFingerpadData d;
  const json& sources = member(path, root, "", "sources");
  if (!sources.is_object()) bad(path, "/sources", "must be an object");
  for (const auto& [key, s] : sources.items()) {
    const std::string at = "/sources/" + key;
    const std::string authors = text(path, s, at, "authors");
    const json& year = member(path, s, at, "year");
    if (!year.is_number_integer())
      bad(path, at + "/year", "must be an integer, got " + json_excerpt(year));
    d.sources[key] = fmt::format("{} ({}), {}", authors, year.get<int>(),
                                 text(path, s, at, "journal"));
  }
  d.contact_area = read_points(path, root, "contact_area", "area", d.sources);
  d.force_displacement =
      read_points(path, root, "force_displacement", "displacement", d.sources);
  if (root.contains("not_found")) {
    const json& nf = root.at("not_found");
    if (!nf.is_array()) bad(path, "/not_found", "must be an array of strings");
    for (std::size_t i = 0; i < nf.size(); ++i) {
      if (!nf[i].is_string()) bad(path, fmt::format("/not_found/{}", i), "must be a string");
      d.not_found.push_back(nf[i].get<std::string>());
    }
  }
  return d;
}

}  // namespace softgrasp::io
