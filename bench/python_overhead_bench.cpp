// The C++ side of bench/python_bench.py: grasps per second for L1 epsilon with 4 soft contacts,
// the same work per grasp as the Python loop (contacts → Grasp → wrench sets → L1 space →
// exact epsilon) on the same grasps, read from the file in $SOFTGRASP_BENCH_GRASPS (one contact
// per line: px py pz nx ny nz mu e_z, metres; 4 lines per grasp). The counter eps_sum lets the
// Python side check that both computed the same numbers.

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <benchmark/benchmark.h>

#include "softgrasp/wrench/grasp_quality.hpp"

namespace softgrasp {
namespace {

struct ContactRow {
  Vec3 position, normal;
  double mu = 0.0, e_z = 0.0;
};

std::vector<std::vector<ContactRow>> read_grasps() {
  const char* path = std::getenv("SOFTGRASP_BENCH_GRASPS");
  if (path == nullptr) throw std::runtime_error("set SOFTGRASP_BENCH_GRASPS (python_bench.py)");
  std::ifstream in(path);
  std::vector<std::vector<ContactRow>> grasps;
  ContactRow c;
  while (in >> c.position[0] >> c.position[1] >> c.position[2] >> c.normal[0] >> c.normal[1] >>
         c.normal[2] >> c.mu >> c.e_z) {
    if (grasps.empty() || grasps.back().size() == 4) grasps.emplace_back();
    grasps.back().push_back(c);
  }
  if (grasps.empty()) throw std::runtime_error("no grasps in SOFTGRASP_BENCH_GRASPS");
  return grasps;
}

void BM_L1EpsilonSoft4(benchmark::State& state) {
  const auto grasps = read_grasps();
  double eps_sum = 0.0;
  for (auto _ : state) {
    eps_sum = 0.0;
    for (const auto& rows : grasps) {
      std::vector<Contact> contacts;
      contacts.reserve(rows.size());
      for (const auto& c : rows) {
        contacts.push_back(Contact::soft_finger(c.position, c.normal, c.mu, c.e_z));
      }
      const Grasp grasp(std::move(contacts), Vec3::Zero());
      const GraspWrenchSpace gws(compute_contact_wrench_sets(grasp, {}), GwsType::kL1);
      const EpsilonResult r = compute_epsilon(gws);
      eps_sum += r.epsilon;
      benchmark::DoNotOptimize(&r);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(grasps.size()));
  state.counters["grasps"] = static_cast<double>(grasps.size());
  state.counters["eps_sum"] = eps_sum;
}
BENCHMARK(BM_L1EpsilonSoft4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace softgrasp

BENCHMARK_MAIN();
