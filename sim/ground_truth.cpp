#include "sim/ground_truth.hpp"

#include "sim/foot_contacts.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace coral::sim {
namespace {

constexpr std::array<const char*, 4> kFeet = {"FL", "FR", "HL", "HR"};

std::ofstream openFile(const std::string& path, std::vector<char>& buffer, const std::string& header) {
  std::ofstream out;
  buffer.resize(1 << 20);
  out.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  out.open(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << header << '\n';
  return out;
}

}  // namespace

GroundTruthWriter::GroundTruthWriter(const mjModel* model, const std::string& directory, int feet_every)
    : model_(model), feet_every_(std::max(1, feet_every)) {
  trunk_body_ = mj_name2id(model, mjOBJ_BODY, "trunk");
  for (int i = 0; i < 4; ++i) {
    const std::string n = kFeet[i];
    foot_site_[i] = mj_name2id(model, mjOBJ_SITE, (n + "_foot").c_str());
    foot_geom_[i] = mj_name2id(model, mjOBJ_GEOM, (n + "_foot").c_str());
    if (trunk_body_ < 0 || foot_site_[i] < 0 || foot_geom_[i] < 0)
      throw std::runtime_error("robot model lacks the trunk or the " + n + "_foot site/geom");
  }
  tum_ = openFile(directory + "/ground_truth.tum", buffers_[0], "# t tx ty tz qx qy qz qw");
  twist_ = openFile(directory + "/ground_truth.csv", buffers_[1],
                    "t,vx,vy,vz,vbx,vby,vbz,wbx,wby,wbz");
  std::string header = "t";
  for (const char* n : kFeet)
    for (const char* q : {"px", "py", "pz", "vx", "vy", "vz", "fx", "fy", "fz"}) header += std::string(",") + n + "_" + q;
  feet_ = openFile(directory + "/feet.csv", buffers_[2], header);
}

void GroundTruthWriter::number(std::ofstream& out, double value, char separator) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  *result.ptr = separator;
  out.write(text, result.ptr - text + 1);
}

void GroundTruthWriter::record(const mjData* d) {
  // After mj_step the kinematics, contacts and contact forces are those of the step's start, while qpos
  // and time have moved on: record the start so that every column is of one instant.
  const double t = d->time - model_->opt.timestep;
  const mjtNum* p = d->xpos + 3 * trunk_body_;
  const mjtNum* q = d->xquat + 4 * trunk_body_;  // w x y z
  mjtNum world[6], local[6];                      // [angular; linear] at the trunk origin
  mj_objectVelocity(model_, d, mjOBJ_BODY, trunk_body_, world, /*flg_local=*/0);
  mj_objectVelocity(model_, d, mjOBJ_BODY, trunk_body_, local, /*flg_local=*/1);
  number(tum_, t, ' ');
  for (int k = 0; k < 3; ++k) number(tum_, p[k], ' ');
  number(tum_, q[1], ' '), number(tum_, q[2], ' '), number(tum_, q[3], ' '), number(tum_, q[0], '\n');

  number(twist_, t, ',');
  for (int k = 0; k < 3; ++k) number(twist_, world[3 + k], ',');
  for (int k = 0; k < 3; ++k) number(twist_, local[3 + k], ',');
  number(twist_, local[0], ','), number(twist_, local[1], ','), number(twist_, local[2], '\n');

  if (records_++ % feet_every_ != 0) return;
  const std::array<FootForce, 4> force = footForces(model_, d, foot_geom_);
  number(feet_, t, ',');
  for (int f = 0; f < 4; ++f) {
    mjtNum v6[6];
    mj_objectVelocity(model_, d, mjOBJ_SITE, foot_site_[f], v6, /*flg_local=*/0);  // [angular; linear]
    const mjtNum* x = d->site_xpos + 3 * foot_site_[f];
    for (int k = 0; k < 3; ++k) number(feet_, x[k], ',');
    for (int k = 0; k < 3; ++k) number(feet_, v6[3 + k], ',');
    for (int k = 0; k < 3; ++k) number(feet_, force[f].world[k], f == 3 && k == 2 ? '\n' : ',');
  }
}

void GroundTruthWriter::flush() {
  tum_.flush();
  twist_.flush();
  feet_.flush();
}

}  // namespace coral::sim
