#include "sim/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/interrupt.hpp"
#include "common/so3.hpp"
#include "sim/foot_contacts.hpp"
#include "sim/mujoco_messages.hpp"
#include "sim/scene_log.hpp"

namespace coral::sim {
namespace {

double yawOf(const mjtNum* q) {  // MuJoCo's w x y z
  return coral::yawOf(Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix());
}

// A terrain walked, but not as the robot is rated to walk it: the user hears it, not only summary.json.
std::vector<std::string> gaitWarnings(const RunSummary& s, double clean_shank_share) {
  std::vector<std::string> out;
  char text[240];
  const double shank_share = s.shankContactShare();
  if (shank_share > clean_shank_share) {  // false for a run of no steps (NaN)
    std::snprintf(text, sizeof(text),
                  "a shank touched the terrain in %.2f %% of the steps (over the %.1f %% of a clean walk): the "
                  "terrain is beyond what the gait walks cleanly (README: Terrain the robot walks)",
                  100.0 * shank_share, 100.0 * clean_shank_share);
    out.emplace_back(text);
    if (const std::optional<ShankContact> longest = longestShankContact(s.shank_contacts))
      out.back() += "; " + std::to_string(s.shank_contacts.size()) +
                    (s.shank_contacts.size() == 1 ? " episode: " : " episodes, the longest ") + describe(*longest);
  }
  if (s.unclear_footholds > 0) {
    std::snprintf(text, sizeof(text),
                  "%ld touchdowns found no foothold clear of the step edges: treads too short for the gait's margins",
                  s.unclear_footholds);
    out.emplace_back(text);
  }
  return out;
}

}  // namespace

const char* toString(FallCause cause) {
  switch (cause) {
    case FallCause::Unstable: return "unstable";
    case FallCause::BodyContact: return "body_contact";
    case FallCause::TrunkLow: return "trunk_low";
    case FallCause::TrunkTilted: return "trunk_tilted";
  }
  return "?";
}

std::string describeFall(double time, double s, const std::string& reason) {
  char text[64];
  std::snprintf(text, sizeof(text), "fell at t = %.2f s, s = %.2f m: ", time, s);
  return text + reason;
}

std::string describeFall(const Fall& fall) { return describeFall(fall.time, fall.s, fall.reason); }

Simulation::Simulation(World& world, SimulationOptions options)
    : world_(world),
      options_(options),
      controller_(world.model(), options.gait),
      follower_(world.route(), options.follower),
      probe_(world.model(), world.data()),
      trunk_body_(mj_name2id(world.model(), mjOBJ_BODY, "trunk")),
      shanks_(world.model(), trunk_body_) {
  const mjModel* m = world.model();
  body_geom_.assign(m->ngeom, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_rootid[m->geom_bodyid[g]] != trunk_body_) continue;  // not part of the robot
    if (shanks_.isShank(g)) continue;
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (!std::string_view(name ? name : "").ends_with("_foot")) body_geom_[g] = 1;
  }
  constexpr std::array<const char*, 4> kFeet = {"FL_foot", "FR_foot", "HL_foot", "HR_foot"};
  for (int f = 0; f < 4; ++f) foot_geom_[f] = mj_name2id(m, mjOBJ_GEOM, kFeet[f]);
}

// A radar_occlusion fault begins: its bus drives across the robot's way, 15 m from one side to the other,
// on a line `distance` ahead of where the robot will be in the middle of the window (it walks on).
void Simulation::layOccluders(const Eigen::Vector3d& p, double yaw) {
  const std::vector<OccluderEntry>& occluders = world_.faults().occluders();
  for (; occluders_laid_ < occluders.size() && world_.data()->time >= occluders[occluders_laid_].span.start;
       ++occluders_laid_) {
    const OccluderEntry& f = occluders[occluders_laid_];
    const Eigen::Vector3d ahead(std::cos(yaw), std::sin(yaw), 0.0), left(-std::sin(yaw), std::cos(yaw), 0.0);
    const Route& route = world_.route();
    const double lead = f.distance + route.at(follower_.progress()).speed * 0.5 * (f.span.end - f.span.start);
    const Eigen::Vector2d crossing(p.x() + lead * ahead.x(), p.y() + lead * ahead.y());
    // The bus stands on the route surface where it crosses, not at the robot's height: on a ramp those
    // differ by the grade times the lead (it stood 1.3 m under the surface on a 16-degree slope).
    const double s_cross = route.project(crossing, follower_.progress() + lead, lead + 3.0).s;
    const Eigen::Vector3d centre(crossing.x(), crossing.y(), route.at(s_cross).position.z());
    world_.actors().retarget(f.actor, {centre - 15.0 * left, centre + 15.0 * left});
  }
}

