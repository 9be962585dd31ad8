// The real TI mmWave recording (../shared/data/reve_demo_ti_mmwave.bag, from the REVE demo datasets): it
// imports with the ti-mmwave layout and its calibration file; ekf-rio, mono and radar run on it to the end
// with finite poses; a leg method refuses it (exit 2). CI has the data: there (CI=true) a missing file is a
// failure; elsewhere the tests are skipped with a message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <optional>

#include "tests/test_support.hpp"
#include "common/source_paths.hpp"
#include "experiments/radar_statistics.hpp"
#include "messages/dataset.hpp"

namespace fs = std::filesystem;
using coral::test::runCoral;

namespace {

const fs::path kData = coral::sourceDir() / ".." / "shared" / "data";
const fs::path kBag = kData / "reve_demo_ti_mmwave.bag";
const fs::path kCalib = kData / "reve_demo_ti_mmwave.calib.yaml";

bool inCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::strcmp(ci, "true") == 0;
}

class RealRecording : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(kBag) || !fs::exists(kCalib)) return;
    dir_.emplace("bag_real");
    import_ = runCoral("import " + kBag.string() + " --layout ti-mmwave --calib " + kCalib.string() + " --out " +
                       (*dir_ / "reve").string());
  }
  static void TearDownTestSuite() { dir_.reset(); }
  void SetUp() override {
    if (fs::exists(kBag) && fs::exists(kCalib)) return;
    if (inCi()) FAIL() << "CI=true and the real recording is missing: " << kBag;
    GTEST_SKIP() << "no real recording at " << kBag << " (CI has it; outside CI this test is skipped)";
  }
  static std::optional<coral::test::ScratchDir> dir_;
  static coral::test::Result import_;
};
std::optional<coral::test::ScratchDir> RealRecording::dir_;
coral::test::Result RealRecording::import_;

TEST_F(RealRecording, ImportsItsRadarAndImuWithoutTheStreamsItLacks) {
  ASSERT_EQ(import_.status, 0) << import_.output;
  const coral::msg::Dataset d = coral::msg::readDataset((*dir_ / "reve").string());
  EXPECT_EQ(d.radar.size(), 412u);  // the README of the data: 412 scans at 10 Hz
  EXPECT_EQ(d.imu.size(), 8270u);   // 200 Hz for 40 s
  EXPECT_TRUE(d.joints.empty());
  EXPECT_TRUE(d.contacts.empty());
  EXPECT_TRUE(d.ground_truth.empty());
  EXPECT_EQ(d.meta.imu_frame, "base_link");
  EXPECT_DOUBLE_EQ(d.meta.radar_rate, 10.0);
  // Scans are stamped by the trigger line (the driver leaves them 0): 10 Hz, after the IMU's first sample.
  for (std::size_t i = 1; i < d.radar.size(); ++i) EXPECT_NEAR(d.radar[i].t - d.radar[i - 1].t, 0.1, 0.03) << i;
  EXPECT_GT(d.radar.front().t, d.imu.front().t);
}

TEST_F(RealRecording, RadarMethodsRunToTheEndWithFinitePoses) {
  ASSERT_EQ(import_.status, 0) << import_.output;
  for (const char* method : {"ekf-rio", "mono", "radar"}) {
    const fs::path out = *dir_ / method;
    const auto r = runCoral("estimate " + (*dir_ / "reve").string() + " --method " + method + " --out " + out.string());
    ASSERT_EQ(r.status, 0) << method << ": " << r.output;
    const auto poses = coral::msg::readTum((out / (std::string(method) + ".tum")).string());  // checks finiteness
    ASSERT_EQ(poses.size(), 412u) << method;  // one pose per radar scan, to the last
    const auto far = std::max_element(
        poses.begin(), poses.end(), [](const auto& a, const auto& b) { return a.position.norm() < b.position.norm(); });
    EXPECT_LT(far->position.norm(), 50.0) << method << ": a hand-carried walk of 40 s stays within 50 m";
  }
}

TEST_F(RealRecording, LegMethodsRefuseIt) {
  ASSERT_EQ(import_.status, 0) << import_.output;
  for (const char* method : {"leg", "coral"}) {
    const auto r = runCoral("estimate " + (*dir_ / "reve").string() + " --method " + method + " --out " +
                            (*dir_ / (std::string("refused_") + method)).string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(r.output, "error: " + std::string(method) + ": the dataset has no joint states\n");
  }
}

TEST_F(RealRecording, RadarStatisticsMatchTheDataReadme) {
  ASSERT_EQ(import_.status, 0) << import_.output;
  const auto s = coral::experiments::radarStatistics(coral::msg::readDataset((*dir_ / "reve").string()), "reve");
  EXPECT_EQ(s.points_min, 19.0);  // 19 / 41 / 87 points per scan (README of the data)
  EXPECT_EQ(s.points_median, 41.0);
  EXPECT_EQ(s.points_max, 87.0);
  EXPECT_NEAR(s.elevation_deg.p5, -30.0, 1.5);  // skewed below the horizon
  EXPECT_NEAR(s.elevation_deg.p95, 20.0, 1.5);
}

}  // namespace
