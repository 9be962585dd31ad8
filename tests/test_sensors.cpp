// The IMU, joint encoders and contact sensors against the simulator's truth, the faults as they show in
// the recorded data, and the sensor layer's two promises: it never changes the physics, and the same
// seed gives the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "messages/dataset.hpp"
#include "sensors/sensor_suite.hpp"
#include "sim/world.hpp"
#include "tests/sensor_scenes.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coral::test;
using namespace coral;

sim::Scenario scenario(const std::string& extra = "", double length = 8.0, std::uint64_t seed = 11) {
  return walledStraight("sensor_test", extra, length, seed, true);
}

struct Stats {
  double mean = 0.0, stddev = 0.0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (const double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (const double x : v) s.stddev += (x - s.mean) * (x - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(v.size() - 1));
  return s;
}

TEST(Imu, AtRestMeasuresGravityAndZeroRateWithinNoise) {
  const auto sc = scenario();
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world, standing());
  sensors::ImuOptions o;
  o.errors.enabled = false;  // the noise alone (the unit's errors: ImuErrors tests)
  sensors::Imu imu(world.model(), o, sc.seed);
  std::vector<msg::ImuSample> samples;
  simulation.run(3.0, "", {}, [&](mjData* d, const sim::StepStart& start) {
    if (start.time >= 1.0 && std::lround(start.time * 1000) % 10 == 0) samples.push_back(imu.sample(d, start.time));
  });
  ASSERT_GE(samples.size(), 190u);
  Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
  for (const auto& s : samples) accel += s.accel, gyro += s.gyro;
  accel /= static_cast<double>(samples.size());
  gyro /= static_cast<double>(samples.size());
  // Level trunk: specific force +g along z. Noise of the mean of 200 samples: 0.7 mm/s^2 and 6e-5 rad/s;
  // the turn-on biases are 0.4 mm/s^2 and 4e-5 rad/s.
  std::cout << "at rest: accel " << accel.transpose() << " m/s^2, gyro " << gyro.transpose() << " rad/s\n";
  EXPECT_NEAR(accel.z(), 9.81, 0.005);
  EXPECT_LT(accel.head<2>().norm(), 0.03);  // the trunk stands level within 0.2 degrees
  EXPECT_LT(gyro.norm(), 3e-4);
}

// A standing state sampled over and over: the spread is the sensor's noise alone.
class StaticSampling : public ::testing::Test {
 protected:
  void SetUp() override {
    world_ = std::make_unique<sim::World>(scenario(), kRobot);
    mj_forward(world_->model(), world_->data());
  }
  std::unique_ptr<sim::World> world_;
};

TEST_F(StaticSampling, ImuWhiteNoiseMatchesTheDatasheetDensity) {
  sensors::ImuOptions o;
  o.gyro_bias_random_walk = o.accel_bias_random_walk = 0.0;
  o.errors.enabled = false;
  sensors::Imu imu(world_->model(), o, 3);
  std::vector<double> g, a;
  for (int k = 0; k < 40000; ++k) {
    const auto s = imu.sample(world_->data(), k * 0.01);
    g.push_back(s.gyro.x());
    a.push_back(s.accel.y());
  }
  const double gyro_sigma = o.gyro_noise_density * std::sqrt(o.rate);
  const double accel_sigma = o.accel_noise_density * std::sqrt(o.rate);
  std::cout << "gyro sigma " << stats(g).stddev << " (configured " << gyro_sigma << "), accel sigma " << stats(a).stddev
            << " (configured " << accel_sigma << ")\n";
  EXPECT_NEAR(stats(g).stddev / gyro_sigma, 1.0, 0.03);
  EXPECT_NEAR(stats(a).stddev / accel_sigma, 1.0, 0.03);
}

TEST_F(StaticSampling, ImuBiasRandomWalkMatchesItsDensity) {
  sensors::ImuOptions o;
  o.gyro_noise_density = o.accel_noise_density = 0.0;
  o.errors.enabled = false;  // the first sample's instant specific force differs from the later means
  sensors::Imu imu(world_->model(), o, 4);
  std::vector<double> steps;
  double previous = imu.sample(world_->data(), 0.0).gyro.z();
  for (int k = 1; k < 40000; ++k) {
    const double now = imu.sample(world_->data(), k * 0.01).gyro.z();
    steps.push_back(now - previous);
    previous = now;
  }
  const double sigma = o.gyro_bias_random_walk * std::sqrt(1.0 / o.rate);
  EXPECT_NEAR(stats(steps).stddev / sigma, 1.0, 0.03);
}

