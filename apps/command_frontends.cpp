// coral frontends RUN_DIR: the front-end error report of one recorded run. Radar ego-velocity (single and
// decoupled RANSAC, into the body frame with the dataset's T_BR and the gyro) and leg velocity (point and
// rolling contact) against the ground truth's body-frame velocity (ground_truth.csv vbx vby vbz, linearly
// interpolated to each sample's time): RMSE per axis, the share of samples with no estimate and why.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "apps/command.hpp"
#include "estimator/attitude_filter.hpp"
#include "estimator/leg_kinematics.hpp"
#include "estimator/leg_velocity.hpp"
#include "estimator/radar_ego_velocity.hpp"
#include "messages/csv.hpp"
#include "messages/dataset.hpp"

namespace coral::app {
namespace {

struct TwistSample {
  double t;
  Eigen::Vector3d v_B;  // body-frame velocity of the trunk origin
};

std::vector<TwistSample> readTruthTwist(const std::string& path) {
  msg::RowReader rows(path, msg::RowReader::Format::kCsv,
                      {"t", "vx", "vy", "vz", "vbx", "vby", "vbz", "wbx", "wby", "wbz"});
  std::vector<TwistSample> out;
  while (rows.next()) {
    for (std::size_t k = 1; k < 10; ++k) rows.finite(k);  // every field is checked, used or not
    const double t = rows.finite(0);
    if (!out.empty() && !(t > out.back().t)) rows.fail(0, "time does not increase");
    out.push_back({t, {rows.finite(4), rows.finite(5), rows.finite(6)}});
  }
  if (out.size() < 2) throw msg::DatasetError(path, 0, "", "fewer than two ground-truth rows");
  return out;
}

// Index i with times[i] <= t < times[i+1] and the interpolation weight of i+1; nullopt outside the range.
template <typename T, typename TimeOf>
std::optional<std::pair<std::size_t, double>> bracket(const std::vector<T>& v, double t, TimeOf time) {
  if (v.size() < 2 || t < time(v.front()) || t > time(v.back())) return std::nullopt;
  std::size_t i = std::upper_bound(v.begin(), v.end(), t, [&](double x, const T& s) { return x < time(s); }) - v.begin();
  i = std::clamp<std::size_t>(i, 1, v.size() - 1) - 1;
  const double dt = time(v[i + 1]) - time(v[i]);
  return std::pair{i, dt > 0.0 ? (t - time(v[i])) / dt : 0.0};
}

std::optional<Eigen::Vector3d> truthVelocityAt(const std::vector<TwistSample>& truth, double t) {
  const auto b = bracket(truth, t, [](const TwistSample& s) { return s.t; });
  if (!b) return std::nullopt;
  return (1.0 - b->second) * truth[b->first].v_B + b->second * truth[b->first + 1].v_B;
}

std::optional<Eigen::Vector3d> gyroAt(const std::vector<msg::ImuSample>& imu, double t) {
  const auto b = bracket(imu, t, [](const msg::ImuSample& s) { return s.t; });
  if (!b) return std::nullopt;
  return (1.0 - b->second) * imu[b->first].gyro + b->second * imu[b->first + 1].gyro;
}

// Squared errors per axis and the reasons for missing estimates, over one front-end's samples.
struct ErrorTally {
  std::string name;
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  long estimates = 0, samples = 0;
  std::map<std::string, long> reasons;

  void add(const Eigen::Vector3d& error) {
    sum_sq += error.cwiseAbs2();
    ++estimates;
    ++samples;
  }
  void miss(const std::string& reason) {
    ++reasons[reason.substr(0, reason.find(" ("))];  // grouped without the numbers in parentheses
    ++samples;
  }
  Eigen::Vector3d rmse() const { return estimates > 0 ? Eigen::Vector3d((sum_sq / estimates).cwiseSqrt()) : Eigen::Vector3d::Constant(NAN); }
  double missingShare() const { return samples > 0 ? double(samples - estimates) / samples : 0.0; }
};

void jsonString(std::ostream& out, const std::string& s) {
  out << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out << '\\' << c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out << buf;
    } else out << c;
  }
  out << '"';
}

