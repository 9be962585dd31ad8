// Scenario tests: the torque-controlled trot completes every short scenario without falling and stops
// at the route's end; ground truth is bit-identical for the same scenario and seed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "common/source_paths.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coral::test;
using coral::sim::loadScenario;
using coral::sim::RunSummary;
using coral::sim::Simulation;
using coral::sim::World;

const std::string kRoot = coral::sourceDir().string();
const std::string kRobot = coral::robotModelPath().string();

RunSummary walk(const std::string& name, double duration = -1.0, const std::string& out = "",
               const char* profile = "realistic") {
  auto scenario = loadScenario(kRoot + "/scenarios/" + name + ".yaml");
  if (std::string(profile) == "ideal") {
    scenario.sensors.profile = "ideal";
    scenario.sensors.mechanisms = coral::sim::ErrorMechanisms::ideal();
  }
  World world(scenario, kRobot);
  Simulation simulation(world);
  return simulation.run(duration > 0.0 ? duration : scenario.duration, out);
}

// (scenario, profile): the clean world holds the controller to no shank contact at all; the realistic one
// (rubber-on-concrete friction, compliant IMU mount, per-seed link lengths) to no fall and at most 1 % of the
// steps with a shank grazing a step nose (stairs: 0.41 % today; the gait's foothold rework is issue 13).
class Walking : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(Walking, CompletesWithoutFallingAndStopsAtTheEnd) {
  const auto [name, profile] = GetParam();
  const RunSummary s = walk(name, -1.0, "", profile);
  ASSERT_FALSE(s.fall.has_value()) << s.fall->reason << " at t = " << s.fall->time << " s, s = " << s.fall->s << " m";
  EXPECT_TRUE(s.completed) << "reached " << s.progress << " of " << s.route_length << " m";
  EXPECT_LT(s.end_distance, 0.5);
  // Speed within the paper's 0.8-0.9 m/s band on average, on the route's centre line.
  EXPECT_GT(s.mean_speed, 0.75);
  EXPECT_LT(s.mean_speed, 0.95);
  EXPECT_LT(s.lateral_max, 0.25);
  // Only the feet touch the ground: the trunk, hips and thighs never do (the run would have fallen), and
  // neither do the shanks.
  const double shank_share = s.shankContactShare();
  std::cout << name << " (" << profile << "): " << s.duration << " s, mean speed " << s.mean_speed
            << " m/s, speed rmse " << s.speed_rmse << " m/s, heading rmse " << s.heading_rmse * 180.0 / M_PI
            << " deg, lateral rmse " << s.lateral_rmse << " m, shank contact " << 100.0 * shank_share
            << " % of steps\n";
  if (std::string(profile) == "ideal")
    EXPECT_EQ(s.shank_contact_steps, 0);
  else
    EXPECT_LT(shank_share, 0.01);
}

INSTANTIATE_TEST_SUITE_P(ShortScenarios, Walking,
                         ::testing::Combine(::testing::Values("flat_loop", "slope", "stairs", "trail", "narrow",
                                                              "actors"),
                                            ::testing::Values("ideal", "realistic")),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
                         });

TEST(Determinism, SameScenarioAndSeedGiveBitIdenticalGroundTruth) {
  const ScratchDir base("determinism");
  for (const char* run : {"a", "b"}) {
    fs::create_directories(base / run);
    walk("stairs", 6.0, (base / run).string());
  }
  for (const char* file : {"ground_truth.tum", "ground_truth.csv", "feet.csv"}) {
    const std::string a = slurp(base / "a" / file), b = slurp(base / "b" / file);
    EXPECT_GT(a.size(), 1000u) << file;
    EXPECT_TRUE(a == b) << file << " differs between two runs of the same seed";
  }
}

TEST(GroundTruth, TumRowsAreTimeOrderedUnitQuaternionsAtTheSimulationRate) {
  const ScratchDir dir("gt");
  walk("flat_loop", 2.0, dir.path().string());
  std::ifstream in(dir / "ground_truth.tum");
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "# t tx ty tz qx qy qz qw");
  double previous = -1.0;
  int rows = 0;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    double t, x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(row >> t >> x >> y >> z >> qx >> qy >> qz >> qw) << line;
    EXPECT_NEAR(t - previous, rows == 0 ? t + 1.0 : 0.001, 1e-9);
    EXPECT_NEAR(qx * qx + qy * qy + qz * qz + qw * qw, 1.0, 1e-9);
    previous = t;
    ++rows;
  }
  EXPECT_EQ(rows, 2000);
}

}  // namespace

namespace {

// The long run: a 300-s loop over stairs, slopes, a trail and turns, without a fall.
TEST(LongRun, MixedLoopOf300SecondsWithoutAFall) {
  const RunSummary s = walk("mixed_loop");
  ASSERT_FALSE(s.fall.has_value()) << s.fall->reason << " at t = " << s.fall->time << " s, s = " << s.fall->s << " m";
  EXPECT_TRUE(s.completed) << "reached " << s.progress << " of " << s.route_length << " m";
  EXPECT_GE(s.duration, 290.0);
  EXPECT_LT(s.end_distance, 0.5);
  // Over 300 s a shank still grazes a step's nose now and then (0.05 % of the steps today).
  EXPECT_LT(s.shankContactShare(), 0.001);
  std::cout << "mixed_loop: " << s.duration << " s, " << s.distance_walked << " m, mean speed " << s.mean_speed
            << " m/s, shank contact " << 100.0 * s.shankContactShare() << " % of steps\n";
}

}  // namespace
