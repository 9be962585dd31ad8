// The sensor error mechanisms, each from its physics: the IMU unit's scale factor, misalignment and
// g-sensitivity; the gear wind-up the motor-side encoders read; the encoders' zero offsets; the contact
// detector on joint torques and its designed delay. And the switch board: every one off gives the recordings
// of the clean sensors, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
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

sim::Scenario scenario(const std::string& extra = "", std::uint64_t seed = 11) {
  return walledStraight("sensor_errors", extra, 8.0, seed, false);
}

// ------------------------------------------------------------------------------------------------ IMU

TEST(ImuErrors, DrawsWithinTheDatasheetBoundsOncePerSeed) {
  const sensors::ImuErrorOptions o;
  const sensors::ImuErrors a(o, 1), b(o, 1), c(o, 2);
  EXPECT_EQ(a.gyroMatrix(), b.gyroMatrix());
  EXPECT_NE(a.gyroMatrix(), c.gyroMatrix());
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      const double gyro = a.gyroMatrix()(r, k) - (r == k), accel = a.accelMatrix()(r, k) - (r == k);
      EXPECT_LE(std::abs(gyro), r == k ? o.gyro_scale_factor : o.gyro_misalignment);
      EXPECT_LE(std::abs(accel), r == k ? o.accel_scale_factor : o.accel_misalignment);
      EXPECT_LE(std::abs(a.gSensitivity()(r, k)), o.gyro_g_sensitivity);
    }
  // The datasheet's 0.072 deg/s per g is the rms response of an axis: elements uniform in +-k, rms k / sqrt(3).
  double sum = 0.0;
  const int n = 300;
  for (int s = 0; s < n; ++s) sum += sensors::ImuErrors(o, 100 + s).gSensitivity().squaredNorm();
  EXPECT_NEAR(std::sqrt(sum / (3.0 * n)) / o.gyro_g_sensitivity, 1.0, 0.05);  // row norm, rms over units
}

// Two IMUs on the same standing robot with the same seed, one with the unit's errors: their noise and
// biases are the same draws, so the difference is the errors alone. At rest the gyro reads the
// g-sensitivity times gravity's specific force, and the accelerometer the specific force through the
// unit's gains and axes (the static part is what a robot's rest calibration takes for bias).
TEST(ImuErrors, AtRestTheGyroReadsGravityThroughItsGSensitivity) {
  const auto sc = scenario();
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world, standing());
  sensors::ImuOptions plain_options;
  plain_options.errors.enabled = false;
  sensors::Imu plain(world.model(), plain_options, sc.seed), unit(world.model(), {}, sc.seed);
  ASSERT_TRUE(unit.errors().has_value());
  ASSERT_FALSE(plain.errors().has_value());
  Eigen::Vector3d gyro_diff = Eigen::Vector3d::Zero(), predicted = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_diff = Eigen::Vector3d::Zero(), accel_predicted = Eigen::Vector3d::Zero();
  int n = 0;
  simulation.run(2.0, "", {}, [&](mjData* d, const sim::StepStart& s) {
    if (std::lround(s.time * 1000) % 10 != 0) return;
    const msg::ImuSample p = plain.sample(d, s.time), u = unit.sample(d, s.time);
    const Eigen::Vector3d f = p.accel - plain.accelBias();  // the true specific force, within noise
    gyro_diff += u.gyro - p.gyro;
    predicted += unit.errors()->gSensitivity() * f;
    accel_diff += u.accel - p.accel;
    accel_predicted += (unit.errors()->accelMatrix() - Eigen::Matrix3d::Identity()) * f;
    ++n;
  });
  gyro_diff /= n, predicted /= n, accel_diff /= n, accel_predicted /= n;
  std::cout << "g-sensitivity at rest: " << gyro_diff.transpose() << " rad/s (predicted " << predicted.transpose()
            << "); accel gains and axes: " << accel_diff.transpose() << " m/s^2\n";
  EXPECT_GT(gyro_diff.norm(), 1e-4);  // larger than the gyro's white noise on a 2 s mean by far
  EXPECT_LT((gyro_diff - predicted).norm(), 1e-3 * gyro_diff.norm());
  EXPECT_LT((accel_diff - accel_predicted).norm(), 1e-5);
}

