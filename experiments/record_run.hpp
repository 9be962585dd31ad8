#pragma once
// Simulates a scenario and records everything a run folder holds: the generated world (world.xml), the
// dataset (sensors/), the simulator's ground truth and summary.json. `coral sim` and `coral run` both
// record through here, so their folders are the same.
#include <functional>
#include <string>

#include "sensors/sensor_suite.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace coral::experiments {

struct RecordedRun {
  sim::RunSummary summary;
  sensors::SensorCounts counts;
};

// `out` must exist. progress (optional) is called as the simulation goes, about every simulated second.
RecordedRun recordRun(const sim::Scenario& scenario, const std::string& out,
                      const std::function<void(const sim::Simulation&)>& progress = {});

// One line on the radar's output (points per scan, dynamic and elevation-outlier shares) and one on the walk.
std::string describe(const sim::Scenario& scenario, const RecordedRun& run);

}  // namespace coral::experiments
