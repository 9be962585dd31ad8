// coral render's pieces on a run simulated here: a short clip rendered headless (OSMesa) and encoded
// (ffmpeg), then decoded back and checked: H.264, the expected frame count and size, frames not blank and
// changing over time. Plus the run folder's bad inputs, each a clear error naming its file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <optional>
#include <sstream>

#include "render/method_style.hpp"
#include "render/path_strips.hpp"
#include "render/run_renderer.hpp"
#include "render/run_video.hpp"
#include "render/trajectory_alignment.hpp"
#include "render/video_writer.hpp"
#include "experiments/record_run.hpp"
#include "sim/scenario.hpp"
#include "common/source_paths.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coral;

const std::string kRoot = coral::sourceDir().string();
const std::string kRobot = coral::robotModelPath().string();

// Runs a command and returns what it wrote to stdout.
std::string capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) out.append(buffer, n);
  pclose(pipe);
  return out;
}

class RenderTest : public ::testing::Test {
 protected:
  // 3 s of the actors scenario (parked cars, a pedestrian coming towards the robot) and one estimate,
  // the ground truth at 20 Hz with a sideways drift of 0.1 m/s, as estimates/coral.tum.
  static void SetUpTestSuite() {
    scratch_.emplace("render");
    sim::Scenario scenario = sim::loadScenario(kRoot + "/scenarios/actors.yaml");
    scenario.duration = 3.0;
    experiments::recordRun(scenario, dir());
    const std::vector<msg::PoseStamped> truth = msg::readTum(dir() + "/ground_truth.tum");
    fs::create_directories(dir() + "/estimates");
    std::ofstream est(dir() + "/estimates/coral.tum");
    for (std::size_t i = 0; i < truth.size(); i += 50) {
      const msg::PoseStamped& p = truth[i];
      est << p.t << ' ' << p.position.x() - truth[0].position.x() << ' '
          << p.position.y() - truth[0].position.y() + 0.1 * p.t << ' ' << p.position.z() - truth[0].position.z()
          << " 0 0 0 1\n";
    }
  }
  static void TearDownTestSuite() { scratch_.reset(); }

  static std::string dir() { return scratch_->path().string(); }  // the run folder
  static inline std::optional<test::ScratchDir> scratch_;
};

TEST_F(RenderTest, ClipDecodesWithTheExpectedFramesAndChangesOverTime) {
  const render::RunRecording run = render::readRunRecording(dir());
  ASSERT_EQ(run.estimates.size(), 1u);
  render::RenderOptions options;
  options.width = 320, options.height = 240;
  render::RunRenderer renderer(run, kRobot, options);
  EXPECT_TRUE(renderer.notes().empty()) << renderer.notes().front();
  const std::string video = dir() + "/clip.mp4";
  render::VideoOptions vo;
  vo.fps = 10.0;
  render::VideoWriter writer(video, 320, 240, vo);
  std::vector<std::uint8_t> rgb;
  const int frames = 15;  // 1.5 s at 10 fps
  for (int k = 0; k < frames; ++k) {
    renderer.render(1.0 + k / vo.fps, rgb);
    writer.write(rgb);
  }
  writer.finish();

  EXPECT_EQ(capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                    "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" + video + "'"),
            "h264,320,240," + std::to_string(frames) + "\n");
  const std::string raw = capture("ffmpeg -v error -i '" + video + "' -f rawvideo -pix_fmt rgb24 -");
  const std::size_t frame_bytes = 320 * 240 * 3;
  ASSERT_EQ(raw.size(), frames * frame_bytes);
  auto pixel = [&](int frame, std::size_t i) { return static_cast<unsigned char>(raw[frame * frame_bytes + i]); };
  for (int f = 0; f < frames; ++f) {  // not blank: a spread of brightness across the frame
    double sum = 0, sum_sq = 0;
    for (std::size_t i = 0; i < frame_bytes; ++i) sum += pixel(f, i), sum_sq += pixel(f, i) * double(pixel(f, i));
    const double mean = sum / frame_bytes;
    EXPECT_GT(std::sqrt(sum_sq / frame_bytes - mean * mean), 20.0) << "frame " << f;
  }
  auto meanDifference = [&](int f, int g) {
    double diff = 0;
    for (std::size_t i = 0; i < frame_bytes; ++i) diff += std::abs(pixel(f, i) - pixel(g, i));
    return diff / frame_bytes;
  };
  for (int f = 1; f < frames; ++f) EXPECT_GT(meanDifference(f - 1, f), 0.1) << "frame " << f;  // the clock at least
  EXPECT_GT(meanDifference(0, frames - 1), 2.0);  // 1.4 s on: the robot walked, the camera followed, points moved
}