TEST(ImuErrors, ScaleFactorAndMisalignmentActOnTheRate) {
  const sensors::ImuErrors e({}, 7);
  const Eigen::Vector3d omega(0.0, 0.0, M_PI / 2.0);  // a 90 deg/s turn about z, no specific force
  const Eigen::Vector3d read = e.gyro(omega, Eigen::Vector3d::Zero());
  EXPECT_NEAR(read.z() / omega.z() - 1.0, e.gyroMatrix()(2, 2) - 1.0, 1e-15);  // the z gain
  EXPECT_NEAR(read.x(), e.gyroMatrix()(0, 2) * omega.z(), 1e-15);              // leaks into x and y
  EXPECT_NEAR(read.y(), e.gyroMatrix()(1, 2) * omega.z(), 1e-15);
  EXPECT_GT(std::abs(read.x()) + std::abs(read.y()), 0.0);
}

// ----------------------------------------------------------------------------------------- encoders

TEST(DriveTrainCompliance, TheTorsionCurveIsTheGearSourcesOwn) {
  const sensors::DriveTrainComplianceOptions o;
  // Below T1 the wind-up is torque over stiffness K1.
  EXPECT_DOUBLE_EQ(sensors::gearWindUp(o, 20.0), 20.0 / o.stiffness_1);
  EXPECT_DOUBLE_EQ(sensors::gearWindUp(o, -20.0), -20.0 / o.stiffness_1);
  // Harmonic Drive's worked example: 60 N m winds the gear by 7.15e-4 rad (2.5 arcmin).
  EXPECT_NEAR(sensors::gearWindUp(o, 60.0), 7.15e-4, 0.005e-4);
  // Continuous at both limit torques, and K3 beyond T2.
  EXPECT_NEAR(sensors::gearWindUp(o, o.limit_torque_2 + 1.0) - sensors::gearWindUp(o, o.limit_torque_2),
              1.0 / o.stiffness_3, 1e-15);
}

// The encoders of a standing robot with and without the compliant gear: the difference is the joints'
// deflection, torque over stiffness, with the torque the actuators put on the joints.
TEST(DriveTrainCompliance, TheEncoderReadsTheJointDeflectedByTorqueOverStiffness) {
  const auto sc = scenario();
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world, standing());
  sensors::JointEncoderOptions rigid;
  rigid.position_noise = rigid.velocity_noise = rigid.position_resolution = rigid.velocity_resolution = 0.0;
  rigid.compliance.enabled = rigid.zero_offsets.enabled = false;
  sensors::JointEncoderOptions compliant = rigid;
  compliant.compliance.enabled = true;
  sensors::JointEncoders a(world.model(), rigid, 1), b(world.model(), compliant, 1);
  const mjModel* m = world.model();
  const int knee = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "FL_knee")];
  double torque = 0.0, deflection = 0.0;
  simulation.run(1.0, "", {}, [&](mjData* d, const sim::StepStart& s) {
    const auto ra = a.sample(s.qpos.data(), s.qvel.data(), d->qfrc_actuator, s.time, {});
    const auto rb = b.sample(s.qpos.data(), s.qvel.data(), d->qfrc_actuator, s.time, {});
    torque = d->qfrc_actuator[knee];
    deflection = rb.position[2] - ra.position[2];
  });
  std::cout << "standing FL knee: " << torque << " N m, encoder reads the joint " << deflection * 180.0 / M_PI
            << " deg ahead\n";
  ASSERT_GT(std::abs(torque), 1.0);  // the knee carries the robot
  ASSERT_LT(std::abs(torque), compliant.compliance.limit_torque_1);
  EXPECT_NEAR(deflection, torque / compliant.compliance.stiffness_1, 1e-12);
}

