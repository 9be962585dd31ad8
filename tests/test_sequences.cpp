// The paper's six sequences (scenarios/sequences/) and the stress scenarios (scenarios/stress/).
// Fast checks only: the sequences are 150-300 s walks, so their routes are checked against paper Table I
// from the parsed files (length, elevation change, commanded walking time, closing on the start, close
// passes of cars and pedestrians); the short stress scenarios are walked to their end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/route.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "common/source_paths.hpp"
#include "tests/test_support.hpp"

namespace coral::sim {
namespace {

namespace fs = std::filesystem;
using namespace coral::test;
const std::string kRoot = coral::sourceDir().string();
const std::string kRobot = coral::robotModelPath().string();

std::vector<fs::path> yamlFiles(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kRoot + "/scenarios/" + folder))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SequenceFiles, EverySequenceAndStressScenarioParses) {
  const auto sequences = yamlFiles("sequences"), stress = yamlFiles("stress");
  EXPECT_EQ(sequences.size(), 6u);
  EXPECT_EQ(stress.size(), 5u);
  for (const auto& files : {sequences, stress}) {
    for (const auto& file : files) {
      SCOPED_TRACE(file.string());
      Scenario scenario;
      ASSERT_NO_THROW(scenario = loadScenario(file.string()));
      EXPECT_FALSE(scenario.name.empty());
    }
  }
}

// Paper Table I. elevation 0 stands for the table's "-" (a flat sequence).
struct TableRow {
  const char* file;
  double length;     // m, path length
  double elevation;  // m, elevation change
  double duration;   // s
};
constexpr TableRow kTableI[] = {
    {"stair", 253.24, 15.12, 304.40},  {"under", 227.02, 3.23, 258.50},  {"narrow", 134.86, 0.0, 151.39},
    {"trail", 230.10, 11.37, 253.36},  {"garage", 138.52, 0.0, 161.68},  {"building", 252.86, 8.26, 291.89},
};
constexpr double kLengthTolerance = 0.10, kDurationTolerance = 0.10, kElevationTolerance = 0.15;
constexpr double kFlat = 0.05;   // m: what the table's "-" (no elevation change) allows
constexpr double kSample = 0.02; // m of arc length between route samples

// Elevation range of the route's centre-line surface, and the walking time its segment speeds command
// (distance along the surface over speed; on stairs along the mean flight slope, as the trunk goes).
struct RouteFigures {
  double elevation_range = 0.0, commanded_time = 0.0;
};
RouteFigures figures(const Route& route) {
  RouteFigures f;
  double z_min = route.at(0.0).position.z(), z_max = z_min;
  for (double s = 0.5 * kSample; s < route.length(); s += kSample) {
    const RoutePoint p = route.at(s);
    z_min = std::min(z_min, p.position.z()), z_max = std::max(z_max, p.position.z());
    f.commanded_time += kSample / std::cos(p.grade) / p.speed;
  }
  f.elevation_range = z_max - z_min;
  return f;
}

class Sequence : public ::testing::TestWithParam<TableRow> {};

