#include "softgrasp/fem/mesh/gmsh_mesher.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <utility>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/mesh/mesh_readers.hpp"

extern char** environ;

namespace softgrasp::fem {
namespace {

namespace fs = std::filesystem;

std::string point_text(const Eigen::Ref<const Eigen::RowVector3d>& p) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", p(0), p(1), p(2));
}

// Merges vertices with identical coordinates and drops none of the faces.
SurfaceTriangles merged(const SurfaceTriangles& s, const std::string& name) {
  for (Eigen::Index i = 0; i < s.vertices.rows(); ++i) {
    if (!s.vertices.row(i).allFinite()) {
      throw InvalidInput(
          fmt::format("{}: vertex {} is not finite {}", name, i, point_text(s.vertices.row(i))));
    }
  }
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(static_cast<std::size_t>(s.vertices.rows()));
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < s.vertices.rows(); ++i) {
    const std::array<double, 3> key{s.vertices(i, 0), s.vertices(i, 1), s.vertices(i, 2)};
    const auto [it, inserted] = index.emplace(key, static_cast<int>(kept.size()));
    if (inserted) kept.push_back(i);
    remap[static_cast<std::size_t>(i)] = it->second;
  }
  SurfaceTriangles out;
  out.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    out.vertices.row(static_cast<Eigen::Index>(k)) = s.vertices.row(kept[k]);
  }
  out.faces.resize(s.faces.rows(), 3);
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int v = s.faces(f, c);
      if (v < 0 || v >= s.vertices.rows()) {
        throw InvalidInput(fmt::format("{}: face {} has vertex index {} outside [0, {})", name, f,
                                       v, s.vertices.rows()));
      }
      out.faces(f, c) = remap[static_cast<std::size_t>(v)];
    }
  }
  return out;
}

// Closed, manifold, consistently oriented, no degenerate face.
void check_closed(const SurfaceTriangles& s, const std::string& name) {
  if (s.faces.rows() < 4) {
    throw InvalidInput(
        fmt::format("{}: a closed surface needs at least 4 faces, got {}", name, s.faces.rows()));
  }
  // directed edge (a, b) -> the faces using it in that direction
  std::map<std::pair<int, int>, std::vector<Eigen::Index>> directed;
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    const Vec3 a = s.vertices.row(s.faces(f, 0)).transpose();
    const Vec3 b = s.vertices.row(s.faces(f, 1)).transpose();
    const Vec3 c = s.vertices.row(s.faces(f, 2)).transpose();
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double twice_area = (b - a).cross(c - a).norm();
    if (!(twice_area > 2e-14 * longest * longest)) {
      throw InvalidInput(fmt::format("{}: face {} is degenerate (zero area, vertices {}, {}, {})",
                                     name, f, s.faces(f, 0), s.faces(f, 1), s.faces(f, 2)));
    }
    for (int k = 0; k < 3; ++k) {
      directed[{s.faces(f, k), s.faces(f, (k + 1) % 3)}].push_back(f);
    }
  }
  for (const auto& [edge, faces] : directed) {
    const auto [a, b] = edge;
    const auto reverse = directed.find({b, a});
    const std::size_t opposite = reverse == directed.end() ? 0 : reverse->second.size();
    const std::size_t total = faces.size() + opposite;
    if (total != 2) {
      throw InvalidInput(fmt::format(
          "{}: not a closed manifold surface: the edge between vertices {} {} and {} {} belongs "
          "to {} face(s), expected 2; close the holes (or fix the non-manifold edge) first",
          name, a, point_text(s.vertices.row(a)), b, point_text(s.vertices.row(b)), total));
    }
    if (faces.size() != 1) {
      throw InvalidInput(fmt::format(
          "{}: inconsistently oriented: faces {} and {} traverse the edge between vertices {} "
          "and {} in the same direction; orient every face outward",
          name, faces[0], faces[1], a, b));
    }
  }
}

void write_stl(const fs::path& path, const SurfaceTriangles& s) {
  std::string text = "solid softgrasp\n";
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    text += "facet normal 0 0 0\n outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const auto p = s.vertices.row(s.faces(f, c));
      text += fmt::format("  vertex {:.17g} {:.17g} {:.17g}\n", p(0), p(1), p(2));
    }
    text += " endloop\nendfacet\n";
  }
  text += "endsolid softgrasp\n";
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out)
    throw InvalidInput(fmt::format("gmsh: cannot write the temporary file {}", path.string()));
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out)
    throw InvalidInput(fmt::format("gmsh: cannot write the temporary file {}", path.string()));
}

