// Bounded inputs: each limit of the scenario and dataset readers (sim/scenario.hpp, messages/dataset.hpp,
// common/yaml_reader.hpp) refuses what lies beyond it with the file, the line and the limit; and errors that
// had no place get one (URDF links and joints, missing sensor figures, no rest period).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/source_paths.hpp"
#include "common/yaml_reader.hpp"
#include "estimator/leg_kinematics.hpp"
#include "estimator/odometry.hpp"
#include "messages/dataset.hpp"
#include "sim/scenario.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

// Lines 1-7; the first segment is line 8.
const std::string kHead = "name: t\nseed: 1\nduration: 5\nspeed: 0.8\nroute:\n  width: 2\n  segments:\n";
const std::string kSegment = "    - straight: {length: 5}\n";

std::string scenarioError(const std::string& text) {
  try {
    sim::parseScenario(text, "t.yaml");
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

// A billion-laughs tree in flow YAML: `levels` levels of 9 aliases of the level below, 9^levels leaves.
std::string aliasBomb(int levels) {
  std::string bomb = "[&l0 [x, x, x, x, x, x, x, x, x]";
  for (int level = 1; level < levels; ++level) {
    bomb += ", &l" + std::to_string(level) + " [";
    for (int k = 0; k < 9; ++k) bomb += (k ? ", *l" : "*l") + std::to_string(level - 1);
    bomb += "]";
  }
  return bomb + "]";
}

std::string repeated(const std::string& line, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += line;
  return out;
}

#define EXPECT_STARTS(text, prefix) EXPECT_EQ((text).rfind(prefix, 0), 0u) << (text)
#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

// ------------------------------------------------------------------------------------------- scenarios

TEST(ScenarioLimits, AliasBombIsRefusedAtTheNodeLimit) {
  const std::string msg = scenarioError(kHead + kSegment + "surroundings: " + aliasBomb(9) + "\n");
  EXPECT_STARTS(msg, "t.yaml:9:");
  EXPECT_HAS(msg, "more than " + std::to_string(kMaxYamlNodes) + " YAML nodes once aliases are expanded");
  // Aliases as such are fine: the same pillar twice.
  const sim::Scenario sc = sim::parseScenario(
      kHead + kSegment + "surroundings:\n  - pillar: &p {s: 1, offset: 2, radius: 0.2, height: 2}\n  - pillar: *p\n",
      "t.yaml");
  EXPECT_EQ(sc.surroundings.pillars.size(), 2u);
}

TEST(ScenarioLimits, ASecondDocumentIsAnError) {
  const std::string msg = scenarioError(kHead + kSegment + "---\nname: other\n");
  EXPECT_STARTS(msg, "t.yaml:9:");
  EXPECT_HAS(msg, "a second YAML document");
}

TEST(ScenarioLimits, RouteLength) {
  const std::string msg = scenarioError(kHead + kSegment + "    - straight: {length: 1e9}\n");
  EXPECT_STARTS(msg, "t.yaml:9:7: key 'segments': ");
  EXPECT_HAS(msg, "1e+09 m long up to this segment, more than the limit of 10000 m (kMaxRouteLength");
}

TEST(ScenarioLimits, SegmentSurroundingActorAndFaultCounts) {
  const int n_segments = static_cast<int>(sim::kMaxSegments) + 1;
  std::string msg = scenarioError(kHead + repeated("    - straight: {length: 1}\n", n_segments));
  EXPECT_STARTS(msg, "t.yaml:8:");
  EXPECT_HAS(msg, std::to_string(n_segments) + " segments, more than the limit of " +
                      std::to_string(sim::kMaxSegments) + " (kMaxSegments");

  const std::string pillar = "  - pillar: {s: 1, offset: 2, radius: 0.1, height: 1}\n";
  msg = scenarioError(kHead + kSegment + "surroundings:\n" + repeated(pillar, sim::kMaxSurroundings + 1));
  EXPECT_STARTS(msg, "t.yaml:10:");
  EXPECT_HAS(msg, "more than the limit of " + std::to_string(sim::kMaxSurroundings) + " (kMaxSurroundings");

  const std::string actor = "  - {type: car, path: [{s: 0, offset: 3}, {s: 5, offset: 3}], speed: 1}\n";
  msg = scenarioError(kHead + kSegment + "actors:\n" + repeated(actor, sim::kMaxActors + 1));
  EXPECT_STARTS(msg, "t.yaml:10:");
  EXPECT_HAS(msg, "more than the limit of " + std::to_string(sim::kMaxActors) + " (kMaxActors");

  // A radar_occlusion fault brings a bus: the actors and the buses count together.
  const std::string occlusion = "  - radar_occlusion: {start: 1, end: 2}\n";
  msg = scenarioError(kHead + kSegment + "actors:\n" + repeated(actor, 60) + "faults:\n" + repeated(occlusion, 41));
  EXPECT_STARTS(msg, "t.yaml:71:");
  EXPECT_HAS(msg, "60 actors and the buses of 41 radar_occlusion faults, more than the limit of 100 actors");

  const std::string fault = "  - imu_bias_step: {start: 1}\n";
  msg = scenarioError(kHead + kSegment + "faults:\n" + repeated(fault, sim::kMaxFaults + 1));
  EXPECT_STARTS(msg, "t.yaml:10:");
  EXPECT_HAS(msg, "more than the limit of " + std::to_string(sim::kMaxFaults) + " (kMaxFaults");
}

TEST(ScenarioLimits, HeightFieldCells) {
  // 1000 m of trail at a 0.05 m wavelength: a 6.25 mm grid, about 51 M cells (it wrote a 211 MB world.mjb).
  const std::string msg =
      scenarioError(kHead + kSegment + "    - trail: {length: 1000, roughness: 0.05, wavelength: 0.05}\n");
  EXPECT_STARTS(msg, "t.yaml:9:7: key 'segments': ");
  EXPECT_HAS(msg, "more than the limit of 4e+06 (kMaxHeightFieldCells");
  // The same length at the default wavelength fits (0.08 m grid, about 0.3 M cells).
  EXPECT_NO_THROW(sim::parseScenario(kHead + kSegment + "    - trail: {length: 1000, roughness: 0.05}\n", "t.yaml"));
}

// -------------------------------------------------------------------------------------------- datasets

class DatasetLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    urdf_ = (dir_ / "source.urdf").string();
    std::ofstream(urdf_) << "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"trunk\"/>\n</robot>\n";
    msg::DatasetMetadata meta;
    meta.T_BR.translation = Eigen::Vector3d(0.56, 0, 0.05);
    meta.sensors = {{"imu.gyro_noise_density", 0.001}, {"radar.range_noise_std", 0.02}};
    msg::DatasetWriter w((dir_ / "d").string(), meta, urdf_);
    w.write(msg::RadarScan{0.05, {msg::RadarPoint{}}});
    w.write(msg::ImuSample{0.01});
    w.flush();
  }

  std::string path(const std::string& name) const { return (dir_ / "d" / name).string(); }
  std::string metadata() const { return test::slurp(path("metadata.yaml")); }
  void setMetadata(const std::string& text) const { std::ofstream(path("metadata.yaml"), std::ios::trunc) << text; }
  void replaceInMetadata(const std::string& from, const std::string& to) const {
    std::string text = metadata();
    ASSERT_NE(text.find(from), std::string::npos) << from;
    setMetadata(text.replace(text.find(from), from.size(), to));
  }
  int lineOf(const std::string& file, const std::string& needle) const {
    std::istringstream in(test::slurp(path(file)));
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      if (line.find(needle) != std::string::npos) return n;
    }
    return -1;
  }
  msg::DatasetError readError() const {
    try {
      msg::readDataset((dir_ / "d").string());
    } catch (const msg::DatasetError& e) {
      return e;
    }
    return msg::DatasetError("(no error)", 0, "", "");
  }

  const test::ScratchDir dir_{"input_limits"};
  std::string urdf_;
};

