// EKF-RIO: its Jacobians against numeric twins, near-zero error on a known trajectory with a noise-free
// IMU and ideal radar scans, and a recorded stair run simulated here (bounded error, nothing non-finite),
// plus the TUM round trip of what it writes.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <random>

#include "estimator/ekf_rio.hpp"
#include "common/so3.hpp"
#include "messages/dataset.hpp"
#include "messages/tum_writer.hpp"
#include "sim/scenario.hpp"
#include "common/source_paths.hpp"
#include "tests/recorded_run.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coral;
using namespace coral::estimator;
using Vector15 = Eigen::Matrix<double, 15, 1>;

// The error between two states in the filter's coordinates: [dp, dv, Log(R_a^T R_b), db_a, db_g].
Vector15 difference(const EkfRioState& a, const EkfRioState& b) {
  Vector15 d;
  d.segment<3>(0) = b.p_WI - a.p_WI;
  d.segment<3>(3) = b.v_W - a.v_W;
  const Eigen::AngleAxisd aa(a.q_WI.conjugate() * b.q_WI);
  d.segment<3>(6) = aa.angle() * aa.axis();
  d.segment<3>(9) = b.b_a - a.b_a;
  d.segment<3>(12) = b.b_g - a.b_g;
  return d;
}

EkfRioState someState() {
  EkfRioState x;
  x.p_WI = {1.0, -2.0, 0.5};
  x.v_W = {0.8, 0.3, -0.2};
  x.q_WI = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.4, 1.0).normalized()));
  x.b_a = {0.02, -0.01, 0.03};
  x.b_g = {0.001, 0.002, -0.003};
  return x;
}

TEST(EkfRio, RadarJacobianMatchesNumeric) {
  const EkfRioState x = someState();
  const Eigen::Vector3d gyro(0.3, -0.5, 0.8), t_IR(0.56, 0.02, 0.05);
  const Eigen::Matrix3d R_IR = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  RadarJacobian H;
  predictRadarVelocity(x, gyro, R_IR, t_IR, &H);
  RadarJacobian numeric;
  const double h = 1e-6;
  for (int i = 0; i < 15; ++i) {
    Vector15 dx = Vector15::Zero();
    dx(i) = h;
    numeric.col(i) = (predictRadarVelocity(x.boxplus(dx), gyro, R_IR, t_IR) -
                      predictRadarVelocity(x.boxplus(-dx), gyro, R_IR, t_IR)) / (2 * h);
  }
  EXPECT_LT((H - numeric).cwiseAbs().maxCoeff(), 1e-8) << "analytic\n" << H << "\nnumeric\n" << numeric;
}

TEST(EkfRio, PropagationJacobianMatchesNumeric) {
  const EkfRioState x = someState();
  const Eigen::Vector3d gyro(0.3, -0.5, 0.8), accel(0.5, -0.3, 9.9);
  const double dt = 0.01, g = kStandardGravity;
  EkfRioCovariance F;
  const EkfRioState next = propagateImu(x, gyro, accel, dt, g, &F);
  EkfRioCovariance numeric;
  const double h = 1e-6;
  for (int i = 0; i < 15; ++i) {
    Vector15 dx = Vector15::Zero();
    dx(i) = h;
    numeric.col(i) = (difference(next, propagateImu(x.boxplus(dx), gyro, accel, dt, g)) -
                      difference(next, propagateImu(x.boxplus(-dx), gyro, accel, dt, g))) / (2 * h);
  }
  EXPECT_LT((F - numeric).cwiseAbs().maxCoeff(), 1e-8) << "analytic\n" << F << "\nnumeric\n" << numeric;
}

