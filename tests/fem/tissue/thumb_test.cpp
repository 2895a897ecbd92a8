#include "softgrasp/fem/tissue/thumb.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/tissue/surface_capping.hpp"

namespace softgrasp::fem {
namespace {

// Every undirected edge used exactly once in each direction (an independent closedness check).
bool closed_and_oriented(const SurfaceTriangles& s) {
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

void expect_throws_with(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one containing: " << text;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(FemThumb, OuterSurfaceIsClosedWithThePadRadii) {
  const ThumbAnatomy t;
  const SurfaceTriangles s = thumb_outer_surface(t, 5);
  EXPECT_EQ(s.vertices.rows(), 10 * 1024 + 2);
  EXPECT_EQ(s.faces.rows(), 20 * 1024);
  EXPECT_TRUE(closed_and_oriented(s));
  EXPECT_GT(enclosed_volume(s), 0.0);
  // the pad centre is vertex 1, at (base_fraction·L, 0, −pad_fraction·D)
  const Vec3 pad = s.vertices.row(1).transpose();
  EXPECT_NEAR(pad.x(), t.base_fraction * t.length, 1e-15);
  EXPECT_NEAR(pad.y(), 0.0, 1e-15);
  EXPECT_NEAR(pad.z(), -t.pad_fraction * t.depth, 1e-15);
  // least-squares quadric z − z_pad = αx² + βy² + γxy over the vertices within 1.5 mm of the pad
  // centre: ρ₁ = 1/(2α), ρ₂ = 1/(2β). Higher-order terms are of relative size (r/A_pad)² ≈ 1.7 %
  // at r = 1.5 mm, so the radii are checked to 4 %.
  Eigen::MatrixXd A(0, 3);
  Eigen::VectorXd b(0);
  for (Eigen::Index i = 0; i < s.vertices.rows(); ++i) {
    const Vec3 d = s.vertices.row(i).transpose() - pad;
    if (d.head<2>().norm() > 1.5e-3 || d.z() > 1e-3) continue;
    A.conservativeResize(A.rows() + 1, 3);
    b.conservativeResize(b.rows() + 1);
    A.row(A.rows() - 1) << d.x() * d.x(), d.y() * d.y(), d.x() * d.y();
    b(b.rows() - 1) = d.z();
  }
  ASSERT_GE(A.rows(), 10);
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  EXPECT_NEAR(1.0 / (2.0 * c(0)), t.pad_radius_along, 0.04 * t.pad_radius_along);
  EXPECT_NEAR(1.0 / (2.0 * c(1)), t.pad_radius_across, 0.04 * t.pad_radius_across);
  // mirror symmetry y → −y of the vertex set
  for (Eigen::Index i = 0; i < s.vertices.rows(); i += 97) {
    Vec3 m = s.vertices.row(i).transpose();
    m.y() = -m.y();
    EXPECT_LT((s.vertices.rowwise() - m.transpose()).rowwise().norm().minCoeff(), 1e-12);
  }
  // the body spans x ∈ [0, L], depth D, width W (extremes reached at icosphere vertices)
  EXPECT_NEAR(s.vertices.col(0).minCoeff(), 0.0, 1e-15);
  EXPECT_NEAR(s.vertices.col(0).maxCoeff(), t.length, 1e-15);
  EXPECT_NEAR(s.vertices.col(2).maxCoeff() - s.vertices.col(2).minCoeff(), t.depth, 1e-15);
  EXPECT_LE(s.vertices.col(1).maxCoeff(), 0.5 * t.width + 1e-15);
  EXPECT_GT(s.vertices.col(1).maxCoeff(), 0.5 * t.width * 0.999);
}

TEST(FemThumb, ParametricLevel0MeshesBetweenSkinAndBone) {
  ParametricThumbOptions o;
  const ThumbModel m = make_parametric_thumb(o);
  // level 0: 286 nodes / 1097 tets on this machine's gmsh (the paper's CT thumb: 332 / 1007)
  EXPECT_GT(m.mesh.num_nodes(), 200);
  EXPECT_LT(m.mesh.num_nodes(), 450);
  EXPECT_GT(m.mesh.num_tets(), 700);
  EXPECT_LT(m.mesh.num_tets(), 1500);
  // the fixed nodes are exactly the bone's 42 vertices: on the ellipsoid to round-off
  ASSERT_EQ(m.mesh.fixed_nodes().size(), 42u);
  const ThumbAnatomy& t = o.anatomy;
  const Vec3 c(t.bone_offset, 0.0, t.bone_height);
  const Vec3 a(t.bone_length / 2, t.bone_width / 2, t.bone_depth / 2);
  for (int n : m.mesh.fixed_nodes()) {
    const Vec3 q = (m.mesh.nodes().row(n).transpose() - c).cwiseQuotient(a);
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  }
  // Σ tet volumes = divergence-theorem volume between the two surfaces (the input triangles are
  // the boundary faces, so only round-off separates them)
  const double expected = enclosed_volume(m.outer) - enclosed_volume(m.bone);
  EXPECT_NEAR(m.mesh.volume(), expected, 1e-12 * expected);
  EXPECT_EQ(m.tet_layer, std::vector<int>(static_cast<std::size_t>(m.mesh.num_tets()), 0));
  EXPECT_NEAR(m.pad_point.z(), -t.pad_fraction * t.depth, 1e-15);
  EXPECT_EQ(m.pad_normal, -Vec3::UnitZ());
  EXPECT_EQ(m.nail_normal, Vec3::UnitZ());
  // deterministic: a rerun is bit-identical
  const ThumbModel again = make_parametric_thumb(o);
  EXPECT_EQ(again.mesh.nodes(), m.mesh.nodes());
  EXPECT_EQ(again.mesh.tets(), m.mesh.tets());
}

TEST(FemThumb, Level1IsFinerWithTheSameVolumeBounds) {
  ParametricThumbOptions o;
  o.level = 1;
  const ThumbModel m = make_parametric_thumb(o);
  EXPECT_EQ(m.mesh.fixed_nodes().size(), 162u);
  EXPECT_EQ(m.outer.vertices.rows(), 642);
  EXPECT_GT(m.mesh.num_nodes(), 900);
  const double expected = enclosed_volume(m.outer) - enclosed_volume(m.bone);
  EXPECT_NEAR(m.mesh.volume(), expected, 1e-12 * expected);
  std::printf("level 1: %ld nodes, %ld tets\n", static_cast<long>(m.mesh.num_nodes()),
              static_cast<long>(m.mesh.num_tets()));
}

TEST(FemThumb, SkinLayerIsTheTetsNearTheOuterSurface) {
  ParametricThumbOptions o;
  o.skin_thickness = 1.5e-3;
  const ThumbModel m = make_parametric_thumb(o);
  int skin = 0;
  for (Eigen::Index k = 0; k < m.mesh.num_tets(); ++k) {
    Vec3 g = Vec3::Zero();
    for (int j = 0; j < 4; ++j) g += m.mesh.nodes().row(m.mesh.tets()(k, j)).transpose() / 4.0;
    // brute-force distance to the outer surface, sampled densely on its faces (barycentric grid
    // of 21 points per face, exact to ≈ h/6 — so only tets clearly inside or outside the layer
    // are compared)
    double d = 1e9;
    for (Eigen::Index f = 0; f < m.outer.faces.rows(); ++f) {
      const Vec3 p0 = m.outer.vertices.row(m.outer.faces(f, 0)).transpose();
      const Vec3 p1 = m.outer.vertices.row(m.outer.faces(f, 1)).transpose();
      const Vec3 p2 = m.outer.vertices.row(m.outer.faces(f, 2)).transpose();
      for (int i = 0; i <= 5; ++i)
        for (int j = 0; i + j <= 5; ++j)
          d = std::min(d, (p0 + (p1 - p0) * i / 5.0 + (p2 - p0) * j / 5.0 - g).norm());
    }
    const int layer = m.tet_layer[static_cast<std::size_t>(k)];
    skin += layer;
    if (d < 1.0e-3) {
      EXPECT_EQ(layer, 1) << "tet " << k << " at " << d;
    }
    if (d > 2.5e-3) {
      EXPECT_EQ(layer, 0) << "tet " << k << " at " << d;
    }
  }
  EXPECT_GT(skin, 0);
  EXPECT_LT(skin, m.mesh.num_tets());
}

TEST(FemThumb, RejectsInvalidAnatomyAndOptions) {
  auto with = [](auto edit) {
    ThumbAnatomy t;
    edit(t);
    return t;
  };
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.length = 0; })); }, "length");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.width = -1; })); }, "width");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.depth = NAN; })); }, "depth");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.pad_fraction = 1; })); },
                     "pad_fraction");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.base_fraction = 0; })); },
                     "base_fraction");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.pad_radius_along = 0; })); },
                     "pad_radius_along");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.pad_radius_along = 0.1; })); },
                     "pad_radius_along");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.pad_radius_across = 0.05; })); },
                     "pad_radius_across");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.nail_exponent = 1.5; })); },
                     "nail_exponent");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.bone_length = 0; })); },
                     "bone_length");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.bone_width = 0; })); },
                     "bone_width");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.bone_depth = 0; })); },
                     "bone_depth");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.bone_offset = INFINITY; })); },
                     "bone_offset");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.bone_height = 0.005; })); },
                     "reaches the outer surface");
  expect_throws_with([&] { validate(with([](ThumbAnatomy& t) { t.bone_length = 0.03; })); },
                     "reaches the outer surface");
  expect_throws_with([] { thumb_outer_surface({}, 7); }, "subdivisions");
  expect_throws_with([] { thumb_bone_surface({}, -1); }, "subdivisions");
  ParametricThumbOptions o;
  o.level = 3;
  expect_throws_with([&] { make_parametric_thumb(o); }, "level");
  o = {};
  o.element_size = -1;
  expect_throws_with([&] { make_parametric_thumb(o); }, "element_size");
  o = {};
  o.skin_thickness = 0.0;
  expect_throws_with([&] { make_parametric_thumb(o); }, "skin_thickness");
  o = {};
  o.gmsh_executable = "/nonexistent/gmsh";
  expect_throws_with([&] { make_parametric_thumb(o); }, "gmsh");
}