// A fresh temporary directory, removed with everything in it on destruction.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    std::string pattern = (fs::temp_directory_path() / "softgrasp-gmsh-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (mkdtemp(buffer.data()) == nullptr) {
      throw InvalidInput(fmt::format("gmsh: cannot create a temporary directory {} ({})", pattern,
                                     std::strerror(errno)));
    }
    path_ = buffer.data();
  }
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The first and the last substantive "Error" lines of a gmsh log (the closing summary block is
// skipped).
std::string gmsh_errors(const fs::path& log) {
  std::ifstream in(log);
  std::string line, first, last;
  while (std::getline(in, line)) {
    if (line.rfind("Error", 0) != 0) continue;
    const auto colon = line.find(':');
    std::string text = colon == std::string::npos ? line : line.substr(colon + 1);
    const auto start = text.find_first_not_of(' ');
    text = start == std::string::npos ? "" : text.substr(start);
    if (text.empty() || text.find("error summary") != std::string::npos ||
        text.find("Check the full log") != std::string::npos || text.rfind("---", 0) == 0 ||
        text.find(" warnings") != std::string::npos || text.find(" errors") != std::string::npos) {
      continue;
    }
    if (first.empty()) first = text;
    last = text;
  }
  if (first.empty()) return "no error message in gmsh's log";
  return first == last ? last : first + " ... " + last;
}

// Runs `program args...` with stdout and stderr into `log`; returns the exit status.
int run_program(const std::string& program, const std::vector<std::string>& args,
                const fs::path& log, double timeout_seconds) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> storage;
  storage.push_back(program);
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    throw InvalidInput(fmt::format("gmsh: cannot start {} ({})", program, std::strerror(spawned)));
  }
  // wait, polling so a hung gmsh can be stopped
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  int status = 0;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      throw InvalidInput(
          fmt::format("gmsh: waiting for {} failed ({})", program, std::strerror(errno)));
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      throw InvalidInput(
          fmt::format("gmsh: {} did not finish within {} s (timeout_seconds); "
                      "last error: {}",
                      program, timeout_seconds, gmsh_errors(log)));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// Options shared by every gmsh pass: one thread, fixed seed and algorithms (deterministic),
// and the refinement zone's background field when there is one.
std::string common_options(const GmshMeshOptions& o) {
  std::string s = fmt::format(
      "General.NumThreads = 1;\nMesh.RandomSeed = {};\nMesh.Algorithm = 6;\n"
      "Mesh.Algorithm3D = 1;\nMesh.MeshSizeMax = {:.17g};\nMesh.Binary = 0;\n"
      "Mesh.MshFileVersion = 4.1;\n",
      o.random_seed, o.element_size);
  if (o.refinement) {
    const RefinementZone& z = *o.refinement;
    s += fmt::format(
        "Field[1] = MathEval;\nField[1].F = \"min({0:.17g}, {1:.17g} + {2:.17g} * "
        "max(0, sqrt((x - ({3:.17g}))^2 + (y - ({4:.17g}))^2 + (z - ({5:.17g}))^2) - {6:.17g}))\";\n"
        "Background Field = 1;\nMesh.MeshSizeExtendFromBoundary = 0;\n"
        "Mesh.MeshSizeFromPoints = 0;\nMesh.MeshSizeFromCurvature = 0;\n",
        o.element_size, z.fine_size, z.growth, z.center.x(), z.center.y(), z.center.z(),
        z.radius);
  }
  return s;
}

std::string quoted(const fs::path& p) {
  const std::string s = p.string();
  if (s.find('"') != std::string::npos) {
    throw InvalidInput(fmt::format("gmsh: temporary path {} contains a quote; set TMPDIR", s));
  }
  return "\"" + s + "\"";
}

void run_gmsh(const std::string& gmsh, const std::vector<std::string>& args, const fs::path& log,
              const GmshMeshOptions& o, const std::string& what) {
  const int code = run_program(gmsh, args, log, o.timeout_seconds);
  if (code != 0) {
    throw InvalidInput(
        fmt::format("gmsh failed (exit {}) meshing {}: {}", code, what, gmsh_errors(log)));
  }
}

