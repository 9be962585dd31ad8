// Time to score one paper-length sequence: a 300-s estimate at 20 Hz (6001 poses, the radar's frame rate)
// against a 1-kHz ground truth (300001 poses, the simulator's), the whole of scoreTrajectory (association,
// posyaw alignment, ATE, RTE at five lengths), and the association alone. File reading is not included.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "eval/trajectory_metrics.hpp"

namespace {

using coral::msg::PoseStamped;

// A 220-m loop with 2 m of height change, the estimate 1 % long and slowly climbing away from the truth.
struct Sequence {
  std::vector<PoseStamped> est, gt;
};

Sequence sequence() {
  Sequence s;
  for (int k = 0; k <= 300000; ++k) {
    const double t = k / 1000.0, a = 2.0 * M_PI * t / 300.0;
    PoseStamped p;
    p.t = t;
    p.position = Eigen::Vector3d(40.0 * std::cos(a), 30.0 * std::sin(a), 0.5 + 2.0 * std::sin(2.0 * a));
    p.orientation = Eigen::AngleAxisd(std::atan2(30.0 * std::cos(a), -40.0 * std::sin(a)), Eigen::Vector3d::UnitZ());
    s.gt.push_back(p);
    if (k % 50 == 0) {
      p.position = 1.01 * p.position + Eigen::Vector3d(0.1 * std::sin(t), 0.0, 0.001 * t);
      s.est.push_back(p);
    }
  }
  return s;
}

void scoreSequence(benchmark::State& state) {
  const Sequence s = sequence();
  for (auto _ : state) benchmark::DoNotOptimize(coral::eval::scoreTrajectory(s.est, s.gt));
  state.counters["est_poses"] = static_cast<double>(s.est.size());
}

void associateSequence(benchmark::State& state) {
  const Sequence s = sequence();
  for (auto _ : state) benchmark::DoNotOptimize(coral::eval::associate(s.est, s.gt));
}

}  // namespace

BENCHMARK(scoreSequence)->Unit(benchmark::kMillisecond);
BENCHMARK(associateSequence)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
