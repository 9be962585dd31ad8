// The dataset on disk (messages/dataset.*): a synthetic run written with DatasetWriter reads back
// bit-identical; every class of broken file gives one DatasetError naming the file, the 1-based line and
// the field; no input, however mangled, crashes the reader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <utility>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "messages/csv.hpp"
#include "messages/dataset.hpp"
#include "tests/test_support.hpp"

namespace coral::msg {
namespace {

namespace fs = std::filesystem;

const std::string kBadDir = std::string(CORAL_TEST_DATA) + "/bad_datasets/";

// A fresh folder for one test, named after it.
test::ScratchDir scratchForTest() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  return test::ScratchDir("dataset_" + name);
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

std::string bits(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

#define EXPECT_BITS(a, b) EXPECT_TRUE(sameBits((a), (b))) << bits(a) << " vs " << bits(b)

std::string writeUrdf(const test::ScratchDir& dir) {
  const std::string path = (dir / "source_robot.urdf").string();
  writeText(path, "<?xml version=\"1.0\"?>\n<robot name=\"test_robot\">\n  <link name=\"trunk\"/>\n</robot>\n");
  return path;
}

DatasetMetadata sampleMetadata() {
  DatasetMetadata m;
  m.source = "coral sim";
  m.scenario = "null";  // a string YAML would otherwise read as null
  m.seed = std::numeric_limits<std::uint64_t>::max();
  m.mechanisms = "imu_errors,contact_detector";
  m.robot_urdf = "spot_like.urdf";
  m.radar_rate = 20.0;
  m.imu_rate = 100.0;
  m.joint_rate = 180.0;
  m.contact_rate = 1.0 / 3.0;
  m.T_BI.translation = Eigen::Vector3d(0.0, -0.0, 1e-300);
  m.T_BI.rotation = Eigen::Quaterniond::Identity();
  m.T_BR.translation = Eigen::Vector3d(0.56, 0.0, 0.05);
  m.T_BR.rotation = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  m.sensors = {{"radar.range_noise_std", 0.02},
               {"radar.max_range", 13.9},
               {"radar.cfar.threshold_db", 15.0},
               {"imu.gyro_noise_density", 5e-324},
               {"imu.accel_noise_density", -0.0},
               {"joints.position_noise_std", 1e-5}};
  m.faults = {{"radar_occlusion", 10.0, 12.5}, {"encoder dropout: FL_knee", 0.1, 0.1}};
  return m;
}

// A random double from random bits: every exponent, subnormals and signed zeros included.
double randomBits(std::mt19937_64& rng) {
  while (true) {
    const std::uint64_t u = rng();
    double v;
    std::memcpy(&v, &u, sizeof v);
    if (std::isfinite(v)) return v;
  }
}

struct Synthetic {
  std::vector<RadarScan> radar;
  std::vector<ImuSample> imu;
  std::vector<JointState> joints;
  std::vector<ContactState> contacts;
};

Synthetic synthetic(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> dt(1e-9, 0.02), uniform(-10.0, 10.0);
  const double extremes[] = {1e-300, -0.0, 0.0, 5e-324, -2.2250738585072014e-308,
                             std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(), 0.1,
                             1.0 / 3.0, -1e300};
  std::size_t e = 0;
  auto value = [&](int i) {
    switch (i % 3) {
      case 0: return uniform(rng);
      case 1: return randomBits(rng);
      default: return extremes[e++ % std::size(extremes)];
    }
  };
  // n messages from t0 on, strictly increasing by random steps: stamp, step, then fill(message, k). Returns the
  // time after the last.
  auto stamped = [&](auto& out, double t0, int n, auto fill) {
    double t = t0;
    for (int k = 0; k < n; ++k) {
      typename std::decay_t<decltype(out)>::value_type m;
      m.t = t;
      t += dt(rng);
      fill(m, k);
      out.push_back(m);
    }
    return t;
  };
  Synthetic s;
  const double radar_end = stamped(s.radar, -0.0, 12, [&](RadarScan& scan, int k) {  // -0 first
    const int n = k == 3 ? 0 : static_cast<int>(rng() % 6) + 1;  // scan 3 is empty
    for (int i = 0; i < n; ++i) {
      RadarPoint p;
      p.position = Eigen::Vector3d(value(i), value(i + 1), value(i + 2));
      p.doppler = value(i + k);
      p.intensity = value(i + 2 * k);
      scan.points.push_back(p);
    }
  });
  s.radar.push_back(RadarScan{radar_end + 1.0, {}});  // the last scan is empty too
  stamped(s.imu, 1e-300, 40, [&](ImuSample& m, int k) {
    for (int i = 0; i < 3; ++i) m.gyro[i] = value(k + i), m.accel[i] = value(k + i + 1);
  });
  stamped(s.joints, 0.0, 30, [&](JointState& j, int k) {
    for (int i = 0; i < kJoints; ++i) {
      j.valid[i] = !(k == 5 && i == 2) && !(k == 7);  // one dropped encoder, and a row with all dropped
      j.position[i] = j.valid[i] ? value(k + i) : std::numeric_limits<double>::quiet_NaN();
      j.velocity[i] = j.valid[i] ? value(k + i + 1) : std::numeric_limits<double>::quiet_NaN();
    }
  });
  stamped(s.contacts, 3.0, 30, [&](ContactState& c, int) {
    for (int l = 0; l < kLegs; ++l) c.contact[l] = (rng() & 1) != 0;
  });
  return s;
}

void writeDataset(const std::string& dir, const DatasetMetadata& meta, const std::string& urdf, const Synthetic& s) {
  DatasetWriter w(dir, meta, urdf);
  // Interleaved as a run writes them.
  const std::size_t n = std::max({s.radar.size(), s.imu.size(), s.joints.size(), s.contacts.size()});
  for (std::size_t i = 0; i < n; ++i) {
    if (i < s.imu.size()) w.write(s.imu[i]);
    if (i < s.joints.size()) w.write(s.joints[i]);
    if (i < s.contacts.size()) w.write(s.contacts[i]);
    if (i < s.radar.size()) w.write(s.radar[i]);
  }
}

void expectSameMetadata(const DatasetMetadata& a, const DatasetMetadata& b) {
  EXPECT_EQ(a.format_version, b.format_version);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.mechanisms, b.mechanisms);
  EXPECT_EQ(a.robot_urdf, b.robot_urdf);
  EXPECT_BITS(a.radar_rate, b.radar_rate);
  EXPECT_BITS(a.imu_rate, b.imu_rate);
  EXPECT_BITS(a.joint_rate, b.joint_rate);
  EXPECT_BITS(a.contact_rate, b.contact_rate);
  EXPECT_EQ(a.body_frame, b.body_frame);
  EXPECT_EQ(a.imu_frame, b.imu_frame);
  EXPECT_EQ(a.radar_frame, b.radar_frame);
  for (const auto& [x, y] : {std::pair{&a.T_BI, &b.T_BI}, std::pair{&a.T_BR, &b.T_BR}}) {
    for (int k = 0; k < 3; ++k) EXPECT_BITS(x->translation[k], y->translation[k]);
    for (int k = 0; k < 4; ++k) EXPECT_BITS(x->rotation.coeffs()[k], y->rotation.coeffs()[k]);
  }
  ASSERT_EQ(a.sensors.size(), b.sensors.size());
  for (std::size_t i = 0; i < a.sensors.size(); ++i) {
    EXPECT_EQ(a.sensors[i].first, b.sensors[i].first);
    EXPECT_BITS(a.sensors[i].second, b.sensors[i].second);
  }
  ASSERT_EQ(a.faults.size(), b.faults.size());
  for (std::size_t i = 0; i < a.faults.size(); ++i) {
    EXPECT_EQ(a.faults[i].type, b.faults[i].type);
    EXPECT_BITS(a.faults[i].start, b.faults[i].start);
    EXPECT_BITS(a.faults[i].end, b.faults[i].end);
  }
  EXPECT_EQ(a.streams.radar, b.streams.radar);
  EXPECT_EQ(a.streams.radar_scans, b.streams.radar_scans);
  EXPECT_EQ(a.streams.imu, b.streams.imu);
  EXPECT_EQ(a.streams.joints, b.streams.joints);
  EXPECT_EQ(a.streams.contacts, b.streams.contacts);
  EXPECT_EQ(a.streams.ground_truth, b.streams.ground_truth);
}

void expectSameStreams(const Dataset& d, const Synthetic& s) {
  ASSERT_EQ(d.radar.size(), s.radar.size());
  for (std::size_t k = 0; k < s.radar.size(); ++k) {
    EXPECT_BITS(d.radar[k].t, s.radar[k].t);
    ASSERT_EQ(d.radar[k].points.size(), s.radar[k].points.size()) << "scan " << k;
    for (std::size_t i = 0; i < s.radar[k].points.size(); ++i) {
      const RadarPoint &a = d.radar[k].points[i], &b = s.radar[k].points[i];
      for (int c = 0; c < 3; ++c) EXPECT_BITS(a.position[c], b.position[c]);
      EXPECT_BITS(a.doppler, b.doppler);
      EXPECT_BITS(a.intensity, b.intensity);
    }
  }
  ASSERT_EQ(d.imu.size(), s.imu.size());
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    EXPECT_BITS(d.imu[k].t, s.imu[k].t);
    for (int c = 0; c < 3; ++c) EXPECT_BITS(d.imu[k].gyro[c], s.imu[k].gyro[c]);
    for (int c = 0; c < 3; ++c) EXPECT_BITS(d.imu[k].accel[c], s.imu[k].accel[c]);
  }
  ASSERT_EQ(d.joints.size(), s.joints.size());
  for (std::size_t k = 0; k < s.joints.size(); ++k) {
    EXPECT_BITS(d.joints[k].t, s.joints[k].t);
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_EQ(d.joints[k].valid[j], s.joints[k].valid[j]) << "row " << k << " joint " << j;
      if (s.joints[k].valid[j]) {
        EXPECT_BITS(d.joints[k].position[j], s.joints[k].position[j]);
        EXPECT_BITS(d.joints[k].velocity[j], s.joints[k].velocity[j]);
      } else {
        EXPECT_TRUE(std::isnan(d.joints[k].position[j]));
        EXPECT_TRUE(std::isnan(d.joints[k].velocity[j]));
      }
    }
  }
  ASSERT_EQ(d.contacts.size(), s.contacts.size());
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    EXPECT_BITS(d.contacts[k].t, s.contacts[k].t);
    EXPECT_EQ(d.contacts[k].contact, s.contacts[k].contact);
  }
}

