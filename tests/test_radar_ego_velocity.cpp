// Radar ego-velocity RANSACs on synthetic scans with a known velocity: both recover it among dynamic
// points, a standstill is zero velocity, and degenerate scans give no estimate, with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "estimator/radar_ego_velocity.hpp"

namespace {

using namespace coral;
using estimator::EgoVelocityRansac;
using estimator::RadarEgoVelocity;
using estimator::RadarEgoVelocityOptions;

struct SceneOptions {
  int points = 80;
  double dynamic_share = 0.0;     // points on movers: Doppler off by 0.5-2 m/s
  double elevation_outliers = 0.0;  // points reported at a wrong elevation (uniform over +-15 deg)
  double doppler_noise = 0.03;    // m/s
};

// A scan of static points around the sensor moving at v (radar frame), with the errors asked for.
msg::RadarScan scene(const Eigen::Vector3d& v, const SceneOptions& o, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> az(-1.0, 1.0), el(-0.25, 0.25), range(2.0, 12.0), unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, o.doppler_noise);
  msg::RadarScan scan;
  for (int i = 0; i < o.points; ++i) {
    const double a = az(rng), e = el(rng), r = range(rng);
    const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    msg::RadarPoint p;
    p.doppler = -u.dot(v) + noise(rng);
    if (unit(rng) < o.dynamic_share) p.doppler += (unit(rng) < 0.5 ? -1.0 : 1.0) * (0.5 + 1.5 * unit(rng));
    double reported = e;
    if (unit(rng) < o.elevation_outliers) reported = el(rng);
    p.position = r * Eigen::Vector3d(std::cos(reported) * std::cos(a), std::cos(reported) * std::sin(a), std::sin(reported));
    p.intensity = 20.0;
    scan.points.push_back(p);
  }
  return scan;
}

RadarEgoVelocityOptions with(EgoVelocityRansac ransac) {
  RadarEgoVelocityOptions o;
  o.ransac = ransac;
  return o;
}

TEST(RadarEgoVelocity, BothRansacsRecoverTheVelocityAmongThirtyPercentDynamicPoints) {
  const Eigen::Vector3d v(0.85, -0.10, 0.05);
  for (const auto ransac : {EgoVelocityRansac::Single, EgoVelocityRansac::Decoupled}) {
    std::mt19937_64 rng(7);
    RadarEgoVelocity estimator(with(ransac));
    for (int trial = 0; trial < 20; ++trial) {
      const auto result = estimator.estimate(scene(v, {.dynamic_share = 0.3}, rng));
      ASSERT_TRUE(result.estimate) << result.reason;
      // v_z is the weakly observed axis (elevations span only +-14 deg): sigma about 0.03 m/s here.
      const Eigen::Vector3d error = (result.estimate->velocity - v).cwiseAbs();
      EXPECT_LT(error.head<2>().maxCoeff(), 0.05) << result.estimate->velocity.transpose();
      EXPECT_LT(error.z(), 0.12) << result.estimate->velocity.transpose();
      // The covariance is honest: the error lies within 4 sigma on each axis.
      for (int k = 0; k < 3; ++k)
        EXPECT_LT(std::abs(result.estimate->velocity(k) - v(k)), 4.0 * std::sqrt(result.estimate->covariance(k, k)) + 0.01);
    }
  }
}

