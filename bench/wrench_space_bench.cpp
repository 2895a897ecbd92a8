// Grasp wrench space metrics: ours (support-driven exact epsilon, pruned volume) side by side
// with brute force (enumerate the generating points, one Qhull run) on the same grasps.
// bench/run.sh turns the JSON output into the ratio table of docs/performance.md.

#include <benchmark/benchmark.h>

#include "softgrasp/wrench/grasp_quality.hpp"
#include "testing/random_grasp.hpp"

namespace softgrasp {
namespace {

// Brute force beyond this many points is not attempted (GraspIt!'s L∞ space fails there).
constexpr std::int64_t kBruteForceLimit = 20'000;

// 2 contacts: the opposing pair on a 50 mm cube of REFERENCES §2 (force closure with soft
// fingers, rank-deficient with point contacts); more: seeded random contacts on an ellipsoid.
GraspWrenchSpace make_space(int contacts, bool soft, GwsType type) {
  const auto model = soft ? ContactModel::kSoftFinger : ContactModel::kPointWithFriction;
  auto list = testing::random_ellipsoid_contacts(contacts, model, 1234, 0.8);
  if (contacts == 2) {
    list.clear();
    for (double side : {-1.0, 1.0}) {
      const Vec3 p(0.025 * side, 0, 0);
      const Vec3 n(-side, 0, 0);
      list.push_back(soft ? Contact::soft_finger(p, n, 1.0, 0.002)
                          : Contact::point_with_friction(p, n, 1.0));
    }
  }
  return GraspWrenchSpace(compute_contact_wrench_sets(Grasp(list, Vec3::Zero()), {}), type);
}

// Keeps a result alive. (benchmark 1.7's DoNotOptimize on a double lvalue uses a "+r,m" asm
// operand that GCC 12 can route through an integer register, corrupting the value.)
template <typename T>
void keep(const T& result) {
  benchmark::DoNotOptimize(&result);
  benchmark::ClobberMemory();
}

void set_labels(benchmark::State& state, const GraspWrenchSpace& gws) {
  state.counters["points"] = static_cast<double>(gws.generating_point_count());
}

void BM_Epsilon(benchmark::State& state, bool soft, GwsType type) {
  const GraspWrenchSpace gws = make_space(static_cast<int>(state.range(0)), soft, type);
  EpsilonResult r;
  for (auto _ : state) {
    r = compute_epsilon(gws);
    keep(r);
  }
  set_labels(state, gws);
  state.counters["epsilon"] = r.epsilon;
  state.counters["iterations"] = r.iterations;
}

void BM_EpsilonBruteForce(benchmark::State& state, bool soft, GwsType type) {
  const GraspWrenchSpace gws = make_space(static_cast<int>(state.range(0)), soft, type);
  if (gws.generating_point_count() > kBruteForceLimit) {
    state.SkipWithError("brute force intractable");
    for (auto _ : state) {
    }
    return;
  }
  EpsilonResult r;
  for (auto _ : state) {
    r = compute_epsilon_brute_force(gws, kBruteForceLimit);
    keep(r);
  }
  set_labels(state, gws);
  state.counters["epsilon"] = r.epsilon;
}

void BM_Volume(benchmark::State& state, bool soft, GwsType type) {
  const GraspWrenchSpace gws = make_space(static_cast<int>(state.range(0)), soft, type);
  VolumeResult r;
  for (auto _ : state) {
    r = compute_volume(gws);
    keep(r);
  }
  set_labels(state, gws);
  state.counters["volume"] = r.volume ? *r.volume : -1.0;
  state.counters["hull_points"] = static_cast<double>(r.hull_points);
}

void BM_VolumeBruteForce(benchmark::State& state, bool soft, GwsType type) {
  const GraspWrenchSpace gws = make_space(static_cast<int>(state.range(0)), soft, type);
  if (gws.generating_point_count() > kBruteForceLimit) {
    state.SkipWithError("brute force intractable");
    for (auto _ : state) {
    }
    return;
  }
  VolumeResult r;
  for (auto _ : state) {
    r = compute_volume_brute_force(gws, kBruteForceLimit);
    keep(r);
  }
  set_labels(state, gws);
  state.counters["volume"] = r.volume ? *r.volume : -1.0;
}

#define SOFTGRASP_BENCH(fn, name, soft, type) \
  BENCHMARK_CAPTURE(fn, name, soft, type)->Arg(2)->Arg(3)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)

SOFTGRASP_BENCH(BM_Epsilon, l1_point, false, GwsType::kL1);
SOFTGRASP_BENCH(BM_EpsilonBruteForce, l1_point, false, GwsType::kL1);
SOFTGRASP_BENCH(BM_Epsilon, l1_soft, true, GwsType::kL1);
SOFTGRASP_BENCH(BM_EpsilonBruteForce, l1_soft, true, GwsType::kL1);
SOFTGRASP_BENCH(BM_Epsilon, linf_point, false, GwsType::kLinf);
SOFTGRASP_BENCH(BM_EpsilonBruteForce, linf_point, false, GwsType::kLinf);
SOFTGRASP_BENCH(BM_Epsilon, linf_soft, true, GwsType::kLinf);
SOFTGRASP_BENCH(BM_EpsilonBruteForce, linf_soft, true, GwsType::kLinf);
SOFTGRASP_BENCH(BM_Volume, l1_point, false, GwsType::kL1);
SOFTGRASP_BENCH(BM_VolumeBruteForce, l1_point, false, GwsType::kL1);
SOFTGRASP_BENCH(BM_Volume, l1_soft, true, GwsType::kL1);
SOFTGRASP_BENCH(BM_VolumeBruteForce, l1_soft, true, GwsType::kL1);
SOFTGRASP_BENCH(BM_Volume, linf_point, false, GwsType::kLinf);
SOFTGRASP_BENCH(BM_VolumeBruteForce, linf_point, false, GwsType::kLinf);

}  // namespace
}  // namespace softgrasp

BENCHMARK_MAIN();
