// Sweeps (experiments/sweep_*): seeds as counts, lists and ranges; scenario keys swept through the YAML
// tree and judged by the schema; the tables from the task folders with falls and unfinished runs named
// and left out; the claims as statistics over seeds; the stress claims chosen by faults and terrain; and
// the error-attribution sweep's points, runs and table.
#include <gtest/gtest.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/source_paths.hpp"
#include "experiments/ablation.hpp"
#include "experiments/attribution.hpp"
#include "experiments/claim_statistics.hpp"
#include "experiments/sweep_spec.hpp"
#include "experiments/sweep_study.hpp"
#include "sim/error_mechanisms.hpp"
#include "sim/scenario.hpp"
#include "tests/interrupted_child.hpp"
#include "tests/test_support.hpp"

namespace coral::experiments {
namespace {

namespace fs = std::filesystem;
using namespace coral::test;

std::string scenarioFile(const std::string& name) { return (coral::scenariosDir() / (name + ".yaml")).string(); }

TEST(SweepSpec, SeedsAreACountAListOrARange) {
  EXPECT_EQ(parseSeedSpec("3").seedsFor(7), (std::vector<std::uint64_t>{7, 8, 9}));
  EXPECT_EQ(parseSeedSpec("500-503").seedsFor(7), (std::vector<std::uint64_t>{500, 501, 502, 503}));
  EXPECT_EQ(parseSeedSpec("1,5,9").seedsFor(7), (std::vector<std::uint64_t>{1, 5, 9}));
  EXPECT_EQ(parseSeedSpec("1-3,7").size(), 4u);
  for (const char* bad : {"", "0", "x", "5-3", "1,1", "1,,2", "-4", "2-"})
    EXPECT_THROW(parseSeedSpec(bad), std::invalid_argument) << bad;
}

TEST(SweepSpec, KeysMultiplyIntoPointsWithLabels) {
  const auto points =
      sweepPoints({parseSweepKey("sensors.profile=ideal,realistic"), parseSweepKey("ground.friction=0.5,1,2")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].label, "sensors.profile=ideal ground.friction=0.5");
  EXPECT_EQ(points[5].label, "sensors.profile=realistic ground.friction=2");
  EXPECT_EQ(sweepPoints({}).size(), 1u);
  for (const char* bad : {"sensors.profile", "=ideal", "a..b=1", "a=1,,2"})
    EXPECT_THROW(parseSweepKey(bad), std::invalid_argument) << bad;
}

TEST(SweepSpec, AssignmentsEditTheTreeAndTheSchemaJudgesThem) {
  const std::string text = slurp(scenarioFile("stairs"));
  EXPECT_EQ(applyAssignments(text, {}), text);
  const sim::Scenario s = sim::parseScenario(applyAssignments(text, {{"sensors.profile", "ideal"},
                                                                     {"sensors.mechanisms.radar_multipath", "true"},
                                                                     {"route.segments.1.stairs.rise", "0.18"},
                                                                     {"ground.friction", "0.3"}}),
                                             "edited");
  EXPECT_EQ(s.sensors.profile, "ideal");
  EXPECT_TRUE(s.sensors.mechanisms.radar_multipath);
  EXPECT_FALSE(s.sensors.mechanisms.imu_errors);
  EXPECT_DOUBLE_EQ(s.ground.friction, 0.3);
  EXPECT_EQ(s.name, "stairs");
  // A key the schema does not know, or a wrong value, is the schema's error; a path that cannot be followed ours.
  EXPECT_THROW(sim::parseScenario(applyAssignments(text, {{"sensors.nope", "1"}}), "edited"), sim::ScenarioError);
  EXPECT_THROW(sim::parseScenario(applyAssignments(text, {{"sensors.profile", "fancy"}}), "edited"),
               sim::ScenarioError);
  EXPECT_THROW(applyAssignments(text, {{"route.segments.9.stairs.rise", "0.1"}}), std::invalid_argument);
  EXPECT_THROW(applyAssignments(text, {{"seed.x", "1"}}), std::invalid_argument);
}

TEST(ClaimStatistics, StudentIntervalsCallClaimsHoldingFailingOrUndecided) {
  EXPECT_DOUBLE_EQ(studentT975(1), 12.706);
  EXPECT_DOUBLE_EQ(studentT975(30), 2.042);
  EXPECT_NEAR(studentT975(31), 2.040, 1e-3);
  EXPECT_NEAR(studentT975(120), 1.980, 1e-3);
  EXPECT_NEAR(studentT975(100000), 1.960, 1e-3);
  // d = -1, -2, -3: mean -2, sd 1, half width t(2) / sqrt(3) = 2.484: the interval reaches above zero.
  const PairedDifference wide = pairedDifference({-1, -2, -3});
  EXPECT_EQ(wide.seeds, 3);
  EXPECT_EQ(wide.holding, 3);
  EXPECT_DOUBLE_EQ(wide.mean, -2.0);
  EXPECT_NEAR(wide.high, -2.0 + 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_EQ(verdictOf({wide}), Verdict::Undecided);
  EXPECT_EQ(verdictOf({pairedDifference({-1.0, -1.1, -0.9, -1.05})}), Verdict::Holding);
  EXPECT_EQ(verdictOf({pairedDifference({1.0, 1.1, 0.9})}), Verdict::Failing);
  EXPECT_EQ(verdictOf({pairedDifference({-1.0, -1.1}), pairedDifference({1.0, 1.1})}), Verdict::Failing);
  const PairedDifference one = pairedDifference({-1.0, NAN});
  EXPECT_EQ(one.seeds, 1);
  EXPECT_TRUE(std::isnan(one.low));
  EXPECT_EQ(verdictOf({one}), Verdict::Undecided);
}

TEST(StressClaims, ChosenByFaultsAndTerrainNotByName) {
  EXPECT_TRUE(stressKinds(sim::loadScenario(scenarioFile("stress/occlusion"))).radar);
  EXPECT_TRUE(stressKinds(sim::loadScenario(scenarioFile("stress/dropout"))).radar);
  EXPECT_TRUE(stressKinds(sim::loadScenario(scenarioFile("stress/clutter"))).radar);
  EXPECT_TRUE(stressKinds(sim::loadScenario(scenarioFile("stress/ice"))).slip);
  const std::string stairs = slurp(scenarioFile("stairs"));
  const StressKinds named =
      stressKinds(sim::parseScenario(applyAssignments(stairs, {{"name", "ice_occlusion_slip"}}), "x"));
  EXPECT_FALSE(named.radar);
  EXPECT_FALSE(named.slip);
  EXPECT_TRUE(stressKinds(sim::parseScenario(applyAssignments(stairs, {{"ground.friction", "0.3"}}), "x")).slip);
}

// One task folder as `coral run` leaves it: exit_code, metrics.csv (two variants), and a summary that may fall.
void fakeRun(const fs::path& folder, std::uint64_t seed, int code, double leg, double radar, bool fell) {
  std::string csv;
  for (const std::string& c : metricsColumns()) csv += (csv.empty() ? "" : ",") + c;
  csv += "\n";
  for (const auto& [variant, ate] : {std::pair{"leg", leg}, std::pair{"leg-point", radar}}) {
    const std::string a = std::to_string(ate);
    csv +=
        "stairs," + std::to_string(seed) + "," + variant + ",leg,1," + a + ",1," + a + ",1," + a + ",1,10,0.1,0,0,\n";
  }
  std::ofstream(folder / "metrics.csv") << csv;
  std::ofstream(folder / "exit_code") << code << "\n";
  fs::create_directories(folder / ("seed-" + std::to_string(seed)));
  std::ofstream(folder / ("seed-" + std::to_string(seed)) / "summary.json")
      << (fell ? R"({"fell": true, "fall": {"time_s": 2.5, "s_m": 1.25, "reason": "trunk tilted over"}})"
               : R"({"fell": false})");
}

TEST(SweepResults, FallsAndUnfinishedRunsAreNamedAndLeftOutOfTheMeans) {
  const ScratchDir scratch("test_sweep_falls");
  const fs::path& out = scratch.path();
  SweepRequest request;
  request.scenarios = {scenarioFile("stairs")};
  request.seeds = parseSeedSpec("1-5");
  request.methods = {"leg"};
  request.coral = "coral";
  const SweepPlan plan = planSweep(request, out.string());
  ASSERT_EQ(plan.tasks.size(), 5u);
  fakeRun(out / plan.tasks[0].folder, 1, 0, 1.0, 2.0, false);
  fakeRun(out / plan.tasks[1].folder, 2, 0, 3.0, 4.0, false);
  fakeRun(out / plan.tasks[2].folder, 3, 1, 100.0, 1.0, true);  // fell: its numbers must not reach the means
  // Task 3 never ended; task 4 ended without an exit status, and sacct said why.
  std::ofstream(out / plan.tasks[4].folder / "slurm_state") << "NODE_FAIL\n";
  StudyOutcome o = collectStudy(out.string(), {});
  EXPECT_EQ(o.failed, 1u);
  EXPECT_EQ(o.missing, 2u);
  const std::string tables = slurp(out / "tables.md");
  EXPECT_NE(tables.find("| stairs / ATE_t |  |  | 2.000 ± 1.414 [2 of 5 seeds] |"), std::string::npos) << tables;
  EXPECT_NE(tables.find("stairs seed 3: fell at t = 2.50 s, s = 1.25 m: trunk tilted over; left out of the means"),
            std::string::npos)
      << tables;
  EXPECT_NE(tables.find("stairs seed 4: not finished; did not end, left out"), std::string::npos);
  EXPECT_NE(tables.find("stairs seed 5: ended without an exit status (Slurm: NODE_FAIL); did not end, left out"),
            std::string::npos);
  const std::string claims = slurp(out / "claims.md");
  EXPECT_NE(claims.find("rolling contact gives lower ATE_t than point contact"), std::string::npos) << claims;
  EXPECT_NE(claims.find("holds on 2 of 2 seeds"), std::string::npos) << claims;
  EXPECT_NE(claims.find("seed 3: fell at"), std::string::npos);
  EXPECT_NE(slurp(out / "table2.csv").find("stairs / ATE_t,Leg,2,"), std::string::npos);
  // Asked for, the fall counts (and stays marked).
  StudyOptions include;
  include.include_failed = true;
  collectStudy(out.string(), include);
  EXPECT_NE(slurp(out / "tables.md").find("34.667 ± 56.589 [3 of 5 seeds]"), std::string::npos)
      << slurp(out / "tables.md");
  EXPECT_NE(slurp(out / "claims.md").find("seed 3: fell at t = 2.50 s, s = 1.25 m: trunk tilted over (counted)"),
            std::string::npos);
}

// --resume keeps a task only when its folder holds a run that ended (exit 0 or 1, no INCOMPLETE) of the
// same command line and scenario; any other task's folder is emptied for the rerun.
TEST(SweepPlan, ResumeKeepsOnlyTasksThatEndedWithTheSameCommandLine) {
  const ScratchDir scratch("test_sweep_resume_plan");
  const fs::path& out = scratch.path();
  SweepRequest request;
  request.scenarios = {scenarioFile("stairs")};
  request.seeds = parseSeedSpec("1-5");
  request.methods = {"leg"};
  request.coral = "coral";
  const SweepPlan first = planSweep(request, out.string());
  fakeRun(out / first.tasks[0].folder, 1, 0, 1.0, 2.0, false);  // ended
  fakeRun(out / first.tasks[1].folder, 2, 1, 1.0, 2.0, true);   // ended with a fall: kept as well
  fakeRun(out / first.tasks[2].folder, 3, 130, 1.0, 2.0, false);  // interrupted
  fakeRun(out / first.tasks[3].folder, 4, 0, 1.0, 2.0, false);
  std::ofstream(out / first.tasks[3].folder / "INCOMPLETE") << "running\n";  // exited, yet never finished
  // Task 4 never ended.
  const SweepPlan resumed = planSweep(request, out.string(), true);
  EXPECT_EQ(resumed.kept, (std::vector<char>{1, 1, 0, 0, 0}));
  EXPECT_TRUE(fs::exists(out / resumed.tasks[0].folder / "metrics.csv"));
  EXPECT_FALSE(fs::exists(out / resumed.tasks[2].folder / "metrics.csv"));  // emptied for the rerun
  EXPECT_FALSE(fs::exists(out / resumed.tasks[3].folder / "INCOMPLETE"));
  EXPECT_TRUE(fs::exists(out / resumed.tasks[2].folder / "scenario.yaml"));
  // Another command line (a duration) keeps nothing, and neither does a changed scenario.
  request.duration = 5.0;
  EXPECT_EQ(planSweep(request, out.string(), true).kept, std::vector<char>(5, 0));
  request.duration.reset();
  fakeRun(out / first.tasks[0].folder, 1, 0, 1.0, 2.0, false);
  planSweep(request, out.string());  // the first command line again in sweep.json
  fakeRun(out / first.tasks[0].folder, 1, 0, 1.0, 2.0, false);
  std::ofstream(out / first.tasks[0].folder / "scenario.yaml", std::ios::app) << "# edited\n";
  EXPECT_EQ(planSweep(request, out.string(), true).kept[0], 0);
}

// A sweep's runs skip their plots unless asked (its product is the tables); the choice is in sweep.json, so
// --collect and --resume read it back, and a sweep.json written before the key existed meant plots.
TEST(SweepPlan, RunsSkipTheirPlotsUnlessAsked) {
  const ScratchDir scratch("test_sweep_plots");
  SweepRequest request;
  request.scenarios = {scenarioFile("stairs")};
  request.methods = {"leg"};
  request.coral = "coral";
  auto argvOf = [&](const SweepRequest& r) { return planSweep(r, scratch.path().string()).tasks.at(0).argv; };
  const std::vector<std::string> plain = argvOf(request);
  EXPECT_NE(std::find(plain.begin(), plain.end(), "--no-plots"), plain.end());
  request.plots = true;
  const std::vector<std::string> plotted = argvOf(request);
  EXPECT_EQ(std::find(plotted.begin(), plotted.end(), "--no-plots"), plotted.end());
  nlohmann::json plan = nlohmann::json::parse(slurp(scratch / "sweep.json"));
  EXPECT_TRUE(plan.at("request").at("plots").get<bool>());
  plan.at("request").erase("plots");
  std::ofstream(scratch / "sweep.json") << plan.dump();
  EXPECT_TRUE(readSweepPlan(scratch.path().string()).request.plots);
}

TEST(Attribution, PointsSwitchExactlyTheMechanismsAsked) {
  const std::vector<SweepPoint> points = attributionPoints();
  const auto& table = sim::mechanismTable();
  // ideal, each mechanism alone, the realistic profile as it stands, every mechanism on.
  ASSERT_EQ(points.size(), table.size() + 3);
  const std::string text = slurp(scenarioFile("stairs"));
  for (std::size_t p = 0; p < points.size(); ++p) {
    const sim::Scenario s = sim::parseScenario(applyAssignments(text, points[p].assignments), points[p].label);
    const bool all = p + 1 == points.size(), profile = p + 2 == points.size();
    EXPECT_EQ(s.sensors.profile, all || profile ? "realistic" : "ideal") << points[p].label;
    for (std::size_t m = 0; m < table.size(); ++m) {
      const bool expected = profile ? sim::ErrorMechanisms::realistic().*table[m].flag : all || p == m + 1;
      EXPECT_EQ(s.sensors.mechanisms.*table[m].flag, expected) << points[p].label << " " << table[m].name;
    }
  }
  EXPECT_EQ(points[1].label, std::string(table[0].name));
  EXPECT_EQ(attributionPoints({"radar_multipath"}).size(), 4u);
  EXPECT_THROW(attributionPoints({"gremlins"}), std::invalid_argument);
}

// coral attribute end to end on a short run: one task per point, each with the profile and switches asked
// for, the table method x point, and the table of the mechanisms' figures per point.
TEST(Attribution, CoralAttributeRunsEachPointAndWritesTheTable) {
  const ScratchDir scratch("test_sweep_attribute");
  const fs::path out = scratch / "out";
  const Result attribute =
      runCoral("attribute stairs --mechanisms radar_multipath,imu_errors --duration 2 --jobs 2 --out " + out.string());
  ASSERT_EQ(attribute.status, 0) << attribute.output;
  const std::string csv = slurp(out / "attribution-stairs.csv");
  for (const char* column : {"ideal", "radar_multipath", "imu_errors", "realistic", "all"})
    for (const char* row : {"coral / ATE_t", "ekf-rio / ATE_z", "leg / ATE_t"})
      EXPECT_NE(csv.find(std::string(row) + "," + column + ","), std::string::npos) << row << " " << column << "\n"
                                                                                    << csv;
  EXPECT_NE(slurp(out / "attribution.md").find("| method / metric | ideal | radar_multipath | imu_errors | realistic | all |"),
            std::string::npos);
  // What each mechanism left in the recordings, from the tasks' frontends.json: no multipath point without it.
  const std::string figures = slurp(out / "mechanism-figures-stairs.csv");
  EXPECT_NE(figures.find("multipath share of radar points,ideal,0,"), std::string::npos) << figures;
  EXPECT_NE(figures.find("multipath share of radar points,radar_multipath,"), std::string::npos);
  EXPECT_NE(figures.find("contact samples disagreeing (share),all,"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "runs/stairs-all-3/seed-3/frontends.json"));
  const sim::Scenario ideal = sim::loadScenario((out / "runs/stairs-ideal-3/scenario.yaml").string());
  const sim::Scenario alone = sim::loadScenario((out / "runs/stairs-imu_errors-3/scenario.yaml").string());
  const sim::Scenario all = sim::loadScenario((out / "runs/stairs-all-3/scenario.yaml").string());
  EXPECT_EQ(ideal.sensors.profile, "ideal");
  EXPECT_FALSE(ideal.sensors.mechanisms.imu_errors);
  EXPECT_TRUE(alone.sensors.mechanisms.imu_errors);
  EXPECT_FALSE(alone.sensors.mechanisms.radar_multipath);
  EXPECT_EQ(all.sensors.profile, "realistic");
  EXPECT_TRUE(all.sensors.mechanisms.contact_detector);
  // Each task ran the scenario file of its own folder.
  EXPECT_NE(slurp(out / "sweep.json").find("runs/stairs-imu_errors-3/scenario.yaml"), std::string::npos);
}

// coral ablate --set: one task per value, the value a column of the tables; bad keys and seeds are bad input.
TEST(SweepCommand, SetSweepsAKeyIntoAColumnAndBadInputExitsTwo) {
  const ScratchDir scratch("test_sweep_set");
  const fs::path out = scratch / "out";
  const Result ablate =
      runCoral("ablate --scenarios stairs --set sensors.profile=ideal,realistic --duration 2 --jobs 2 --out " +
               out.string());
  ASSERT_EQ(ablate.status, 0) << ablate.output;
  const std::string csv = slurp(out / "table2.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "row,sensors.profile,column,value,spread,paper,note");
  EXPECT_NE(csv.find("stairs / ATE_t,ideal,Ours,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("stairs / ATE_t,realistic,Ours,"), std::string::npos);
  EXPECT_NE(slurp(out / "claims.md").find("stairs (sensors.profile=ideal)"), std::string::npos);
  EXPECT_EQ(sim::loadScenario((out / "runs/stairs-sensors.profile=ideal-3/scenario.yaml").string()).sensors.profile,
            "ideal");
  const std::string bad = std::string(CORAL_BINARY) + " ablate --scenarios stairs --out " + out.string() + "-bad ";
  EXPECT_EQ(exitStatus(bad + "--set sensors.nope=1 > /dev/null 2>&1"), 2);
  EXPECT_TRUE(fs::is_empty(out.string() + "-bad"));  // judged before anything was written
  EXPECT_EQ(exitStatus(bad + "--seeds 5-3 > /dev/null 2>&1"), 2);
  EXPECT_EQ(exitStatus(bad + "--seeds 3 --executor cloud > /dev/null 2>&1"), 2);
  EXPECT_EQ(exitStatus(bad + "--no-wait > /dev/null 2>&1"), 2);
  EXPECT_EQ(exitStatus(std::string(CORAL_BINARY) + " ablate --collect " + out.string() + "-nowhere > /dev/null 2>&1"),
            2);
}

// The pids of the running children of `pid` (Linux: /proc/<pid>/task/<pid>/children).
std::vector<pid_t> childrenOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  std::vector<pid_t> pids;
  for (pid_t p; in >> p;) pids.push_back(p);
  return pids;
}

// SIGINT to coral ablate's parent alone, while its second task simulates: the parent forwards it at once,
// waits for the task (no process outlives it, by pid: this test is the subreaper that would adopt an
// orphan), exits 130 without tables, and marks the sweep and the task; every file is whole; --collect
// names the task as interrupted; --resume keeps the first task as it was, redoes the second, and gives the
// metrics.csv of an uninterrupted sweep, byte for byte.
TEST(SweepCommand, AnInterruptedSweepStopsItsTasksMarksThemAndResumes) {
  ASSERT_EQ(::prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
  const ScratchDir dir("test_sweep_interrupted");
  const std::vector<std::string> args = {"ablate", "--scenarios", "stairs", "--seeds", "2", "--duration", "2",
                                         "--jobs", "1"};
  std::string line;
  for (const std::string& a : args) line += a + " ";
  const fs::path reference = dir / "reference", out = dir / "interrupted";
  const Result uninterrupted = runCoral(line + "--out " + reference.string());
  ASSERT_EQ(uninterrupted.status, 0) << uninterrupted.output;
  {
    std::vector<std::string> argv = {CORAL_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--out", out.string()});
    Child parent(argv, (dir / "stderr.txt").string());
    ASSERT_TRUE(parent.waitForOutput("[1/2] stairs seed 3: done")) << parent.output();
    ASSERT_TRUE(parent.waitForFile(out / "runs/stairs-4/seed-4/actors.csv"));
    const std::vector<pid_t> tasks = childrenOf(parent.pid());
    ASSERT_EQ(tasks.size(), 1u);
    parent.signal(SIGINT);
    EXPECT_EQ(parent.wait(), 130) << parent.output();
    EXPECT_EQ(::kill(tasks[0], 0), -1) << "the task's process " << tasks[0] << " outlived the sweep";
    int status = 0;
    EXPECT_EQ(::waitpid(-1, &status, WNOHANG), -1) << "a process of the sweep was left behind";
  }
  EXPECT_NE(slurp(out / "INCOMPLETE").find("interrupted by SIGINT: of 2 runs, 1 ended, 1 were interrupted and 0 never"),
            std::string::npos)
      << slurp(out / "INCOMPLETE");
  EXPECT_EQ(slurp(out / "runs/stairs-4/exit_code"), "130\n");
  EXPECT_NE(slurp(out / "runs/stairs-4/INCOMPLETE").find("interrupted by SIGINT in seed-4"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "tables.md"));
  for (const std::string& broken : brokenFiles(out)) ADD_FAILURE() << broken;

  const Result collected = runCoral("ablate --collect " + out.string());
  EXPECT_EQ(collected.status, 1) << collected.output;
  EXPECT_NE(slurp(out / "tables.md").find("stairs seed 4: interrupted by SIGINT (exit 130); left out"),
            std::string::npos)
      << slurp(out / "tables.md");
  const std::string kept_log = slurp(out / "runs/stairs-3/coral-run.log");
  const Result resumed = runCoral(line + "--resume --out " + out.string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("1 of 2 runs kept"), std::string::npos) << resumed.output;
  EXPECT_EQ(slurp(out / "runs/stairs-3/coral-run.log"), kept_log);
  EXPECT_EQ(slurp(out / "metrics.csv"), slurp(reference / "metrics.csv"));
  for (const fs::path& marker : {out / "INCOMPLETE", out / "runs/stairs-4/INCOMPLETE"})
    EXPECT_FALSE(fs::exists(marker)) << marker;
}

}  // namespace
}  // namespace coral::experiments