void jsonNumber(std::ostream& out, double x) {
  if (!std::isfinite(x)) {
    out << "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  out << buf;
}

void writeJson(const std::string& path, const std::string& run, const std::vector<ErrorTally>& radar,
               const std::vector<ErrorTally>& leg, const std::vector<ErrorTally>& feet) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("--json '" + path + "': cannot write");
  auto group = [&](const char* key, const std::vector<ErrorTally>& tallies, bool last) {
    out << "  ";
    jsonString(out, key);
    out << ": {\n";
    for (std::size_t i = 0; i < tallies.size(); ++i) {
      const ErrorTally& e = tallies[i];
      const Eigen::Vector3d r = e.rmse();
      out << "    ";
      jsonString(out, e.name);
      out << ": {\"samples\": " << e.samples << ", \"estimates\": " << e.estimates << ", \"rmse_mps\": [";
      for (int k = 0; k < 3; ++k) jsonNumber(out, r[k]), out << (k < 2 ? ", " : "");
      out << "], \"no_estimate_share\": ";
      jsonNumber(out, e.missingShare());
      out << ", \"no_estimate_reasons\": {";
      bool first = true;
      for (const auto& [reason, n] : e.reasons) {
        out << (first ? "" : ", ");
        jsonString(out, reason);
        out << ": " << n;
        first = false;
      }
      out << "}}" << (i + 1 < tallies.size() ? "," : "") << "\n";
    }
    out << "  }" << (last ? "" : ",") << "\n";
  };
  out << "{\n  \"run\": ";
  jsonString(out, run);
  out << ",\n  \"truth\": \"ground_truth.csv body-frame velocity (vbx, vby, vbz), linearly interpolated\",\n"
         "  \"leg_up_direction\": \"IMU attitude filter\",\n  \"axes\": \"body frame x y z\",\n";
  group("radar", radar, false);
  group("leg", leg, false);
  group("leg_per_stance_foot", feet, true);
  out << "}\n";
  if (!out) throw std::runtime_error("--json '" + path + "': write failed");
}

void printTally(const ErrorTally& e) {
  const Eigen::Vector3d r = e.rmse();
  std::printf("  %-36s %8.4f %8.4f %8.4f %8.4f   %5.1f %%", e.name.c_str(), r.x(), r.y(), r.z(), r.norm(),
              100.0 * e.missingShare());
  for (const auto& [reason, n] : e.reasons) std::printf("  %s: %ld", reason.c_str(), n);
  std::printf("\n");
}

