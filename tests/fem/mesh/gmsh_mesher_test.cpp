#include "softgrasp/fem/mesh/gmsh_mesher.hpp"

#include <gtest/gtest.h>

#include "testing/tet_edges.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {
namespace {

namespace fs = std::filesystem;

// Icosphere of radius R: the icosahedron with each face split into 4, `levels` times, the new
// vertices pushed onto the sphere. Outward oriented, closed.
SurfaceTriangles icosphere(double radius, int levels, const Vec3& centre = Vec3::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
      const int index = static_cast<int>(v.size()) - 1;
      middle.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& [a, b, c] : f) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.push_back({a, ab, ca});
      next.push_back({b, bc, ab});
      next.push_back({c, ca, bc});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  SurfaceTriangles s;
  s.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) {
    s.vertices.row(static_cast<Eigen::Index>(i)) = (centre + radius * v[i]).transpose();
  }
  s.faces.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      s.faces(static_cast<Eigen::Index>(i), c) = f[i][static_cast<std::size_t>(c)];
  }
  return s;
}

// The smallest distance from the centre to a face plane (the polyhedron's inradius).
double inradius(const SurfaceTriangles& s, const Vec3& centre = Vec3::Zero()) {
  double r = 1e300;
  for (Eigen::Index f = 0; f < s.faces.rows(); ++f) {
    const Vec3 a = s.vertices.row(s.faces(f, 0)).transpose() - centre;
    const Vec3 b = s.vertices.row(s.faces(f, 1)).transpose() - centre;
    const Vec3 c = s.vertices.row(s.faces(f, 2)).transpose() - centre;
    r = std::min(r, std::abs(a.dot((b - a).cross(c - a).normalized())));
  }
  return r;
}

// A box [0, L]³ as 12 outward triangles.
SurfaceTriangles box(double L) {
  SurfaceTriangles s;
  s.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) {
    s.vertices.row(i) << L * (i & 1), L * ((i >> 1) & 1), L * ((i >> 2) & 1);
  }
  s.faces.resize(12, 3);
  s.faces << 0, 2, 1, 1, 2, 3,  // z = 0
      4, 5, 6, 5, 7, 6,         // z = L
      0, 1, 4, 1, 5, 4,         // y = 0
      2, 6, 3, 3, 6, 7,         // y = L
      0, 4, 2, 2, 4, 6,         // x = 0
      1, 3, 5, 3, 7, 5;         // x = L
  return s;
}

constexpr double kR = 0.010;  // outer radius (m)
constexpr double kCore = 0.005;

GmshMeshOptions shell_options() {
  GmshMeshOptions o;
  o.element_size = 1.5e-3;
  return o;
}

