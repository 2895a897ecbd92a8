// The human thumb pressed by a plane (issue 7 item 6): one press at 2 N (E = 0.1 MPa, ν = 0.49,
// neo-Hookean Newton, active set, load steps of 0.5 N) of the parametric thumb at each mesh
// level, with the locking-free averaged nodal pressure element against linear tets on the same
// mesh, as wall time and as a ratio to one sparse factorization + solve of that mesh's linear
// K_ff measured in the same run (src/softgrasp/fem/linalg/sparse_cholesky.hpp, as bench_fem). Meshing
// (gmsh) is outside the timing. Counters: nodes, Newton iterations, factorizations, contact
// area (mm²), reference (s), ratio.
// Run: build/<dir>/bench/bench_thumb --benchmark_filter='level:[01]'   (level 2 takes minutes)

#include <benchmark/benchmark.h>

#include "factorization_reference.hpp"

#include <chrono>
#include <map>
#include <vector>

#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/linalg/sparse_cholesky.hpp"
#include "softgrasp/fem/tissue/thumb.hpp"
#include "softgrasp/fem/tissue/tissue_press.hpp"

namespace softgrasp::fem {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kE = 0.1e6, kNu = 0.49, kF = 2.0;

const ThumbModel& thumb(int level) {
  static std::map<int, ThumbModel> cache;
  auto it = cache.find(level);
  if (it == cache.end()) {
    ParametricThumbOptions o;
    o.level = level;
    it = cache.emplace(level, make_parametric_thumb(o)).first;
  }
  return it->second;
}

// One factorization + one solve of K_ff (linear tets, fixed DoFs removed), in seconds.
double reference_seconds(const TetMesh& mesh) {
  return factorization_reference_seconds(mesh, assemble_stiffness(mesh, ElasticMaterial{kE, kNu}));
}

// state.range(0): mesh level; state.range(1): 0 linear tets, 1 ANP.
void BM_ThumbPress(benchmark::State& state) {
  const ThumbModel& t = thumb(static_cast<int>(state.range(0)));
  TissuePressOptions o;
  o.forces = {kF};
  o.material = {kE, kNu};
  o.element = state.range(1) == 0 ? ElementKind::kLinearTet : ElementKind::kAveragedNodalPressure;
  const double reference = reference_seconds(t.mesh);
  TissuePressPoint p;
  double seconds = 0.0;
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    p = press_tissue(t.mesh, t.pad_point, t.pad_normal, o).points[0];
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(&p);
  }
  state.SetLabel(std::string(to_string(p.element)) + " " + to_string(p.status));
  state.counters["nodes"] = static_cast<double>(t.mesh.num_nodes());
  state.counters["iterations"] = p.iterations;
  state.counters["area_mm2"] = 1e6 * p.contact_area;
  state.counters["reference_s"] = reference;
  state.counters["ratio"] = seconds / reference;
}

BENCHMARK(BM_ThumbPress)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->ArgNames({"level", "anp"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace softgrasp::fem

BENCHMARK_MAIN();
