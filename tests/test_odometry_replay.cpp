// The one replay and the method table (estimator/odometry.hpp, estimator/method_table.hpp): every method
// of the table runs through the same streaming interface, and a dataset without a stream a method needs is
// refused with the method's and the stream's names.
#include <gtest/gtest.h>

#include "common/source_paths.hpp"
#include "estimator/method_table.hpp"
#include "estimator/odometry.hpp"
#include "experiments/record_run.hpp"
#include "messages/dataset.hpp"
#include "sim/scenario.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

// 3 s of the stairs and the folder they are in, which lives as long as the dataset: the leg methods read its
// robot.urdf.
struct ShortRun {
  ShortRun() : dir("test_replay") {
    sim::Scenario scenario = sim::loadScenario((scenariosDir() / "stairs.yaml").string());
    scenario.duration = 3.0;
    experiments::recordRun(scenario, dir.path().string());
    data = msg::readDataset(dir.path().string());
  }
  test::ScratchDir dir;
  msg::Dataset data;
};

const msg::Dataset& shortRun() {
  static const ShortRun run;  // the folder goes when the process ends
  return run.data;
}

TEST(MethodTable, NamesEveryMethodOnceWithItsFactory) {
  ASSERT_EQ(estimator::methodNames().size(), estimator::methodTable().size());
  for (const estimator::MethodEntry& entry : estimator::methodTable()) {
    EXPECT_EQ(entry.defaults.method, entry.name);
    EXPECT_NE(entry.make, nullptr) << entry.name;
    EXPECT_TRUE(entry.needs & estimator::kImu) << entry.name;
    EXPECT_TRUE(entry.needs & estimator::kRadar) << entry.name << ": radar frames clock every method";
    EXPECT_EQ(entry.defaults.use_leg, (entry.needs & estimator::kJoints) != 0) << entry.name;
  }
  EXPECT_THROW(estimator::findMethod("legs"), std::invalid_argument);
}

TEST(Replay, EveryMethodGivesOnePosePerRadarFrameAfterTheStart) {
  const msg::Dataset& data = shortRun();
  for (const std::string& name : estimator::methodNames()) {
    const estimator::OdometryRun run = estimator::runOdometry(data, estimator::odometryConfig(name));
    EXPECT_GT(run.poses.size(), 30u) << name;
    EXPECT_LE(run.poses.size(), data.radar.size()) << name;
    for (std::size_t k = 1; k < run.poses.size(); ++k) ASSERT_GT(run.poses[k].t, run.poses[k - 1].t) << name;
  }
}

TEST(Replay, RefusesADatasetWithoutAStreamTheMethodNeeds) {
  msg::Dataset data = shortRun();
  data.joints.clear();
  try {
    estimator::runOdometry(data, estimator::odometryConfig("leg"));
    FAIL() << "leg ran without joint states";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "leg: the dataset has no joint states");
  }
  // The radar-inertial methods do not need the legs' streams.
  data.contacts.clear();
  EXPECT_GT(estimator::runOdometry(data, estimator::odometryConfig("ekf-rio")).poses.size(), 30u);
  EXPECT_GT(estimator::runOdometry(data, estimator::odometryConfig("radar")).poses.size(), 30u);
  data.radar.clear();
  EXPECT_THROW(estimator::runOdometry(data, estimator::odometryConfig("radar")), std::invalid_argument);
}

}  // namespace
}  // namespace coral