// Points the temporary directory of the mesher at a fresh folder for one test.
class ScopedTmpdir {
 public:
  explicit ScopedTmpdir(const std::string& name)
      : path_(fs::temp_directory_path() / ("softgrasp-gmsh-test-" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
    const char* old = std::getenv("TMPDIR");
    if (old) old_ = old;
    had_ = old != nullptr;
    setenv("TMPDIR", path_.c_str(), 1);
  }
  ~ScopedTmpdir() {
    if (had_) {
      setenv("TMPDIR", old_.c_str(), 1);
    } else {
      unsetenv("TMPDIR");
    }
    fs::remove_all(path_);
  }
  bool empty() const { return fs::is_empty(path_); }

 private:
  fs::path path_;
  std::string old_;
  bool had_ = false;
};

TEST(FemGmshMesher, SphereShellVolumeCoreAndDeterminism) {
  const SurfaceTriangles outer = icosphere(kR, 3);    // 1280 faces, 642 vertices
  const SurfaceTriangles core = icosphere(kCore, 2);  // 320 faces, 162 vertices
  ScopedTmpdir tmp("shell");
  const TetMesh mesh = mesh_with_gmsh(outer, core, shell_options());
  EXPECT_TRUE(tmp.empty()) << "temporary files left behind";

  // the input triangles are the boundary: the tet volume equals the polyhedral volume up to
  // round-off (sums of ~10⁴ tet volumes of ~1e-10 m³: 1e-12 relative)
  const double polyhedral = enclosed_volume(outer) - enclosed_volume(core);
  EXPECT_NEAR(mesh.volume(), polyhedral, 1e-12 * polyhedral);
  // against 4/3 π (R³ − r³): the faceted spheres lie between their inradius and radius, so the
  // volume lies in [4/3 π (ρ_o³ − r³), 4/3 π (R³ − ρ_c³)] (faceting error ≈ 1.2 % here)
  const double ball = 4.0 / 3.0 * std::numbers::pi;
  const double rho_o = inradius(outer), rho_c = inradius(core);
  EXPECT_GT(mesh.volume(), ball * (std::pow(rho_o, 3) - std::pow(kCore, 3)));
  EXPECT_LT(mesh.volume(), ball * (std::pow(kR, 3) - std::pow(rho_c, 3)));
  EXPECT_NEAR(mesh.volume(), ball * (std::pow(kR, 3) - std::pow(kCore, 3)),
              0.02 * ball * std::pow(kR, 3));

  // the fixed nodes are exactly the core's 162 vertices (on the r-sphere to round-off), and no
  // other node is that close to the centre
  EXPECT_EQ(mesh.fixed_nodes().size(), static_cast<std::size_t>(core.vertices.rows()));
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    const double r = mesh.nodes().row(i).norm();
    if (mesh.is_fixed(static_cast<int>(i))) {
      EXPECT_NEAR(r, kCore, 1e-15) << "fixed node " << i;
    } else {
      EXPECT_GT(r, kCore * (1.0 + 1e-9)) << "free node " << i;
    }
  }
  // interior nodes were created (element size 1.5 mm across a 5 mm thick shell)
  EXPECT_GT(mesh.num_nodes(), outer.vertices.rows() + core.vertices.rows());

  // bit-identical rerun
  const TetMesh again = mesh_with_gmsh(outer, core, shell_options());
  EXPECT_TRUE(mesh.nodes() == again.nodes());
  EXPECT_TRUE(mesh.tets() == again.tets());
  EXPECT_EQ(mesh.fixed_nodes(), again.fixed_nodes());
}

TEST(FemGmshMesher, ElementSizeAndRemeshing) {
  const SurfaceTriangles outer = icosphere(kR, 2);
  const SurfaceTriangles core = icosphere(kCore, 1);
  GmshMeshOptions o = shell_options();
  o.remesh_surface = true;
  o.element_size = 2e-3;
  const TetMesh coarse = mesh_with_gmsh(outer, core, o);
  o.element_size = 1e-3;
  const TetMesh fine = mesh_with_gmsh(outer, core, o);
  // halving h multiplies the node count by about 2³ (at least 4× allowing for the surface)
  EXPECT_GT(fine.num_nodes(), 4 * coarse.num_nodes());
  // re-triangulated vertices lie on the input facets, so the volume stays within the faceting
  // band of the input polyhedra: between their inradii and radii
  const double ball = 4.0 / 3.0 * std::numbers::pi;
  for (const TetMesh* m : {&coarse, &fine}) {
    EXPECT_GT(m->volume(), ball * (std::pow(inradius(outer), 3) - std::pow(kCore, 3)) * 0.995);
    EXPECT_LT(m->volume(), ball * (std::pow(kR, 3) - std::pow(inradius(core), 3)) * 1.005);
    for (int i : m->fixed_nodes()) {
      const double r = m->nodes().row(i).norm();
      EXPECT_GE(r, inradius(core) * (1.0 - 1e-9));
      EXPECT_LE(r, kCore * (1.0 + 1e-9));
    }
  }
  // the core surface was re-triangulated at h = 1 mm too: more fixed nodes than its 42 vertices
  EXPECT_GT(fine.fixed_nodes().size(), static_cast<std::size_t>(core.vertices.rows()));
}