// A wrong elevation changes a point's Doppler only through the vertical velocity (and to second order the
// forward one), so the comparison climbs like the robot on stairs: 0.85 m/s up a 29 degree flight.
TEST(RadarEgoVelocity, DecoupledRansacHasAClearlySmallerVzErrorWithElevationOutliers) {
  const Eigen::Vector3d v(0.74, 0.05, 0.41);
  double error[2] = {0.0, 0.0};
  const int trials = 100;
  for (const auto ransac : {EgoVelocityRansac::Single, EgoVelocityRansac::Decoupled}) {
    std::mt19937_64 rng(11);
    RadarEgoVelocity estimator(with(ransac));
    for (int trial = 0; trial < trials; ++trial) {
      const auto result = estimator.estimate(scene(v, {.dynamic_share = 0.1, .elevation_outliers = 0.3}, rng));
      ASSERT_TRUE(result.estimate) << result.reason;
      error[ransac == EgoVelocityRansac::Decoupled] += std::pow(result.estimate->velocity.z() - v.z(), 2);
    }
  }
  const double single = std::sqrt(error[0] / trials), decoupled = std::sqrt(error[1] / trials);
  std::cout << "v_z RMSE with 30 % elevation outliers: single " << single << " m/s, decoupled " << decoupled << " m/s\n";
  EXPECT_LT(decoupled, 0.7 * single);
}

TEST(RadarEgoVelocity, BodyVelocityFromTheRadarsThroughTheExtrinsicAndTheGyro) {
  // Radar 0.56 m ahead and 0.05 m up, yawed 90 deg to look left; the body moves and turns.
  const Eigen::Matrix3d R_BR = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d t_BR(0.56, 0.0, 0.05), v_B(0.8, 0.1, -0.05), omega_B(0.1, -0.2, 0.6);
  estimator::EgoVelocity radar;
  radar.velocity = R_BR.transpose() * (v_B + omega_B.cross(t_BR));  // the radar's own velocity, its frame
  radar.covariance = Eigen::Vector3d(1e-4, 4e-4, 9e-4).asDiagonal();
  const auto body = estimator::toBody(radar, R_BR, t_BR, omega_B);
  EXPECT_LT((body.velocity - v_B).norm(), 1e-12);
  EXPECT_NEAR(body.covariance(0, 0), 4e-4, 1e-15);  // the radar's y axis is the body's x axis
  EXPECT_NEAR(body.covariance(1, 1), 1e-4, 1e-15);
}

TEST(RadarEgoVelocity, AStandstillIsZeroVelocity) {
  std::mt19937_64 rng(3);
  RadarEgoVelocity estimator;
  const auto result = estimator.estimate(scene(Eigen::Vector3d::Zero(), {.doppler_noise = 0.01}, rng));
  ASSERT_TRUE(result.estimate) << result.reason;
  EXPECT_TRUE(result.estimate->zero_velocity);
  EXPECT_EQ(result.estimate->velocity, Eigen::Vector3d::Zero());
}

TEST(RadarEgoVelocity, DegenerateScansGiveNoEstimateWithAReason) {
  RadarEgoVelocity estimator;
  // Too few points.
  msg::RadarScan few;
  for (int i = 0; i < 3; ++i) few.points.push_back({Eigen::Vector3d(3.0, 0.1 * i, 0.0), -0.8, 20.0});
  auto r = estimator.estimate(few);
  EXPECT_FALSE(r.estimate);
  EXPECT_NE(r.reason.find("too few points"), std::string::npos) << r.reason;
  // Every point in one direction: the velocity across it is unobservable.
  msg::RadarScan line;
  for (int i = 0; i < 30; ++i) line.points.push_back({Eigen::Vector3d(2.0 + 0.3 * i, 0.0, 0.0), -0.8, 20.0});
  r = estimator.estimate(line);
  EXPECT_FALSE(r.estimate);
  EXPECT_FALSE(r.reason.empty());
  // Points outside the gates (behind the radar, beyond range) are no points at all.
  msg::RadarScan gated;
  for (int i = 0; i < 30; ++i) gated.points.push_back({Eigen::Vector3d(-3.0, 0.1 * i, 0.0), 0.8, 20.0});
  r = estimator.estimate(gated);
  EXPECT_FALSE(r.estimate);
  // An empty scan, and a NaN Doppler, neither crash nor estimate.
  EXPECT_FALSE(estimator.estimate(msg::RadarScan{}).estimate);
  msg::RadarScan nan = few;
  for (auto& p : nan.points) p.doppler = std::nan("");
  EXPECT_FALSE(estimator.estimate(nan).estimate);
}

