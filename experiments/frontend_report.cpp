#include "experiments/frontend_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "estimator/attitude_filter.hpp"
#include "estimator/leg_kinematics.hpp"
#include "estimator/leg_velocity.hpp"
#include "estimator/radar_ego_velocity.hpp"
#include "messages/dataset.hpp"
#include "messages/run_folder.hpp"
#include <nlohmann/json.hpp>

namespace coral::experiments {

namespace {

// Index i with times[i] <= t < times[i+1] and the interpolation weight of i+1; nullopt outside the range.
template <typename T, typename TimeOf>
std::optional<std::pair<std::size_t, double>> bracket(const std::vector<T>& v, double t, TimeOf time) {
  if (v.size() < 2 || t < time(v.front()) || t > time(v.back())) return std::nullopt;
  std::size_t i =
      std::upper_bound(v.begin(), v.end(), t, [&](double x, const T& s) { return x < time(s); }) - v.begin();
  i = std::clamp<std::size_t>(i, 1, v.size() - 1) - 1;
  const double dt = time(v[i + 1]) - time(v[i]);
  return std::pair{i, dt > 0.0 ? (t - time(v[i])) / dt : 0.0};
}

std::optional<Eigen::Vector3d> truthVelocityAt(const std::vector<msg::TrunkTwist>& truth, double t) {
  const auto b = bracket(truth, t, [](const msg::TrunkTwist& s) { return s.t; });
  if (!b) return std::nullopt;
  return (1.0 - b->second) * truth[b->first].v_B + b->second * truth[b->first + 1].v_B;
}

std::optional<Eigen::Vector3d> gyroAt(const std::vector<msg::ImuSample>& imu, double t) {
  const auto b = bracket(imu, t, [](const msg::ImuSample& s) { return s.t; });
  if (!b) return std::nullopt;
  return (1.0 - b->second) * imu[b->first].gyro + b->second * imu[b->first + 1].gyro;
}

// What both front-end families need: the data, the truth and the body's angular rate from the gyro.
struct RunInputs {
  const msg::Dataset& data;
  std::vector<msg::TrunkTwist> truth;
  Eigen::Matrix3d R_BI;

