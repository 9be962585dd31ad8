// Leg kinematics from the URDF: Jacobians against a central-difference twin, the foot sphere, errors that
// name the file, and forward kinematics against the simulator's own feet on freshly simulated runs.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "estimator/leg_kinematics.hpp"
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

std::array<double, msg::kJoints> randomAngles(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::array<double, msg::kJoints> q{};
  for (double& x : q) x = u(rng);
  return q;
}

Eigen::Vector3d logRotation(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(LegKinematics, JacobiansMatchCentralDifferences) {
  const LegKinematics kin(kUrdf);
  std::mt19937_64 rng(42);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = randomAngles(rng);
    for (int leg = 0; leg < msg::kLegs; ++leg) {
      const FootKinematics f = kin.foot(leg, q);
      for (int k = 0; k < 3; ++k) {
        auto plus = q, minus = q;
        plus[3 * leg + k] += h;
        minus[3 * leg + k] -= h;
        const FootKinematics fp = kin.foot(leg, plus), fm = kin.foot(leg, minus);
        const Eigen::Vector3d dp = (fp.p_B - fm.p_B) / (2 * h);
        // d R / dq_k = [w]x R: the rotation from minus to plus, in the body frame, over 2h.
        const Eigen::Vector3d dw = logRotation(fp.R_BF * fm.R_BF.transpose()) / (2 * h);
        EXPECT_LT((dp - f.J_p.col(k)).norm(), 1e-6) << "leg " << leg << " joint " << k;
        EXPECT_LT((dw - f.J_w.col(k)).norm(), 1e-6) << "leg " << leg << " joint " << k;
      }
      // Another leg's angles move nothing of this leg.
      auto other = q;
      other[3 * ((leg + 1) % msg::kLegs)] += 0.3;
      EXPECT_EQ(kin.foot(leg, other).p_B, f.p_B);
    }
  }
}

TEST(LegKinematics, FeetAndSpheresFromTheUrdf) {
  const LegKinematics kin(kUrdf);
  const std::array<double, msg::kJoints> zero{};
  for (int leg = 0; leg < msg::kLegs; ++leg) {
    EXPECT_EQ(kin.footLink(leg), std::string(msg::kLegNames[leg]) + "_foot");
    EXPECT_DOUBLE_EQ(kin.footRadius(leg), 0.04);
    // Straight legs: hip, then hip_y offset, then two 0.34 m links straight down.
    const Eigen::Vector3d p = kin.foot(leg, zero).p_B;
    EXPECT_NEAR(p.z(), -0.68, 1e-12);
    EXPECT_NEAR(std::abs(p.x()), 0.4, 1e-12);
    EXPECT_NEAR(std::abs(p.y()), 0.22, 1e-12);
  }
  // Knee at -pi/2 about +y turns the shank's -z into +x: the shank points forward from the knee.
  std::array<double, msg::kJoints> q{};
  q[2] = -M_PI / 2;  // FL knee
  const FootKinematics f = kin.foot(0, q);
  EXPECT_NEAR(f.p_B.z(), -0.34, 1e-12);
  EXPECT_NEAR(f.p_B.x(), 0.4 + 0.34, 1e-12);
}

std::string writeTemp(const test::ScratchDir& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    LegKinematics kin(path);
  } catch (const msg::DatasetError& e) {
    return e.what();
  }
  return "";
}

TEST(LegKinematics, ErrorsNameTheFileAndTheLinkOrJoint) {
  const test::ScratchDir dir("leg_kinematics_errors");
  const std::string missing = (dir / "no_such_robot.urdf").string();
  EXPECT_NE(errorOf(missing).find(missing), std::string::npos);

  const std::string garbage = writeTemp(dir, "garbage.urdf", "<robot name='x'><link></robot>");
  EXPECT_NE(errorOf(garbage).find("garbage.urdf"), std::string::npos);

  std::ifstream in(kUrdf);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string urdf = buffer.str();

  // A knee renamed: the FL chain no longer holds the FL joints.
  std::string renamed = urdf;
  renamed.replace(renamed.find("\"FL_knee\""), 9, "\"FL_kneeX\"");
  const std::string e1 = errorOf(writeTemp(dir, "renamed.urdf", renamed));
  EXPECT_NE(e1.find("renamed.urdf"), std::string::npos);
  EXPECT_NE(e1.find("FL_foot"), std::string::npos) << e1;

  // The sphere taken off a shank: that foot has no radius.
  std::string no_sphere = urdf;
  const std::size_t at = no_sphere.find("<collision>", no_sphere.find("name=\"HR_shank\""));
  no_sphere.erase(at, no_sphere.find("</collision>", at) + 12 - at);
  const std::string e2 = errorOf(writeTemp(dir, "no_sphere.urdf", no_sphere));
  EXPECT_NE(e2.find("HR_foot"), std::string::npos) << e2;
  EXPECT_NE(e2.find("sphere"), std::string::npos) << e2;

  EXPECT_THROW(LegKinematics(kUrdf, "torso"), msg::DatasetError);
}