// The surface as the STL the volume pass merges: as given, or re-triangulated by gmsh.
fs::path prepare_surface(const SurfaceTriangles& s, const std::string& stem, const fs::path& dir,
                         const std::string& gmsh, const GmshMeshOptions& o,
                         const std::string& name) {
  const fs::path input = dir / (stem + "_input.stl");
  write_stl(input, s);
  if (!o.remesh_surface) return input;
  const fs::path geo = dir / (stem + "_remesh.geo");
  const fs::path output = dir / (stem + ".stl");
  write_text(geo, fmt::format("Merge {};\nClassifySurfaces{{40 * Pi / 180, 1, 1, Pi}};\n"
                              "CreateGeometry;\n{}",
                              quoted(input), common_options(o)));
  run_gmsh(gmsh, {geo.string(), "-2", "-format", "stl", "-o", output.string()},
           dir / (stem + "_remesh.log"), o, name + " (surface remeshing)");
  return output;
}

}  // namespace

std::string find_gmsh(const GmshMeshOptions& options) {
  const std::string& given = options.gmsh_executable;
  if (!given.empty() && given.find('/') != std::string::npos) {
    if (access(given.c_str(), X_OK) != 0 || fs::is_directory(given)) {
      throw InvalidInput(
          fmt::format("gmsh not found: {} is not an executable file; install "
                      "Debian's gmsh or fix gmsh_executable",
                      given));
    }
    return given;
  }
  const std::string name = given.empty() ? "gmsh" : given;
  const char* path_env = std::getenv("PATH");
  const std::string path = path_env == nullptr ? "" : path_env;
  std::size_t start = 0;
  while (start <= path.size()) {
    const auto colon = path.find(':', start);
    const std::string dir =
        path.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / name;
    std::error_code ec;
    if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate, ec)) {
      return candidate.string();
    }
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  throw InvalidInput(
      fmt::format("gmsh not found: no executable \"{}\" on PATH ({}); install "
                  "Debian's gmsh (apt install gmsh) or set gmsh_executable",
                  name, path));
}

