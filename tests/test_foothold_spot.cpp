// Where footholds go on a flight of stairs (sim/foothold_spot): off the step edges by the margins, and not up
// onto the tread above when the foot falls just short of its riser.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/source_paths.hpp"
#include "sim/foothold_spot.hpp"
#include "sim/scenario.hpp"
#include "sim/terrain_probe.hpp"
#include "sim/world.hpp"
#include "tests/test_support.hpp"

namespace coral::sim {
namespace {

// A 2-m wide flight up along +x: risers at x = 1.0, 1.3, 1.6, 1.9, treads 0.15 m apart.
constexpr double kFirstRiser = 1.0, kRun = 0.30, kRise = 0.15;

class FootholdSpotOnStairs : public ::testing::Test {
 protected:
  FootholdSpotOnStairs()
      : world_(parseScenario(test::scenarioHead("flight") +
                                 "    - straight: {length: 1}\n"
                                 "    - stairs: {direction: up, steps: 4, rise: 0.15, run: 0.30}\n"
                                 "    - straight: {length: 1}\n",
                             "flight.yaml"),
               coral::robotModelPath().string()),
        probe_(world_.model(), world_.data()) {}

  FootholdSpot spotAt(const Eigen::Vector2d& xy, const Eigen::Vector2d& along, double prefer = 0.0) const {
    return clearFootholdSpot(probe_, xy, along, 2.0, prefer, margins_);
  }

  World world_;
  TerrainProbe probe_;
  FootholdMargins margins_;
};

TEST_F(FootholdSpotOnStairs, TheFlightIsWhereTheTestSaysItIs) {
  EXPECT_NEAR(probe_.height(kFirstRiser + 0.5 * kRun, 0.0, 2.0, -1.0), kRise, 1e-9);
  EXPECT_NEAR(probe_.height(kFirstRiser + 1.5 * kRun, 0.0, 2.0, -1.0), 2.0 * kRise, 1e-9);
}

// 1 cm short of the second riser the nearest clear spot along the way is past it, 8 cm on (the drop behind
// needs 7 cm); in front of it is 10 cm back (the riser ahead needs 11). The foot stays on its own tread.
TEST_F(FootholdSpotOnStairs, AFootJustShortOfARiserStaysOnItsTread) {
  const double riser = kFirstRiser + kRun;
  const FootholdSpot spot = spotAt({riser - 0.01, 0.0}, {1.0, 0.0});
  EXPECT_TRUE(spot.clear);
  const double x = riser - 0.01 + spot.shift;
  EXPECT_LT(x, riser);
  EXPECT_GE(riser - x, margins_.riser_ahead - 0.005);
  EXPECT_NEAR(riser - x, margins_.riser_ahead, 0.011);  // no further back than the margin asks
}

// A spot an earlier plan of the swing already put on the tread above is kept there: the rise counts from
// the preferred spot, not from the Raibert point.
TEST_F(FootholdSpotOnStairs, ASpotAlreadyOnTheTreadAboveIsKept) {
  const double riser = kFirstRiser + kRun;
  const FootholdSpot spot = spotAt({riser - 0.01, 0.0}, {1.0, 0.0}, /*prefer=*/0.09);
  EXPECT_TRUE(spot.clear);
  EXPECT_NEAR(spot.shift, 0.09, 1e-9);
}

// The first step down the flight (walking -x from its top, whose edge is at x = 1.9), a hind foot whose hip is
// still 2 cm behind the edge: the margins alone put the foot 16 cm past the edge, where its shank lies across
// the nose; with the leg's geometry the spot found keeps the shank clear over the stance.
TEST_F(FootholdSpotOnStairs, AShankAcrossTheNoseBehindRulesASpotOut) {
  const double top = 1.9, top_z = 4 * kRise;
  const Eigen::Vector2d xy(top - 0.13, 0.0), along(-1.0, 0.0);
  const LegOverFoothold leg{{top + 0.02, 0.0, top_z + 0.43}, {top - 0.235, 0.0, top_z + 0.36}, LegLinks{}, 0.04};
  // The terrain in the leg's plane (a along the walk, from xy), and the shank's clearance with the foot at a spot.
  std::vector<SagittalPoint> ground;
  for (int k = -60; k <= 60; ++k) ground.emplace_back(0.01 * k, probe_.height(xy.x() - 0.01 * k, 0.0, 2.0, -1.0));
  auto clearanceAt = [&](const FootholdSpot& spot) {
    const SagittalPoint foot(spot.shift, probe_.height(xy.x() - spot.shift, 0.0, 2.0, -1.0) + leg.foot_radius);
    const SagittalPoint hip(-leg.hip_at_touchdown.x() + xy.x(), leg.hip_at_touchdown.z());
    return shankClearance(hip, foot, leg.links, ground);
  };
  const FootholdSpot by_margins = clearFootholdSpot(probe_, xy, along, 2.0, 0.0, margins_);
  ASSERT_TRUE(by_margins.clear);
  EXPECT_LT(clearanceAt(by_margins), margins_.shank);
  const FootholdSpot by_leg = clearFootholdSpot(probe_, xy, along, 2.0, 0.0, margins_, leg);
  EXPECT_TRUE(by_leg.clear);
  EXPECT_GE(clearanceAt(by_leg), margins_.shank);
}

// Far from any edge nothing moves, at any heading.
TEST_F(FootholdSpotOnStairs, MidTreadNothingMoves) {
  for (const double heading : {0.0, 0.5, -0.9}) {
    const FootholdSpot spot = spotAt({kFirstRiser + 1.5 * kRun, 0.0}, {std::cos(heading), std::sin(heading)});
    EXPECT_TRUE(spot.clear);
    EXPECT_DOUBLE_EQ(spot.shift, 0.0) << "heading " << heading;
  }
}

}  // namespace
}  // namespace coral::sim
