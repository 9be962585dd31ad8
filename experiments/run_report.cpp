#include "experiments/run_report.hpp"

#include <cstdio>
#include <set>

#include "eval/result_table.hpp"

namespace coral::experiments {

namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[128];
  std::snprintf(text, sizeof(text), pattern, a, b, c);
  return text;
}

std::vector<std::string> variantsInOrder(const ScenarioRun& run) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const SeedRun& s : run.seeds)
    for (const VariantScore& v : s.scores)
      if (seen.insert(v.variant).second) names.push_back(v.variant);
  return names;
}

// Where each seed's wall time went, against MuJoCo's own time in mj_step: the physics floor.
std::string wallTimeSection(const ScenarioRun& run) {
  std::string md = "## Wall time\n\nEach stage of each seed (s) and its share of the stages' sum, against the bare "
                   "physics: MuJoCo's own time in mj_step (its profiler's mjTIMER_STEP) in this run.\n\n"
                   "| seed | wall s | physics s | wall / physics | world | step loop beyond physics and sensors | "
                   "sensors | estimators | scoring | plots | video |\n"
                   "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  double physics = 0.0;
  for (const SeedRun& s : run.seeds) {
    const SeedTiming& t = s.timing;
    const RecordTiming& r = t.record;
    physics += r.physics;
    const double stages[] = {r.world, r.loop - r.physics - r.sensors, r.sensors, t.estimate, t.score, t.plots, t.video};
    double sum = r.physics;
    for (double v : stages) sum += v;
    md += "| " + std::to_string(s.seed) + " | " + format("%.1f", t.wall) + " | " +
          format("%.1f (%.0f %%)", r.physics, 100.0 * r.physics / sum) + " | " + format("%.2f", t.wall / r.physics);
    for (double v : stages) md += " | " + format("%.1f (%.0f %%)", v, 100.0 * v / sum);
    md += " |\n";
  }
  md += "\n" + std::to_string(run.seeds.size()) + " seed(s) on " + std::to_string(run.threads) + " thread(s): " +
        format("%.1f s of wall time for %.1f s of physics (wall / physics %.2f).\n\n", run.wall, physics,
               run.wall / physics);
  return md;
}

}  // namespace

std::string runReport(const ScenarioRun& run, const sim::Scenario& scenario) {
  std::string md = "# coral run: " + run.scenario + "\n\n";
  md += "Scored against the simulator's ground truth after the rpg trajectory evaluation toolbox: posyaw alignment "
        "over the whole trajectory, closest stamps within 0.02 s, RTE pooled over sub-trajectories of 10-50 % of the "
        "path length (README \"Scoring\"). Per-seed folders hold the dataset, the trajectories (`estimates/`) and the "
        "full scores (`metrics/`).\n\n";

  md += "## Simulation\n\n| seed | simulated s | walked m | elevation range m | mean speed m/s | outcome |\n"
        "| --- | --- | --- | --- | --- | --- |\n";
  for (const SeedRun& s : run.seeds) {
    const sim::RunSummary& r = s.summary;
    std::string outcome = r.fall ? sim::describeFall(*r.fall)
                                 : (r.completed ? "completed" : "time limit");
    md += "| " + std::to_string(s.seed) + " | " + format("%.1f", r.duration) + " | " + format("%.1f", r.distance_walked) +
          " | " + format("%.2f", r.elevation_range) + " | " + format("%.3f", r.mean_speed) + " | " + outcome + " |\n";
  }
  md += "\nScenario `" + scenario.name + "`: route " + format("%.1f", run.seeds.empty() ? 0.0 : run.seeds[0].summary.route_length) +
        " m; faults: " + std::to_string(scenario.faults.size()) + ".\n\n";

  std::vector<VariantScore> all;
  for (const SeedRun& s : run.seeds) all.insert(all.end(), s.scores.begin(), s.scores.end());
  eval::ResultTable table;
  table.caption = "Trajectory errors" + std::string(run.seeds.size() > 1 ? " (mean +- standard deviation over " +
                                                                           std::to_string(run.seeds.size()) + " seeds)"
                                                                     : "");
  table.row_header = "variant";
  table.columns = {"ATE_t m", "ATE_r deg", "RTE_t m", "RTE_r deg", "ATE_z m", "drift %"};
  eval::ResultTable timing;
  timing.caption = "Estimator time";
  timing.row_header = "variant";
  timing.columns = {"run s", "median ms/frame", "p95 ms/frame"};
  for (const std::string& v : variantsInOrder(run)) {
    std::vector<std::optional<eval::MetricCell>> cells, times;
    for (double VariantScore::*m : {&VariantScore::ate_t, &VariantScore::ate_r, &VariantScore::rte_t,
                                    &VariantScore::rte_r, &VariantScore::ate_z, &VariantScore::drift_pct}) {
      const MeanSpread ms = overSeeds(all, v, m);
      if (ms.n == 0) cells.push_back(std::nullopt);
      else cells.push_back(eval::MetricCell{ms.mean, ms.spread, std::nullopt, {}});
    }
    for (double VariantScore::*m : {&VariantScore::seconds, &VariantScore::frame_median_ms, &VariantScore::frame_p95_ms}) {
      const MeanSpread ms = overSeeds(all, v, m);
      if (ms.n == 0) times.push_back(std::nullopt);
      else times.push_back(eval::MetricCell{ms.mean, std::nullopt, std::nullopt, {}});
    }
    table.addRow(v, std::move(cells));
    timing.addRow(v, std::move(times));
  }
  md += "## Errors\n\n" + eval::toMarkdown(table) + "\n## Time\n\n" + eval::toMarkdown(timing) + "\n";
  md += wallTimeSection(run);

  for (const SeedRun& s : run.seeds) {
    if (s.plots.empty() && s.video.empty() && s.notes.empty()) continue;
    md += "## Seed " + std::to_string(s.seed) + "\n\n";
    for (const std::string& p : s.plots)
      if (p.size() > 4 && p.compare(p.size() - 4, 4, ".png") == 0) md += "![" + p + "](" + p + ")\n\n";
    if (!s.video.empty()) md += "Video: [" + s.video + "](" + s.video + ")\n\n";
    for (const std::string& n : s.notes) md += "- " + n + "\n";
    if (!s.notes.empty()) md += "\n";
  }

  std::string failures;
  for (const VariantScore& s : all)
    if (!s.ok) failures += "- seed " + std::to_string(s.seed) + ", " + s.variant + ": " + s.error + "\n";
  if (!failures.empty()) md += "## Failures\n\n" + failures + "\n";
  return md;
}

}  // namespace coral::experiments
