#pragma once
// Where a foothold may go on stepped terrain: moved along the walking direction until it sits well inside a
// tread. A round foot on a tread's nose rolls off, and a shank that leans over a riser hits its nose. A riser
// rising ahead of the foot must be `riser_ahead` away (climbing, the shank leans over it late in stance), one
// rising behind it `riser_behind` (descending, the knee is behind and above the foot); a drop either side
// only `edge` (the foot's radius plus a little). Distances are along the walking direction (an edge crossed
// at an angle, out of a turn onto a flight, is nearer than that).
#include <Eigen/Core>
#include <optional>

#include "sim/shank_clearance.hpp"
#include "sim/terrain_probe.hpp"

namespace coral::sim {

struct FootholdMargins {
  double edge = 0.07;          // m from a drop either side (the foot's 0.04 m radius plus a little)
  double riser_ahead = 0.11;   // m from a riser rising ahead of the foot (the shank leans over it)
  double riser_behind = 0.16;  // m from a riser rising behind it (descending, the knee trails high)
  double shank = 0.02;         // m the shank's capsule keeps from the terrain over the stance
};

// The leg whose foothold is sought, as the trot predicts it: where its hip pitch joint will be when the foot
// touches down and when it lifts off again, and its links. With it, a spot must also let the shank clear
// the terrain (sim/shank_clearance) at touchdown, mid-stance and lift-off, the foot rolled on meanwhile.
struct LegOverFoothold {
  Eigen::Vector3d hip_at_touchdown = Eigen::Vector3d::Zero();
  Eigen::Vector3d hip_at_lift_off = Eigen::Vector3d::Zero();
  LegLinks links;
  double foot_radius = 0.04;  // m, the foot's centre is this over the ground
};

// A foothold's shift along the walking direction, and whether it keeps every margin.
struct FootholdSpot {
  double shift = 0.0;
  bool clear = true;
};

// The spot for a foothold at `xy`, within half a 0.34 m tread of it along `along` (a unit vector), probed
// with rays from `from_z`. Of the clear spots, the one nearest `prefer` (m along `along`: where an earlier
// plan of the same swing put it), a spot ahead of and higher than that one counting its rise as distance
// too (a foot set on a tread above and ahead of the one under its hip folds the leg, and the knee drops
// behind the tread's nose with the shank across it). When the tread is too short for the margins, the spot
// that breaks them least (each edge's distance over its margin, worst edge first), marked unclear. With
// `leg`, a spot clear of the margins must also leave its shank `margins.shank` over the terrain.
FootholdSpot clearFootholdSpot(const TerrainProbe& probe, const Eigen::Vector2d& xy, const Eigen::Vector2d& along,
                               double from_z, double prefer, const FootholdMargins& margins = {},
                               const std::optional<LegOverFoothold>& leg = std::nullopt);

}  // namespace coral::sim