TEST(EncoderZeroOffsets, EachRobotReadsItsJointsFromItsOwnZeros) {
  const sensors::EncoderZeroOffsetOptions o;
  std::vector<double> all;
  for (std::uint64_t seed = 0; seed < 200; ++seed)
    for (const double x : sensors::drawZeroOffsets(o, seed)) all.push_back(x);
  double sum2 = 0.0;
  for (const double x : all) sum2 += x * x;
  EXPECT_NEAR(std::sqrt(sum2 / all.size()) / o.stddev, 1.0, 0.05);
  EXPECT_EQ(sensors::drawZeroOffsets(o, 3), sensors::drawZeroOffsets(o, 3));

  sim::World world(scenario(), kRobot);
  mj_forward(world.model(), world.data());
  const mjData* d = world.data();
  sensors::JointEncoderOptions e;
  e.position_noise = e.position_resolution = 0.0;
  e.compliance.enabled = false;
  sensors::JointEncoders encoders(world.model(), e, 3);
  for (int k = 0; k < 3; ++k) {  // constant: the same offset at every sample
    const auto s = encoders.sample(d->qpos, d->qvel, d->qfrc_actuator, k / 180.0, {});
    const int q = world.model()->jnt_qposadr[mj_name2id(world.model(), mjOBJ_JOINT, "HR_knee")];
    EXPECT_NEAR(s.position[11] - d->qpos[q], encoders.zeroOffsets()[11], 1e-15);
  }
}

// ------------------------------------------------------------------------------------------ contacts

// A real leg's Jacobian (the standing robot's FL leg), a joint-torque step that means a 150 N push of the
// ground at t0, sampled at the contact stream's cadence: the flag rises at the first sample at least the
// designed delay after the step, and not before.
TEST(ContactDetector, ATorqueStepGivesTouchdownAfterTheDesignedDelay) {
  sim::World world(scenario(), kRobot);
  const mjModel* m = world.model();
  mjData* d = world.data();
  mj_forward(m, d);
  const int geom = mj_name2id(m, mjOBJ_GEOM, "FL_foot");
  std::vector<mjtNum> jacp(3 * m->nv);
  mj_jac(m, d, jacp.data(), nullptr, d->geom_xpos + 3 * geom, m->geom_bodyid[geom]);
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k) {
    const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, msg::kJointNames[k])];
    for (int r = 0; r < 3; ++r) J(r, k) = jacp[r * m->nv + dof];
  }
  const Eigen::Vector3d push(5.0, -3.0, 150.0);  // N, the ground on the foot
  const Eigen::Vector3d tau = J.transpose() * push;  // the joint torques the push explains
  ASSERT_NEAR(sensors::ContactDetector::normalForce(J, tau), 150.0, 1e-9);

  const sensors::ContactSensorOptions o;
  sensors::ContactDetector detector(o.detector, o.on_force, o.off_force);
  const double t0 = 1.0, delay = detector.touchdownDelay(150.0);
  std::cout << "designed touchdown delay for a 150 N step: " << delay * 1e3 << " ms\n";
  EXPECT_GT(delay, 0.0);
  double flagged = -1.0, last_before = 0.0;
  for (int k = 0; k < 360; ++k) {
    const double t = std::floor(k * 1000.0 / 180.0 + 1.0 - 1e-9) / 1000.0;  // first 1 kHz step at k / 180
    const Eigen::Vector3d torque = t >= t0 ? tau : Eigen::Vector3d::Zero();
    const bool on = detector.update(0, sensors::ContactDetector::normalForce(J, torque), t);
    if (on && flagged < 0.0) flagged = t;
    if (t < t0) last_before = t;
  }
  ASSERT_GT(flagged, 0.0);
  // The filter takes each sample's torque as held since the previous sample (it cannot know when in between
  // the step came): the flag rises at the first sample at least the delay after the last one before the step.
  EXPECT_GE(flagged - last_before, delay - 1e-12);
  EXPECT_LT(flagged - last_before, delay + 1.0 / 180.0 + 1e-3);  // within one sample (plus the 1 ms grid)
}

