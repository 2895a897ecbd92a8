#include "softgrasp/io/inventor.hpp"

#include <Inventor/SbLinear.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "softgrasp/core/error.hpp"

namespace softgrasp::io {
namespace {

std::mutex& coin_mutex() {
  static std::mutex mutex;
  return mutex;
}

void collect_read_error(const SoError* error, void* data) {
  auto* messages = static_cast<std::string*>(data);
  if (messages->empty()) *messages = error->getDebugString().getString();
}

struct Collector {
  std::map<std::array<double, 3>, int> index;
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> faces;

  int add(const SbVec3f& p) {
    const std::array<double, 3> key{p[0], p[1], p[2]};
    const auto [it, inserted] = index.emplace(key, static_cast<int>(vertices.size()));
    if (inserted) vertices.push_back(key);
    return it->second;
  }
};

void on_triangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* v1,
                 const SoPrimitiveVertex* v2, const SoPrimitiveVertex* v3) {
  auto* collector = static_cast<Collector*>(data);
  const SbMatrix& model = action->getModelMatrix();
  std::array<int, 3> face{};
  const SoPrimitiveVertex* corners[3] = {v1, v2, v3};
  for (int k = 0; k < 3; ++k) {
    SbVec3f world;
    model.multVecMatrix(corners[k]->getPoint(), world);
    face[static_cast<std::size_t>(k)] = collector->add(world);
  }
  collector->faces.push_back(face);
}

}  // namespace

object::TriangleMesh read_inventor_file(const std::filesystem::path& path, double scale,
                                        const char* what) {
  const std::string name = path.string();
  if (!std::isfinite(scale) || scale <= 0.0) {
    throw InvalidInput(fmt::format("{} file {}: scale must be > 0, got {}", what, name, scale));
  }
  if (!std::filesystem::is_regular_file(path)) {
    throw InvalidInput(fmt::format("{} file {}: no such file", what, name));
  }
  Collector collector;
  {
    const std::lock_guard<std::mutex> lock(coin_mutex());
    static std::once_flag init;
    std::call_once(init, [] { SoDB::init(); });
    std::string read_error;
    SoErrorCB* old_handler = SoReadError::getHandlerCallback();
    void* old_data = SoReadError::getHandlerData();
    SoReadError::setHandlerCallback(collect_read_error, &read_error);
    SoInput input;
    SoSeparator* root = nullptr;
    if (input.openFile(name.c_str(), TRUE)) {
      root = SoDB::readAll(&input);
      input.closeFile();
    } else if (read_error.empty()) {
      read_error = "cannot open the file";
    }
    SoReadError::setHandlerCallback(old_handler, old_data);
    if (root == nullptr) {
      throw InvalidInput(fmt::format("{} file {}: cannot parse: {}", what, name,
                                     read_error.empty() ? "unknown Coin3D error" : read_error));
    }
    root->ref();
    SoCallbackAction action;
    action.addTriangleCallback(SoShape::getClassTypeId(), on_triangle, &collector);
    action.apply(root);
    root->unref();
  }

  // drop degenerate triangles (repeated or collinear corners), as TriangleMesh rejects them
  std::vector<std::array<int, 3>> kept;
  for (const auto& f : collector.faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) {
      const auto& v = collector.vertices[static_cast<std::size_t>(f[static_cast<std::size_t>(k)])];
      p[k] = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    const double longest = std::max(
        {(p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm()});
    if ((p[1] - p[0]).cross(p[2] - p[0]).norm() <= 1e-10 * longest) continue;
    kept.push_back(f);
  }
  if (kept.empty()) {
    throw InvalidInput(fmt::format("{} file {}: contains no triangles", what, name));
  }
  // keep only the vertices used by the kept triangles
  std::vector<int> remap(collector.vertices.size(), -1);
  int count = 0;
  for (const auto& f : kept) {
    for (int v : f) {
      if (remap[static_cast<std::size_t>(v)] < 0) remap[static_cast<std::size_t>(v)] = count++;
    }
  }
  PointMatrix vertices(count, 3);
  for (std::size_t v = 0; v < remap.size(); ++v) {
    if (remap[v] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      vertices(remap[v], k) = scale * collector.vertices[v][static_cast<std::size_t>(k)];
    }
  }
  object::FaceMatrix faces(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      faces(static_cast<Eigen::Index>(i), k) =
          remap[static_cast<std::size_t>(kept[i][static_cast<std::size_t>(k)])];
    }
  }
  return object::TriangleMesh(std::move(vertices), std::move(faces));
}

}  // namespace softgrasp::io
