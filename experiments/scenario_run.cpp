#include "experiments/scenario_run.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>

#include "estimator/method_table.hpp"
#include "estimator/odometry.hpp"
#include "eval/metrics_report.hpp"
#include "experiments/frontend_report.hpp"
#include "experiments/incomplete_marker.hpp"
#include "experiments/record_run.hpp"
#include "experiments/run_report.hpp"
#include "experiments/seed_record.hpp"
#include "experiments/seed_tasks.hpp"
#include "experiments/text_file.hpp"
#include "messages/csv.hpp"
#include "messages/dataset.hpp"
#include "messages/tum_writer.hpp"
#include "render/trajectory_plots.hpp"
#include "common/atomic_file.hpp"
#include "common/interrupt.hpp"
#include "common/source_paths.hpp"

namespace fs = std::filesystem;

namespace coral::experiments {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// What the plots need of a scored variant: its trajectory aligned onto the truth, and its ATE over time.
struct Plotted {
  render::NamedTrajectory aligned;
  render::ErrorSeries ate;
};

// One seed on its way through the run: what its tasks (experiments/seed_tasks.hpp) share.
struct SeedWork {
  sim::Scenario scenario;  // with this seed
  fs::path folder;
  SeedRun run;
  std::optional<msg::Dataset> dataset;  // in memory from the simulation until the seed is finished
  std::vector<VariantScore> scores;     // per variant, in the variants' order
  std::vector<std::optional<Plotted>> plotted;
  std::vector<double> score_seconds;
  Clock::time_point start;
  bool kept = false;  // ended in an earlier run (--resume): its record stands in for its tasks
};

// The shared state of a whole run's tasks.
struct RunContext {
  const ScenarioRunOptions& options;
  const std::vector<estimator::OdometryConfig>& variants;
  std::string out;
  std::string fingerprint;  // what --resume compares (seedFingerprint)
  bool several_seeds = false;
  std::mutex log_mutex;

