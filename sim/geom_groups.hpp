#pragma once
// MuJoCo geom groups of the built world, shared by the world builder, ray casts and rendering.
namespace coral::sim {

inline constexpr int kTerrainGroup = 0;       // ground, treads, ramps, trail height fields, patches
inline constexpr int kRobotGroup = 1;         // the quadruped
inline constexpr int kSurroundingsGroup = 2;  // walls, partitions, pillars, trees, parked cars, ceilings
inline constexpr int kActorGroup = 3;         // cars, buses, pedestrians (no physical collision)

}  // namespace coral::sim
