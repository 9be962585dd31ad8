// The accelerometer's spectrum from recorded imu.csv files, at rest and while trotting (issue: trunk
// vibration at the IMU): at rest it is the datasheet's white noise floor, which proves the spectrum; while
// trotting the gait's accelerations rise far above it at low frequencies, and the band above them is the
// "accelerometer noise while trotting" to set against the datasheet's density.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "experiments/imu_spectrum.hpp"
#include "messages/dataset.hpp"
#include "sensors/sensor_suite.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "common/source_paths.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coral;

const sim::Scenario kScenario = sim::parseScenario(
    "name: imu_spectrum\nseed: 21\nduration: 20\nspeed: 0.85\nroute:\n  width: 2.0\n  segments:\n"
    "    - straight: {length: 14}\n",
    "imu_spectrum.yaml");

// Records `seconds` of the scenario (standing all along when `stand`) and reads its dataset back.
msg::Dataset recorded(bool stand, double seconds, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  sim::SimulationOptions options;
  if (stand) options.follower.start_delay = 1e9;
  sim::World world(kScenario, coral::robotModelPath().string());
  sim::Simulation simulation(world, options);
  sensors::SensorSuite suite(world, sensors::sensorOptions(kScenario), dir.string(), coral::robotUrdfPath().string());
  simulation.run(seconds, dir.string(), {}, [&](mjData* d, const sim::StepStart& s) { suite.observe(d, s); });
  suite.flush();
  return msg::readDataset(dir.string());
}

TEST(ImuSpectrum, AtRestTheDatasheetFloorWhileTrottingTheGaitAboveIt) {
  const test::ScratchDir base("imu_spectrum");
  const double datasheet = sensors::ImuOptions{}.accel_noise_density;
  const msg::Dataset rest = recorded(true, 12.0, base / "rest");
  const msg::Dataset trot = recorded(false, 14.0, base / "trot");
  const auto at_rest = experiments::accelSpectrum(rest.imu, 1.0, 12.0);
  const auto trotting = experiments::accelSpectrum(trot.imu, 3.0, 14.0);  // the gait settled
  experiments::writeSpectrumCsv(at_rest, (base / "rest" / "accel_spectrum.csv").string());
  experiments::writeSpectrumCsv(trotting, (base / "trot" / "accel_spectrum.csv").string());
  const double floor_rest = experiments::bandDensity(at_rest, 10.0, 45.0);
  const double floor_trot = experiments::bandDensity(trotting, 10.0, 45.0);
  const double gait_rest = experiments::bandDensity(at_rest, 1.0, 8.0);
  const double gait_trot = experiments::bandDensity(trotting, 1.0, 8.0);
  std::printf("accelerometer density (ug/sqrt(Hz)), datasheet %.0f: at rest %.0f (1-8 Hz) %.0f (10-45 Hz); "
              "trotting %.0f (1-8 Hz) %.0f (10-45 Hz)\n", datasheet / 9.80665e-6, gait_rest / 9.80665e-6,
              floor_rest / 9.80665e-6, gait_trot / 9.80665e-6, floor_trot / 9.80665e-6);
  EXPECT_GT(at_rest.segments, 10);
  EXPECT_NEAR(at_rest.rate, 100.0, 0.5);
  EXPECT_NEAR(floor_rest / datasheet, 1.0, 0.15);  // the white noise alone: the spectrum is right
  EXPECT_GT(gait_trot, 10.0 * gait_rest);           // trotting moves the trunk
}

}  // namespace
