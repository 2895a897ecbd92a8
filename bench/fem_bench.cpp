// FEM contact benchmarks (issue 3 item 9): each solve reported as a ratio to one sparse Cholesky
// factorization + one solve of the same free-DoF stiffness K_ff, measured in the same run with
// the factorization the solvers use (src/softgrasp/fem/linalg/sparse_cholesky.hpp: CHOLMOD supernodal
// when found). Goals: a frictionless linear contact solve ≤ 3 such factorizations, the
// neo-Hookean pad at 25 N from rest ≤ 20, each further warm-started sweep point ≤ 5.
// Each case runs once (Iterations(1)); the counters carry the figures (docs/performance.md):
// `ratio` in wall time, `cpu_ratio` in process CPU time (steadier on a loaded machine; run with
// OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 so that it counts the work, not idle spinning).

#include <benchmark/benchmark.h>

#include <chrono>
#include <limits>
#include <vector>

#ifdef SOFTGRASP_HAVE_UMFPACK
#include <Eigen/UmfPackSupport>
#endif

#include "factorization_reference.hpp"
#include "softgrasp/fem/contact/force_sweep.hpp"
#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/linalg/sparse_cholesky.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"

namespace softgrasp::fem {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Wall and CPU seconds of the reference (the CPU time in *cpu).
double reference_seconds(const TetMesh& mesh, const Eigen::SparseMatrix<double>& K,
                         double* cpu = nullptr) {
  return factorization_reference_seconds(mesh, K, cpu);
}

constexpr double kR = 0.01, kE = 1e6, kNu = 0.3, kF = 0.05;

TetMesh sphere_mesh(double elements_across) {
  SphereFingertipOptions o;
  o.radius = kR;
  o.contact_radius = hertz_sphere_on_plane(kR, kE, kNu, kF).contact_radius;
  o.elements_across_contact = elements_across;
  return make_sphere_fingertip(o);
}

TetMesh pad_mesh(double elements_across, double growth, double force) {
  PadFingertipOptions o;
  o.expected_force = force;
  o.elements_across_contact = elements_across;
  o.growth = growth;
  return make_pad_fingertip(o);
}

void report(benchmark::State& state, const TetMesh& mesh, double total, double reference,
            const PlaneContactResult& r, double cpu_total = 0.0, double cpu_reference = 0.0) {
  state.counters["nodes"] = static_cast<double>(mesh.num_nodes());
  state.counters["contact_nodes"] = static_cast<double>(r.patch.nodes.size());
  state.counters["iterations"] = r.iterations;
  state.counters["linear_solves"] = r.linear_solves;
  state.counters["converged"] = r.status == SolveStatus::kConverged ? 1 : 0;
  state.counters["seconds"] = total;
  state.counters["reference_seconds"] = reference;
  state.counters["ratio"] = total / reference;
  state.counters["approach_um"] = 1e6 * r.approach;
  state.counters["area_mm2"] = 1e6 * r.patch.area;
  if (cpu_reference > 0.0) state.counters["cpu_ratio"] = cpu_total / cpu_reference;
}

// One factorization of an unrelated small stiffness, once per process: the first CHOLMOD /
// OpenBLAS call pays one-time set-up (workspace, threads) that would otherwise be charged to
// whichever case runs first (the 1.4k sphere: 3.4 instead of ≈ 2). The stiffness pattern cache
// stays cold for every measured mesh.
void warm_up_factorization() {
  static const bool done = [] {
    PadFingertipOptions o;
    o.elements_across_contact = 1.0;
    const TetMesh mesh = make_pad_fingertip(o);
    LinearContactSolver solver(mesh, ElasticMaterial{kE, kNu});
    benchmark::DoNotOptimize(solver.factorization_seconds());
    return true;
  }();
  benchmark::DoNotOptimize(done);
}

// Linear, frictionless: construction (stiffness + its factorization) and the contact solve.
void linear_case(benchmark::State& state, const TetMesh& mesh, const RigidPlane& plane,
                 double force,
                 std::size_t direct_set_limit = PlaneContactOptions{}.direct_set_limit) {
  warm_up_factorization();
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    LinearContactSolver solver(mesh, ElasticMaterial{kE, kNu});
    PlaneContactOptions o;
    o.normal_force = force;
    o.direct_set_limit = direct_set_limit;
    const PlaneContactResult r = solver.solve(plane, o);
    const double total = seconds_since(t0);
    const double cpu_total = process_cpu_seconds() - c0;
    double cpu_reference = 0.0;
    const double reference = reference_seconds(solver.mesh(), solver.stiffness(), &cpu_reference);
    report(state, solver.mesh(), total, reference, r, cpu_total, cpu_reference);
    state.counters["solve_only_ratio"] = r.solve_seconds / reference;
    // the solver's own factorization + its contact solve (stiffness assembly excluded)
    state.counters["factor_plus_solve_ratio"] =
        (solver.factorization_seconds() + r.solve_seconds) / reference;
  }
}