// A refinement zone at one pole of the shell: edges there near its fine size, the far pole at
// the element size; the volume stays in the faceting band.
TEST(FemGmshMesher, RefinementZoneGradesTheMesh) {
  const SurfaceTriangles outer = icosphere(kR, 3);
  const SurfaceTriangles core = icosphere(kCore, 1);
  GmshMeshOptions o = shell_options();
  o.remesh_surface = true;
  o.element_size = 2.5e-3;
  o.refinement = RefinementZone{Vec3(0.0, 0.0, -kR), 0.6e-3, 1.5e-3, 0.5};
  const TetMesh m = mesh_with_gmsh(outer, core, o);
  const Vec3 pole(0.0, 0.0, -kR);
  const auto near =
      testing::mean_tet_edge(m, [&](const Vec3& c) { return (c - pole).norm() < 2e-3; });
  const auto far = testing::mean_tet_edge(m, [&](const Vec3& c) { return c.z() > kR - 3e-3; });
  ASSERT_GT(near.tets, 20);
  ASSERT_GT(far.tets, 5);
  // the field asks for 0.6..0.85 mm near the pole; gmsh's mean tet edge runs up to ≈ 1.4× its
  // target
  EXPECT_LT(near.mean, 1.5 * 0.85e-3);
  EXPECT_GT(far.mean, 2.0 * near.mean);
  const double ball = 4.0 / 3.0 * std::numbers::pi;
  EXPECT_GT(m.volume(), ball * (std::pow(inradius(outer), 3) - std::pow(kCore, 3)) * 0.995);
  EXPECT_LT(m.volume(), ball * (std::pow(kR, 3) - std::pow(inradius(core), 3)) * 1.005);
  // invalid zones are refused before gmsh runs
  for (auto bad : {RefinementZone{Vec3(NAN, 0, 0), 1e-3, 1e-3, 0.5},
                   RefinementZone{Vec3::Zero(), 0.0, 1e-3, 0.5},
                   RefinementZone{Vec3::Zero(), 3e-3, 1e-3, 0.5},  // finer than element_size
                   RefinementZone{Vec3::Zero(), 1e-3, -1.0, 0.5},
                   RefinementZone{Vec3::Zero(), 1e-3, 1e-3, 0.0}}) {
    o.refinement = bad;
    try {
      mesh_with_gmsh(outer, core, o);
      ADD_FAILURE();
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("refinement"), std::string::npos) << e.what();
    }
  }
}

TEST(FemGmshMesher, FixedPlaneOfABox) {
  constexpr double L = 0.004;
  GmshMeshOptions o;
  o.element_size = 1e-3;
  o.fixed_plane = FixedPlane{Vec3(0.0, 0.0, L), Vec3(0.0, 0.0, 2.0), 1e-12};
  const TetMesh mesh = mesh_with_gmsh(box(L), std::nullopt, o);
  // a box is its own polyhedron: the volume is L³ to round-off
  EXPECT_NEAR(mesh.volume(), L * L * L, 1e-12 * L * L * L);
  ASSERT_FALSE(mesh.fixed_nodes().empty());
  int on_top = 0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    const bool top = std::abs(mesh.nodes()(i, 2) - L) <= 1e-12;
    on_top += top ? 1 : 0;
    EXPECT_EQ(mesh.is_fixed(static_cast<int>(i)), top) << "node " << i;
  }
  // the kept top face has just its 4 corners (no surface remeshing)
  EXPECT_EQ(on_top, 4);
}

TEST(FemGmshMesher, RejectsBadSurfaces) {
  const SurfaceTriangles core = icosphere(kCore, 1);
  const GmshMeshOptions o = shell_options();
  auto expect_throw = [&](const SurfaceTriangles& outer, const std::string& needle) {
    try {
      mesh_with_gmsh(outer, core, o);
      ADD_FAILURE() << "no exception, expected " << needle;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("outer surface"), std::string::npos) << e.what();
    }
  };
  SurfaceTriangles open = icosphere(kR, 1);
  open.faces.conservativeResize(open.faces.rows() - 1, 3);
  expect_throw(open, "not a closed manifold surface");
  SurfaceTriangles flipped = icosphere(kR, 1);
  std::swap(flipped.faces(3, 0), flipped.faces(3, 1));
  expect_throw(flipped, "inconsistently oriented");
  SurfaceTriangles bad_index = icosphere(kR, 1);
  bad_index.faces(0, 0) = 1000;
  expect_throw(bad_index, "outside [0, 42)");
  SurfaceTriangles nan = icosphere(kR, 1);
  nan.vertices(5, 1) = std::nan("");
  expect_throw(nan, "vertex 5 is not finite");
  SurfaceTriangles degenerate = icosphere(kR, 1);
  degenerate.faces(2, 2) = degenerate.faces(2, 1);
  expect_throw(degenerate, "face 2 is degenerate");
  SurfaceTriangles tiny;
  tiny.vertices = icosphere(kR, 0).vertices;
  tiny.faces = icosphere(kR, 0).faces.topRows(3);
  expect_throw(tiny, "at least 4 faces, got 3");
  // the same checks on the core, named as such
  SurfaceTriangles open_core = core;
  open_core.faces.conservativeResize(core.faces.rows() - 2, 3);
  try {
    mesh_with_gmsh(icosphere(kR, 1), open_core, o);
    ADD_FAILURE() << "open core accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("core surface: not a closed"), std::string::npos)
        << e.what();
  }
}

