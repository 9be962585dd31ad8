// MuJoCo's errors and warnings inside the testbed: an error is an exception the caller can report (MuJoCo's
// default exits the process), and neither writes MUJOCO_LOG.TXT into the working directory.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>

#include "sim/mujoco_messages.hpp"
#include "test_support.hpp"

namespace coral::sim {
namespace {

namespace fs = std::filesystem;

TEST(MujocoMessages, AnErrorIsAnExceptionAndNothingIsLoggedInTheWorkingDirectory) {
  const test::ScratchDir dir("test_mujoco_messages");
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  installMujocoMessageHandlers();
  installMujocoMessageHandlers();  // a second call changes nothing
  testing::internal::CaptureStderr();
  mju_warning("a test warning");
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("warning: MuJoCo: a test warning"), std::string::npos) << printed;
  try {
    mju_error("a test error");
    ADD_FAILURE() << "mju_error returned";
  } catch (const MujocoError& e) {
    EXPECT_NE(std::string(e.what()).find("a test error"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
  fs::current_path(before);
}

// While a MujocoWarningLog lives, each warning is kept with the simulated time of its mjData (and still
// printed); the innermost log takes them, and the outer one again once the inner is gone.
TEST(MujocoMessages, AWarningLogKeepsEachWarningWithItsSimulatedTime) {
  const test::ScratchDir dir("test_mujoco_warning_log");
  std::ofstream(dir / "ball.xml") << "<mujoco><worldbody><body><freejoint/><geom size='0.1'/></body></worldbody>"
                                     "</mujoco>";
  char error[256] = "";
  mjModel* model = mj_loadXML((dir / "ball.xml").c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(model, nullptr) << error;
  mjData* data = mj_makeData(model);
  testing::internal::CaptureStderr();
  {
    MujocoWarningLog outer(data);
    data->time = 1.25;
    mju_warning("first");
    {
      MujocoWarningLog inner(data);
      data->time = 2.5;
      mju_warning("second");
      ASSERT_EQ(inner.warnings().size(), 1u);
      EXPECT_EQ(inner.warnings()[0], "t = 2.500 s: MuJoCo: second");
    }
    mju_warning("third");
    ASSERT_EQ(outer.warnings().size(), 2u);
    EXPECT_EQ(outer.warnings()[0], "t = 1.250 s: MuJoCo: first");
    EXPECT_EQ(outer.warnings()[1], "t = 2.500 s: MuJoCo: third");
  }
  mju_warning("after");  // no log: printed only
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("warning: MuJoCo: after"), std::string::npos) << printed;
  mj_deleteData(data);
  mj_deleteModel(model);
}

}  // namespace
}  // namespace coral::sim