RigidPlane sphere_plane() {
  RigidPlane p;
  p.point = Vec3(0.0, 0.0, -kR);
  return p;
}

void BM_LinearSphere(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0)) / 10.0;
  linear_case(state, sphere_mesh(n), sphere_plane(), kF);
}
// n = 1 ≈ 1.4k nodes, n = 6 ≈ 9.3k, n = 12 ≈ 24k (1.2k contact nodes)
BENCHMARK(BM_LinearSphere)->Arg(10)->Arg(60)->Arg(120)->Iterations(1)->Unit(benchmark::kSecond);
// The same with the contact set solved by projected CG above `limit` nodes (0: always;
// PlaneContactOptions::direct_set_limit), Args({10·n, limit}).
void BM_LinearSphereCg(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0)) / 10.0;
  linear_case(state, sphere_mesh(n), sphere_plane(), kF, static_cast<std::size_t>(state.range(1)));
}
BENCHMARK(BM_LinearSphereCg)
    ->Args({60, 0})
    ->Args({120, 0})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
// n = 20 ≈ 59k nodes with 4k contact nodes (≈ 2 min): skipped by `--benchmark_filter=-Large`,
// run alone with `--benchmark_filter=Large`; limit 100000 = always the direct route
BENCHMARK(BM_LinearSphereCg)
    ->Name("BM_LinearSphereLarge")
    ->Args({200, static_cast<long>(PlaneContactOptions{}.direct_set_limit)})
    ->Args({200, 0})
    ->Args({200, 100000})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

#ifdef SOFTGRASP_HAVE_UMFPACK
// The fitting factorization of the friction-coupled problem (issue 3 item 9): with the slip
// directions v̂ and the active set A of the solution frozen, the uncondensed system
//   [K_ff  −B̃ᵀ  0] [u]   [  0  ]
//   [ B     0  −1] [λ] = [−d_A ]      B̃ᵀ e_j = (m − μ v̂_j) at node j's DoFs, B = mᵀ rows,
//   [ 0    1ᵀ   0] [δ]   [  F  ]
// is unsymmetric (B̃ ≠ B): one sparse LU (UMFPACK) analysis + factorization + solve of it, the
// least of 3 runs, in seconds (CPU in *cpu). *mismatch: max |λ_LU − λ| / F against the result.
double unsymmetric_reference_seconds(const TetMesh& mesh, const Eigen::SparseMatrix<double>& K,
                                     const FrictionCoupledResult& r, double mu, const Vec3& m,
                                     const Vec3& plane_point, double force, double* cpu,
                                     double* mismatch) {
  int n = 0;
  const std::vector<int> index = free_dof_index(mesh, &n);
  std::vector<int> active;
  for (Eigen::Index i = 0; i < mesh.num_nodes(); ++i) {
    if (r.contact.in_contact[static_cast<std::size_t>(i)]) active.push_back(static_cast<int>(i));
  }
  const int na = static_cast<int>(active.size());
  const int size = n + na + 1;
  std::vector<Eigen::Triplet<double>> entries;
  append_free_entries(K, index, &entries);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(size);
  for (int a = 0; a < na; ++a) {
    const int node = active[static_cast<std::size_t>(a)];
    const Vec3 load = m - mu * r.slip_direction.row(node).transpose();
    for (int k = 0; k < 3; ++k) {
      const int dof = index[static_cast<std::size_t>(3 * node + k)];
      if (dof < 0) continue;
      entries.emplace_back(dof, n + a, -load(k));
      entries.emplace_back(n + a, dof, m(k));
    }
    entries.emplace_back(n + a, n + na, -1.0);
    entries.emplace_back(n + na, n + a, 1.0);
    rhs(n + a) = -m.dot(mesh.nodes().row(node).transpose() - plane_point);
  }
  rhs(n + na) = force;
  Eigen::SparseMatrix<double> A(size, size);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  double best = std::numeric_limits<double>::infinity();
  double best_cpu = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x;
  for (int run = 0; run < 3; ++run) {
    const Clock::time_point t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    x = lu.solve(rhs);
    benchmark::DoNotOptimize(x.data());
    best_cpu = std::min(best_cpu, process_cpu_seconds() - c0);
    best = std::min(best, seconds_since(t0));
  }
  double worst = 0.0;
  for (int a = 0; a < na; ++a) {
    const int node = active[static_cast<std::size_t>(a)];
    worst = std::max(worst, std::abs(x(n + a) - r.contact.traction(node)) / force);
  }
  *cpu = best_cpu;
  *mismatch = worst;
  return best;
}
#endif