  void log(const std::string& line) {
    if (!options.log) return;
    const std::lock_guard<std::mutex> lock(log_mutex);
    options.log(line);
  }
};

void simulateSeed(SeedWork& w, RunContext& context) {
  w.start = Clock::now();
  if (context.options.resume) fs::remove_all(w.folder);  // what an unfinished seed left
  fs::create_directories(w.folder);
  markIncomplete(w.folder, "running: this seed has not ended");
  fs::create_directories(w.folder / "estimates");
  fs::create_directories(w.folder / "metrics");
  context.log(w.scenario.name + " seed " + std::to_string(w.run.seed) + ": simulating up to " +
              std::to_string(static_cast<long>(w.scenario.duration)) + " s");
  RecordedRun recorded = recordRun(w.scenario, w.folder.string(), {}, /*keep_dataset=*/true);
  w.run.summary = recorded.summary;
  w.run.timing.record = recorded.timing;
  context.log(describe(w.scenario, recorded));
  w.dataset = std::move(recorded.dataset);
}

void scoreVariant(SeedWork& w, std::size_t k, RunContext& context) {
  const estimator::OdometryConfig& config = context.variants[k];
  VariantScore& score = w.scores[k];
  score.variant = estimator::variantName(config);
  score.method = config.method;
  score.seed = w.run.seed;
  throwIfInterrupted();
  try {
    const estimator::OdometryRun run = estimator::runOdometry(*w.dataset, config);
    const auto start = Clock::now();
    score.seconds = run.seconds;
    score.poses = run.poses.size();
    score.frame_median_ms = run.frameMilliseconds(0.5);
    score.frame_p95_ms = run.frameMilliseconds(0.95);
    const fs::path tum = w.folder / "estimates" / (score.variant + ".tum");
    msg::writeTum(tum.string(), run.poses);
    const eval::TrajectoryMetrics m =
        eval::scoreTrajectory(run.poses, w.dataset->ground_truth, context.options.scoring);
    const eval::ScoredFiles files{tum.string(), (w.folder / "ground_truth.tum").string()};
    writeFileAtomically(w.folder / "metrics" / (score.variant + ".json"),
                        eval::metricsJson(m, context.options.scoring, files));
    writeFileAtomically(w.folder / "metrics" / (score.variant + ".errors.csv"), eval::absoluteErrorsCsv(m));
    score.ate_t = m.ateTranslation();
    score.ate_r = m.ateRotation();
    score.rte_t = m.rteTranslation();
    score.rte_r = m.rteRotation();
    score.ate_z = m.ateZ();
    score.drift_pct = m.drift();
    score.ok = true;
    Plotted p;
    p.aligned.name = score.variant;
    for (const msg::PoseStamped& pose : run.poses) p.aligned.poses.push_back(m.transform.apply(pose));
    p.ate = {score.variant, m.ate.t, m.ate.translation};
    w.plotted[k] = std::move(p);
    w.score_seconds[k] = seconds(start);
  } catch (const std::exception& e) {
    score.error = e.what();
  }
  const std::string seed = context.several_seeds ? " (seed " + std::to_string(w.run.seed) + ")" : "";
  char line[320];
  if (score.ok)
    std::snprintf(line, sizeof(line), "  %-22s ATE_t %.3f m  ATE_r %.2f deg  RTE_t %.3f m  ATE_z %.3f m  (%.1f s)%s",
                  score.variant.c_str(), score.ate_t, score.ate_r, score.rte_t, score.ate_z, score.seconds,
                  seed.c_str());
  else
    std::snprintf(line, sizeof(line), "  %-22s FAILED%s: %s", score.variant.c_str(), seed.c_str(), score.error.c_str());
  context.log(line);
}

// Top-down and side views of every scored variant against the truth, and their ATE over time (plots/).
void makePlots(SeedWork& w, const std::string& out) {
  std::vector<render::NamedTrajectory> aligned;
  std::vector<render::ErrorSeries> ate;
  for (const std::optional<Plotted>& p : w.plotted)
    if (p) aligned.push_back(p->aligned), ate.push_back(p->ate);
  if (aligned.empty()) return;
  const fs::path plots = w.folder / "plots";
  fs::create_directories(plots);
  render::PlotOptions options;
  options.title = w.scenario.name + ", seed " + std::to_string(w.run.seed);
  try {
    std::vector<std::string> written = render::plotTrajectories(
        (plots / "trajectories").string(), w.dataset->ground_truth, aligned, "posyaw-aligned (whole run)", options);
    const std::vector<std::string> errors =
        render::plotErrorOverTime((plots / "ate").string(), ate, "ATE translation (m)", options);
    written.insert(written.end(), errors.begin(), errors.end());
    for (const std::string& f : written) w.run.plots.push_back(fs::relative(f, out).string());
  } catch (const std::exception& e) {
    w.run.notes.push_back(std::string("no plots: ") + e.what());
  }
}

void renderSeedVideo(SeedWork& w, RunContext& context) {
  const std::string video = "seed-" + std::to_string(w.run.seed) + "/video.mp4";
  context.log("  rendering " + video);
  try {
    const render::VideoResult r = render::renderVideo(w.folder.string(), (fs::path(context.out) / video).string(),
                                                      *context.options.video, coral::robotModelPath().string());
    w.run.video = video;
    for (const std::string& note : r.notes) w.run.notes.push_back("video: " + note);
  } catch (const std::exception& e) {
    w.run.notes.push_back(std::string("no video: ") + e.what());
  }
}

// seed-<N>/frontends.json, from the dataset still in memory; a failure is a note, as a plot's is.
void writeSeedFrontends(SeedWork& w) {
  try {
    writeFrontendJson(frontendReport(*w.dataset, w.folder.string()), (w.folder / kFrontendsFile).string());
  } catch (const std::exception& e) {
    w.run.notes.push_back(std::string("no front-end report: ") + e.what());
  }
}

// The one line of a seed's wall time against its physics.
std::string timingLine(const SeedRun& s) {
  const SeedTiming& t = s.timing;
  const RecordTiming& r = t.record;
  char line[400];
  std::snprintf(line, sizeof(line),
                "  time (seed %llu): wall %.1f s = %.2f x physics %.1f s; world %.1f, step loop beyond physics and "
                "sensors %.1f, sensors %.1f, estimators %.1f, scoring %.1f, plots %.1f, video %.1f (s)",
                static_cast<unsigned long long>(s.seed), t.wall, t.wall / r.physics, r.physics, r.world,
                r.loop - r.physics - r.sensors, r.sensors, t.estimate, t.score, t.plots, t.video);
  return line;
}

void finishSeed(SeedWork& w, RunContext& context) {
  throwIfInterrupted();
  auto start = Clock::now();
  if (context.options.plots) makePlots(w, context.out);
  w.run.timing.plots = seconds(start);
  start = Clock::now();
  if (context.options.video) renderSeedVideo(w, context);
  w.run.timing.video = seconds(start);
  if (context.options.frontends) writeSeedFrontends(w);
  w.dataset.reset();
  w.plotted.clear();
  for (std::size_t k = 0; k < w.scores.size(); ++k) {
    w.run.timing.estimate += w.scores[k].seconds;
    w.run.timing.score += w.score_seconds[k];
  }
  w.run.scores = std::move(w.scores);
  w.run.timing.wall = seconds(w.start);
  throwIfInterrupted();  // a plot or the video may have failed for the signal; the seed is redone, not kept
  writeSeedRecord(w.run, context.fingerprint, w.folder);
  markComplete(w.folder);
  context.log(timingLine(w.run));
}

// The seed's rows of metrics.csv. A variant without a score has empty metrics, and the reason in `error`.
void appendMetricsRows(std::string& csv, const std::string& scenario, const SeedRun& seed_run) {
  for (const VariantScore& s : seed_run.scores) {
    csv += scenario;
    csv += ',';
    msg::appendNumber(csv, s.seed);
    csv += ',' + s.variant + ',' + s.method + ',' + (s.ok ? "1" : "0");
    for (double v : {s.ate_t, s.ate_r, s.rte_t, s.rte_r, s.ate_z, s.drift_pct}) {
      csv += ',';
      if (s.ok) msg::appendNumber(csv, std::isfinite(v) ? v : NAN);
    }
    csv += ',';
    msg::appendNumber(csv, static_cast<std::uint64_t>(s.poses));
    for (double v : {s.seconds, s.frame_median_ms, s.frame_p95_ms}) {
      csv += ',';
      msg::appendNumber(csv, v);
    }
    csv += ',';
    msg::appendCsvField(csv, s.error);  // quoted when it holds separators: readMetricsCsv reads it back whole
    csv += '\n';
  }
}

// What a seed's results depend on besides its number: the scenario file's bytes (FNV-1a, 64 bits), the
// duration, the variants, the scoring and what is drawn. --resume keeps a seed only when these match.
std::string seedFingerprint(const sim::Scenario& scenario, const std::vector<estimator::OdometryConfig>& variants,
                            const ScenarioRunOptions& options) {
  std::string text;
  if (!scenario.file.empty()) readTextFile(scenario.file, text);
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  std::string f = scenario.name + " file-fnv1a " + std::to_string(hash) + " duration ";
  msg::appendNumber(f, scenario.duration);
  f += " variants";
  for (const estimator::OdometryConfig& v : variants) f += " " + estimator::variantName(v);
  f += " alignment " + std::to_string(static_cast<int>(options.scoring.alignment)) + " max_dt ";
  msg::appendNumber(f, options.scoring.association.max_dt);
  f += std::string(" plots ") + (options.plots ? "1" : "0") + " video " + (options.video ? "1" : "0");
  if (options.frontends) f += " frontends 1";
  return f;
}

// A seed that ended in an earlier run: its record, when the folder carries no marker of an unfinished seed.
std::optional<SeedRun> keptSeed(const fs::path& folder, const std::string& fingerprint) {
  if (incompleteReason(folder)) return std::nullopt;
  return readSeedRecord(folder, fingerprint);
}

// A variant's expected share of the estimation time, for handing out the longest first (so that no thread is
// left alone with a long one at the end): a graph method's cost grows with its factors. On the 300-s Stair
// run `coral`, with radar and legs, took 4.8 s, the one-sensor graph methods 1.8-2.8 s and the EKF 0.3 s.
int expectedCost(const estimator::OdometryConfig& config) {
  if (!estimator::findMethod(config.method).takes_dof) return 0;  // the filter
  return int{config.use_radar} + int{config.use_leg};
}

// The seeds' tasks (experiments/seed_tasks); a seed kept from an earlier run (--resume) has none. Each
// variant writes its own slot, so the order they run in changes no result.
std::vector<SeedTasks> seedTasks(std::vector<SeedWork>& work, RunContext& context) {
  std::vector<std::size_t> order(context.variants.size());
  for (std::size_t v = 0; v < order.size(); ++v) order[v] = v;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return expectedCost(context.variants[a]) > expectedCost(context.variants[b]);
  });
  std::vector<SeedTasks> tasks;
  for (SeedWork& w : work) {
    if (w.kept) continue;
    SeedTasks& t = tasks.emplace_back();
    t.simulate = [&w, &context] { simulateSeed(w, context); };
    for (const std::size_t v : order) t.variants.push_back([&w, &context, v] { scoreVariant(w, v, context); });
    t.finish = [&w, &context] { finishSeed(w, context); };
  }
  return tasks;
}

