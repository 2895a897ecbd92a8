#pragma once
/// @file
/// Output files written all-or-nothing: each file is written to "<path>.partial" and renamed onto
/// its path only once every file has been written, so an error never leaves a half-written or a
/// partial set of outputs behind (docs/cli.md).

#include <string>
#include <vector>

namespace softgrasp::cli {

/// Checks, before any expensive work, that `path` can be created: not empty, not a directory,
/// and its parent directory exists.
/// @throws InvalidInput "<option>: cannot write \"<path>\": <why>".
void check_output_path(const std::string& option, const std::string& path);

/// A set of output files committed together. Files staged but not committed (an exception, an
/// early return) are removed by the destructor.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// Registers `path` (written for `option`) and returns the temporary path to write it to.
  std::string stage(const std::string& option, const std::string& path);
  /// Writes `text` to a staged temporary. @throws InvalidInput if it cannot be written.
  void write_text(const std::string& option, const std::string& path, const std::string& text);
  /// Renames every staged temporary onto its path. @throws InvalidInput naming the option.
  void commit();

 private:
  struct Entry {
    std::string option;
    std::string path;
    std::string temporary;
  };
  std::vector<Entry> entries_;
  bool committed_ = false;
};

}  // namespace softgrasp::cli