// A known trajectory of the IMU frame I: 1 s standing, then a smooth walk that accelerates, climbs,
// turns and rolls, every derivative in closed form. The IMU is mounted rotated in the body (no lever arm,
// so the specific force is exactly the trunk's); the radar sits ahead of it, rotated too.
struct KnownTrajectory {
  double rest = 1.0;
  msg::Extrinsic T_BI = [] {
    msg::Extrinsic e;
    e.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, 1.0, -0.5).normalized()));
    return e;
  }();
  msg::Extrinsic T_BR = [] {
    msg::Extrinsic e;
    e.translation = {0.56, 0.03, 0.05};
    e.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.15, Eigen::Vector3d::UnitY()));
    return e;
  }();

  // f, f', f'' of functions that start from rest with zero acceleration. The walk reaches reve's
  // 0.05 m/s standstill threshold within 60 ms (a scan of a slower robot reads as standing).
  static Eigen::Vector3d walk(double s) {
    const double k = 6.0, e = std::exp(-k * s);
    return {s - (2.0 - e * (2.0 + k * s)) / k, 1.0 - e * (1.0 + k * s), k * k * s * e};
  }
  // (s - sin s) and (1 - cos s)^2 start with zero first and second derivatives.
  static Eigen::Vector3d ramp(double s) { return {s - std::sin(s), 1.0 - std::cos(s), std::sin(s)}; }
  static Eigen::Vector3d bump(double s) {
    const double c = 1.0 - std::cos(s);
    return {c * c, 2.0 * c * std::sin(s), 2.0 * (std::sin(s) * std::sin(s) + c * std::cos(s))};
  }
  struct Sample {
    Eigen::Vector3d p_WB, v_W, a_W, omega_B;
    Eigen::Quaterniond q_WB;
  };
  // Body pose and rates: position x, y, z; ZYX Euler roll phi, pitch theta, yaw psi.
  Sample at(double t) const {
    const double s = std::max(0.0, t - rest);
    const Eigen::Vector3d w = walk(s), r = ramp(s), b = bump(s);
    Sample out;
    out.p_WB = {0.8 * w(0), 0.1 * b(0), 0.1 * w(0)};
    out.v_W = {0.8 * w(1), 0.1 * b(1), 0.1 * w(1)};
    out.a_W = {0.8 * w(2), 0.1 * b(2), 0.1 * w(2)};
    if (t < rest) out.v_W.setZero(), out.a_W.setZero();
    const double phi = 0.02 + 0.05 * b(0), theta = -0.01 - 0.03 * b(0), psi = 0.2 * r(0);
    const double dphi = t < rest ? 0 : 0.05 * b(1), dtheta = t < rest ? 0 : -0.03 * b(1), dpsi = t < rest ? 0 : 0.2 * r(1);
    out.q_WB = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX());
    out.omega_B = {dphi - dpsi * std::sin(theta), dtheta * std::cos(phi) + dpsi * std::sin(phi) * std::cos(theta),
                   -dtheta * std::sin(phi) + dpsi * std::cos(phi) * std::cos(theta)};
    return out;
  }

  // The dataset the robot would record: noise-free IMU at 100 Hz, radar at 20 Hz with 60 static points
  // whose Dopplers are exact.
  msg::Dataset dataset(double duration) const {
    msg::Dataset d;
    d.meta.T_BI = T_BI, d.meta.T_BR = T_BR;
    const Eigen::Quaterniond q_BI = T_BI.rotation;
    for (int k = 0; k * 0.01 <= duration + 1e-9; ++k) {
      const double t = k * 0.01;
      const Sample x = at(t);
      msg::ImuSample imu;
      imu.t = t;
      imu.gyro = q_BI.conjugate() * x.omega_B;
      imu.accel = (x.q_WB * q_BI).conjugate() * (x.a_W + Eigen::Vector3d(0, 0, kStandardGravity));
      d.imu.push_back(imu);
    }
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> az(-0.9, 0.9), el(-0.2, 0.2), range(1.0, 12.0);
    for (int k = 0; k * 0.05 <= duration + 1e-9; ++k) {
      msg::RadarScan scan;
      scan.t = k * 0.05 + 0.003;  // between IMU samples: the runner interpolates one there
      const Sample x = at(scan.t);
      const Eigen::Vector3d v_B = x.q_WB.conjugate() * x.v_W;
      const Eigen::Vector3d v_R = T_BR.rotation.conjugate() * (v_B + x.omega_B.cross(T_BR.translation));
      for (int i = 0; i < 60; ++i) {
        const double a = az(rng), e = el(rng);
        const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
        scan.points.push_back({range(rng) * u, -u.dot(v_R), 20.0});
      }
      d.radar.push_back(scan);
    }
    return d;
  }
};