// The run's seeds, each kept from an earlier run (--resume) or to be made.
std::vector<SeedWork> seedWork(const sim::Scenario& scenario, const std::vector<std::uint64_t>& seeds,
                               RunContext& context) {
  std::vector<SeedWork> work(seeds.size());
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    SeedWork& w = work[k];
    w.scenario = scenario;
    w.scenario.seed = seeds[k];
    w.folder = fs::path(context.out) / ("seed-" + std::to_string(seeds[k]));
    std::optional<SeedRun> kept = context.options.resume ? keptSeed(w.folder, context.fingerprint) : std::nullopt;
    if (kept) {
      w.run = std::move(*kept);
      w.kept = true;
      context.log(scenario.name + " seed " + std::to_string(seeds[k]) + ": kept, it ended in the earlier run (--resume)");
      continue;
    }
    w.run.seed = seeds[k];
    w.run.folder = w.folder.string();
    w.scores.resize(context.variants.size());
    w.plotted.resize(context.variants.size());
    w.score_seconds.assign(context.variants.size(), 0.0);
  }
  return work;
}

// The markers of an interrupted run: each seed that had started and not ended, and the run's own.
void markInterrupted(const std::vector<SeedWork>& work, const std::string& out, const Interrupted& e) {
  std::string seeds;
  for (const SeedWork& w : work)
    if (fs::exists(w.folder / kIncompleteMarker)) {
      markIncomplete(w.folder, e.what() + " before this seed ended");
      seeds += (seeds.empty() ? " in " : ", ") + w.folder.filename().string();
    }
  markIncomplete(out, e.what() + seeds + "; `coral run --resume` keeps the seeds that ended and redoes the rest");
}

}  // namespace

