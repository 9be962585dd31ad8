// The radar ego-velocity's stated covariance against its errors on recorded runs: every short scenario
// (scenarios/*.yaml, 25-40 s each) is simulated, then scored by the front-end report (`coral frontends`).
// Criterion: no RANSAC's estimate has an error beyond 5 of its stated sigmas (on some body axis) in more than
// 1 % of the scans, with each scenario's own seed and with one that is not in its file (21).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include "common/source_paths.hpp"
#include "experiments/frontend_report.hpp"
#include "experiments/record_run.hpp"
#include "sim/scenario.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

struct Recording {
  const char* scenario;
  std::optional<std::uint64_t> seed;  // empty: the scenario's own
};

experiments::FrontendReport recordAndScore(const Recording& recording) {
  const std::string name = recording.scenario;
  sim::Scenario scenario = sim::loadScenario((coral::sourceDir() / "scenarios" / (name + ".yaml")).string());
  if (recording.seed) scenario.seed = *recording.seed;
  const test::ScratchDir out("test_consistency_" + name + "_" + std::to_string(scenario.seed));
  experiments::recordRun(scenario, out.path().string());
  return experiments::frontendReport(out.path().string());
}

class FrontendConsistency : public ::testing::TestWithParam<Recording> {};

TEST_P(FrontendConsistency, RadarErrorsBeyondFiveStatedSigmasAreRare) {
  const std::string name = GetParam().scenario;
  const experiments::FrontendReport report = recordAndScore(GetParam());
  ASSERT_EQ(report.radar.size(), 2u);
  for (const experiments::FrontendErrors& e : report.radar) {
    ASSERT_GT(e.estimates(), 0.9 * static_cast<double>(e.samples)) << name << ", " << e.name;
    const double beyond = e.shareBeyondSigmas(5.0);
    const Eigen::Vector3d rmse = e.rmse();
    std::printf("%-10s %-10s %-17s %4ld of %4ld scans estimated, RMSE %.3f/%.3f/%.3f m/s, beyond 5 sigma %.1f %%\n",
                name.c_str(), GetParam().seed ? "seed 21" : "own seed", e.name.c_str(), e.estimates(), e.samples,
                rmse.x(), rmse.y(), rmse.z(), 100.0 * beyond);
    EXPECT_LE(beyond, 0.01) << name << ", " << e.name;
  }
}

std::vector<Recording> recordings() {
  std::vector<Recording> out;
  for (const char* name : {"flat_loop", "slope", "stairs", "trail", "narrow", "actors"})
    for (const std::optional<std::uint64_t> seed : {std::optional<std::uint64_t>{}, std::optional<std::uint64_t>{21}})
      out.push_back({name, seed});
  return out;
}

INSTANTIATE_TEST_SUITE_P(ShortScenarios, FrontendConsistency, ::testing::ValuesIn(recordings()));

}  // namespace
}  // namespace coral