TEST_P(Sequence, RouteMatchesTableIAndClosesOnItsStart) {
  const TableRow row = GetParam();
  const Scenario scenario = loadScenario(kRoot + "/scenarios/sequences/" + row.file + ".yaml");
  const Route route(scenario);
  const RouteFigures f = figures(route);
  std::printf("%-9s route %.2f m (table %.2f), elevation %.2f m (table %.2f), commanded %.1f s (table %.2f)\n",
              row.file, route.length(), row.length, f.elevation_range, row.elevation, f.commanded_time,
              row.duration);
  EXPECT_NEAR(route.length(), row.length, kLengthTolerance * row.length);
  if (row.elevation > 0.0)
    EXPECT_NEAR(f.elevation_range, row.elevation, kElevationTolerance * row.elevation);
  else
    EXPECT_LT(f.elevation_range, kFlat);
  EXPECT_NEAR(f.commanded_time, row.duration, kDurationTolerance * row.duration);
  // The time limit leaves room for the walk (start, stop and a slower gait than commanded).
  EXPECT_GT(scenario.duration, 1.05 * f.commanded_time);
  // Back on the start, at the start height, heading the way it set off.
  const RoutePoint start = route.at(0.0), end = route.at(route.length());
  EXPECT_LT((end.position - start.position).head<2>().norm(), 0.01);
  EXPECT_NEAR(end.position.z(), start.position.z(), 0.001);
  EXPECT_NEAR(std::remainder(end.heading - start.heading, 2.0 * M_PI), 0.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(TableI, Sequence, ::testing::ValuesIn(kTableI),
                         [](const auto& info) { return std::string(info.param.file); });

// The paper's radar-drift cases: cars and pedestrians pass at close range.
class RadarDriftCase : public ::testing::TestWithParam<const char*> {};

TEST_P(RadarDriftCase, HasCarsAndPedestriansPassingClose) {
  const Scenario scenario = loadScenario(kRoot + "/scenarios/sequences/" + GetParam() + ".yaml");
  // An actor passes close when its path runs 1-3.5 m beside the centre line (the car's side then within
  // 1-3 m of the robot) and it keeps coming back (ping-pong or a stream: several passes).
  int cars = 0, pedestrians = 0;
  for (const ActorSpec& a : scenario.actors) {
    const bool close = std::all_of(a.path.begin(), a.path.end(), [&](const PathPoint& p) {
      const double reach = a.type == ActorType::Pedestrian ? 3.0 : 3.5;
      return std::abs(p.offset) >= 1.0 && std::abs(p.offset) <= reach;
    });
    if (!close || a.repeat != -1) continue;
    (a.type == ActorType::Pedestrian ? pedestrians : cars) += 1;
  }
  EXPECT_GE(cars, 1);
  EXPECT_GE(pedestrians, 2);
}

INSTANTIATE_TEST_SUITE_P(Sequences, RadarDriftCase, ::testing::Values("stair", "under", "garage"));

// ------------------------------------------------------------------------------------ stress

RunSummary walkStress(const std::string& name, const std::string& out = "") {
  const Scenario scenario = loadScenario(kRoot + "/scenarios/stress/" + name + ".yaml");
  World world(scenario, kRobot);
  Simulation simulation(world);
  return simulation.run(scenario.duration, out);
}

class Stress : public ::testing::TestWithParam<const char*> {};

// The realistic profile's rubber-on-concrete friction lets a shank graze a step nose now and then: no fall, and
// at most 1 % of the steps (the gait's foothold rework is issue 13), as in test_walking.
TEST_P(Stress, WalksToTheEndWithoutFalling) {
  const RunSummary s = walkStress(GetParam());
  ASSERT_FALSE(s.fall.has_value()) << s.fall->reason << " at t = " << s.fall->time << " s, s = " << s.fall->s << " m";
  EXPECT_TRUE(s.completed) << "reached " << s.progress << " of " << s.route_length << " m";
  const double shank_share = s.shankContactShare();
  std::cout << GetParam() << ": shank contact " << 100.0 * shank_share << " % of steps\n";
  EXPECT_LT(shank_share, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Stress, ::testing::Values("occlusion", "dropout", "clutter"));

// Stance feet (normal force above 20 N) whose centre lies in x in [x0, x1), from feet.csv (the ice and
// soft routes run along world +x, so x is the arc length): their mean horizontal speed (slip, plus the
// sphere's rolling) and the mean height of their centre (world z).
struct StanceFeet {
  double speed = 0.0, height = 0.0;
};
StanceFeet stanceFeet(const std::string& feet_csv, double x0, double x1) {
  std::ifstream in(feet_csv);
  std::string line;
  std::getline(in, line);  // header: t, then per foot px py pz vx vy vz fx fy fz
  StanceFeet sum;
  long count = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream row(line);
    for (std::string field; std::getline(row, field, ',');) v.push_back(std::stod(field));
    if (v.size() != 37) continue;
    for (int foot = 0; foot < 4; ++foot) {
      const double* f = v.data() + 1 + 9 * foot;
      if (f[8] <= 20.0 || f[0] < x0 || f[0] >= x1) continue;
      sum.speed += std::hypot(f[3], f[4]), sum.height += f[2], ++count;
    }
  }
  if (count > 0) sum.speed /= count, sum.height /= count;
  return sum;
}

// Walks stress/<name> into a fresh folder, expecting the robot to reach the end on its feet; returns the folder,
// which goes when the caller is done with it.
ScratchDir walkStressToTheEnd(const std::string& name) {
  ScratchDir dir("stress_" + name);
  const RunSummary s = walkStress(name, dir.path().string());
  EXPECT_FALSE(s.fall.has_value()) << s.fall->reason << " at t = " << s.fall->time << " s, s = " << s.fall->s << " m";
  EXPECT_TRUE(s.completed);
  return dir;
}

TEST(Stress, IceMakesTheStanceFeetSlideAndTheRobotKeepsWalking) {
  const ScratchDir dir = walkStressToTheEnd("ice");
  const std::string feet = (dir / "feet.csv").string();
  const double flat_ice = stanceFeet(feet, 4.0, 10.0).speed, slope_ice = stanceFeet(feet, 15.0, 18.0).speed;
  const double dry = stanceFeet(feet, 19.0, 29.0).speed;
  std::printf("mean stance-foot speed: flat ice %.3f m/s, icy slope %.3f m/s, dry %.3f m/s\n", flat_ice, slope_ice,
              dry);
  EXPECT_GT(flat_ice, 2.0 * dry);
  EXPECT_GT(slope_ice, 4.0 * dry);
}

TEST(Stress, SoftGroundLetsTheStanceFeetSinkAndTheRobotKeepsWalking) {
  const ScratchDir dir = walkStressToTheEnd("soft");
  // Both stretches are flat at height 0: the soft patch's first 4 m and the dry end.
  const std::string feet = (dir / "feet.csv").string();
  const double soft = stanceFeet(feet, 3.0, 7.0).height, dry = stanceFeet(feet, 20.5, 24.0).height;
  std::printf("mean stance-foot centre height: soft %.4f m, dry %.4f m\n", soft, dry);
  EXPECT_GT(dry - soft, 0.01);
}

}  // namespace
}  // namespace coral::sim