TEST(Dataset, RoundTripIsBitExact) {
  const test::ScratchDir tmp = scratchForTest();
  const std::string urdf = writeUrdf(tmp);
  const DatasetMetadata meta = sampleMetadata();
  const Synthetic s = synthetic(20240611);
  ASSERT_TRUE(s.radar[3].points.empty());
  const std::string dir = tmp / "run/dataset";  // parents are created
  writeDataset(dir, meta, urdf, s);

  const Dataset d = readDataset(dir);
  EXPECT_EQ(d.directory, dir);
  expectSameMetadata(d.meta, meta);
  expectSameStreams(d, s);
  EXPECT_TRUE(d.ground_truth.empty());  // the simulator writes it, not the dataset writer
  EXPECT_EQ(d.urdf_path, dir + "/spot_like.urdf");
  EXPECT_EQ(readText(d.urdf_path), readText(urdf));

  const DatasetMetadata m = readMetadata(dir);
  expectSameMetadata(m, meta);
}

TEST(Dataset, StreamsARecordingLacksAreAbsent) {
  // A converted radar rig's recording: no joints, no contacts, no ground truth.
  const test::ScratchDir tmp = scratchForTest();
  DatasetMetadata meta;
  meta.source = "coral import";
  meta.scenario = "radar_rig";
  meta.streams.joints.clear();
  meta.streams.contacts.clear();
  meta.streams.ground_truth.clear();
  {
    DatasetWriter w(tmp / "d", meta, writeUrdf(tmp));
    w.write(ImuSample{0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 0.0, 9.81)});
    w.write(RadarScan{0.0, {}});
    JointState j;
    j.valid.fill(true);
    EXPECT_THROW(w.write(j), DatasetError);
    EXPECT_THROW(w.write(ContactState{}), DatasetError);
  }
  EXPECT_FALSE(fs::exists(tmp / "d/joints.csv"));
  EXPECT_FALSE(fs::exists(tmp / "d/contacts.csv"));
  const std::string yaml = readText(tmp / "d/metadata.yaml");
  EXPECT_EQ(yaml.find("joints"), std::string::npos) << yaml;  // neither a stream nor a rate
  EXPECT_EQ(yaml.find("contacts"), std::string::npos) << yaml;
  const Dataset d = readDataset(tmp / "d");
  EXPECT_EQ(d.imu.size(), 1u);
  EXPECT_TRUE(d.joints.empty());
  EXPECT_TRUE(d.contacts.empty());
  EXPECT_TRUE(d.meta.streams.joints.empty());
  EXPECT_TRUE(d.meta.streams.ground_truth.empty());

  // A stream that is there needs its rate.
  std::string with_joints = yaml;
  with_joints.replace(with_joints.find("streams:"), 8, "streams:\n  joints: joints.csv");
  writeText(tmp / "d/metadata.yaml", with_joints);
  writeText(tmp / "d/joints.csv", "t\n");
  try {
    readMetadata(tmp / "d");
    ADD_FAILURE() << "no error for a joint stream without a rate";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.field(), "rates.joints") << e.what();
  }
}

