// The IMU attitude filter: exact on a synthetic constant rotation (through a rotated IMU mount and a gyro
// bias learnt at rest), rest detection after a settling trunk and its clear failure without rest, and
// roll/pitch against the simulator's ground truth on a recorded stair run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "estimator/attitude_filter.hpp"
#include "messages/dataset.hpp"
#include "sim/scenario.hpp"
#include "common/source_paths.hpp"
#include "tests/recorded_run.hpp"
#include "tests/test_support.hpp"

namespace {

using namespace coral::test;
using namespace coral;
using estimator::AttitudeFilter;
using estimator::AttitudeTrajectory;
using estimator::detectRest;
using estimator::kStandardGravity;

Eigen::Quaterniond exp(const Eigen::Vector3d& phi) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(phi.norm(), phi.normalized()));
}

double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

// Roll and pitch of R_WB (ZYX Euler angles: neither depends on yaw).
Eigen::Vector2d rollPitch(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(-std::clamp(R(2, 0), -1.0, 1.0))};
}

// The body stands, then turns at a constant omega_B (reached by a linear ramp over one sample interval),
// seen by an IMU mounted at a rotation R_BI with a constant gyro bias; every sample is noise-free and
// consistent with the true attitude. The axis stays fixed and the rate is piecewise linear between
// samples, so the mean-rate rule integrates it exactly.
struct ConstantRotation {
  Eigen::Quaterniond q_WB0 = Eigen::Quaterniond(Eigen::AngleAxisd(-0.035, Eigen::Vector3d::UnitY()) *
                                                Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()));
  Eigen::Vector3d omega_B = Eigen::Vector3d(0.3, -0.2, 0.7);  // rad/s
  Eigen::Vector3d gyro_bias_I = Eigen::Vector3d(0.002, -0.001, 0.003);
  msg::Extrinsic T_BI = [] {
    msg::Extrinsic e;
    e.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
    e.translation = Eigen::Vector3d(0.1, 0.02, -0.03);
    return e;
  }();
  double rest = 0.5, dt = 0.01;

  double rate(double t) const { return std::clamp((t - rest) / dt, 0.0, 1.0); }  // share of omega_B
  double turned(double t) const {  // the integral of rate(t), s
    if (t <= rest) return 0.0;
    if (t <= rest + dt) return 0.5 * (t - rest) * (t - rest) / dt;
    return 0.5 * dt + (t - rest - dt);
  }
  Eigen::Quaterniond R_WB(double t) const { return q_WB0 * exp(omega_B * turned(t)); }
  std::vector<msg::ImuSample> samples(double duration) const {
    std::vector<msg::ImuSample> imu;
    for (int k = 0; k * dt <= duration + 1e-9; ++k) {
      msg::ImuSample s;
      s.t = k * dt;
      const Eigen::Quaterniond q_WI = R_WB(s.t) * T_BI.rotation;
      s.gyro = T_BI.rotation.conjugate() * (rate(s.t) * omega_B) + gyro_bias_I;
      s.accel = q_WI.conjugate() * Eigen::Vector3d(0, 0, kStandardGravity);
      imu.push_back(s);
    }
    return imu;
  }
};

TEST(AttitudeFilter, ConstantRotationGivesTheExactIntegral) {
  const ConstantRotation truth;
  const AttitudeTrajectory trajectory(truth.samples(4.0), truth.T_BI);
  EXPECT_DOUBLE_EQ(trajectory.rest().t_begin, 0.0);
  EXPECT_NEAR(trajectory.rest().t_end, truth.rest, 1e-9);
  EXPECT_LT((trajectory.rest().mean_gyro_I - truth.gyro_bias_I).norm(), 1e-15);
  // At the samples, and between them where the rate is constant (slerp is then exact too).
  for (const double t : {0.0, 0.3, 0.5, 0.51, 0.515, 1.234, 2.5, 3.995, 4.0})
    EXPECT_LT(angle(trajectory.R_WB(t), truth.R_WB(t)), 1e-12) << "t = " << t;
  // Held outside the span.
  EXPECT_LT(angle(trajectory.R_WB(9.0), truth.R_WB(4.0)), 1e-12);
}

