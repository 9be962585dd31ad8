#include "messages/run_folder.hpp"

#include <algorithm>
#include <charconv>

#include "messages/csv.hpp"

namespace coral::msg {
namespace {

// Ground-truth files get a row at every physics step: 1 MiB buffers keep the writes few.
constexpr std::size_t kTruthBuffer = 1 << 20;
constexpr std::size_t kActorBuffer = 1 << 18;
constexpr std::size_t kRadarTruthBuffer = 1 << 16;

std::string joined(const std::vector<std::string>& columns) {
  std::string h;
  for (std::size_t i = 0; i < columns.size(); ++i) h += (i ? "," : "") + columns[i];
  return h;
}

Eigen::Vector3d finite3(const RowReader& rows, std::size_t first) {
  return {rows.finite(first), rows.finite(first + 1), rows.finite(first + 2)};
}

RadarPointSource sourceOf(const RowReader& rows, std::size_t i) {
  const std::string_view text = rows.text(i);
  using S = RadarPointSource;
  for (const S s : {S::StaticSurface, S::MovingActor, S::Clutter, S::FalseAlarm, S::Multipath})
    if (text == toString(s)) return s;
  rows.fail(i, "expected static, actor, clutter, false_alarm or multipath");
}

}  // namespace

std::string runFilePath(const std::string& directory, const char* name) {
  if (directory.empty()) return name;
  return directory + (directory.back() == '/' ? "" : "/") + name;
}

RunFileWriter::RunFileWriter(std::string path, const std::string& header, std::size_t buffer_bytes)
    : path_(std::move(path)), buffer_(buffer_bytes) {
  out_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw DatasetError(path_, 0, "", "cannot write file");
  out_ << header << '\n';
}

void RunFileWriter::number(double value, char separator) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text) - 1, value);
  *result.ptr = separator;
  out_.write(text, result.ptr - text + 1);
}

void RunFileWriter::text(std::string_view text) { out_.write(text.data(), static_cast<std::streamsize>(text.size())); }

void RunFileWriter::flush() {
  out_.flush();
  if (!out_) throw DatasetError(path_, 0, "", "write failed");
}

// ---------------------------------------------------------------------------------- the ground truth

const std::vector<std::string>& trunkTwistColumns() {
  static const std::vector<std::string> c = {"t", "vx", "vy", "vz", "vbx", "vby", "vbz", "wbx", "wby", "wbz"};
  return c;
}

const std::vector<std::string>& feetColumns() {
  static const std::vector<std::string> c = [] {
    std::vector<std::string> v = {"t"};
    for (const char* n : kLegNames)
      for (const char* q : {"px", "py", "pz", "vx", "vy", "vz", "fx", "fy", "fz"})
        v.push_back(std::string(n) + "_" + q);
    return v;
  }();
  return c;
}

GroundTruthFiles::GroundTruthFiles(const std::string& directory)
    : tum_(runFilePath(directory, kGroundTruthFile), "# t tx ty tz qx qy qz qw", kTruthBuffer),
      twist_(runFilePath(directory, run_file::kTrunkTwist), joined(trunkTwistColumns()), kTruthBuffer),
      feet_(runFilePath(directory, run_file::kFeet), joined(feetColumns()), kTruthBuffer) {}

void GroundTruthFiles::write(const TrunkTruth& s) {
  tum_.number(s.t, ' ');
  for (int k = 0; k < 3; ++k) tum_.number(s.position[k], ' ');
  const Eigen::Quaterniond& q = s.orientation;
  tum_.number(q.x(), ' '), tum_.number(q.y(), ' '), tum_.number(q.z(), ' '), tum_.number(q.w(), '\n');
  twist_.number(s.t, ',');
  for (const Eigen::Vector3d* v : {&s.v_W, &s.v_B, &s.w_B})
    for (int k = 0; k < 3; ++k) twist_.number((*v)[k], v == &s.w_B && k == 2 ? '\n' : ',');
}

