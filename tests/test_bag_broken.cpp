// Broken bags, made by corrupting a good one: each gives one BagError line that names the bag, the topic and
// the message's index, and `coral import` exits 2 with that line; nothing crashes.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <fstream>
#include <functional>
#include <optional>

#include "bag/bag_error.hpp"
#include "bag/bag_export.hpp"
#include "bag/bag_import.hpp"
#include "bag/ros_messages.hpp"
#include "tests/test_support.hpp"
#include "common/source_paths.hpp"

namespace fs = std::filesystem;

namespace {

// A small dataset (1 s: radar at 10 Hz, IMU at 100 Hz, joints and contacts at 50 Hz), written and exported.
fs::path goodBag(const fs::path& dir) {
  coral::msg::DatasetMetadata meta;
  meta.source = "test";
  meta.scenario = "broken_bags";
  {
    coral::msg::DatasetWriter w((dir / "data").string(), meta, coral::robotUrdfPath().string());
    for (int i = 0; i < 100; ++i) {
      coral::msg::ImuSample s;
      s.t = 0.01 * i;
      s.accel = Eigen::Vector3d(0.0, 0.0, 9.81);
      w.write(s);
      if (i % 2 == 0) {
        coral::msg::JointState j;
        j.t = s.t;
        j.valid.fill(true);
        w.write(j);
        coral::msg::ContactState c;
        c.t = s.t;
        w.write(c);
      }
      if (i % 10 == 0) {
        coral::msg::RadarScan scan;
        scan.t = s.t;
        for (int k = 0; k < 8; ++k) scan.points.push_back({Eigen::Vector3d(3.0, 0.2 * k - 0.8, 0.1), -0.5, 20.0});
        w.write(scan);
      }
    }
  }
  const fs::path bag = dir / "good.bag";
  coral::bag::exportBag(coral::msg::readDataset((dir / "data").string()), bag.string(),
                        coral::bag::readBagLayout("co-ral"));
  return bag;
}

// Copies `in` to `out` message by message; `change` may rewrite one (topic, index within the topic) by
// writing something else itself and returning true.
using Change = std::function<bool(rosbag::Bag& out, const rosbag::MessageInstance& m, std::size_t index)>;
void rewrite(const fs::path& in, const fs::path& out, const Change& change) {
  rosbag::Bag src(in.string(), rosbag::bagmode::Read), dst(out.string(), rosbag::bagmode::Write);
  std::map<std::string, std::size_t> counts;
  for (const rosbag::MessageInstance& m : rosbag::View(src)) {
    const std::size_t index = counts[m.getTopic()]++;
    if (!change(dst, m, index)) dst.write(m.getTopic(), m.getTime(), m, m.getConnectionHeader());
  }
}

// The same with message `index` of `topic` (a Message) changed by edit(message).
template <class Message, class Edit>
void rewriteOne(const fs::path& in, const fs::path& out, const std::string& topic, std::size_t index, Edit edit) {
  rewrite(in, out, [&](rosbag::Bag& dst, const rosbag::MessageInstance& m, std::size_t i) {
    if (m.getTopic() != topic || i != index) return false;
    auto message = m.instantiate<Message>();
    edit(*message);
    dst.write(m.getTopic(), m.getTime(), *message);
    return true;
  });
}

class BrokenBag : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_.emplace("bag_broken");
    good_ = goodBag(dir_->path());
  }
  static void TearDownTestSuite() { dir_.reset(); }

  // The import's error: one line, with what it must say.
  static std::string importError(const fs::path& bag) {
    try {
      coral::bag::importBag(bag.string(), (*dir_ / "out").string(), coral::bag::readBagLayout("co-ral"));
    } catch (const coral::bag::BagError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what.rfind(bag.string() + ": ", 0), 0u) << what;
      return what;
    }
    ADD_FAILURE() << "no BagError for " << bag;
    return "";
  }
  static std::optional<coral::test::ScratchDir> dir_;
  static fs::path good_;
};
std::optional<coral::test::ScratchDir> BrokenBag::dir_;
fs::path BrokenBag::good_;

TEST_F(BrokenBag, TheGoodOneImports) {
  const auto s = coral::bag::importBag(good_.string(), (*dir_ / "good").string(), coral::bag::readBagLayout("co-ral"));
  EXPECT_EQ(s.messages.at("/imu/data"), 100u);
  EXPECT_EQ(coral::msg::readDataset((*dir_ / "good").string()).radar.size(), 10u);
}

TEST_F(BrokenBag, Truncated) {
  const fs::path bag = *dir_ / "truncated.bag";
  fs::copy_file(good_, bag, fs::copy_options::overwrite_existing);
  fs::resize_file(bag, fs::file_size(good_) / 2);
  EXPECT_NE(importError(bag).find("cannot open the bag (truncated"), std::string::npos);
}