int runFrontends(const std::string& run_dir, const std::string& json) {
  const msg::Dataset data = msg::readDataset(run_dir);
  if (data.ground_truth.empty())
    throw msg::DatasetError(run_dir + "/" + data.meta.streams.ground_truth, 0, "",
                            "missing: the front-end report scores against the ground truth");
  const std::vector<TwistSample> truth = readTruthTwist(run_dir + "/ground_truth.csv");
  const Eigen::Matrix3d R_BI = data.meta.T_BI.rotation.normalized().toRotationMatrix();
  const Eigen::Matrix3d R_BR = data.meta.T_BR.rotation.normalized().toRotationMatrix();
  const Eigen::Vector3d t_BR = data.meta.T_BR.translation;
  auto omegaAt = [&](double t) -> std::optional<Eigen::Vector3d> {
    const auto g = gyroAt(data.imu, t);
    if (!g) return std::nullopt;
    return R_BI * *g;  // the gyro's turn-on bias (~4e-5 rad/s in the testbed) is left in
  };

  std::vector<ErrorTally> radar(2);
  radar[0].name = "single RANSAC";
  radar[1].name = "decoupled RANSAC";
  for (int m = 0; m < 2; ++m) {
    estimator::RadarEgoVelocityOptions options;
    options.ransac = m == 0 ? estimator::EgoVelocityRansac::Single : estimator::EgoVelocityRansac::Decoupled;
    estimator::RadarEgoVelocity ego(options);
    for (const msg::RadarScan& scan : data.radar) {
      const auto v_true = truthVelocityAt(truth, scan.t);
      const auto omega_B = omegaAt(scan.t);
      if (!v_true || !omega_B) continue;  // outside the truth's or the IMU's time range: not scored
      const estimator::EgoVelocityResult r = ego.estimate(scan);
      if (!r.estimate) {
        radar[m].miss(r.reason);
        continue;
      }
      radar[m].add(estimator::toBody(*r.estimate, R_BR, t_BR, *omega_B).velocity - *v_true);
    }
  }

  const estimator::LegKinematics kinematics(data.urdf_path, data.meta.body_frame);
  const std::string metadata = run_dir + "/metadata.yaml";
  const std::array<estimator::ContactModel, 2> models = {estimator::ContactModel::Point, estimator::ContactModel::Rolling};
  // Per stance foot: all of them, then split by whether the foot is still settling after its touchdown.
  std::vector<ErrorTally> leg(2), feet(6);
  std::vector<estimator::LegVelocity> legs;
  for (int m = 0; m < 2; ++m) {
    legs.emplace_back(kinematics, estimator::legVelocityOptions(data.meta, metadata, models[m]));
    leg[m].name = m == 0 ? "point contact" : "rolling contact";
    feet[m].name = leg[m].name + " per foot";
    feet[2 + m].name = leg[m].name + " per foot, settled";
    feet[4 + m].name = leg[m].name + " per foot, touchdown";
  }
  const double contact_tolerance = 0.5 / data.meta.contact_rate;
  // The up direction for the rolling term from the IMU's attitude filter, as the estimators get it.
  const estimator::AttitudeTrajectory attitude(data.imu, data.meta.T_BI);
  for (const msg::JointState& js : data.joints) {
    const auto v_true = truthVelocityAt(truth, js.t);
    const auto omega_B = omegaAt(js.t);
    if (!v_true || !omega_B || js.t < attitude.begin()) continue;
    const msg::ContactState* contact = estimator::contactAt(data.contacts, js.t, contact_tolerance);
    const Eigen::Vector3d up_B = attitude.R_WB(js.t).conjugate() * Eigen::Vector3d::UnitZ();
    for (int m = 0; m < 2; ++m) {
      if (!contact) {
        leg[m].miss("no contact sample at the joint time");
        continue;
      }
      const estimator::LegVelocityResult r = legs[m].estimate(js, *contact, *omega_B, up_B);
      for (const estimator::FootVelocity& f : r.feet) {
        if (!f.used) continue;
        feet[m].add(f.v_B - *v_true);
        feet[(f.settling ? 4 : 2) + m].add(f.v_B - *v_true);
      }
      if (!r.estimate) {
        leg[m].miss(r.reason);
        continue;
      }
      leg[m].add(r.estimate->v_B - *v_true);
    }
  }

  std::printf("front-end errors of %s (%s), against ground_truth.csv's body-frame velocity\n", run_dir.c_str(),
              data.meta.scenario.c_str());
  std::printf("  %-36s %8s %8s %8s %8s   %s\n", "RMSE m/s", "x", "y", "z", "norm", "no estimate");
  std::printf(" radar ego-velocity (%zu scans, body frame via T_BR and the gyro)\n", data.radar.size());
  for (const ErrorTally& e : radar) printTally(e);
  std::printf(" leg velocity (%zu joint samples; rolling term's up direction from the IMU attitude filter)\n",
              data.joints.size());
  for (const ErrorTally& e : leg) printTally(e);
  for (const ErrorTally& e : feet) printTally(e);
  if (!json.empty()) writeJson(json, run_dir, radar, leg, feet);
  return 0;
}

}  // namespace

Command addFrontendsCommand(CLI::App& app) {
  auto* cli = app.add_subcommand("frontends", "front-end error report of a recorded run: radar ego-velocity and leg velocity against ground truth");
  struct Args {
    std::string run, json;
  };
  auto args = std::make_shared<Args>();
  cli->add_option("run", args->run, "run folder written by `coral sim` (dataset + ground truth)")->required();
  cli->add_option("--json", args->json, "also write the report as JSON to this file");
  return {cli, [args] { return runFrontends(args->run, args->json); }};
}

}  // namespace coral::app