// Forward kinematics from the recorded (noisy) encoders and the ground-truth trunk pose against the
// simulator's foot centres. The encoders carry white noise and quantisation; the foot error they imply
// at each sample is sigma_q ||J_p||_F (per-axis std summed over the axes), which sets the tolerance.
void checkFeetAgainstSimulator(const std::string& scenario) {
  // Every error mechanism off: this checks the kinematics' math against the simulator, which the mechanisms (encoder
  // offsets, gear wind-up, link lengths) exist to make differ.
  const test::ScratchDir dir("leg_kinematics_" + scenario);
  test::recordScenario(scenario, 6.0, dir.path(), test::Sensors::kIdeal);
  const msg::Dataset data = msg::readDataset(dir.path().string());
  const LegKinematics kin(data.urdf_path, data.meta.body_frame);
  double resolution = 0.0, noise = 0.0;
  for (const auto& [key, value] : data.meta.sensors) {
    if (key == "joints.position_resolution") resolution = value;
    if (key == "joints.position_noise") noise = value;
  }
  const double sigma_q = std::sqrt(noise * noise + resolution * resolution / 12.0);
  ASSERT_GT(sigma_q, 0.0);

  std::vector<std::string> columns = {"t"};
  for (const char* leg : msg::kLegNames)
    for (const char* c : {"px", "py", "pz", "vx", "vy", "vz", "fx", "fy", "fz"}) columns.push_back(std::string(leg) + "_" + c);
  msg::RowReader feet((dir / "feet.csv").string(), msg::RowReader::Format::kCsv, columns);

  std::size_t j = 0, g = 0;
  int compared = 0;
  double sum_sq = 0.0, sum_expected_sq = 0.0, worst_ratio = 0.0;
  while (feet.next()) {
    const double t = feet.finite(0);
    while (j < data.joints.size() && data.joints[j].t < t - 1e-9) ++j;
    while (g < data.ground_truth.size() && data.ground_truth[g].t < t - 1e-9) ++g;
    if (j == data.joints.size() || g == data.ground_truth.size()) break;
    if (std::abs(data.joints[j].t - t) > 1e-9 || std::abs(data.ground_truth[g].t - t) > 1e-9) continue;
    const msg::PoseStamped& pose = data.ground_truth[g];
    for (int leg = 0; leg < msg::kLegs; ++leg) {
      const FootKinematics f = kin.foot(leg, data.joints[j].position);
      const Eigen::Vector3d p_W = pose.position + pose.orientation * f.p_B;
      const Eigen::Vector3d sim(feet.finite(1 + 9 * leg), feet.finite(2 + 9 * leg), feet.finite(3 + 9 * leg));
      const double err = (p_W - sim).norm();
      const double expected = sigma_q * f.J_p.norm();
      sum_sq += err * err;
      sum_expected_sq += expected * expected;
      worst_ratio = std::max(worst_ratio, err / expected);
      ++compared;
    }
  }
  const double rms = std::sqrt(sum_sq / compared), rms_expected = std::sqrt(sum_expected_sq / compared);
  std::printf("%s: %d foot samples, FK error RMS %.3g m (encoder noise implies %.3g m), worst %.2f sigma\n",
              scenario.c_str(), compared, rms, rms_expected, worst_ratio);
  EXPECT_GT(compared, 400);
  EXPECT_LT(rms, 1.3 * rms_expected);
  EXPECT_GT(rms, 0.7 * rms_expected);  // the noise really is the only difference
  EXPECT_LT(worst_ratio, 6.0);
}

TEST(LegKinematics, FeetMatchTheSimulatorOnFlatGround) { checkFeetAgainstSimulator("flat_loop"); }
TEST(LegKinematics, FeetMatchTheSimulatorOnStairs) { checkFeetAgainstSimulator("stairs"); }

}  // namespace
}  // namespace coral::estimator
