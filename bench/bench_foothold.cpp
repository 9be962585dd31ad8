// Time per foothold plan of the gait's foothold search (sim/foothold_spot): the terrain sampled by the ray
// probe along the walking direction, the edge margins, and with the leg the shank's clearance over the
// stance (sim/shank_clearance). It prints `with_shank_over_margins`, the cost of the shank check as a ratio
// measured in the same run, on level ground (every spot clear: the nearest is taken) and mid-flight (edges
// near, some spots ruled out). Run pinned to one core: taskset -c 1 build/bench/bench_foothold
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "common/source_paths.hpp"
#include "sim/foothold_spot.hpp"
#include "sim/scenario.hpp"
#include "sim/terrain_probe.hpp"
#include "sim/world.hpp"

namespace {

using namespace coral::sim;

// 2 m level, a 4-step flight up (0.15 m rises, 0.30 m runs, risers at x = 2.0, 2.3, 2.6, 2.9), 2 m level.
Scenario flight() {
  return parseScenario("name: flight\nseed: 1\nduration: 10\nspeed: 0.85\nroute:\n  width: 2.0\n  segments:\n"
                       "    - straight: {length: 2}\n"
                       "    - stairs: {direction: up, steps: 4, rise: 0.15, run: 0.30}\n"
                       "    - straight: {length: 2}\n",
                       "flight.yaml");
}

// Seconds per plan of `plans` plans around x (moved by a micrometre each, so nothing is cached anywhere).
double secondsPerPlan(const TerrainProbe& probe, double x, double z, bool with_leg, int plans) {
  const LegOverFoothold leg{{x - 0.2, 0.0, z + 0.5}, {x + 0.05, 0.0, z + 0.5}, LegLinks{}, 0.04};
  double sum = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < plans; ++i) {
    const Eigen::Vector2d xy(x + 1e-6 * i, 0.0);
    const FootholdSpot spot = with_leg ? clearFootholdSpot(probe, xy, {1.0, 0.0}, z + 2.0, 0.0, {}, leg)
                                       : clearFootholdSpot(probe, xy, {1.0, 0.0}, z + 2.0, 0.0, {});
    sum += spot.shift;
  }
  benchmark::DoNotOptimize(sum);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / plans;
}

void footholdPlan(benchmark::State& state, double x, double z) {
  const World world(flight(), coral::robotModelPath().string());
  const TerrainProbe probe(world.model(), world.data());
  constexpr int kPlans = 2000;
  double margins = 0.0, with_shank = 0.0;
  for (auto _ : state) {
    margins += secondsPerPlan(probe, x, z, false, kPlans);
    with_shank += secondsPerPlan(probe, x, z, true, kPlans);
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["margins_us"] = 1e6 * margins / runs;
  state.counters["with_shank_us"] = 1e6 * with_shank / runs;
  state.counters["with_shank_over_margins"] = with_shank / margins;
}

BENCHMARK_CAPTURE(footholdPlan, level, 1.0, 0.0)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(footholdPlan, mid_flight, 2.2, 0.15)->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
