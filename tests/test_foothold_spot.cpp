// Where footholds go on a flight of stairs (sim/foothold_spot): off the step edges by the margins, and not up
// onto the tread above when the foot falls just short of its riser.
#include <gtest/gtest.h>

#include <cmath>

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