TEST(Dataset, WritesTheDocumentedFiles) {
  const test::ScratchDir tmp = scratchForTest();
  DatasetMetadata meta;
  meta.source = "coral sim";
  meta.scenario = "flat_loop";
  meta.seed = 7;
  meta.sensors = {{"radar.range_noise_std", 0.02}};
  {
    DatasetWriter w(tmp / "d", meta, writeUrdf(tmp));
    RadarPoint p;
    p.position = Eigen::Vector3d(1.5, -0.25, 0.1);
    p.doppler = -0.83;
    p.intensity = 17.0;
    w.write(RadarScan{0.05, {p, p}});
    w.write(RadarScan{0.1, {}});
    w.write(ImuSample{0.01, Eigen::Vector3d(0.0, 0.0, 0.1), Eigen::Vector3d(0.0, 0.0, 9.81)});
    JointState j;
    j.t = 1.0 / 180.0;
    j.valid.fill(true);
    j.position.fill(0.5);
    j.velocity.fill(-0.0);
    j.valid[0] = false;
    j.position[0] = j.velocity[0] = std::nan("");
    w.write(j);
    w.write(ContactState{0.0, {true, false, false, true}});
  }
  EXPECT_EQ(readText(tmp / "d/radar.csv"),
            "scan,t,x,y,z,doppler,intensity\n0,0.05,1.5,-0.25,0.1,-0.83,17\n0,0.05,1.5,-0.25,0.1,-0.83,17\n");
  EXPECT_EQ(readText(tmp / "d/radar_scans.csv"), "scan,t,points\n0,0.05,2\n1,0.1,0\n");
  EXPECT_EQ(readText(tmp / "d/imu.csv"), "t,gx,gy,gz,ax,ay,az\n0.01,0,0,0.1,0,0,9.81\n");
  EXPECT_EQ(readText(tmp / "d/contacts.csv"), "t,FL,FR,HL,HR\n0,1,0,0,1\n");
  const std::string joints = readText(tmp / "d/joints.csv");
  EXPECT_EQ(joints.substr(0, joints.find('\n')),
            "t,FL_hip_x_pos,FL_hip_y_pos,FL_knee_pos,FR_hip_x_pos,FR_hip_y_pos,FR_knee_pos,HL_hip_x_pos,"
            "HL_hip_y_pos,HL_knee_pos,HR_hip_x_pos,HR_hip_y_pos,HR_knee_pos,FL_hip_x_vel,FL_hip_y_vel,"
            "FL_knee_vel,FR_hip_x_vel,FR_hip_y_vel,FR_knee_vel,HL_hip_x_vel,HL_hip_y_vel,HL_knee_vel,"
            "HR_hip_x_vel,HR_hip_y_vel,HR_knee_vel");
  EXPECT_EQ(joints.substr(joints.find('\n') + 1),
            "0.005555555555555556,nan,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,"
            "nan,-0,-0,-0,-0,-0,-0,-0,-0,-0,-0,-0\n");
  const std::string yaml = readText(tmp / "d/metadata.yaml");
  for (const char* key : {"format_version: 1", "source: coral sim", "scenario: flat_loop", "seed: 7",
                          "robot_urdf: robot.urdf", "rates:", "frames:", "body: trunk", "extrinsics:", "T_BI:",
                          "T_BR:", "translation: [0, 0, 0]", "rotation: [0, 0, 0, 1]", "sensors:", "radar:",
                          "range_noise_std: 0.02", "faults: []", "streams:", "imu: imu.csv",
                          "ground_truth: ground_truth.tum"})
    EXPECT_NE(yaml.find(key), std::string::npos) << key << " not in\n" << yaml;
  EXPECT_TRUE(fs::exists(tmp / "d/robot.urdf"));
}

