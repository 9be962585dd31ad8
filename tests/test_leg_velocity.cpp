// Leg velocity: a synthetic rolling sphere with known motion (zero error with the rolling model, the known
// bias with the point model), the fusion and its "no estimate" reasons, the metadata's noise figures, and
// the error against ground truth on freshly simulated flat and stairs runs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include "estimator/leg_velocity.hpp"
#include "messages/csv.hpp"
#include "messages/dataset.hpp"
#include "sim/scenario.hpp"
#include "common/source_paths.hpp"
#include "tests/recorded_run.hpp"
#include "tests/test_support.hpp"

namespace fs = std::filesystem;

namespace coral::estimator {
namespace {

const std::string kUrdf = coral::robotUrdfPath().string();

Eigen::Matrix3d expRotation(const Eigen::Vector3d& w) {
  const double a = w.norm();
  return a > 0.0 ? Eigen::AngleAxisd(a, w / a).toRotationMatrix() : Eigen::Matrix3d::Identity();
}

Eigen::Vector3d logRotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

msg::JointState jointsAt(const std::array<double, msg::kJoints>& q, const std::array<double, msg::kJoints>& qd) {
  msg::JointState s;
  s.position = q;
  s.velocity = qd;
  s.valid.fill(true);
  return s;
}

// A foot sphere rolling on flat ground without slipping, the body carried by the leg: the foot link turns
// at a constant world rate w_F, so its centre moves at w_F x (r e_z); the joints move on a parabola; the
// body's pose follows from the foot's, R_WB = R_WF R_BF(q)^T, p_WB = p_WF - R_WB p_BF(q). The body's true
// velocity and rate come from central differences of that pose (the paper's Log of eq. (14)), not from
// the formula under test.
TEST(LegVelocity, RollingSphereHasNoErrorAndPointContactTheKnownBias) {
  const LegKinematics kin(kUrdf);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int leg = trial % msg::kLegs;
    const double r = kin.footRadius(leg);
    std::array<double, msg::kJoints> q0{}, qd{}, qdd{};
    for (int j = 0; j < msg::kJoints; ++j) {
      q0[j] = 0.8 * u(rng), qd[j] = 2.0 * u(rng), qdd[j] = 5.0 * u(rng);
    }
    const Eigen::Vector3d w_F(u(rng), 2.0 * u(rng), 0.5 * u(rng));  // rad/s, world frame
    const Eigen::Matrix3d R_WF0 = expRotation(Eigen::Vector3d(0.2 * u(rng), 0.2 * u(rng), 3.0 * u(rng)));
    const Eigen::Vector3d p_WF0(u(rng), u(rng), r);
    const Eigen::Vector3d v_WF = w_F.cross(r * Eigen::Vector3d::UnitZ());

    auto bodyPose = [&](double t) {
      std::array<double, msg::kJoints> q{};
      for (int j = 0; j < msg::kJoints; ++j) q[j] = q0[j] + qd[j] * t + 0.5 * qdd[j] * t * t;
      const FootKinematics f = kin.foot(leg, q);
      const Eigen::Matrix3d R_WB = expRotation(w_F * t) * R_WF0 * f.R_BF.transpose();
      const Eigen::Vector3d p_WB = p_WF0 + v_WF * t - R_WB * f.p_B;
      return std::pair{R_WB, p_WB};
    };
    constexpr double h = 1e-5;
    const auto [R_WB, p_WB] = bodyPose(0.0);
    const auto [R_m, p_m] = bodyPose(-h);
    const auto [R_p, p_p] = bodyPose(h);
    const Eigen::Vector3d v_B_true = R_WB.transpose() * (p_p - p_m) / (2 * h);
    const Eigen::Vector3d omega_B = logRotation(R_m.transpose() * R_p) / (2 * h);
    const Eigen::Vector3d up_B = R_WB.transpose() * Eigen::Vector3d::UnitZ();

    msg::ContactState contact;
    contact.contact[leg] = true;
    const msg::JointState joints = jointsAt(q0, qd);
    LegVelocityOptions rolling_options, point_options;
    rolling_options.contact = ContactModel::Rolling;
    point_options.contact = ContactModel::Point;
    const LegVelocityResult rolling = LegVelocity(kin, rolling_options).estimate(joints, contact, omega_B, up_B);
    const LegVelocityResult point = LegVelocity(kin, point_options).estimate(joints, contact, omega_B, up_B);
    ASSERT_TRUE(rolling.estimate && point.estimate);
    EXPECT_LT((rolling.estimate->v_B - v_B_true).norm(), 1e-6) << "trial " << trial;
    // The point model misses the centre's rolling motion, R_BW (w_F x r e_z).
    EXPECT_LT((point.estimate->v_B - v_B_true + R_WB.transpose() * v_WF).norm(), 1e-6) << "trial " << trial;
    EXPECT_GT(v_WF.norm(), 1e-3);
    EXPECT_TRUE(rolling.feet[leg].used);
    EXPECT_EQ(rolling.estimate->feet, 1);
  }
}

TEST(LegVelocity, FusesByInverseCovarianceAndSaysWhyThereIsNoEstimate) {
  const LegKinematics kin(kUrdf);
  LegVelocity lv(kin);
  std::array<double, msg::kJoints> q{}, qd{};
  for (int leg = 0; leg < msg::kLegs; ++leg) {
    q[3 * leg + 1] = 0.75, q[3 * leg + 2] = -1.5;
    qd[3 * leg + 1] = 0.5 * (leg + 1), qd[3 * leg + 2] = -0.3 * leg;
  }
  msg::JointState joints = jointsAt(q, qd);
  msg::ContactState contact;
  contact.contact = {true, false, true, true};
  const Eigen::Vector3d omega(0.1, -0.2, 0.3), up = Eigen::Vector3d::UnitZ();
  const LegVelocityResult all = lv.estimate(joints, contact, omega, up);
  ASSERT_TRUE(all.estimate);
  EXPECT_EQ(all.estimate->feet, 3);
  EXPECT_FALSE(all.feet[1].used);
  Eigen::Matrix3d info = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int leg : {0, 2, 3}) {
    ASSERT_TRUE(all.feet[leg].used);
    info += all.feet[leg].covariance.inverse();
    sum += all.feet[leg].covariance.inverse() * all.feet[leg].v_B;
  }
  EXPECT_LT((all.estimate->v_B - info.inverse() * sum).norm(), 1e-12);
  EXPECT_LT((all.estimate->covariance - info.inverse()).norm(), 1e-15);
  // The fused covariance is smaller than any one foot's, and each foot's holds at least the model term.
  EXPECT_LT(all.estimate->covariance.trace(), all.feet[0].covariance.trace());
  EXPECT_GE(all.feet[0].covariance.eigenvalues().real().minCoeff(),
            std::pow(lv.options().foot_velocity_std_horizontal, 2) - 1e-15);
  EXPECT_GE(up.dot(all.feet[0].covariance * up), std::pow(lv.options().foot_velocity_std_vertical, 2) - 1e-15);

