#include "sensors/joint_encoders.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>


namespace coral::sensors {
namespace {

double quantise(double value, double step) { return step > 0.0 ? step * std::round(value / step) : value; }

}  // namespace

JointEncoders::JointEncoders(const mjModel* model, JointEncoderOptions options, std::uint64_t seed)
    : options_(options),
      position_noise_(seed, "encoders/position"),
      velocity_noise_(seed, "encoders/velocity") {
  for (int j = 0; j < msg::kJoints; ++j) {
    const int id = mj_name2id(model, mjOBJ_JOINT, msg::kJointNames[j]);
    if (id < 0) throw std::runtime_error(std::string("robot model has no joint '") + msg::kJointNames[j] + "'");
    qpos_[j] = model->jnt_qposadr[id];
    dof_[j] = model->jnt_dofadr[id];
  }
}

msg::JointState JointEncoders::sample(const mjtNum* qpos, const mjtNum* qvel, double t,
                                      const std::array<bool, msg::kJoints>& dropped) {
  msg::JointState s;
  s.t = t;
  for (int j = 0; j < msg::kJoints; ++j) {
    const double p = position_noise_.gaussian(options_.position_noise);  // drawn even when dropped, so a
    const double v = velocity_noise_.gaussian(options_.velocity_noise);  // dropout shifts no later noise
    s.valid[j] = !dropped[j];
    s.position[j] = dropped[j] ? std::numeric_limits<double>::quiet_NaN()
                               : quantise(qpos[qpos_[j]] + p, options_.position_resolution);
    s.velocity[j] = dropped[j] ? std::numeric_limits<double>::quiet_NaN()
                               : quantise(qvel[dof_[j]] + v, options_.velocity_resolution);
  }
  return s;
}

}  // namespace coral::sensors
