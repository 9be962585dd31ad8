// The terrain pieces of the scenario schema: cross slopes, spiral ramps, open risers, landings that turn,
// long flights. Every new key is read, and terrain beyond what the robot walks (sim/terrain_limits.hpp) is
// refused at load with the file, the line, the key and the supported range.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "common/source_paths.hpp"
#include "sim/route.hpp"
#include "sim/scenario.hpp"
#include "sim/terrain_limits.hpp"

namespace coral::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A scenario whose route is `segments` (YAML list items, each on its own line from line 8 on).
std::string withSegments(const std::string& segments, double width = 2.0) {
  return "name: t\nseed: 1\nduration: 10\nspeed: 0.8\nroute:\n  width: " + std::to_string(width) +
         "\n  segments:\n" + segments;
}

// The error a scenario gives (empty when it loads).
std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "t.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(TerrainPieces, ReadsCrossGradeTurnGradeAndOpenRisers) {
  const Scenario sc = parseScenario(withSegments("    - straight: {length: 2}\n"
                                                 "    - ramp: {length: 5, grade: 4, cross_grade: -7.5}\n"
                                                 "    - turn: {angle: 120, radius: 4, grade: 6}\n"
                                                 "    - stairs: {direction: up, steps: 16, rise: 0.18, run: 0.28, "
                                                 "open_risers: true}\n"
                                                 "    - ramp: {length: 2, grade: 3}\n"
                                                 "    - stairs: {direction: down, steps: 3, rise: 0.15, run: 0.3}\n"
                                                 "    - turn: {angle: -90, radius: 1}\n"),
                                    "t.yaml");
  const auto& seg = sc.route.segments;
  ASSERT_EQ(seg.size(), 7u);
  EXPECT_DOUBLE_EQ(seg[1].grade, 4.0 * kDeg);
  EXPECT_DOUBLE_EQ(seg[1].cross_grade, -7.5 * kDeg);
  EXPECT_DOUBLE_EQ(seg[2].grade, 6.0 * kDeg);
  EXPECT_DOUBLE_EQ(seg[2].heightChange(), 4.0 * 120.0 * kDeg * std::tan(6.0 * kDeg));
  EXPECT_EQ(seg[3].steps, 16);
  EXPECT_TRUE(seg[3].open_risers);
  EXPECT_DOUBLE_EQ(seg[4].cross_grade, 0.0);  // defaults
  EXPECT_FALSE(seg[5].open_risers);
  EXPECT_DOUBLE_EQ(seg[6].grade, 0.0);
  EXPECT_DOUBLE_EQ(seg[6].heightChange(), 0.0);
}

TEST(TerrainPieces, TheRouteClimbsAlongASpiralAndKeepsItsHeading) {
  const Scenario sc = parseScenario(withSegments("    - straight: {length: 2}\n"
                                                 "    - turn: {angle: 270, radius: 4, grade: 7}\n"
                                                 "    - straight: {length: 1}\n"),
                                    "t.yaml");
  const Route route(sc);
  const double length = 4.0 * 1.5 * std::numbers::pi, climb = length * std::tan(7.0 * kDeg);
  EXPECT_NEAR(route.length(), 3.0 + length, 1e-9);
  for (double f : {0.0, 0.25, 0.5, 1.0}) {
    const RoutePoint p = route.at(2.0 + f * length);
    EXPECT_NEAR(p.position.z(), f * climb, 1e-9) << f;
    EXPECT_NEAR(std::remainder(p.heading - f * 1.5 * std::numbers::pi, 2.0 * std::numbers::pi), 0.0, 1e-9) << f;
    if (f < 1.0) {
      EXPECT_NEAR(p.grade, 7.0 * kDeg, 1e-12);  // (its end is the straight's start)
    }
    // Still on the circle of radius 4 about (2, 4).
    EXPECT_NEAR((p.position.head<2>() - Eigen::Vector2d(2.0, 4.0)).norm(), 4.0, 1e-9);
  }
  EXPECT_NEAR(route.at(route.length()).position.z(), climb, 1e-9);  // the straight after it is level
}

TEST(TerrainPieces, LandingsThatTurnBetweenFlightsCanBeWritten) {
  // 90 degrees: the landing is a quarter circle at the first flight's top; 180: the flights side by side.
  for (const char* turn : {"    - turn: {angle: 90, radius: 0.75}\n", "    - turn: {angle: -180, radius: 0.8}\n"}) {
    const std::string flight = "    - stairs: {direction: up, steps: 6, rise: 0.17, run: 0.28}\n";
    const Scenario sc = parseScenario(
        withSegments("    - straight: {length: 2}\n" + flight + turn + flight + "    - straight: {length: 1}\n", 1.5),
        "t.yaml");
    const Route route(sc);
    const Segment& landing = sc.route.segments[2];
    for (double u : {0.0, 0.5 * landing.length, landing.length - 1e-6}) {
      EXPECT_NEAR(route.at(landing.s0 + u).position.z(), 6 * 0.17, 1e-9) << turn;
    }
    EXPECT_NEAR(route.at(route.length()).position.z(), 12 * 0.17, 1e-9) << turn;
  }
}