// Frame times of a video as ffprobe lists them (a keyframe's line also carries its side data: dropped).
std::vector<std::string> frameTimes(const std::string& video) {
  std::istringstream lines(capture("ffprobe -v error -select_streams v:0 -show_entries frame=pts_time -of csv=p=0 '" +
                                   video + "'"));
  std::vector<std::string> times;
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) times.push_back(line.substr(0, line.find(',')));
  return times;
}

// 2 s of the run at 30 fps (60 frames, the robot walking) by one renderer and by two in time chunks joined
// without re-encoding: the same frame count and frame times, a file ffprobe decodes to the end, and each
// frame of one like the same frame of the other (only the encoding differs, each chunk starting on a
// keyframe), more so than like the frames half a second away.
TEST_F(RenderTest, ChunkedRenderMatchesOneRenderer) {
  render::VideoRequest request;
  request.width = 320, request.height = 240;
  request.start = 1.0;
  const std::string one = dir() + "/one.mp4", two = dir() + "/two.mp4";
  const render::VideoResult a = render::renderVideo(dir(), one, request, kRobot);
  request.jobs = 2;
  long calls = 0, last = 0;
  const render::VideoResult b = render::renderVideo(dir(), two, request, kRobot, [&](long k, long frames) {
    EXPECT_EQ(k, last + 1);
    EXPECT_EQ(frames, a.frames);
    ++calls, last = k;
  });
  ASSERT_EQ(a.frames, 60);  // two chunks of 30 frames
  ASSERT_EQ(b.frames, a.frames);
  EXPECT_EQ(calls, a.frames);
  const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=codec_name,width,height,r_frame_rate,nb_read_frames -of csv=p=0 '";
  EXPECT_EQ(capture(probe + two + "'"), "h264,320,240,30/1,60\n");
  EXPECT_EQ(capture(probe + one + "'"), "h264,320,240,30/1,60\n");
  const std::vector<std::string> times = frameTimes(one);
  EXPECT_EQ(times.size(), 60u);
  EXPECT_EQ(frameTimes(two), times);

  const std::string raw_one = capture("ffmpeg -v error -i '" + one + "' -f rawvideo -pix_fmt rgb24 -");
  const std::string raw_two = capture("ffmpeg -v error -i '" + two + "' -f rawvideo -pix_fmt rgb24 -");
  const std::size_t frame_bytes = 320 * 240 * 3;
  ASSERT_EQ(raw_one.size(), 60 * frame_bytes);
  ASSERT_EQ(raw_two.size(), raw_one.size());
  auto difference = [&](int f, int g) {
    double diff = 0;
    for (std::size_t i = 0; i < frame_bytes; ++i)
      diff += std::abs(static_cast<unsigned char>(raw_one[f * frame_bytes + i]) -
                       static_cast<unsigned char>(raw_two[g * frame_bytes + i]));
    return diff / frame_bytes;
  };
  for (int f = 0; f < 60; ++f) {
    const double same = difference(f, f);
    EXPECT_LT(same, 3.5) << "frame " << f;  // x264 at crf 23 on this small picture: up to ~2.7 levels
    if (f >= 15) {
      EXPECT_LT(same, difference(f - 15, f)) << "frame " << f;  // >= 4.8 levels
    }
    if (f + 15 < 60) {
      EXPECT_LT(same, difference(f + 15, f)) << "frame " << f;
    }
  }
}

