// Cost of the whole `coral sim` loop (controller, route follower, actors, fall checks, ground-truth
// files) against bare mj_step on the same model and trajectory. The bare run replays the loop's own
// joint torques from the same initial state, so it steps through the very same contacts.
//   build/bench/bench_sim --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kRoot = CORAL_SOURCE_DIR;

void simLoopAgainstBarePhysics(benchmark::State& state, const std::string& name) {
  const auto scenario = coral::sim::loadScenario(kRoot + "/scenarios/" + name + ".yaml");
  const double seconds = 10.0;
  const fs::path out = fs::temp_directory_path() / ("coral_bench_" + name);
  double loop_time = 0.0, bare_time = 0.0;
  long steps = 0;
  for (auto _ : state) {
    fs::remove_all(out);
    fs::create_directories(out);
    coral::sim::World world(scenario, kRoot + "/models/spot_like.xml");
    std::vector<mjtNum> qpos0(world.data()->qpos, world.data()->qpos + world.model()->nq);
    coral::sim::Simulation simulation(world);
    std::vector<mjtNum> controls;

    // The loop, as `coral sim` runs it, with its controls kept for the replay.
    auto start = Clock::now();
    const auto summary = simulation.run(seconds, out.string());
    loop_time += std::chrono::duration<double>(Clock::now() - start).count();
    if (summary.fall) state.SkipWithError("the robot fell");

    // Replay: rerun the loop's controls step by step with nothing but mj_step.
    mjModel* m = world.model();
    mjData* replay = mj_makeData(m);
    coral::sim::World again(scenario, kRoot + "/models/spot_like.xml");
    coral::sim::Simulation recorder(again);
    controls.reserve(static_cast<std::size_t>(summary.steps) * m->nu);
    for (long i = 0; i < summary.steps; ++i) {
      recorder.step();
      controls.insert(controls.end(), again.data()->ctrl, again.data()->ctrl + m->nu);
    }
    mju_copy(replay->qpos, qpos0.data(), m->nq);
    mj_forward(m, replay);
    start = Clock::now();
    for (long i = 0; i < summary.steps; ++i) {
      world.actors().update(replay->time, replay);
      mju_copy(replay->ctrl, controls.data() + i * m->nu, m->nu);
      mj_step(m, replay);
    }
    bare_time += std::chrono::duration<double>(Clock::now() - start).count();
    for (int k = 0; k < m->nq; ++k)
      if (replay->qpos[k] != world.data()->qpos[k]) state.SkipWithError("the replay left the loop's trajectory");
    mj_deleteData(replay);
    steps += summary.steps;
  }
  fs::remove_all(out);
  state.counters["loop_steps_per_s"] = steps / loop_time;
  state.counters["bare_steps_per_s"] = steps / bare_time;
  state.counters["loop_over_bare"] = loop_time / bare_time;
}

}  // namespace

BENCHMARK_CAPTURE(simLoopAgainstBarePhysics, flat_loop, std::string("flat_loop"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(simLoopAgainstBarePhysics, stairs, std::string("stairs"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(simLoopAgainstBarePhysics, trail, std::string("trail"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(simLoopAgainstBarePhysics, actors, std::string("actors"))->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
