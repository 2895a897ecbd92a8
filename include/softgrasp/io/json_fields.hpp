#pragma once
/// @file
/// (softgrasp_io's JSON helpers: the scene reader and the CLI share them.)
/// Reading validated values out of a JSON document, with errors that name the file and the JSON
/// pointer of the field: "grasp.json:/contacts/0/mu: must be a number, got \"x\"".

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "softgrasp/core/types.hpp"

namespace softgrasp::io {

/// The deepest nesting of arrays and objects any JSON input may have (issue 17): far beyond
/// every document softgrasp reads (≤ 8 levels), far below where a recursive walk of the value
/// (printing it, comparing it) would exhaust the stack (70 000 levels crashed `quality`).
inline constexpr int kMaxJsonDepth = 100;

/// Parses JSON text with the nesting bounded by kMaxJsonDepth. `where` names the input.
/// @throws InvalidInput "<where>: malformed JSON: <nlohmann's reason>" or "<where>: JSON nested
///   deeper than 100 levels".
nlohmann::json parse_json(std::istream& in, const std::string& where);
nlohmann::json parse_json(const std::string& text, const std::string& where);

/// Parses `path` as JSON (parse_json); throws InvalidInput for a missing file or malformed JSON.
nlohmann::json read_json_file(const std::string& path);

/// A JSON value as it goes into a message: compact, cut to at most `max_chars` bytes (then
/// ending in "..." and never inside a UTF-8 sequence), so a one-line error stays one short line.
std::string json_excerpt(const nlohmann::json& value, std::size_t max_chars = 60);

/// A field location: file name + JSON pointer.
class JsonPath {
 public:
  JsonPath(std::string file, std::string pointer = "") : file_(std::move(file)), pointer_(std::move(pointer)) {}
  JsonPath operator/(const std::string& key) const { return {file_, pointer_ + "/" + key}; }
  JsonPath operator/(size_t index) const { return {file_, pointer_ + "/" + std::to_string(index)}; }
  /// "file:/pointer"
  std::string str() const { return file_ + ":" + (pointer_.empty() ? "/" : pointer_); }
  /// Throws InvalidInput("file:/pointer: <what>").
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::string file_;
  std::string pointer_;
};

/// The member `key` of object `j` (which is at `at`); throws when missing.
const nlohmann::json& require_member(const nlohmann::json& j, const std::string& key,
                                     const JsonPath& at);
/// Throws when `j` has a member not in `allowed` (catches typos such as "nromal").
void reject_unknown_members(const nlohmann::json& j, const std::vector<std::string>& allowed,
                            const JsonPath& at);
double read_finite_number(const nlohmann::json& j, const JsonPath& at);
Vec3 read_vec3(const nlohmann::json& j, const JsonPath& at);
std::string read_string(const nlohmann::json& j, const JsonPath& at);

}  // namespace softgrasp::io