// Walking: the torque-based detector against the force plate (the same thresholds on the true force). The
// touchdown impact loads the foot within a sample, so the estimate crosses the threshold at once or a
// sample or two late; never early, and (on level ground) with no touchdown the plate does not see.
TEST(ContactDetector, WhileWalkingTouchdownsFollowTheTrueForceWithinTwoSamples) {
  const auto sc = scenario();
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world);
  sensors::ContactSensorOptions plate_options;
  plate_options.detector.enabled = false;
  sensors::ContactSensors plate(world.model(), plate_options), detector(world.model(), {});
  std::array<bool, msg::kLegs> was_plate{}, was_det{};
  std::array<double, msg::kLegs> plate_rise{};
  std::vector<double> delays;
  int plate_touchdowns = 0, detector_touchdowns = 0, unmatched = 0;
  long k = 0;
  simulation.run(8.0, "", {}, [&](mjData* d, const sim::StepStart& s) {
    if (s.time + 1e-9 < k / 180.0) return;
    ++k;
    const auto p = plate.sample(world.model(), d, s.qvel.data(), s.time);
    const auto q = detector.sample(world.model(), d, s.qvel.data(), s.time);
    for (int f = 0; f < msg::kLegs; ++f) {
      if (s.time > 1.5 && p.contact[f] && !was_plate[f]) ++plate_touchdowns, plate_rise[f] = s.time;
      if (s.time > 1.5 && q.contact[f] && !was_det[f]) {
        ++detector_touchdowns;
        const double lag = s.time - plate_rise[f];
        if (p.contact[f] && lag < 0.2) delays.push_back(lag); else ++unmatched;
      }
      was_plate[f] = p.contact[f], was_det[f] = q.contact[f];
    }
  });
  ASSERT_GT(plate_touchdowns, 20);
  std::sort(delays.begin(), delays.end());
  ASSERT_FALSE(delays.empty());
  const double median = delays[delays.size() / 2];
  std::cout << "walking 6.5 s: " << plate_touchdowns << " touchdowns on the plate, " << detector_touchdowns
            << " from the torques (" << unmatched << " without a plate touchdown), median delay " << median * 1e3
            << " ms\n";
  EXPECT_LE(unmatched, detector_touchdowns / 10);
  EXPECT_GE(delays.front(), 0.0);
  EXPECT_LE(median, 2.0 / 180.0 + 1e-3);
}

// ------------------------------------------------------------------------------------------ profiles

void record(const sim::Scenario& sc, const sensors::SensorOptions& options, const fs::path& dir) {
  sim::World world(sc, kRobot);
  sim::Simulation simulation(world);
  sensors::SensorSuite suite(world, options, dir.string(), kUrdf);
  simulation.run(2.0, dir.string(), {}, [&](mjData* d, const sim::StepStart& s) { suite.observe(d, s); });
  suite.flush();
}

// The ideal profile switches every sensor mechanism off, and then the streams are those of the plain
// sensors (options with every mechanism off by hand), bit for bit; the realistic profile changes each of
// imu.csv, joints.csv and contacts.csv. The metadata says which mechanisms were on.
TEST(Profiles, IdealGivesThePlainSensorsBitForBitAndTheMetadataListsWhatWasOn) {
  const auto ideal = scenario("sensors: {profile: ideal}\n");
  const auto realistic = scenario();
  sensors::SensorOptions plain = sensors::sensorOptions(realistic);
  plain.imu.errors.enabled = plain.encoders.compliance.enabled = plain.encoders.zero_offsets.enabled = false;
  plain.contacts.detector.enabled = false;
  plain.radar.cell_elevation = plain.radar.multipath = plain.radar.signal_levels = false;
  const ScratchDir a("sensor_errors_ideal"), b("sensor_errors_plain"), c("sensor_errors_realistic");
  record(ideal, sensors::sensorOptions(ideal), a.path());
  record(ideal, plain, b.path());
  record(realistic, sensors::sensorOptions(realistic), c.path());
  for (const char* file : {"radar.csv", "radar_scans.csv", "imu.csv", "joints.csv", "contacts.csv"})
    EXPECT_TRUE(slurp(a / file) == slurp(b / file)) << file;
  for (const char* file : {"imu.csv", "joints.csv", "contacts.csv"})
    EXPECT_FALSE(slurp(a / file) == slurp(c / file)) << file;
  EXPECT_EQ(msg::readDataset(a.path().string()).meta.mechanisms, "none");
  const std::string on = msg::readDataset(c.path().string()).meta.mechanisms;
  for (const char* name : {"imu_errors", "drive_train_compliance", "kinematic_calibration", "contact_detector"})
    EXPECT_NE(on.find(name), std::string::npos) << on;
}

}  // namespace
