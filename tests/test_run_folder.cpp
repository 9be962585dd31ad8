// The run folder's files besides the dataset (messages/run_folder): what the writers write reads back
// bit for bit through the readers of the same module, bad rows are named by file, line and field, and CSV
// fields with separators, quotes and line breaks survive appendCsvField and RowReader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "messages/csv.hpp"
#include "messages/run_folder.hpp"
#include "test_support.hpp"

namespace coral::msg {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(a)) == 0; }

std::string errorOf(const std::function<void()>& read) {
  try {
    read();
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFolder, GroundTruthTwistReadsBackBitForBit) {
  const test::ScratchDir dir("run_folder_twist");
  std::vector<TrunkTruth> written;
  {
    GroundTruthFiles files(dir.path().string());
    for (int k = 0; k < 3; ++k) {
      TrunkTruth s;
      s.t = 0.001 * k + 0.1;
      s.position = Eigen::Vector3d(1.0 / 3.0, -2e-300, k);
      s.orientation = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
      s.v_W = Eigen::Vector3d(0.1 * k, 1.0 / 7.0, -0.0);
      s.v_B = Eigen::Vector3d(2.0 / 3.0, 5e-17, 3.0);
      s.w_B = Eigen::Vector3d(-1.0, 0.25, 1e300);
      files.write(s);
      written.push_back(s);
    }
    std::array<FootTruth, kLegs> feet{};
    feet[3].force = Eigen::Vector3d(1, 2, 3);
    files.write(0.1, feet);
    files.flush();
  }
  const std::vector<TrunkTwist> read = readTrunkTwist((dir / run_file::kTrunkTwist).string());
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_TRUE(sameBits(read[i].t, written[i].t));
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(sameBits(read[i].v_W[k], written[i].v_W[k]));
      EXPECT_TRUE(sameBits(read[i].v_B[k], written[i].v_B[k]));
      EXPECT_TRUE(sameBits(read[i].w_B[k], written[i].w_B[k]));
    }
  }
  const std::vector<PoseStamped> tum = readTum((dir / kGroundTruthFile).string());
  ASSERT_EQ(tum.size(), 3u);
  EXPECT_TRUE(sameBits(tum[1].position.x(), 1.0 / 3.0));
  EXPECT_EQ(tum[1].orientation.coeffs(), written[1].orientation.coeffs());
  const std::string feet = test::slurp(dir / run_file::kFeet);
  EXPECT_EQ(feet.substr(0, feet.find(',')), "t");
  EXPECT_NE(feet.find("\n0.1,0,0,0,"), std::string::npos) << feet;
  EXPECT_NE(feet.find(",1,2,3\n"), std::string::npos) << feet;
}

TEST(RunFolder, GroundTruthTwistNamesABadField) {
  const test::ScratchDir dir("run_folder_bad_twist");
  const std::string path = (dir / run_file::kTrunkTwist).string();
  std::ofstream(path) << "t,vx,vy,vz,vbx,vby,vbz,wbx,wby,wbz\n0,0,0,0,0,0,0,0,0,0\n0.1,0,0,0,0,x,0,0,0,0\n";
  EXPECT_NE(errorOf([&] { readTrunkTwist(path); }).find("ground_truth.csv:3: field 'vby': not a number"),
            std::string::npos);
  std::ofstream(path) << "t,vx,vy,vz,vbx,vby,vbz,wbx,wby,wbz\n0,0,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0,0,0\n";
  EXPECT_NE(errorOf([&] { readTrunkTwist(path); }).find(":3: field 't': time not strictly increasing"),
            std::string::npos);
}

TEST(RunFolder, RadarTruthReadsBackAgainstTheScans) {
  const test::ScratchDir dir("run_folder_radar_truth");
  std::vector<RadarScan> scans(3);
  for (std::size_t s = 0; s < scans.size(); ++s) scans[s].t = 0.05 * static_cast<double>(s);
  scans[0].points.resize(2);
  scans[2].points.resize(1);
  RadarTruthScan a, b;
  a.v_R = Eigen::Vector3d(0.5, -1.0 / 3.0, 0.0);
  a.points = {{RadarPointSource::MovingActor, true, 3.5, 0.1, -0.2, 1.0 / 3.0, 2},
              {RadarPointSource::FalseAlarm, false, 1.0, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), -1}};
  b.v_R = Eigen::Vector3d(1, 2, 3);
  b.points = {{RadarPointSource::Multipath, false, 7.25, -0.5, -0.1, -2.0, -1}};
  {
    RadarTruthWriter writer(dir.path().string());
    writer.write(0, scans[0].t, a);
    writer.write(1, scans[1].t, RadarTruthScan{});
    writer.write(2, scans[2].t, b);
    writer.flush();
  }
  const std::string path = (dir / run_file::kRadarTruth).string();
  const std::vector<RadarTruthScan> read = readRadarTruth(path, scans);
  ASSERT_EQ(read.size(), 3u);
  ASSERT_EQ(read[0].points.size(), 2u);
  EXPECT_EQ(read[0].points[0].source, RadarPointSource::MovingActor);
  EXPECT_TRUE(read[0].points[0].elevation_outlier);
  EXPECT_EQ(read[0].points[0].actor, 2);
  EXPECT_TRUE(sameBits(read[0].points[0].radial_velocity, 1.0 / 3.0));
  EXPECT_TRUE(std::isnan(read[0].points[1].radial_velocity));
  EXPECT_EQ(read[0].points[1].actor, -1);
  EXPECT_TRUE(sameBits(read[0].v_R.y(), -1.0 / 3.0));
  EXPECT_TRUE(read[1].points.empty());
  ASSERT_EQ(read[2].points.size(), 1u);
  EXPECT_EQ(read[2].points[0].source, RadarPointSource::Multipath);
  EXPECT_EQ(read[2].v_R, Eigen::Vector3d(1, 2, 3));

  scans[2].points.resize(2);  // the dataset says two points, the truth has one row
  EXPECT_NE(errorOf([&] { readRadarTruth(path, scans); }).find("scan 2 has 1 truth rows for 2 points"),
            std::string::npos);
  scans[2].points.resize(1);
  std::string text = test::slurp(path);
  text.replace(text.find("multipath"), 9, "ghost");
  std::ofstream(path) << text;
  EXPECT_NE(errorOf([&] { readRadarTruth(path, scans); }).find(":4: field 'source': expected static, actor"),
            std::string::npos);
}

