// Time per radar scan of each ego-velocity RANSAC (median over repetitions: run with
// --benchmark_repetitions=9 --benchmark_report_aggregates_only=true), on synthetic scans of 100 points (the
// AWR1843 demo's cap) with 30 % dynamic points and 15 % elevation outliers.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "estimator/radar_ego_velocity.hpp"

namespace {

using coral::estimator::EgoVelocityRansac;

std::vector<coral::msg::RadarScan> scans() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> az(-1.0, 1.0), el(-0.25, 0.25), range(1.0, 12.0), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.03);
  const Eigen::Vector3d v(0.85, 0.05, 0.1);
  std::vector<coral::msg::RadarScan> out(64);
  for (auto& scan : out) {
    for (int i = 0; i < 100; ++i) {
      const double a = az(rng), e = el(rng), r = range(rng);
      const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      double d = -u.dot(v) + noise(rng);
      if (unit(rng) < 0.3) d += 2.0 * unit(rng) - 1.0;
      const double reported = unit(rng) < 0.15 ? el(rng) : e;
      scan.points.push_back({r * Eigen::Vector3d(std::cos(reported) * std::cos(a), std::cos(reported) * std::sin(a),
                                                 std::sin(reported)),
                             d, 20.0});
    }
  }
  return out;
}

void perScan(benchmark::State& state, EgoVelocityRansac ransac) {
  const auto data = scans();
  coral::estimator::RadarEgoVelocityOptions options;
  options.ransac = ransac;
  coral::estimator::RadarEgoVelocity estimator(options);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(estimator.estimate(data[k++ % data.size()]));
}

}  // namespace

BENCHMARK_CAPTURE(perScan, single, EgoVelocityRansac::Single)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(perScan, decoupled, EgoVelocityRansac::Decoupled)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