// Friction-coupled torsion (friction_coupled.hpp) on the same sphere meshes: the frictionless
// solve plus the unsymmetric active set and its slip/COR updates, against the same reference
// and (UMFPACK builds) against one sparse LU of the frozen unsymmetric system.
void BM_CoupledTorsionSphere(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0)) / 10.0;
  const TetMesh mesh = sphere_mesh(n);
  for (auto _ : state) {
    LinearContactSolver solver(mesh, ElasticMaterial{kE, kNu});
    PlaneContactOptions o;
    o.normal_force = kF;
    o.friction_coefficient = 0.5;
    const FrictionCoupledResult r = solver.solve(sphere_plane(), o, SlidingFriction{});
    const double reference = reference_seconds(solver.mesh(), solver.stiffness());
    const double ours = solver.factorization_seconds() + r.contact.solve_seconds;
    report(state, solver.mesh(), ours, reference, r.contact);
    state.counters["updates"] = r.updates;
#ifdef SOFTGRASP_HAVE_UMFPACK
    double lu_cpu = 0.0, mismatch = 0.0;
    const double lu = unsymmetric_reference_seconds(solver.mesh(), solver.stiffness(), r,
                                                    o.friction_coefficient, Vec3::UnitZ(),
                                                    sphere_plane().point, kF, &lu_cpu, &mismatch);
    state.counters["lu_reference_seconds"] = lu;
    state.counters["ratio_to_lu"] = ours / lu;
    state.counters["lu_lambda_mismatch"] = mismatch;  // the frozen system's λ against ours, /F
#endif
  }
}
BENCHMARK(BM_CoupledTorsionSphere)->Arg(10)->Arg(60)->Iterations(1)->Unit(benchmark::kSecond);

// The same sphere meshes pressed on a rigid ball of radius 2R (rigid_surface.hpp): the curved
// solve needs the 3×3 flexibility blocks of its contact nodes (three half solves each) and
// re-linearises the gap a few times.
void BM_LinearSphereOnBall(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0)) / 10.0;
  const TetMesh mesh = sphere_mesh(n);
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    LinearContactSolver solver(mesh, ElasticMaterial{kE, kNu});
    SurfaceContactOptions o;
    o.normal_force = kF;
    const PlaneContactResult r =
        solver.solve(RigidSurface::sphere(Vec3(0.0, 0.0, -3.0 * kR), 2.0 * kR), o);
    const double total = seconds_since(t0);
    const double cpu_total = process_cpu_seconds() - c0;
    double cpu_reference = 0.0;
    const double reference = reference_seconds(solver.mesh(), solver.stiffness(), &cpu_reference);
    report(state, solver.mesh(), total, reference, r, cpu_total, cpu_reference);
    state.counters["factor_plus_solve_ratio"] =
        (solver.factorization_seconds() + r.solve_seconds) / reference;
    state.counters["linearizations"] = r.linearizations;
  }
}
BENCHMARK(BM_LinearSphereOnBall)->Arg(10)->Arg(60)->Iterations(1)->Unit(benchmark::kSecond);