  // A dropped encoder takes its leg out; the others carry on.
  msg::JointState dropped = joints;
  dropped.valid[3 * 2 + 1] = false;
  dropped.position[3 * 2 + 1] = std::numeric_limits<double>::quiet_NaN();
  dropped.velocity[3 * 2 + 1] = std::numeric_limits<double>::quiet_NaN();
  const LegVelocityResult two = lv.estimate(dropped, contact, omega, up);
  ASSERT_TRUE(two.estimate);
  EXPECT_EQ(two.estimate->feet, 2);
  EXPECT_TRUE(two.feet[2].stance);
  EXPECT_FALSE(two.feet[2].used);

  msg::ContactState only_hl;
  only_hl.contact = {false, false, true, false};
  EXPECT_EQ(lv.estimate(dropped, only_hl, omega, up).reason, "encoder invalid on every stance leg");
  msg::JointState nan_velocity = joints;
  nan_velocity.velocity[3 * 2] = std::numeric_limits<double>::quiet_NaN();  // marked valid, yet NaN
  EXPECT_FALSE(lv.estimate(nan_velocity, only_hl, omega, up).estimate);
  EXPECT_EQ(lv.estimate(joints, msg::ContactState{}, omega, up).reason, "no stance foot");
  EXPECT_EQ(lv.estimate(joints, contact, Eigen::Vector3d(NAN, 0, 0), up).reason, "non-finite gyro rate");
  EXPECT_EQ(lv.estimate(joints, contact, omega, Eigen::Vector3d::Zero()).reason, "non-finite or zero up direction");
}

