#pragma once
/// @file
/// Output files written all-or-nothing: each file is written to "<path>.partial" and renamed onto
/// its path only once every file has been written, so an error never leaves a half-written or a
/// partial set of outputs behind (docs/cli.md). Missing parent directories are created, and
/// removed again when the outputs are not committed.

#include <string>
#include <vector>

namespace softgrasp::cli {

/// Checks, before any expensive work, that `path` can be created: not empty, not a directory,
/// and its nearest existing ancestor is a directory (the missing ones are created on writing).
/// @throws InvalidInput "<option>: cannot write \"<path>\": <why>".
void check_output_path(const std::string& option, const std::string& path);

/// The part of check_output_path about the parents: not empty, and the nearest existing
/// ancestor of `path` is a directory (`path` itself may exist as anything).
/// @throws InvalidInput "<option>: cannot write \"<path>\": <why>".
void check_output_parents(const std::string& option, const std::string& path);

/// Creates the missing parent directories of `path` and returns them, outermost first (so that
/// remove_created_directories can take them back after a failure).
/// @throws InvalidInput "<option>: cannot write \"<path>\": <why>" (a file in the way, no
///   permission).
std::vector<std::string> create_parent_directories(const std::string& option,
                                                   const std::string& path);

/// Removes, innermost first, those of `created` that are still empty; never throws.
void remove_created_directories(const std::vector<std::string>& created);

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
  std::vector<std::string> created_;  // parent directories this set created
  bool committed_ = false;
};

}  // namespace softgrasp::cli
