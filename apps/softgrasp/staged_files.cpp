#include "staged_files.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::cli {

namespace fs = std::filesystem;

void check_output_path(const std::string& option, const std::string& path) {
  if (path.empty()) throw InvalidInput(fmt::format("{}: needs a file name, got \"\"", option));
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) {
    throw InvalidInput(fmt::format("{}: cannot write \"{}\": it is a directory", option, path));
  }
  const fs::path parent = p.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw InvalidInput(fmt::format("{}: cannot write \"{}\": no such directory \"{}\"", option,
                                   path, parent.string()));
  }
}

StagedFiles::~StagedFiles() {
  if (committed_) return;
  // remove what an error left behind
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::remove(e.temporary, ec);
  }
}

std::string StagedFiles::stage(const std::string& option, const std::string& path) {
  check_output_path(option, path);
  entries_.push_back({option, path, path + ".partial"});
  return entries_.back().temporary;
}

void StagedFiles::write_text(const std::string& option, const std::string& path,
                             const std::string& text) {
  const std::string temporary = stage(option, path);
  std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    throw InvalidInput(fmt::format("{}: cannot write \"{}\"; check the permissions", option, path));
  }
}

void StagedFiles::commit() {
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::rename(e.temporary, e.path, ec);
    if (ec) {
      throw InvalidInput(
          fmt::format("{}: cannot write \"{}\": {}", e.option, e.path, ec.message()));
    }
  }
  committed_ = true;
}

}  // namespace softgrasp::cli