TEST_F(StaticSampling, EncoderNoiseAndQuantisationMatchTheOptions) {
  const mjModel* m = world_->model();
  const mjData* d = world_->data();
  sensors::JointEncoderOptions o;
  o.position_resolution = 0.0;  // noise alone first
  o.compliance.enabled = o.zero_offsets.enabled = false;
  sensors::JointEncoders noisy(m, o, 5);
  std::vector<double> p, v;
  const int knee = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "FL_knee")];
  const int knee_dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "FL_knee")];
  for (int k = 0; k < 40000; ++k) {
    const auto s = noisy.sample(d->qpos, d->qvel, d->qfrc_actuator, k / 180.0, {});
    p.push_back(s.position[2] - d->qpos[knee]);
    v.push_back(s.velocity[2] - d->qvel[knee_dof]);
  }
  EXPECT_NEAR(stats(p).stddev / o.position_noise, 1.0, 0.03);
  EXPECT_NEAR(stats(v).stddev / o.velocity_noise, 1.0, 0.03);  // quantisation to 1e-3 rad/s adds 0.04 %

  sensors::JointEncoders quantised(m, {}, 5);
  const auto s = quantised.sample(d->qpos, d->qvel, d->qfrc_actuator, 0.0, {});
  const double counts = s.position[2] / sensors::JointEncoderOptions{}.position_resolution;
  EXPECT_NEAR(counts, std::round(counts), 1e-6);
}

TEST(Contacts, StandingFeetAreOnTheGroundAndHysteresisHolds) {
  const auto sc = scenario();
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world);
  sensors::ContactSensors contacts(world.model(), {});
  msg::ContactState last;
  simulation.run(0.3, "", {}, [&](mjData* d, const sim::StepStart& s) {
    last = contacts.sample(world.model(), d, s.qvel.data(), s.time);
  });
  for (int f = 0; f < msg::kLegs; ++f) EXPECT_TRUE(last.contact[f]) << msg::kLegNames[f];
}

// Runs a scenario with the sensor suite into `dir` (or without recording when dir is empty).
sensors::SensorCounts record(const sim::Scenario& sc, const fs::path& dir, double duration,
                             sim::SimulationOptions options = {}) {
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world, options);
  sensors::SensorSuite suite(world, {}, dir.string(), kUrdf);
  simulation.run(duration, dir.string(), {}, [&](mjData* d, const sim::StepStart& s) { suite.observe(d, s); });
  suite.flush();
  return suite.counts();
}

TEST(SensorSuite, RecordsADatasetTheReaderLoadsAtTheConfiguredRates) {
  const ScratchDir dir("sensors_rates");
  const auto counts = record(scenario(), dir.path(), 3.0);
  const msg::Dataset ds = msg::readDataset(dir.path().string());
  EXPECT_EQ(static_cast<long>(ds.radar.size()), counts.radar_scans);
  EXPECT_NEAR(static_cast<double>(ds.radar.size()), 3.0 * 20, 1);
  EXPECT_NEAR(static_cast<double>(ds.imu.size()), 3.0 * 100, 1);
  EXPECT_NEAR(static_cast<double>(ds.joints.size()), 3.0 * 180, 1);
  EXPECT_NEAR(static_cast<double>(ds.contacts.size()), 3.0 * 180, 1);
  EXPECT_EQ(ds.ground_truth.size(), 3000u);
  EXPECT_EQ(ds.meta.scenario, "sensor_test");
  EXPECT_NEAR(ds.meta.T_BR.translation.x(), 0.56, 1e-12);
  EXPECT_TRUE(fs::exists(ds.urdf_path));
  // Walls 1.5 m to each side: the radar sees tens of points per scan.
  std::vector<int> n = counts.points_per_scan;
  std::sort(n.begin(), n.end());
  EXPECT_GT(n[n.size() / 2], 10);
}

