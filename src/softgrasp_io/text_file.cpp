#include "softgrasp/io/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {

std::string read_text_file(const std::filesystem::path& path, const char* what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InvalidInput(fmt::format("{} file {}: cannot open (is a directory)", what, path.string()));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InvalidInput(
        fmt::format("{} file {}: cannot open ({})", what, path.string(), std::strerror(errno)));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) {
    throw InvalidInput(fmt::format("{} file {}: read error", what, path.string()));
  }
  return buffer.str();
}

std::filesystem::path resolve_relative(const std::filesystem::path& path,
                                       const std::filesystem::path& base_dir) {
  if (path.is_absolute()) return path;
  return (base_dir / path).lexically_normal();
}

}  // namespace softgrasp::io
