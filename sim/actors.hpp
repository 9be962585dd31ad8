#pragma once
// Moving actors (cars, buses, pedestrians): MuJoCo mocap bodies moved along scripted world polylines.
//
// Each scenario actor becomes a body "actor_N" (N = index in Scenario::actors) with mocap="true" and
// group-3 geoms that do not collide (contype = conaffinity = 0). Its path is the polyline through the
// world points Route::toWorld(s, offset, 0) of its path points (the ground point under the actor's
// centre, at the route's surface height at s). Motion, for t the simulation time:
//   t <= start                 parked at the first point, facing along the first path leg, v = 0
//   then                       moves at `speed` along the path (3-D arc length); pass k (k = 0, 1, ...)
//                              runs first -> last for even k and last -> first for odd k (ping-pong),
//                              or always first -> last when loop is set (a jump back between passes)
//   after 1 + repeat passes    parked where the last pass ended, v = 0 (repeat = -1: never ends)
// Yaw is the direction of travel (rad about world z); the velocity is the world linear velocity of every
// point of the body (actors translate only, so this is the velocity a radar sees for a Doppler shift).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "sim/scenario.hpp"

namespace coral::sim {

class Route;

// Outer dimensions of an actor type (m): length along x (forward), width along y, height along z.
struct ActorDimensions {
  double length = 0.0, width = 0.0, height = 0.0;
};
ActorDimensions actorDimensions(ActorType type);

// MJCF <geom/> elements of an actor type, in a frame whose origin is the ground point under the
// actor's centre (x forward, z up). Geom names are prefix + "_" + part. Used for moving actors and for
// parked cars alike.
std::string actorGeomsXml(ActorType type, const std::string& name_prefix, int group, int contype,
                          int conaffinity);

struct ActorState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, ground point under the centre (m)
  double yaw = 0.0;                                    // rad about world z, direction of travel
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // world linear velocity (m/s)
};

class Actors {
 public:
  Actors() = default;
  Actors(const Scenario& scenario, const Route& route);

  std::size_t size() const { return actors_.size(); }
  ActorType type(std::size_t i) const { return actors_.at(i).spec.type; }
  const ActorSpec& spec(std::size_t i) const { return actors_.at(i).spec; }
  const std::string& name(std::size_t i) const { return actors_.at(i).name; }  // "actor_N"
  const std::vector<Eigen::Vector3d>& path(std::size_t i) const { return actors_.at(i).points; }

  // <body mocap="true"> elements for the world body, placed at t = 0.
  std::string mjcf() const;
  // Looks up every actor's body and mocap index in a compiled model (throws std::runtime_error if missing).
  void bind(const mjModel* m);
  // Writes every actor's pose at time t into d->mocap_pos / d->mocap_quat (requires bind()).
  void update(double t, mjData* d) const;

  ActorState state(std::size_t i, double t) const;
  Eigen::Vector3d velocity(std::size_t i, double t) const { return state(i, t).velocity; }
  int bodyId(std::size_t i) const { return actors_.at(i).body; }    // -1 before bind()
  int mocapId(std::size_t i) const { return actors_.at(i).mocap; }  // -1 before bind()
  // Index of the actor that owns body `body_id` (e.g. m->geom_bodyid[geom] of a ray hit), or -1.
  int actorOfBody(int body_id) const;
  // Lays a new world path for actor i (a radar_occlusion bus, when its fault begins).
  void retarget(std::size_t i, const std::vector<Eigen::Vector3d>& points);

  static constexpr double kHiddenDepth = -50.0;  // m: where an occluder waits, out of every sensor's sight

 private:
  struct Actor {
    ActorSpec spec;
    std::string name;
    std::vector<Eigen::Vector3d> points;  // world polyline (consecutive duplicates removed)
    std::vector<double> cumulative;       // arc length at each point
    double pass_length = 0.0;             // m
    int body = -1;
    int mocap = -1;
  };
  static void setPoints(Actor& a, const std::vector<Eigen::Vector3d>& points);
  std::vector<Actor> actors_;
};

}  // namespace coral::sim
