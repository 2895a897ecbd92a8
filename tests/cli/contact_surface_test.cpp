// `softgrasp contact --surface ...` (curved rigid bodies) and `--finger FILE.stl|.obj|.ply --core
// FILE` (surfaces meshed by gmsh), run in-process through softgrasp::cli::run.

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "testing/cli_runner.hpp"

namespace softgrasp::cli {
namespace {

namespace fs = std::filesystem;
using softgrasp::testing::run_cli;

constexpr double kRadius = 0.01;  // finger (hemisphere) radius R1 (m)
constexpr double kYoungs = 1e6;
constexpr double kPoisson = 0.3;
constexpr double kMu = 0.5;
constexpr double kForce = 0.03;

std::vector<std::string> sphere_args(const std::string& surface, const std::string& resolution) {
  return {"contact", "--finger",     "sphere",   "--radius",  "0.01",  "--youngs",
          "1e6",     "--poisson",    "0.3",      "--mu",      "0.5",   "--force",
          "0.03",    "--resolution", resolution, "--surface", surface, "--json"};
}

// Hertz written out here (independent of fem::hertz_*): a = (3FR/(4E*))^(1/3), E* = E/(1−ν²).
double hertz_radius(double R) {
  const double e_star = kYoungs / (1.0 - kPoisson * kPoisson);
  return std::cbrt(3.0 * kForce * R / (4.0 * e_star));
}

// Two-body Hertz (REFERENCES §3): a 10 mm rigid ball on the 10 mm hemisphere is a sphere of
// R = (1/R1 + 1/R2)⁻¹ = 5 mm on a plane (a/R = 0.09). The FEM's curved-body solve measures −0.8
// to −1.4 % in a and ≈ −2 % in τ_max on this mesh family (docs/fem.md); 3 % is the issue's target.
TEST(CliContactSurface, RigidBallMatchesTwoBodyHertz) {
  const auto r = run_cli(sphere_args("sphere:0.01", "0.00012"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double R = 1.0 / (1.0 / kRadius + 1.0 / 0.01);
  const double a = hertz_radius(R);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["hertz"]["radius"].get<double>(), R, 1e-15);
  EXPECT_NEAR(j["hertz"]["contact_radius"].get<double>(), a, 1e-12 * a);
  EXPECT_NEAR(j["contact_radius"].get<double>() / a, 1.0, 0.03) << j["contact_radius"];
  const double tau_hertz = 3.0 * std::numbers::pi / 16.0 * kMu * kForce * a;
  EXPECT_NEAR(j["max_torque"].get<double>() / tau_hertz, 1.0, 0.03) << j["max_torque"];
  EXPECT_EQ(j["inputs"]["surface"], "sphere:0.01");
  EXPECT_EQ(j["rigid_body"]["shape"], "sphere");
  // the ball touches the pole (0, 0, −R1) from below: centre (0, 0, −R1 − R2)
  EXPECT_NEAR(j["rigid_body"]["point"][2].get<double>(), -0.02, 1e-15);
  // against the plane the same mesh family gives the larger one-body radius (R = 10 mm)
  EXPECT_GT(j["contact_radius"].get<double>(), 0.9 * a);
  EXPECT_LT(j["contact_radius"].get<double>(), 0.9 * hertz_radius(kRadius));
}

// Elliptical Hertz: a 10 mm cylinder along x on the hemisphere has R = 10 mm along the axis and
// 5 mm across, so the patch is longer along x. √(ab) within 3 % (docs/fem.md: −0.5 to −1.2 % at
// 4–7 elements across); the aspect ratio from the hull extents only loosely (the hull is known
// to the node spacing): Hertz a/b = 1.586.
TEST(CliContactSurface, RigidCylinderGivesAnEllipticalPatch) {
  const auto r = run_cli(sphere_args("cylinder:0.01", "0.00012"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "converged");
  const double ab = j["hertz"]["contact_radius"].get<double>();
  EXPECT_NEAR(j["hertz"]["radius_across_axis"].get<double>(), 0.005, 1e-15);
  EXPECT_NEAR(j["contact_radius"].get<double>() / ab, 1.0, 0.03) << j["contact_radius"];
  double x_max = 0.0, y_max = 0.0;
  for (const auto& p : j["boundary"]) {
    x_max = std::max(x_max, std::abs(p[0].get<double>()));
    y_max = std::max(y_max, std::abs(p[1].get<double>()));
  }
  EXPECT_GT(x_max / y_max, 1.3);
  EXPECT_LT(x_max / y_max, 1.9);
  EXPECT_NEAR(j["rigid_body"]["direction"][0].get<double>(), 1.0, 1e-15);  // default axis e_x
}

TEST(CliContactSurface, Rejections) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"contact", "--surface", "cone:1"}, "--surface: must be plane, sphere:R or cylinder:R"},
      {{"contact", "--surface", "sphere:-1"}, "got \"sphere:-1\""},
      {{"contact", "--surface", "sphere"}, "got \"sphere\""},
      {{"contact", "--surface", "sphere:0.01:1,0,0"}, "got \"sphere:0.01:1,0,0\""},
      {{"contact", "--surface", "cylinder:0.01:1,0"}, "--surface: must be three numbers"},
      {{"contact", "--surface", "cylinder:0.01:0,0,1", "--force", "0.01"},
       "the cylinder axis must not be along the contact normal"},
      {{"contact", "--core", "core.stl"}, "--core: only used with a surface --finger"},
      {{"contact", "--finger", "outer.stl"}, "--core: required with a surface --finger"},
      {{"contact", "--finger", "outer.step"}, "--finger: must be sphere, pad, a Gmsh mesh"},
      {{"contact", "--finger", "/nonexistent/outer.stl", "--core", "/nonexistent/core.stl"},
       "--finger: "},
  };
  for (const auto& [args, needle] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.status, 2) << args.back();
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

// Icosphere (outward, closed) of radius R, `levels` 4-splits of the icosahedron.
std::pair<std::vector<std::array<double, 3>>, std::vector<std::array<int, 3>>> icosphere(
    double R, int levels) {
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
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (const auto it = middle.find(key); it != middle.end()) return it->second;
      const auto& p = v[static_cast<std::size_t>(a)];
      const auto& q = v[static_cast<std::size_t>(b)];
      v.push_back(unit({p[0] + q[0], p[1] + q[1], p[2] + q[2]}));
      middle.emplace(key, static_cast<int>(v.size()) - 1);
      return static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& [a, b, c] : f) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = std::move(next);
  }
  for (auto& p : v) p = {R * p[0], R * p[1], R * p[2]};
  return {v, f};
}