bool Simulation::step() {
  const mjModel* m = world_.model();
  mjData* d = world_.data();
  start_.time = d->time;
  start_.qpos.assign(d->qpos, d->qpos + m->nq);
  start_.qvel.assign(d->qvel, d->qvel + m->nv);
  const Eigen::Vector3d trunk_now(d->qpos[0], d->qpos[1], d->qpos[2]);
  layOccluders(trunk_now, yawOf(d->qpos + 3));
  world_.actors().update(d->time, d);
  mj_step1(m, d);
  const Eigen::Vector3d p(d->xpos + 3 * trunk_body_);
  const GaitCommand command = follower_.command(d->time, m->opt.timestep, p, yawOf(d->xquat + 4 * trunk_body_), probe_);
  controller_.compute(d, command, probe_, d->ctrl);
  mj_step2(m, d);
  shank_touching_ = shanks_.record(m, d, start_.time, follower_.progress());
  if (!fall_) fall_ = checkFall();
  return !fall_;
}

std::optional<Fall> Simulation::checkFall() const {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  const Eigen::Vector3d p(d->xpos + 3 * trunk_body_);
  const double t = d->time - m->opt.timestep;  // the kinematics are those of the step's start
  const double s = follower_.progress();
  auto fell = [&](FallCause cause, std::string reason) { return Fall{t, p, s, std::move(reason), cause}; };
  // MuJoCo resets the state after a non-finite acceleration and counts it; walking on would be a new run.
  if (d->warning[mjWARN_BADQACC].number > 0)
    return fell(FallCause::Unstable, "the simulation went unstable (non-finite acceleration)");
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int g = body_geom_[c.geom1] ? c.geom1 : body_geom_[c.geom2] ? c.geom2 : -1;
    if (g < 0) continue;
    const int other = g == c.geom1 ? c.geom2 : c.geom1;
    const char* a = mj_id2name(m, mjOBJ_GEOM, g);
    const char* b = mj_id2name(m, mjOBJ_GEOM, other);
    return fell(FallCause::BodyContact, std::string(a ? a : "robot") + " touched " + (b ? b : "the world"));
  }
  const double surface = world_.route().at(s).position.z();
  if (p.z() - surface < options_.fall.min_trunk_height) {
    char text[96];
    std::snprintf(text, sizeof(text), "trunk %.2f m over the route surface", p.z() - surface);
    return fell(FallCause::TrunkLow, text);
  }
  const double up_z = d->xmat[9 * trunk_body_ + 8];  // world z component of the trunk's z axis
  const double grade = std::abs(world_.route().at(s).grade);
  if (std::acos(std::clamp(up_z, -1.0, 1.0)) > options_.fall.max_tilt + grade)
    return fell(FallCause::TrunkTilted, "trunk tilted over");
  return std::nullopt;
}

RunSummary Simulation::run(double duration, const std::string& out_dir,
                           const std::function<void(const Simulation&)>& progress, const Observer& observer) {
  const mjModel* m = world_.model();
  const mjData* d = world_.data();
  std::optional<GroundTruthWriter> truth;
  std::optional<SceneLog> scene;  // world.mjb and actors.csv, for `coral render`
  if (!out_dir.empty()) {
    truth.emplace(m, out_dir);
    scene.emplace(m, out_dir);
  }

  const MujocoWarningLog mujoco_warnings(d);
  RunSummary summary;
  summary.scenario = world_.scenario().name;
  summary.seed = world_.scenario().seed;
  summary.timestep = m->opt.timestep;
  summary.route_length = world_.route().length();
  double speed_sq = 0.0, heading_sq = 0.0, lateral_sq = 0.0, walking_time = 0.0, distance_xy = 0.0;
  double z_min = d->xpos[3 * trunk_body_ + 2], z_max = z_min;
  double surface_prev = world_.route().at(0.0).position.z();
  Eigen::Vector3d previous(d->xpos + 3 * trunk_body_);
  double finished_at = -1.0, next_progress = 1.0;

  const long max_steps = std::lround(duration / m->opt.timestep);  // count steps: time sums drift
  while (summary.steps < max_steps) {
    coral::throwIfInterrupted();  // unwinding closes the ground truth and scene files whole
    const bool alive = step();
    ++summary.steps;
    if (truth) truth->record(d);
    if (scene) scene->record(start_.time, d);
    if (observer) observer(world_.data(), start_);
    if (shank_touching_) ++summary.shank_contact_steps;
    constexpr double kStanceForce = 20.0;  // N, the contact detector's release threshold (sensors/)
    summary.stance_slip_max = std::max(summary.stance_slip_max, stanceSlipSpeed(m, d, foot_geom_, kStanceForce));
    const Eigen::Vector3d p(d->xpos + 3 * trunk_body_);
    summary.distance_walked += (p - previous).norm();
    distance_xy += (p - previous).head<2>().norm();
    previous = p;
    z_min = std::min(z_min, p.z()), z_max = std::max(z_max, p.z());
    const double surface = world_.route().at(follower_.progress()).position.z();
    summary.elevation_gain += std::max(0.0, surface - surface_prev);
    surface_prev = surface;
    if (follower_.commandedSpeed() > 0.1) {
      const double dt = m->opt.timestep;
      mjtNum v6[6];
      mj_objectVelocity(m, d, mjOBJ_BODY, trunk_body_, v6, 0);
      const double speed = std::hypot(v6[3], v6[4]);
      speed_sq += dt * std::pow(speed - follower_.commandedSpeed(), 2);
      heading_sq += dt * std::pow(follower_.headingError(), 2);
      lateral_sq += dt * std::pow(follower_.lateralError(), 2);
      summary.lateral_max = std::max(summary.lateral_max, std::abs(follower_.lateralError()));
      walking_time += dt;
    }
    if (!alive) break;
    if (follower_.finished() && finished_at < 0.0) finished_at = d->time;
    if (finished_at >= 0.0 && d->time - finished_at >= options_.extra_time) break;
    if (progress && d->time >= next_progress) {
      progress(*this);
      next_progress += 1.0;
    }
  }
  if (truth) truth->flush();
  if (scene) scene->flush();

  summary.duration = d->time;
  summary.progress = follower_.progress();
  summary.completed = follower_.finished() && !fall_;
  summary.fall = fall_;
  summary.elevation_range = z_max - z_min;
  summary.unclear_footholds = controller_.touchdownsWithoutClearSpot();
  summary.shank_contacts = shanks_.episodes();
  summary.mean_speed = finished_at > 0.0 ? distance_xy / std::max(1e-9, walking_time) : distance_xy / std::max(1e-9, d->time);
  const Eigen::Vector3d end = world_.route().at(world_.route().length()).position;
  summary.end_distance = (previous - end).head<2>().norm();
  summary.warnings = mujoco_warnings.warnings();
  for (std::string& w : world_.faults().notHappened(summary.duration)) summary.warnings.push_back(std::move(w));
  for (std::string& w : gaitWarnings(summary, options_.clean_shank_share)) summary.warnings.push_back(std::move(w));
  if (walking_time > 0.0) {
    summary.speed_rmse = std::sqrt(speed_sq / walking_time);
    summary.heading_rmse = std::sqrt(heading_sq / walking_time);
    summary.lateral_rmse = std::sqrt(lateral_sq / walking_time);
  }
  return summary;
}

