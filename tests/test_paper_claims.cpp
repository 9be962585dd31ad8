// The paper's claims as regressions, on a CI-sized version of the experiment (short scenarios, one seed):
// each scenario is simulated, every variant of Tables II-IV estimated and scored (experiments/), and the
// claims the simulation shows are asserted; the measured numbers are printed. Claims it does not show on
// these short runs (4-DoF vs 6-DoF ATE_z; coral vs the better of leg and radar) are printed, not asserted:
// README "The paper's claims on the simulation" says why.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "estimator/odometry_methods.hpp"
#include "experiments/ablation.hpp"
#include "experiments/scenario_run.hpp"
#include "sim/scenario.hpp"
#include "common/source_paths.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

namespace fs = std::filesystem;

std::vector<experiments::ScenarioScores> runAll() {
  std::vector<experiments::ScenarioScores> all;
  experiments::ScenarioRunOptions options;
  options.plots = false;
  for (const std::string& v : experiments::ablationVariants()) options.variants.push_back(estimator::parseVariant(v));
  for (const char* path : {"scenarios/stairs.yaml", "scenarios/stress/occlusion.yaml", "scenarios/stress/ice.yaml"}) {
    const sim::Scenario scenario = sim::loadScenario(coral::sourceDir().string() + "/" + path);
    const test::ScratchDir out("test_claims_" + scenario.name);
    const experiments::ScenarioRun run = experiments::runScenario(scenario, options, out.path().string());
    EXPECT_FALSE(run.anyFailure()) << scenario.name;
    experiments::ScenarioScores scores;
    scores.scenario = scenario.name;
    scores.scores = run.seeds.front().scores;
    scores.stress = experiments::stressKinds(scenario);  // which stress claims apply: by faults and terrain
    all.push_back(scores);
  }
  return all;
}

const experiments::Ablation& ablation() {
  static const experiments::Ablation a = [] {
    experiments::Ablation result = experiments::ablate(runAll());
    std::printf("%s", experiments::claimsMarkdown(result.claims).c_str());
    return result;
  }();
  return a;
}

bool holds(const std::string& statement, const std::string& scenario) {
  for (const experiments::Claim& c : ablation().claims)
    if (c.statement == statement && c.scenario == scenario) return c.holds;
  ADD_FAILURE() << "claim not checked: " << statement << " on " << scenario;
  return false;
}

// One test, so the experiment runs once per CI job.
TEST(PaperClaims, TheClaimsTheSimulationShowsStillHold) {
  // Decoupled RANSAC: lower ATE_z than single RANSAC where the simulation shows it (realistic profile): with
  // the 6-DoF graph on occlusion and ice. With the 4-DoF graph it holds on none of the three since the gait's
  // assumed friction (0.3) changed the walk: on the occlusion run radar has ATE_z 0.118 m against
  // radar-single's 0.068 m; the single RANSAC gates elevation at REVE's 60 degrees and rejects uncertain fits.
  EXPECT_TRUE(holds("decoupled RANSAC gives lower ATE_z than single RANSAC (6-DoF)", "occlusion"));
  EXPECT_TRUE(holds("decoupled RANSAC gives lower ATE_z than single RANSAC (6-DoF)", "ice"));
  // Co-RaL: no worse than the better of its two halves, on the stairs and the ice. Under occlusion it trails
  // leg by 0.014 m (0.108 against 0.093), yet stays close to it (the occlusion claim below).
  for (const char* scenario : {"stairs", "ice"})
    EXPECT_TRUE(holds("coral is no worse than the better of leg and radar in ATE_t", scenario)) << scenario;
  // Rolling contact: lower ATE_t than point contact.
  EXPECT_TRUE(holds("rolling contact gives lower ATE_t than point contact", "stairs"));
  EXPECT_TRUE(holds("rolling contact gives lower ATE_t than point contact", "occlusion"));
  // Occlusion: coral stays with the legs while the radar drifts. Slip: coral stays with the radar.
  EXPECT_TRUE(holds("under radar occlusion coral stays close to leg while radar drifts", "occlusion"));
  EXPECT_TRUE(holds("under foot slip coral stays close to radar while leg drifts", "ice"));
}

// The tables come out with every cell the short runs measure, and `coral ablate` itself runs them in
// parallel processes and writes its files.
TEST(PaperClaims, AblateWritesTheTablesFromParallelRuns) {
  EXPECT_EQ(ablation().table2.rows.size(), 3u * 5u);
  EXPECT_EQ(ablation().table3.rows.size(), 3u);
  EXPECT_EQ(ablation().table4.rows.size(), 3u * 2u);
  const test::ScratchDir dir("test_ablate");
  const fs::path out = dir / "out", log = dir / "ablate.log";
  const std::string command = std::string(CORAL_BINARY) + " ablate --scenarios stairs,occlusion --duration 6 --jobs 2 --out " +
                              out.string() + " > " + log.string() + " 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << test::slurp(log);
  for (const char* file : {"tables.md", "claims.md", "table2.csv", "table2.tex", "table3.csv", "table4.tex"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream tables(out / "tables.md");
  const std::string text((std::istreambuf_iterator<char>(tables)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("stairs / ATE_t"), std::string::npos);
  EXPECT_NE(text.find("occlusion / ATE_z"), std::string::npos);
  EXPECT_NE(text.find("None: every run ended"), std::string::npos);
  // Collected half-finished (one run's exit status and scores gone, as while it still runs): the tables come
  // from the rest, and the run that has not ended is named.
  fs::remove(out / "runs/occlusion-21/exit_code");
  fs::remove(out / "runs/occlusion-21/metrics.csv");
  const std::string collect = std::string(CORAL_BINARY) + " ablate --collect " + out.string() + " > /dev/null 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(collect.c_str())), 1);
  std::ifstream collected(out / "tables.md");
  const std::string half((std::istreambuf_iterator<char>(collected)), std::istreambuf_iterator<char>());
  EXPECT_NE(half.find("- occlusion seed 21: not finished; did not end, left out"), std::string::npos) << half;
  EXPECT_NE(half.find("stairs / ATE_t"), std::string::npos);
  EXPECT_NE(half.find("| occlusion / ATE_t |  |  |  |  |  |"), std::string::npos);  // no seed of it ended
  // A scenario that does not exist is bad input: exit 2 before any job starts.
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(CORAL_BINARY) + " ablate --scenarios nowhere --out " + out.string() +
                                     "-bad > /dev/null 2>&1").c_str())),
            2);
}

}  // namespace
}  // namespace coral
