#include "sim/scene_log.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace coral::sim {

SceneLog::SceneLog(const mjModel* model, const std::string& directory, int every)
    : model_(model), every_(std::max(1, every)) {
  const std::string mjb = directory + "/world.mjb";
  mj_saveModel(model, mjb.c_str(), nullptr, 0);
  if (!std::ifstream(mjb)) throw std::runtime_error("cannot write '" + mjb + "'");
  std::string header = "t";
  std::vector<std::string> names(model->nmocap);
  for (int b = 0; b < model->nbody; ++b)
    if (model->body_mocapid[b] >= 0) {
      const char* name = mj_id2name(model, mjOBJ_BODY, b);
      names[model->body_mocapid[b]] = name ? name : "mocap" + std::to_string(model->body_mocapid[b]);
    }
  for (const std::string& n : names)
    for (const char* q : {"x", "y", "z", "qw", "qx", "qy", "qz"}) header += "," + n + "_" + q;
  buffer_.resize(1 << 18);
  actors_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  const std::string path = directory + "/actors.csv";
  actors_.open(path, std::ios::binary | std::ios::trunc);
  if (!actors_) throw std::runtime_error("cannot write '" + path + "'");
  actors_ << header << '\n';
}

void SceneLog::record(double t, const mjData* d) {
  if (records_++ % every_ != 0) return;
  char text[32];
  auto put = [&](double value, char separator) {
    const auto result = std::to_chars(text, text + sizeof(text), value);
    *result.ptr = separator;
    actors_.write(text, result.ptr - text + 1);
  };
  put(t, model_->nmocap ? ',' : '\n');
  for (int i = 0; i < model_->nmocap; ++i) {
    for (int k = 0; k < 3; ++k) put(d->mocap_pos[3 * i + k], ',');
    for (int k = 0; k < 4; ++k) put(d->mocap_quat[4 * i + k], i + 1 == model_->nmocap && k == 3 ? '\n' : ',');
  }
}

void SceneLog::flush() { actors_.flush(); }

}  // namespace coral::sim
