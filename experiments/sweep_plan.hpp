#pragma once
// The job list of a sweep (`coral ablate`, `coral attribute`): one task per scenario, sweep point and seed,
// each a `coral run` of one seed into its own folder, with everything it needs in that folder and on its
// command line, so that any executor (the local process pool, a Slurm job array) runs the same tasks and
// they give the same bits. Layout of the output folder OUT:
//   OUT/sweep.json                      the request and the task list (what --collect reads back)
//   OUT/runs/<task>/scenario.yaml       the scenario the task runs (with the sweep point's keys applied)
//   OUT/runs/<task>/coral-run.log       its output
//   OUT/runs/<task>/exit_code           its exit status, written when it ended
//   OUT/runs/<task>/metrics.csv ...     what `coral run` writes (README "What coral run writes")
// <task> is "<scenario>-<seed>", or "<scenario>-<key>=<value>...-<seed>" at a sweep point.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "experiments/sweep_spec.hpp"

namespace coral::experiments {

struct SweepRequest {
  std::string kind = "ablate";         // what the results become: ablate (Tables II-IV) | attribute
  std::vector<std::string> scenarios;  // scenario files
  SeedSpec seeds;
  std::vector<SweepPoint> points = {SweepPoint{}};  // default: the scenarios as written
  std::vector<std::string> methods;                 // `coral run --methods`
  std::vector<std::string> variants;                // `coral run --variants` (may be empty)
  std::optional<double> duration;                   // overrides every scenario's time limit
  // Each run's plots (`coral run`'s plots/). Off by default: a sweep's product is its tables, gnuplot cost 15 %
  // of a run's CPU (2.4 of 16.9 s on Narrow), and `coral plot RUN` draws them later from what the run kept.
  bool plots = false;
  std::string coral;  // the `coral` program the tasks run
};

struct SweepTask {
  std::string scenario;  // the scenario's name
  std::string source;    // the scenario file it was made from
  std::string point;     // the sweep point's label ("" for none)
  std::vector<Assignment> assignments;
  std::uint64_t seed = 0;
  std::string folder;             // relative to OUT: runs/<task>
  std::vector<std::string> argv;  // the task's command line (absolute paths)

  std::string name() const;  // "<scenario> seed <N>" and the point, for progress lines and reports
};

struct SweepPlan {
  std::string out;  // the output folder
  SweepRequest request;
  std::vector<SweepTask> tasks;
  // With --resume, per task: its folder holds a run that ended (exit 0 or 1, no INCOMPLETE marker) of the
  // same command line (the earlier sweep.json's) and the same scenario.yaml, and is kept as it is. Empty
  // otherwise, and not in sweep.json.
  std::vector<char> kept;
};

// Loads every scenario at every point (bad input fails here, before anything is written:
// sim::ScenarioError or std::invalid_argument), then makes the task folders under `out` (which must
// exist) with their scenario.yaml, and writes OUT/sweep.json. With resume, `out` may hold an earlier
// sweep: the tasks that ended there are kept (SweepPlan::kept), the others' folders are emptied.
SweepPlan planSweep(const SweepRequest& request, const std::string& out, bool resume = false);

// Reads OUT/sweep.json back (std::runtime_error naming the file when it is missing or not a sweep's).
SweepPlan readSweepPlan(const std::string& out);

// The files of a task's folder.
std::string taskLogPath(const SweepPlan& plan, const SweepTask& task);
std::string taskExitCodePath(const SweepPlan& plan, const SweepTask& task);

}  // namespace coral::experiments
