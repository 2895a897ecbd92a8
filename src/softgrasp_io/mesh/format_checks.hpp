#pragma once
// Private to softgrasp_io: structural checks run before assimp on formats whose assimp 5.2
// readers hang, crash or silently invent geometry on malformed input (observed: a PLY header
// without end_header loops forever, a truncated binary PLY body segfaults, out-of-range PLY and
// OFF face indices are clamped to valid vertices). Each check walks the file's declared structure
// without building geometry and returns an empty string when it is well formed, otherwise the
// reason.

#include <string>

namespace softgrasp::io::internal {

/// Checks a PLY file's header, that its body holds every declared element (ASCII numbers or
/// binary bytes), and that face vertex indices lie in [0, #vertices).
std::string check_ply(const std::string& bytes);

/// Checks an OFF file's header counts, vertex lines and face indices in [0, #vertices).
std::string check_off(const std::string& bytes);

}  // namespace softgrasp::io::internal