TEST(Dataset, ReadsTheSimulatorsGroundTruth) {
  const test::ScratchDir tmp = scratchForTest();
  writeDataset(tmp / "d", sampleMetadata(), writeUrdf(tmp), synthetic(1));
  // As sim/ground_truth.cpp writes it: a comment header, then t tx ty tz qx qy qz qw.
  writeText(tmp / "d/ground_truth.tum",
            "# t tx ty tz qx qy qz qw\n0 0 0 0.55 0 0 0 1\n0.001 1e-300 -0 0.55 0.6 0 0 0.8\n"
            "0.002\t1\t2\t3\t0.5 0.5 0.5 -0.5\r\n\n");
  const Dataset d = readDataset(tmp / "d");
  ASSERT_EQ(d.ground_truth.size(), 3u);
  EXPECT_BITS(d.ground_truth[1].t, 0.001);
  EXPECT_BITS(d.ground_truth[1].position.x(), 1e-300);
  EXPECT_BITS(d.ground_truth[1].position.y(), -0.0);
  EXPECT_BITS(d.ground_truth[1].orientation.w(), 0.8);
  EXPECT_BITS(d.ground_truth[1].orientation.x(), 0.6);
  EXPECT_BITS(d.ground_truth[2].orientation.w(), -0.5);
  EXPECT_BITS(d.ground_truth[2].position.z(), 3.0);
}

TEST(Dataset, FlushKeepsWhatWasWrittenWhileTheWriterIsOpen) {
  const test::ScratchDir tmp = scratchForTest();
  const Synthetic s = synthetic(3);
  DatasetWriter w(tmp / "d", sampleMetadata(), writeUrdf(tmp));
  for (int i = 0; i < 5; ++i) w.write(s.imu[i]), w.write(s.radar[i]);
  w.flush();
  const Dataset d = readDataset(tmp / "d");
  EXPECT_EQ(d.imu.size(), 5u);
  EXPECT_EQ(d.radar.size(), 5u);
  EXPECT_EQ(w.scansWritten(), 5u);
}

TEST(Dataset, WriterRefusesWhatTheReaderWouldReject) {
  const test::ScratchDir tmp = scratchForTest();
  const std::string urdf = writeUrdf(tmp);
  DatasetWriter w(tmp / "d", sampleMetadata(), urdf);
  w.write(ImuSample{1.0, {}, {}});
  EXPECT_THROW(w.write(ImuSample{1.0, {}, {}}), DatasetError);  // repeated time
  EXPECT_THROW(w.write(ImuSample{0.5, {}, {}}), DatasetError);  // backwards
  EXPECT_THROW(w.write(ImuSample{2.0, Eigen::Vector3d(std::nan(""), 0, 0), {}}), DatasetError);
  EXPECT_THROW(w.write(ImuSample{std::numeric_limits<double>::infinity(), {}, {}}), DatasetError);
  RadarPoint bad;
  bad.doppler = std::numeric_limits<double>::infinity();
  EXPECT_THROW(w.write(RadarScan{0.0, {bad}}), DatasetError);
  JointState j;  // valid is all false by default, but the values are 0, not NaN: a forgotten valid flag
  try {
    w.write(j);
    ADD_FAILURE() << "no error";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.field(), "FL_hip_x_pos");
    EXPECT_NE(std::string(e.what()).find("marked invalid"), std::string::npos) << e.what();
  }
  j.valid.fill(true);
  j.velocity[4] = std::nan("");
  try {
    w.write(j);
    ADD_FAILURE() << "no error";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.field(), "FR_hip_y_vel");
  }
  w.write(ImuSample{2.0, {}, {}});  // still usable after a refused row
  w.flush();
  EXPECT_EQ(readDataset(tmp / "d").imu.size(), 2u);

  DatasetMetadata m = sampleMetadata();
  m.T_BR.rotation.coeffs() *= 2.0;
  EXPECT_THROW(DatasetWriter(tmp / "e", m, urdf), DatasetError);
  m = sampleMetadata();
  m.sensors.emplace_back("radar", 1.0);  // both a value and a prefix
  EXPECT_THROW(DatasetWriter(tmp / "e", m, urdf), DatasetError);
  m = sampleMetadata();
  m.robot_urdf = "../robot.urdf";
  EXPECT_THROW(DatasetWriter(tmp / "e", m, urdf), DatasetError);
  EXPECT_THROW(DatasetWriter(tmp / "e", sampleMetadata(), tmp / "no_such.urdf"), DatasetError);
  EXPECT_FALSE(fs::exists(tmp / "e/metadata.yaml"));
}

