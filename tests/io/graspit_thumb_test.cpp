#include "softgrasp/io/graspit_thumb.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <utility>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/tissue/surface_capping.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"

namespace softgrasp::io {
namespace {

namespace fs = std::filesystem;
const fs::path kModels = fs::path(SOFTGRASP_SHARED_DIR) / "graspit-models";

// The shared GraspIt! files live beside the repository; a checkout without them skips.
#define SKIP_WITHOUT_GRASPIT_MODELS()                        \
  if (!fs::exists(kModels))                                  \
  GTEST_SKIP() << "GraspIt! models not found at " << kModels \
               << " (configure with -DSOFTGRASP_SHARED_DIR=...)"

// Every undirected edge used exactly once in each direction (independent of the capping code).
bool closed_and_oriented(const fem::SurfaceTriangles& s) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    for (int k = 0; k < 3; ++k) ++directed[{s.faces(f, k), s.faces(f, (k + 1) % 3)}];
  }
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) return false;
  }
  return true;
}

TEST(GraspitThumb, ReadsTheOpenThumbSurfaceInMetres) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const fem::SurfaceTriangles s = read_graspit_thumb_surface(graspit_thumb_path(kModels));
  // the count: about 411 vertices and 33 boundary edges, in one loop
  EXPECT_EQ(s.vertices.rows(), 411);
  EXPECT_EQ(s.faces.rows(), 787);
  const fem::SurfaceBoundary b = fem::surface_boundary(s);
  EXPECT_EQ(b.boundary_edges, 33);
  EXPECT_EQ(b.non_manifold_edges, 0);
  ASSERT_EQ(b.loops.size(), 1u);
  EXPECT_EQ(b.loops[0].size(), 33u);
  // mm → m: a distal thumb segment is a few centimetres long (the file spans 34 mm along z)
  const Eigen::RowVector3d extent =
      s.vertices.colwise().maxCoeff() - s.vertices.colwise().minCoeff();
  EXPECT_GT(extent.maxCoeff(), 0.02);
  EXPECT_LT(extent.maxCoeff(), 0.05);
  EXPECT_THROW(read_graspit_thumb_surface(kModels / "no_such_thumb.wrl"), InvalidInput);
}

TEST(GraspitThumb, CappedAndMeshedWithAFittedBone) {
  SKIP_WITHOUT_GRASPIT_MODELS();
  const fem::SurfaceTriangles s = read_graspit_thumb_surface(graspit_thumb_path(kModels));
  const fem::CappedSurface c = fem::cap_open_surface(s, {}, "thumb3.wrl");
  EXPECT_EQ(c.boundary_edges, 33);
  EXPECT_EQ(c.loops, 1);
  EXPECT_EQ(c.cap_faces, std::vector<int>{31});  // ear clipping: n − 2 triangles
  EXPECT_LT(c.loop_planarity[0], 0.25);          // measured 0.117
  EXPECT_TRUE(closed_and_oriented(c.surface));
  EXPECT_TRUE(fem::surface_boundary(c.surface).loops.empty());
  const double volume = fem::enclosed_volume(c.surface);
  EXPECT_GT(volume, 0.0);  // outward (measured 9.27 cm³)

  fem::ThumbFromSurfaceOptions o;
  o.element_size = 2.5e-3;
  o.outer_name = "thumb3.wrl";
  // the pad side of the GraspIt! link frame was not identified; −y only exercises the option
  o.pad_direction = -Vec3::UnitY();
  const fem::ThumbModel m = fem::make_thumb_from_surface(c.surface, o);
  // independent volumes: Σ tet volumes vs the divergence theorem on the two surfaces (the input
  // triangles are the tet mesh's boundary, so only round-off separates them)
  const double expected = volume - fem::enclosed_volume(m.bone);
  EXPECT_NEAR(m.mesh.volume(), expected, 1e-12 * expected);
  // the bone is inside, and its vertices are exactly the fixed nodes
  for (Eigen::Index i = 0; i < m.bone.vertices.rows(); ++i) {
    EXPECT_TRUE(fem::point_inside_surface(c.surface, m.bone.vertices.row(i).transpose()));
  }
  ASSERT_EQ(m.mesh.fixed_nodes().size(), static_cast<std::size_t>(m.bone.vertices.rows()));
  for (int n : m.mesh.fixed_nodes()) {
    const Eigen::RowVector3d p = m.mesh.nodes().row(n);
    EXPECT_LT((m.bone.vertices.rowwise() - p).rowwise().norm().minCoeff(), 1e-15);
  }
  EXPECT_NEAR(m.pad_point.y(), s.vertices.col(1).minCoeff(), 1e-15);
  EXPECT_NEAR(m.pad_normal.norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace softgrasp::io