TEST(TerrainPieces, ShippedTerrainPiecesParse) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(coral::scenariosDir() / "terrain")) {
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(loadScenario(entry.path().string()));
    ++files;
  }
  EXPECT_GE(files, 8);
}

struct Refusal {
  const char* name;
  std::string segment;  // the offending item, on line 9 (after a straight on line 8)
  const char* key;
  const char* fragment;
};

class TerrainBeyondTheRobot : public ::testing::TestWithParam<Refusal> {};

TEST_P(TerrainBeyondTheRobot, IsRefusedAtItsLineWithTheSupportedRange) {
  const Refusal& r = GetParam();
  const std::string msg = errorOf(withSegments("    - straight: {length: 2}\n" + r.segment + "\n"));
  SCOPED_TRACE(msg);
  ASSERT_FALSE(msg.empty()) << "accepted: " << r.segment;
  EXPECT_EQ(msg.rfind("t.yaml:9:", 0), 0u) << "file and line first";
  EXPECT_NE(msg.find(std::string("key '") + r.key + "'"), std::string::npos);
  EXPECT_NE(msg.find(r.fragment), std::string::npos);
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

const Refusal kRefusals[] = {
    {"rise_022", "    - stairs: {direction: up, steps: 6, rise: 0.22, run: 0.30}", "rise",
     "0.22 m is more than the robot is known to climb (supported: up to 0.2 m, sim/terrain_limits.hpp)"},
    {"run_024", "    - stairs: {direction: down, steps: 6, rise: 0.15, run: 0.24}", "run",
     "(supported: at least 0.25 m, sim/terrain_limits.hpp)"},
    {"open_rise_022", "    - stairs: {direction: up, steps: 6, rise: 0.22, run: 0.30, open_risers: true}", "rise",
     "supported: up to 0.2 m"},
    {"ramp_30deg", "    - ramp: {length: 4, grade: 30}", "grade",
     "a slope of 30 deg is more than the robot is known to walk (supported: within +-25 deg"},
    {"ramp_down_30deg", "    - ramp: {length: 4, grade: -30}", "grade", "supported: within +-25 deg"},
    {"trail_30deg", "    - trail: {length: 4, roughness: 0.05, grade: 30}", "grade", "supported: within +-25 deg"},
    {"cross_15deg", "    - ramp: {length: 4, grade: 0, cross_grade: 15}", "cross_grade",
     "a cross slope of 15 deg is more than the robot is known to walk (supported: within +-10 deg"},
    {"cross_minus_15deg", "    - ramp: {length: 4, grade: 5, cross_grade: -15}", "cross_grade", "within +-10 deg"},
    {"turn_30deg", "    - turn: {angle: 90, radius: 5, grade: 30}", "grade", "supported: within +-25 deg"},
    // 20 deg on the centre line, but 65.4 deg on the inner edge, 0.2 m from the axis.
    {"spiral_inner_edge", "    - turn: {angle: 90, radius: 1.2, grade: 20}", "grade",
     "the spiral's inner edge (radius 0.2 m) is 65.39"},
    // The schema's own ranges still come first.
    {"cross_50deg", "    - ramp: {length: 4, grade: 0, cross_grade: 50}", "cross_grade", "must be in [-45, 45]"},
    {"cross_text", "    - ramp: {length: 4, grade: 0, cross_grade: steep}", "cross_grade", "expected a number"},
    {"open_risers_text", "    - stairs: {direction: up, steps: 6, rise: 0.15, run: 0.3, open_risers: 3}",
     "open_risers", "expected true or false"},
    {"cross_on_a_straight", "    - straight: {length: 4, cross_grade: 5}", "cross_grade", "unknown key in 'straight'"},
    {"open_risers_on_a_ramp", "    - ramp: {length: 4, grade: 5, open_risers: true}", "open_risers",
     "unknown key in 'ramp'"},
};

INSTANTIATE_TEST_SUITE_P(Pieces, TerrainBeyondTheRobot, ::testing::ValuesIn(kRefusals),
                         [](const ::testing::TestParamInfo<Refusal>& info) { return std::string(info.param.name); });

TEST(TerrainPieces, TheLimitsThemselvesAreWalkable) {
  // Exactly at each limit loads: the ranges are closed.
  const std::string rise = std::to_string(terrain_limits::kMaxStairRise);
  const std::string run = std::to_string(terrain_limits::kMinStairRun);
  const std::string grade = std::to_string(terrain_limits::kMaxGradeDeg);
  const std::string cross = std::to_string(terrain_limits::kMaxCrossGradeDeg);
  EXPECT_EQ(errorOf(withSegments("    - stairs: {direction: up, steps: 16, rise: " + rise + ", run: " + run + "}\n" +
                                 "    - ramp: {length: 3, grade: -" + grade + ", cross_grade: " + cross + "}\n" +
                                 "    - turn: {angle: 60, radius: 30, grade: 20}\n")),
            "");
}

}  // namespace
}  // namespace coral::sim