struct TrackingError {
  double position = 0.0, angle = 0.0;  // worst over the run: m, rad
};
TrackingError trackingError(const KnownTrajectory& truth, const EkfRioRun& run) {
  TrackingError e;
  for (const msg::PoseStamped& pose : run.poses) {
    const KnownTrajectory::Sample x = truth.at(pose.t);
    e.position = std::max(e.position, (pose.position - x.p_WB).norm());
    e.angle = std::max(e.angle, pose.orientation.angularDistance(x.q_WB));
  }
  return e;
}

TEST(EkfRio, FollowsAKnownTrajectoryFromANoiseFreeImuAndIdealRadar) {
  const KnownTrajectory truth;
  const msg::Dataset data = truth.dataset(12.0);
  // Without the standstill rule the only errors left are the discrete integration's.
  EkfRioOptions exact;
  exact.ego_velocity.zero_velocity_threshold = 0.0;
  const EkfRioRun ideal = runEkfRio(data, exact);
  EXPECT_EQ(ideal.accepted, ideal.scans);
  const TrackingError e = trackingError(truth, ideal);
  std::printf("known trajectory, 12 s: worst position error %.2e m, rotation %.2e deg\n", e.position,
              e.angle * 180.0 / M_PI);
  EXPECT_LT(e.position, 1e-4);
  EXPECT_LT(e.angle, 1e-3 * M_PI / 180.0);

  // reve's standstill rule also takes the walk's first 60 ms (under 0.05 m/s) for standing: a few mm.
  const EkfRioRun run = runEkfRio(data, {});
  EXPECT_EQ(run.before_start, 0);
  EXPECT_EQ(run.no_estimate + run.gated, 0);
  EXPECT_GE(run.zero_velocity, 20);  // the 1 s stand
  EXPECT_LE(run.zero_velocity, 22);
  ASSERT_EQ(run.poses.size(), static_cast<std::size_t>(run.scans));
  const TrackingError z = trackingError(truth, run);
  std::printf("  with the standstill rule: worst position error %.2e m, rotation %.2e deg\n", z.position,
              z.angle * 180.0 / M_PI);
  EXPECT_LT(z.position, 5e-3);
  EXPECT_LT(z.angle, 0.03 * M_PI / 180.0);
}