void GroundTruthFiles::write(double t, const std::array<FootTruth, kLegs>& feet) {
  feet_.number(t, ',');
  for (int f = 0; f < kLegs; ++f)
    for (const Eigen::Vector3d* v : {&feet[f].position, &feet[f].velocity, &feet[f].force})
      for (int k = 0; k < 3; ++k) feet_.number((*v)[k], f == kLegs - 1 && v == &feet[f].force && k == 2 ? '\n' : ',');
}

void GroundTruthFiles::flush() {
  tum_.flush();
  twist_.flush();
  feet_.flush();
}

std::vector<TrunkTwist> readTrunkTwist(const std::string& path) {
  std::vector<TrunkTwist> out = readTimedRows<TrunkTwist>(path, RowReader::Format::kCsv, trunkTwistColumns(),
                                                          [](const RowReader& rows, TrunkTwist& s) {
                                                            s.v_W = finite3(rows, 1);
                                                            s.v_B = finite3(rows, 4);
                                                            s.w_B = finite3(rows, 7);
                                                          });
  if (out.size() < 2) throw DatasetError(path, 0, "", "fewer than two ground-truth rows");
  return out;
}

std::vector<FeetTruth> readFeet(const std::string& path) {
  return readTimedRows<FeetTruth>(path, RowReader::Format::kCsv, feetColumns(), [](const RowReader& rows, FeetTruth& s) {
    for (std::size_t leg = 0; leg < kLegs; ++leg) {
      const std::size_t first = 1 + 9 * leg;
      s.feet[leg] = {finite3(rows, first), finite3(rows, first + 3), finite3(rows, first + 6)};
    }
  });
}

// -------------------------------------------------------------------------------- the radar's truth

const char* toString(RadarPointSource source) {
  switch (source) {
    case RadarPointSource::StaticSurface: return "static";
    case RadarPointSource::MovingActor: return "actor";
    case RadarPointSource::Clutter: return "clutter";
    case RadarPointSource::FalseAlarm: return "false_alarm";
    case RadarPointSource::Multipath: return "multipath";
  }
  return "?";
}

const std::vector<std::string>& radarTruthColumns() {
  static const std::vector<std::string> c = {"scan",      "t",         "source",          "elevation_outlier",
                                             "range",     "azimuth",   "elevation",       "radial_velocity",
                                             "actor",     "vx_R",      "vy_R",            "vz_R"};
  return c;
}

RadarTruthWriter::RadarTruthWriter(const std::string& directory)
    : file_(runFilePath(directory, run_file::kRadarTruth), joined(radarTruthColumns()), kRadarTruthBuffer) {}

void RadarTruthWriter::write(std::uint64_t scan, double t, const RadarTruthScan& truth) {
  // Every row of a scan starts with its scan and t and ends with the radar's velocity: formatted once.
  prefix_.clear();
  appendNumber(prefix_, scan);
  prefix_ += ',';
  appendNumber(prefix_, t);
  prefix_ += ',';
  suffix_.clear();
  for (const double v : {truth.v_R.x(), truth.v_R.y(), truth.v_R.z()}) {
    suffix_ += ',';
    appendNumber(suffix_, v);
  }
  suffix_ += '\n';
  row_.clear();
  for (const RadarTruthPoint& p : truth.points) {
    row_ += prefix_;
    row_ += toString(p.source);
    row_ += p.elevation_outlier ? ",1" : ",0";
    for (const double v : {p.range, p.azimuth, p.elevation, p.radial_velocity}) {
      row_ += ',';
      appendNumber(row_, v);
    }
    row_ += ',';
    row_ += std::to_string(p.actor);
    row_ += suffix_;
  }
  file_.text(row_);
}

void RadarTruthWriter::flush() { file_.flush(); }