// reve's gates: elevations up to 60 degrees are used (the old 15-degree gate dropped a quarter of a real
// scan's points and left v_z poorly observed). v_z is small: the decoupled RANSAC's xy stage leaves it out
// of its model, so a point at elevation e carries sin(e) v_z as residual there.
TEST(RadarEgoVelocity, PointsUpToSixtyDegreesElevationAreUsed) {
  const Eigen::Vector3d v(0.8, 0.0, 0.05);
  msg::RadarScan scan;
  for (int i = 0; i < 40; ++i) {
    const double a = -0.8 + 0.04 * i, e = (i % 2 ? 1.0 : -1.0) * (0.35 + 0.01 * i);  // 20-42 deg
    const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    scan.points.push_back({4.0 * u, -u.dot(v), 20.0});
  }
  for (const auto ransac : {EgoVelocityRansac::Single, EgoVelocityRansac::Decoupled}) {
    RadarEgoVelocity estimator(with(ransac));
    const auto result = estimator.estimate(scan);
    ASSERT_TRUE(result.estimate) << result.reason;
    EXPECT_EQ(result.estimate->inliers.size(), 40u);
    EXPECT_LT((result.estimate->velocity - v).norm(), 1e-6);
  }
}

// reve's conditioning test is on H^T H: points all on the horizon leave v_z unobservable.
TEST(RadarEgoVelocity, AFitWhoseNormalMatrixIsIllConditionedIsNoEstimate) {
  const Eigen::Vector3d v(0.8, 0.1, 0.0);
  msg::RadarScan scan;
  for (int i = 0; i < 30; ++i) {
    const double a = -0.9 + 0.06 * i, e = 0.004 * (i % 3 - 1);  // +-0.23 deg: cond(H^T H) ~ 1e5
    const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    scan.points.push_back({5.0 * u, -u.dot(v), 20.0});
  }
  for (const auto ransac : {EgoVelocityRansac::Single, EgoVelocityRansac::Decoupled}) {
    RadarEgoVelocity estimator(with(ransac));
    const auto result = estimator.estimate(scan);
    EXPECT_FALSE(result.estimate);
    EXPECT_NE(result.reason.find("ill-conditioned"), std::string::npos) << result.reason;
  }
}

// reve's max_sigma test: Dopplers too noisy for a fit to be trusted give no estimate rather than a number.
TEST(RadarEgoVelocity, AFitWithALargeStatedSigmaIsNoEstimate) {
  std::mt19937_64 rng(5);
  RadarEgoVelocityOptions options = with(EgoVelocityRansac::Single);
  options.inlier_threshold = 10.0;  // every point an inlier: the spread reaches the sigma test
  RadarEgoVelocity estimator(options);
  const auto result = estimator.estimate(scene({0.8, 0.0, 0.0}, {.points = 30, .doppler_noise = 0.6}, rng));
  EXPECT_FALSE(result.estimate);
  EXPECT_NE(result.reason.find("uncertain fit"), std::string::npos) << result.reason;
}

// reve's standstill rule: more than 75 % of the points under 0.05 m/s. 70 % is not a standstill (the median
// rule this replaced called it one); 80 % is, with a covariance that is not zero though every Doppler is.
TEST(RadarEgoVelocity, AStandstillNeedsThreeQuartersOfThePointsStillAndHasANonZeroCovariance) {
  const RadarEgoVelocityOptions options;
  for (const int still : {28, 32}) {  // of 40
    msg::RadarScan scan;
    for (int i = 0; i < 40; ++i) {
      const double a = -0.9 + 0.045 * i, e = 0.3 * std::sin(1.7 * i);
      const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      scan.points.push_back({6.0 * u, i < still ? 0.0 : -0.9, 20.0});  // the rest: a walker coming closer
    }
    RadarEgoVelocity estimator(options);
    const auto result = estimator.estimate(scan);
    if (still == 28) {
      EXPECT_FALSE(result.estimate && result.estimate->zero_velocity);
      continue;
    }
    ASSERT_TRUE(result.estimate) << result.reason;
    EXPECT_TRUE(result.estimate->zero_velocity);
    EXPECT_EQ(result.estimate->inliers.size(), 32u);
    const double floor = options.doppler_resolution * options.doppler_resolution / 12.0 / 32.0;
    EXPECT_GE(result.estimate->covariance.diagonal().minCoeff(), floor);
  }
}

