#pragma once
// The MuJoCo world built from a scenario: the robot model, the terrain swept along the route, the
// surroundings, and the moving actors (mocap bodies), compiled into one mjModel at start-up.
// Geom groups are in sim/geom_groups.hpp (actors have no physical collision: contype = conaffinity = 0).
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/actors.hpp"
#include "sim/geom_groups.hpp"
#include "sim/route.hpp"
#include "sim/scenario.hpp"

namespace coral::sim {

class World {
 public:
  // Builds the MJCF from the scenario and the robot's MJCF file, compiles it, places the robot
  // standing at the route's start. Throws ScenarioError (with the scenario's file) on failure.
  World(const Scenario& scenario, const std::string& robot_mjcf_path);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  mjModel* model() const { return model_; }
  mjData* data() const { return data_; }
  const Route& route() const { return route_; }
  const Scenario& scenario() const { return scenario_; }
  Actors& actors() { return actors_; }
  const std::string& mjcf() const { return mjcf_; }  // the generated world, for inspection

 private:
  Scenario scenario_;
  Route route_;
  std::string mjcf_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  Actors actors_;
};

}  // namespace coral::sim
