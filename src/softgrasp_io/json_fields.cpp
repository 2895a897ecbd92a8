#include "softgrasp/io/json_fields.hpp"

#include <algorithm>

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {

void JsonPath::fail(const std::string& what) const { throw InvalidInput(str() + ": " + what); }

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput(fmt::format("{}: cannot open file", path));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    std::string what = e.what();
    const auto close = what.find("] ");
    if (close != std::string::npos) what = what.substr(close + 2);
    throw InvalidInput(fmt::format("{}: malformed JSON: {}", path, what));
  }
}

const nlohmann::json& require_member(const nlohmann::json& j, const std::string& key,
                                     const JsonPath& at) {
  if (!j.is_object()) at.fail(fmt::format("must be an object, got {}", j.dump()));
  const auto it = j.find(key);
  if (it == j.end()) (at / key).fail("missing required field");
  return *it;
}

void reject_unknown_members(const nlohmann::json& j, const std::vector<std::string>& allowed,
                            const JsonPath& at) {
  if (!j.is_object()) at.fail(fmt::format("must be an object, got {}", j.dump()));
  for (const auto& [key, value] : j.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      (at / key).fail(fmt::format("unknown field; expected one of: {}", fmt::join(allowed, ", ")));
    }
  }
}

double read_finite_number(const nlohmann::json& j, const JsonPath& at) {
  if (!j.is_number()) at.fail(fmt::format("must be a number, got {}", j.dump()));
  const double v = j.get<double>();
  if (!std::isfinite(v)) at.fail(fmt::format("must be finite, got {}", v));
  return v;
}

Vec3 read_vec3(const nlohmann::json& j, const JsonPath& at) {
  if (!j.is_array() || j.size() != 3) {
    at.fail(fmt::format("must be an array of 3 numbers, got {}", j.dump()));
  }
  return {read_finite_number(j[0], at / 0), read_finite_number(j[1], at / 1),
          read_finite_number(j[2], at / 2)};
}

std::string read_string(const nlohmann::json& j, const JsonPath& at) {
  if (!j.is_string()) at.fail(fmt::format("must be a string, got {}", j.dump()));
  return j.get<std::string>();
}

}  // namespace softgrasp::io
