#pragma once
// The command-line options that `coral ablate` and `coral attribute` share: which seeds, who runs the
// tasks (local processes or Slurm) and how, and collecting a sweep later. Each command adds them to its
// own options and hands them to experiments/sweep_study.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/sweep_study.hpp"

namespace coral::app {

struct SweepArgs {
  std::string seeds = "1";
  int jobs = 0;
  std::optional<double> duration;
  std::string out;
  bool force = false;
  bool resume = false;
  std::string executor = "local";
  std::string partition, time, memory, slurm_args;
  bool no_wait = false;
  std::string collect;
  bool include_failed = false;
  bool plots = false;
};

void addSweepOptions(CLI::App& cli, SweepArgs& args);

// A scenario argument is a YAML path, or a name under scenarios/ without ".yaml" ("stairs",
// "sequences/trail", "stress/ice"); a bare name found both in scenarios/ and in one of its subfolders is
// ambiguous and an error.
std::string scenarioPath(const std::string& name);

// Plans `request` (its seeds, duration and the coral program filled in from args), or collects
// args.collect, and prints progress and the result. Returns the exit status.
int runSweepCommand(experiments::SweepRequest request, const SweepArgs& args, const std::string& name);

}  // namespace coral::app
