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
  if (fs::is_directory(path, ec)) {
    throw InvalidInput(fmt::format("{}: cannot write \"{}\": it is a directory", option, path));
  }
  check_output_parents(option, path);
}

void check_output_parents(const std::string& option, const std::string& path) {
  if (path.empty()) throw InvalidInput(fmt::format("{}: needs a file name, got \"\"", option));
  std::error_code ec;
  const fs::path p(path);
  // the nearest existing ancestor must be a directory; the missing ones are created on writing
  for (fs::path a = p.parent_path(); !a.empty(); a = a.parent_path()) {
    if (fs::exists(a, ec)) {
      if (!fs::is_directory(a, ec)) {
        throw InvalidInput(fmt::format("{}: cannot write \"{}\": \"{}\" is not a directory",
                                       option, path, a.string()));
      }
      break;
    }
    if (a == a.root_path()) break;
  }
}

std::vector<std::string> create_parent_directories(const std::string& option,
                                                   const std::string& path) {
  check_output_parents(option, path);  // `path` itself may be a directory (reproduce --out)
  std::vector<std::string> missing;  // innermost first
  std::error_code ec;
  for (fs::path a = fs::path(path).parent_path(); !a.empty() && !fs::exists(a, ec);
       a = a.parent_path()) {
    missing.push_back(a.string());
    if (a == a.root_path()) break;
  }
  std::vector<std::string> created;
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec) {
      remove_created_directories(created);
      throw InvalidInput(fmt::format("{}: cannot write \"{}\": cannot create directory \"{}\": "
                                     "{}",
                                     option, path, *it, ec.message()));
    }
    created.push_back(*it);
  }
  return created;
}

void remove_created_directories(const std::vector<std::string>& created) {
  for (auto it = created.rbegin(); it != created.rend(); ++it) {
    std::error_code ec;
    if (fs::is_empty(*it, ec) && !ec) fs::remove(*it, ec);
  }
}

StagedFiles::~StagedFiles() {
  if (committed_) return;
  // remove what an error left behind
  for (const Entry& e : entries_) {
    std::error_code ec;
    fs::remove(e.temporary, ec);
  }
  remove_created_directories(created_);
}

std::string StagedFiles::stage(const std::string& option, const std::string& path) {
  for (std::string& d : create_parent_directories(option, path)) created_.push_back(std::move(d));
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