TEST(EkfRio, StaysOnARecordedStairRun) {
  const test::ScratchDir dir("ekf_rio_stairs");
  // A recorded run: the stair scenario's first 8 s (standing, then up the first flight), simulated here.
  test::recordScenario("stairs", 8.0, dir.path());
  const msg::Dataset data = msg::readDataset(dir.path().string());
  EkfRioOptions options;
  options.imu = imuNoiseFromMetadata(data.meta, data.directory);
  const EkfRioRun run = runEkfRio(data, options);
  ASSERT_FALSE(run.poses.empty());
  // The ground truth at the estimate's stamps (both on the simulator's 1 ms grid), after aligning the
  // start pose: position and yaw of the first estimate onto the truth's.
  auto truth = [&](double t) {
    const auto it = std::lower_bound(data.ground_truth.begin(), data.ground_truth.end(), t - 5e-4,
                                     [](const msg::PoseStamped& p, double time) { return p.t < time; });
    return *it;
  };
  const msg::PoseStamped first = truth(run.poses.front().t);
  const Eigen::Matrix3d R_align =
      Eigen::AngleAxisd(yawOf(first.orientation.toRotationMatrix()) - yawOf(run.poses.front().orientation.toRotationMatrix()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t_align = first.position - R_align * run.poses.front().position;
  double sum = 0.0;
  Eigen::Vector3d error = Eigen::Vector3d::Zero();
  for (const msg::PoseStamped& pose : run.poses) {
    ASSERT_TRUE(pose.position.allFinite() && pose.orientation.coeffs().allFinite()) << "t = " << pose.t;
    error = R_align * pose.position + t_align - truth(pose.t).position;
    sum += error.squaredNorm();
  }
  const double rmse = std::sqrt(sum / static_cast<double>(run.poses.size()));
  std::printf("stairs 8 s: %ld scans, %ld accepted, %ld zero-velocity, %ld gated, %ld without an estimate; "
              "final position error %.3f m, RMSE %.3f m (start pose aligned)\n",
              run.scans, run.accepted, run.zero_velocity, run.gated, run.no_estimate, error.norm(), rmse);
  EXPECT_GT(run.accepted + run.zero_velocity, run.scans * 3 / 4);
  EXPECT_LT(error.norm(), 0.3);  // about 5 % of the 5.7 m walked
  EXPECT_LT(rmse, 0.2);
}

TEST(EkfRio, CovarianceStaysSymmetricAndPositive) {
  const KnownTrajectory truth;
  const msg::Dataset d = truth.dataset(3.0);
  EkfRio ekf(detectRest(d.imu), d.meta.T_BI, d.meta.T_BR);
  std::size_t k = 1;
  for (const msg::RadarScan& scan : d.radar) {
    while (k < d.imu.size() && d.imu[k].t <= scan.t) ekf.addImu(d.imu[k++]);
    ekf.addRadar(scan);
    const EkfRioCovariance& P = ekf.covariance();
    EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<EkfRioCovariance>(P).eigenvalues().minCoeff(), -1e-15);
  }
}

TEST(EkfRio, ImuNoiseComesFromTheMetadataAndAMissingKeyIsNamed) {
  msg::DatasetMetadata meta;
  meta.sensors = {{"imu.gyro_noise_density", 1e-4}, {"imu.accel_noise_density", 2e-3}, {"imu.gyro_bias_random_walk", 3e-6},
                  {"imu.accel_bias_random_walk", 4e-5}, {"imu.accel_turn_on_bias", 5e-4}};
  const ImuNoise n = imuNoiseFromMetadata(meta, "/data/run");
  EXPECT_EQ(n.accel_noise_density, 2e-3);
  EXPECT_EQ(n.accel_turn_on_bias, 5e-4);
  meta.sensors.erase(meta.sensors.begin() + 1);
  try {
    imuNoiseFromMetadata(meta, "/data/run");
    FAIL() << "a missing key must throw";
  } catch (const msg::DatasetError& e) {
    EXPECT_EQ(e.file(), "/data/run/metadata.yaml");
    EXPECT_EQ(e.field(), "sensors.imu.accel_noise_density");
  }
}

TEST(TumWriter, RoundTripsBitExactAndRefusesWhatTheReaderRejects) {
  const test::ScratchDir dir("ekf_tum");
  const fs::path path = dir / "poses.tum";
  std::vector<msg::PoseStamped> poses(3);
  for (int i = 0; i < 3; ++i) {
    poses[i].t = 0.05 * i + 1.0 / 3.0;
    poses[i].position = {0.1 * i, -1.0 / 7.0, 1e-300};
    poses[i].orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * i + 0.1, Eigen::Vector3d(1, 2, 3).normalized()));
  }
  msg::writeTum(path.string(), poses);
  const std::vector<msg::PoseStamped> back = msg::readTum(path.string());
  ASSERT_EQ(back.size(), poses.size());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back[i].t, poses[i].t);
    EXPECT_EQ(back[i].position, poses[i].position);
    EXPECT_EQ(back[i].orientation.coeffs(), poses[i].orientation.coeffs());
  }
  poses[2].t = poses[1].t;
  EXPECT_THROW(msg::writeTum(path.string(), poses), msg::DatasetError);
  poses[2].t = 9.0, poses[2].position.x() = NAN;
  EXPECT_THROW(msg::writeTum(path.string(), poses), msg::DatasetError);
}

}  // namespace