// ---------------------------------------------------------------------------------------------------
// Broken datasets: a small good one, then one change per case.
//
// The good dataset's rows (line 1 is each CSV's header):
//   radar_scans.csv  2: scan 0 t=0.05 (2 points)   3: scan 1 t=0.1 (0 points)   4: scan 2 t=0.15 (1 point)
//   radar.csv        2, 3: scan 0                  4: scan 2
//   imu.csv, joints.csv, contacts.csv: lines 2..4, t = 0.01, 0.02, 0.03
//   ground_truth.tum line 1 a comment, lines 2..4 t = 0, 0.001, 0.002

void writeGood(const std::string& dir, const std::string& urdf) {
  DatasetMetadata meta = sampleMetadata();
  meta.robot_urdf = "robot.urdf";
  DatasetWriter w(dir, meta, urdf);
  RadarPoint p;
  p.position = Eigen::Vector3d(2.0, 0.5, 0.1);
  p.doppler = -0.8;
  p.intensity = 12.0;
  w.write(RadarScan{0.05, {p, p}});
  w.write(RadarScan{0.1, {}});
  w.write(RadarScan{0.15, {p}});
  for (int k = 1; k <= 3; ++k) {
    const double t = 0.01 * k;
    w.write(ImuSample{t, Eigen::Vector3d(0.01, 0.02, 0.03), Eigen::Vector3d(0.1, 0.2, 9.81)});
    JointState j;
    j.t = t;
    j.valid.fill(true);
    j.position.fill(0.3);
    j.velocity.fill(0.1);
    w.write(j);
    w.write(ContactState{t, {true, true, false, false}});
  }
  w.flush();
  writeText(dir + "/ground_truth.tum", "# t tx ty tz qx qy qz qw\n0 0 0 0.55 0 0 0 1\n0.001 0 0 0.55 0 0 0 1\n"
                                       "0.002 0 0 0.55 0 0 0 1\n");
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

void writeLines(const std::string& path, const std::vector<std::string>& ls) {
  std::string text;
  for (const auto& l : ls) text += l + "\n";
  writeText(path, text);
}

// Replaces line `line` (1-based) of a file.
void setLine(const std::string& path, int line, const std::string& text) {
  auto ls = lines(readText(path));
  ls.at(line - 1) = text;
  writeLines(path, ls);
}

// Replaces field `column` (0-based) of CSV line `line` (1-based).
void setField(const std::string& path, int line, int column, const std::string& text) {
  auto ls = lines(readText(path));
  std::vector<std::string> fields;
  std::stringstream s(ls.at(line - 1));
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  fields.at(column) = text;
  std::string joined;
  for (std::size_t i = 0; i < fields.size(); ++i) joined += (i ? "," : "") + fields[i];
  ls.at(line - 1) = joined;
  writeLines(path, ls);
}

void replaceText(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = readText(path);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " not in " << path;
  text.replace(at, from.size(), to);
  writeText(path, text);
}

// Line of the first occurrence of `text` in a file (1-based).
int lineOf(const std::string& path, const std::string& text) {
  const auto ls = lines(readText(path));
  for (std::size_t i = 0; i < ls.size(); ++i)
    if (ls[i].find(text) != std::string::npos) return static_cast<int>(i) + 1;
  ADD_FAILURE() << text << " not in " << path;
  return -1;
}

struct BadCase {
  std::string name;
  std::function<void(const std::string& dir)> breakIt;
  std::string file;  // expected file, relative to the dataset folder ("" = the folder itself)
  int line;          // expected 1-based line (0 = none); -1: the line of `needle` in the broken file
  std::string field;
  std::string message;  // a part of what()
  std::string needle = "";
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

// A case that replaces `from` by `to` in metadata.yaml.
BadCase metadataEdit(std::string name, std::string from, std::string to, int line, std::string field,
                     std::string message, std::string needle = "") {
  return {std::move(name), [from, to](const std::string& d) { replaceText(d + "/metadata.yaml", from, to); },
          "metadata.yaml", line, std::move(field), std::move(message), std::move(needle)};
}

// Reading `dir` fails with one DatasetError, one line naming the file, the line (0: none) and the field
// first, then holding `message`.
void expectReadError(const std::string& dir, const std::string& file, int line, const std::string& field,
                     const std::string& message) {
  try {
    readDataset(dir);
    ADD_FAILURE() << "no error";
  } catch (const DatasetError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), file) << what;
    EXPECT_EQ(e.line(), line) << what;
    EXPECT_EQ(e.field(), field) << what;
    EXPECT_NE(what.find(message), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;  // one line
    std::string prefix = file + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
    if (!field.empty()) prefix += "field '" + field + "': ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what << "\nexpected prefix " << prefix;
  }
}

class BadDataset : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadDataset, OneClearError) {
  const BadCase& c = GetParam();
  const test::ScratchDir tmp = scratchForTest();
  const std::string dir = tmp / "d";
  writeGood(dir, writeUrdf(tmp));
  ASSERT_NO_THROW(readDataset(dir));
  c.breakIt(dir);
  const std::string file = c.file.empty() ? dir : dir + "/" + c.file;
  expectReadError(dir, file, c.line >= 0 ? c.line : lineOf(file, c.needle), c.field, c.message);
}

