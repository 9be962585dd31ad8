// The back-end's cost functors: zero residual on exact synthetic data, autodiff Jacobians equal to numeric
// ones (ceres::GradientChecker, on the quaternion manifold for 6-DoF); and the gyro preintegration they use.
#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>
#include <random>

#include "estimator/factors/gyro_rotation_factor.hpp"
#include "estimator/factors/gyro_yaw_factor.hpp"
#include "estimator/factors/leg_velocity_factor.hpp"
#include "estimator/factors/radar_velocity_factor.hpp"
#include "estimator/factors/random_walk_factor.hpp"
#include "estimator/factors/velocity_integration_factor.hpp"
#include "estimator/gyro_preintegration.hpp"
#include "estimator/leg_velocity_preintegration.hpp"

namespace coral::estimator {
namespace {

Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}
Eigen::Vector3d randomVector(std::mt19937& rng, double scale = 1.0) {
  std::normal_distribution<double> n(0.0, scale);
  return {n(rng), n(rng), n(rng)};
}

// Evaluates a cost function's residual at the given parameter blocks.
Eigen::VectorXd residualOf(const ceres::CostFunction& cost, const std::vector<const double*>& blocks) {
  Eigen::VectorXd r(cost.num_residuals());
  EXPECT_TRUE(cost.Evaluate(blocks.data(), r.data(), nullptr));
  return r;
}

void expectJacobiansMatchNumeric(const ceres::CostFunction& cost, const std::vector<const double*>& blocks,
                                 const std::vector<const ceres::Manifold*>& manifolds) {
  ceres::NumericDiffOptions numeric;
  ceres::GradientChecker checker(&cost, &manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  EXPECT_TRUE(checker.Probe(blocks.data(), 1e-6, &results)) << results.error_log;
  EXPECT_LT(results.maximum_relative_error, 1e-6);
}

TEST(GyroPreintegration, ConstantRateIntegratesExactlyAndWeightsSumToTheSpan) {
  GyroPreintegration preintegration(1e-3);
  const Eigen::Vector3d omega(0.1, -0.2, 0.5);
  for (int k = 0; k < 10; ++k) preintegration.integrate(omega, 0.01);
  EXPECT_NEAR(preintegration.duration(), 0.1, 1e-12);
  EXPECT_TRUE(preintegration.deltaR().isApprox(expSO3(omega * 0.1), 1e-12));
  // The rotation noise grows like sigma_g^2 t per axis.
  EXPECT_NEAR(preintegration.covariance().trace(), 3 * 1e-6 * 0.1, 1e-9);
  Eigen::Matrix3d A, B;
  preintegration.interpolationWeights(A, B);
  // A constant velocity v (v_i = v_j = v) integrates to (A + B) v = int_0^T Exp(omega t) dt v.
  Eigen::Matrix3d exact = Eigen::Matrix3d::Zero();
  const int n = 20000;
  for (int k = 0; k < n; ++k) exact += expSO3(omega * (0.1 * (k + 0.5) / n)) * (0.1 / n);
  EXPECT_LT(((A + B) - exact).norm(), 1e-6);
  // Without rotation the weights are the trapezoid rule's: A = B = T/2.
  GyroPreintegration still;
  for (int k = 0; k < 10; ++k) still.integrate(Eigen::Vector3d::Zero(), 0.01);
  still.interpolationWeights(A, B);
  EXPECT_TRUE(A.isApprox(0.05 * Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(B.isApprox(0.05 * Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(RightJacobianSO3, MatchesNumericDerivativeOfExp) {
  const Eigen::Vector3d phi(0.3, -0.4, 0.8);
  const Eigen::Matrix3d Jr = rightJacobianSO3(phi);
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[a] = 1e-7;
    // Exp(phi + d) ~ Exp(phi) Exp(Jr d)
    const Eigen::Matrix3d lhs = expSO3(phi).transpose() * expSO3(phi + d);
    const Eigen::AngleAxisd aa(lhs);
    const Eigen::Vector3d numeric = aa.axis() * aa.angle() / 1e-7;
    EXPECT_LT((numeric - Jr.col(a)).norm(), 1e-5);
  }
}

TEST(LegVelocityPreintegration, BiasJacobianIsExact) {
  std::mt19937 rng(4);
  LegVelocityPreintegration with_bias, plain;
  const Eigen::Vector3d bias(0.05, -0.02, 0.01);
  for (int k = 0; k < 9; ++k) {
    const Eigen::Matrix3d R = randomRotation(rng);
    const Eigen::Vector3d v = randomVector(rng);
    plain.add(R, v, Eigen::Matrix3d::Identity() * 1e-4, 1.0 / 180.0);
    with_bias.add(R, v - bias, Eigen::Matrix3d::Identity() * 1e-4, 1.0 / 180.0);
  }
  EXPECT_LT((plain.deltaP() + plain.biasJacobian() * bias - with_bias.deltaP()).norm(), 1e-15);
}

class FactorTest : public ::testing::Test {
 protected:
  std::mt19937 rng{11};
  ceres::EigenQuaternionManifold quaternion;
  // Two states on an exact trajectory: constant body velocity v_B and body rate omega over dt.
  Eigen::Matrix3d R_i = randomRotation(rng);
  Eigen::Vector3d omega = Eigen::Vector3d(0.2, -0.1, 0.6);
  Eigen::Vector3d v_B = Eigen::Vector3d(0.8, 0.1, 0.2);
  double dt = 0.05;
  Eigen::Vector3d p_i = randomVector(rng);
  GyroPreintegration gyro{1e-4};
  Eigen::Vector3d p_j;
  Eigen::Matrix3d R_j;

  void SetUp() override {
    for (int k = 0; k < 5; ++k) gyro.integrate(omega, dt / 5);
    R_j = R_i * gyro.deltaR();
    // The exact position change of a constant body velocity under a constant rate.
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();
    const int n = 20000;
    for (int k = 0; k < n; ++k) dp += R_i * expSO3(omega * (dt * (k + 0.5) / n)) * v_B * (dt / n);
    p_j = p_i + dp;
  }
};

TEST_F(FactorTest, VelocityIntegration4DofAnd6DofZeroOnExactDataAndJacobiansMatch) {
  Eigen::Matrix3d A, B;
  gyro.interpolationWeights(A, B);
  const Eigen::Matrix3d L = Eigen::Matrix3d::Identity() * 7.0;
  double v[3] = {v_B.x(), v_B.y(), v_B.z()};
  double pi[3] = {p_i.x(), p_i.y(), p_i.z()}, pj[3] = {p_j.x(), p_j.y(), p_j.z()};
  // 4-DoF: R_i = R_z(yaw) R_rp.
  double yaw[1] = {yawOf(R_i)};
  std::unique_ptr<ceres::CostFunction> four(
      VelocityIntegrationFactor4Dof::Create(YawRotation{rollPitchOf(R_i)}, A, B, L));
  EXPECT_LT(residualOf(*four, {pi, yaw, v, pj, v}).norm(), 7.0 * 1e-6);  // second-order midpoint rule
  // 6-DoF.
  Eigen::Quaterniond q(R_i);
  double qi[4] = {q.x(), q.y(), q.z(), q.w()};
  std::unique_ptr<ceres::CostFunction> six(VelocityIntegrationFactor6Dof::Create(QuaternionRotation{}, A, B, L));
  EXPECT_LT(residualOf(*six, {pi, qi, v, pj, v}).norm(), 7.0 * 1e-6);

  // Jacobians away from the solution.
  double v2[3] = {0.3, -0.5, 0.1}, yaw2[1] = {yaw[0] + 0.3};
  expectJacobiansMatchNumeric(*four, {pi, yaw2, v, pj, v2}, {nullptr, nullptr, nullptr, nullptr, nullptr});
  expectJacobiansMatchNumeric(*six, {pi, qi, v, pj, v2}, {nullptr, &quaternion, nullptr, nullptr, nullptr});
}

TEST_F(FactorTest, RadarVelocityZeroOnExactDataAndJacobiansMatch) {
  const Eigen::Vector3d bias(0.02, -0.01, 0.03);
  const Eigen::Vector3d measured = v_B + bias;  // v~ = v + b + noise, as the leg's (paper §IV-B)
  std::unique_ptr<ceres::CostFunction> cost(RadarVelocityFactor::Create(measured, Eigen::Matrix3d::Identity() * 30));
  double v[3] = {v_B.x(), v_B.y(), v_B.z()}, b[3] = {bias.x(), bias.y(), bias.z()};
  EXPECT_LT(residualOf(*cost, {v, b}).norm(), 1e-12);
  double b2[3] = {0.1, 0.2, -0.3};
  expectJacobiansMatchNumeric(*cost, {v, b2}, {nullptr, nullptr});
}

TEST_F(FactorTest, LegVelocityZeroOnExactDataAndJacobiansMatch) {
  // Leg velocities at 180 Hz along the same motion, measured with a bias: v~ = v + b.
  const Eigen::Vector3d bias(0.04, 0.01, -0.02);
  LegVelocityPreintegration leg;
  const int n = 2000;
  for (int k = 0; k < n; ++k)
    leg.add(expSO3(omega * (dt * (k + 0.5) / n)), v_B + bias, Eigen::Matrix3d::Identity() * 1e-4, dt / n);
  const Eigen::Matrix3d L = Eigen::Matrix3d::Identity() * 100.0;
  double pi[3] = {p_i.x(), p_i.y(), p_i.z()}, pj[3] = {p_j.x(), p_j.y(), p_j.z()};
  double b[3] = {bias.x(), bias.y(), bias.z()};
  double yaw[1] = {yawOf(R_i)};
  std::unique_ptr<ceres::CostFunction> four(
      LegVelocityFactor4Dof::Create(YawRotation{rollPitchOf(R_i)}, leg.deltaP(), leg.biasJacobian(), L));
  EXPECT_LT(residualOf(*four, {pi, yaw, pj, b}).norm(), 100.0 * 1e-9);
  Eigen::Quaterniond q(R_i);
  double qi[4] = {q.x(), q.y(), q.z(), q.w()};
  std::unique_ptr<ceres::CostFunction> six(
      LegVelocityFactor6Dof::Create(QuaternionRotation{}, leg.deltaP(), leg.biasJacobian(), L));
  EXPECT_LT(residualOf(*six, {pi, qi, pj, b}).norm(), 100.0 * 1e-9);
  double b2[3] = {0.3, 0.0, 0.1};
  expectJacobiansMatchNumeric(*four, {pi, yaw, pj, b2}, {nullptr, nullptr, nullptr, nullptr});
  expectJacobiansMatchNumeric(*six, {pi, qi, pj, b2}, {nullptr, &quaternion, nullptr, nullptr});
}

TEST_F(FactorTest, GyroYawAndRotationZeroOnExactDataAndJacobiansMatch) {
  const double delta_yaw = yawOf(rollPitchOf(R_i) * gyro.deltaR());
  double yaw_i[1] = {yawOf(R_i)}, yaw_j[1] = {yawOf(R_j)};
  // Unwrapped yaw: the states may differ by 2 pi from atan2's range.
  yaw_j[0] = yaw_i[0] + std::remainder(yaw_j[0] - yaw_i[0], 2 * M_PI);
  std::unique_ptr<ceres::CostFunction> yaw(GyroYawFactor::Create(delta_yaw, 1e-3));
  EXPECT_LT(residualOf(*yaw, {yaw_i, yaw_j}).norm(), 1e-9);
  expectJacobiansMatchNumeric(*yaw, {yaw_i, yaw_j}, {nullptr, nullptr});

  const Eigen::Quaterniond qi(R_i), qj(R_j);
  double a[4] = {qi.x(), qi.y(), qi.z(), qi.w()}, b[4] = {qj.x(), qj.y(), qj.z(), qj.w()};
  std::unique_ptr<ceres::CostFunction> rotation(GyroRotationFactor::Create(gyro.deltaR(), Eigen::Matrix3d::Identity() * 1e3));
  EXPECT_LT(residualOf(*rotation, {a, b}).norm(), 1e-9);
  const Eigen::Quaterniond qk = qj * Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()));
  double c[4] = {qk.x(), qk.y(), qk.z(), qk.w()};
  EXPECT_NEAR(residualOf(*rotation, {a, c}).norm(), 0.2 * 1e3, 1e-6);  // the angle it is off by
  expectJacobiansMatchNumeric(*rotation, {a, c}, {&quaternion, &quaternion});
}

TEST(RandomWalkFactor, WhitensTheChangeAndJacobiansMatch) {
  std::unique_ptr<ceres::CostFunction> cost(RandomWalkFactor::Create(0.1, 0.04));
  double x[3] = {1, 2, 3}, y[3] = {1.02, 2, 2.98};
  const Eigen::VectorXd r = residualOf(*cost, {x, y});
  EXPECT_NEAR(r[0], 0.02 / (0.1 * 0.2), 1e-12);
  EXPECT_NEAR(r[2], -0.02 / (0.1 * 0.2), 1e-12);
  expectJacobiansMatchNumeric(*cost, {x, y}, {nullptr, nullptr});
}

}  // namespace
}  // namespace coral::estimator