void writeSummary(const RunSummary& s, const std::string& path) {
  // Rounded as before, so the file stays readable; nlohmann escapes the scenario name and the fall reason.
  auto rounded = [](double value, double decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(value * scale) / scale;
  };
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["seed"] = s.seed;
  j["duration_s"] = rounded(s.duration, 3);
  j["timestep_s"] = s.timestep;
  j["route_length_m"] = rounded(s.route_length, 3);
  j["progress_m"] = rounded(s.progress, 3);
  j["completed"] = s.completed;
  j["distance_walked_m"] = rounded(s.distance_walked, 3);
  j["elevation_gain_m"] = rounded(s.elevation_gain, 3);
  j["elevation_range_m"] = rounded(s.elevation_range, 3);
  j["mean_speed_mps"] = rounded(s.mean_speed, 4);
  j["end_distance_m"] = rounded(s.end_distance, 3);
  j["speed_rmse_mps"] = rounded(s.speed_rmse, 4);
  j["heading_rmse_deg"] = rounded(s.heading_rmse * 180.0 / M_PI, 3);
  j["lateral_rmse_m"] = rounded(s.lateral_rmse, 4);
  j["lateral_max_m"] = rounded(s.lateral_max, 4);
  j["shank_contact_steps"] = s.shank_contact_steps;
  if (!s.shank_contacts.empty()) {
    nlohmann::ordered_json episodes = nlohmann::ordered_json::array();
    for (const ShankContact& c : s.shank_contacts)
      episodes.push_back({{"shank", c.shank},
                          {"touched", c.touched},
                          {"x", rounded(c.point[0], 3)},
                          {"y", rounded(c.point[1], 3)},
                          {"z", rounded(c.point[2], 3)},
                          {"time_s", rounded(c.time, 3)},
                          {"duration_s", rounded(c.duration, 3)},
                          {"s_m", rounded(c.s, 3)},
                          {"steps", c.steps}});
    j["shank_contacts"] = episodes;
  }
  j["steps"] = s.steps;
  j["stance_slip_max_mps"] = rounded(s.stance_slip_max, 3);
  j["unclear_footholds"] = s.unclear_footholds;
  if (!s.warnings.empty()) j["warnings"] = s.warnings;
  j["fell"] = s.fall.has_value();
  if (s.fall) {
    j["fall"] = {{"time_s", rounded(s.fall->time, 3)},      {"x", rounded(s.fall->position.x(), 3)},
                 {"y", rounded(s.fall->position.y(), 3)},   {"z", rounded(s.fall->position.z(), 3)},
                 {"s_m", rounded(s.fall->s, 3)},            {"reason", s.fall->reason}};
  }
  writeFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace coral::sim
