// summary.json (sim/simulation's writeSummary): valid JSON whatever the scenario's name and the fall's reason
// hold, with the run's figures, and an error that names the file when it cannot be written.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/source_paths.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "test_support.hpp"

namespace coral::sim {
namespace {

TEST(RunSummary, EscapesNamesAndReasonsAndNamesAFileItCannotWrite) {
  const test::ScratchDir dir("test_run_summary");
  RunSummary s;
  s.scenario = "a \"quoted\"\nname\\";
  s.seed = 18446744073709551615ull;
  s.duration = 12.34567;
  s.fall = Fall{3.5, Eigen::Vector3d(1, 2, 3), 4.0, "FL_thigh touched \"step 7\""};
  writeSummary(s, (dir / "summary.json").string());
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["scenario"], s.scenario);
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), s.seed);
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 12.346);
  EXPECT_TRUE(j["fell"].get<bool>());
  EXPECT_EQ(j["fall"]["reason"], s.fall->reason);
  try {
    writeSummary(s, (dir / "nowhere" / "summary.json").string());
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere/summary.json"), std::string::npos) << e.what();
  }
}

// A fault that would begin after the run ended (here: the route is done long before) is a warning in the
// summary, not a silent no-op.
TEST(RunSummary, WarnsOfAFaultThatBeganAfterTheRunEnded) {
  const Scenario scenario = parseScenario(
      "name: short\nseed: 2\nduration: 30\nspeed: 0.85\nroute: {width: 1.8, segments: [straight: {length: 0.5}]}\n"
      "faults:\n  - radar_dropout: {start: 25, end: 28}\n",
      "short.yaml");
  World world(scenario, coral::robotModelPath().string());
  Simulation simulation(world);
  const RunSummary summary = simulation.run(scenario.duration, "");
  ASSERT_LT(summary.duration, 25.0) << "the run should end with its short route";
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("radar_dropout (line 7)"), std::string::npos) << summary.warnings[0];
}

// MuJoCo's own warnings reach the summary (and summary.json) with the simulated time of each. The observer
// here breaks its promise not to change the state, to make MuJoCo warn mid-run: a NaN velocity at 0.5 s.
TEST(RunSummary, KeepsMujocoWarningsWithTheirSimulatedTime) {
  const Scenario scenario = parseScenario(
      "name: nan-velocity\nseed: 2\nduration: 2\nspeed: 0.85\nroute: {width: 1.8, segments: [straight: {length: 3}]}\n",
      "nan.yaml");
  World world(scenario, coral::robotModelPath().string());
  Simulation simulation(world);
  bool broken = false;
  testing::internal::CaptureStderr();
  const RunSummary summary = simulation.run(1.0, "", {}, [&](mjData* d, const StepStart& start) {
    if (broken || start.time < 0.5) return;
    d->qvel[0] = NAN;
    broken = true;
  });
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("warning: MuJoCo: Nan, Inf or huge value in QVEL"), std::string::npos) << printed;
  ASSERT_FALSE(summary.warnings.empty());
  EXPECT_EQ(summary.warnings[0].rfind("t = 0.50", 0), 0u) << summary.warnings[0];
  EXPECT_NE(summary.warnings[0].find("MuJoCo: Nan, Inf or huge value in QVEL"), std::string::npos)
      << summary.warnings[0];
  const test::ScratchDir dir("test_run_summary_mujoco");
  writeSummary(summary, (dir / "summary.json").string());
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["warnings"][0].get<std::string>(), summary.warnings[0]);
}

}  // namespace
}  // namespace coral::sim