bool ScenarioRun::anyFailure() const {
  for (const SeedRun& s : seeds) {
    if (s.summary.fall) return true;
    for (const VariantScore& v : s.scores)
      if (!v.ok) return true;
  }
  return false;
}

const std::vector<std::string>& metricsColumns() {
  static const std::vector<std::string> columns = {
      "scenario", "seed", "variant", "method", "ok", "ate_t_m", "ate_r_deg", "rte_t_m", "rte_r_deg", "ate_z_m",
      "drift_pct", "poses", "seconds", "frame_median_ms", "frame_p95_ms", "error"};
  return columns;
}

ScenarioRun runScenario(sim::Scenario scenario, const ScenarioRunOptions& options, const std::string& out) {
  const auto start = Clock::now();
  std::vector<estimator::OdometryConfig> variants = options.variants;
  if (variants.empty())
    for (const std::string& m : estimator::methodNames()) variants.push_back(estimator::odometryConfig(m));
  std::vector<std::uint64_t> seeds = options.seeds;
  if (seeds.empty()) seeds.push_back(scenario.seed);
  if (options.duration) scenario.duration = *options.duration;

  RunContext context{options, variants, out, seedFingerprint(scenario, variants, options), seeds.size() > 1, {}};
  installInterruptHandlers();
  markIncomplete(out, "running (pid " + std::to_string(::getpid()) + "): metrics.csv and report.md are written when "
                      "every seed has ended");
  std::vector<SeedWork> work = seedWork(scenario, seeds, context);
  std::vector<SeedTasks> tasks = seedTasks(work, context);
  ScenarioRun result;
  result.scenario = scenario.name;
  result.threads = options.threads > 0 ? options.threads : usableCores();
  try {
    runSeedTasks(tasks, result.threads);
  } catch (const Interrupted& e) {
    markInterrupted(work, out, e);
    throw;
  } catch (const std::exception& e) {
    markIncomplete(out, std::string("failed: ") + e.what());
    throw;
  }

  std::string csv;
  for (std::size_t c = 0; c < metricsColumns().size(); ++c) csv += (c ? "," : "") + metricsColumns()[c];
  csv += '\n';
  for (SeedWork& w : work) {
    appendMetricsRows(csv, scenario.name, w.run);
    result.seeds.push_back(std::move(w.run));
  }
  writeFileAtomically(fs::path(out) / "metrics.csv", csv);
  result.wall = seconds(start);
  writeFileAtomically(fs::path(out) / "report.md", runReport(result, scenario));
  markComplete(out);
  double physics = 0.0;  // of the seeds made now (a kept seed's was spent in the earlier run)
  for (const SeedRun& s : result.seeds) physics += s.timing.record.physics;
  char line[200];
  std::snprintf(line, sizeof(line), "%zu seed(s) on %d thread(s): wall %.1f s, physics %.1f s (wall / physics %.2f)",
                result.seeds.size(), result.threads, result.wall, physics, physics > 0.0 ? result.wall / physics : NAN);
  context.log(line);
  return result;
}