TEST(FemGmshMesher, RejectsBadOptions) {
  const SurfaceTriangles outer = icosphere(kR, 1);
  const SurfaceTriangles core = icosphere(kCore, 1);
  GmshMeshOptions o = shell_options();
  o.element_size = 0.0;
  EXPECT_THROW(mesh_with_gmsh(outer, core, o), InvalidInput);
  o = shell_options();
  o.timeout_seconds = 0.0;
  EXPECT_THROW(mesh_with_gmsh(outer, core, o), InvalidInput);
  o = shell_options();
  try {
    mesh_with_gmsh(outer, std::nullopt, o);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("got neither"), std::string::npos) << e.what();
  }
  o.fixed_plane = FixedPlane{};
  try {
    mesh_with_gmsh(outer, core, o);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("got both"), std::string::npos) << e.what();
  }
  o.fixed_plane->normal = Vec3::Zero();
  EXPECT_THROW(mesh_with_gmsh(outer, std::nullopt, o), InvalidInput);
  // a plane that misses the body fixes nothing
  o.fixed_plane = FixedPlane{Vec3(0.0, 0.0, 2 * kR), Vec3::UnitZ(), 1e-9};
  try {
    mesh_with_gmsh(outer, std::nullopt, o);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("fixes no node"), std::string::npos) << e.what();
  }
  // a core sticking out of the outer surface's bounds
  try {
    mesh_with_gmsh(outer, icosphere(kCore, 1, Vec3(0.007, 0.0, 0.0)), shell_options());
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("core surface: must lie inside"), std::string::npos)
        << e.what();
  }
}

TEST(FemGmshMesher, GmshMissingOrFailing) {
  const SurfaceTriangles outer = icosphere(kR, 2);
  const SurfaceTriangles core = icosphere(kCore, 1);
  ScopedTmpdir tmp("fail");
  GmshMeshOptions o = shell_options();
  o.gmsh_executable = "/nonexistent/bin/gmsh";
  try {
    mesh_with_gmsh(outer, core, o);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("gmsh not found: /nonexistent/bin/gmsh"),
              std::string::npos)
        << e.what();
  }
  // not on PATH
  {
    const std::string old_path = std::getenv("PATH");
    setenv("PATH", "/nonexistent-softgrasp-dir", 1);
    try {
      find_gmsh();
      ADD_FAILURE();
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find("no executable \"gmsh\" on PATH"), std::string::npos)
          << e.what();
    }
    setenv("PATH", old_path.c_str(), 1);
  }
  EXPECT_NO_THROW(find_gmsh());
  // a program that fails without a message
  o.gmsh_executable = "/bin/false";
  try {
    mesh_with_gmsh(outer, core, o);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("gmsh failed (exit 1)"), std::string::npos) << e.what();
  }
  // gmsh's own error: a core inside the bounds that cuts through the outer surface
  o.gmsh_executable.clear();
  try {
    mesh_with_gmsh(outer, icosphere(0.004, 1, Vec3(0.004, 0.004, 0.004)), o);
    ADD_FAILURE();
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gmsh failed (exit 1) meshing outer surface: "), std::string::npos) << what;
    EXPECT_EQ(what.find("error summary"), std::string::npos) << what;
  }
  EXPECT_TRUE(tmp.empty()) << "temporary files left behind after errors";
}

}  // namespace
}  // namespace softgrasp::fem
