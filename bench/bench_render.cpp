// Frames per second of `coral render` on one core: rendering a frame of a recorded run off-screen (OSMesa,
// the rasteriser held to the calling thread by LP_NUM_THREADS=0) and reading it back, at 640x480 and
// 1280x720 (ffmpeg's encoding runs in its own process, beside it). The run is 3 s of the actors scenario
// simulated at start-up; `long_paths` adds five 150-m estimates reached before the clip (what the last
// frames of a 300-s sequence draw: paths of about 3000 vertices each). Times are CPU time of the process (the
// machine is shared), so the fps counter is frames per CPU second.
// Run: build/bench/bench_render --benchmark_min_time=2   (a few seconds per row: frames take 30-200 ms)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "render/offscreen_context.hpp"
#include "render/run_renderer.hpp"
#include "render/video_writer.hpp"
#include "experiments/record_run.hpp"
#include "sim/scenario.hpp"
#include "common/source_paths.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coral;

const std::string kRoot = coral::sourceDir().string();

// The run folder lives as long as the benchmark (the renderer loads its world.mjb).
struct SimulatedRun {
  std::string dir = (fs::temp_directory_path() / ("coral_bench_render_" + std::to_string(::getpid()))).string();
  render::RunRecording run, long_run;
  SimulatedRun() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    sim::Scenario scenario = sim::loadScenario(kRoot + "/scenarios/actors.yaml");
    scenario.duration = 3.0;
    experiments::recordRun(scenario, dir);
    run = render::readRunRecording(dir);
    run.estimates.push_back({"coral", run.dataset.ground_truth});  // one more path to draw
    long_run = run;
    // Five estimates walking 150 m at 0.5 m/s in a slow zigzag, all before the clip's first frame.
    for (int m = 0; m < 5; ++m) {
      render::NamedTrajectory e{"method-" + std::to_string(m), {}};
      for (int k = 0; k <= 3000; ++k) {
        msg::PoseStamped p;
        p.t = -300.0 + 0.1 * k;
        // Plus a 1-cm sway at 2 Hz (assumed: a trot's sideways rock), so that a path is no smoother to
        // draw than a recorded one (RenderOptions::path_tolerance keeps about half of its vertices).
        p.position = {0.05 * k - 150.0, 2.0 * std::sin(0.01 * k + m) + 0.01 * std::sin(2.0 * M_PI * 2.0 * p.t + 1.0),
                      0.1 * m};
        e.poses.push_back(p);
      }
      for (const msg::PoseStamped& q : run.dataset.ground_truth) e.poses.push_back(q);
      long_run.estimates.push_back(e);
    }
  }
  ~SimulatedRun() { fs::remove_all(dir); }
};

const SimulatedRun& simulated() {
  static const SimulatedRun run;
  return run;
}

void renderFrames(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "0", 1);  // Mesa's llvmpipe: rasterise on this thread only
  render::RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  options.shadows = state.range(2) != 0;
  options.multisamples = static_cast<int>(state.range(3));
  // The camera's 2048-px map over 10 m around its focus, or the world's 4096-px map. The 3-s actors world
  // (extent 23 m) is too small for the default 25 m to be finer than its own map, so it would keep that.
  options.follow_shadow_radius = state.range(4) != 0 ? 10.0 : 0.0;
  if (state.range(5) != 0) options.min_reflectance = 0.0f;  // the ground mirrored, as MuJoCo does
  const bool long_paths = state.range(6) != 0;
  options.cull_unseen = state.range(7) != 0;
  render::RunRenderer renderer(long_paths ? simulated().long_run : simulated().run, coral::robotModelPath().string(),
                               options);
  std::vector<std::uint8_t> rgb;
  double t = 0.5;
  for (auto _ : state) {
    renderer.render(t, rgb);
    t = t < 2.9 ? t + 1.0 / 30.0 : 0.5;
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The read-back alone: glReadPixels of the off-screen buffer as RGB and the flip to top-row-first.
void readBack(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "0", 1);
  mjModel* model = mj_loadModel((simulated().dir + "/world.mjb").c_str(), nullptr);
  {
    render::OffscreenContext context(model, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
    std::vector<std::uint8_t> rgb;
    for (auto _ : state) {
      context.readRgb(rgb);
      benchmark::DoNotOptimize(rgb.data());
    }
  }
  mj_deleteModel(model);
}

}  // namespace

// width, height, shadows, multisamples, the follow camera's shadow map (1: 2048 px over 10 m around its
// focus, as a sequence's world gets over 25 m; 0: the world's 4096 px over the whole world), the ground
// mirrored (1) or not (0: the default, RenderOptions::min_reflectance), long paths, unseen geoms culled (1:
// the default).
BENCHMARK(renderFrames)
    ->ArgNames({"w", "h", "shadows", "msaa", "camshadow", "reflect", "long", "cull"})
    ->Args({640, 480, 1, 0, 1, 0, 0, 1})
    ->Args({640, 480, 1, 0, 0, 0, 0, 1})
    ->Args({640, 480, 1, 0, 1, 0, 0, 0})
    ->Args({640, 480, 1, 0, 1, 1, 0, 1})
    ->Args({640, 480, 1, 0, 1, 0, 1, 1})
    ->Args({640, 480, 1, 0, 0, 0, 1, 1})
    ->Args({640, 480, 1, 0, 1, 0, 1, 0})
    ->Args({640, 480, 1, 0, 1, 1, 1, 1})
    ->Args({640, 480, 0, 0, 1, 0, 0, 1})
    ->Args({1280, 720, 1, 0, 1, 0, 0, 1})
    ->Args({640, 480, 1, 2, 1, 0, 0, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK(readBack)->Args({640, 480})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

BENCHMARK_MAIN();