// A consensus below the share the iteration count assumes (1 - outlier_probability) is no estimate: 4 of 10
// points agreeing on a model says little about which model is right.
TEST(RadarEgoVelocity, AMinorityConsensusIsNoEstimate) {
  msg::RadarScan scan;
  for (int i = 0; i < 10; ++i) {
    const double a = -0.8 + 0.16 * i, e = 0.2 * std::cos(2.3 * i);
    const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const Eigen::Vector3d v = i < 4 ? Eigen::Vector3d(0.8, 0.0, 0.0) : Eigen::Vector3d(0.0, 0.0, 0.0);
    scan.points.push_back({5.0 * u, -u.dot(v) + (i < 4 ? 0.0 : 0.4 + 0.2 * i), 20.0});
  }
  for (const auto ransac : {EgoVelocityRansac::Single, EgoVelocityRansac::Decoupled}) {
    RadarEgoVelocity estimator(with(ransac));
    const auto result = estimator.estimate(scan);
    EXPECT_FALSE(result.estimate);
  }
}

// The xy stage leaves v_z out: a point at elevation e carries tan(e) v_z there. With the radar moving down
// fast (the trunk pitching, as on the recorded stairs) the points split into a near band on the horizon and a
// larger far band at 15-19 deg, the xy stage keeps the far band, and the 3-D fit on it errs along its weak
// v_x / v_z direction (its elevations err by 3 deg): 0.2-0.45 m/s in v_z, at 3-6 of the residuals' sigmas.
// The estimate stays the paper's; its stated covariance must cover that error.
TEST(RadarEgoVelocity, TheDecoupledRansacStatesTheErrorOfItsXyStageWhenTheRadarMovesVertically) {
  const Eigen::Vector3d v(0.71, -0.25, -0.61);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> doppler_noise(0.0, 0.02), elevation_noise(0.0, 3.0 * M_PI / 180.0);
  RadarEgoVelocity estimator(with(EgoVelocityRansac::Decoupled));
  int wrong_band = 0;
  for (int trial = 0; trial < 20; ++trial) {
    msg::RadarScan scan;
    for (int i = 0; i < 50; ++i) {
      const bool near = i < 20;
      const double a = near ? -0.7 + 0.7 * unit(rng) : -0.8 + 1.6 * unit(rng);
      const double e = (near ? -5.0 + 10.0 * unit(rng) : 15.0 + 4.0 * unit(rng)) * M_PI / 180.0;
      const double r = near ? 1.8 + unit(rng) : 3.5 + 9.0 * unit(rng);
      const double reported = e + (near ? 0.0 : elevation_noise(rng));
      const Eigen::Vector3d u(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
      const Eigen::Vector3d seen(std::cos(reported) * std::cos(a), std::cos(reported) * std::sin(a),
                                 std::sin(reported));
      scan.points.push_back({r * seen, -u.dot(v) + doppler_noise(rng), 30.0});
    }
    const auto result = estimator.estimate(scan);
    ASSERT_TRUE(result.estimate) << result.reason;
    const Eigen::Vector3d error = result.estimate->velocity - v;
    if (error.norm() > 0.2) ++wrong_band;
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(std::abs(error(k)), 3.0 * std::sqrt(result.estimate->covariance(k, k)))
          << "trial " << trial << ": error " << error.transpose() << ", sigma "
          << result.estimate->covariance.diagonal().cwiseSqrt().transpose();
  }
  EXPECT_GT(wrong_band, 5);  // the case this test is about did happen
}

}  // namespace
