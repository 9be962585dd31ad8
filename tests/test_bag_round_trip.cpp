// A simulated run through a bag and back: sim -> coral export -> coral import gives the same dataset within
// float32 rounding (radar points) and nanosecond stamps (everything else is float64 in the messages); the
// Python rosbag reader sees the topics, types and counts of the dataset; a bag without joint, contact or
// ground-truth topics imports as a dataset without those streams, which a leg method refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "bag/bag_export.hpp"
#include "bag/bag_import.hpp"
#include "tests/test_support.hpp"
#include "common/source_paths.hpp"
#include "messages/dataset.hpp"

namespace fs = std::filesystem;
using coral::test::runCoral;

namespace {

constexpr double kStampTolerance = 1e-9;  // s: ROS stamps have nanoseconds

// A value after a trip through float32.
double f32(double x) { return static_cast<double>(static_cast<float>(x)); }

class BagRoundTrip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_.emplace("bag_round_trip");
    const std::string scenario = (coral::scenariosDir() / "flat_loop.yaml").string();
    const auto sim = runCoral("sim " + scenario + " --duration 4 --out " + (*dir_ / "sim").string());
    ASSERT_EQ(sim.status, 0) << sim.output;
    const auto exported = runCoral("export " + (*dir_ / "sim").string() + " --bag " + (*dir_ / "run.bag").string());
    ASSERT_EQ(exported.status, 0) << exported.output;
    const auto imported = runCoral("import " + (*dir_ / "run.bag").string() + " --out " + (*dir_ / "back").string());
    ASSERT_EQ(imported.status, 0) << imported.output;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::optional<coral::test::ScratchDir> dir_;
};
std::optional<coral::test::ScratchDir> BagRoundTrip::dir_;

TEST_F(BagRoundTrip, GivesTheDatasetBackWithinFloat32Rounding) {
  const coral::msg::Dataset a = coral::msg::readDataset((*dir_ / "sim").string());
  const coral::msg::Dataset b = coral::msg::readDataset((*dir_ / "back").string());
  EXPECT_EQ(a.meta.scenario, b.meta.scenario);
  EXPECT_EQ(a.meta.seed, b.meta.seed);
  EXPECT_EQ(a.meta.sensors, b.meta.sensors);
  EXPECT_EQ(a.meta.T_BR.translation, b.meta.T_BR.translation);
  EXPECT_EQ(a.meta.T_BR.rotation.coeffs(), b.meta.T_BR.rotation.coeffs());
  EXPECT_EQ(a.meta.radar_frame, b.meta.radar_frame);
  ASSERT_EQ(a.radar.size(), b.radar.size());
  for (std::size_t s = 0; s < a.radar.size(); ++s) {
    EXPECT_NEAR(a.radar[s].t, b.radar[s].t, kStampTolerance);
    ASSERT_EQ(a.radar[s].points.size(), b.radar[s].points.size()) << "scan " << s;
    for (std::size_t i = 0; i < a.radar[s].points.size(); ++i) {
      const auto &p = a.radar[s].points[i], &q = b.radar[s].points[i];
      for (int k = 0; k < 3; ++k) EXPECT_EQ(f32(p.position[k]), q.position[k]) << "scan " << s << " point " << i;
      EXPECT_EQ(f32(p.doppler), q.doppler);
      EXPECT_EQ(f32(p.intensity), q.intensity);
    }
  }
  ASSERT_EQ(a.imu.size(), b.imu.size());
  for (std::size_t i = 0; i < a.imu.size(); ++i) {
    EXPECT_NEAR(a.imu[i].t, b.imu[i].t, kStampTolerance);
    EXPECT_EQ(a.imu[i].gyro, b.imu[i].gyro);
    EXPECT_EQ(a.imu[i].accel, b.imu[i].accel);
  }
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    EXPECT_NEAR(a.joints[i].t, b.joints[i].t, kStampTolerance);
    EXPECT_EQ(a.joints[i].valid, b.joints[i].valid);
    for (int j = 0; j < coral::msg::kJoints; ++j) {
      if (!a.joints[i].valid[j]) continue;
      EXPECT_EQ(a.joints[i].position[j], b.joints[i].position[j]);
      EXPECT_EQ(a.joints[i].velocity[j], b.joints[i].velocity[j]);
    }
  }
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_NEAR(a.contacts[i].t, b.contacts[i].t, kStampTolerance);
    EXPECT_EQ(a.contacts[i].contact, b.contacts[i].contact);
  }
  ASSERT_EQ(a.ground_truth.size(), b.ground_truth.size());
  for (std::size_t i = 0; i < a.ground_truth.size(); ++i) {
    EXPECT_NEAR(a.ground_truth[i].t, b.ground_truth[i].t, kStampTolerance);
    EXPECT_EQ(a.ground_truth[i].position, b.ground_truth[i].position);
    EXPECT_EQ(a.ground_truth[i].orientation.coeffs(), b.ground_truth[i].orientation.coeffs());
  }
  std::ifstream ua(a.urdf_path), ub(b.urdf_path);
  std::stringstream sa, sb;
  sa << ua.rdbuf(), sb << ub.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
}

