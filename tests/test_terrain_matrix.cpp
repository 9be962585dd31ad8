// The terrain matrix (issue 13's ranges): short pieces generated from the scenario schema over the range of
// stairs, slopes, trails and friction the robot must walk, each a separate CTest case (ctest -j2 runs them
// side by side). Every cell must be walked to its end with each of the seeds (matrixSeeds) without a fall
// (no trunk, hip or thigh contact), with a shank touching in under 0.1 % of the physics steps and the commanded speed
// tracked; each prints a line per seed and its row of the README's "Terrain the robot walks" table (how many
// seeds walked it cleanly, the worst figures over them, the largest stance-foot slip speed):
//     build/tests/test_terrain_matrix --gtest_also_run_disabled_tests | grep '^| '
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/source_paths.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace coral::sim {
namespace {

constexpr double kSpeed = 0.85;      // m/s, the scenarios' walking speed (the paper's 0.8-0.9 m/s band)
// The run's own criterion for a clean walk (SimulationOptions::clean_shank_share, issue 13's 0.1 %).
const double kMaxShankShare = SimulationOptions{}.clean_shank_share;
// m/s RMS of the horizontal speed against the command over the walking time: a quarter of the command.
constexpr double kMaxSpeedRmse = 0.2;

struct Cell {
  const char* name;
  std::string piece;      // the segment between a 1.5 m approach and a 1.5 m run-out
  double length;          // m, the piece's horizontal length (for the time limit)
  double friction = 0.0;  // the ground's friction; 0: the schema's default (rubber on concrete when realistic)
};

void PrintTo(const Cell& cell, std::ostream* os) { *os << cell.name; }  // ctest names it, not its bytes

std::string stairs(const char* direction, int steps, double rise, double run) {
  char text[128];
  std::snprintf(text, sizeof(text), "stairs: {direction: %s, steps: %d, rise: %.2f, run: %.2f}", direction, steps,
                rise, run);
  return text;
}

std::string ramp(double length, double grade) {
  char text[96];
  std::snprintf(text, sizeof(text), "ramp: {length: %.1f, grade: %.0f}", length, grade);
  return text;
}

// Rise x run corners and the middle, up and down, 8 steps: enough for the top and bottom of a flight, where
// the trunk's pitch changes under the legs.
Cell stairCell(const char* name, const char* direction, double rise, double run, int steps = 8,
               double friction = 0.0) {
  return {name, stairs(direction, steps, rise, run), steps * run, friction};
}

// The cells the trot walks within every target.
const Cell kCells[] = {
    stairCell("stairs_up_r10_t25", "up", 0.10, 0.25),
    stairCell("stairs_down_r10_t25", "down", 0.10, 0.25),
    stairCell("stairs_up_r10_t35", "up", 0.10, 0.35),
    stairCell("stairs_down_r10_t35", "down", 0.10, 0.35),
    stairCell("stairs_up_r15_t30", "up", 0.15, 0.30),
    stairCell("stairs_down_r15_t30", "down", 0.15, 0.30),
    stairCell("stairs_up_r17_t35", "up", 0.17, 0.35),
    stairCell("stairs_up_r15_t25", "up", 0.15, 0.25),
    stairCell("stairs_down_r15_t25", "down", 0.15, 0.25),
    stairCell("stairs_up_r20_t35", "up", 0.20, 0.35),
    stairCell("flight16_up_r15_t30", "up", 0.15, 0.30, 16),
    stairCell("stairs_down_r17_t35", "down", 0.17, 0.35),
    stairCell("flight16_down_r15_t30", "down", 0.15, 0.30, 16),
    {"slope_up_25deg", ramp(3.0, 25), 3.0},
    {"slope_down_25deg", ramp(3.0, -25), 3.0},
    {"trail_10cm", "trail: {length: 6, roughness: 0.1}", 6.0},
    stairCell("stairs_up_r15_t30_mu03", "up", 0.15, 0.30, 8, 0.3),
    {"flat_mu02", "straight: {length: 5}", 5.0, 0.2},
    {"slope_down_10deg_mu02", ramp(3.0, -10), 3.0, 0.2},
};

// The cells of issue 13's range it does not make yet with every seed (a fall, shank contacts over 0.1 % of
// the steps, or both; the README's table has their figures). Disabled, so that CI stays meaningful; run
// them with
//     build/tests/test_terrain_matrix --gtest_also_run_disabled_tests --gtest_filter='DISABLED_*'
// Rises of 0.20 m touch with a shank climbing and descending a 0.25 m run. Down a 0.20/0.35 m flight a hind
// thigh touches the landing's nose at the first step down: the hip comes 3 cm lower than the foothold search
// predicted (the trunk pitches 0.1 rad short of its command after a hard touchdown), and the knee comes down
// on the nose. Down at friction 0.3 a front foot lands at 2.2 m/s, slides out of the impact, bounces and
// carries on through the air past the nose: the shank lies on that nose. 10 degrees up at friction 0.2
// the feet slip back: two seeds slide down and fall, the others miss the speed (holding still there already
// takes 0.18 of the 0.2 the ground gives).
const Cell kBeyond[] = {
    stairCell("stairs_up_r20_t25", "up", 0.20, 0.25),
    stairCell("stairs_down_r20_t25", "down", 0.20, 0.25),
    stairCell("stairs_down_r20_t35", "down", 0.20, 0.35),
    stairCell("flight16_up_r20_t25", "up", 0.20, 0.25, 16),
    stairCell("flight16_down_r20_t25", "down", 0.20, 0.25, 16),
    stairCell("stairs_down_r15_t30_mu03", "down", 0.15, 0.30, 8, 0.3),
    {"slope_up_10deg_mu02", ramp(3.0, 10), 3.0, 0.2},
};

// Every cell is walked with these seeds: a scenario's seed draws the robot's link length errors
// (kinematic_calibration) and the realistic profile's other draws, and a gait that walks a cell with one
// seed and falls with the next does not walk it. CORAL_MATRIX_SEEDS (a comma-separated list) walks the
// matrix with others, to see whether a verdict holds beyond the seeds CI uses:
//     CORAL_MATRIX_SEEDS=6,7,8,9,10 build/tests/test_terrain_matrix | grep '^| '
std::vector<std::uint64_t> matrixSeeds() {
  std::vector<std::uint64_t> seeds;
  const char* list = std::getenv("CORAL_MATRIX_SEEDS");
  if (!list) return {1, 2, 3, 4, 5};
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    const unsigned long long seed = std::stoull(item, &used);  // throws on a non-number: the test errors
    if (used != item.size()) throw std::invalid_argument("CORAL_MATRIX_SEEDS: '" + item + "' is not a seed");
    seeds.push_back(seed);
  }
  if (seeds.empty()) throw std::invalid_argument("CORAL_MATRIX_SEEDS lists no seed");
  return seeds;
}

Scenario scenarioOf(const Cell& cell) {
  const double route = 3.0 + cell.length;
  std::string text = std::string("name: ") + cell.name + "\nseed: 1\n";
  text += "duration: " + std::to_string(static_cast<int>(4.0 + 2.0 * route / kSpeed)) + "\n";
  text += "speed: " + std::to_string(kSpeed) + "\n";
  text += "route:\n  width: 1.5\n  segments:\n    - straight: {length: 1.5}\n    - " + cell.piece +
          "\n    - straight: {length: 1.5}\n";
  if (cell.friction > 0.0) text += "ground: {friction: " + std::to_string(cell.friction) + "}\n";
  return parseScenario(text, std::string(cell.name) + ".yaml");
}

// What keeps a run from being a clean walk of its cell, one line each: a fall, the route not finished, shank
// contacts in kMaxShankShare of the steps or more, the commanded speed not tracked. None: clean.
std::vector<std::string> notClean(const RunSummary& s) {
  std::vector<std::string> why;
  if (s.fall)
    why.push_back("fell: " + s.fall->reason + " at t = " + std::to_string(s.fall->time) + " s, s = " +
                  std::to_string(s.fall->s) + " m");
  if (!s.completed)
    why.push_back("reached " + std::to_string(s.progress) + " of " + std::to_string(s.route_length) + " m");
  if (!(s.shankContactShare() < kMaxShankShare))
    why.push_back("shank contact in " + std::to_string(s.shank_contact_steps) + " of " + std::to_string(s.steps) +
                  " steps");
  if (!(s.speed_rmse < kMaxSpeedRmse)) why.push_back("speed RMSE " + std::to_string(s.speed_rmse) + " m/s");
  return why;
}

bool clean(const RunSummary& s) { return notClean(s).empty(); }

// Walks the scenario, prints its line and fails on each of notClean()'s reasons.
RunSummary walkAndCheck(const Scenario& scenario, const std::string& name) {
  World world(scenario, coral::robotModelPath().string());
  Simulation simulation(world);
  const RunSummary s = simulation.run(scenario.duration);
  char line[256];
  std::snprintf(line, sizeof(line), "  %s seed %llu: %s, %ld shank contact steps (%.3f %%), speed RMSE %.3f",
                name.c_str(), static_cast<unsigned long long>(scenario.seed),
                s.fall ? "fell" : s.completed ? "walked" : "stopped", s.shank_contact_steps,
                100.0 * s.shankContactShare(), s.speed_rmse);
  const std::optional<ShankContact> longest = longestShankContact(s.shank_contacts);
  std::cout << line << (longest ? "; longest shank contact: " + describe(*longest) : std::string()) << "\n";
  for (const std::string& reason : notClean(s)) ADD_FAILURE() << reason;
  return s;
}

// The README's row of a cell walked with several seeds: how many walked it cleanly, and the worst of each
// figure over them.
void printRow(const std::string& name, const std::vector<RunSummary>& runs) {
  long clean_runs = 0, worst_shank = 0, unclear = 0;
  double worst_share = 0.0, worst_rmse = 0.0, slip = 0.0, speed = 0.0;
  for (const RunSummary& s : runs) {
    clean_runs += clean(s);
    if (s.shankContactShare() >= worst_share) worst_share = s.shankContactShare(), worst_shank = s.shank_contact_steps;
    worst_rmse = std::max(worst_rmse, s.speed_rmse);
    slip = std::max(slip, s.stance_slip_max);
    speed += s.mean_speed / static_cast<double>(runs.size());
    unclear += s.unclear_footholds;
  }
  char row[256];
  std::snprintf(row, sizeof(row), "| %s | %ld of %zu | %ld (%.3f %%) | %.3f | %.2f | %.2f | %ld |\n", name.c_str(),
                clean_runs, runs.size(), worst_shank, 100.0 * worst_share, worst_rmse, speed, slip, unclear);
  std::cout << row;
}

// walkAndCheck with each of matrixSeeds() in place of the scenario's own seed, then the README's row.
void walkEverySeed(Scenario scenario, const std::string& name) {
  std::vector<RunSummary> runs;
  for (const std::uint64_t seed : matrixSeeds()) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    scenario.seed = seed;
    runs.push_back(walkAndCheck(scenario, name));
  }
  printRow(name, runs);
}

