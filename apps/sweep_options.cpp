#include "apps/sweep_options.hpp"

#include <cstdio>

#include "apps/command.hpp"
#include "common/source_paths.hpp"

namespace fs = std::filesystem;

namespace coral::app {

void addSweepOptions(CLI::App& cli, SweepArgs& args) {
  cli.add_option("--seeds", args.seeds,
                 "seeds per scenario: a count K (the scenario's seed and the K-1 after it), a range 500-519 or a list "
                 "1,5,9 (default: 1)");
  cli.add_option("--jobs", args.jobs, "local: parallel processes (default: all cores)")->check(CLI::Range(1, 256));
  cli.add_option("--duration", args.duration, "override every scenario's time limit (s): short versions")
      ->check(kPositiveSeconds);
  cli.add_option("--out", args.out, "output folder, new or empty (default: runs/<command>-<date>-<time>)");
  addForceFlag(cli, args.force);
  cli.add_flag("--resume", args.resume,
               "finish an interrupted sweep into --out: keep the runs that ended with the same command line, redo "
               "the rest (not with --force)")
      ->excludes("--force");
  cli.add_option("--executor", args.executor, "who runs the tasks: local (this machine's cores) or slurm (a job array)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cli.add_option("--partition", args.partition, "slurm: sbatch --partition");
  cli.add_option("--time", args.time, "slurm: time limit per task (sbatch --time, e.g. 00:20:00)");
  cli.add_option("--mem", args.memory, "slurm: memory per task (sbatch --mem, e.g. 2G)");
  cli.add_option("--slurm-args", args.slurm_args,
                 "slurm: more sbatch arguments, e.g. \"--partition=cpu --time=00:20:00\"");
  cli.add_flag("--no-wait", args.no_wait, "slurm: submit, print the job id and return; collect later with --collect");
  cli.add_option("--collect", args.collect,
                 "write the tables of the sweep in this folder from whatever has finished (other options ignored)");
  cli.add_flag("--include-failed", args.include_failed,
               "count runs that fell or failed in the means (they stay marked)");
  cli.add_flag("--plots", args.plots,
               "also draw each run's plots (coral run's plots/; off: `coral plot RUN` draws them later)");
}

std::string scenarioPath(const std::string& name) {
  if (fs::exists(name) && fs::is_regular_file(name)) return name;
  const fs::path root = coral::scenariosDir();
  std::vector<std::string> found;
  for (const char* folder : {"", "sequences/", "stress/"}) {
    const fs::path p = root / (std::string(folder) + name + ".yaml");
    if (fs::exists(p)) found.push_back(p.string());
  }
  if (found.size() == 1) return found.front();
  if (found.empty())
    throw std::runtime_error("scenario '" + name + "': no such file, nor scenarios/{,sequences/,stress/}" + name +
                             ".yaml");
  std::string list;
  for (const std::string& f : found)
    list += (list.empty() ? "" : ", ") + fs::relative(f, coral::sourceDir().string()).string();
  throw std::runtime_error("scenario '" + name + "' is ambiguous (" + list + "): name the folder, e.g. sequences/" +
                           name);
}

int runSweepCommand(experiments::SweepRequest request, const SweepArgs& args, const std::string& name) {
  if (args.no_wait && args.executor != "slurm")
    throw std::invalid_argument("--no-wait submits to Slurm: it needs --executor slurm");
  experiments::StudyOptions options;
  options.executor = args.executor == "slurm" ? experiments::ExecutorKind::Slurm : experiments::ExecutorKind::Local;
  options.jobs = args.jobs;
  options.slurm = {args.partition, args.time, args.memory, experiments::splitSlurmArgs(args.slurm_args)};
  options.wait = !args.no_wait;
  options.include_failed = args.include_failed;
  options.resume = args.resume;
  options.log = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  experiments::StudyOutcome o;
  std::string out = args.collect;
  if (!args.collect.empty()) {
    o = experiments::collectStudy(args.collect, options);
  } else {
    request.seeds = experiments::parseSeedSpec(args.seeds);
    request.duration = args.duration;
    request.plots = args.plots;
    request.coral = fs::canonical("/proc/self/exe").string();
    if (args.resume && args.out.empty()) throw std::invalid_argument("--resume needs the sweep's --out folder");
    out = args.out.empty() ? defaultOutput(name) : args.out;
    prepareOutput(out, args.force || args.resume);
    o = experiments::runStudy(request, out, options);
  }
  if (!o.written) {
    std::printf("submitted Slurm job %s; when it has ended: coral %s --collect %s\n", o.job_id.c_str(), name.c_str(),
                out.c_str());
    return 0;
  }
  std::fputs(o.summary.c_str(), stdout);
  std::printf("\nwrote %s: %zu runs, %zu fell or failed, %zu did not end\n", out.c_str(), o.tasks, o.failed, o.missing);
  return o.failed + o.missing > 0 ? kExitFailed : 0;
}

}  // namespace coral::app
