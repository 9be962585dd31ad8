// `coral run` end to end on a short run: the folder it writes, reading its metrics back, its exit codes on
// bad input (unknown method, a used output folder, a bad variant), and an interrupted run resumed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "estimator/odometry_methods.hpp"
#include "experiments/record_run.hpp"
#include "experiments/scenario_run.hpp"
#include "messages/dataset.hpp"
#include "sim/scenario.hpp"
#include "common/source_paths.hpp"
#include "tests/interrupted_child.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

namespace fs = std::filesystem;

int coral(const std::string& arguments) {
  return test::exitStatus(std::string(CORAL_BINARY) + " " + arguments + " > /dev/null 2>&1");
}

TEST(CoralRun, WritesTheRunFolderAndItsMetricsReadBack) {
  const test::ScratchDir dir("test_run");
  const fs::path out = dir / "out";
  const std::string scenario = coral::scenariosDir().string() + "/stairs.yaml";
  ASSERT_EQ(coral("run " + scenario + " --duration 5 --methods leg,coral --variants radar-6dof --out " + out.string()), 0);
  for (const char* file : {"report.md", "metrics.csv", "seed-3/ground_truth.tum", "seed-3/estimates/leg.tum",
                           "seed-3/estimates/coral.tum", "seed-3/estimates/radar-6dof.tum", "seed-3/metrics/coral.json",
                           "seed-3/plots/trajectories_top.png", "seed-3/plots/ate.svg"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::string name;
  const auto scores = experiments::readMetricsCsv((out / "metrics.csv").string(), &name);
  EXPECT_EQ(name, "stairs");
  ASSERT_EQ(scores.size(), 3u);
  for (const auto& s : scores) {
    EXPECT_TRUE(s.ok) << s.variant << ": " << s.error;
    EXPECT_GT(s.poses, 50u);
    EXPECT_LT(s.ate_t, 1.0) << s.variant;
  }
  // The same folder again is refused (nothing already written is lost), and accepted with --force.
  EXPECT_EQ(coral("run " + scenario + " --duration 2 --methods leg --out " + out.string()), 2);
  EXPECT_TRUE(fs::exists(out / "seed-3/estimates/coral.tum"));
  // Bad methods and variants are bad input, found before anything is simulated.
  EXPECT_EQ(coral("run " + scenario + " --methods legs --out " + out.string() + "-a"), 2);
  EXPECT_EQ(coral("run " + scenario + " --variants radar-point --out " + out.string() + "-b"), 2);
  EXPECT_FALSE(fs::exists(out.string() + "-a"));
}

// Numbers that CLI11 would take but mean nothing here are bad input (exit 2) before anything runs: a NaN
// duration (which simulated 0 s and exited 0), a negative seed (which became 2^64-1) and one past 64 bits.
TEST(CoralRun, RefusesNonFiniteDurationsAndSeedsOutsideSixtyFourBits) {
  const std::string scenario = coral::scenariosDir().string() + "/flat_loop.yaml";
  const test::ScratchDir dir("test_run_bad_numbers");
  const fs::path out = dir / "out";
  for (const std::string command : {"sim", "run"}) {
    EXPECT_EQ(coral(command + " " + scenario + " --duration nan --out " + out.string()), 2) << command;
    EXPECT_EQ(coral(command + " " + scenario + " --duration inf --out " + out.string()), 2) << command;
    EXPECT_EQ(coral(command + " " + scenario + " --duration -1 --out " + out.string()), 2) << command;
    EXPECT_EQ(coral(command + " " + scenario + " --seed -1 --out " + out.string()), 2) << command;
    EXPECT_EQ(coral(command + " " + scenario + " --seed 18446744073709551616 --out " + out.string()), 2) << command;
  }
  EXPECT_FALSE(fs::exists(out)) << "a refused command wrote its output folder";
}

// The scenario file's `estimate:` section is coral run's: coral sim reads the file with it, coral run
// estimates with the section's methods when its command line names none.
TEST(CoralRun, EstimatesWithTheScenarioFilesMethods) {
  const test::ScratchDir dir("run_estimate_section");
  {
    std::ofstream yaml(dir / "estimate.yaml");
    yaml << test::scenarioHead("estimate-section") << "    - straight: {length: 8}\nestimate: {methods: [leg]}\n";
  }
  const std::string scenario = (dir / "estimate.yaml").string();
  EXPECT_EQ(coral("sim " + scenario + " --duration 1 --quiet --out " + (dir / "sim").string()), 0);
  ASSERT_EQ(coral("run " + scenario + " --duration 2 --quiet --no-plots --out " + (dir / "run").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "run/seed-1/estimates/leg.tum"));
  EXPECT_FALSE(fs::exists(dir / "run/seed-1/estimates/coral.tum"));
}

// A fall reaches stderr even with --quiet (before, --quiet printed only "wrote ..." and exit 1).
TEST(CoralRun, QuietStillReportsAFallOnStderr) {
  const test::ScratchDir dir("test_run_quiet_fall");
  {
    std::ofstream yaml(dir / "pillar.yaml");
    yaml << "name: pillar-in-the-way\nseed: 1\nduration: 5\nspeed: 0.85\nroute:\n  width: 2.0\n  segments:\n"
            "    - straight: {length: 8}\nsurroundings:\n  - pillar: {s: 2.5, offset: 0, radius: 0.4, height: 2}\n";
  }
  const std::string command = std::string(CORAL_BINARY) + " run " + (dir / "pillar.yaml").string() +
                              " --methods leg --quiet --no-plots --out " + (dir / "out").string() + " 2> " +
                              (dir / "stderr.txt").string() + " > /dev/null";
  EXPECT_EQ(test::exitStatus(command), 1);
  const std::string text = test::slurp(dir / "stderr.txt");
  EXPECT_NE(text.find("fell at"), std::string::npos) << text;
  EXPECT_NE(text.find("pillar"), std::string::npos) << text;
}

// The bits of a double, so that NaN compares equal to the same NaN (a dropped encoder).
std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

void expectSamePoses(const std::vector<msg::PoseStamped>& a, const std::vector<msg::PoseStamped>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double x[] = {a[k].t, a[k].position.x(), a[k].position.y(), a[k].position.z(), a[k].orientation.w(),
                        a[k].orientation.x(), a[k].orientation.y(), a[k].orientation.z()};
    const double y[] = {b[k].t, b[k].position.x(), b[k].position.y(), b[k].position.z(), b[k].orientation.w(),
                        b[k].orientation.x(), b[k].orientation.y(), b[k].orientation.z()};
    for (int i = 0; i < 8; ++i) ASSERT_EQ(bits(x[i]), bits(y[i])) << what << " pose " << k << " value " << i;
  }
}

// coral run hands the recorded dataset and ground truth to the estimators in memory: they must be what the
// folder reads back, bit for bit (or `coral estimate` on the folder would disagree with `coral run`).
TEST(CoralRun, HandsOnInMemoryTheDatasetItsFolderReadsBack) {
  const test::ScratchDir out("run_in_memory");
  sim::Scenario scenario = sim::loadScenario(coral::scenariosDir().string() + "/actors.yaml");
  scenario.duration = 3.0;
  scenario.faults.push_back(sim::FaultSpec{});  // a dropped encoder: NaN in memory as in the file
  scenario.faults.back().type = sim::FaultType::EncoderDropout;
  scenario.faults.back().start = 1.0;
  scenario.faults.back().end = 1.5;
  scenario.faults.back().joints = {"FL_knee"};
  const experiments::RecordedRun run = experiments::recordRun(scenario, out.path().string(), {}, /*keep_dataset=*/true);
  ASSERT_TRUE(run.dataset);
  const msg::Dataset& kept = *run.dataset;
  const msg::Dataset read = msg::readDataset(out.path().string());
  EXPECT_EQ(kept.directory, read.directory);
  EXPECT_EQ(kept.urdf_path, read.urdf_path);
  EXPECT_EQ(kept.meta.sensors, read.meta.sensors);
  expectSamePoses(kept.ground_truth, read.ground_truth, "ground truth");
  ASSERT_EQ(kept.radar.size(), read.radar.size());
  std::size_t points = 0;
  for (std::size_t k = 0; k < kept.radar.size(); ++k) {
    ASSERT_EQ(bits(kept.radar[k].t), bits(read.radar[k].t));
    ASSERT_EQ(kept.radar[k].points.size(), read.radar[k].points.size());
    for (std::size_t i = 0; i < kept.radar[k].points.size(); ++i, ++points) {
      const msg::RadarPoint &a = kept.radar[k].points[i], &b = read.radar[k].points[i];
      for (int c = 0; c < 3; ++c) ASSERT_EQ(bits(a.position[c]), bits(b.position[c]));
      ASSERT_EQ(bits(a.doppler), bits(b.doppler));
      ASSERT_EQ(bits(a.intensity), bits(b.intensity));
    }
  }
  EXPECT_GT(points, 100u);
  ASSERT_EQ(kept.imu.size(), read.imu.size());
  for (std::size_t k = 0; k < kept.imu.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(bits(kept.imu[k].gyro[c]), bits(read.imu[k].gyro[c]));
      ASSERT_EQ(bits(kept.imu[k].accel[c]), bits(read.imu[k].accel[c]));
    }
  ASSERT_EQ(kept.joints.size(), read.joints.size());
  std::size_t dropped = 0;
  for (std::size_t k = 0; k < kept.joints.size(); ++k) {
    ASSERT_EQ(bits(kept.joints[k].t), bits(read.joints[k].t));
    for (int j = 0; j < msg::kJoints; ++j) {
      ASSERT_EQ(bits(kept.joints[k].position[j]), bits(read.joints[k].position[j])) << "joint sample " << k;
      ASSERT_EQ(bits(kept.joints[k].velocity[j]), bits(read.joints[k].velocity[j])) << "joint sample " << k;
      ASSERT_EQ(kept.joints[k].valid[j], read.joints[k].valid[j]);
      dropped += !kept.joints[k].valid[j];
    }
  }
  EXPECT_GT(dropped, 10u);
  ASSERT_EQ(kept.contacts.size(), read.contacts.size());
  for (std::size_t k = 0; k < kept.contacts.size(); ++k) {
    ASSERT_EQ(bits(kept.contacts[k].t), bits(read.contacts[k].t));
    ASSERT_EQ(kept.contacts[k].contact, read.contacts[k].contact);
  }
  EXPECT_GT(run.timing.physics, 0.0);
  EXPECT_EQ(run.timing.steps, run.summary.steps);  // MuJoCo's profiler saw every step, once
}

// The seeds and variants run on threads; one thread or two, the same seed gives the same bits.
TEST(CoralRun, SameBitsOnOneThreadAndOnTwo) {
  const test::ScratchDir out("run_threads");
  sim::Scenario scenario = sim::loadScenario(coral::scenariosDir().string() + "/stairs.yaml");
  experiments::ScenarioRunOptions options;
  options.seeds = {3, 4};
  options.duration = 3.0;
  options.plots = false;
  for (const char* m : {"leg", "coral", "ekf-rio"}) options.variants.push_back(estimator::odometryConfig(m));
  std::map<int, experiments::ScenarioRun> runs;
  for (const int threads : {1, 2}) {
    options.threads = threads;
    fs::create_directories(out / std::to_string(threads));
    runs[threads] = experiments::runScenario(scenario, options, (out / std::to_string(threads)).string());
    EXPECT_EQ(runs[threads].threads, threads);
  }
  for (const std::uint64_t seed : options.seeds)
    for (const char* v : {"leg", "coral", "ekf-rio"}) {
      const std::string tum = "seed-" + std::to_string(seed) + "/estimates/" + v + ".tum";
      const std::string one = test::slurp(out / "1" / tum);
      EXPECT_FALSE(one.empty()) << tum;
      EXPECT_EQ(one, test::slurp(out / "2" / tum)) << tum;
    }
  ASSERT_EQ(runs[1].seeds.size(), 2u);
  ASSERT_EQ(runs[2].seeds.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(runs[1].seeds[k].scores.size(), 3u);
    for (std::size_t v = 0; v < 3; ++v) {
      const experiments::VariantScore &a = runs[1].seeds[k].scores[v], &b = runs[2].seeds[k].scores[v];
      EXPECT_EQ(a.variant, b.variant);
      EXPECT_TRUE(a.ok && b.ok) << a.error << b.error;
      EXPECT_EQ(bits(a.ate_t), bits(b.ate_t));
      EXPECT_EQ(bits(a.rte_t), bits(b.rte_t));
      EXPECT_EQ(bits(a.ate_z), bits(b.ate_z));
    }
  }
}

// A variant without a score (here: 0.2 s of data, too little for the leg method) has empty metrics in
// metrics.csv, never 0, and the reason in `error`; read back, they are NaN.
TEST(CoralRun, AFailedVariantHasEmptyMetrics) {
  const test::ScratchDir dir("test_run_failed_variant");
  const fs::path out = dir / "out";
  const std::string scenario = coral::scenariosDir().string() + "/flat_loop.yaml";
  ASSERT_EQ(coral("run " + scenario + " --duration 0.2 --methods leg --no-plots --out " + out.string()), 1);
  const std::string csv = test::slurp(out / "metrics.csv");
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row.rfind("flat_loop,1,leg,leg,0,,,,,,,", 0), 0u) << csv;
  const auto scores = experiments::readMetricsCsv((out / "metrics.csv").string());
  ASSERT_EQ(scores.size(), 1u);
  EXPECT_FALSE(scores[0].ok);
  EXPECT_TRUE(std::isnan(scores[0].ate_t));
  EXPECT_FALSE(scores[0].error.empty());
}

