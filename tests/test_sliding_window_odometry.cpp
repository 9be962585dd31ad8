// The back-end on synthetic trajectories with known truth: every configuration (4-DoF / 6-DoF x radar /
// leg / both) recovers a noise-free trajectory; 4-DoF never moves roll and pitch; the robust losses let
// `coral` ride through radar outliers (occlusion) on the legs and through leg outliers (slip) on the radar.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "estimator/factors/state_rotation.hpp"
#include "estimator/gyro_preintegration.hpp"
#include "estimator/sliding_window_odometry.hpp"

namespace coral::estimator {
namespace {

// A walk with turns, pitching up and down (stairs-like) and a vertical velocity. The true body rate is
// constant between the 100 Hz gyro samples and the true body velocity between the 180 Hz leg samples, so
// the sensors below are exact.
struct SyntheticWalk {
  double duration = 20.0;
  static Eigen::Vector3d rate(double t) { return {0.05 * std::sin(0.7 * t), 0.15 * std::cos(0.9 * t), 0.3 * std::sin(0.4 * t)}; }
  static Eigen::Vector3d velocity(double t) { return {0.8 + 0.1 * std::sin(1.3 * t), 0.05 * std::cos(0.6 * t), 0.15 * std::sin(0.8 * t)}; }

  struct Truth {
    double t;
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
  };
  std::vector<Truth> frames;           // at the 20 Hz radar frames
  std::vector<Eigen::Vector3d> frame_velocity;

  SyntheticWalk() {
    const double step = 1e-4;
    Eigen::Matrix3d R = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                        Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()).toRotationMatrix();
    R = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
    Eigen::Vector3d p(2.0, -1.0, 0.5);
    const long n = std::lround(duration / step);
    for (long k = 0; k <= n; ++k) {
      const double t = k * step;
      if (k % 500 == 0) {
        frames.push_back({t, p, R});
        frame_velocity.push_back(legVelocity(t));
      }
      // midpoint rule with the held rate and velocity
      const Eigen::Vector3d w = gyroRate(t), v = legVelocity(t);
      p += R * expSO3(0.5 * step * w) * v * step;
      R = R * expSO3(w * step);
    }
  }
  static double hold(double t, double rate_hz) { return std::floor(t * rate_hz + 1e-9) / rate_hz; }
  static Eigen::Vector3d gyroRate(double t) { return rate(hold(t, 100.0)); }
  static Eigen::Vector3d legVelocity(double t) { return velocity(hold(t, 180.0)); }
};

struct RunResult {
  double max_position_error = 0.0, final_position_error = 0.0, max_roll_pitch_change = 0.0;
  std::vector<msg::PoseStamped> poses;
};

using RadarFn = std::function<std::optional<VelocityMeasurement>(double t, const Eigen::Vector3d& v_B)>;
using LegFn = RadarFn;

RunResult run(const SyntheticWalk& walk, SlidingWindowOptions options, RadarFn radar, LegFn leg) {
  SlidingWindowOdometry odometry(options);
  RunResult result;
  // The odometry frame: the first frame at the origin, yaw 0 (roll and pitch kept).
  const SyntheticWalk::Truth& first = walk.frames.front();
  const Eigen::Matrix3d R_OW = Eigen::AngleAxisd(-yawOf(first.R), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::size_t frame = 0;
  // Events in time order: gyro at 100 Hz, legs at 180 Hz, radar at 20 Hz (all from t = 0).
  long gyro_k = 0, leg_k = 0;
  while (frame < walk.frames.size()) {
    const double t_frame = walk.frames[frame].t;
    const double t_gyro = gyro_k / 100.0, t_leg = leg_k / 180.0;
    if (t_gyro <= t_leg && t_gyro <= t_frame + 1e-12) {
      odometry.addGyro(t_gyro, SyntheticWalk::rate(t_gyro));
      ++gyro_k;
    } else if (t_leg <= t_frame + 1e-12) {
      odometry.addLegVelocity(t_leg, leg(t_leg, SyntheticWalk::velocity(t_leg)));
      ++leg_k;
    } else {
      const SyntheticWalk::Truth& truth = walk.frames[frame];
      const msg::PoseStamped pose =
          odometry.addFrame(truth.t, Eigen::Quaterniond(truth.R), radar(truth.t, walk.frame_velocity[frame]));
      result.poses.push_back(pose);
      const Eigen::Vector3d p_true = R_OW * (truth.p - first.p);
      const double error = (pose.position - p_true).norm();
      result.max_position_error = std::max(result.max_position_error, error);
      result.final_position_error = error;
      const Eigen::Matrix3d rp_est = rollPitchOf(pose.orientation.toRotationMatrix());
      const Eigen::Matrix3d rp_true = rollPitchOf(truth.R);
      result.max_roll_pitch_change = std::max(result.max_roll_pitch_change, (rp_est - rp_true).norm());
      ++frame;
    }
  }
  return result;
}

std::optional<VelocityMeasurement> exact(double, const Eigen::Vector3d& v) {
  return VelocityMeasurement{v, Eigen::Matrix3d::Identity() * 1e-4};
}

struct Config {
  const char* name;
  OrientationModel orientation;
  bool radar, leg;
};

TEST(SlidingWindowOdometry, EveryConfigurationRecoversANoiseFreeTrajectory) {
  const SyntheticWalk walk;
  for (const Config& c : {Config{"radar 4-DoF", OrientationModel::FourDof, true, false},
                          Config{"radar 6-DoF (mono)", OrientationModel::SixDof, true, false},
                          Config{"leg 4-DoF", OrientationModel::FourDof, false, true},
                          Config{"leg 6-DoF", OrientationModel::SixDof, false, true},
                          Config{"radar+leg 4-DoF (coral)", OrientationModel::FourDof, true, true},
                          Config{"radar+leg 6-DoF", OrientationModel::SixDof, true, true}}) {
    SlidingWindowOptions options;
    options.orientation = c.orientation;
    options.use_radar = c.radar;
    options.use_leg = c.leg;
    options.gyro_noise_density = 1e-5;
    const RunResult r = run(walk, options, exact, exact);
    std::printf("%-26s %zu frames over ~16 m: max position error %.2e m, final %.2e m\n", c.name, r.poses.size(),
                r.max_position_error, r.final_position_error);
    EXPECT_LT(r.max_position_error, 0.01) << c.name;
    EXPECT_LT(r.max_roll_pitch_change, 1e-3) << c.name;
  }
}

TEST(SlidingWindowOdometry, FourDofNeverChangesRollAndPitch) {
  const SyntheticWalk walk;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.05);
  auto noisy = [&](double, const Eigen::Vector3d& v) -> std::optional<VelocityMeasurement> {
    return VelocityMeasurement{v + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), Eigen::Matrix3d::Identity() * 25e-4};
  };
  SlidingWindowOptions options;  // coral: 4-DoF radar + leg
  const RunResult r = run(walk, options, noisy, noisy);
  std::printf("4-DoF with noisy velocities: largest roll/pitch change %.1e, final position error %.3f m\n",
              r.max_roll_pitch_change, r.final_position_error);
  EXPECT_LT(r.max_roll_pitch_change, 1e-12);
}

