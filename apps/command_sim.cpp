// coral sim: scenario -> simulation -> sensors -> dataset, ground truth and summary.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>

#include "apps/command.hpp"
#include "sensors/sensor_suite.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace fs = std::filesystem;

namespace coral::app {
namespace {

int runSim(const std::string& scenario_path, std::string out, std::optional<std::uint64_t> seed,
           std::optional<double> duration, bool force, bool quiet) {
  coral::sim::Scenario scenario = coral::sim::loadScenario(scenario_path);
  if (out.empty()) out = defaultOutput(scenario.name);
  if (seed) scenario.seed = *seed;
  if (duration) scenario.duration = *duration;
  prepareOutput(out, force);
  coral::sim::World world(scenario, kRobotModel);
  {
    std::ofstream xml(fs::path(out) / "world.xml");
    xml << world.mjcf();
  }
  coral::sim::Simulation simulation(world);
  coral::sensors::SensorSuite sensors(world, coral::sensors::sensorOptions(scenario), out, kRobotUrdf);
  const bool show = !quiet && isatty(STDERR_FILENO);
  auto progress = [&](const coral::sim::Simulation& s) {
    if (!show) return;
    const double total = world.route().length();
    std::fprintf(stderr, "\r%s  t %6.1f s  route %6.1f / %.1f m (%3.0f%%)", scenario.name.c_str(), s.time(),
                 s.follower().progress(), total, 100.0 * s.follower().progress() / std::max(total, 1e-9));
    std::fflush(stderr);
  };
  const coral::sim::RunSummary summary =
      simulation.run(scenario.duration, out, progress,
                     [&](mjData* d, const coral::sim::StepStart& start) { sensors.observe(d, start); });
  sensors.flush();
  if (show) std::fprintf(stderr, "\n");
  coral::sim::writeSummary(summary, (fs::path(out) / "summary.json").string());
  const coral::sensors::SensorCounts& c = sensors.counts();
  std::vector<int> per_scan = c.points_per_scan;
  std::sort(per_scan.begin(), per_scan.end());
  if (!per_scan.empty())
    std::printf("radar: %ld scans, points per scan min %d / median %d / max %d, %.1f %% dynamic, %.1f %% elevation outliers\n",
                c.radar_scans, per_scan.front(), per_scan[per_scan.size() / 2], per_scan.back(),
                100.0 * c.dynamic_points / std::max(1L, c.radar_points),
                100.0 * c.elevation_outliers / std::max(1L, c.radar_points));

  std::printf("%s (seed %llu): %.1f s simulated, %.1f of %.1f m, %.2f m/s mean, elevation gain %.2f m\n",
              scenario.name.c_str(), static_cast<unsigned long long>(summary.seed), summary.duration, summary.progress,
              summary.route_length, summary.mean_speed, summary.elevation_gain);
  if (summary.fall) {
    std::printf("FELL at t = %.2f s, s = %.2f m (%.2f, %.2f, %.2f): %s\n", summary.fall->time, summary.fall->s,
                summary.fall->position.x(), summary.fall->position.y(), summary.fall->position.z(),
                summary.fall->reason.c_str());
    return kExitFailed;
  }
  if (!summary.completed)
    std::printf("time limit reached before the end of the route (%.2f m short)\n", summary.route_length - summary.progress);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

Command addSimCommand(CLI::App& app) {
  auto* cli = app.add_subcommand("sim", "simulate a scenario headless and write the ground truth and a summary");
  struct Args {
    std::string scenario, out;
    std::optional<std::uint64_t> seed;
    std::optional<double> duration;
    bool force = false, quiet = false;
  };
  auto args = std::make_shared<Args>();
  cli->add_option("scenario", args->scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cli->add_option("--out", args->out, "output folder, new or empty (default: runs/<scenario>-<date>-<time>)");
  cli->add_option("--seed", args->seed, "override the scenario's seed");
  cli->add_option("--duration", args->duration, "override the scenario's time limit (s)")->check(CLI::PositiveNumber);
  cli->add_flag("--force", args->force, "write into a folder that already holds results");
  cli->add_flag("--quiet", args->quiet, "no progress line");
  return {cli, [args] { return runSim(args->scenario, args->out, args->seed, args->duration, args->force, args->quiet); }};
}

}  // namespace coral::app