// The covariance is the rate and gyro noise pushed through d v_B / d qdot and d v_B / d omega: compared with
// central differences of the estimate itself (model figures made negligible, one noise source at a time).
TEST(LegVelocity, CovarianceMatchesNumericJacobians) {
  const LegKinematics kin(kUrdf);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (ContactModel model : {ContactModel::Point, ContactModel::Rolling}) {
    for (int trial = 0; trial < 8; ++trial) {
      const int leg = trial % msg::kLegs;
      std::array<double, msg::kJoints> q{}, qd{};
      for (int j = 0; j < msg::kJoints; ++j) q[j] = u(rng), qd[j] = 2.0 * u(rng);
      const Eigen::Vector3d omega(u(rng), u(rng), u(rng));
      const Eigen::Vector3d up = Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1.0).normalized();
      msg::ContactState contact;
      contact.contact[leg] = true;
      LegVelocityOptions o;
      o.contact = model;
      o.foot_velocity_std_horizontal = o.foot_velocity_std_vertical = 1e-9;
      o.touchdown_velocity_std_horizontal = o.touchdown_velocity_std_vertical = 1e-9;
      auto velocity = [&](const std::array<double, msg::kJoints>& rates, const Eigen::Vector3d& w) {
        LegVelocity lv(kin, o);
        return lv.estimate(jointsAt(q, rates), contact, w, up).feet[leg].v_B;
      };
      constexpr double h = 1e-6;
      Eigen::Matrix3d d_qdot, d_omega;
      for (int k = 0; k < 3; ++k) {
        auto plus = qd, minus = qd;
        plus[3 * leg + k] += h, minus[3 * leg + k] -= h;
        d_qdot.col(k) = (velocity(plus, omega) - velocity(minus, omega)) / (2 * h);
        const Eigen::Vector3d dw = h * Eigen::Vector3d::Unit(k);
        d_omega.col(k) = (velocity(qd, omega + dw) - velocity(qd, omega - dw)) / (2 * h);
      }
      o.joint_velocity_std = 1.0, o.gyro_std = 0.0;
      const Eigen::Matrix3d rate_cov = LegVelocity(kin, o).estimate(jointsAt(q, qd), contact, omega, up).feet[leg].covariance;
      o.joint_velocity_std = 0.0, o.gyro_std = 1.0;
      const Eigen::Matrix3d gyro_cov = LegVelocity(kin, o).estimate(jointsAt(q, qd), contact, omega, up).feet[leg].covariance;
      EXPECT_LT((rate_cov - d_qdot * d_qdot.transpose()).norm(), 1e-6);
      EXPECT_LT((gyro_cov - d_omega * d_omega.transpose()).norm(), 1e-6);
    }
  }
}