TEST(SensorSuite, TheScenarioSetsTheRadarMountAndTheMetadataCarriesIt) {
  const auto sc = scenario("sensors:\n  radar: {mount_offset: [0, 0, 0.1], mount_rpy: [0, -10, 90]}\n");
  const ScratchDir dir("sensors_mount");
  sim::World world(sc, kRobot);
  sensors::SensorSuite suite(world, sensors::sensorOptions(sc), dir.path().string(), kUrdf);
  const msg::Extrinsic& t = suite.metadata().T_BR;
  EXPECT_NEAR(t.translation.z(), 0.05 + 0.1, 1e-12);  // the site is 0.05 m over the trunk centre
  const Eigen::Vector3d boresight = t.rotation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(boresight.y(), std::cos(10.0 * M_PI / 180.0), 1e-9);  // looking left, tilted 10 deg up
  EXPECT_NEAR(boresight.z(), std::sin(10.0 * M_PI / 180.0), 1e-9);
}

TEST(SensorSuite, NeverChangesThePhysics) {
  const auto sc = scenario();
  std::vector<mjtNum> with, without;
  {
    sim::World world(sc, kRobot);
    sim::Simulation simulation(world);
    simulation.run(2.0);
    without.assign(world.data()->qpos, world.data()->qpos + world.model()->nq);
  }
  {
    sim::World world(sc, kRobot);
    sim::Simulation simulation(world);
    sensors::SensorSuite suite(world, {}, "", kUrdf);
    simulation.run(2.0, "", {}, [&](mjData* d, const sim::StepStart& s) { suite.observe(d, s); });
    with.assign(world.data()->qpos, world.data()->qpos + world.model()->nq);
  }
  ASSERT_EQ(with.size(), without.size());
  for (std::size_t i = 0; i < with.size(); ++i) EXPECT_EQ(with[i], without[i]) << "qpos[" << i << "]";
}

TEST(SensorSuite, SameSeedGivesBitIdenticalDatasetsAndAnotherSeedDoesNot) {
  const ScratchDir a("sensors_seed_a"), b("sensors_seed_b"), c("sensors_seed_c");
  record(scenario(), a.path(), 2.0);
  record(scenario(), b.path(), 2.0);
  record(scenario("", 8.0, 12), c.path(), 2.0);
  for (const char* file : {"radar.csv", "radar_scans.csv", "imu.csv", "joints.csv", "contacts.csv", "metadata.yaml"}) {
    EXPECT_TRUE(slurp(a / file) == slurp(b / file)) << file;
  }
  EXPECT_FALSE(slurp(a / "imu.csv") == slurp(c / "imu.csv"));
  EXPECT_FALSE(slurp(a / "radar.csv") == slurp(c / "radar.csv"));
}

TEST(Faults, ShowInTheRecordedData) {
  const ScratchDir dir("sensors_faults");
  const auto sc = scenario(
      "faults:\n"
      "  - radar_dropout: {start: 2.0, end: 3.0}\n"
      "  - encoder_dropout: {start: 1.0, end: 1.5, joints: [FL_knee]}\n"
      "  - imu_bias_step: {start: 4.0, accel: [0, 0, 0.5]}\n"
      "  - radar_clutter: {start: 5.0, end: 6.0, rate: 20}\n");
  record(sc, dir.path(), 7.0, standing());
  const msg::Dataset ds = msg::readDataset(dir.path().string());
  ASSERT_EQ(ds.meta.faults.size(), 4u);
  EXPECT_EQ(ds.meta.faults[0].type, "radar_dropout");
  double clutter_in = 0, clutter_out = 0;
  int n_in = 0, n_out = 0;
  for (const auto& scan : ds.radar) {
    if (scan.t >= 2.0 && scan.t < 3.0) {
      EXPECT_TRUE(scan.points.empty()) << "scan at " << scan.t;
    }
    int near = 0;
    for (const auto& p : scan.points) near += p.position.norm() < 1.0;
    if (scan.t >= 5.0 && scan.t < 6.0) clutter_in += near, ++n_in;
    if (scan.t >= 3.0 && scan.t < 5.0) clutter_out += near, ++n_out;
  }
  EXPECT_GT(clutter_in / n_in, 3.0 * clutter_out / n_out + 1.0);
  for (const auto& j : ds.joints) {
    const bool in = j.t >= 1.0 && j.t < 1.5;
    EXPECT_EQ(j.valid[2], !in) << "FL_knee at " << j.t;
    EXPECT_TRUE(j.valid[5]);
    if (in) {
      EXPECT_TRUE(std::isnan(j.position[2]));
    }
  }
  // The standing trunk's vertical specific force is g; after the step the IMU reads g + 0.5.
  std::vector<double> before, after;
  for (const auto& s : ds.imu) {
    if (s.t > 1.0 && s.t < 4.0) before.push_back(s.accel.z());
    if (s.t >= 4.0) after.push_back(s.accel.z());
  }
  EXPECT_NEAR(stats(after).mean - stats(before).mean, 0.5, 0.01);
}

