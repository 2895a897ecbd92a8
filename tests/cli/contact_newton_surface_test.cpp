// `softgrasp contact --surface sphere:R --material neo-hookean` (curved rigid bodies in the Newton
// solver) and `--finger FILE.stl --fixed-plane ...` (the mesher's fixed plane instead of a core),
// run in-process through softgrasp::cli::run and checked against the library calls.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "softgrasp/fem/mesh/gmsh_mesher.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "softgrasp/io/mesh_file.hpp"
#include "testing/cli_runner.hpp"

namespace softgrasp::cli {
namespace {

namespace fs = std::filesystem;
using softgrasp::testing::run_cli;

// The JSON of a neo-Hookean solve against a 10 mm ball equals NewtonContactSolver::solve(ball, d,
// options) on the mesh the CLI documents (hemisphere graded for the one-body Hertz radius at
// --resolution): the same code on the same doubles, so 1e-12 relative (the JSON keeps 17
// digits). The ball touches the pole from below and moves along the plane normal +z.
TEST(CliContactNewtonSurface, NeoHookeanBallMatchesTheLibrary) {
  const double R1 = 0.01, R2 = 0.01, E = 1e6, nu = 0.3, mu = 0.5, F = 0.03, h = 0.0002;
  const auto r = run_cli({"contact",   "--finger",    "sphere",     "--radius",     "0.01",
                          "--youngs",  "1e6",         "--poisson",  "0.3",          "--mu",
                          "0.5",       "--force",     "0.03",       "--resolution", "0.0002",
                          "--surface", "sphere:0.01", "--material", "neo-hookean",  "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  fem::SphereFingertipOptions o;
  o.radius = R1;
  o.contact_radius = std::min(R1, fem::hertz_sphere_on_plane(R1, E, nu, F).contact_radius);
  o.elements_across_contact = std::max(1.0, o.contact_radius / h);
  fem::NewtonContactSolver solver(fem::make_sphere_fingertip(o), fem::ElasticMaterial{E, nu});
  fem::NewtonContactOptions no;
  no.normal_force = F;
  no.friction_coefficient = mu;
  no.material_model = fem::MaterialModel::kNeoHookean;
  const fem::RigidSurface ball = fem::RigidSurface::sphere(Vec3(0, 0, -R1 - R2), R2);
  const fem::PlaneContactResult lib = solver.solve(ball, Vec3::UnitZ(), no);
  ASSERT_EQ(lib.status, fem::SolveStatus::kConverged);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_EQ(j["element"], "linear-tet");
  EXPECT_EQ(j["inputs"]["material"], "neo-hookean");
  EXPECT_EQ(j["rigid_body"]["shape"], "sphere");
  EXPECT_EQ(j["solver"]["name"], "newton");
  EXPECT_EQ(j["mesh"]["nodes"], solver.mesh().num_nodes());
  const auto near = [&](const char* key, double value) {
    EXPECT_NEAR(j[key].get<double>(), value, 1e-12 * std::abs(value)) << key;
  };
  near("approach", lib.approach);
  near("contact_area", lib.patch.area);
  near("contact_radius", lib.patch.contact_radius);
  near("max_torque", lib.patch.max_torque);
  near("e_z", lib.patch.e_z);
  near("torsional_friction", lib.patch.torsional_friction);
  near("peak_pressure", lib.patch.peak_pressure);
  EXPECT_EQ(j["iterations"], lib.iterations);
  EXPECT_EQ(j["contact_nodes"], lib.patch.nodes.size());
  EXPECT_NEAR(j["normal_force"].get<double>(), F, 1e-15);
  // and against two-body Hertz (1/R = 1/R1 + 1/R2): the curved solves' −1…−2 % plateau at ~3
  // elements across a (docs/fem.md), 4 % here
  const double a = fem::hertz_sphere_on_plane(1.0 / (1.0 / R1 + 1.0 / R2), E, nu, F).contact_radius;
  EXPECT_NEAR(j["hertz"]["contact_radius"].get<double>(), a, 1e-12 * a);
  EXPECT_NEAR(j["contact_radius"].get<double>() / a, 1.0, 0.04);
}

// A closed icosphere (R = 10 mm, 162 vertices) written as STL; `points` / `faces` as in the mesher.
void write_icosphere_stl(const fs::path& path, double R) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                          {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                          {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  auto unit = [](std::array<double, 3> p) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{p[0] / n, p[1] / n, p[2] / n};
  };
  for (auto& p : v) p = unit(p);
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < 2; ++level) {
    std::vector<std::array<int, 3>> next;
    std::vector<std::pair<std::pair<int, int>, int>> middle;
    auto mid = [&](int a, int b) {
      const std::pair<int, int> key(std::min(a, b), std::max(a, b));
      for (const auto& [k, index] : middle) {
        if (k == key) return index;
      }
      const auto& p = v[static_cast<std::size_t>(a)];
      const auto& q = v[static_cast<std::size_t>(b)];
      v.push_back(unit({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
      middle.emplace_back(key, static_cast<int>(v.size()) - 1);
      return static_cast<int>(v.size()) - 1;
    };
    for (const auto& [a, b, c] : f) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = std::move(next);
  }
  std::ofstream out(path);
  out << "solid s\n";
  for (const auto& tri : f) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int i : tri) {
      const auto& p = v[static_cast<std::size_t>(i)];
      out << fmt::format("vertex {:.17g} {:.17g} {:.17g}\n", R * p[0], R * p[1], R * p[2]);
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid s\n";
}

// --fixed-plane instead of --core: the CLI's mesh (input triangles kept, element size = a
// twentieth of the bounding-box diagonal) is mesh_with_gmsh with that FixedPlane, so node, tet
// and fixed-node counts equal the library's, every fixed node lies on or above the plane, and
// the solve converges at the prescribed force.
TEST(CliContactNewtonSurface, FixedPlaneMeshesASurfaceWithoutACore) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_contact_fixed_plane_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path stl = dir / "ball.stl";
  write_icosphere_stl(stl, 0.01);
  const auto r = run_cli({"contact", "--finger", stl.string(), "--fixed-plane",
                          "0,0,0.004,0,0,2,1e-9", "--youngs", "1e6", "--force", "0.01", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["normal_force"].get<double>(), 0.01, 1e-15);
  EXPECT_TRUE(j["inputs"]["core_file"].is_null());
  EXPECT_NEAR(j["inputs"]["fixed_plane"]["point"][2].get<double>(), 0.004, 1e-18);
  EXPECT_NEAR(j["inputs"]["fixed_plane"]["normal"][2].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(j["inputs"]["fixed_plane"]["tolerance"].get<double>(), 1e-9, 1e-24);

  const object::TriangleMesh surface = io::read_mesh_file(stl.string(), 1.0, "surface");
  fem::SurfaceTriangles outer{surface.vertices(), surface.faces()};
  fem::GmshMeshOptions o;
  const Eigen::RowVector3d extent =
      outer.vertices.colwise().maxCoeff() - outer.vertices.colwise().minCoeff();
  o.element_size = extent.norm() / 20.0;
  o.fixed_plane = fem::FixedPlane{Vec3(0, 0, 0.004), Vec3(0, 0, 2), 1e-9};
  const fem::TetMesh mesh = fem::mesh_with_gmsh(outer, std::nullopt, o);
  EXPECT_EQ(j["mesh"]["nodes"], mesh.num_nodes());
  EXPECT_EQ(j["mesh"]["tets"], mesh.num_tets());
  EXPECT_EQ(j["mesh"]["fixed_nodes"], mesh.fixed_nodes().size());
  ASSERT_GT(mesh.fixed_nodes().size(), 10u);
  for (int i : mesh.fixed_nodes()) EXPECT_GE(mesh.nodes()(i, 2), 0.004 - 1e-9);
  // the nodes below the plane are free
  std::size_t above = 0;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) above += mesh.nodes()(i, 2) >= 0.004 - 1e-9;
  EXPECT_EQ(above, mesh.fixed_nodes().size());
  fs::remove_all(dir);
}

TEST(CliContactNewtonSurface, Rejections) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"contact", "--fixed-plane", "0,0,0,0,0,1"},
       "--fixed-plane: only used with a surface --finger FILE.stl|.obj|.ply"},
      {{"contact", "--finger", "a.stl", "--core", "b.stl", "--fixed-plane", "0,0,0,0,0,1"},
       "--fixed-plane: give either --core or --fixed-plane, not both"},
      {{"contact", "--finger", "a.stl", "--fixed-plane", "0,0,0,0,1"},
       "--fixed-plane: must be X,Y,Z,NX,NY,NZ[,TOL]: 6 or 7 numbers (m), got \"0,0,0,0,1\""},
      {{"contact", "--finger", "a.stl", "--fixed-plane", "0,0,0,0,0,1,0,1"},
       "6 or 7 numbers (m), got \"0,0,0,0,0,1,0,1\""},
      {{"contact", "--finger", "a.stl", "--fixed-plane", "0,0,x,0,0,1"},
       "6 or 7 numbers (m), got \"0,0,x,0,0,1\""},
      {{"contact", "--finger", "a.stl", "--fixed-plane", "0,0,0,0,0,0"},
       "--fixed-plane: the normal NX,NY,NZ must be non-zero, got \"0,0,0,0,0,0\""},
      {{"contact", "--finger", "a.stl", "--fixed-plane", "0,0,0,0,0,1,-1e-3"},
       "--fixed-plane: the tolerance TOL must be >= 0 (m), got \"0,0,0,0,0,1,-1e-3\""},
      {{"contact", "--finger", "a.stl", "--fixed-plane", "0,0,0,0,0,1,nan"}, "--fixed-plane: "},
      {{"contact", "--finger", "a.stl"}, "or --fixed-plane X,Y,Z,NX,NY,NZ[,TOL]"},
      {{"contact", "--finger", "/nonexistent/a.stl", "--fixed-plane", "0,0,0,0,0,1"}, "--finger: "},
      {{"contact", "--surface", "sphere:0.01", "--material", "neo-hookean", "--coupled-friction",
        "--contact-method", "smoothed", "--json"},
       "--coupled-friction: with a curved --surface takes --contact-method active-set"},
  };
  for (const auto& [args, needle] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args.back();
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

}  // namespace
}  // namespace softgrasp::cli