// A foot's first touchdown_settle_time s of stance carry the touchdown figures; a swing or a step back in
// time restarts the stance.
TEST(LegVelocity, TouchdownFiguresUntilTheFootHasSettled) {
  LegVelocity lv{LegKinematics(kUrdf)};
  const LegVelocityOptions& o = lv.options();
  std::array<double, msg::kJoints> q{}, qd{};
  for (int leg = 0; leg < msg::kLegs; ++leg) q[3 * leg + 1] = 0.75, q[3 * leg + 2] = -1.5;
  msg::JointState joints = jointsAt(q, qd);
  msg::ContactState stance, swing;
  stance.contact = {true, false, false, false};
  const Eigen::Vector3d omega = Eigen::Vector3d::Zero(), up = Eigen::Vector3d::UnitZ();
  auto verticalStd = [&](double t, const msg::ContactState& c) {
    joints.t = t;
    const LegVelocityResult r = lv.estimate(joints, c, omega, up);
    return r.estimate ? std::sqrt(up.dot(r.feet[0].covariance * up)) : -1.0;
  };
  const double settling = verticalStd(1.0, stance);
  EXPECT_NEAR(settling, o.touchdown_velocity_std_vertical, 1e-3);
  EXPECT_NEAR(verticalStd(1.0 + 0.5 * o.touchdown_settle_time, stance), settling, 1e-12);
  const double settled = verticalStd(1.0 + 1.01 * o.touchdown_settle_time, stance);
  EXPECT_NEAR(settled, o.foot_velocity_std_vertical, 1e-3);
  EXPECT_EQ(verticalStd(1.2, swing), -1.0);
  EXPECT_NEAR(verticalStd(1.21, stance), settling, 1e-12);                            // a new touchdown
  EXPECT_NEAR(verticalStd(1.21 + 1.01 * o.touchdown_settle_time, stance), settled, 1e-12);
  EXPECT_NEAR(verticalStd(0.5, stance), settling, 1e-12);                             // time went back
}

TEST(LegVelocity, NoiseFiguresFromTheMetadataAndContactsByTime) {
  msg::DatasetMetadata meta;
  meta.imu_rate = 100.0;
  meta.sensors = {{"imu.gyro_noise_density", 1e-4}, {"joints.velocity_noise", 0.02}, {"joints.velocity_resolution", 0.012}};
  const LegVelocityOptions o = legVelocityOptions(meta, "run/metadata.yaml", ContactModel::Point);
  EXPECT_EQ(o.contact, ContactModel::Point);
  EXPECT_NEAR(o.joint_velocity_std, std::sqrt(0.02 * 0.02 + 0.012 * 0.012 / 12.0), 1e-15);
  EXPECT_NEAR(o.gyro_std, 1e-3, 1e-15);
  meta.sensors.pop_back();
  try {
    legVelocityOptions(meta, "run/metadata.yaml", ContactModel::Point);
    ADD_FAILURE() << "no error for a missing key";
  } catch (const msg::DatasetError& e) {
    EXPECT_EQ(std::string(e.what()), "run/metadata.yaml: field 'sensors.joints.velocity_resolution': missing: the leg velocity's covariance needs it");
  }

  std::vector<msg::ContactState> contacts(3);
  contacts[0].t = 0.0, contacts[1].t = 0.006, contacts[2].t = 0.011;
  EXPECT_EQ(contactAt(contacts, 0.006, 1e-3), &contacts[1]);
  EXPECT_EQ(contactAt(contacts, 0.0105, 1e-3), &contacts[2]);
  EXPECT_EQ(contactAt(contacts, 0.003, 1e-3), nullptr);
  EXPECT_EQ(contactAt(contacts, 0.02, 1e-3), nullptr);
  EXPECT_EQ(contactAt({}, 0.0, 1e-3), nullptr);
}

struct VelocityErrors {
  Eigen::Vector3d rmse_point = Eigen::Vector3d::Zero(), rmse_rolling = Eigen::Vector3d::Zero();
  int samples = 0;
};

