#include "format_checks.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace softgrasp::io::internal {

namespace {

struct PlyProperty {
  bool is_list = false;
  int count_size = 0;  // bytes of the list length (lists only)
  bool count_is_signed = false;
  int value_size = 0;  // bytes of the value / each list item
  bool value_is_float = false;
  bool value_is_signed = false;
  std::string name;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

// Size in bytes of a PLY scalar type, 0 when unknown.
int ply_type_size(const std::string& type, bool& is_float, bool& is_signed) {
  is_float = type == "float" || type == "float32" || type == "double" || type == "float64";
  is_signed = is_float || type == "char" || type == "int8" || type == "short" || type == "int16" ||
              type == "int" || type == "int32";
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 0;
}

// Reads an integer of `size` bytes at `p` in the file's byte order.
double read_binary(const unsigned char* p, int size, bool is_float, bool is_signed,
                   bool big_endian) {
  unsigned char buffer[8] = {};
  for (int i = 0; i < size; ++i) buffer[i] = p[big_endian ? size - 1 - i : i];  // to little
  // The build targets little-endian hosts (x86-64, arm64).
  if (is_float) {
    if (size == 4) {
      float f;
      std::memcpy(&f, buffer, 4);
      return static_cast<double>(f);
    }
    double d;
    std::memcpy(&d, buffer, 8);
    return d;
  }
  std::uint64_t u = 0;
  std::memcpy(&u, buffer, static_cast<std::size_t>(size));
  if (is_signed && size < 8 && (u >> (8 * size - 1)) != 0) {
    return static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t{1} << (8 * size)));
  }
  return static_cast<double>(u);
}

bool is_face_index_list(const PlyElement& element, const PlyProperty& property) {
  return element.name == "face" && property.is_list &&
         (property.name == "vertex_indices" || property.name == "vertex_index");
}

}  // namespace

std::string check_ply(const std::string& bytes) {
  // header: lines up to "end_header"
  const std::size_t end = bytes.find("end_header");
  if (bytes.rfind("ply", 0) != 0) return "PLY file does not start with 'ply'";
  if (end == std::string::npos) return "PLY header has no 'end_header' line";
  std::size_t body = bytes.find('\n', end);
  if (body == std::string::npos) return "PLY header has no line end after 'end_header'";
  ++body;

  std::istringstream header(bytes.substr(0, end));
  std::string line, format;
  std::vector<PlyElement> elements;
  int line_number = 0;
  while (std::getline(header, line)) {
    ++line_number;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword.empty() || keyword == "ply" || keyword == "comment" || keyword == "obj_info") {
      continue;
    }
    if (keyword == "format") {
      words >> format;
    } else if (keyword == "element") {
      PlyElement element;
      long long count = -1;
      words >> element.name >> count;
      if (!words || count < 0)
        return fmt::format("PLY header line {}: bad element '{}'", line_number, line);
      element.count = static_cast<std::uint64_t>(count);
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty())
        return fmt::format("PLY header line {}: property before any element", line_number);
      PlyProperty property;
      std::string type;
      words >> type;
      bool count_float = false;
      if (type == "list") {
        std::string count_type, value_type;
        words >> count_type >> value_type;
        property.is_list = true;
        property.count_size = ply_type_size(count_type, count_float, property.count_is_signed);
        if (property.count_size == 0 || count_float) {
          return fmt::format("PLY header line {}: bad list count type '{}'", line_number,
                             count_type);
        }
        type = value_type;
      }
      property.value_size = ply_type_size(type, property.value_is_float, property.value_is_signed);
      words >> property.name;
      if (property.value_size == 0 || !words) {
        return fmt::format("PLY header line {}: bad property '{}'", line_number, line);
      }
      elements.back().properties.push_back(property);
    } else {
      return fmt::format("PLY header line {}: unknown keyword '{}'", line_number, keyword);
    }
  }
  const bool ascii = format == "ascii";
  const bool big_endian = format == "binary_big_endian";
  if (!ascii && !big_endian && format != "binary_little_endian") {
    return fmt::format("PLY format '{}' is not ascii, binary_little_endian or binary_big_endian",
                       format);
  }
  std::uint64_t num_vertices = 0;
  for (const auto& e : elements) {
    if (e.name == "vertex") num_vertices = e.count;
  }

  const auto bad_index = [&](double index, std::uint64_t row) -> std::string {
    if (index < 0 || index >= static_cast<double>(num_vertices) ||
        index != static_cast<double>(static_cast<std::int64_t>(index))) {
      return fmt::format("PLY face {} has vertex index {} outside [0, {})", row, index,
                         num_vertices);
    }
    return {};
  };

  if (ascii) {
    std::istringstream data(bytes.substr(body));
    for (const auto& e : elements) {
      for (std::uint64_t row = 0; row < e.count; ++row) {
        for (const auto& p : e.properties) {
          double value = 0.0;
          if (!(data >> value)) {
            return fmt::format("PLY body ends or is not a number in element '{}' row {}", e.name,
                               row);
          }
          if (!p.is_list) continue;
          if (value < 0 || value != static_cast<double>(static_cast<long long>(value))) {
            return fmt::format("PLY element '{}' row {}: bad list length {}", e.name, row, value);
          }
          const auto n = static_cast<long long>(value);
          for (long long i = 0; i < n; ++i) {
            double item = 0.0;
            if (!(data >> item)) {
              return fmt::format("PLY body ends or is not a number in element '{}' row {}", e.name,
                                 row);
            }
            if (is_face_index_list(e, p)) {
              if (auto why = bad_index(item, row); !why.empty()) return why;
            }
          }
        }
      }
    }
    return {};
  }

  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t at = body;
  const std::size_t size = bytes.size();
  for (const auto& e : elements) {
    for (std::uint64_t row = 0; row < e.count; ++row) {
      for (const auto& p : e.properties) {
        if (!p.is_list) {
          if (size - at < static_cast<std::size_t>(p.value_size)) {
            return fmt::format("PLY binary body truncated in element '{}' row {}", e.name, row);
          }
          at += static_cast<std::size_t>(p.value_size);
          continue;
        }
        if (size - at < static_cast<std::size_t>(p.count_size)) {
          return fmt::format("PLY binary body truncated in element '{}' row {}", e.name, row);
        }
        const double n = read_binary(data + at, p.count_size, false, p.count_is_signed, big_endian);
        at += static_cast<std::size_t>(p.count_size);
        if (n < 0)
          return fmt::format("PLY element '{}' row {}: bad list length {}", e.name, row, n);
        const auto items = static_cast<std::size_t>(n);
        if ((size - at) / static_cast<std::size_t>(p.value_size) < items) {
          return fmt::format("PLY binary body truncated in element '{}' row {}", e.name, row);
        }
        if (is_face_index_list(e, p)) {
          for (std::size_t i = 0; i < items; ++i) {
            const double index =
                read_binary(data + at + i * static_cast<std::size_t>(p.value_size), p.value_size,
                            p.value_is_float, p.value_is_signed, big_endian);
            if (auto why = bad_index(index, row); !why.empty()) return why;
          }
        }
        at += items * static_cast<std::size_t>(p.value_size);
      }
    }
  }
  return {};
}

