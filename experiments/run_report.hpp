#pragma once
// The Markdown report of `coral run`: what was simulated, every variant's scores (mean and spread over the
// seeds), the estimators' time, what failed, and the plots.
#include <string>

#include "experiments/scenario_run.hpp"
#include "sim/scenario.hpp"

namespace coral::experiments {

std::string runReport(const ScenarioRun& run, const sim::Scenario& scenario);

}  // namespace coral::experiments
