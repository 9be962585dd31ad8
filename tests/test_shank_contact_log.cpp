// sim/shank_contact_log: each touch of a robot's shank becomes one episode with what it touched, when and
// where; chatter within ShankContactLog::kMergeGap stays one episode; other robot geoms are not shanks.
#include <gtest/gtest.h>

#include <optional>

#include "mujoco_models.hpp"
#include "sim/shank_contact_log.hpp"

namespace coral::sim {
namespace {

// A floor, an unnamed box, and a free robot whose front-left shank and hind-left thigh reach down to the
// floor and whose hind-right shank stands at the box's side: a trunk at z = -0.19 sinks the three 1 cm into
// the floor, one at z = 0.5 lifts them clear.
const char* kRobot = R"(
<mujoco>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <geom type="box" pos="3 0 0" size="0.1 0.1 0.1"/>
    <body name="trunk" pos="0 0 0">
      <freejoint/>
      <geom name="trunk" type="box" pos="0 0 0.5" size="0.3 0.1 0.05"/>
      <body name="FL_leg" pos="0.3 0.1 0.2">
        <geom name="FL_shank" type="capsule" fromto="0 0 0 0 0 0.2" size="0.02"/>
      </body>
      <geom name="HL_thigh" type="capsule" fromto="-0.3 0.1 0.0 -0.3 0.1 0.2" size="0.02"/>
      <geom name="HR_shank" type="capsule" fromto="2.9 0 0.0 2.9 0 0.2" size="0.02"/>
    </body>
  </worldbody>
</mujoco>)";

// The robot's data and log exist only once its model compiled (compileMjcf fails the test otherwise), so
// that a model that stops compiling fails the test with MuJoCo's message instead of crashing it.
struct Robot {
  test::MjModelPtr model = test::compileMjcf(kRobot);
  test::MjDataPtr data{model ? mj_makeData(model.get()) : nullptr};
  std::optional<ShankContactLog> log =
      model ? std::optional<ShankContactLog>(std::in_place, model.get(), mj_name2id(model.get(), mjOBJ_BODY, "trunk"))
            : std::nullopt;
  double time = 0.0;

  // One step with the trunk at height z.
  bool step(double z, double s = 0.0) {
    data->qpos[2] = z;
    mj_forward(model.get(), data.get());
    const bool touching = log->record(model.get(), data.get(), time, s);
    time += 0.001;
    return touching;
  }
};

TEST(ShankContactLog, OneEpisodePerTouchWithWhatItTouchedWhenAndWhere) {
  Robot robot;
  ASSERT_NE(robot.model, nullptr);
  EXPECT_FALSE(robot.step(0.5));
  EXPECT_TRUE(robot.step(-0.19, 1.25));  // the shanks into the floor and the box, the thigh too
  for (int k = 0; k < 4; ++k) robot.step(-0.19);
  const std::vector<ShankContact>& episodes = robot.log->episodes();
  ASSERT_EQ(episodes.size(), 2u) << "one per shank; the thigh is no shank";
  for (const ShankContact& e : episodes) {
    EXPECT_DOUBLE_EQ(e.time, 0.001);
    EXPECT_DOUBLE_EQ(e.s, 1.25);
    EXPECT_EQ(e.steps, 5);
    EXPECT_NEAR(e.duration, 0.004, 1e-12);
  }
  const bool fl_first = episodes[0].shank == "FL_shank";
  const ShankContact& fl = episodes[fl_first ? 0 : 1];
  const ShankContact& hr = episodes[fl_first ? 1 : 0];
  EXPECT_EQ(fl.shank, "FL_shank");
  EXPECT_EQ(fl.touched, "floor");
  EXPECT_NEAR(fl.point[0], 0.3, 0.021);  // under the shank's capsule, at the floor
  EXPECT_NEAR(fl.point[1], 0.1, 0.021);
  EXPECT_NEAR(fl.point[2], 0.0, 0.011);
  EXPECT_EQ(hr.shank, "HR_shank");
  EXPECT_TRUE(hr.touched == "floor" || hr.touched == "the world") << hr.touched;  // the box has no name
}

TEST(ShankContactLog, ChatterWithinTheMergeGapIsOneTouchALongerBreakANewOne) {
  Robot robot;
  ASSERT_NE(robot.model, nullptr);
  auto touchFor = [&](int steps) {
    for (int k = 0; k < steps; ++k) robot.step(-0.19);
  };
  auto liftFor = [&](int steps) {
    for (int k = 0; k < steps; ++k) EXPECT_FALSE(robot.step(0.5));
  };
  touchFor(3);
  liftFor(5);  // 5 ms off: within the 10-ms gap
  touchFor(2);
  liftFor(30);  // off for longer than the gap
  touchFor(1);
  std::vector<ShankContact> fl;
  for (const ShankContact& e : robot.log->episodes())
    if (e.shank == "FL_shank") fl.push_back(e);
  ASSERT_EQ(fl.size(), 2u);
  EXPECT_EQ(fl[0].steps, 5);
  EXPECT_NEAR(fl[0].duration, 0.009, 1e-12);  // from its first touching step (t = 0) to its last (9 ms)
  EXPECT_EQ(fl[1].steps, 1);
  EXPECT_NEAR(fl[1].time, 0.040, 1e-12);
  const std::optional<ShankContact> longest = longestShankContact(robot.log->episodes());
  ASSERT_TRUE(longest.has_value());
  EXPECT_EQ(longest->steps, 5);
  EXPECT_EQ(describe(fl[0]).substr(0, 21), "FL_shank on floor at ");
  EXPECT_NE(describe(fl[0]).find(" from t = 0.000 s for 0.009 s (5 steps), robot at s = 0.00 m"), std::string::npos)
      << describe(fl[0]);
  EXPECT_FALSE(longestShankContact({}).has_value());
}

}  // namespace
}  // namespace coral::sim