std::string check_off(const std::string& bytes) {
  // Lines without comments (#...) and blank lines, as token lists.
  std::istringstream in(bytes);
  std::vector<std::vector<std::string>> lines;
  std::string line;
  while (std::getline(in, line)) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (!tokens.empty()) lines.push_back(std::move(tokens));
  }
  if (lines.empty()) return "OFF file is empty";
  std::size_t next = 0;
  // "OFF" (optionally with prefixes such as C, N, ST), possibly followed by the counts.
  std::vector<std::string> counts = lines[0];
  const std::string& magic = counts[0];
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0) {
    return fmt::format("OFF file does not start with 'OFF' (got '{}')", magic);
  }
  counts.erase(counts.begin());
  ++next;
  if (counts.empty()) {
    if (next >= lines.size()) return "OFF file has no vertex/face counts";
    counts = lines[next++];
  }
  long long nv = -1, nf = -1;
  try {
    if (counts.size() < 2) throw std::invalid_argument("counts");
    nv = std::stoll(counts[0]);
    nf = std::stoll(counts[1]);
  } catch (const std::exception&) {
    return "OFF file has no valid vertex/face counts";
  }
  if (nv < 0 || nf < 0) return fmt::format("OFF counts must be >= 0, got {} {}", nv, nf);
  if (lines.size() - next < static_cast<std::size_t>(nv) + static_cast<std::size_t>(nf)) {
    return fmt::format("OFF file declares {} vertices and {} faces but has {} data lines", nv, nf,
                       lines.size() - next);
  }
  for (long long v = 0; v < nv; ++v, ++next) {
    if (lines[next].size() < 3) return fmt::format("OFF vertex {} has fewer than 3 coordinates", v);
    for (std::size_t k = 0; k < 3; ++k) {
      char* stop = nullptr;
      std::strtod(lines[next][k].c_str(), &stop);
      if (*stop != '\0')
        return fmt::format("OFF vertex {}: '{}' is not a number", v, lines[next][k]);
    }
  }
  for (long long f = 0; f < nf; ++f, ++next) {
    const auto& tokens = lines[next];
    char* stop = nullptr;
    const long long k = std::strtoll(tokens[0].c_str(), &stop, 10);
    if (*stop != '\0' || k < 3 || tokens.size() < static_cast<std::size_t>(k) + 1) {
      return fmt::format("OFF face {}: bad vertex count '{}'", f, tokens[0]);
    }
    for (long long i = 1; i <= k; ++i) {
      const long long index = std::strtoll(tokens[static_cast<std::size_t>(i)].c_str(), &stop, 10);
      if (*stop != '\0' || index < 0 || index >= nv) {
        return fmt::format("OFF face {} has vertex index '{}' outside [0, {})", f,
                           tokens[static_cast<std::size_t>(i)], nv);
      }
    }
  }
  return {};
}

}  // namespace softgrasp::io::internal