void BM_LinearPad(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0)) / 10.0;
  const double growth = static_cast<double>(state.range(1)) / 100.0;
  PadFingertipOptions o;
  const PadContactSite site = pad_contact_site(o, PadLocation::kFlat);
  linear_case(state, pad_mesh(n, growth, 1.0), site.plane, 1.0);
}
BENCHMARK(BM_LinearPad)->Args({15, 300})->Args({40, 100})->Iterations(1)->Unit(benchmark::kSecond);

// Neo-Hookean pad at 25 N from rest (REFERENCES §4: a/R ≈ 0.5), Newton with the active set;
// state.range(1) load steps (5: the earlier default; 1: one step from the linear guess at 25 N,
// the goal row — same converged state: compare approach_um and area_mm2). n = 8: 17.9k nodes,
// ≈ 10 s CPU.
void BM_NeoHookeanPad25N(benchmark::State& state) {
  PadFingertipOptions po;
  const PadContactSite site = pad_contact_site(po, PadLocation::kFlat);
  const TetMesh mesh = pad_mesh(static_cast<double>(state.range(0)) / 10.0, 1.0, 25.0);
  for (auto _ : state) {
    const Clock::time_point t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    NewtonContactSolver solver(mesh, ElasticMaterial{0.8e6, kNu});
    NewtonContactOptions o;
    o.normal_force = 25.0;
    o.material_model = MaterialModel::kNeoHookean;
    o.load_steps = static_cast<int>(state.range(1));
    const PlaneContactResult r = solver.solve(site.plane, o);
    const double total = seconds_since(t0);
    const double cpu_total = process_cpu_seconds() - c0;
    LinearContactSolver linear(mesh, ElasticMaterial{0.8e6, kNu});
    double cpu_reference = 0.0;
    const double reference = reference_seconds(linear.mesh(), linear.stiffness(), &cpu_reference);
    report(state, mesh, total, reference, r, cpu_total, cpu_reference);
    state.counters["factorizations"] = r.linear_solves;
    state.counters["load_steps"] = static_cast<double>(o.load_steps);
  }
}
BENCHMARK(BM_NeoHookeanPad25N)
    ->Args({15, 5})
    ->Args({15, 1})
    ->Args({40, 5})
    ->Args({40, 1})
    ->Args({80, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
// n = 12 ≈ 50k nodes (`--benchmark_filter=Large`, skipped by `-Large`)
BENCHMARK(BM_NeoHookeanPad25N)
    ->Name("BM_NeoHookeanPad25NLarge")
    ->Args({120, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// A force sweep of the linear sphere: every point after the first reuses the factorization and
// the flexibility columns; the counters give the worst and mean later-point ratio.
void BM_LinearSphereSweep(benchmark::State& state) {
  const TetMesh mesh = sphere_mesh(static_cast<double>(state.range(0)) / 10.0);
  for (auto _ : state) {
    LinearContactSolver solver(mesh, ElasticMaterial{kE, kNu});
    const std::vector<double> forces = evenly_spaced_forces(0.02, kF, 8);
    PlaneContactOptions o;
    const ForceSweep sweep = sweep_forces(solver, sphere_plane(), forces, o);
    const double reference = reference_seconds(solver.mesh(), solver.stiffness());
    double worst = 0.0, sum = 0.0;
    for (std::size_t i = 1; i < sweep.points.size(); ++i) {
      worst = std::max(worst, sweep.points[i].solve_seconds);
      sum += sweep.points[i].solve_seconds;
    }
    state.counters["nodes"] = static_cast<double>(mesh.num_nodes());
    state.counters["converged"] = sweep.all_converged() ? 1 : 0;
    state.counters["first_point_ratio"] =
        (sweep.factorization_seconds + sweep.points[0].solve_seconds) / reference;
    state.counters["later_point_worst_ratio"] = worst / reference;
    state.counters["later_point_mean_ratio"] =
        sum / static_cast<double>(sweep.points.size() - 1) / reference;
    state.counters["reference_seconds"] = reference;
  }
}
BENCHMARK(BM_LinearSphereSweep)->Arg(10)->Arg(60)->Iterations(1)->Unit(benchmark::kSecond);
// 59k nodes, later points through projected CG (`--benchmark_filter=Large`)
BENCHMARK(BM_LinearSphereSweep)
    ->Name("BM_LinearSphereSweepLarge")
    ->Arg(200)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace softgrasp::fem

BENCHMARK_MAIN();