// metrics.csv without the estimators' wall times (seconds, frame_median_ms, frame_p95_ms), which no two runs share.
std::string withoutWallTimes(const std::string& csv) {
  std::istringstream in(csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (k < 12 || k > 14) out += fields[k] + (k + 1 < fields.size() ? "," : "");
    out += '\n';
  }
  return out;
}

// SIGINT while the second seed simulates: `coral run` stops with exit 130, every file it wrote is whole (its
// ground truth was a 0-byte file cut at the buffer before), the run folder and the seed say INCOMPLETE and
// why, and there is no metrics.csv to be taken for a result. --resume keeps the first seed as it was, redoes
// the second, and writes the scores of an uninterrupted run.
TEST(CoralRun, AnInterruptedRunLeavesWholeFilesAndAMarkerAndResumes) {
  const test::ScratchDir dir("test_run_interrupted");
  const std::string scenario = coral::scenariosDir().string() + "/flat_loop.yaml";
  const std::vector<std::string> args = {"run", scenario, "--seeds", "2", "--duration", "3", "--methods", "leg,coral",
                                         "--no-plots"};
  std::string line;
  for (const std::string& a : args) line += a + " ";
  const fs::path reference = dir / "reference", out = dir / "interrupted";
  ASSERT_EQ(coral(line + "--out " + reference.string()), 0);
  {
    // On one core (taskset): one thread, so the seeds run one after the other and seed 1 has ended.
    std::vector<std::string> argv = {"/usr/bin/taskset", "-c", "0", CORAL_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--out", out.string()});
    test::Child child(argv, (dir / "stderr.txt").string());
    ASSERT_TRUE(child.waitForFile(out / "seed-2" / "actors.csv")) << child.output();  // the steps have begun
    child.signal(SIGINT);
    EXPECT_EQ(child.wait(), 130) << child.output();
  }
  EXPECT_NE(test::slurp(dir / "stderr.txt").find("interrupted by SIGINT"), std::string::npos);
  EXPECT_NE(test::slurp(out / "INCOMPLETE").find("interrupted by SIGINT in seed-2"), std::string::npos)
      << test::slurp(out / "INCOMPLETE");
  EXPECT_NE(test::slurp(out / "seed-2" / "INCOMPLETE").find("interrupted by SIGINT"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "seed-1" / "INCOMPLETE"));
  EXPECT_FALSE(fs::exists(out / "metrics.csv"));
  EXPECT_FALSE(fs::exists(out / "report.md"));
  EXPECT_FALSE(test::slurp(out / "seed-2" / "ground_truth.tum").empty());
  for (const std::string& broken : test::brokenFiles(out)) ADD_FAILURE() << broken;
  const std::string kept = test::slurp(out / "seed-1" / "metrics" / "seed_run.json");
  ASSERT_FALSE(kept.empty());

  EXPECT_EQ(coral(line + "--resume --force --out " + out.string()), 2);  // --force redoes all: not both
  const test::Result resumed = test::runCoral(line + "--resume --out " + out.string());
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("flat_loop seed 1: kept"), std::string::npos) << resumed.output;
  EXPECT_EQ(test::slurp(out / "seed-1" / "metrics" / "seed_run.json"), kept);
  for (const fs::path& marker : {out / "INCOMPLETE", out / "seed-1" / "INCOMPLETE", out / "seed-2" / "INCOMPLETE"})
    EXPECT_FALSE(fs::exists(marker)) << marker;
  EXPECT_EQ(withoutWallTimes(test::slurp(out / "metrics.csv")),
            withoutWallTimes(test::slurp(reference / "metrics.csv")));
  for (const std::string& broken : test::brokenFiles(out)) ADD_FAILURE() << broken;
}

}  // namespace
}  // namespace coral
