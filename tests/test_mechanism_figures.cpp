// What the error mechanisms leave in a recording (experiments/mechanism_figures), from the run's truth files:
// the ideal world has no multipath point and contacts exactly as the force-plate hysteresis has them; with the
// ground bounce and the torque-based contact detector on, multipath points appear and touchdowns come late.
// The figures survive frontends.json (what `coral attribute` reads back).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/source_paths.hpp"
#include "experiments/frontend_report.hpp"
#include "experiments/record_run.hpp"
#include "tests/test_support.hpp"

namespace coral::experiments {
namespace {

namespace fs = std::filesystem;

MechanismFigures recorded(const sim::ErrorMechanisms& mechanisms, const fs::path& dir) {
  fs::create_directories(dir);
  sim::Scenario sc = sim::loadScenario(coral::scenariosDir().string() + "/stairs.yaml");
  sc.sensors.mechanisms = mechanisms;
  sc.duration = 8.0;
  recordRun(sc, dir.string());
  const msg::Dataset data = msg::readDataset(dir.string());
  const FrontendReport report = frontendReport(data, dir.string());
  const auto truth = msg::readTrunkTwist(msg::runFilePath(dir.string(), msg::run_file::kTrunkTwist));
  return mechanismFigures(data, truth, report.radar, report.leg_scale, dir.string());
}

void print(const char* name, const MechanismFigures& f) {
  std::printf("%s: multipath %.4f of %ld points; touchdowns %ld, delay %.1f ms, missed %.3f, false %.3f, "
              "disagreeing %.4f; radar v_z bias %.4f / %.4f m/s; leg slope %.4f; accel 10-45 Hz %.0f ug/rtHz "
              "(datasheet %.0f)\n",
              name, f.multipath_share, f.radar_points, f.contacts.touchdowns, 1e3 * f.contacts.touchdown_delay_median,
              f.contacts.missed_share, f.contacts.false_share, f.contacts.disagreement, f.vz_bias_single,
              f.vz_bias_decoupled, f.leg_scale.slope_x, f.accel_floor_density / 9.80665e-6,
              f.accel_datasheet_density / 9.80665e-6);
}

TEST(MechanismFigures, IdealWorldIsCleanAndMultipathAndTheContactDetectorShow) {
  const test::ScratchDir base("mechanism_figures");
  const MechanismFigures ideal = recorded(sim::ErrorMechanisms::ideal(), base / "ideal");
  sim::ErrorMechanisms some = sim::ErrorMechanisms::ideal();
  some.radar_multipath = true;
  some.contact_detector = true;
  const MechanismFigures on = recorded(some, base / "multipath_detector");
  print("ideal", ideal);
  print("multipath + contact detector", on);

  EXPECT_EQ(ideal.mechanisms, "none");
  EXPECT_EQ(on.mechanisms, "radar_multipath,contact_detector");
  EXPECT_GT(ideal.radar_points, 1000);
  EXPECT_EQ(ideal.multipath_share, 0.0);
  EXPECT_GT(on.multipath_share, 0.0);
  // The ideal sensor is the same hysteresis on the contact force: touchdowns on the same samples.
  EXPECT_GT(ideal.contacts.touchdowns, 20);  // 8 s of trot at about 2 Hz, four feet
  EXPECT_LT(std::abs(ideal.contacts.touchdown_delay_median), 1e-9);
  EXPECT_LT(ideal.contacts.disagreement, 0.01);
  // The detector filters its torque-based estimate: later by more than a contact sample (1/180 s).
  EXPECT_GT(on.contacts.touchdown_delay_median, 1.0 / 180.0);
  EXPECT_LT(on.contacts.touchdown_delay_median, 0.15);
  EXPECT_GT(on.contacts.disagreement, ideal.contacts.disagreement);
  EXPECT_NEAR(ideal.leg_scale.slope_x, 1.0, 0.03);
  EXPECT_DOUBLE_EQ(ideal.accel_datasheet_density, 100e-6 * 9.80665);  // 3DM-GX5-25: 100 ug/sqrt(Hz)

  // frontends.json keeps every figure, a NaN as null and back.
  const std::string json = (base / "frontends.json").string();
  FrontendReport report = frontendReport((base / "ideal").string());
  report.mechanism_figures.back().value = NAN;
  writeFrontendJson(report, json);
  const std::vector<FigureRow> back = readMechanismFigures(json);
  ASSERT_EQ(back.size(), report.mechanism_figures.size());
  for (std::size_t i = 0; i + 1 < back.size(); ++i) {
    EXPECT_EQ(back[i].figure, report.mechanism_figures[i].figure);
    EXPECT_EQ(back[i].mechanisms, report.mechanism_figures[i].mechanisms);
    const double a = back[i].value, b = report.mechanism_figures[i].value;
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << back[i].figure << ": " << a << " vs " << b;
  }
  EXPECT_TRUE(std::isnan(back.back().value));
}

}  // namespace
}  // namespace coral::experiments