// An axis-aligned box surface [−1, 1]³·h, outward triangles.
SurfaceTriangles box(double h) {
  SurfaceTriangles s;
  s.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    s.vertices.row(i) << h * ((i & 1) ? 1 : -1), h * ((i & 2) ? 1 : -1), h * ((i & 4) ? 1 : -1);
  }
  s.faces.resize(12, 3);
  s.faces << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4,
      6, 1, 3, 5, 3, 7, 5;
  return s;
}

TEST(FemThumb, PointInsideSurfaceMatchesTheBox) {
  const SurfaceTriangles s = box(1.0);
  ASSERT_TRUE(closed_and_oriented(s));
  EXPECT_NEAR(enclosed_volume(s), 8.0, 1e-14);
  for (int i = -6; i <= 6; ++i) {
    for (int j = -6; j <= 6; ++j) {
      const Vec3 p(0.31 * i, 0.29 * j, 0.17 * (i - j));
      const bool inside = p.cwiseAbs().maxCoeff() < 1.0;
      EXPECT_EQ(point_inside_surface(s, p), inside) << p.transpose();
    }
  }
}

TEST(FemThumb, FromSurfaceFitsAnEllipsoidalBone) {
  // outer: an ellipsoid (semi-axes 15, 10, 8 mm) from the thumb's icosphere; the fitted bone is
  // the equivalent ellipsoid (same second moments = the ellipsoid itself, up to faceting) scaled
  // by bone_scale 0.5, so its extent along each axis is ≈ half the outer one (faceting of the
  // 642-vertex outer surface: < 1 %; checked to 3 %)
  SurfaceTriangles outer = thumb_bone_surface(ThumbAnatomy{}, 3);
  const Vec3 axes(0.015, 0.010, 0.008);
  const ThumbAnatomy t;
  const Vec3 c0(t.bone_offset, 0.0, t.bone_height);
  const Vec3 a0(t.bone_length / 2, t.bone_width / 2, t.bone_depth / 2);
  for (Eigen::Index i = 0; i < outer.vertices.rows(); ++i) {
    const Vec3 u = (outer.vertices.row(i).transpose() - c0).cwiseQuotient(a0);
    outer.vertices.row(i) = axes.cwiseProduct(u).transpose();
  }
  ThumbFromSurfaceOptions o;
  o.element_size = 3e-3;
  o.bone_clearance = 0.0;
  const ThumbModel m = make_thumb_from_surface(outer, o);
  const Vec3 extent =
      0.5 * (m.bone.vertices.colwise().maxCoeff() - m.bone.vertices.colwise().minCoeff());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(extent(k), 0.5 * axes(k), 0.03 * 0.5 * axes(k));
  EXPECT_NEAR(m.pad_point.z(), -0.008, 1e-15);  // farthest along −z
  EXPECT_NEAR(m.pad_normal.z(), -1.0, 1e-12);
  EXPECT_EQ(m.nail_normal, -m.pad_normal);
  const double expected = enclosed_volume(m.outer) - enclosed_volume(m.bone);
  EXPECT_NEAR(m.mesh.volume(), expected, 1e-12 * expected);
  EXPECT_EQ(m.mesh.fixed_nodes().size(), static_cast<std::size_t>(m.bone.vertices.rows()));

  // a given bone outside is rejected; options out of range are rejected
  ThumbFromSurfaceOptions bad = o;
  SurfaceTriangles far = box(0.001);
  far.vertices.col(0).array() += 0.02;
  bad.bone = far;
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "not inside");
  bad = o;
  bad.bone_scale = 1.0;
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "bone_scale");
  bad = o;
  bad.bone_clearance = -1.0;
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "bone_clearance");
  bad = o;
  bad.bone_clearance = 0.01;
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "no ellipsoidal bone fits");
  bad = o;
  bad.bone_subdivisions = 6;
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "subdivisions");
  bad = o;
  bad.pad_direction = Vec3::Zero();
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "pad_direction");
  bad = o;
  bad.element_size = 0.0;
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "element_size");
  bad = o;
  bad.skin_thickness = -1.0;
  expect_throws_with([&] { make_thumb_from_surface(outer, bad); }, "skin_thickness");
  SurfaceTriangles open = outer;
  open.faces.conservativeResize(open.faces.rows() - 1, 3);
  expect_throws_with([&] { make_thumb_from_surface(open, o); }, "closed");
  SurfaceTriangles flipped = outer;
  flipped.faces.col(1).swap(flipped.faces.col(2));
  expect_throws_with([&] { make_thumb_from_surface(flipped, o); }, "enclosed volume");
}

