// The leg velocity's scale error (experiments/leg_velocity_scale) of a recorded run: on the ideal world the
// rolling-contact leg velocity has the truth's scale; a run whose truth says otherwise is caught.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/source_paths.hpp"
#include "experiments/leg_velocity_scale.hpp"
#include "experiments/record_run.hpp"
#include "tests/test_support.hpp"

namespace coral::experiments {
namespace {

TEST(LegVelocityScale, IdealWorldsLegVelocityHasTheTruthsScaleAndAScaledTruthIsSeen) {
  const test::ScratchDir dir("leg_scale");
  sim::Scenario sc = sim::loadScenario(coral::scenariosDir().string() + "/flat_loop.yaml");
  sc.sensors.mechanisms = sim::ErrorMechanisms::ideal();
  sc.duration = 6.0;
  recordRun(sc, dir.path().string());
  const LegVelocityScale s = legVelocityScale(dir.path().string());
  std::cout << "ideal flat_loop, 6 s: slope " << s.slope_x << ", path ratio " << s.path_ratio << ", " << s.samples
            << " samples\n";
  EXPECT_GT(s.samples, 900);  // joints at 200 Hz, after the attitude filter starts
  EXPECT_NEAR(s.slope_x, 1.0, 0.02);
  EXPECT_NEAR(s.path_ratio, 1.0, 0.03);

  // The same run against a truth 10 % faster (velocity columns scaled): the leg is 10 % short.
  std::ifstream in(dir / "ground_truth.csv");
  std::ostringstream scaled;
  std::string line;
  std::getline(in, line);
  scaled << line << '\n';
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    for (int k = 0; std::getline(fields, field, ','); ++k) {
      scaled << (k ? "," : "") << (k >= 1 && k <= 6 ? std::to_string(1.1 * std::stod(field)) : field);
    }
    scaled << '\n';
  }
  in.close();
  std::ofstream(dir / "ground_truth.csv") << scaled.str();
  const LegVelocityScale faster = legVelocityScale(dir.path().string());
  EXPECT_NEAR(faster.slope_x, s.slope_x / 1.1, 1e-3);
  EXPECT_NEAR(faster.path_ratio, s.path_ratio / 1.1, 1e-3);
}

}  // namespace
}  // namespace coral::experiments
