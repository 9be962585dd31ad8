// View culling (render/view_culling.hpp) on a small world seen from a fixed camera: geoms in view stay,
// geoms behind the camera go, and a geom out of view whose shadow falls into it stays. No GL is needed:
// the scene is what mjv_updateScene makes of the model.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "render/view_culling.hpp"
#include "tests/mujoco_models.hpp"

namespace {

// The camera at the origin, 1 m up, looking along +x; the sun shines down and towards +y, so a box floating
// 10 m up and 10 m to the camera's right, out of the frame, throws its shadow into it, 2 m to the right of
// the box ahead.
constexpr const char* kWorld = R"(
<mujoco>
  <worldbody>
    <light name="sun" directional="true" castshadow="true" pos="0 0 20" dir="0 0.8 -1"/>
    <geom name="ground" type="plane" size="50 50 0.1"/>
    <geom name="ahead" type="box" pos="5 0 0.5" size="0.5 0.5 0.5"/>
    <geom name="behind" type="box" pos="-8 0 0.5" size="0.5 0.5 0.5"/>
    <geom name="far_left" type="sphere" pos="0 40 0.5" size="0.5"/>
    <geom name="floating" type="box" pos="5 -10 10" size="0.5 0.5 0.5"/>
    <camera name="view" pos="0 0 1" xyaxes="0 -1 0 0 0 1" fovy="45"/>
  </worldbody>
</mujoco>)";

class ViewCulling : public ::testing::Test {
 protected:
  void SetUp() override {
    mjv_defaultScene(&scene_);  // first, so that TearDown may free it whatever fails below
    model_ = coral::test::compileMjcf(kWorld);
    ASSERT_TRUE(model_);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    mjv_defaultOption(&option_);
    mjv_makeScene(model_.get(), &scene_, 100);
    mjv_defaultCamera(&camera_);
    camera_.type = mjCAMERA_FIXED;
    camera_.fixedcamid = mj_name2id(model_.get(), mjOBJ_CAMERA, "view");
  }
  void TearDown() override { mjv_freeScene(&scene_); }

  // The names of the model geoms left in a 4:3 frame's scene.
  std::set<std::string> kept(bool shadows) {
    mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
    scene_.flags[mjRND_SHADOW] = shadows;
    const int before = scene_.ngeom;
    const int removed = coral::render::cullUnseenGeoms(model_.get(), scene_, 4.0 / 3.0);
    EXPECT_EQ(scene_.ngeom, before - removed);
    std::set<std::string> names;
    for (int i = 0; i < scene_.ngeom; ++i) {
      if (scene_.geoms[i].objtype == mjOBJ_GEOM) names.insert(mj_id2name(model_.get(), mjOBJ_GEOM, scene_.geoms[i].objid));
    }
    return names;
  }

  coral::test::MjModelPtr model_;
  coral::test::MjDataPtr data_;
  mjvOption option_;
  mjvScene scene_;
  mjvCamera camera_;
};

TEST_F(ViewCulling, KeepsWhatTheFrameShowsOrIsShadowedByAndDropsTheRest) {
  EXPECT_EQ(kept(true), (std::set<std::string>{"ground", "ahead", "floating"}));
}

// Path segments are decorations: one behind the camera goes, one from behind it into the view stays.
TEST_F(ViewCulling, PathSegmentsBehindTheCameraGoAndThoseReachingIntoTheViewStay) {
  mjv_updateScene(model_.get(), data_.get(), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  auto line = [&](double ax, double bx) {
    mjvGeom* g = scene_.geoms + scene_.ngeom++;
    const float rgba[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    mjv_initGeom(g, mjGEOM_LINE, nullptr, nullptr, nullptr, rgba);
    mjv_makeConnector(g, mjGEOM_LINE, 3.0, ax, 0.0, 0.1, bx, 0.0, 0.1);
    g->category = mjCAT_DECOR;
    g->label[0] = ax > 0.0 || bx > 0.0 ? 'k' : 'c';  // the one to keep, the one to cull
  };
  line(-12.0, -11.0);
  line(-3.0, 4.0);
  coral::render::cullUnseenGeoms(model_.get(), scene_, 4.0 / 3.0);
  std::string lines;
  for (int i = 0; i < scene_.ngeom; ++i) {
    if (scene_.geoms[i].category == mjCAT_DECOR) lines += scene_.geoms[i].label[0];
  }
  EXPECT_EQ(lines, "k");
}

TEST_F(ViewCulling, WithoutShadowsOnlyTheViewCounts) {
  EXPECT_EQ(kept(false), (std::set<std::string>{"ground", "ahead"}));
}

TEST_F(ViewCulling, AShadowFromALampThatIsNotTheSunKeepsEverything) {
  model_->light_directional[0] = 0;
  EXPECT_EQ(kept(true), (std::set<std::string>{"ground", "ahead", "behind", "far_left", "floating"}));
}

}  // namespace