TEST_F(DatasetLimits, AliasBombInSensorsIsRefusedAtTheNodeLimit) {
  replaceInMetadata("sensors:\n", "sensors:\n  bomb: " + aliasBomb(9) + "\n");
  const msg::DatasetError e = readError();
  EXPECT_EQ(e.file(), path("metadata.yaml")) << e.what();
  EXPECT_EQ(e.line(), lineOf("metadata.yaml", "bomb:")) << e.what();
  EXPECT_HAS(std::string(e.what()), "YAML nodes once aliases are expanded");
}

TEST_F(DatasetLimits, ASecondDocumentIsAnError) {
  setMetadata(metadata() + "---\nformat_version: 1\n");
  const msg::DatasetError e = readError();
  EXPECT_EQ(e.line(), lineOf("metadata.yaml", "---")) << e.what();
  EXPECT_HAS(std::string(e.what()), "a second YAML document");
}

TEST_F(DatasetLimits, AbsurdExtrinsics) {
  replaceInMetadata("translation: [0.56, 0, 0.05]", "translation: [5e98, 0, 0]");
  msg::DatasetError e = readError();
  EXPECT_EQ(e.line(), lineOf("metadata.yaml", "5e98")) << e.what();
  EXPECT_EQ(e.field(), "extrinsics.T_BR.translation") << e.what();
  EXPECT_HAS(std::string(e.what()), "more than the limit of 10 m (kMaxExtrinsicTranslation");

  replaceInMetadata("translation: [5e98, 0, 0]\n    rotation: [0, 0, 0, 1]",
                    "translation: [0.5, 0, 0]\n    rotation: [nan, 0, 0, 1]");
  e = readError();
  EXPECT_EQ(e.line(), lineOf("metadata.yaml", "[nan")) << e.what();
  EXPECT_EQ(e.field(), "extrinsics.T_BR.rotation[0]") << e.what();
  EXPECT_HAS(std::string(e.what()), "must be a finite number (got 'nan')");

  // The writer does not write what the reader refuses.
  msg::DatasetMetadata far;
  far.T_BI.translation = Eigen::Vector3d(0, 0, 11);
  EXPECT_THROW(msg::DatasetWriter((dir_ / "far").string(), far, urdf_), msg::DatasetError);
}