std::vector<RadarTruthScan> readRadarTruth(const std::string& path, const std::vector<RadarScan>& scans) {
  RowReader rows(path, RowReader::Format::kCsv, radarTruthColumns());
  std::vector<RadarTruthScan> truth(scans.size());
  while (rows.next()) {
    const std::uint64_t scan = rows.count(0);
    if (scan >= truth.size()) rows.fail(0, "scan " + std::to_string(scan) + " is not in radar_scans.csv");
    if (truth[scan].points.size() >= scans[scan].points.size())
      rows.fail(0, "more truth rows than radar.csv has points in scan " + std::to_string(scan));
    if (rows.finite(1) != scans[scan].t) rows.fail(1, "differs from the scan's t in radar_scans.csv");
    RadarTruthPoint p;
    p.source = sourceOf(rows, 2);
    p.elevation_outlier = rows.flag(3);
    p.range = rows.finite(4);
    p.azimuth = rows.finite(5);
    p.elevation = rows.finite(6);
    p.radial_velocity = rows.finiteOrNan(7);
    const long long actor = rows.integer(8);
    if (actor < -1 || actor > 1000000) rows.fail(8, "expected -1 or an actor's index");
    p.actor = static_cast<int>(actor);
    truth[scan].v_R = finite3(rows, 9);
    truth[scan].points.push_back(p);
  }
  for (std::size_t s = 0; s < truth.size(); ++s)
    if (truth[s].points.size() != scans[s].points.size())
      throw DatasetError(path, 0, "scan",
                         "scan " + std::to_string(s) + " has " + std::to_string(truth[s].points.size()) +
                             " truth rows for " + std::to_string(scans[s].points.size()) + " points");
  return truth;
}

// ------------------------------------------------------------------------------------------ actors

std::vector<std::string> actorColumns(const std::vector<std::string>& bodies) {
  std::vector<std::string> c = {"t"};
  for (const std::string& b : bodies)
    for (const char* q : {"x", "y", "z", "qw", "qx", "qy", "qz"}) c.push_back(b + "_" + q);
  return c;
}

ActorPoseWriter::ActorPoseWriter(const std::string& directory, const std::vector<std::string>& bodies)
    : bodies_(bodies.size()),
      file_(runFilePath(directory, run_file::kActors), joined(actorColumns(bodies)), kActorBuffer) {}

void ActorPoseWriter::write(double t, const double* positions, const double* quaternions) {
  file_.number(t, bodies_ ? ',' : '\n');
  for (std::size_t i = 0; i < bodies_; ++i) {
    for (int k = 0; k < 3; ++k) file_.number(positions[3 * i + k], ',');
    for (int k = 0; k < 4; ++k) file_.number(quaternions[4 * i + k], i + 1 == bodies_ && k == 3 ? '\n' : ',');
  }
}

void ActorPoseWriter::flush() { file_.flush(); }

ActorTrack readActors(const std::string& path) {
  std::string header;
  {
    std::ifstream in(path);
    std::getline(in, header);
    if (!header.empty() && header.back() == '\r') header.pop_back();
  }
  std::vector<std::string> columns;
  for (std::size_t a = 0, b; a <= header.size(); a = b + 1) {
    b = std::min(header.find(',', a), header.size());
    columns.push_back(header.substr(a, b - a));
  }
  ActorTrack track;
  const bool shaped = !columns.empty() && columns[0] == "t" && (columns.size() - 1) % 7 == 0;
  for (std::size_t c = 1; shaped && c < columns.size(); c += 7) {
    const std::string& x = columns[c];
    if (x.size() <= 2 || x.compare(x.size() - 2, 2, "_x") != 0) break;
    const std::string body = x.substr(0, x.size() - 2);
    const std::vector<std::string> expected = actorColumns({body});
    for (int k = 0; k < 7; ++k)
      if (columns[c + k] != expected[1 + k])
        throw DatasetError(path, 1, columns[c + k], "expected '" + expected[1 + k] + "'");
    track.bodies.push_back(body);
  }
  if (!shaped || 7 * track.bodies.size() + 1 != columns.size())
    throw DatasetError(path, 1, "", "header must be t, then <body>_x,_y,_z,_qw,_qx,_qy,_qz per body");
  RowReader rows(path, RowReader::Format::kCsv, columns);
  while (rows.next()) {
    const double t = rows.finite(0);
    checkTimeOrder(rows, 0, t, !track.t.empty(), track.t.empty() ? 0.0 : track.t.back());
    track.t.push_back(t);
    std::vector<double> pose(columns.size() - 1);
    for (std::size_t i = 0; i < pose.size(); ++i) pose[i] = rows.finite(i + 1);
    track.poses.push_back(std::move(pose));
  }
  return track;
}

}  // namespace coral::msg