// Nine bytes inserted in the middle shift every later record: rosbag would take message bytes for a length of
// gigabytes and abort when its buffer cannot grow; the record walk (bag_records) names the record instead.
TEST_F(BrokenBag, ShiftedRecords) {
  const fs::path bag = *dir_ / "shifted.bag";
  std::ifstream in(good_, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.insert(bytes.size() / 2, "999999999");
  std::ofstream(bag, std::ios::binary) << bytes;
  const std::string error = importError(bag);
  EXPECT_NE(error.find("cannot open the bag (truncated"), std::string::npos) << error;
  EXPECT_NE(error.find("record at byte"), std::string::npos) << error;
}

TEST_F(BrokenBag, WrongFieldType) {
  const fs::path bag = *dir_ / "field_type.bag";
  rewriteOne<sensor_msgs::PointCloud2>(good_, bag, "/radar/points", 3, [](sensor_msgs::PointCloud2& cloud) {
    cloud.fields[4].datatype = sensor_msgs::PointField::FLOAT64;
  });
  EXPECT_EQ(importError(bag), bag.string() +
                                  ": topic '/radar/points' message 3: field 'velocity' is FLOAT64 x1, "
                                  "expected FLOAT32 x1");
}

TEST_F(BrokenBag, ShortPointData) {
  const fs::path bag = *dir_ / "short_data.bag";
  rewriteOne<sensor_msgs::PointCloud2>(good_, bag, "/radar/points", 5, [](sensor_msgs::PointCloud2& cloud) {
    cloud.data.resize(cloud.data.size() - 10);
  });
  EXPECT_EQ(importError(bag),
            bag.string() + ": topic '/radar/points' message 5: data holds 246 bytes, 8 points need 256");
}

TEST_F(BrokenBag, MissingTopic) {
  const fs::path bag = *dir_ / "no_imu.bag";
  rewrite(good_, bag,
          [](rosbag::Bag&, const rosbag::MessageInstance& m, std::size_t) { return m.getTopic() == "/imu/data"; });
  const std::string e = importError(bag);
  EXPECT_NE(e.find("no topic '/imu/data' (layout 'co-ral'); the bag has: /coral/metadata, /foot_contacts"),
            std::string::npos)
      << e;
}

TEST_F(BrokenBag, OutOfOrderStamps) {
  const fs::path bag = *dir_ / "out_of_order.bag";
  rewriteOne<sensor_msgs::Imu>(good_, bag, "/imu/data", 7, [](sensor_msgs::Imu& imu) {
    imu.header.stamp = ros::Time(0.055);
  });
  EXPECT_EQ(importError(bag), bag.string() +
                                  ": topic '/imu/data' message 7: header stamp 0.055 is not after the previous "
                                  "message's 0.06 (stamps must increase)");
}

TEST_F(BrokenBag, WrongMessageType) {
  const fs::path bag = *dir_ / "wrong_type.bag";
  rewrite(good_, bag, [](rosbag::Bag& out, const rosbag::MessageInstance& m, std::size_t) {
    if (m.getTopic() != "/joint_states") return false;
    std_msgs::String s;
    s.data = "not joints";
    out.write(m.getTopic(), m.getTime(), s);
    return true;
  });
  EXPECT_EQ(importError(bag),
            bag.string() + ": topic '/joint_states' is std_msgs/String, expected sensor_msgs/JointState");
}

TEST_F(BrokenBag, NotFiniteImu) {
  const fs::path bag = *dir_ / "nan_imu.bag";
  rewriteOne<sensor_msgs::Imu>(good_, bag, "/imu/data", 42, [](sensor_msgs::Imu& imu) {
    imu.linear_acceleration.y = NAN;
  });
  EXPECT_EQ(importError(bag), bag.string() + ": topic '/imu/data' message 42: linear_acceleration.y is not finite");
}

TEST_F(BrokenBag, MissingJoint) {
  const fs::path bag = *dir_ / "missing_joint.bag";
  rewriteOne<sensor_msgs::JointState>(good_, bag, "/joint_states", 2, [](sensor_msgs::JointState& joints) {
    joints.name[4] = "FR_elbow";
  });
  EXPECT_EQ(importError(bag), bag.string() + ": topic '/joint_states' message 2: no joint named 'FR_hip_y'");
}

TEST_F(BrokenBag, TheCommandExitsTwoWithTheLine) {
  const fs::path bag = *dir_ / "truncated_cli.bag";
  fs::copy_file(good_, bag, fs::copy_options::overwrite_existing);
  fs::resize_file(bag, fs::file_size(good_) - 100);
  const auto r = coral::test::runCoral("import " + bag.string() + " --out " + (*dir_ / "cli").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output.rfind("error: " + bag.string() + ": cannot open the bag", 0), 0u) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace
