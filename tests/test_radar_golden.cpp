// With the ideal profile (every error mechanism off) the radar records exactly what it did before the
// mechanisms existed: the radar files of a 2-s run of two scenarios, bit for bit, against sha256 sums
// taken from the recordings of the earlier radar (tests/data/radar_ideal_golden.sha256). The sums change
// only when the walk itself does (the gait's assumed friction changed it once), never with a mechanism.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/source_paths.hpp"
#include "experiments/record_run.hpp"
#include "sim/scenario.hpp"
#include "tests/test_support.hpp"

namespace coral {
namespace {

namespace fs = std::filesystem;

std::string sha256(const fs::path& file) {
  const std::string command = "sha256sum '" + file.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "";
  std::array<char, 65> hash{};
  const std::size_t n = std::fread(hash.data(), 1, 64, pipe);
  pclose(pipe);
  return std::string(hash.data(), n);
}

TEST(RadarGolden, IdealProfileRecordsTheEarlierRadarBitForBit) {
  std::ifstream sums(std::string(CORAL_TEST_DATA) + "/radar_ideal_golden.sha256");
  ASSERT_TRUE(sums.good());
  const test::ScratchDir root("radar_golden");
  int checked = 0;
  for (const char* name : {"stairs", "actors"}) {
    sim::Scenario scenario = sim::loadScenario((sourceDir() / "scenarios" / (std::string(name) + ".yaml")).string());
    scenario.duration = 2.0;
    scenario.sensors.profile = "ideal";
    scenario.sensors.mechanisms = sim::ErrorMechanisms::ideal();
    const fs::path out = root / name;
    fs::create_directories(out);
    experiments::recordRun(scenario, out.string());
  }
  std::string hash, file;
  while (sums >> hash >> file) {
    EXPECT_EQ(sha256(root / file), hash) << file;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

}  // namespace
}  // namespace coral