void write_stl(const fs::path& path, double R, int levels) {
  const auto [v, f] = icosphere(R, levels);
  std::ofstream out(path);
  out << "solid s\n";
  for (const auto& tri : f) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int i : tri) {
      const auto& p = v[static_cast<std::size_t>(i)];
      out << fmt::format("vertex {:.17g} {:.17g} {:.17g}\n", p[0], p[1], p[2]);
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid s\n";
}

void write_obj(const fs::path& path, double R, int levels) {
  const auto [v, f] = icosphere(R, levels);
  std::ofstream out(path);
  for (const auto& p : v) out << fmt::format("v {:.17g} {:.17g} {:.17g}\n", p[0], p[1], p[2]);
  for (const auto& t : f) out << fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
}

// A ball shell (outer 10 mm, core 5 mm) from STL and from OBJ files: meshed by gmsh with the
// core fixed, pressed on the default plane. The faceted surface touches the plane at a vertex
// (no Hertz reference), so the checks are structural: the prescribed force, the fixed core (its
// 162 vertices, the input triangles being kept without --resolution), identical meshes from
// both formats, a converged solve.
TEST(CliContactSurface, SurfaceFilesMeshedByGmsh) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_contact_surface_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  write_stl(dir / "outer.stl", kRadius, 3);
  write_stl(dir / "core.stl", 0.005, 2);
  write_obj(dir / "outer.obj", kRadius, 3);
  const auto stl =
      run_cli({"contact", "--finger", (dir / "outer.stl").string(), "--core",
               (dir / "core.stl").string(), "--youngs", "1e6", "--force", "0.01", "--json"});
  ASSERT_EQ(stl.status, 0) << stl.err;
  const auto j = nlohmann::json::parse(stl.out);
  EXPECT_EQ(j["status"], "converged");
  EXPECT_NEAR(j["normal_force"].get<double>(), 0.01, 1e-14);
  EXPECT_EQ(j["mesh"]["fixed_nodes"], 162);
  EXPECT_EQ(j["inputs"]["core_file"], (dir / "core.stl").string());
  // the plane touches the lowest vertex of the outer icosphere (the mesh-file reader keeps
  // single-precision coordinates: 1e-7 relative)
  EXPECT_NEAR(j["plane"]["point"][2].get<double>(), -kRadius, 1e-7 * kRadius);
  const auto obj =
      run_cli({"contact", "--finger", (dir / "outer.obj").string(), "--core",
               (dir / "core.stl").string(), "--youngs", "1e6", "--force", "0.01", "--json"});
  ASSERT_EQ(obj.status, 0) << obj.err;
  const auto k = nlohmann::json::parse(obj.out);
  EXPECT_EQ(k["mesh"]["nodes"], j["mesh"]["nodes"]);
  EXPECT_EQ(k["mesh"]["tets"], j["mesh"]["tets"]);
  EXPECT_NEAR(k["approach"].get<double>(), j["approach"].get<double>(),
              1e-9 * j["approach"].get<double>());
  // an open outer surface: one line naming the file and the edge, exit 2
  {
    std::ifstream in(dir / "outer.obj");
    std::ofstream out(dir / "open.obj");
    std::string line, last_face;
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    lines.pop_back();  // drop one face
    for (const auto& l : lines) out << l << "\n";
  }
  const auto open = run_cli({"contact", "--finger", (dir / "open.obj").string(), "--core",
                             (dir / "core.stl").string(), "--force", "0.01"});
  EXPECT_EQ(open.status, 2);
  EXPECT_NE(open.err.find("open.obj: not a closed manifold surface"), std::string::npos)
      << open.err;
  fs::remove_all(dir);
}