// A unit-sphere surface with the cap z > 0.6 removed: one boundary loop (planar: a circle).
SurfaceTriangles open_sphere() {
  const SurfaceTriangles s = thumb_bone_surface(ThumbAnatomy{}, 2);
  SurfaceTriangles out;
  out.vertices = s.vertices;
  int kept = 0;
  out.faces.resize(s.faces.rows(), 3);
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    double zmax = -1e9;
    for (int k = 0; k < 3; ++k) zmax = std::max(zmax, s.vertices(s.faces(f, k), 2));
    if (zmax > 0.0025) continue;
    out.faces.row(kept++) = s.faces.row(f);
  }
  out.faces.conservativeResize(kept, 3);
  return out;
}

TEST(FemSurfaceCapping, CapsAPlanarLoopIntoAClosedSurface) {
  const SurfaceTriangles open = open_sphere();
  const SurfaceBoundary b = surface_boundary(open);
  ASSERT_EQ(b.loops.size(), 1u);
  EXPECT_EQ(b.boundary_edges, static_cast<int>(b.loops[0].size()));
  EXPECT_EQ(b.non_manifold_edges, 0);
  const CappedSurface c = cap_open_surface(open);
  EXPECT_EQ(c.loops, 1);
  EXPECT_EQ(c.boundary_edges, b.boundary_edges);
  EXPECT_TRUE(closed_and_oriented(c.surface));
  EXPECT_EQ(c.surface.faces.rows(), open.faces.rows() + b.boundary_edges - 2);
  EXPECT_EQ(c.cap_faces, std::vector<int>{b.boundary_edges - 2});
  // the cap closes the loop: the volume equals that of the same surface with an exact flat cap
  // at the loop, so it lies between the open-sphere hull with and without the removed dome;
  // sanity: positive and below the full ellipsoid's polyhedral volume
  EXPECT_LT(enclosed_volume(c.surface), enclosed_volume(thumb_bone_surface(ThumbAnatomy{}, 2)));
  EXPECT_GT(enclosed_volume(c.surface), 0.0);
  // capping an already closed surface, a non-planar loop, too few vertices, bad options
  expect_throws_with([] { cap_open_surface(thumb_bone_surface(ThumbAnatomy{}, 1)); },
                     "already closed");
  CapOptions strict;
  strict.planarity_tolerance = 0.0;
  SurfaceTriangles bent = open;
  bent.vertices(b.loops[0][0], 2) += 0.002;
  expect_throws_with([&] { cap_open_surface(bent, strict); }, "not planar enough");
  CapOptions many;
  many.min_loop_vertices = 1000;
  expect_throws_with([&] { cap_open_surface(open, many); }, "fewer than");
  CapOptions bad;
  bad.planarity_tolerance = 2.0;
  expect_throws_with([&] { cap_open_surface(open, bad); }, "planarity_tolerance");
  bad = {};
  bad.min_loop_vertices = 2;
  expect_throws_with([&] { cap_open_surface(open, bad); }, "min_loop_vertices");
  SurfaceTriangles out_of_range = open;
  out_of_range.faces(0, 0) = 100000;
  expect_throws_with([&] { cap_open_surface(out_of_range); }, "out of");
  // a loop whose projection self-intersects: swap two far-apart loop vertices' positions
  SurfaceTriangles tangled = open;
  const std::vector<int>& L = b.loops[0];
  const Eigen::RowVector3d p0 = open.vertices.row(L[0]);
  tangled.vertices.row(L[0]) = open.vertices.row(L[L.size() / 2]);
  tangled.vertices.row(L[L.size() / 2]) = p0;
  expect_throws_with([&] { cap_open_surface(tangled); }, "not a simple polygon");
}

}  // namespace
}  // namespace softgrasp::fem
