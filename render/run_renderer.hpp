#pragma once
// Draws a recorded run through MuJoCo's renderer, off-screen: the world as simulated, the robot in its
// recorded posture (trunk pose from the ground truth, joint angles from the encoders, each holding its last
// valid value through dropouts), the actors where they were, the ground-truth path and every method's path
// up to the frame's time (aligned at the first pose, trajectory_alignment.hpp) in fixed colours with a
// legend, the latest radar scan as points coloured by status (radar_point_status.hpp), and a clock.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/radar_point_status.hpp"
#include "render/run_recording.hpp"

namespace coral::render {

enum class CameraView {
  Follow,    // behind and beside the robot, turning with its smoothed heading
  Overview,  // fixed, looking down on the whole ground-truth path
};

struct RenderOptions {
  int width = 640, height = 480;  // px
  CameraView camera = CameraView::Follow;
  // Follow camera. 4 m at MuJoCo's 45 deg field of view puts the 1.1 m robot across about a third of the
  // frame, with the radar's near field (its points within ~5 m) in view ahead of it.
  double follow_distance = 4.0;     // m from the trunk
  double follow_elevation = -22.0;  // deg, looking down
  double follow_azimuth = -35.0;    // deg from the heading: behind, a little to the robot's right
  double follow_heading_window = 1.5;  // s of heading averaged, so the camera does not sway with the trot
  double overview_elevation = -60.0;   // deg
  double path_spacing = 0.05;        // m between the vertices of a drawn path
  // m a drawn path may stray from the recorded one where a straight segment replaces vertices (each path
  // is one GL line strip, render/path_strips.hpp). 5 mm is under a pixel at the follow camera (640x480 at
  // 45 deg fovy spans 7 mm per pixel 4 m away).
  double path_tolerance = 0.005;
  float path_width = 3.0f;           // px
  double radar_point_size = 0.045;   // m, radius of a drawn radar point
  double radar_hold = 0.1;           // s a scan stays drawn (two frames of the 20 Hz radar)
  int max_geoms = 60000;             // MuJoCo scene capacity: the world's geoms and the frame's markers
  // Software rendering pays per sample: 2x multisampling about doubles a frame's time, and shadows cost
  // about half of it, much of that in filling and clearing the shadow map (bench/bench_render.cpp measures
  // each). world.xml's 4096-px map spans the whole world, 70-110 m for a sequence: 3.4-5.4 cm texels.
  // The follow camera's map spans `follow_shadow_radius` around the camera's focus instead: a 2048-px map
  // then has 2.4-cm texels, for a quarter of the texels to fill. Beyond that radius, 25 m ahead of a camera
  // 4 m behind the robot, the world is drawn without shadows. The overview keeps the world's map, and so
  // does a world whose extent (the half side of its map) is under twice the radius, as a short scenario's
  // 15-25 m: its own map is then at least as fine.
  bool shadows = true;
  int multisamples = 0;  // anti-aliasing samples of the off-screen buffer
  double follow_shadow_radius = 25.0;  // m, half the side of the follow camera's shadow map (0: the world's)
  // px of the shadow map's side (0: 2048 for the follow camera's map, world.xml's 4096 for the world's)
  int shadow_size = 0;
  // Tessellation of MuJoCo's built-in shapes (0: MuJoCo's, 28 slices, 16 stacks, 4 x 4 quads per box face),
  // paid per vertex on the CPU by llvmpipe, twice with shadows. At 640x480 a 4.5-cm radar sphere spans a few
  // pixels and a leg's capsule about ten, so 12 slices and 8 stacks draw them the same, and flat box faces
  // need one quad each (MuJoCo splits them only for per-vertex lighting): a 6-s clip of the Stair sequence
  // took 20.3 s of CPU against 32.5 s with MuJoCo's figures, its frames alike to the eye.
  int slices = 12;
  int stacks = 8;
  int box_quads = 1;
  // MuJoCo mirrors the scene in the first reflective plane or box it draws: a whole extra pass, 10 % of a
  // frame and 40 % with a 300-s run's long paths (bench_render). The ground's reflectance of 0.05 mirrors
  // the cars in it by a few grey levels, which no one sees in a video, so a first reflective surface below
  // this is drawn without its mirror; ice (0.3) keeps it. 0 mirrors always, as MuJoCo does.
  float min_reflectance = 0.1f;
  // Leave out the world's geoms that neither show nor cast a shadow into the frame (render/view_culling.hpp):
  // the same frame with fewer draws. Off where the scene is mirrored (a culled geom's image may show).
  bool cull_unseen = true;
};

class RunRenderer {
 public:
  // Loads the run's world (world.mjb; or world.xml with `robot_mjcf`, whose trail height fields then draw
  // flat) and makes the OSMesa context current on this thread. Throws std::runtime_error / DatasetError.
  RunRenderer(const RunRecording& run, const std::string& robot_mjcf, RenderOptions options = {});
  ~RunRenderer();
  RunRenderer(const RunRenderer&) = delete;
  RunRenderer& operator=(const RunRenderer&) = delete;

  // Renders the instant t into rgb (width * height * 3 bytes, rows top to bottom).
  void render(double t, std::vector<std::uint8_t>& rgb);

  double startTime() const;  // the ground truth's span
  double endTime() const;
  // What the frames are missing for lack of a file (e.g. "world.mjb missing: ..."), one note per line.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderOptions options_;
  std::vector<std::string> notes_;
};

}  // namespace coral::render