// A sweep with --vtu FILE.vtu writes FILE_000.vtu ... one per force and FILE.pvd listing them
// with the force as the time step (ParaView's series), and FILE itself (the last force) as a
// single force does.
TEST(CliContactSurface, SweepWritesAVtuSeriesAndPvd) {
  const fs::path dir = fs::temp_directory_path() / "softgrasp_contact_pvd_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto r = run_cli({"contact", "--youngs", "1e6", "--forces", "0.02:0.04:3", "--resolution",
                          "0.0004", "--vtu", (dir / "sweep.vtu").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "sweep.vtu"));
  std::ifstream in(dir / "sweep.pvd");
  const std::string pvd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(pvd.find("type=\"Collection\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("<DataSet timestep=\"0.02\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("<DataSet timestep=\"0.040000000000000001\""), std::string::npos) << pvd;
  for (int i = 0; i < 3; ++i) {
    const std::string name = fmt::format("sweep_{:03d}.vtu", i);
    EXPECT_TRUE(fs::exists(dir / name)) << name;
    EXPECT_NE(pvd.find("file=\"" + name + "\""), std::string::npos) << pvd;
    std::ifstream vtu(dir / name);
    const std::string text((std::istreambuf_iterator<char>(vtu)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("<UnstructuredGrid>"), std::string::npos);
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace softgrasp::cli