const std::string kUnsupported = "unsupported format_version 2 (this reader knows 1)";

INSTANTIATE_TEST_SUITE_P(
    Classes, BadDataset,
    ::testing::Values(
        // The folder and its files.
        BadCase{"MissingFolder", [](const std::string& d) { fs::remove_all(d); }, "", 0, "", "no such dataset folder"},
        BadCase{"FolderIsAFile", [](const std::string& d) { fs::remove_all(d), writeText(d, "x"); }, "", 0, "",
                "not a folder"},
        BadCase{"MissingMetadata", [](const std::string& d) { fs::remove(d + "/metadata.yaml"); }, "metadata.yaml",
                0, "", "missing file"},
        BadCase{"MissingImuFile", [](const std::string& d) { fs::remove(d + "/imu.csv"); }, "imu.csv", 0, "",
                "missing file"},
        BadCase{"MissingRadarScansFile", [](const std::string& d) { fs::remove(d + "/radar_scans.csv"); },
                "radar_scans.csv", 0, "", "missing file"},
        BadCase{"MissingUrdf", [](const std::string& d) { fs::remove(d + "/robot.urdf"); }, "robot.urdf", 0, "",
                "missing file"},
        BadCase{"StreamIsAFolder",
                [](const std::string& d) { fs::remove(d + "/contacts.csv"), fs::create_directory(d + "/contacts.csv"); },
                "contacts.csv", 0, "", "not a regular file"},
        // metadata.yaml.
        metadataEdit("MissingFormatVersion", "format_version: 1", "version: 1", 2, "format_version",
                     "missing (this reader knows format_version 1)"),
        metadataEdit("UnknownFormatVersion", "format_version: 1", "format_version: one", 2, "format_version",
                     "unknown format_version 'one' (this reader knows 1)"),
        metadataEdit("UnsupportedFormatVersion", "format_version: 1", "format_version: 2", 2, "format_version",
                     kUnsupported),
        metadataEdit("MetadataSyntax", "rates:", "rates: [1, 2", -1, "", "YAML syntax", "radar: 20"),  // noticed there
        metadataEdit("MetadataMissingKey", "  imu: 100\n", "", -1, "rates.imu", "missing", "radar: 20"),
        metadataEdit("MetadataUnknownKey", "frames:", "frame:", -1, "frame", "unknown key", "frame:"),
        metadataEdit("MetadataDuplicateKey", "  imu: 100\n", "  imu: 100\n  imu: 200\n", -1, "rates.imu",
                     "duplicate key", "imu: 200"),
        metadataEdit("MetadataNotANumber", "  imu: 100\n", "  imu: fast\n", -1, "rates.imu", "expected a number (got 'fast')",
                     "imu: fast"),
        metadataEdit("MetadataNegativeRate", "  imu: 100\n", "  imu: -100\n", -1, "rates.imu", "must be > 0",
                     "imu: -100"),
        metadataEdit("MetadataNanSensor", "max_range: 13.9", "max_range: nan", -1, "sensors.radar.max_range",
                     "must be a finite number (got 'nan')", "max_range: nan"),
        metadataEdit("MetadataNotUnitQuaternion", "rotation: [0, 0, 0, 1]", "rotation: [0, 0, 0, 2]", -1,
                     "extrinsics.T_BI.rotation", "not a unit quaternion", "rotation: [0, 0, 0, 2]"),
        metadataEdit("MetadataShortTranslation", "translation: [0, -0, 1e-300]", "translation: [0, 0]", -1,
                     "extrinsics.T_BI.translation", "expected [x, y, z]", "translation: [0, 0]"),
        metadataEdit("MetadataFaultEndsBeforeStart", "end: 12.5", "end: 9", -1, "faults[0].end",
                     "ends before it starts", "end: 9"),
        metadataEdit("MetadataNegativeSeed", "seed: 18446744073709551615", "seed: -1", -1, "seed",
                     "expected an unsigned integer of at most 64 bits (got '-1')", "seed: -1"),
        metadataEdit("MetadataStreamPath", "imu: imu.csv", "imu: ../imu.csv", -1, "streams.imu", "plain file name",
                     "imu: ../imu.csv"),
        BadCase{"MetadataEmpty", [](const std::string& d) { writeText(d + "/metadata.yaml", ""); }, "metadata.yaml", 1,
                "", "expected a map of keys"},
        // Headers and row shapes.
        BadCase{"BadHeader", [](const std::string& d) { setLine(d + "/imu.csv", 1, "t,gx,gy,gz,ax,ay,accel_z"); },
                "imu.csv", 1, "az", "bad header: column 7 is 'accel_z'"},
        BadCase{"HeaderMissingColumn",
                [](const std::string& d) { setLine(d + "/contacts.csv", 1, "t,FL,FR,HL"); }, "contacts.csv", 1, "HR",
                "bad header: column 5 missing"},
        BadCase{"HeaderExtraColumn",
                [](const std::string& d) { setLine(d + "/contacts.csv", 1, "t,FL,FR,HL,HR,extra"); }, "contacts.csv", 1,
                "", "bad header: 6 columns, expected 5"},
        BadCase{"EmptyStream", [](const std::string& d) { writeText(d + "/imu.csv", ""); }, "imu.csv", 1, "",
                "bad header: the file is empty"},
        BadCase{"TruncatedRow",
                [](const std::string& d) {
                  std::string text = readText(d + "/joints.csv");
                  writeText(d + "/joints.csv", text.substr(0, text.size() - 13));  // the file ends 3 fields early
                },
                "joints.csv", 4, "HR_hip_x_vel", "missing: truncated row (22 of 25 fields)"},
        BadCase{"TooManyFields", [](const std::string& d) { setLine(d + "/imu.csv", 3, "0.02,0,0,0,0,0,9.81,7"); },
                "imu.csv", 3, "", "too many fields (8, expected 7: field 8 is '7')"},
        // Numbers.
        BadCase{"NotANumber", [](const std::string& d) { setField(d + "/imu.csv", 3, 4, "abc"); }, "imu.csv", 3, "ax",
                "not a number ('abc')"},
        BadCase{"EmptyField", [](const std::string& d) { setField(d + "/imu.csv", 2, 2, ""); }, "imu.csv", 2, "gy",
                "empty, expected a number"},
        BadCase{"NanInImu", [](const std::string& d) { setField(d + "/imu.csv", 4, 6, "nan"); }, "imu.csv", 4, "az",
                "not finite ('nan')"},
        BadCase{"InfInRadar", [](const std::string& d) { setField(d + "/radar.csv", 3, 5, "-inf"); }, "radar.csv", 3,
                "doppler", "not finite ('-inf')"},
        BadCase{"OutOfRange", [](const std::string& d) { setField(d + "/radar.csv", 2, 2, "1e999"); }, "radar.csv", 2,
                "x", "out of range ('1e999')"},
        BadCase{"NanTime", [](const std::string& d) { setField(d + "/contacts.csv", 2, 0, "nan"); }, "contacts.csv", 2,
                "t", "not finite"},
        BadCase{"NanInOneJointColumnOnly",
                [](const std::string& d) { setField(d + "/joints.csv", 3, 3, "nan"); }, "joints.csv", 3, "FL_knee_pos",
                "nan while FL_knee_vel is a number"},
        BadCase{"ContactNotABit", [](const std::string& d) { setField(d + "/contacts.csv", 3, 2, "2"); }, "contacts.csv",
                3, "FR", "expected 0 or 1, got '2'"},
        // Time.
        BadCase{"ImuTimeBackwards", [](const std::string& d) { setField(d + "/imu.csv", 4, 0, "0.015"); }, "imu.csv", 4,
                "t", "time going backwards (t 0.015 after 0.02)"},
        BadCase{"ContactTimeRepeated", [](const std::string& d) { setField(d + "/contacts.csv", 3, 0, "0.01"); },
                "contacts.csv", 3, "t", "time not strictly increasing (t 0.01 repeats the previous row's)"},
        BadCase{"JointTimeBackwards", [](const std::string& d) { setField(d + "/joints.csv", 3, 0, "-1"); },
                "joints.csv", 3, "t", "time going backwards"},
        BadCase{"ScanTimeBackwards",
                [](const std::string& d) {
                  setField(d + "/radar_scans.csv", 4, 1, "0.07");
                  setField(d + "/radar.csv", 4, 1, "0.07");
                },
                "radar_scans.csv", 4, "t", "time going backwards (t 0.07 after 0.1)"},
        BadCase{"GroundTruthTimeBackwards",
                [](const std::string& d) { setLine(d + "/ground_truth.tum", 4, "0.0005 0 0 0.55 0 0 0 1"); },
                "ground_truth.tum", 4, "t", "time going backwards"},
        BadCase{"GroundTruthNotANumber",
                [](const std::string& d) { setLine(d + "/ground_truth.tum", 3, "0.001 0 0 x 0 0 0 1"); },
                "ground_truth.tum", 3, "tz", "not a number ('x')"},
        BadCase{"GroundTruthTruncated",
                [](const std::string& d) { setLine(d + "/ground_truth.tum", 3, "0.001 0 0 0.55 0 0"); },
                "ground_truth.tum", 3, "qz", "truncated row (6 of 8 fields)"},
        BadCase{"GroundTruthNotUnit",
                [](const std::string& d) { setLine(d + "/ground_truth.tum", 2, "0 0 0 0.55 0 0 0 0"); },
                "ground_truth.tum", 2, "qw", "not a unit quaternion"},
        // Radar scans and their points.
        BadCase{"PointOfNoScan", [](const std::string& d) { setField(d + "/radar.csv", 4, 0, "3"); }, "radar.csv", 4,
                "scan", "scan 3 has no row in radar_scans.csv (it lists 3 scans)"},
        BadCase{"PointTimeDiffers", [](const std::string& d) { setField(d + "/radar.csv", 3, 1, "0.050000001"); },
                "radar.csv", 3, "t", "point time 0.050000001 differs from its scan's t 0.05 (radar_scans.csv line 2)"},
        BadCase{"PointsOutOfOrder",
                [](const std::string& d) {
                  auto ls = lines(readText(d + "/radar.csv"));
                  std::swap(ls[1], ls[3]);
                  writeLines(d + "/radar.csv", ls);
                },
                "radar.csv", 3, "scan", "scan 0 after scan 2: points must come grouped by scan"},
        BadCase{"FewerPointsThanSaid", [](const std::string& d) { setField(d + "/radar_scans.csv", 4, 2, "2"); },
                "radar_scans.csv", 4, "points", "scan 2 says 2 points, radar.csv has 1"},
        BadCase{"MorePointsThanSaid", [](const std::string& d) { setField(d + "/radar_scans.csv", 2, 2, "1"); },
                "radar.csv", 3, "scan", "scan 0 has more points than the 1 that radar_scans.csv line 2 says"},
        BadCase{"PointsNotACount", [](const std::string& d) { setField(d + "/radar_scans.csv", 3, 2, "-1"); },
                "radar_scans.csv", 3, "points", "not a non-negative integer ('-1')"},
        BadCase{"ScanSkipped", [](const std::string& d) { setField(d + "/radar_scans.csv", 3, 0, "5"); },
                "radar_scans.csv", 3, "scan", "scan 5, expected 1 (scans are numbered 0, 1, 2, ... in order)"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; });

// Hand-made folders under tests/data/bad_datasets.
TEST(BadDatasetFolder, FormatVersion2) {
  const std::string dir = kBadDir + "format_version_2";
  expectReadError(dir, dir + "/metadata.yaml", 2, "format_version", kUnsupported);
}

TEST(BadDatasetFolder, NoMetadata) {
  const std::string dir = kBadDir + "no_metadata";
  expectReadError(dir, dir + "/metadata.yaml", 0, "", "missing file");
}

// A folder written by hand the way a converter of real data might write it (CRLF line ends, spaces
// after commas, '+' signs, no ground truth, other stream names): it reads, and the one mistake it holds
// is named.
TEST(BadDatasetFolder, HandWrittenConverterOutput) {
  const std::string dir = kBadDir + "converter_points_mismatch";
  expectReadError(dir, dir + "/scans.csv", 3, "points", "scan 1 says 2 points, points.csv has 1");
}

// No input crashes the reader: truncations and byte edits of every file give a Dataset or a DatasetError.
TEST(Dataset, MangledFilesNeverCrash) {
  const test::ScratchDir tmp = scratchForTest();
  const std::string good = tmp / "good", dir = tmp / "d";
  writeGood(good, writeUrdf(tmp));
  std::mt19937_64 rng(99);
  const char* files[] = {"metadata.yaml", "radar.csv", "radar_scans.csv", "imu.csv",
                         "joints.csv",    "contacts.csv", "ground_truth.tum"};
  const char garbage[] = {',', '\n', '\r', ' ', '#', '-', '+', '.', 'e', 'n', '0', '9', '\0', '\xff', ':', '[', '{',
                          '&', '*', '!', '\'', '"', '\t'};
  int errors = 0, reads = 0;
  fs::copy(good, dir);
  for (const char* name : files) {
    const std::string original = readText(good + "/" + name);
    for (int trial = 0; trial < 60; ++trial) {
      std::string text = original;
      const int kind = trial % 3;
      const std::size_t at = text.empty() ? 0 : rng() % text.size();
      if (kind == 0) {
        text.resize(at);
      } else if (kind == 1) {
        for (int k = 0; k < 3 && !text.empty(); ++k) text[rng() % text.size()] = garbage[rng() % sizeof garbage];
      } else {
        text.insert(at, 1, garbage[rng() % sizeof garbage]);
      }
      writeText(dir + "/" + name, text);
      try {
        readDataset(dir);
        ++reads;
      } catch (const DatasetError& e) {
        ++errors;
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << ": not a DatasetError: " << e.what();
      }
    }
    writeText(dir + "/" + name, original);
  }
  EXPECT_GT(errors, 0);
}

TEST(Dataset, NumberTextHelpers) {
  double v = 1.0;
  EXPECT_TRUE(parseDouble(" +1.5 ", v));
  EXPECT_EQ(v, 1.5);
  EXPECT_FALSE(parseDouble("+-1", v));
  EXPECT_FALSE(parseDouble("1.5x", v));
  EXPECT_FALSE(parseDouble("", v));
  EXPECT_FALSE(parseDouble("0x10", v));
  EXPECT_TRUE(parseDouble("5e-324", v));
  EXPECT_BITS(v, 5e-324);
  std::uint64_t u = 0;
  EXPECT_TRUE(parseUnsigned("18446744073709551615", u));
  EXPECT_FALSE(parseUnsigned("18446744073709551616", u));
  EXPECT_FALSE(parseUnsigned("1.0", u));
  EXPECT_FALSE(parseUnsigned("-1", u));
}

}  // namespace
}  // namespace coral::msg