  std::optional<Eigen::Vector3d> omegaAt(double t) const {
    const auto g = gyroAt(data.imu, t);
    if (!g) return std::nullopt;
    return R_BI * *g;  // the gyro's turn-on bias (~4e-5 rad/s in the testbed) is left in
  }
};

std::vector<FrontendErrors> scoreRadar(const RunInputs& in) {
  const Eigen::Matrix3d R_BR = in.data.meta.T_BR.rotation.normalized().toRotationMatrix();
  const Eigen::Vector3d t_BR = in.data.meta.T_BR.translation;
  std::vector<FrontendErrors> radar(2);
  radar[0].name = "single RANSAC";
  radar[1].name = "decoupled RANSAC";
  for (int m = 0; m < 2; ++m) {
    estimator::RadarEgoVelocityOptions options;
    options.ransac = m == 0 ? estimator::EgoVelocityRansac::Single : estimator::EgoVelocityRansac::Decoupled;
    estimator::RadarEgoVelocity ego(options);
    for (const msg::RadarScan& scan : in.data.radar) {
      const auto v_true = truthVelocityAt(in.truth, scan.t);
      const auto omega_B = in.omegaAt(scan.t);
      if (!v_true || !omega_B) continue;  // outside the truth's or the IMU's time range: not scored
      const estimator::EgoVelocityResult r = ego.estimate(scan);
      if (!r.estimate) {
        radar[m].miss(r.reason);
        continue;
      }
      const estimator::EgoVelocity body = estimator::toBody(*r.estimate, R_BR, t_BR, *omega_B);
      radar[m].add(body.velocity - *v_true, body.covariance);
    }
  }
  return radar;
}

// Leg velocity, fused and per stance foot (all, then split by whether the foot is still settling after its
// touchdown); the rolling term's up direction from the IMU's attitude filter, as the estimators get it.
void scoreLegs(const RunInputs& in, const std::string& run_dir, FrontendReport& report) {
  const estimator::LegKinematics kinematics(in.data.urdf_path, in.data.meta.body_frame);
  const std::string metadata = run_dir + "/metadata.yaml";
  const std::array<estimator::ContactModel, 2> models = {estimator::ContactModel::Point,
                                                         estimator::ContactModel::Rolling};
  std::vector<FrontendErrors> leg(2), feet(6);
  std::vector<estimator::LegVelocity> legs;
  for (int m = 0; m < 2; ++m) {
    legs.emplace_back(kinematics, estimator::legVelocityOptions(in.data.meta, metadata, models[m]));
    leg[m].name = m == 0 ? "point contact" : "rolling contact";
    feet[m].name = leg[m].name + " per foot";
    feet[2 + m].name = leg[m].name + " per foot, settled";
    feet[4 + m].name = leg[m].name + " per foot, touchdown";
  }
  const double contact_tolerance = 0.5 / in.data.meta.contact_rate;
  const estimator::AttitudeTrajectory attitude(in.data.imu, in.data.meta.T_BI);
  LegVelocityScaleTally scale;  // of the rolling-contact leg velocity
  double t_prev = NAN;
  for (const msg::JointState& js : in.data.joints) {
    const double dt = std::isfinite(t_prev) ? js.t - t_prev : 0.0;
    t_prev = js.t;
    const auto v_true = truthVelocityAt(in.truth, js.t);
    const auto omega_B = in.omegaAt(js.t);
    if (!v_true || !omega_B || js.t < attitude.begin()) continue;
    const msg::ContactState* contact = estimator::contactAt(in.data.contacts, js.t, contact_tolerance);
    const Eigen::Vector3d up_B = attitude.R_WB(js.t).conjugate() * Eigen::Vector3d::UnitZ();
    for (int m = 0; m < 2; ++m) {
      if (!contact) {
        leg[m].miss("no contact sample at the joint time");
        continue;
      }
      const estimator::LegVelocityResult r = legs[m].estimate(js, *contact, *omega_B, up_B);
      for (const estimator::FootVelocity& f : r.feet) {
        if (!f.used) continue;
        feet[m].add(f.v_B - *v_true, f.covariance);
        feet[(f.settling ? 4 : 2) + m].add(f.v_B - *v_true, f.covariance);
      }
      if (!r.estimate) {
        leg[m].miss(r.reason);
        continue;
      }
      leg[m].add(r.estimate->v_B - *v_true, r.estimate->covariance);
      if (models[m] == estimator::ContactModel::Rolling) scale.add(r.estimate->v_B, *v_true, dt);
    }
  }
  report.leg = std::move(leg);
  report.feet = std::move(feet);
  report.leg_scale = scale.result();
}

}  // namespace

FrontendReport frontendReport(const std::string& run_dir) {
  const msg::Dataset data = msg::readDataset(run_dir);
  return frontendReport(data, run_dir);
}

FrontendReport frontendReport(const msg::Dataset& data, const std::string& run_dir) {
  if (data.ground_truth.empty())
    throw msg::DatasetError(run_dir + "/" + data.meta.streams.ground_truth, 0, "",
                            "missing: the front-end report scores against the ground truth");
  RunInputs in{data, msg::readTrunkTwist(msg::runFilePath(run_dir, msg::run_file::kTrunkTwist)),
               data.meta.T_BI.rotation.normalized().toRotationMatrix()};
  FrontendReport report;
  report.run = run_dir;
  report.scenario = data.meta.scenario;
  report.radar_scans = data.radar.size();
  report.joint_samples = data.joints.size();
  report.radar = scoreRadar(in);
  scoreLegs(in, run_dir, report);
  report.mechanisms_on = data.meta.mechanisms;
  report.mechanism_figures = figureRows(mechanismFigures(data, in.truth, report.radar, report.leg_scale, run_dir));
  return report;
}

namespace {

constexpr double kPercentiles[] = {50.0, 68.0, 95.0, 99.0};

void printErrors(const FrontendErrors& e) {
  const Eigen::Vector3d r = e.rmse();
  std::printf("  %-36s %8.4f %8.4f %8.4f %8.4f   %5.1f %%", e.name.c_str(), r.x(), r.y(), r.z(), r.norm(),
              100.0 * e.missingShare());
  for (const auto& [reason, n] : e.reasons) std::printf("  %s: %ld", reason.c_str(), n);
  std::printf("\n");
}

// Percentiles of |error| per axis and the shares of estimates beyond 3 and 5 stated sigmas on some axis.
void printSpread(const FrontendErrors& e) {
  std::printf("  %-22s", e.name.c_str());
  for (const double p : kPercentiles) {
    const Eigen::Vector3d q = e.percentile(p);
    std::printf("  %.3f/%.3f/%.3f", q.x(), q.y(), q.z());
  }
  std::printf("   %5.1f %%     %5.1f %%\n", 100.0 * e.shareBeyondSigmas(3.0), 100.0 * e.shareBeyondSigmas(5.0));
}

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json vector(const Eigen::Vector3d& v) { return {number(v.x()), number(v.y()), number(v.z())}; }

nlohmann::json group(const std::vector<FrontendErrors>& tallies) {
  nlohmann::json out = nlohmann::json::object();
  for (const FrontendErrors& e : tallies) {
    nlohmann::json percentiles = nlohmann::json::object();
    for (const double p : kPercentiles)
      percentiles[std::string("p").append(std::to_string(static_cast<int>(p)))] = vector(e.percentile(p));
    out[e.name] = {{"samples", e.samples},
                   {"estimates", e.estimates()},
                   {"rmse_mps", vector(e.rmse())},
                   {"abs_error_percentiles_mps", percentiles},
                   {"share_beyond_3_sigma", number(e.shareBeyondSigmas(3.0))},
                   {"share_beyond_5_sigma", number(e.shareBeyondSigmas(5.0))},
                   {"no_estimate_share", number(e.missingShare())},
                   {"no_estimate_reasons", e.reasons}};
  }
  return out;
}

}  // namespace

void printFrontendReport(const FrontendReport& report) {
  std::printf("front-end errors of %s (%s), against ground_truth.csv's body-frame velocity\n", report.run.c_str(),
              report.scenario.c_str());
  std::printf("  %-36s %8s %8s %8s %8s   %s\n", "RMSE m/s", "x", "y", "z", "norm", "no estimate");
  std::printf(" radar ego-velocity (%zu scans, body frame via T_BR and the gyro)\n", report.radar_scans);
  for (const FrontendErrors& e : report.radar) printErrors(e);
  std::printf(" leg velocity (%zu joint samples; rolling term's up direction from the IMU attitude filter)\n",
              report.joint_samples);
  for (const FrontendErrors& e : report.leg) printErrors(e);
  for (const FrontendErrors& e : report.feet) printErrors(e);
  std::printf(" |error| percentiles x/y/z m/s, and the shares of estimates beyond 3 and 5 stated sigmas on some"
              " axis\n");
  std::printf("  %-22s  %-17s  %-17s  %-17s  %-17s   %s   %s\n", "", "p50", "p68", "p95", "p99", "> 3 sigma",
              "> 5 sigma");
  for (const auto* family : {&report.radar, &report.leg})
    for (const FrontendErrors& e : *family) printSpread(e);
  std::printf(" error mechanisms at work (on: %s), against the run's truth files\n",
              report.mechanisms_on.empty() ? "not stated" : report.mechanisms_on.c_str());
  std::string group;
  for (const FigureRow& row : report.mechanism_figures) {
    if (row.mechanisms != group) std::printf("  %s\n", (group = row.mechanisms).c_str());
    std::printf("    %-52s %10.4g\n", row.figure.c_str(), row.value);
  }
}

void writeFrontendJson(const FrontendReport& report, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("--json '" + path + "': cannot write");
  nlohmann::json figures = nlohmann::json::array();
  for (const FigureRow& row : report.mechanism_figures)
    figures.push_back({{"mechanisms", row.mechanisms}, {"figure", row.figure}, {"value", number(row.value)}});
  const nlohmann::json j = {{"run", report.run},
                            {"truth", "ground_truth.csv body-frame velocity (vbx, vby, vbz), linearly interpolated"},
                            {"leg_up_direction", "IMU attitude filter"},
                            {"axes", "body frame x y z"},
                            {"radar", group(report.radar)},
                            {"leg", group(report.leg)},
                            {"leg_per_stance_foot", group(report.feet)},
                            {"mechanisms_on", report.mechanisms_on},
                            {"mechanism_figures", figures}};
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error("--json '" + path + "': write failed");
}

std::vector<FigureRow> readMechanismFigures(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the front-end report");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    std::vector<FigureRow> rows;
    for (const nlohmann::json& r : j.at("mechanism_figures")) {
      const nlohmann::json& v = r.at("value");
      rows.push_back({r.at("mechanisms").get<std::string>(), r.at("figure").get<std::string>(),
                      v.is_null() ? NAN : v.get<double>()});
    }
    return rows;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not a front-end report (" + e.what() + ")");
  }
}

}  // namespace coral::experiments
