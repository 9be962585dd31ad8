#pragma once
// The files of a run folder besides the dataset (messages/dataset): their names, their columns, their
// writers and their readers, in this one place. The simulator (sim/ground_truth, sim/scene_log) and the
// sensors (sensors/sensor_suite) write them through here; render/ and experiments/ read them through here.
//   ground_truth.tum   t tx ty tz qx qy qz qw   the trunk's pose in the world at every physics step (TUM;
//                                              the dataset's ground-truth stream, read by readTum)
//   ground_truth.csv   t,vx,vy,vz,vbx,vby,vbz,wbx,wby,wbz   the trunk's world velocity, body-frame velocity
//                                              and body-frame angular rate at every physics step
//   feet.csv           t, per foot N of kLegNames: N_px,N_py,N_pz (world position of the foot centre),
//                      N_vx,N_vy,N_vz (its world velocity), N_fx,N_fy,N_fz (the world contact force the
//                      ground exerts on it, zero in the air)
//   radar_truth.csv    one row per radar point, in radar.csv's order: what it really was (RadarPointSource),
//                      its true geometry, and the radar's true velocity in its own frame
//   actors.csv         t, then per mocap body (the actors, "actor_N") N_x,N_y,N_z (m) and N_qw,N_qx,N_qy,N_qz
//   world.mjb          the compiled world as simulated (sim/scene_log); world.xml, its MJCF (experiments/record_run)
//   summary.json       the walk's summary (sim::writeSummary)
// Numbers are written in shortest round-trip form (std::to_chars), so the files hold the simulation's bits.
// Writers throw DatasetError when a file cannot be opened; readers throw DatasetError naming the file,
// line and field on the first problem.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "messages/dataset.hpp"
#include "messages/messages.hpp"

namespace coral::msg {

// The file names inside a run folder (the dataset's own are in StreamFiles; ground_truth.tum is
// kGroundTruthFile there).
namespace run_file {
inline constexpr const char* kTrunkTwist = "ground_truth.csv";
inline constexpr const char* kFeet = "feet.csv";
inline constexpr const char* kRadarTruth = "radar_truth.csv";
inline constexpr const char* kActors = "actors.csv";
inline constexpr const char* kWorldModel = "world.mjb";
inline constexpr const char* kWorldXml = "world.xml";
inline constexpr const char* kSummary = "summary.json";
}  // namespace run_file

// directory + "/" + name (one '/' whether or not the directory ends with one).
std::string runFilePath(const std::string& directory, const char* name);

// One text file of a run folder written number by number through a large buffer (these files grow by a
// row at every physics step).
class RunFileWriter {
 public:
  // Opens `path` (replacing it) and writes `header` and a line break.
  RunFileWriter(std::string path, const std::string& header, std::size_t buffer_bytes);
  RunFileWriter(const RunFileWriter&) = delete;
  RunFileWriter& operator=(const RunFileWriter&) = delete;

  void number(double value, char separator);  // shortest round-trip form, then the separator
  void text(std::string_view text);
  void flush();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<char> buffer_;  // before `out_`, so that it outlives the stream whose destructor flushes into it
  std::ofstream out_;
};

// ---------------------------------------------------------------------------------- the ground truth

const std::vector<std::string>& trunkTwistColumns();  // ground_truth.csv
const std::vector<std::string>& feetColumns();        // feet.csv

// The trunk at one instant, as ground_truth.tum and ground_truth.csv hold it.
struct TrunkTruth {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();         // world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();              // velocity of the trunk origin, world frame
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();              // the same in the body frame
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();              // angular rate, body frame
};

// One foot at one instant (feet.csv), all in the world frame.
struct FootTruth {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // foot centre
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     // contact force of the ground on the foot
};

// ground_truth.tum, ground_truth.csv and feet.csv of a run folder (which must exist).
class GroundTruthFiles {
 public:
  explicit GroundTruthFiles(const std::string& directory);
  void write(const TrunkTruth& trunk);  // one row of ground_truth.tum and of ground_truth.csv
  void write(double t, const std::array<FootTruth, kLegs>& feet);  // one row of feet.csv
  void flush();