double enclosed_volume(const SurfaceTriangles& s) {
  double six_v = 0.0;
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    const Vec3 a = s.vertices.row(s.faces(f, 0)).transpose();
    const Vec3 b = s.vertices.row(s.faces(f, 1)).transpose();
    const Vec3 c = s.vertices.row(s.faces(f, 2)).transpose();
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

TetMesh mesh_with_gmsh(const SurfaceTriangles& outer_input,
                       const std::optional<SurfaceTriangles>& core_input,
                       const GmshMeshOptions& o) {
  // options
  if (!(o.element_size > 0.0) || !std::isfinite(o.element_size)) {
    throw InvalidInput(fmt::format("gmsh mesher: element_size must be finite and > 0 (m), got {}",
                                   o.element_size));
  }
  if (!(o.timeout_seconds > 0.0)) {
    throw InvalidInput(
        fmt::format("gmsh mesher: timeout_seconds must be > 0, got {}", o.timeout_seconds));
  }
  if (o.refinement) {
    const RefinementZone& z = *o.refinement;
    if (!z.center.allFinite() || !(z.fine_size > 0.0 && z.fine_size <= o.element_size) ||
        !(z.radius >= 0.0 && std::isfinite(z.radius)) || !(z.growth > 0.0 && std::isfinite(z.growth))) {
      throw InvalidInput(fmt::format(
          "gmsh mesher: refinement needs a finite centre, fine_size in (0, element_size = {}], "
          "radius >= 0 and growth > 0, got centre {}, fine_size {}, radius {}, growth {}",
          o.element_size, point_text(z.center.transpose()), z.fine_size, z.radius, z.growth));
    }
  }
  if (core_input.has_value() == o.fixed_plane.has_value()) {
    throw InvalidInput(fmt::format(
        "gmsh mesher: give exactly one of a core surface and a fixed plane for the fixed nodes, "
        "got {}",
        core_input ? "both" : "neither"));
  }
  if (o.fixed_plane) {
    const FixedPlane& p = *o.fixed_plane;
    if (!p.point.allFinite() || !p.normal.allFinite() || !(p.normal.norm() > 0.0) ||
        !(p.tolerance >= 0.0)) {
      throw InvalidInput(fmt::format(
          "gmsh mesher: fixed_plane needs a finite point, a non-zero normal and tolerance >= 0, "
          "got point {}, normal {}, tolerance {}",
          point_text(p.point.transpose()), point_text(p.normal.transpose()), p.tolerance));
    }
  }
  // surfaces
  const SurfaceTriangles outer = merged(outer_input, o.outer_name);
  check_closed(outer, o.outer_name);
  std::optional<SurfaceTriangles> core;
  if (core_input) {
    core = merged(*core_input, o.core_name);
    check_closed(*core, o.core_name);
    const Eigen::RowVector3d lo = outer.vertices.colwise().minCoeff();
    const Eigen::RowVector3d hi = outer.vertices.colwise().maxCoeff();
    const Eigen::RowVector3d core_lo = core->vertices.colwise().minCoeff();
    const Eigen::RowVector3d core_hi = core->vertices.colwise().maxCoeff();
    if (!((core_lo.array() > lo.array()).all() && (core_hi.array() < hi.array()).all())) {
      throw InvalidInput(fmt::format(
          "{}: must lie inside {}: its bounds {}..{} are not inside {}..{}", o.core_name,
          o.outer_name, point_text(core_lo), point_text(core_hi), point_text(lo), point_text(hi)));
    }
  }
  const std::string gmsh = find_gmsh(o);

  // the volume pass on the (re-triangulated) surfaces
  TemporaryDirectory dir;
  const fs::path outer_stl = prepare_surface(outer, "outer", dir.path(), gmsh, o, o.outer_name);
  std::string geo = fmt::format("Merge {};\n", quoted(outer_stl));
  if (core) {
    const fs::path core_stl = prepare_surface(*core, "core", dir.path(), gmsh, o, o.core_name);
    geo += fmt::format(
        "Merge {};\nSurface Loop(1) = {{1}};\nSurface Loop(2) = {{2}};\nVolume(1) = {{1, 2}};\n"
        "Physical Surface(\"fixed\") = {{2}};\n",
        quoted(core_stl));
  } else {
    geo += "Surface Loop(1) = {1};\nVolume(1) = {1};\n";
  }
  geo += "Physical Volume(\"finger\") = {1};\n" + common_options(o);
  const fs::path geo_path = dir.path() / "volume.geo";
  const fs::path msh_path = dir.path() / "volume.msh";
  write_text(geo_path, geo);
  run_gmsh(gmsh, {geo_path.string(), "-3", "-o", msh_path.string()}, dir.path() / "volume.log", o,
           o.outer_name);

  // read back
  GmshReadOptions read;
  read.fixed_group = core ? "fixed" : "";
  read.require_fixed_group = core.has_value();
  TaggedTetMesh tagged = [&] {
    try {
      return read_gmsh(msh_path.string(), read);
    } catch (const InvalidInput& e) {
      throw InvalidInput(fmt::format("gmsh output for {}: {}", o.outer_name, e.what()));
    }
  }();
  if (core) {
    if (tagged.mesh.fixed_nodes().empty()) {
      throw InvalidInput(
          fmt::format("gmsh output for {}: no fixed node on {}", o.outer_name, o.core_name));
    }
    return std::move(tagged.mesh);
  }
  const FixedPlane& plane = *o.fixed_plane;
  const Vec3 m = plane.normal.normalized();
  const PointMatrix& nodes = tagged.mesh.nodes();
  std::vector<int> fixed;
  for (Eigen::Index i = 0; i < nodes.rows(); ++i) {
    if (m.dot(nodes.row(i).transpose() - plane.point) >= -plane.tolerance) {
      fixed.push_back(static_cast<int>(i));
    }
  }
  if (fixed.empty()) {
    throw InvalidInput(fmt::format(
        "gmsh mesher: fixed_plane (point {}, normal {}) fixes no node of {}; the plane must touch "
        "the mounting face",
        point_text(plane.point.transpose()), point_text(m.transpose()), o.outer_name));
  }
  return TetMesh(nodes, tagged.mesh.tets(), std::move(fixed));
}

}  // namespace softgrasp::fem