// Occlusion: a bus fills the radar's view and the radar reports its velocity for 3 s; slip: the feet slide
// and the legs read 0.4 m/s too fast for 3 s. `coral` rides each out on the other sensor.
TEST(SlidingWindowOdometry, CoralRidesThroughRadarOutliersOnTheLegsAndLegOutliersOnTheRadar) {
  const SyntheticWalk walk;
  auto occluded = [](double t, const Eigen::Vector3d& v) -> std::optional<VelocityMeasurement> {
    if (t > 8.0 && t < 11.0) return VelocityMeasurement{v + Eigen::Vector3d(-1.5, 0.8, 0.0), Eigen::Matrix3d::Identity() * 4e-4};
    return exact(t, v);
  };
  auto slipping = [](double t, const Eigen::Vector3d& v) -> std::optional<VelocityMeasurement> {
    if (t > 8.0 && t < 11.0) return VelocityMeasurement{v + Eigen::Vector3d(0.4, 0.0, 0.0), Eigen::Matrix3d::Identity() * 4e-4};
    return exact(t, v);
  };
  SlidingWindowOptions coral, radar_only;
  radar_only.use_leg = false;
  const RunResult coral_occluded = run(walk, coral, occluded, exact);
  const RunResult radar_occluded = run(walk, radar_only, occluded, exact);
  const RunResult coral_slipping = run(walk, coral, exact, slipping);
  std::printf("occlusion: coral final error %.3f m, radar alone %.3f m; slip: coral %.3f m\n",
              coral_occluded.final_position_error, radar_occluded.final_position_error,
              coral_slipping.final_position_error);
  EXPECT_GT(radar_occluded.final_position_error, 2.0);  // 3 s of a wrong velocity
  EXPECT_LT(coral_occluded.final_position_error, 0.1);
  EXPECT_LT(coral_slipping.final_position_error, 0.1);
}

TEST(SlidingWindowOdometry, KeepsGoingThroughFramesWithoutAnyMeasurement) {
  const SyntheticWalk walk;
  auto dropout = [](double t, const Eigen::Vector3d& v) -> std::optional<VelocityMeasurement> {
    if (t > 5.0 && t < 7.0) return std::nullopt;
    return exact(t, v);
  };
  SlidingWindowOptions radar_only;
  radar_only.use_leg = false;
  const RunResult r = run(walk, radar_only, dropout, exact);
  std::printf("radar alone through a 2 s dropout: final error %.3f m\n", r.final_position_error);
  for (const msg::PoseStamped& p : r.poses) ASSERT_TRUE(p.position.allFinite());
  EXPECT_LT(r.final_position_error, 0.5);  // the motion prior carries the velocity through the gap
}

}  // namespace
}  // namespace coral::estimator