TEST(AttitudeFilter, ReportsTheBodyRateBiasCorrected) {
  const ConstantRotation truth;
  const std::vector<msg::ImuSample> imu = truth.samples(1.0);
  AttitudeFilter filter(detectRest(imu), truth.T_BI);
  for (const msg::ImuSample& s : imu) filter.add(s);
  EXPECT_EQ(filter.ignored(), 1);  // the rest's first sample: the filter's start
  EXPECT_DOUBLE_EQ(filter.time(), 1.0);
  EXPECT_LT((filter.omega_B() - truth.omega_B).norm(), 1e-12);
  EXPECT_LT((filter.gyroBias_I() - truth.gyro_bias_I).norm(), 1e-15);
}

// The trunk drops onto its legs (accelerometer swinging by 1 m/s^2), stands 0.4 s, then walks.
std::vector<msg::ImuSample> settleStandWalk(double stand_from, double walk_from, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gyro_noise(0.0, 8.7e-4), accel_noise(0.0, 0.0098);  // 3DM-GX5-25 at 100 Hz
  std::vector<msg::ImuSample> imu;
  for (int k = 0; k < 200; ++k) {
    msg::ImuSample s;
    s.t = 0.01 * k;
    s.gyro = Eigen::Vector3d(gyro_noise(rng), gyro_noise(rng), gyro_noise(rng));
    s.accel = Eigen::Vector3d(accel_noise(rng), accel_noise(rng), kStandardGravity + accel_noise(rng));
    if (s.t < stand_from) s.accel.z() += std::cos(30.0 * s.t);
    if (s.t >= walk_from) s.gyro.x() += 0.2 * std::sin(12.0 * (s.t - walk_from)), s.accel.x() += 1.5;
    imu.push_back(s);
  }
  return imu;
}

TEST(RestDetection, FindsTheStandAfterTheTrunkSettles) {
  const estimator::RestPeriod rest = detectRest(settleStandWalk(0.3, 0.7, 3));
  EXPECT_GE(rest.t_begin, 0.25);  // the settling's last swing is within the noise
  EXPECT_LE(rest.t_begin, 0.31);
  EXPECT_NEAR(rest.t_end, 0.69, 1e-9);
  EXPECT_NEAR(rest.mean_accel_I.z(), kStandardGravity, 0.01);
}

TEST(RestDetection, FailsClearlyWithoutRest) {
  try {
    detectRest(settleStandWalk(0.3, 0.4, 3));  // stands 0.1 s only: shorter than the minimum window
    FAIL() << "no rest period expected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no rest period"), std::string::npos) << e.what();
  }
  EXPECT_THROW(detectRest({}), std::runtime_error);
}

TEST(AttitudeFilter, RollAndPitchFollowTheGroundTruthOnARecordedStairRun) {
  const test::ScratchDir dir("attitude_stairs");
  // A recorded run: the stair scenario's first 10 s (standing, then the flight up), simulated here.
  test::recordScenario("stairs", 10.0, dir.path());
  const msg::Dataset data = msg::readDataset(dir.path().string());
  ASSERT_FALSE(data.ground_truth.empty());
  const AttitudeTrajectory trajectory(data.imu, data.meta.T_BI);
  EXPECT_LT(trajectory.rest().t_end, 0.6);  // the stand before the first step
  double sum = 0.0, worst = 0.0;
  int n = 0;
  for (const msg::PoseStamped& gt : data.ground_truth) {
    if (gt.t < trajectory.rest().t_begin || gt.t > trajectory.end()) continue;
    const Eigen::Vector2d e = rollPitch(trajectory.R_WB(gt.t)) - rollPitch(gt.orientation);
    sum += e.squaredNorm() / 2.0, worst = std::max(worst, e.cwiseAbs().maxCoeff()), ++n;
  }
  const double rmse_deg = std::sqrt(sum / n) * 180.0 / M_PI;
  std::printf("stairs 10 s: roll/pitch RMSE %.3f deg, worst %.3f deg over %d ground-truth poses\n", rmse_deg,
              worst * 180.0 / M_PI, n);
  EXPECT_LT(rmse_deg, 0.5);
}

}  // namespace