TEST_F(RenderTest, SameInstantSamePixelsWhateverCameFirst) {
  const render::RunRecording run = render::readRunRecording(dir());
  render::RenderOptions options;
  options.width = 160, options.height = 120;
  options.camera = render::CameraView::Overview;
  render::RunRenderer renderer(run, kRobot, options);
  std::vector<std::uint8_t> a, b, other;
  renderer.render(2.0, a);
  renderer.render(0.5, other);
  renderer.render(2.0, b);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, other);
  const std::string png = dir() + "/still.png";
  render::writePng(png, 160, 120, a);
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  EXPECT_EQ(std::string(signature, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

// Culling leaves out only geoms that write no pixel: the frames are the same bytes either way, behind the
// robot and from above, with the parked cars, the pedestrian, the paths and the radar points.
TEST_F(RenderTest, CullingTheUnseenGeomsLeavesTheFramesAsTheyWere) {
  const render::RunRecording run = render::readRunRecording(dir());
  // One renderer at a time: each makes its own context current on this thread when it is made.
  auto frames = [&](render::CameraView camera, bool cull) {
    render::RenderOptions options;
    options.width = 320, options.height = 240;
    options.camera = camera;
    options.cull_unseen = cull;
    render::RunRenderer renderer(run, kRobot, options);
    std::vector<std::vector<std::uint8_t>> out(2);
    renderer.render(0.5, out[0]);
    renderer.render(2.5, out[1]);
    return out;
  };
  for (const render::CameraView camera : {render::CameraView::Follow, render::CameraView::Overview}) {
    const auto culled = frames(camera, true), whole = frames(camera, false);
    EXPECT_NE(whole[0], whole[1]);
    for (std::size_t i = 0; i < whole.size(); ++i) {
      EXPECT_TRUE(culled[i] == whole[i]) << "frame " << i << ", camera " << static_cast<int>(camera);
    }
  }
}

// Pixels of a frame within `tolerance` grey levels of `c` in every channel.
long pixelsOfColour(const std::vector<std::uint8_t>& rgb, const render::Colour& c, int tolerance = 12) {
  const int want[3] = {static_cast<int>(255 * c.r + 0.5f), static_cast<int>(255 * c.g + 0.5f),
                       static_cast<int>(255 * c.b + 0.5f)};
  long n = 0;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    bool near = true;
    for (int k = 0; k < 3; ++k) near = near && std::abs(rgb[i + k] - want[k]) <= tolerance;
    n += near;
  }
  return n;
}

// The paths are line strips drawn into MuJoCo's frame (render/path_strips.hpp): the estimate's path shows
// in its colour, from above and behind the robot, and not when the run has no estimate; ahead of the robot,
// where it has not walked yet, none is drawn.
TEST_F(RenderTest, PathsAreDrawnInTheirColoursUpToTheFramesTime) {
  const render::RunRecording run = render::readRunRecording(dir());
  render::RunRecording bare = run;
  bare.estimates.clear();
  const render::Colour coral = render::pathColour(render::methodColour("coral", 0));
  for (const render::CameraView camera : {render::CameraView::Follow, render::CameraView::Overview}) {
    render::RenderOptions options;
    options.width = 320, options.height = 240;
    options.camera = camera;
    std::vector<std::uint8_t> with, without, early;
    {
      render::RunRenderer renderer(run, kRobot, options);
      renderer.render(2.5, with);
      renderer.render(0.3, early);
    }
    {
      render::RunRenderer renderer(bare, kRobot, options);
      renderer.render(2.5, without);
    }
    // 130 pixels of it behind the robot, 35 from above (the 2.5 m walked so far in the whole route's frame).
    const long least = camera == render::CameraView::Follow ? 80 : 20;
    EXPECT_GT(pixelsOfColour(with, coral), least) << "camera " << static_cast<int>(camera);
    EXPECT_LT(pixelsOfColour(without, coral), 5) << "camera " << static_cast<int>(camera);
    EXPECT_LT(pixelsOfColour(early, coral), pixelsOfColour(with, coral) / 3) << "camera " << static_cast<int>(camera);
  }
}

// The follow camera's shadow map covers follow_shadow_radius around its focus (25 m at 2048 px in a
// sequence's world instead of the whole world at 4096): it shadows what the world's map shadows. The
// actors world (extent 23 m) is too small for 25 m to be finer than its own map, which it keeps (the same
// pixels); a 10-m map is used and shadows what the world's does, and one of only 4 m still shadows the
// ground around the robot, which a map left on the sun's fixed axis (15-20 m away here) would not.
TEST_F(RenderTest, TheFollowCamerasShadowMapShadowsWhatTheWorldsMapDoes) {
  const render::RunRecording run = render::readRunRecording(dir());
  auto frame = [&](bool shadows, double radius) {
    render::RenderOptions options;
    options.width = 320, options.height = 240;
    options.shadows = shadows;
    options.follow_shadow_radius = radius;
    render::RunRenderer renderer(run, kRobot, options);
    std::vector<std::uint8_t> rgb;
    renderer.render(1.5, rgb);
    return rgb;
  };
  const std::vector<std::uint8_t> lit = frame(false, 0.0), world_map = frame(true, 0.0);
  EXPECT_TRUE(frame(true, render::RenderOptions{}.follow_shadow_radius) == world_map);
  // The pixels in shadow: darker than the unshadowed frame by more than 20 grey levels summed over RGB.
  auto shadowed = [&](const std::vector<std::uint8_t>& rgb) {
    std::vector<bool> dark(rgb.size() / 3);
    for (std::size_t i = 0; i < dark.size(); ++i)
      dark[i] = (lit[3 * i] + lit[3 * i + 1] + lit[3 * i + 2]) - (rgb[3 * i] + rgb[3 * i + 1] + rgb[3 * i + 2]) > 20;
    return dark;
  };
  const std::vector<bool> world = shadowed(world_map);
  const long in_world = std::count(world.begin(), world.end(), true);
  EXPECT_GT(in_world, 500);
  for (const double radius : {10.0, 4.0}) {
    const std::vector<std::uint8_t> rgb = frame(true, radius);
    EXPECT_FALSE(rgb == world_map) << radius << " m: the world's map was kept";
    const std::vector<bool> camera = shadowed(rgb);
    const long in_camera = std::count(camera.begin(), camera.end(), true);
    long both = 0;
    for (std::size_t i = 0; i < world.size(); ++i) both += world[i] && camera[i];
    const std::string counts = std::to_string(in_world) + " shadowed pixels with the world's map, " +
                               std::to_string(in_camera) + " with the camera's of " + std::to_string(radius) + " m";
    EXPECT_GT(both, (radius > 5.0 ? 0.85 : 0.5) * in_world) << counts;
    EXPECT_GT(both, 0.85 * in_camera) << counts;
  }
}

TEST_F(RenderTest, EstimatesAreDrawnAlignedAtTheirFirstPose) {
  const render::RunRecording run = render::readRunRecording(dir());
  const auto aligned = render::alignAtFirstPose(run.estimates[0].poses, run.dataset.ground_truth);
  const msg::PoseStamped truth0 = render::poseAt(run.dataset.ground_truth, aligned.front().t);
  EXPECT_LT((aligned.front().position - truth0.position).norm(), 1e-9);
  // The synthetic drift is 0.1 m/s sideways in the world frame (the route runs along x, yaw ~0).
  const msg::PoseStamped last = aligned.back();
  const msg::PoseStamped truth = render::poseAt(run.dataset.ground_truth, last.t);
  EXPECT_NEAR(last.position.y() - truth.position.y(), 0.1 * last.t, 0.02);
}

TEST_F(RenderTest, MissingRunFolderOrTrajectoryIsAClearError) {
  try {
    render::readRunRecording(dir() + "/nowhere");
    FAIL() << "no error";
  } catch (const msg::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere: no such run folder"), std::string::npos) << e.what();
  }
  const test::ScratchDir scratch("render_no_truth");
  const std::string copy = scratch.path().string();
  fs::copy(dir(), copy, fs::copy_options::recursive);
  fs::remove(copy + "/ground_truth.tum");
  try {
    render::readRunRecording(copy);
    FAIL() << "no error";
  } catch (const msg::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("ground_truth.tum: missing"), std::string::npos) << e.what();
  }
  fs::copy_file(dir() + "/ground_truth.tum", copy + "/ground_truth.tum");
  { std::ofstream(copy + "/actors.csv", std::ios::app) << "9,1,2\n"; }
  try {
    render::readRunRecording(copy);
    FAIL() << "no error";
  } catch (const msg::DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("actors.csv:"), std::string::npos) << e.what();
  }
}

}  // namespace