// Leg velocity on a simulated run against the ground truth's body-frame velocity, at every joint sample
// with an estimate: gyro interpolated from imu.csv, up direction from the ground-truth attitude.
VelocityErrors errorsOnRun(const std::string& scenario) {
  // Every error mechanism off: this checks the contact models' math against the simulator's truth, and the mechanisms
  // (encoder offsets, gear wind-up, contact detection, foot compression, slip) add errors of their own that the
  // estimator does not model.
  const test::ScratchDir dir("leg_velocity_" + scenario);
  test::recordScenario(scenario, 6.0, dir.path(), test::Sensors::kIdeal);
  const msg::Dataset data = msg::readDataset(dir.path().string());
  const LegKinematics kin(data.urdf_path, data.meta.body_frame);
  const std::string metadata = (dir / "metadata.yaml").string();
  LegVelocity point(kin, legVelocityOptions(data.meta, metadata, ContactModel::Point));
  LegVelocity rolling(kin, legVelocityOptions(data.meta, metadata, ContactModel::Rolling));
  msg::RowReader truth((dir / "ground_truth.csv").string(), msg::RowReader::Format::kCsv,
                       {"t", "vx", "vy", "vz", "vbx", "vby", "vbz", "wbx", "wby", "wbz"});
  const Eigen::Matrix3d R_BI = data.meta.T_BI.rotation.toRotationMatrix();
  VelocityErrors e;
  Eigen::Vector3d sq_point = Eigen::Vector3d::Zero(), sq_rolling = Eigen::Vector3d::Zero();
  std::size_t g = 0, imu = 0;
  for (const msg::JointState& js : data.joints) {
    if (js.t < 0.5) continue;  // the first steps settle from the initial pose
    bool found = false;
    Eigen::Vector3d v_true;
    while (truth.next()) {
      if (std::abs(truth.finite(0) - js.t) < 1e-9) {
        v_true = {truth.finite(4), truth.finite(5), truth.finite(6)};
        found = true;
        break;
      }
    }
    if (!found) break;
    while (g + 1 < data.ground_truth.size() && data.ground_truth[g].t < js.t - 1e-9) ++g;
    while (imu + 2 < data.imu.size() && data.imu[imu + 1].t <= js.t) ++imu;
    const msg::ImuSample &a = data.imu[imu], &b = data.imu[imu + 1];
    const double s = std::clamp((js.t - a.t) / (b.t - a.t), 0.0, 1.0);
    const Eigen::Vector3d omega_B = R_BI * ((1 - s) * a.gyro + s * b.gyro);
    const Eigen::Vector3d up_B = data.ground_truth[g].orientation.conjugate() * Eigen::Vector3d::UnitZ();
    const msg::ContactState* c = contactAt(data.contacts, js.t, 1e-6);
    if (!c) continue;
    const LegVelocityResult rp = point.estimate(js, *c, omega_B, up_B);
    const LegVelocityResult rr = rolling.estimate(js, *c, omega_B, up_B);
    if (!rp.estimate || !rr.estimate) continue;
    sq_point += (rp.estimate->v_B - v_true).cwiseAbs2();
    sq_rolling += (rr.estimate->v_B - v_true).cwiseAbs2();
    ++e.samples;
  }
  e.rmse_point = (sq_point / e.samples).cwiseSqrt();
  e.rmse_rolling = (sq_rolling / e.samples).cwiseSqrt();
  std::printf("%s: %d samples, leg velocity RMSE x y z (m/s): point %.4f %.4f %.4f, rolling %.4f %.4f %.4f\n",
              scenario.c_str(), e.samples, e.rmse_point.x(), e.rmse_point.y(), e.rmse_point.z(), e.rmse_rolling.x(),
              e.rmse_rolling.y(), e.rmse_rolling.z());
  return e;
}

TEST(LegVelocity, RollingContactBeatsPointContactOnSimulatedRuns) {
  for (const char* scenario : {"flat_loop", "stairs"}) {
    const VelocityErrors e = errorsOnRun(scenario);
    EXPECT_GT(e.samples, 800);
    // The rolling term is the foot centre's forward motion as the shank turns: it is in x (the paper's
    // Sec. V: rolling contact improves the horizontal velocity, not the vertical), where the point model's
    // error is ~0.05 m/s on the testbed and the rolling model's under 0.01 m/s.
    EXPECT_LT(e.rmse_rolling.x(), 0.5 * e.rmse_point.x()) << scenario;
    EXPECT_LT(e.rmse_rolling.norm(), e.rmse_point.norm()) << scenario;
    EXPECT_LT(e.rmse_rolling.norm(), 0.04) << scenario;
    EXPECT_LT(e.rmse_point.norm(), 0.1) << scenario;
  }
}

}  // namespace
}  // namespace coral::estimator