class TerrainMatrix : public ::testing::TestWithParam<Cell> {};

TEST_P(TerrainMatrix, WalksTheCellWithoutFallOrShankContact) {
  walkEverySeed(scenarioOf(GetParam()), GetParam().name);
}

// The terrain pieces as scenarios/terrain/ writes them (cross slopes, spiral ramps, turning landings, open
// risers), on the same criteria and seeds, with the default (realistic) profile as the cells above.
class TerrainPieces : public ::testing::TestWithParam<const char*> {};

TEST_P(TerrainPieces, WalksThePieceWithoutFallOrShankContact) {
  walkEverySeed(loadScenario(coral::scenariosDir().string() + "/terrain/" + GetParam() + ".yaml"),
                std::string("terrain/") + GetParam());
}

// Whether one of the run's warnings says `text`.
bool hasWarning(const RunSummary& s, const std::string& text) {
  return std::any_of(s.warnings.begin(), s.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

// The flight's treads made `run` long after parsing: a file cannot ask for a tread shorter than
// sim/terrain_limits.hpp allows, but the controller's own safeguard must still work below that.
Scenario withTreads(Scenario scenario, double run) {
  double shift = 0.0;
  for (Segment& seg : scenario.route.segments) {
    seg.s0 += shift;
    if (seg.type != SegmentType::Stairs) continue;
    shift += seg.steps * (run - seg.run);
    seg.length += seg.steps * (run - seg.run);
    seg.run = run;
  }
  return scenario;
}

// A tread too short for the foothold margins (0.16 m from the riser behind plus 0.07 m from the drop ahead,
// descending) is not walked on silently: the run's summary counts the touchdowns that found no clear spot;
// on a 0.30 m tread there are none. (A scenario file is refused below 0.25 m; the tread is cut in code.)
TEST(TerrainMatrixFootholds, TreadsTooShortForTheMarginsAreCountedInTheSummary) {
  for (const double run : {0.20, 0.30}) {
    const Scenario scenario = withTreads(scenarioOf(stairCell("short_treads", "down", 0.10, 0.30, 4)), run);
    World world(scenario, coral::robotModelPath().string());
    Simulation simulation(world);
    const RunSummary s = simulation.run(scenario.duration);
    const bool warned = hasWarning(s, "found no foothold clear of the step edges");
    if (run < 0.23) {
      EXPECT_GT(s.unclear_footholds, 0) << "run " << run;
      EXPECT_TRUE(warned) << "run " << run;
    } else {
      EXPECT_EQ(s.unclear_footholds, 0) << "run " << run;
      EXPECT_FALSE(warned) << "run " << run;
    }
  }
}

// A terrain walked with shank contacts over a clean walk's share is a warning in the run's summary (which
// `coral run` and `coral sim` print, --quiet or not), never only a count in summary.json.
TEST(TerrainMatrixWarnings, ShankContactsBeyondACleanWalkAreAWarning) {
  for (const Cell& cell : {stairCell("clean", "up", 0.10, 0.25), stairCell("steep", "up", 0.20, 0.25)}) {
    const Scenario scenario = scenarioOf(cell);
    World world(scenario, coral::robotModelPath().string());
    Simulation simulation(world);
    const RunSummary s = simulation.run(scenario.duration);
    const bool over = s.shankContactShare() > kMaxShankShare;
    EXPECT_EQ(over, std::string(cell.name) == "steep") << cell.name << ": " << s.shank_contact_steps << " steps";
    EXPECT_EQ(hasWarning(s, "a shank touched the terrain"), over) << cell.name;
  }
}

std::string cellName(const ::testing::TestParamInfo<Cell>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(Cells, TerrainMatrix, ::testing::ValuesIn(kCells), cellName);
INSTANTIATE_TEST_SUITE_P(DISABLED_BeyondTheGait, TerrainMatrix, ::testing::ValuesIn(kBeyond), cellName);
std::string pieceName(const ::testing::TestParamInfo<const char*>& info) { return info.param; }
INSTANTIATE_TEST_SUITE_P(Pieces, TerrainPieces,
                         ::testing::Values("cross_slope", "cross_slope_climb", "spiral_up", "spiral_down",
                                           "open_risers_up"),
                         pieceName);
// Walked without a fall, but with shank contacts over 0.1 % of the steps: down open risers a shank catches a
// tread's open back edge; down the 180-degree landing's flights a shank touches a nosing; up the 90-degree
// landing a front shank touches the first riser after the turn (the foot keeps its margins along the walking
// direction, which crosses that riser at an angle, and it rolls toward the riser in the turn's stance).
INSTANTIATE_TEST_SUITE_P(DISABLED_PiecesBeyondTheGait, TerrainPieces,
                         ::testing::Values("open_risers_down", "landing_180", "landing_90"), pieceName);

}  // namespace
}  // namespace coral::sim
