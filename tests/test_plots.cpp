// Trajectory plots (render/trajectory_plots) on synthetic trajectories with known answers: the files are
// valid PNG (signature and the size asked for) and SVG naming every method, long series are thinned, and
// bad input is refused with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/trajectory_alignment.hpp"
#include "render/trajectory_plots.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace coral::test;
using namespace coral;

std::uint32_t bigEndian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

// A 20 m circle walked at 0.85 m/s with a slow climb, sampled at 1 kHz (as the simulator writes it).
std::vector<msg::PoseStamped> circle() {
  std::vector<msg::PoseStamped> poses;
  const double radius = 20.0 / (2 * M_PI), omega = 0.85 / radius;
  for (int i = 0; i <= 23500; ++i) {
    msg::PoseStamped p;
    p.t = i * 1e-3;
    const double a = omega * p.t;
    p.position = {radius * std::sin(a), radius * (1 - std::cos(a)), 0.5 + 0.02 * p.t};
    p.orientation = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ());
    poses.push_back(p);
  }
  return poses;
}

class PlotTest : public ::testing::Test {
 protected:
  const ScratchDir dir_{"plots"};
};

TEST_F(PlotTest, TrajectoryViewsAreValidImagesNamingEveryMethod) {
  const std::vector<msg::PoseStamped> truth = circle();
  render::NamedTrajectory coral{"coral", {}}, variant{"radar-6dof-single", {}};
  for (std::size_t i = 0; i < truth.size(); i += 50) {  // 20 Hz estimates: a drift and a scale error
    msg::PoseStamped p = truth[i];
    coral.poses.push_back(p), coral.poses.back().position.x() += 0.01 * p.t;
    variant.poses.push_back(p), variant.poses.back().position *= 1.05;
  }
  render::PlotOptions options;
  options.width = 640, options.height = 480;
  options.title = "circle it's";  // a quote must not break gnuplot's string
  const auto files = render::plotTrajectories((dir_ / "traj").string(), truth, {coral, variant}, "as given", options);
  ASSERT_EQ(files.size(), 4u);
  for (const std::string& f : files) {
    const std::string bytes = slurp(f);
    if (fs::path(f).extension() == ".png") {
      ASSERT_GT(bytes.size(), 33u) << f;
      EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f;
      EXPECT_EQ(bytes.substr(12, 4), "IHDR") << f;
      EXPECT_EQ(bigEndian(bytes, 16), 640u) << f;
      EXPECT_EQ(bigEndian(bytes, 20), 480u) << f;
    } else {
      EXPECT_NE(bytes.find("<svg"), std::string::npos) << f;
      EXPECT_NE(bytes.find("</svg>"), std::string::npos) << f;
      for (const char* name : {"ground truth", "coral", "radar-6dof-single", "circle it's"})
        EXPECT_NE(bytes.find(name), std::string::npos) << f << " lacks " << name;
      // The 23 501 truth poses are thinned to at most max_points: the SVG stays small.
      EXPECT_LT(bytes.size(), 600'000u) << f;
    }
  }
}

TEST_F(PlotTest, ErrorOverTimeOfAnAlignedEstimate) {
  const std::vector<msg::PoseStamped> truth = circle();
  render::NamedTrajectory leg{"leg", {}};
  for (std::size_t i = 0; i < truth.size(); i += 50) {
    msg::PoseStamped p = truth[i];
    p.position -= truth[0].position;  // odometry frame: starts at the origin, yaw 0 (the truth's is 0 too)
    p.position.y() += 0.03 * p.t;     // drifting sideways at 3 cm/s
    leg.poses.push_back(p);
  }
  leg.poses = render::alignAtFirstPose(leg.poses, truth);
  const render::ErrorSeries error = render::positionErrorOverTime(leg, truth);
  ASSERT_EQ(error.t.size(), leg.poses.size());
  for (std::size_t i = 0; i < error.t.size(); ++i) EXPECT_NEAR(error.value[i], 0.03 * error.t[i], 1e-6);
  const auto files = render::plotErrorOverTime((dir_ / "ate").string(), {error}, "position error (m)");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(slurp(files[0]).substr(1, 3), "PNG");
  EXPECT_NE(slurp(files[1]).find("position error (m)"), std::string::npos);
}

TEST_F(PlotTest, BadInputIsRefusedClearly) {
  const std::string x = (dir_ / "x").string();
  EXPECT_THROW(render::plotTrajectories(x, {}, {}, ""), std::invalid_argument);
  EXPECT_THROW(render::plotTrajectories(x, circle(), {{"coral", {}}}, ""), std::invalid_argument);
  EXPECT_THROW(render::plotErrorOverTime(x, {}, "m"), std::invalid_argument);
  EXPECT_THROW(render::plotErrorOverTime(x, {{"coral", {0.0, 1.0}, {0.5}}}, "m"), std::invalid_argument);
  try {  // gnuplot cannot write into a folder that does not exist: its own words come back
    render::plotErrorOverTime((dir_ / "no/such/folder/x").string(), {{"coral", {0.0, 1.0}, {0.5, 0.6}}}, "m");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot failed"), std::string::npos) << e.what();
  }
}

}  // namespace
