// coral: the testbed's command line. Subcommands follow the data flow (scenario -> sim -> ...).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>

#include "sensors/sensor_suite.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kExitFell = 1;       // the robot fell: the run is written but failed
constexpr int kExitBadInput = 2;   // bad scenario, bad arguments, unwritable output

const std::string kRobotModel = std::string(CORAL_SOURCE_DIR) + "/models/spot_like.xml";
const std::string kRobotUrdf = std::string(CORAL_SOURCE_DIR) + "/models/spot_like.urdf";

// Refuses to write into a folder that already holds results: nothing already written is lost.
void prepareOutput(const fs::path& out, bool force) {
  if (fs::exists(out) && !fs::is_directory(out)) throw std::runtime_error("--out '" + out.string() + "' is a file");
  if (fs::exists(out) && !fs::is_empty(out) && !force)
    throw std::runtime_error("--out '" + out.string() + "' already holds results; choose another folder or pass --force");
  fs::create_directories(out);
}

// A fresh folder per run by default, so running the same command twice keeps both results.
std::string defaultOutput(const std::string& scenario_name) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y%m%d-%H%M%S", std::localtime(&now));
  return "runs/" + scenario_name + "-" + stamp;
}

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
    return kExitFell;
  }
  if (!summary.completed)
    std::printf("time limit reached before the end of the route (%.2f m short)\n", summary.route_length - summary.progress);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"coral: a simulation testbed for legged-robot radar-leg odometry (Co-RaL)"};
  app.require_subcommand(1);

  auto* sim = app.add_subcommand("sim", "simulate a scenario headless and write the ground truth and a summary");
  std::string scenario, out;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration;
  bool force = false, quiet = false;
  sim->add_option("scenario", scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  sim->add_option("--out", out, "output folder, new or empty (default: runs/<scenario>-<date>-<time>)");
  sim->add_option("--seed", seed, "override the scenario's seed");
  sim->add_option("--duration", duration, "override the scenario's time limit (s)")->check(CLI::PositiveNumber);
  sim->add_flag("--force", force, "write into a folder that already holds results");
  sim->add_flag("--quiet", quiet, "no progress line");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*sim) return runSim(scenario, out, seed, duration, force, quiet);
  } catch (const coral::sim::ScenarioError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitBadInput;
  }
  return 0;
}
