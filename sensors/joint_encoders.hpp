#pragma once
// Joint encoders: the 12 joint positions and velocities with noise and quantisation, as a motor driver
// reports them; a dropout fault marks joints invalid (NaN) for a while.
#include <mujoco/mujoco.h>

#include <array>
#include "messages/messages.hpp"
#include "sensors/noise.hpp"

namespace coral::sensors {

struct JointEncoderOptions {
  double rate = 180.0;                                // Hz (paper Sec. V-A: joint states at 180 Hz)
  double position_resolution = 2.0 * M_PI / 16384.0;  // rad: a 14-bit absolute encoder on the joint (assumed)
  double position_noise = 1e-4;                       // rad std (assumed: a few counts' jitter at most)
  double velocity_noise = 0.01;                       // rad/s std (assumed: a driver's filtered derivative)
  double velocity_resolution = 1e-3;                  // rad/s (assumed: the driver's fixed-point output)
};

class JointEncoders {
 public:
  JointEncoders(const mjModel* model, JointEncoderOptions options, std::uint64_t seed);
  const JointEncoderOptions& options() const { return options_; }
  // Reads the joints from the generalised positions and velocities of the instant t (the simulation's
  // state at that instant, not mjData after mj_step, whose qpos has moved on); `dropped[j]` marks
  // joints whose encoder is out.
  msg::JointState sample(const mjtNum* qpos, const mjtNum* qvel, double t,
                         const std::array<bool, msg::kJoints>& dropped);

 private:
  JointEncoderOptions options_;
  std::array<int, msg::kJoints> qpos_{}, dof_{};
  NoiseStream position_noise_, velocity_noise_;
};

}  // namespace coral::sensors