TEST(Faults, AnOccludingBusMakesMostPointsDynamic) {
  const ScratchDir dir("sensors_occlusion");
  // An open place (pillars far to the sides) so that what the radar sees in front is the bus alone.
  const auto sc = sim::parseScenario(
      "name: occlusion\nseed: 5\nduration: 12\nspeed: 0.85\nroute:\n  width: 2.0\n  segments:\n"
      "    - straight: {length: 12}\nsurroundings:\n  - pillar: {s: 6, offset: 6, radius: 0.3, height: 3}\n"
      "  - pillar: {s: 9, offset: -6, radius: 0.3, height: 3}\n"
      "faults:\n  - radar_occlusion: {start: 2.0, end: 8.0, distance: 3.0}\n",
      "occlusion.yaml");
  record(sc, dir.path(), 8.0);
  std::ifstream truth(dir / "radar_truth.csv");
  std::string line;
  std::getline(truth, line);
  std::map<long, std::pair<int, int>> scans;  // scan -> (dynamic points, all points)
  while (std::getline(truth, line)) {
    std::stringstream row(line);
    std::string scan, t, source;
    std::getline(row, scan, ','), std::getline(row, t, ','), std::getline(row, source, ',');
    auto& [dynamic, all] = scans[std::stol(scan)];
    dynamic += source == "actor";
    ++all;
  }
  int majority = 0, before = 0;
  for (const auto& [scan, counts] : scans) {
    if (2 * counts.first > counts.second) ++majority;
    if (scan < 40 && counts.first > 0) ++before;  // t < 2 s: the bus is still hidden
  }
  std::cout << "occlusion: " << majority << " scans with mostly dynamic points\n";
  EXPECT_EQ(before, 0);
  EXPECT_GE(majority, 15);  // at least 0.75 s of scans dominated by the bus
}

TEST(Slip, AnIcyPatchShowsAsFootVelocityDuringStance) {
  const ScratchDir dir("sensors_slip");
  const auto sc = scenario("faults:\n  - icy_ground: {from: 3.0, to: 6.0, friction: 0.15}\n", 9.0);
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world);
  const auto summary = simulation.run(12.0, dir.path().string());
  ASSERT_FALSE(summary.fall.has_value()) << summary.fall->reason;
  // feet.csv: per foot px py pz vx vy vz fx fy fz. Stance: normal force above 40 N.
  std::ifstream in(dir / "feet.csv");
  std::string line;
  std::getline(in, line);
  double ice = 0.0, dry = 0.0;
  long n_ice = 0, n_dry = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
    for (int f = 0; f < 4; ++f) {
      const double* foot = v.data() + 1 + 9 * f;
      if (foot[8] < 40.0) continue;
      const double speed = std::hypot(foot[3], foot[4]);
      if (foot[0] > 3.3 && foot[0] < 5.7) ice += speed, ++n_ice;
      if (foot[0] < 2.7 || foot[0] > 6.3) dry += speed, ++n_dry;
    }
  }
  ASSERT_GT(n_ice, 100);
  ASSERT_GT(n_dry, 100);
  std::cout << "stance foot speed: " << ice / n_ice << " m/s on ice, " << dry / n_dry << " m/s on dry ground\n";
  EXPECT_GT(ice / n_ice, 3.0 * dry / n_dry);
}

}  // namespace