TEST(RunFolder, ActorPosesReadBack) {
  const test::ScratchDir dir("run_folder_actors");
  const std::vector<std::string> bodies = {"actor_0", "actor_1"};
  {
    ActorPoseWriter writer(dir.path().string(), bodies);
    const double p0[6] = {1, 2, 3, 4, 5, 6}, q0[8] = {1, 0, 0, 0, 0.5, 0.5, 0.5, 0.5};
    const double p1[6] = {1.5, 2, 3, 4, 5, 6.25}, q1[8] = {1, 0, 0, 0, 0, 1, 0, 0};
    writer.write(0.0, p0, q0);
    writer.write(0.01, p1, q1);
    writer.flush();
  }
  const std::string path = (dir / run_file::kActors).string();
  const ActorTrack track = readActors(path);
  EXPECT_EQ(track.bodies, bodies);
  ASSERT_EQ(track.t.size(), 2u);
  ASSERT_EQ(track.poses[1].size(), 14u);
  EXPECT_EQ(track.poses[1][0], 1.5);   // actor_0 x
  EXPECT_EQ(track.poses[1][3], 1.0);   // actor_0 qw
  EXPECT_EQ(track.poses[1][9], 6.25);  // actor_1 z
  EXPECT_EQ(track.poses[1][11], 1.0);  // actor_1 qx
  EXPECT_EQ(actorColumns(bodies)[8], "actor_1_x");
  { std::ofstream(path, std::ios::app) << "0.005,1,2,3,4,5,6,1,0,0,0,1,0,0,0\n"; }
  EXPECT_NE(errorOf([&] { readActors(path); }).find("actors.csv:4: field 't': time going backwards"),
            std::string::npos);
}

// A CSV field that holds separators, quotes or line breaks is quoted by appendCsvField and read back whole.
TEST(CsvField, QuotedFieldsReadBackWhole) {
  const test::ScratchDir dir("csv_field");
  const std::vector<std::string> texts = {"plain", "a, b", "say \"hi\"", "two\nlines", "", "\"", "x,\r\ny"};
  std::string file = "n,text,after\n";
  for (std::size_t i = 0; i < texts.size(); ++i) {
    file += std::to_string(i) + ",";
    appendCsvField(file, texts[i]);
    file += ",end\n";
  }
  EXPECT_NE(file.find("\"a, b\""), std::string::npos);
  EXPECT_NE(file.find("\"say \"\"hi\"\"\""), std::string::npos);
  EXPECT_NE(file.find(",plain,"), std::string::npos);  // quoted only when it must be
  const std::string path = (dir / "fields.csv").string();
  std::ofstream(path, std::ios::binary) << file;
  RowReader rows(path, RowReader::Format::kCsv, {"n", "text", "after"});
  std::vector<int> lines;
  for (const std::string& expected : texts) {
    ASSERT_TRUE(rows.next());
    EXPECT_EQ(rows.text(1), expected);
    EXPECT_EQ(rows.text(2), "end");
    lines.push_back(rows.line());
  }
  EXPECT_FALSE(rows.next());
  EXPECT_EQ(lines[3], 5);  // where the row begins
  EXPECT_EQ(lines[4], 7);  // after the two lines of row 3

  // The error of the first row of a file that holds `row` under the same header.
  const auto firstRowError = [&](const std::string& row) {
    std::ofstream(path) << "n,text,after\n" << row;
    return errorOf([&] {
      RowReader r(path, RowReader::Format::kCsv, {"n", "text", "after"});
      r.next();
    });
  };
  EXPECT_NE(firstRowError("1,\"open,end\n").find("fields.csv:2: bad quoting: a quoted field is not closed"),
            std::string::npos);
  EXPECT_NE(firstRowError("1,\"a\"b,end\n").find("bad quoting: text after the closing quote of field 2"),
            std::string::npos);
}

}  // namespace
}  // namespace coral::msg
