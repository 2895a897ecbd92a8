#include "softgrasp/io/mesh_file.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include "format_checks.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/io/text_file.hpp"

namespace softgrasp::io {

namespace {

using Key = std::array<double, 3>;

// Accumulates triangles of every mesh; identical positions (after the node transform) are joined
// across meshes so that a multi-group OBJ gives one closed surface. std::map keeps the vertex
// numbering deterministic: first occurrence order.
struct Merger {
  std::map<Key, int> index_of;
  std::vector<Key> positions;
  std::vector<std::array<int, 3>> faces;
  Eigen::Index dropped_degenerate = 0;

  int add_vertex(const Key& p) {
    const auto [it, inserted] = index_of.try_emplace(p, static_cast<int>(positions.size()));
    if (inserted) positions.push_back(p);
    return it->second;
  }
};

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  e << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return e;
}

bool is_degenerate(const Key& a, const Key& b, const Key& c) {
  // Same test as TriangleMesh (area below 1e-14 of the longest edge squared).
  const Vec3 pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]), pc(c[0], c[1], c[2]);
  const double longest2 =
      std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
  const double area = 0.5 * (pb - pa).cross(pc - pa).norm();
  return !(area > 1e-14 * longest2);
}

void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent, double scale,
             Merger& merger, const std::string& where) {
  const Eigen::Matrix4d world = parent * to_eigen(node.mTransformation);
  for (unsigned int k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    std::vector<int> local(mesh.mNumVertices, -1);
    std::vector<Key> local_position(mesh.mNumVertices);
    for (unsigned int i = 0; i < mesh.mNumVertices; ++i) {
      const aiVector3D& v = mesh.mVertices[i];
      const Eigen::Vector4d p = world * Eigen::Vector4d(v.x, v.y, v.z, 1.0);
      const Vec3 q = scale * p.head<3>() / p(3);
      if (!q.allFinite()) {
        throw InvalidInput(fmt::format("{}: vertex {} of mesh {} must be finite, got ({}, {}, {})",
                                       where, i, node.mMeshes[k], v.x, v.y, v.z));
      }
      local_position[i] = {q(0), q(1), q(2)};
    }
    for (unsigned int f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by aiProcess_Triangulate
      std::array<int, 3> tri{};
      for (int c = 0; c < 3; ++c) {
        const unsigned int i = face.mIndices[c];
        if (i >= mesh.mNumVertices) {
          throw InvalidInput(
              fmt::format("{}: cannot parse (face {} of mesh {} has vertex index {} "
                          "outside [0, {}))",
                          where, f, node.mMeshes[k], i, mesh.mNumVertices));
        }
        if (local[i] < 0) local[i] = merger.add_vertex(local_position[i]);
        tri[static_cast<std::size_t>(c)] = local[i];
      }
      if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] ||
          is_degenerate(merger.positions[static_cast<std::size_t>(tri[0])],
                        merger.positions[static_cast<std::size_t>(tri[1])],
                        merger.positions[static_cast<std::size_t>(tri[2])])) {
        ++merger.dropped_degenerate;
        continue;
      }
      merger.faces.push_back(tri);
    }
  }
  for (unsigned int c = 0; c < node.mNumChildren; ++c) {
    collect(scene, *node.mChildren[c], world, scale, merger, where);
  }
}

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext;
}

}  // namespace

object::TriangleMesh read_mesh_file(const std::filesystem::path& path, double scale,
                                    const char* what) {
  const std::string where = fmt::format("{} file {}", what, path.string());
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw InvalidInput(fmt::format("{}: scale must be finite and > 0, got {}", where, scale));
  }
  const std::string ext = lower_extension(path);
  if (ext != ".obj" && ext != ".stl" && ext != ".ply" && ext != ".off") {
    throw InvalidInput(fmt::format(
        "{}: unsupported extension '{}'; supported: .obj, .stl, .ply, .off", where, ext));
  }
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InvalidInput(fmt::format("{}: cannot open (no such file)", where));
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InvalidInput(fmt::format("{}: cannot open (not a regular file)", where));
  }

  // assimp 5.2's PLY and OFF readers hang, crash or clamp indices on malformed files: check first.
  if (ext == ".ply" || ext == ".off") {
    const std::string bytes = read_text_file(path, what);
    const std::string why = ext == ".ply" ? internal::check_ply(bytes) : internal::check_off(bytes);
    if (!why.empty()) throw InvalidInput(fmt::format("{}: cannot parse ({})", where, why));
  }

  // No DefaultLogger is created, so assimp logs to its silent NullLogger.
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr) {
    throw InvalidInput(fmt::format("{}: cannot parse ({})", where, importer.GetErrorString()));
  }
  if (scene->mRootNode == nullptr) {
    throw InvalidInput(fmt::format("{}: contains no triangles", where));
  }

  Merger merger;
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), scale, merger, where);
  if (merger.faces.empty()) {
    throw InvalidInput(
        fmt::format("{}: contains no triangles{}", where,
                    merger.dropped_degenerate > 0
                        ? fmt::format(" ({} degenerate ones dropped)", merger.dropped_degenerate)
                        : std::string()));
  }

  // Keep only vertices that a kept face uses (dropped degenerate faces may leave some unused),
  // numbered in order of first use.
  std::vector<int> new_index(merger.positions.size(), -1);
  std::vector<std::size_t> kept;
  object::FaceMatrix faces(static_cast<Eigen::Index>(merger.faces.size()), 3);
  for (std::size_t f = 0; f < merger.faces.size(); ++f) {
    for (std::size_t c = 0; c < 3; ++c) {
      const auto old = static_cast<std::size_t>(merger.faces[f][c]);
      if (new_index[old] < 0) {
        new_index[old] = static_cast<int>(kept.size());
        kept.push_back(old);
      }
      faces(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(c)) = new_index[old];
    }
  }
  PointMatrix vertices(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const auto& p = merger.positions[kept[i]];
    vertices.row(static_cast<Eigen::Index>(i)) << p[0], p[1], p[2];
  }
  return object::TriangleMesh(std::move(vertices), std::move(faces));
}

}  // namespace softgrasp::io
