#include "softgrasp/io/inventor.hpp"

#include <Inventor/SbLinear.h>
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoIndexedShape.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoNonIndexedShape.h>
#include <Inventor/nodes/SoQuadMesh.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>
#include <Inventor/nodes/SoTriangleStripSet.h>
#include <Inventor/nodes/SoVertexProperty.h>
#include <Inventor/nodes/SoVertexShape.h>
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <utility>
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

// Node instances a traversal of the graph may visit (a shared node counts each time it is used):
// far above any hand or object model, and a bound on DEF/USE graphs that expand exponentially.
constexpr std::int64_t kMaxNodeInstances = 4'000'000;

std::string node_label(const SoNode* node) {
  const char* type = node->getTypeId().getName().getString();
  const char* name = node->getName().getString();
  return name != nullptr && *name != '\0' ? fmt::format("{} '{}'", type, name) : std::string(type);
}

// Coin reads a graph that may contain itself (a DEF used inside its own definition) or expand
// without bound; any action would recurse forever. An iterative depth-first walk over the
// groups' children finds both before anything is traversed. Returns the reason, or "".
std::string check_graph(SoNode* root) {
  std::vector<std::pair<SoNode*, int>> stack = {{root, 0}};  // node, next child
  std::set<const SoNode*> on_stack = {root};
  std::int64_t instances = 1;
  while (!stack.empty()) {
    auto& [node, next] = stack.back();
    const bool group = node->isOfType(SoGroup::getClassTypeId());
    auto* g = group ? static_cast<SoGroup*>(node) : nullptr;
    if (g == nullptr || next >= g->getNumChildren()) {
      on_stack.erase(node);
      stack.pop_back();
      continue;
    }
    SoNode* child = g->getChild(next++);
    if (on_stack.count(child) != 0) {
      return fmt::format("the scene graph contains itself: {} is inside its own children",
                         node_label(child));
    }
    if (++instances > kMaxNodeInstances) {
      return fmt::format(
          "the scene graph expands to more than {} node instances (shared "
          "nodes used over and over)",
          kMaxNodeInstances);
    }
    on_stack.insert(child);
    stack.emplace_back(child, 0);
  }
  return {};
}

struct ShapeCheck {
  std::string error;  // the first problem found
};

// Checks each shape's indices and counts against the coordinates (and normals) in scope before
// Coin generates triangles from them: Coin reads past its arrays on an out-of-range index.
SoCallbackAction::Response check_shape(void* data, SoCallbackAction* action, const SoNode* node) {
  auto* check = static_cast<ShapeCheck*>(data);
  if (!check->error.empty()) return SoCallbackAction::ABORT;
  std::int64_t coordinates = action->getNumCoordinates();
  std::int64_t normals = action->getNumNormals();
  if (node->isOfType(SoVertexShape::getClassTypeId())) {
    const SoNode* vp = static_cast<const SoVertexShape*>(node)->vertexProperty.getValue();
    if (vp != nullptr && vp->isOfType(SoVertexProperty::getClassTypeId())) {
      const auto* p = static_cast<const SoVertexProperty*>(vp);
      if (p->vertex.getNum() > 0) coordinates = p->vertex.getNum();
      if (p->normal.getNum() > 0) normals = p->normal.getNum();
    }
  }
  const auto fail = [&](std::string why) {
    check->error = fmt::format("{}: {}", node_label(node), why);
    return SoCallbackAction::ABORT;
  };
  if (node->isOfType(SoIndexedShape::getClassTypeId())) {
    const auto* shape = static_cast<const SoIndexedShape*>(node);
    const auto indices = [&](const SoMFInt32& field, const char* name, std::int64_t count,
                             const char* what) -> std::string {
      for (int k = 0; k < field.getNum(); ++k) {
        const std::int64_t v = field[k];
        if (v < -1 || v >= count) {
          return fmt::format("{}[{}] = {} is outside the {} {} in scope", name, k, v, count, what);
        }
      }
      return {};
    };
    if (auto why = indices(shape->coordIndex, "coordIndex", coordinates, "points"); !why.empty()) {
      return fail(why);
    }
    if (shape->normalIndex.getNum() > 0) {
      if (auto why = indices(shape->normalIndex, "normalIndex", normals, "normals"); !why.empty()) {
        return fail(why);
      }
    }
    if (shape->textureCoordIndex.getNum() > 0) {
      if (auto why = indices(shape->textureCoordIndex, "textureCoordIndex",
                             action->getNumTextureCoordinates(), "texture coordinates");
          !why.empty()) {
        return fail(why);
      }
    }
    return SoCallbackAction::CONTINUE;
  }
  if (node->isOfType(SoNonIndexedShape::getClassTypeId())) {
    const std::int64_t start = static_cast<const SoNonIndexedShape*>(node)->startIndex.getValue();
    if (start < 0 || start > coordinates) {
      return fail(
          fmt::format("startIndex {} is outside the {} points in scope", start, coordinates));
    }
    const SoMFInt32* counts = nullptr;
    if (node->isOfType(SoFaceSet::getClassTypeId())) {
      counts = &static_cast<const SoFaceSet*>(node)->numVertices;
    } else if (node->isOfType(SoTriangleStripSet::getClassTypeId())) {
      counts = &static_cast<const SoTriangleStripSet*>(node)->numVertices;
    } else if (node->isOfType(SoLineSet::getClassTypeId())) {
      counts = &static_cast<const SoLineSet*>(node)->numVertices;
    }
    std::int64_t used = 0;
    if (counts != nullptr) {
      for (int k = 0; k < counts->getNum(); ++k) {
        const std::int64_t n = (*counts)[k];
        if (n == -1 && k == counts->getNum() - 1) break;  // "the rest"
        if (n < 0) return fail(fmt::format("numVertices[{}] = {} is negative", k, n));
        used += n;
      }
    } else if (node->isOfType(SoQuadMesh::getClassTypeId())) {
      const auto* q = static_cast<const SoQuadMesh*>(node);
      const std::int64_t rows = q->verticesPerColumn.getValue();
      const std::int64_t columns = q->verticesPerRow.getValue();
      if (rows < 0 || columns < 0) {
        return fail(
            fmt::format("verticesPerColumn {} and verticesPerRow {} must be >= 0", rows, columns));
      }
      used = rows * columns;
    }
    if (start + used > coordinates) {
      return fail(
          fmt::format("uses {} points from {} but only {} are in scope", used, start, coordinates));
    }
  }
  return SoCallbackAction::CONTINUE;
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
    // validate what Coin returned before any action generates triangles from it
    std::string problem = check_graph(root);
    if (problem.empty()) {
      ShapeCheck check;
      SoCallbackAction validation;
      validation.addPreCallback(SoShape::getClassTypeId(), check_shape, &check);
      validation.apply(root);
      problem = check.error;
    }
    if (!problem.empty()) {
      root->unref();
      throw InvalidInput(fmt::format("{} file {}: {}", what, name, problem));
    }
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