TEST_F(BagRoundTrip, PythonRosbagSeesTheDatasetsTopicsTypesAndCounts) {
  const auto listed = coral::test::runCommand(std::string("/usr/bin/python3 ") + BAG_TOPICS_SCRIPT + " " +
                                              (*dir_ / "run.bag").string());
  ASSERT_EQ(listed.status, 0) << listed.output;
  const coral::msg::Dataset d = coral::msg::readDataset((*dir_ / "sim").string());
  std::map<std::string, std::pair<std::string, std::size_t>> topics;
  std::string fields;
  std::vector<std::string> latched;
  std::istringstream lines(listed.output);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string first, type;
    std::size_t count = 0;
    words >> first;
    if (first == "fields") {
      fields = line.substr(7);
    } else if (first == "latched") {
      words >> type;
      latched.push_back(type);
    } else if (words >> type >> count) {
      topics[first] = {type, count};
    }
  }
  const std::map<std::string, std::pair<std::string, std::size_t>> expected = {
      {"/radar/points", {"sensor_msgs/PointCloud2", d.radar.size()}},
      {"/imu/data", {"sensor_msgs/Imu", d.imu.size()}},
      {"/joint_states", {"sensor_msgs/JointState", d.joints.size()}},
      {"/foot_contacts", {"sensor_msgs/JointState", d.contacts.size()}},
      {"/ground_truth/odometry", {"nav_msgs/Odometry", d.ground_truth.size()}},
      {"/ground_truth/pose", {"geometry_msgs/PoseStamped", d.ground_truth.size()}},
      {"/tf_static", {"tf2_msgs/TFMessage", 1}},
      {"/robot_description", {"std_msgs/String", 1}},
      {"/coral/metadata", {"std_msgs/String", 1}}};
  EXPECT_EQ(topics, expected) << listed.output;
  EXPECT_EQ(fields, "x:0:7 y:4:7 z:8:7 intensity:16:7 velocity:20:7");  // 7: FLOAT32, as ti_mmwave_rospkg
  std::sort(latched.begin(), latched.end());
  EXPECT_EQ(latched, (std::vector<std::string>{"/coral/metadata", "/robot_description", "/tf_static"}));
}

TEST_F(BagRoundTrip, ABagWithoutLegTopicsGivesADatasetWithoutThoseStreams) {
  // The testbed's layout with the joints, contacts and ground truth left out.
  std::ifstream in(coral::bag::bagLayoutsDir() / "co-ral.yaml");
  std::string layout, line;
  while (std::getline(in, line)) {
    for (const char* key : {"joints:", "contacts:", "odometry:", "pose:"})
      if (line.find(std::string("  ") + key) == 0) line = std::string("  ") + key + " \"\"";
    layout += line + "\n";
  }
  std::ofstream(*dir_ / "radar_only.yaml") << layout;
  const auto exported = runCoral("export " + (*dir_ / "sim").string() + " --bag " +
                                 (*dir_ / "radar_only.bag").string() + " --layout " +
                                 (*dir_ / "radar_only.yaml").string());
  ASSERT_EQ(exported.status, 0) << exported.output;
  const auto imported =
      runCoral("import " + (*dir_ / "radar_only.bag").string() + " --out " + (*dir_ / "radar_only").string());
  ASSERT_EQ(imported.status, 0) << imported.output;
  EXPECT_NE(imported.output.find("no joints in the bag"), std::string::npos) << imported.output;

  const coral::msg::Dataset d = coral::msg::readDataset((*dir_ / "radar_only").string());
  EXPECT_TRUE(d.joints.empty());
  EXPECT_TRUE(d.contacts.empty());
  EXPECT_TRUE(d.ground_truth.empty());
  EXPECT_FALSE(d.radar.empty());
  EXPECT_TRUE(d.meta.streams.joints.empty());
  EXPECT_FALSE(fs::exists(*dir_ / "radar_only" / "joints.csv"));

  const auto leg =
      runCoral("estimate " + (*dir_ / "radar_only").string() + " --method leg --out " + (*dir_ / "leg").string());
  EXPECT_EQ(leg.status, 2);
  EXPECT_EQ(leg.output, "error: leg: the dataset has no joint states\n");
}

}  // namespace
