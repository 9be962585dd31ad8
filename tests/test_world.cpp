// World: scenarios compile into MuJoCo models whose terrain matches the route, the robot starts
// standing on its feet, and actors move as scripted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "common/source_paths.hpp"
#include "sim/route_follower.hpp"
#include "sim/terrain_probe.hpp"
#include "sim/world.hpp"
#include "tests/test_support.hpp"

namespace coral::sim {
namespace {

const std::string kRobot = coral::robotModelPath().string();
std::string scenarioPath(const std::string& name) {
  return coral::scenariosDir().string() + "/" + name + ".yaml";
}

// Height of the first terrain (group 0) surface below (x, y), or NaN.
double terrainHeight(const World& w, double x, double y, double from_z = 50.0) {
  const mjtByte groups[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  const mjtNum pnt[3] = {x, y, from_z};
  const mjtNum down[3] = {0.0, 0.0, -1.0};
  int geom = -1;
  const double d = mj_ray(w.model(), w.data(), pnt, down, groups, 1, -1, &geom);
  return d < 0.0 ? std::nan("") : from_z - d;
}

int terrainGeomBelow(const World& w, double x, double y) {
  const mjtByte groups[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  const mjtNum pnt[3] = {x, y, 50.0};
  const mjtNum down[3] = {0.0, 0.0, -1.0};
  int geom = -1;
  mj_ray(w.model(), w.data(), pnt, down, groups, 1, -1, &geom);
  return geom;
}

class WorldOfScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(WorldOfScenario, CompilesAndTheRobotStandsOnItsFeet) {
  // The ideal robot's four feet are alike: all touch. (With kinematic_calibration the legs differ by a few
  // millimetres and the longest one touches first: tests/test_physical_mechanisms.cpp.)
  Scenario sc = loadScenario(scenarioPath(GetParam()));
  sc.sensors.mechanisms = ErrorMechanisms::ideal();
  const World w(sc, kRobot);
  const mjModel* m = w.model();
  const mjData* d = w.data();
  ASSERT_NE(m, nullptr);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(m->opt.timestep, 0.001);
  EXPECT_EQ(m->nmocap, static_cast<int>(sc.actors.size()));

  const int trunk = mj_name2id(m, mjOBJ_BODY, "trunk");
  ASSERT_GE(trunk, 0);
  const double ground = w.route().at(0.0).position.z();
  EXPECT_GT(d->xpos[3 * trunk + 2] - ground, 0.45);
  EXPECT_NEAR(d->xpos[3 * trunk + 0], 0.0, 1e-9);
  EXPECT_NEAR(d->xpos[3 * trunk + 1], 0.0, 1e-9);

  // Nothing but feet touches anything, and every foot touches the terrain.
  int feet_in_contact = 0;
  for (const char* leg : {"FL", "FR", "HL", "HR"}) {
    const int foot = mj_name2id(m, mjOBJ_GEOM, (std::string(leg) + "_foot").c_str());
    ASSERT_GE(foot, 0);
    bool touching = false;
    for (int i = 0; i < d->ncon; ++i) {
      touching |= d->contact[i].geom1 == foot || d->contact[i].geom2 == foot;
    }
    feet_in_contact += touching;
  }
  EXPECT_EQ(feet_in_contact, 4);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const char* n1 = mj_id2name(m, mjOBJ_GEOM, c.geom1);
    const char* n2 = mj_id2name(m, mjOBJ_GEOM, c.geom2);
    const std::string robot = m->geom_group[c.geom1] == kRobotGroup ? (n1 ? n1 : "") : (n2 ? n2 : "");
    const int other = m->geom_group[c.geom1] == kRobotGroup ? c.geom2 : c.geom1;
    EXPECT_TRUE(robot.size() > 5 && robot.substr(robot.size() - 5) == "_foot") << robot;
    EXPECT_EQ(m->geom_group[other], kTerrainGroup) << (n1 ? n1 : "?") << " - " << (n2 ? n2 : "?");
    EXPECT_GT(c.dist, -0.002);
  }
  // The keyframe holds the start pose.
  ASSERT_GE(m->nkey, 1);
  for (int i = 0; i < m->nq; ++i) EXPECT_EQ(m->key_qpos[i], d->qpos[i]);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, WorldOfScenario,
                         ::testing::Values("flat_loop", "slope", "stairs", "trail", "narrow", "actors",
                                           "mixed_loop"));

TEST(World, RayDownOverEveryStairTreadHitsTheTreadHeight) {
  const World w(loadScenario(scenarioPath("stairs")), kRobot);
  const Route& r = w.route();
  const auto& segments = w.scenario().route.segments;
  int treads = 0;
  for (const Segment& seg : segments) {
    if (seg.type != SegmentType::Stairs) continue;
    for (int k = 0; k < seg.steps; ++k) {
      for (double offset : {-0.6, 0.0, 0.6}) {
        const double s = seg.s0 + (k + 0.5) * seg.run;
        const Eigen::Vector3d p = r.toWorld(s, offset);
        const double expected = r.at(s).position.z();
        EXPECT_NEAR(terrainHeight(w, p.x(), p.y()), expected, 1e-9) << "s " << s;
        EXPECT_NEAR(expected, (seg.up ? 1.6 - 0.16 * (9 - k) : 1.6 - 0.16 * (k + 1)), 1e-9);
      }
      ++treads;
    }
  }
  EXPECT_EQ(treads, 20);
}

TEST(World, TerrainFollowsTheRouteEverywhere) {
  // Rays down across the whole mixed loop (stairs, ramps, trails, turns at several heights) land on
  // the route's surface, and just outside the route's width they fall to the lower ground.
  const World w(loadScenario(scenarioPath("mixed_loop")), kRobot);
  const Route& r = w.route();
  const double hw = 0.5 * w.scenario().route.width;
  int checked = 0;
  for (double s = 0.05; s < r.length(); s += 0.25) {
    const RoutePoint rp = r.at(s);
    const Segment& seg = w.scenario().route.segments[rp.segment];
    if (seg.type == SegmentType::Stairs) {
      const double u = std::fmod(s - seg.s0, seg.run);
      if (u < 0.01 || u > seg.run - 0.01) continue;  // too close to a riser
    }
    const double tol = seg.type == SegmentType::Trail ? seg.roughness + 1e-6 : 1e-6;
    for (double offset : {-0.95 * hw, 0.0, 0.95 * hw}) {
      const Eigen::Vector3d p = r.toWorld(s, offset);
      EXPECT_NEAR(terrainHeight(w, p.x(), p.y()), rp.position.z(), tol) << "s " << s << " offset " << offset;
    }
    // Outside the route the ground is the base plane, at or below the lowest terrain.
    if (rp.position.z() > 1.0) {
      for (double offset : {-(hw + 0.1), hw + 0.1}) {
        const Eigen::Vector3d p = r.toWorld(s, offset);
        EXPECT_LT(terrainHeight(w, p.x(), p.y()), 0.0) << "s " << s << " offset " << offset;
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 900);
}

TEST(World, TrailIsRoughAndDeterministic) {
  const Scenario sc = loadScenario(scenarioPath("trail"));
  const World a(sc, kRobot);
  const World b(sc, kRobot);
  Scenario other_seed = sc;
  other_seed.seed += 1;
  const World c(other_seed, kRobot);
  EXPECT_EQ(a.mjcf(), b.mjcf());
  ASSERT_GT(a.model()->nhfielddata, 1000);
  ASSERT_EQ(a.model()->nhfielddata, c.model()->nhfielddata);
  int same = 0, differ = 0;
  for (int i = 0; i < a.model()->nhfielddata; ++i) {
    same += a.model()->hfield_data[i] == b.model()->hfield_data[i];
    differ += a.model()->hfield_data[i] != c.model()->hfield_data[i];
  }
  EXPECT_EQ(same, a.model()->nhfielddata);
  EXPECT_GT(differ, a.model()->nhfielddata / 2);
  // The surface deviates from the mean by up to the roughness, and really is rough.
  const Route& r = a.route();
  double max_dev = 0.0;
  for (double s = 4.0; s < 17.0; s += 0.1) {
    const Eigen::Vector3d p = r.toWorld(s, 0.3);
    max_dev = std::max(max_dev, std::abs(terrainHeight(a, p.x(), p.y()) - p.z()));
  }
  EXPECT_GT(max_dev, 0.5 * 0.04);
  EXPECT_LT(max_dev, 0.04 + 1e-6);
}

TEST(World, GroundPatchesCarryTheirFrictionAndSoftness) {
  const Scenario sc = parseScenario(test::scenarioHead("patches") + R"(    - straight: {length: 4}
    - turn: {angle: 90, radius: 1.5}
    - ramp: {length: 4, grade: 10}
    - stairs: {direction: up, steps: 4, rise: 0.15, run: 0.3}
    - trail: {length: 4, roughness: 0.02}
ground:
  friction: 0.9
  patches:
    - {from: 1, to: 2, friction: 0.1}
    - {from: 5, to: 8, soft: true}
    - {from: 10, to: 11, friction: 0.2}
    - {from: 12, to: 14, friction: 0.3}
sensors: {profile: ideal}  # the scenario's own figures (foot_compression would change the rigid ground's)
)",
                                    "patches.yaml");
  const World w(sc, kRobot);
  const mjModel* m = w.model();
  auto frictionAt = [&](double s) {
    const Eigen::Vector3d p = w.route().toWorld(s, 0.2);
    const int g = terrainGeomBelow(w, p.x(), p.y());
    EXPECT_GE(g, 0);
    return m->geom_friction[3 * g];
  };
  auto solrefAt = [&](double s) {
    const Eigen::Vector3d p = w.route().toWorld(s, -0.3);
    return m->geom_solref[mjNREF * terrainGeomBelow(w, p.x(), p.y())];
  };
  EXPECT_DOUBLE_EQ(frictionAt(0.5), 0.9);
  EXPECT_DOUBLE_EQ(frictionAt(1.5), 0.1);  // straight
  EXPECT_DOUBLE_EQ(frictionAt(2.5), 0.9);
  EXPECT_DOUBLE_EQ(solrefAt(6.0), 0.05);   // turn + ramp
  EXPECT_DOUBLE_EQ(solrefAt(7.5), 0.05);
  EXPECT_DOUBLE_EQ(solrefAt(8.5), 0.02);   // MuJoCo's default
  EXPECT_DOUBLE_EQ(frictionAt(10.5), 0.2); // stairs
  EXPECT_DOUBLE_EQ(frictionAt(13.0), 0.3); // trail
  EXPECT_DOUBLE_EQ(frictionAt(14.5), 0.9);
  // Every terrain geom has priority over the robot's, so its friction is the contact's.
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] == kTerrainGroup) {
      EXPECT_EQ(m->geom_priority[g], 1);
    }
  }
}

TEST(World, NarrowPassageWallsStandWhereTheScenarioSays) {
  const World w(loadScenario(scenarioPath("narrow")), kRobot);
  const mjtByte groups[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  const Eigen::Vector3d p = w.route().toWorld(7.0, 0.0, 1.0);
  for (double dir : {1.0, -1.0}) {
    const mjtNum pnt[3] = {p.x(), p.y(), p.z()};
    const mjtNum vec[3] = {0.0, dir, 0.0};
    int geom = -1;
    EXPECT_NEAR(mj_ray(w.model(), w.data(), pnt, vec, groups, 1, -1, &geom), 0.35, 1e-9);
    EXPECT_EQ(w.model()->geom_group[geom], kSurroundingsGroup);
  }
}

TEST(World, ActorsMoveAtTheirSpeed) {
  World w(loadScenario(scenarioPath("actors")), kRobot);
  Actors& actors = w.actors();
  ASSERT_EQ(actors.size(), 3u);
  mjData* d = w.data();
  const mjModel* m = w.model();
  // The crossing car: 30 m at 5 m/s from t = 2 s, ping-pong forever.
  const int id = actors.mocapId(0);
  ASSERT_GE(id, 0);
  EXPECT_EQ(m->body_mocapid[actors.bodyId(0)], id);
  EXPECT_EQ(actors.actorOfBody(actors.bodyId(0)), 0);
  EXPECT_EQ(actors.actorOfBody(0), -1);
  auto pos = [&](double t) {
    actors.update(t, d);
    return Eigen::Vector3d(d->mocap_pos[3 * id], d->mocap_pos[3 * id + 1], d->mocap_pos[3 * id + 2]);
  };
  const Eigen::Vector3d first = w.route().toWorld(16.0, -15.0);
  EXPECT_NEAR((pos(0.0) - first).norm(), 0.0, 1e-9);  // parked before its start
  EXPECT_NEAR((pos(2.0) - first).norm(), 0.0, 1e-9);
  const Eigen::Vector3d a = pos(3.0), b = pos(4.5);
  EXPECT_NEAR((b - a).norm(), 5.0 * 1.5, 1e-9);
  EXPECT_NEAR((b - a).normalized().dot(Eigen::Vector3d::UnitY()), 1.0, 1e-9);
  EXPECT_NEAR((actors.velocity(0, 3.5) - Eigen::Vector3d(0.0, 5.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(actors.state(0, 3.5).yaw, std::numbers::pi / 2.0, 1e-9);
  // Second pass comes back (t = 2 + 6 + 1).
  EXPECT_NEAR((actors.velocity(0, 9.0) - Eigen::Vector3d(0.0, -5.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(actors.state(0, 9.0).yaw), std::numbers::pi / 2.0, 1e-9);
  EXPECT_NEAR((pos(9.0) - w.route().toWorld(16.0, 10.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(d->mocap_quat[4 * id + 0], std::cos(actors.state(0, 9.0).yaw / 2.0), 1e-12);

  // The first pedestrian walks once, 18 m at 1.3 m/s, then stays at its last point.
  EXPECT_NEAR(actors.velocity(1, 1.0).norm(), 1.3, 1e-9);
  EXPECT_NEAR((actors.state(1, 100.0).position - w.route().toWorld(0.0, 1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(actors.velocity(1, 100.0).norm(), 0.0, 1e-12);

  // Geoms of actors never collide and sit in the actor group.
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    if (actors.actorOfBody(body) < 0) continue;
    EXPECT_EQ(m->geom_group[g], kActorGroup);
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
  }
  // After mj_forward the body is where the mocap pose put it.
  pos(3.0);
  mj_forward(m, d);
  EXPECT_NEAR((Eigen::Vector3d(d->xpos[3 * actors.bodyId(0)], d->xpos[3 * actors.bodyId(0) + 1],
                               d->xpos[3 * actors.bodyId(0) + 2]) -
               a)
                  .norm(),
              0.0, 1e-9);
}

TEST(World, BadRobotFileIsAScenarioError) {
  const Scenario sc = loadScenario(scenarioPath("narrow"));
  EXPECT_THROW(World(sc, "/nonexistent/robot.xml"), ScenarioError);
}


// ------------------------------------------------------------------------------ terrain pieces

World pieceWorld(const std::string& name) {
  Scenario sc = loadScenario(coral::scenariosDir().string() + "/terrain/" + name + ".yaml");
  sc.sensors.mechanisms = ErrorMechanisms::ideal();
  return World(sc, kRobot);
}

// What the feet stand on (the colliding terrain, as the gait's probe sees it) at route coordinates.
double probedHeight(const World& w, const TerrainProbe& probe, double s, double offset) {
  const Eigen::Vector3d p = w.route().toWorld(s, offset);
  return probe.height(p.x(), p.y(), p.z() + 5.0, std::nan(""));
}

TEST(World, CrossSlopeTiltsTheSurfaceAcrossTheRouteAndTwistsInAtItsEnds) {
  const World w = pieceWorld("cross_slope");
  const TerrainProbe probe(w.model(), w.data());
  const Segment& ramp = w.scenario().route.segments[1];
  const double hw = 0.5 * w.scenario().route.width, tilt = std::tan(10.0 * std::numbers::pi / 180.0);
  for (double u = 1.1; u < 3.95; u += 0.4) {  // past the twists (and their last grid cells): the full 10 deg
    const double s = ramp.s0 + u;
    for (double offset : {-0.98 * hw, -0.5 * hw, 0.0, 0.5 * hw, 0.98 * hw}) {
      const double expected = offset * tilt;  // the ramp is level along the route (grade 0)
      EXPECT_NEAR(probedHeight(w, probe, s, offset), expected, 1e-4) << "s " << s << " offset " << offset;
      const Eigen::Vector3d p = w.route().toWorld(s, offset);
      EXPECT_NEAR(terrainHeight(w, p.x(), p.y()), expected, 1e-4) << "drawn, s " << s << " offset " << offset;
    }
  }
  // The left edge stands 2 * hw * tan(10 deg) = 0.35 m above the right one.
  EXPECT_NEAR(probedHeight(w, probe, ramp.s0 + 2.5, 0.98 * hw) - probedHeight(w, probe, ramp.s0 + 2.5, -0.98 * hw),
              2.0 * 0.98 * hw * tilt, 1e-4);
  // At both ends the surface is level, meeting the straights before and after it without a step.
  for (double s : {ramp.s0 + 0.02, ramp.s0 + ramp.length - 0.02}) {
    for (double offset : {-0.9 * hw, 0.9 * hw}) EXPECT_NEAR(probedHeight(w, probe, s, offset), 0.0, 0.005) << s;
  }
}

// The map's ground normal under a foot (what the trot's friction cone is taken about): the cross slope's
// 10 degrees across the route; a tread whose riser or nose lies within the sampling spacing stays level, as
// does flat ground, exactly.
TEST(TerrainProbe, TheGroundNormalTiltsWithASlopeAndStaysLevelOnATreadByAnEdge) {
  const World slope = pieceWorld("cross_slope");
  const TerrainProbe on_slope(slope.model(), slope.data());
  const Segment& ramp = slope.scenario().route.segments[1];
  const Eigen::Vector3d p = slope.route().toWorld(ramp.s0 + 2.0, 0.0);
  const Eigen::Vector3d n = on_slope.normal(p.x(), p.y(), p.z() + 5.0, 0.05);
  EXPECT_NEAR(std::acos(n.z()) * 180.0 / std::numbers::pi, 10.0, 0.05);
  const Eigen::Vector3d left = slope.route().toWorld(ramp.s0 + 2.0, 1.0) - slope.route().toWorld(ramp.s0 + 2.0, 0.0);
  EXPECT_LT(n.head<2>().dot(left.head<2>()), 0.0);  // it leans away from the higher, left side

  const World stairs(parseScenario(test::scenarioHead("flight") + "    - straight: {length: 2}\n"
                                   "    - stairs: {direction: up, steps: 3, rise: 0.15, run: 0.30}\n"
                                   "    - straight: {length: 2}\n", "flight.yaml"),
                     kRobot);
  const TerrainProbe on_stairs(stairs.model(), stairs.data());
  for (const double x : {1.0, 2.03, 2.27, 2.5}) {  // flat; 3 cm past a riser's foot and before a nose; mid-tread
    const Eigen::Vector3d level = on_stairs.normal(x, 0.1, 3.0, 0.05);
    EXPECT_EQ(level, Eigen::Vector3d::UnitZ()) << "x " << x << ": " << level.transpose();
  }
}

TEST(World, SpiralRampClimbsWithTheRouteAcrossItsWholeWidth) {
  const World w = pieceWorld("spiral_up");
  const TerrainProbe probe(w.model(), w.data());
  const Route& r = w.route();
  const Segment& turn = w.scenario().route.segments[1];
  const double hw = 0.5 * w.scenario().route.width, g = turn.grade;
  for (double u = 0.1; u < turn.length; u += 0.2) {
    const double s = turn.s0 + u, expected = u * std::tan(g);
    EXPECT_NEAR(r.at(s).position.z(), expected, 1e-9);
    for (double offset : {-0.95 * hw, -0.5 * hw, 0.0, 0.5 * hw, 0.95 * hw}) {
      // The feet's boxes stay within 2 mm of the helicoid, the drawn tiles (1-degree triangles) too.
      EXPECT_NEAR(probedHeight(w, probe, s, offset), expected, 0.0025) << "s " << s << " offset " << offset;
      const Eigen::Vector3d p = r.toWorld(s, offset);
      EXPECT_NEAR(terrainHeight(w, p.x(), p.y()), expected, 0.0025) << "drawn, s " << s << " offset " << offset;
    }
  }
  // After the half turn the route and the ground are 9.42 m * tan(8 deg) = 1.32 m up, heading back along -x.
  const double top = turn.length * std::tan(g);
  EXPECT_NEAR(top, 1.324, 0.001);
  EXPECT_NEAR(probedHeight(w, probe, turn.s0 + turn.length + 1.0, 0.0), top, 1e-6);
  EXPECT_NEAR(std::cos(r.at(turn.s0 + turn.length + 1.0).heading), -1.0, 1e-9);

  // The route follower asks the trunk to climb with the spiral and to turn with it.
  RouteFollower follower(r);
  GaitCommand c;
  const double dt = 0.02;
  for (double t = 0.0, s = 0.0; s < turn.s0 + 0.6 * turn.length; t += dt, s += 0.8 * dt) {
    const RoutePoint p = r.at(s);
    c = follower.command(t, dt, p.position + Eigen::Vector3d(0, 0, 0.5), p.heading, probe);
  }
  const RoutePoint here = r.at(follower.progress());
  EXPECT_NEAR(c.height - RouteFollowerOptions{}.trunk_height, here.position.z(), 0.03);
  EXPECT_NEAR(c.climb_rate, follower.commandedSpeed() * std::tan(g), 0.02);
  EXPECT_NEAR(c.yaw_rate, follower.commandedSpeed() / turn.radius, 0.02);
}

// The follower takes the surface from the terrain probe (the robot's perception), not from the route: on a
// level trail the route's heights are flat, yet the trunk is asked to ride the bumps under its hips.
TEST(World, RouteFollowerTakesTheSurfaceFromTheProbeNotFromTheRoute) {
  const Scenario sc = parseScenario(test::scenarioHead("bumps") + "    - trail: {length: 6, roughness: 0.1, wavelength: 0.8}\n", "bumps.yaml");
  const World w(sc, kRobot);
  const TerrainProbe probe(w.model(), w.data());
  const Route& r = w.route();
  const RouteFollowerOptions o;
  double largest = 0.0;
  for (double s = 1.0; s < 2.9; s += 0.05) {
    // A fresh follower's first command holds the unsmoothed surface: the mean over the hips' windows.
    RouteFollower follower(r);
    const Eigen::Vector3d p = r.toWorld(s, 0.0, o.trunk_height);
    const GaitCommand c = follower.command(1.0, 0.001, p, r.at(s).heading, probe);
    auto mean = [&](double centre) {
      double sum = 0.0, route_sum = 0.0;
      for (int k = 0; k < 9; ++k) {
        const double u = centre + o.stance_window * (k / 4.0 - 1.0);
        sum += probedHeight(w, probe, u, 0.0);
        route_sum += r.at(u).position.z();
      }
      EXPECT_NEAR(route_sum, 0.0, 1e-12);  // a level trail's route is flat
      return sum / 9.0;
    };
    const double front = mean(s + o.hip_distance), hind = mean(s - o.hip_distance);
    const double raise = o.slope_raise * std::min(1.0, std::abs(front - hind) / (2.0 * o.hip_distance) /
                                                           std::tan(29.0 * std::numbers::pi / 180.0));
    EXPECT_NEAR(c.height, 0.5 * (front + hind) + o.trunk_height + raise, 1e-3) << "s " << s;
    EXPECT_NEAR(c.pitch, -std::atan((front - hind) / (2.0 * o.hip_distance)), 1e-3) << "s " << s;
    largest = std::max(largest, std::abs(c.height - o.trunk_height));
  }
  EXPECT_GT(largest, 0.02);  // the bumps are seen
}

TEST(World, OpenRisersLeaveTheGapsBetweenTreadsOpen) {
  const World open = pieceWorld("open_risers_up");
  Scenario closed_sc = open.scenario();
  closed_sc.route.segments[1].open_risers = false;
  const World closed(closed_sc, kRobot);
  const Segment& flight = open.scenario().route.segments[1];
  const TerrainProbe probe(open.model(), open.data());
  // Every tread is where the closed flight's is, for the feet and for a ray from above.
  for (int k = 0; k < flight.steps; ++k) {
    const double s = flight.s0 + (k + 0.5) * flight.run;
    for (double offset : {-0.6, 0.0, 0.6}) {
      const Eigen::Vector3d p = open.route().toWorld(s, offset);
      EXPECT_NEAR(probedHeight(open, probe, s, offset), (k + 1) * flight.rise, 1e-9);
      EXPECT_NEAR(terrainHeight(open, p.x(), p.y()), terrainHeight(closed, p.x(), p.y()), 1e-9);
    }
  }
  // A ray along the route at half a rise above the first tread: the closed flight's second riser stops it,
  // the open flight lets it through every gap up to the landing at the top.
  const Eigen::Vector3d from = open.route().toWorld(flight.s0 + 0.5 * flight.run, 0.3);  // the flight starts at 0
  const mjtNum pnt[3] = {from.x(), from.y(), 1.5 * flight.rise};
  const mjtNum along[3] = {1.0, 0.0, 0.0};
  const mjtByte terrain[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  int geom = -1;
  EXPECT_NEAR(mj_ray(closed.model(), closed.data(), pnt, along, terrain, 1, -1, &geom), 0.5 * flight.run, 1e-9);
  EXPECT_NEAR(mj_ray(open.model(), open.data(), pnt, along, terrain, 1, -1, &geom),
              (flight.steps - 0.5) * flight.run, 1e-9);
  // Under the flight is the floor at its foot.
  const Eigen::Vector3d below = open.route().toWorld(flight.s0 + 1.5 * flight.run, 0.0);
  EXPECT_NEAR(probe.height(below.x(), below.y(), 1.5 * flight.rise, std::nan("")), 0.0, 1e-9);  // under tread 2
}

TEST(World, LandingsThatTurnAreLevelBetweenTheirFlights) {
  for (const char* name : {"landing_90", "landing_180"}) {
    const World w = pieceWorld(name);
    const TerrainProbe probe(w.model(), w.data());
    const auto& seg = w.scenario().route.segments;
    const Segment& landing = seg[2];
    const double top = seg[1].heightChange();
    for (double u = 0.05; u < landing.length; u += 0.1) {
      for (double offset : {-0.4, 0.0, 0.4}) {
        EXPECT_NEAR(probedHeight(w, probe, landing.s0 + u, offset), top, 1e-6) << name << " u " << u;
      }
    }
    for (int k = 0; k < seg[3].steps; ++k) {
      const double s = seg[3].s0 + (k + 0.5) * seg[3].run;
      EXPECT_NEAR(probedHeight(w, probe, s, 0.3), top + (k + 1) * (seg[3].heightChange() / seg[3].steps), 1e-6)
          << name << " tread " << k;
    }
  }
}

// Static geoms never collide with each other through their contact bits, not through a quadratic list of
// <exclude> pairs (those left pair each static body with its near neighbours, a speed hint: at most 5 a body);
// the robot's geoms still meet every colliding static geom.
TEST(World, StaticGeomsAreKeptApartByContactBitsNotExcludes) {
  for (const char* name : {"mixed_loop", "actors", "narrow"}) {
    const World w(loadScenario(scenarioPath(name)), kRobot);
    const mjModel* m = w.model();
    EXPECT_LE(m->nexclude, 5 * m->nbody) << name;
    const int foot = mj_name2id(m, mjOBJ_GEOM, "FL_foot");
    ASSERT_GE(foot, 0);
    int colliding = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_group[g] == kRobotGroup || (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0)) continue;
      ++colliding;
      EXPECT_EQ(m->geom_contype[g] & m->geom_conaffinity[g], 0) << name << " geom " << g;
      EXPECT_NE(m->geom_contype[foot] & m->geom_conaffinity[g], 0) << name << " geom " << g;
    }
    EXPECT_GT(colliding, 10) << name;
  }
}

// Geom pairs MuJoCo's collision step tests (it asks mjcb_contactfilter about each one) whose bodies are both
// static (welded to the world), with the robot at one place.
int staticPairsTested = 0;
int countStaticPairs(const mjModel* m, mjData*, int g1, int g2) {
  if (m->body_weldid[m->geom_bodyid[g1]] == 0 && m->body_weldid[m->geom_bodyid[g2]] == 0) ++staticPairsTested;
  return !(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

// The excludes keep MuJoCo's broad phase from pairing static bodies: anywhere along a route that comes back
// above itself (Stair's flights, one over another), past parked cars (Under) or over height fields (Trail),
// the collision step tests no geom pair of two static bodies. Its boxes follow the principal axes of all
// geoms, which move with the robot, so the robot is placed every 10 m.
TEST(World, TheCollisionStepTestsNoPairOfStaticGeoms) {
  for (const char* name : {"stair", "under", "trail"}) {
    const World w(loadScenario(scenarioPath(std::string("sequences/") + name)), kRobot);
    mjModel* m = w.model();
    mjData* d = w.data();
    const int root = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "root")];
    mjcb_contactfilter = countStaticPairs;
    int places = 0, total = 0;
    for (double s = 0.0; s < w.route().length(); s += 10.0, ++places) {
      const Eigen::Vector3d p = w.route().at(s).position;
      for (int k = 0; k < 3; ++k) d->qpos[root + k] = p[k] + (k == 2 ? 0.5 : 0.0);
      staticPairsTested = 0;
      mj_forward(m, d);
      total += staticPairsTested;
      EXPECT_EQ(staticPairsTested, 0) << name << " with the robot at s = " << s << " m";
    }
    mjcb_contactfilter = nullptr;
    EXPECT_GT(places, 5) << name;
    EXPECT_EQ(total, 0) << name;
  }
}

// A scenario of the given route segments (YAML list items from line 8 on), 2 m wide.
std::string routeScenario(const std::string& segments) {
  return "name: generated\nseed: 1\nduration: 10\nspeed: 0.85\nroute:\n  width: 2.0\n  segments:\n" + segments;
}

TEST(World, HeightFieldsAreBoundedWithAClearError) {
  // A 1000-m trail with a 5-cm wavelength would need a 6-mm grid: 51 M cells, 200 MB in world.mjb. The parser
  // refuses such a file (sim/scenario.hpp); the world builder, which counts cross-graded ramps too, refuses
  // such a scenario built in code, at the segment's line.
  Scenario sc = parseScenario(
      routeScenario("    - straight: {length: 2}\n    - trail: {length: 10, roughness: 0.05, wavelength: 0.05}\n"),
      "huge.yaml");
  sc.route.segments[1].length = 1000.0;
  try {
    const World w(sc, kRobot);
    FAIL() << "a 51 M-cell height field was built";
  } catch (const ScenarioError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("huge.yaml:9:", 0), 0u) << msg;
    EXPECT_NE(msg.find("4000000"), std::string::npos) << msg;
    EXPECT_NE(msg.find("wavelength"), std::string::npos) << msg;
  }
}

TEST(World, ManySegmentsBuildWithLinearExcludesUpToABound) {
  // 400 segments used to take 53 s to load (a quadratic list of excludes); bench_sim times it now.
  // Built in code: the parser bounds the number of segments on its own (sim/scenario.hpp), the world by
  // its bodies.
  auto straights = [](int n, const std::string& file) {
    Scenario sc = parseScenario(routeScenario("    - straight: {length: 1}\n"), file);
    const Segment one = sc.route.segments.front();
    sc.route.segments.assign(n, one);
    for (int i = 0; i < n; ++i) sc.route.segments[i].s0 = i;
    return sc;
  };
  const World w(straights(400, "long.yaml"), kRobot);
  EXPECT_LE(w.model()->nexclude, 5 * w.model()->nbody);  // linear: near neighbours only
  EXPECT_GE(w.model()->nbody, 400);
  // 2500 bodies overflow MuJoCo's default stack in its collision step (nbody^2 / 2 body pairs): the world
  // gets a stack to match, and steps. Beyond 4000 bodies the scenario is refused, by name.
  const World longer(straights(2500, "longer.yaml"), kRobot);
  EXPECT_GE(longer.model()->nbody, 2500);
  mj_step(longer.model(), longer.data());
  try {
    const World too_long(straights(4100, "too_long.yaml"), kRobot);
    FAIL() << "a world of 4100 segments was built";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("too_long.yaml: the world would have 4", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than the 4000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coral::sim
