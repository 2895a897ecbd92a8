#include "softgrasp/io/json_fields.hpp"

#include <algorithm>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <set>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {

void JsonPath::fail(const std::string& what) const { throw InvalidInput(str() + ": " + what); }

namespace {

struct TooDeep {};
struct DuplicateKey {
  std::string key;
};

// Parses with a callback that stops at the depth bound (nlohmann's parser itself keeps an
// explicit stack, so it is the value built from the text that must stay shallow) and at a key
// repeated within one object (nlohmann would keep the last value silently).
template <class Input>
nlohmann::json parse_bounded(Input&& input, const std::string& where) {
  std::vector<std::set<std::string>> keys;  // one per open object
  const nlohmann::json::parser_callback_t bound =
      [&keys](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        // a container opened at depth d (the outermost at 0) is level d + 1; the values inside
        // the 100th level are at depth 100 and fine
        const bool opens = event == Event::object_start || event == Event::array_start;
        if (opens && depth >= kMaxJsonDepth) throw TooDeep{};
        if (event == Event::object_start) {
          keys.emplace_back();
        } else if (event == Event::object_end) {
          if (!keys.empty()) keys.pop_back();
        } else if (event == Event::key && !keys.empty()) {
          const std::string& key = parsed.get_ref<const std::string&>();
          if (!keys.back().insert(key).second) throw DuplicateKey{key};
        }
        return true;
      };
  try {
    return nlohmann::json::parse(std::forward<Input>(input), bound);
  } catch (const TooDeep&) {
    throw InvalidInput(fmt::format("{}: JSON nested deeper than {} levels", where, kMaxJsonDepth));
  } catch (const DuplicateKey& d) {
    throw InvalidInput(fmt::format("{}: duplicate key {} in one object (a key may appear once)",
                                   where, json_excerpt(nlohmann::json(d.key))));
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e999
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    std::string what = e.what();
    const auto close = what.find("] ");
    if (close != std::string::npos) what = what.substr(close + 2);
    throw InvalidInput(fmt::format("{}: malformed JSON: {}", where, what));
  }
}

}  // namespace

nlohmann::json parse_json(std::istream& in, const std::string& where) {
  return parse_bounded(in, where);
}

nlohmann::json parse_json(const std::string& text, const std::string& where) {
  return parse_bounded(text, where);
}

nlohmann::json read_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InvalidInput(fmt::format("{}: cannot open file (is a directory)", path));
  }
  std::ifstream in(path);
  if (!in) throw InvalidInput(fmt::format("{}: cannot open file", path));
  return parse_json(in, path);
}

std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() <= max_chars) return text;
  std::size_t cut = max_chars > 3 ? max_chars - 3 : 0;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "...";
}

const nlohmann::json& require_member(const nlohmann::json& j, const std::string& key,
                                     const JsonPath& at) {
  if (!j.is_object()) at.fail(fmt::format("must be an object, got {}", json_excerpt(j)));
  const auto it = j.find(key);
  if (it == j.end()) (at / key).fail("missing required field");
  return *it;
}

void reject_unknown_members(const nlohmann::json& j, const std::vector<std::string>& allowed,
                            const JsonPath& at) {
  if (!j.is_object()) at.fail(fmt::format("must be an object, got {}", json_excerpt(j)));
  for (const auto& [key, value] : j.items()) {
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      (at / key).fail(fmt::format("unknown field; expected one of: {}", fmt::join(allowed, ", ")));
    }
  }
}

double read_finite_number(const nlohmann::json& j, const JsonPath& at) {
  if (!j.is_number()) at.fail(fmt::format("must be a number, got {}", json_excerpt(j)));
  const double v = j.get<double>();
  if (!std::isfinite(v)) at.fail(fmt::format("must be finite, got {}", v));
  return v;
}

Vec3 read_vec3(const nlohmann::json& j, const JsonPath& at) {
  if (!j.is_array() || j.size() != 3) {
    at.fail(fmt::format("must be an array of 3 numbers, got {}", json_excerpt(j)));
  }
  return {read_finite_number(j[0], at / 0), read_finite_number(j[1], at / 1),
          read_finite_number(j[2], at / 2)};
}

std::string read_string(const nlohmann::json& j, const JsonPath& at) {
  if (!j.is_string()) at.fail(fmt::format("must be a string, got {}", json_excerpt(j)));
  return j.get<std::string>();
}

}  // namespace softgrasp::io