 private:
  RunFileWriter tum_, twist_, feet_;
};

// One row of feet.csv.
struct FeetTruth {
  double t = 0.0;
  std::array<FootTruth, kLegs> feet;
};

// Reads feet.csv: every field finite, time strictly increasing.
std::vector<FeetTruth> readFeet(const std::string& path);

// One row of ground_truth.csv (orientation and position stay in ground_truth.tum).
struct TrunkTwist {
  double t = 0.0;
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
};

// Reads ground_truth.csv: every field finite, time strictly increasing, at least two rows (its readers
// interpolate it).
std::vector<TrunkTwist> readTrunkTwist(const std::string& path);

// -------------------------------------------------------------------------------- the radar's truth

// What produced a radar point (radar_truth.csv `source`; never in the radar messages).
enum class RadarPointSource {
  StaticSurface,  // "static": terrain or surroundings (anything that does not move)
  MovingActor,    // "actor": a geom of an actor (car, bus, pedestrian), which may be standing still then
  Clutter,        // "clutter": near-range clutter
  FalseAlarm,     // "false_alarm": noise over the CFAR threshold
  Multipath,      // "multipath": a ground-bounce image of a target (its truth geometry is the image's)
};
const char* toString(RadarPointSource source);

// One row of radar_truth.csv: what a radar point really was.
struct RadarTruthPoint {
  RadarPointSource source = RadarPointSource::StaticSurface;
  bool elevation_outlier = false;  // its elevation came from the outlier model
  // True geometry in the radar frame (range m, azimuth and elevation rad) and radial velocity (m/s, +
  // moving away, not wrapped; NaN for a false alarm, which has no target).
  double range = 0.0, azimuth = 0.0, elevation = 0.0, radial_velocity = 0.0;
  int actor = -1;  // index of the actor whose geom was hit, or -1
};

// The truth of one scan: its points in radar.csv's order, and the radar's true velocity in its frame.
struct RadarTruthScan {
  Eigen::Vector3d v_R = Eigen::Vector3d::Zero();  // read back as zero for a scan without points (no row has it)
  std::vector<RadarTruthPoint> points;
};

const std::vector<std::string>& radarTruthColumns();

class RadarTruthWriter {
 public:
  explicit RadarTruthWriter(const std::string& directory);
  // The rows of scan number `scan` (radar_scans.csv's) at time t.
  void write(std::uint64_t scan, double t, const RadarTruthScan& truth);
  void flush();

 private:
  RunFileWriter file_;
  std::string row_;             // one scan's rows, reused
  std::string prefix_, suffix_;  // what each of its rows starts and ends with
};

// Reads radar_truth.csv against the dataset's scans: every scan gets exactly as many rows as it has points.
std::vector<RadarTruthScan> readRadarTruth(const std::string& path, const std::vector<RadarScan>& scans);

// ------------------------------------------------------------------------------------------ actors

// The mocap bodies' world poses over time (actors.csv): row k holds, per body, x y z qw qx qy qz.
struct ActorTrack {
  std::vector<std::string> bodies;  // MuJoCo body names ("actor_N")
  std::vector<double> t;
  std::vector<std::vector<double>> poses;  // poses[k].size() == 7 * bodies.size()
};

std::vector<std::string> actorColumns(const std::vector<std::string>& bodies);

class ActorPoseWriter {
 public:
  ActorPoseWriter(const std::string& directory, const std::vector<std::string>& bodies);
  // One row: per body its position (3 values of `positions`) and quaternion (w x y z, 4 of `quaternions`).
  void write(double t, const double* positions, const double* quaternions);
  void flush();

 private:
  std::size_t bodies_;
  RunFileWriter file_;
};

// Reads actors.csv: a header of t and seven columns per body, finite numbers, time strictly increasing.
ActorTrack readActors(const std::string& path);

}  // namespace coral::msg