std::vector<VariantScore> readMetricsCsv(const std::string& path, std::string* scenario) {
  msg::RowReader rows(path, msg::RowReader::Format::kCsv, metricsColumns());
  std::vector<VariantScore> scores;
  while (rows.next()) {
    VariantScore s;
    if (scenario) *scenario = std::string(rows.text(0));
    s.seed = rows.count(1);
    s.variant = std::string(rows.text(2));
    s.method = std::string(rows.text(3));
    s.ok = rows.flag(4);
    double* metrics[] = {&s.ate_t, &s.ate_r, &s.rte_t, &s.rte_r, &s.ate_z, &s.drift_pct};
    // A variant without a score has empty metrics (and NaN here).
    for (std::size_t k = 0; k < 6; ++k)
      *metrics[k] = !s.ok && msg::trim(rows.text(5 + k)).empty() ? NAN : rows.finiteOrNan(5 + k);
    s.poses = rows.count(11);
    s.seconds = rows.finite(12);
    s.frame_median_ms = rows.finite(13);
    s.frame_p95_ms = rows.finite(14);
    s.error = std::string(rows.text(15));
    scores.push_back(std::move(s));
  }
  return scores;
}

MeanSpread overSeeds(const std::vector<VariantScore>& scores, const std::string& variant, double VariantScore::*metric) {
  MeanSpread out;
  double sum = 0.0, sum2 = 0.0;
  for (const VariantScore& s : scores) {
    if (s.variant != variant || !s.ok || !std::isfinite(s.*metric)) continue;
    sum += s.*metric;
    sum2 += s.*metric * s.*metric;
    ++out.n;
  }
  if (out.n == 0) {
    out.mean = NAN;
    return out;
  }
  out.mean = sum / out.n;
  if (out.n > 1) out.spread = std::sqrt(std::max(0.0, (sum2 - out.n * out.mean * out.mean) / (out.n - 1)));
  return out;
}

}  // namespace coral::experiments