TEST_F(DatasetLimits, PointsPerScan) {
  std::string scans = test::slurp(path("radar_scans.csv"));
  scans.replace(scans.rfind(",1\n"), 3, "," + std::to_string(msg::kMaxRadarPointsPerScan + 1) + "\n");
  std::ofstream(path("radar_scans.csv"), std::ios::trunc) << scans;
  const msg::DatasetError e = readError();
  EXPECT_EQ(e.file(), path("radar_scans.csv")) << e.what();
  EXPECT_EQ(e.line(), 2) << e.what();
  EXPECT_EQ(e.field(), "points") << e.what();
  EXPECT_HAS(std::string(e.what()), "more than the limit of 5000 a scan (kMaxRadarPointsPerScan");

  msg::DatasetWriter w((dir_ / "big").string(), msg::DatasetMetadata{}, urdf_);
  EXPECT_THROW(w.write(msg::RadarScan{0.1, std::vector<msg::RadarPoint>(msg::kMaxRadarPointsPerScan + 1)}),
               msg::DatasetError);
}

TEST_F(DatasetLimits, AMissingSensorFigureIsReportedAtItsMap) {
  const msg::DatasetMetadata meta = msg::readMetadata((dir_ / "d").string());
  auto error = [&](const std::string& key, bool positive) {
    try {
      msg::sensorFigure(meta, path("metadata.yaml"), key, "the test", positive);
    } catch (const msg::DatasetError& e) {
      return e;
    }
    return msg::DatasetError("(no error)", 0, "", "");
  };
  EXPECT_DOUBLE_EQ(msg::sensorFigure(meta, path("metadata.yaml"), "imu.gyro_noise_density", "the test"), 0.001);
  // imu.accel_noise_density is missing from the `imu:` map, which starts on the gyro figure's line.
  msg::DatasetError e = error("imu.accel_noise_density", false);
  EXPECT_EQ(e.line(), lineOf("metadata.yaml", "gyro_noise_density")) << e.what();
  EXPECT_EQ(e.field(), "sensors.imu.accel_noise_density") << e.what();
  EXPECT_HAS(std::string(e.what()), "missing: the test needs it");
  // No `wheel:` map at all: the `sensors:` map's line (its first entry, `imu:`).
  e = error("wheel.radius", false);
  EXPECT_EQ(e.line(), lineOf("metadata.yaml", "sensors:") + 1) << e.what();
  EXPECT_GT(e.line(), 0);
}

// ------------------------------------------------------------------------- places for other errors

TEST(ErrorPlaces, NoRestPeriodNamesTheImuFile) {
  msg::Dataset d;
  d.directory = "some/run";
  try {
    estimator::methodSetup(d);
    FAIL() << "no error for an empty IMU stream";
  } catch (const std::runtime_error& e) {
    EXPECT_STARTS(std::string(e.what()), "some/run/imu.csv: no rest period");
  }
}

// The line of the first line of `text` holding `needle` (1-based).
int lineIn(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return at == std::string::npos ? -1 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

int urdfErrorLine(const std::string& urdf, const std::string& name) {
  const test::ScratchDir dir("input_limits_urdf");
  const std::string path = (dir / name).string();
  std::ofstream(path) << urdf;
  try {
    estimator::LegKinematics kin(path);
  } catch (const msg::DatasetError& e) {
    EXPECT_EQ(e.file(), path);
    return e.line();
  }
  return -1;
}

TEST(ErrorPlaces, UrdfErrorsGiveTheLineOfTheLinkOrJoint) {
  const std::string urdf = test::slurp(coral::robotUrdfPath());
  ASSERT_FALSE(urdf.empty());
  // A knee renamed: the FL chain's error is at the FL_foot link.
  std::string renamed = urdf;
  renamed.replace(renamed.find("\"FL_knee\""), 9, "\"FL_kneeX\"");
  EXPECT_EQ(urdfErrorLine(renamed, "renamed.urdf"), lineIn(renamed, "<link name=\"FL_foot\""));
  // A joint axis of zero length: at that joint.
  std::string zero_axis = urdf;
  const auto joint = zero_axis.find("<joint name=\"HR_knee\"");
  ASSERT_NE(joint, std::string::npos);
  const auto axis = zero_axis.find("xyz=", zero_axis.find("<axis", joint)) + 5;
  zero_axis.replace(axis, zero_axis.find('"', axis) - axis, "0 0 0");
  EXPECT_EQ(urdfErrorLine(zero_axis, "zero_axis.urdf"), lineIn(zero_axis, "<joint name=\"HR_knee\""));
  // Broken XML: the line the XML parser stopped at.
  EXPECT_EQ(urdfErrorLine("<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n", "xml.urdf"),
            4);
}

}  // namespace
}  // namespace coral
