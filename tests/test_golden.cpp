// The golden run: two short scenarios at two seeds each, recorded in the ideal sensor profile (no error
// mechanism on) and estimated with every method of Table II, must give the same bytes in every file of the
// run folder and the same scores as the values stored in tests/data/golden/ideal_runs.txt. It holds the
// "same seed -> same bits" promise across refactors: a change that moves any of these numbers is a change
// in behaviour and must be deliberate.
//
// To regenerate the stored values (after a deliberate change, saying why in the commit):
//   CORAL_REGENERATE_GOLDEN=1 build/tests/test_golden
// which rewrites tests/data/golden/ideal_runs.txt in the source tree; review its diff before committing.
#include <gtest/gtest.h>
#include <openssl/evp.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/source_paths.hpp"
#include "experiments/scenario_run.hpp"
#include "sim/error_mechanisms.hpp"
#include "sim/scenario.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

namespace fs = std::filesystem;
using namespace coral::test;

const fs::path kGoldenFile = fs::path(CORAL_TEST_DATA) / "golden" / "ideal_runs.txt";
constexpr double kDuration = 3.0;  // s: past the rest period, ~1.5 s of walking (seconds on two cores)

std::string hexSha256(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  std::string hex;
  char byte[3];
  for (unsigned int k = 0; k < length; ++k) {
    std::snprintf(byte, sizeof(byte), "%02x", digest[k]);
    hex += byte;
  }
  return hex;
}

// Files of a run folder that are not a function of the scenario and seed alone: the scores as JSON, metrics.csv
// and report.md carry the estimator's wall time (the scores are compared below without the times). Every
// other file is compared, metadata.yaml included (it holds no date and no list of mechanisms).
bool carriesWallTime(const fs::path& relative) {
  return relative.parent_path() == "metrics" || relative == "metrics.csv" || relative == "report.md";
}

// A score without its wall times, every figure to the last bit.
std::string scoreText(const experiments::VariantScore& s) {
  char text[512];
  std::snprintf(text, sizeof(text), "ok=%d poses=%zu ate_t=%a ate_r=%a rte_t=%a rte_r=%a ate_z=%a drift=%a error=%s",
                s.ok ? 1 : 0, s.poses, s.ate_t, s.ate_r, s.rte_t, s.rte_r, s.ate_z, s.drift_pct, s.error.c_str());
  return text;
}

// key -> SHA-256 of every file of the runs and of every score.
std::map<std::string, std::string> recordGoldenRuns(const fs::path& out) {
  std::map<std::string, std::string> hashes;
  for (const auto& [name, seeds] : std::vector<std::pair<std::string, std::vector<std::uint64_t>>>{
           {"stairs", {3, 4}}, {"trail", {4, 5}}}) {
    sim::Scenario scenario = sim::loadScenario((scenariosDir() / (name + ".yaml")).string());
    scenario.sensors.mechanisms = sim::ErrorMechanisms::ideal();
    scenario.sensors.profile = "ideal";
    experiments::ScenarioRunOptions options;
    options.seeds = seeds;
    options.duration = kDuration;
    options.plots = false;
    const fs::path folder = out / name;
    fs::create_directories(folder);
    const experiments::ScenarioRun run = experiments::runScenario(scenario, options, folder.string());
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
      if (!entry.is_regular_file()) continue;
      const fs::path relative = fs::relative(entry.path(), folder);
      const fs::path in_seed = relative.lexically_relative(*relative.begin());
      if (carriesWallTime(relative) || carriesWallTime(in_seed)) continue;
      hashes[name + "/" + relative.generic_string()] = hexSha256(slurp(entry.path()));
    }
    for (const experiments::SeedRun& seed : run.seeds)
      for (const experiments::VariantScore& score : seed.scores) {
        EXPECT_TRUE(score.ok) << name << " seed " << seed.seed << " " << score.variant << ": " << score.error;
        hashes[name + "/seed-" + std::to_string(seed.seed) + "/score/" + score.variant] = hexSha256(scoreText(score));
      }
  }
  return hashes;
}

std::map<std::string, std::string> readGolden() {
  std::map<std::string, std::string> hashes;
  std::ifstream in(kGoldenFile);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string key, hash;
    fields >> key >> hash;
    hashes[key] = hash;
  }
  return hashes;
}

TEST(Golden, IdealRunsGiveTheStoredBytesAndScores) {
  const test::ScratchDir out("test_golden");
  const std::map<std::string, std::string> actual = recordGoldenRuns(out.path());
  ASSERT_GT(actual.size(), 20u);
  if (const char* regenerate = std::getenv("CORAL_REGENERATE_GOLDEN"); regenerate && std::string(regenerate) == "1") {
    fs::create_directories(kGoldenFile.parent_path());
    std::ofstream file(kGoldenFile, std::ios::trunc);
    file << "# SHA-256 of every file of the golden runs and of every score (tests/test_golden.cpp).\n"
         << "# Regenerate only for a deliberate change in behaviour: CORAL_REGENERATE_GOLDEN=1 build/tests/test_golden\n";
    for (const auto& [key, hash] : actual) file << key << ' ' << hash << '\n';
    GTEST_SKIP() << "regenerated " << kGoldenFile << " (" << actual.size() << " entries)";
  }
  const std::map<std::string, std::string> expected = readGolden();
  ASSERT_FALSE(expected.empty()) << kGoldenFile << " is missing or empty";
  for (const auto& [key, hash] : expected) {
    const auto found = actual.find(key);
    if (found == actual.end()) ADD_FAILURE() << key << ": no longer written";
    else EXPECT_EQ(found->second, hash) << key << " changed";
  }
  for (const auto& [key, hash] : actual)
    if (!expected.count(key)) ADD_FAILURE() << key << ": new, not in " << kGoldenFile;
}

}  // namespace
}  // namespace coral
