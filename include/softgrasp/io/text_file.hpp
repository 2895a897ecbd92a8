#pragma once
/// @file
/// Reading whole input files with the project's error policy: a missing or unreadable file is an
/// InvalidInput naming the path and what the file was for, never an empty string.

#include <filesystem>
#include <string>

namespace softgrasp::io {

/// The bytes of `path`. `what` names the file's role in messages ("scene", "object mesh").
/// @throws InvalidInput "<what> file <path>: cannot open (<reason>)" when it cannot be read.
std::string read_text_file(const std::filesystem::path& path, const char* what);

/// `path` made absolute against `base_dir` when relative (file references inside a scene or
/// robot file are relative to that file's folder).
std::filesystem::path resolve_relative(const std::filesystem::path& path,
                                       const std::filesystem::path& base_dir);

}  // namespace softgrasp::io
