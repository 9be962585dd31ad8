// The graph methods on recorded short scenarios (simulated here): every one runs to the end without a
// non-finite pose, and stays within bounds of the ground truth. Prints each method's errors.
#include <gtest/gtest.h>

#include <cstdio>

#include "estimator/graph_odometry.hpp"
#include "eval/trajectory_metrics.hpp"
#include "experiments/record_run.hpp"
#include "common/source_paths.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

// A recorded run and the folder it is in, which lives as long as the dataset: the leg methods read its robot.urdf.
struct RecordedRun {
  RecordedRun(const std::string& name, double duration) : dir("test_graph_" + name) {
    sim::Scenario scenario = sim::loadScenario(coral::scenariosDir().string() + "/" + name + ".yaml");
    scenario.duration = duration;
    experiments::recordRun(scenario, dir.path().string());
    data = msg::readDataset(dir.path().string());
  }
  test::ScratchDir dir;
  msg::Dataset data;
};

const msg::Dataset& recorded(const std::string& name, double duration) {
  static std::map<std::string, RecordedRun> cache;  // the folders go when the process ends
  return cache.try_emplace(name, name, duration).first->second.data;
}

class GraphOdometryOnRecordedRuns : public ::testing::TestWithParam<std::string> {};

TEST_P(GraphOdometryOnRecordedRuns, EveryMethodRunsToTheEndAndStaysNearTheTruth) {
  const msg::Dataset& data = recorded(GetParam(), 20.0);
  for (const std::string variant : {"mono", "radar", "leg", "coral", "radar-single", "radar-6dof", "leg-point"}) {
    const auto config = estimator::parseVariant(variant);
    const estimator::GraphOdometryResult result = estimator::runGraphOdometry(data, config);
    ASSERT_GT(result.poses.size(), 300u) << variant;
    for (const msg::PoseStamped& p : result.poses) ASSERT_TRUE(p.position.allFinite()) << variant;
    const eval::TrajectoryMetrics m = eval::scoreTrajectory(result.poses, data.ground_truth);
    std::printf("%-8s %-13s ATE_t %.3f m  ATE_r %.2f deg  ATE_z %.3f m  RTE_t %.3f m  (%zu frames, %ld leg factors)\n",
                GetParam().c_str(), variant.c_str(), m.ateTranslation(), m.ateRotation(), m.ateZ(), m.rteTranslation(),
                result.poses.size(), result.stats.leg_factors);
    // ~15 m walked. The radar alone may drift where a car fills its view (actors), but must not diverge.
    const bool radar_alone = config.use_radar && !config.use_leg;
    EXPECT_LT(m.ateTranslation(), radar_alone ? 3.0 : 0.5) << variant;
  }
}

INSTANTIATE_TEST_SUITE_P(ShortScenarios, GraphOdometryOnRecordedRuns,
                         ::testing::Values("flat_loop", "stairs", "slope", "actors"));

}  // namespace
}  // namespace coral
