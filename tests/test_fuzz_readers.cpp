// Seeded fuzzing of every reader through the `coral` binary: the scenario YAML (coral sim), the dataset
// (coral estimate), TUM trajectories (coral eval) and ROS 1 bags (coral import). Each case mutates one of the
// repository's own valid inputs and runs `coral` in a fresh working folder under a time and a memory limit.
// Bad input must end as bad input: exit 0, 1 or 2 in time, no signal, and nothing written outside --out.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "test_support.hpp"
#include "common/source_paths.hpp"
#include "fuzz_mutators.hpp"

namespace fs = std::filesystem;
using coral::test::Mutator;
using coral::test::Rng;

namespace {

// Per case. A valid input takes 0.1-0.3 s; the limits leave room for a loaded machine but catch the
// unbounded inputs (a long route, a deep alias tree) that would run for minutes or take gigabytes.
constexpr double kCaseSeconds = 20.0;
constexpr rlim_t kCaseBytes = rlim_t{3} << 30;  // address space (RLIMIT_AS): MuJoCo and Ceres map ~0.5 GB
// Cases per reader: a few hundred in all within about a minute on two cores.
constexpr int kScenarioCases = 200;
constexpr int kDatasetCases = 200;
constexpr int kTumCases = 200;
constexpr int kBagCases = 150;

struct Outcome {
  bool exited = false;
  int code = -1;    // exit code, or the signal that ended it
  bool timed_out = false;
  double seconds = 0.0;
};

// Runs `coral args...` in `work`, its output to `log`, under the limits; kills it at the time limit.
Outcome runCase(const fs::path& work, const fs::path& log, const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    const rlimit as{kCaseBytes, kCaseBytes};
    setrlimit(RLIMIT_AS, &as);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0 || chdir(work.c_str()) != 0) _exit(127);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(CORAL_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(CORAL_BINARY, argv.data());
    _exit(127);
  }
  Outcome o;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r == pid) break;
    if (o.seconds > kCaseSeconds) {
      o.timed_out = true;
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  o.exited = WIFEXITED(status);
  o.code = o.exited ? WEXITSTATUS(status) : WTERMSIG(status);
  return o;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void writeAll(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

// What went wrong with one case, or "" when it ended as bad input should.
std::string verdict(const Outcome& o, const fs::path& work) {
  if (o.timed_out) return "no exit within " + std::to_string(kCaseSeconds) + " s";
  if (!o.exited) return "killed by signal " + std::to_string(o.code);
  if (o.code > 2) return "exit " + std::to_string(o.code);
  for (const auto& entry : fs::directory_iterator(work)) {
    if (entry.path().filename() != "out") return "wrote " + entry.path().filename().string() + " outside --out";
  }
  return "";
}

class FuzzReaders : public ::testing::Test {
 protected:
  // The valid inputs the cases start from: a 2 s recording of the flat loop, its estimate, and its bag.
  static void SetUpTestSuite() {
    dir_.emplace("fuzz_readers");
    const auto scenario = coral::scenariosDir() / "flat_loop.yaml";
    const auto sim = coral::test::runCoral("sim " + scenario.string() + " --duration 2 --quiet --out " +
                                           (*dir_ / "run").string());
    ASSERT_EQ(sim.status, 0) << sim.output;
    const auto est = coral::test::runCoral("estimate " + (*dir_ / "run").string() + " --method coral --out " +
                                           (*dir_ / "est").string());
    ASSERT_EQ(est.status, 0) << est.output;
    const auto bag = coral::test::runCoral("export " + (*dir_ / "run").string() + " --bag " +
                                           (*dir_ / "run.bag").string());
    ASSERT_EQ(bag.status, 0) << bag.output;
  }
  static void TearDownTestSuite() { dir_.reset(); }

  // Runs `cases` cases: each draws a mutator, lets `prepare` write the mutated input under `input` and
  // return coral's arguments, then runs it in an empty `work`. A case that passed is removed at once (the
  // cases would fill the disk); a failed one stays until the suite ends, and its log is printed. The cases
  // are seeded: rerunning the test redoes them.
  template <typename Prepare>
  void fuzz(const std::string& reader, int cases, std::uint64_t seed, const std::vector<Mutator>& mutators,
            Prepare prepare) {
    Rng rng(seed);
    int failures = 0;
    std::map<int, int> exits;  // how the cases ended, printed to show they reach past the first check
    for (int i = 0; i < cases; ++i) {
      const Mutator& m = coral::test::pick(rng, mutators);
      const fs::path root = *dir_ / (reader + "_" + std::to_string(i));
      fs::create_directories(root / "input");
      fs::create_directories(root / "work");
      const std::vector<std::string> args = prepare(rng, m, root / "input");
      const Outcome o = runCase(root / "work", root / "log.txt", args);
      const std::string why = verdict(o, root / "work");
      if (o.exited) ++exits[o.code];
      if (why.empty()) {
        fs::remove_all(root);
        continue;
      }
      ++failures;
      ADD_FAILURE() << reader << " case " << i << " (" << m.name << "): " << why << "; its log:\n"
                    << readAll(root / "log.txt").substr(0, 2000);
    }
    std::cout << reader << ": " << cases << " cases;";
    for (const auto& [code, n] : exits) std::cout << " exit " << code << ": " << n;
    std::cout << "\n";
    EXPECT_EQ(failures, 0) << reader << ": " << failures << " of " << cases << " cases failed";
  }

  static inline std::optional<coral::test::ScratchDir> dir_;
};

TEST_F(FuzzReaders, ScenarioYaml) {
  std::vector<fs::path> seeds;
  for (const auto& e : fs::directory_iterator(coral::scenariosDir())) {
    if (e.path().extension() == ".yaml") seeds.push_back(e.path());
  }
  std::sort(seeds.begin(), seeds.end());
  ASSERT_FALSE(seeds.empty());
  const auto mutators = coral::test::yamlMutators();
  fuzz("scenario", kScenarioCases, 17, mutators, [&](Rng& rng, const Mutator& m, const fs::path& in) {
    const fs::path& seed = coral::test::pick(rng, seeds);
    writeAll(in / seed.filename(), m.apply(rng, readAll(seed)));
    return std::vector<std::string>{"sim", (in / seed.filename()).string(), "--duration", "0.1", "--quiet",
                                    "--out", "out"};
  });
}

TEST_F(FuzzReaders, Dataset) {
  // The files readDataset reads; one of them is broken per case, the rest are copied as they are.
  const std::vector<std::string> files{"metadata.yaml", "imu.csv",   "joints.csv", "contacts.csv",
                                       "radar_scans.csv", "radar.csv", "robot.urdf"};
  const std::vector<std::string> methods{"ekf-rio", "mono", "radar", "leg", "coral"};
  fuzz("dataset", kDatasetCases, 18, coral::test::yamlMutators(), [&](Rng& rng, const Mutator& m, const fs::path& in) {
    const fs::path data = in / "data";
    fs::copy(*dir_ / "run", data);
    const std::string& file = coral::test::pick(rng, files);
    writeAll(data / file, m.apply(rng, readAll(data / file)));
    return std::vector<std::string>{"estimate", data.string(), "--method", coral::test::pick(rng, methods),
                                    "--out", "out"};
  });
}

TEST_F(FuzzReaders, Tum) {
  fuzz("tum", kTumCases, 19, coral::test::textMutators(), [&](Rng& rng, const Mutator& m, const fs::path& in) {
    const std::string est = readAll(*dir_ / "est" / "coral.tum");
    const std::string gt = readAll(*dir_ / "run" / "ground_truth.tum");
    const bool mutate_est = rng() % 2 == 0;
    writeAll(in / "est.tum", mutate_est ? m.apply(rng, est) : est);
    writeAll(in / "gt.tum", mutate_est ? gt : m.apply(rng, gt));
    fs::create_directories(in.parent_path() / "work" / "out");
    return std::vector<std::string>{"eval", (in / "est.tum").string(), (in / "gt.tum").string(), "--json",
                                    "out/metrics.json", "--errors", "out/errors.csv"};
  });
}

TEST_F(FuzzReaders, RosBag) {
  const std::string bag = readAll(*dir_ / "run.bag");
  fuzz("bag", kBagCases, 20, coral::test::textMutators(), [&](Rng& rng, const Mutator& m, const fs::path& in) {
    writeAll(in / "run.bag", m.apply(rng, bag));
    return std::vector<std::string>{"import", (in / "run.bag").string(), "--out", "out"};
  });
}

// Memory running out is said as such, as bad input (exit 2), never a bare "std::bad_alloc": an IMU file of
// 1 TB (sparse, so it takes no disk) is more than the case's address-space limit can read.
TEST_F(FuzzReaders, RunningOutOfMemoryIsReported) {
  const fs::path root = *dir_ / "out_of_memory";
  fs::create_directories(root / "work");
  fs::copy(*dir_ / "run", root / "data");
  std::error_code ec;
  fs::resize_file(root / "data" / "imu.csv", std::uintmax_t{1} << 40, ec);
  if (ec) GTEST_SKIP() << "cannot make a sparse 1 TB file here: " << ec.message();
  const Outcome o = runCase(root / "work", root / "log.txt",
                            {"estimate", (root / "data").string(), "--method", "coral", "--out", "out"});
  const std::string log = readAll(root / "log.txt");
  EXPECT_TRUE(o.exited && o.code == 2) << log;
  EXPECT_NE(log.find("error: coral estimate ran out of memory (std::bad_alloc)"), std::string::npos) << log;
}

}  // namespace
