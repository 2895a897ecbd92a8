// One Hertz sphere solve (R = 10 mm, E = 1 MPa, ν = 0.499, F = 0.05 N, neo-Hookean Newton with
// the active set) with the locking-free averaged nodal pressure element against linear tets on
// the same mesh (issue 7 item 1; docs/fem.md "Locking-free elements"). Counters: nodes, Newton
// iterations, factorizations, contact-radius error against Hertz (%). The ANP tangent couples
// each node with its two-ring, so a factorization costs several linear-tet ones.
// Run: build/<dir>/bench/bench_fem_element --benchmark_min_time=1

#include <benchmark/benchmark.h>

#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

constexpr double kRadius = 0.01;
constexpr double kYoungs = 1.0e6;
constexpr double kNu = 0.499;
constexpr double kForce = 0.05;

TetMesh sphere_mesh(double elements_across) {
  SphereFingertipOptions o;
  o.radius = kRadius;
  o.contact_radius = hertz_sphere_on_plane(kRadius, kYoungs, kNu, kForce).contact_radius;
  o.elements_across_contact = elements_across;
  o.growth = 0.6;
  return make_sphere_fingertip(o);
}

// state.range(0): the element (0 linear tets, 1 ANP); state.range(1): elements across a.
void BM_SphereSolve(benchmark::State& state) {
  const ElementKind element =
      state.range(0) == 0 ? ElementKind::kLinearTet : ElementKind::kAveragedNodalPressure;
  const TetMesh mesh = sphere_mesh(static_cast<double>(state.range(1)));
  NewtonContactSolver solver(mesh, ElasticMaterial{kYoungs, kNu});
  NewtonContactOptions o;
  o.normal_force = kForce;
  o.element = element;
  RigidPlane plane;
  plane.point = Vec3(0, 0, -kRadius);
  plane.normal = Vec3::UnitZ();
  PlaneContactResult r;
  for (auto _ : state) {
    r = solver.solve(plane, o);
    benchmark::DoNotOptimize(&r);
    benchmark::ClobberMemory();
  }
  const double a = hertz_sphere_on_plane(kRadius, kYoungs, kNu, kForce).contact_radius;
  state.SetLabel(std::string(to_string(element)) + " " + to_string(r.status));
  state.counters["nodes"] = static_cast<double>(mesh.num_nodes());
  state.counters["iterations"] = r.iterations;
  state.counters["factorizations"] = r.linear_solves;
  state.counters["a_error_pct"] = 100.0 * (r.patch.contact_radius / a - 1.0);
}

BENCHMARK(BM_SphereSolve)
    ->ArgsProduct({{0, 1}, {3, 4}})
    ->ArgNames({"anp", "across"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace softgrasp::fem

BENCHMARK_MAIN();
