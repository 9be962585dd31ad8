#pragma once
// The step loop of `coral sim`: physics, the gait controller following the route, the actors, the faults
// that act on the world (an occluding bus, from the world's FaultSchedule), the ground truth, and the watch
// for falls. Sensors read the loop through an observer called after every step.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/gait_controller.hpp"
#include "sim/ground_truth.hpp"
#include "sim/route_follower.hpp"
#include "sim/shank_contact_log.hpp"
#include "sim/terrain_probe.hpp"
#include "sim/world.hpp"

namespace coral::sim {

struct FallCheckOptions {
  double min_trunk_height = 0.25;  // m, trunk centre over the route surface
  double max_tilt = 1.0;           // rad between the trunk's z axis and world z beyond the surface slope
};

// What ended a run early (checkFall's tests, in its order).
enum class FallCause {
  Unstable,     // MuJoCo met a non-finite acceleration and reset the state
  BodyContact,  // a robot geom other than a foot or a shank touched something
  TrunkLow,     // the trunk under FallCheckOptions::min_trunk_height over the route surface
  TrunkTilted,  // the trunk tilted over beyond FallCheckOptions::max_tilt
};
const char* toString(FallCause cause);  // "unstable", "body_contact", "trunk_low", "trunk_tilted"

// Why and where a run fell: the cause, and the detail text that summary.json writes as fall.reason.
struct Fall {
  double time = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double s = 0.0;      // route arc length reached
  std::string reason;  // the detail, e.g. "FL_thigh touched step_3", "trunk 0.21 m over the route surface"
  FallCause cause = FallCause::BodyContact;
};

// The one line every report gives a fall: "fell at t = 2.10 s, s = 3.40 m: trunk tilted over" (from a
// Fall, or from summary.json's fall.time_s, fall.s_m and fall.reason).
std::string describeFall(double time, double s, const std::string& reason);
std::string describeFall(const Fall& fall);

struct RunSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  double duration = 0.0;          // simulated time (s)
  double timestep = 0.0;          // physics step (s)
  double route_length = 0.0;      // m
  double progress = 0.0;          // route arc length reached (m)
  double distance_walked = 0.0;   // m, 3-D path length of the trunk
  double elevation_gain = 0.0;    // m, summed climbs of the trunk's height over the surface-following path
  double elevation_range = 0.0;   // m, highest minus lowest trunk height
  double mean_speed = 0.0;        // m/s, horizontal, over the walking time
  double end_distance = 0.0;      // m, trunk to the route's end at the last instant (horizontal)
  bool completed = false;         // reached the end of the route
  std::optional<Fall> fall;
  // Tracking of the controller, over walking time (commanded speed > 0.1 m/s).
  double speed_rmse = 0.0;        // m/s, horizontal speed against the commanded speed
  double heading_rmse = 0.0;      // rad, trunk heading against the route heading
  double lateral_rmse = 0.0;      // m, trunk off the centre line
  double lateral_max = 0.0;       // m
  long shank_contact_steps = 0;   // physics steps with a shank touching anything (grazing a step nose)
  std::vector<ShankContact> shank_contacts;  // where: each episode of a shank touching, in time order
  long steps = 0;
  // The share of the physics steps with a shank touching (NaN for a run of no steps).
  double shankContactShare() const { return static_cast<double>(shank_contact_steps) / steps; }
  // m/s, the fastest a stance foot (normal force over the contact detector's 20 N release threshold) slid
  // over the ground at its contact point (sim/foot_contacts' footSlipSpeeds), over the run.
  double stance_slip_max = 0.0;
  long unclear_footholds = 0;     // touchdowns whose tread had no spot clear of its edges (gait controller)
  // MuJoCo's warnings, each with the simulated time ("t = 1.234 s: MuJoCo: ..."), then what the run could
  // not do as the scenario asked, e.g. a fault window that began after the run had ended (the route was
  // done or --duration cut it short): listed in the metadata, yet it never happened; then a terrain walked
  // but not cleanly (shank contacts over clean_shank_share, footholds that found no clear spot).
  std::vector<std::string> warnings;
};

// The instant a step began, as the observer sees it after mj_step: the kinematics, contacts and contact
// forces in mjData are of this instant, while mjData's qpos, qvel and time have moved one step on.
struct StepStart {
  double time = 0.0;
  std::vector<mjtNum> qpos, qvel;
};

struct SimulationOptions {
  GaitOptions gait;
  RouteFollowerOptions follower;
  FallCheckOptions fall;
  double extra_time = 1.0;  // s to keep simulating after the route is done (the robot stands)
  // Share of the physics steps with a shank touching anything above which the run warns that it walked the
  // terrain, but not cleanly: issue 13's target for every terrain the robot is rated for. Beyond it the
  // legs carry load on more than their feet, which the leg odometry's contact model does not have.
  double clean_shank_share = 0.001;
};

class Simulation {
 public:
  Simulation(World& world, SimulationOptions options = {});

  // Runs until the route is done (plus extra_time), a fall, or `duration` of simulated time. Writes the
  // ground truth into `out_dir` when given. `progress(t)` is called about once per simulated second.
  // `observer(data, start)` runs after every step (sensors); it may read mjData, never change the state.
  // Throws coral::Interrupted at the next step once SIGINT or SIGTERM came (common/interrupt).
  using Observer = std::function<void(mjData*, const StepStart&)>;
  RunSummary run(double duration, const std::string& out_dir = "",
                 const std::function<void(const Simulation&)>& progress = {}, const Observer& observer = {});

  // One physics step with the controller (for benchmarks and sensors). Returns false once fallen.
  bool step();

  const World& world() const { return world_; }
  const RouteFollower& follower() const { return follower_; }
  double time() const { return world_.data()->time; }

 private:
  std::optional<Fall> checkFall() const;
  void layOccluders(const Eigen::Vector3d& p, double yaw);

  World& world_;
  SimulationOptions options_;
  GaitController controller_;
  RouteFollower follower_;
  TerrainProbe probe_;
  int trunk_body_ = -1;
  ShankContactLog shanks_;         // where the shanks touched
  std::vector<char> body_geom_;    // per geom: is a robot geom other than a foot or a shank
  std::array<int, 4> foot_geom_{};  // FL, FR, HL, HR
  std::optional<Fall> fall_;
  bool shank_touching_ = false;
  StepStart start_;
  std::size_t occluders_laid_ = 0;  // the schedule's occluders whose bus has been given its path
};

// Writes summary.json (msg::run_file::kSummary in a run folder) at `path`.
void writeSummary(const RunSummary& summary, const std::string& path);

}  // namespace coral::sim
