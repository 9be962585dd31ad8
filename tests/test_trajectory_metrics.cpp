// Trajectory scoring (eval/): hand-made trajectories with known answers for association, every alignment,
// ATE and RTE, and the errors on input that cannot be scored.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "eval/eval_error.hpp"
#include "eval/metrics_report.hpp"
#include "eval/trajectory_metrics.hpp"
#include "messages/dataset.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "common/source_paths.hpp"
#include "tests/test_support.hpp"

namespace coral::eval {
namespace {

using msg::PoseStamped;
using Trajectory = std::vector<PoseStamped>;

constexpr double kDeg = M_PI / 180.0;

Eigen::Quaterniond yawQuaternion(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

// A walk on a closed curve with some height, heading along the path, n poses over `duration` s.
Trajectory loop(std::size_t n, double duration = 60.0) {
  Trajectory tr;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(n);
    PoseStamped p;
    p.t = duration * static_cast<double>(k) / static_cast<double>(n);
    p.position = Eigen::Vector3d(8.0 * std::cos(s), 5.0 * std::sin(s), 0.5 + 0.3 * std::sin(2.0 * s));
    p.orientation = yawQuaternion(std::atan2(5.0 * std::cos(s), -8.0 * std::sin(s))) *
                    Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * std::sin(3.0 * s), Eigen::Vector3d::UnitX()));
    tr.push_back(p);
  }
  return tr;
}

// Straight along x at 1 m/s: n poses, `spacing` m (and s) apart, identity orientation.
Trajectory line(std::size_t n, double spacing) {
  Trajectory tr;
  for (std::size_t k = 0; k < n; ++k) {
    PoseStamped p;
    p.t = spacing * static_cast<double>(k);
    p.position = Eigen::Vector3d(spacing * static_cast<double>(k), 0.0, 0.0);
    tr.push_back(p);
  }
  return tr;
}

// Every pose moved by p -> s R p + t, R_WB -> R R_WB (the estimate lives in another world frame).
Trajectory transformed(const Trajectory& tr, const Eigen::Matrix3d& R, const Eigen::Vector3d& t, double s = 1.0) {
  Trajectory out = tr;
  for (PoseStamped& p : out) {
    p.position = s * (R * p.position) + t;
    p.orientation = Eigen::Quaterniond(R * p.orientation.toRotationMatrix());
  }
  return out;
}

TrajectoryMetricsOptions withAlignment(Alignment a) {
  TrajectoryMetricsOptions o;
  o.alignment = a;
  return o;
}

void expectAllZero(const TrajectoryMetrics& m, double tol) {
  EXPECT_NEAR(m.ateTranslation(), 0.0, tol);
  EXPECT_NEAR(m.ateRotation(), 0.0, tol);
  EXPECT_NEAR(m.ateZ(), 0.0, tol);
  EXPECT_NEAR(m.rteTranslation(), 0.0, tol);
  EXPECT_NEAR(m.rteRotation(), 0.0, tol);
  EXPECT_NEAR(m.drift(), 0.0, tol);
}

TEST(TrajectoryMetrics, IdenticalTrajectoriesScoreZeroUnderEveryAlignment) {
  const Trajectory gt = loop(600);
  for (Alignment a : {Alignment::PosYaw, Alignment::Se3, Alignment::Sim3, Alignment::None}) {
    const TrajectoryMetrics m = scoreTrajectory(gt, gt, withAlignment(a));
    SCOPED_TRACE(std::string(alignmentName(a)));
    EXPECT_EQ(m.alignment, a);
    EXPECT_EQ(m.associated_poses, 600u);
    EXPECT_EQ(m.dropped_poses, 0u);
    expectAllZero(m, 1e-9);
    ASSERT_EQ(m.rte.lengths.size(), 5u);
    for (const RelativeErrorsAtLength& r : m.rte.lengths) EXPECT_GE(r.translation_stats.count, 2u);
  }
}

TEST(TrajectoryMetrics, PureOffsetVanishesAfterPosYawAndEqualsTheOffsetWithNone) {
  const Trajectory gt = loop(500);
  const Eigen::Vector3d offset(3.0, -4.0, 1.2);
  const Trajectory est = transformed(gt, Eigen::Matrix3d::Identity(), offset);
  expectAllZero(scoreTrajectory(est, gt), 1e-9);
  const TrajectoryMetrics none = scoreTrajectory(est, gt, withAlignment(Alignment::None));
  EXPECT_NEAR(none.ateTranslation(), offset.norm(), 1e-9);
  EXPECT_EQ(metricByName(none, "ATE_t"), none.ateTranslation());
  EXPECT_EQ(metricByName(none, "ATE_z"), none.ateZ());
  EXPECT_THROW(metricByName(none, "ATE"), EvalError);
  EXPECT_NEAR(none.ateZ(), 1.2, 1e-9);
  EXPECT_NEAR(none.ateRotation(), 0.0, 1e-9);
  // Relative errors do not see a rigid offset whatever the alignment.
  EXPECT_NEAR(none.rteTranslation(), 0.0, 1e-9);
  EXPECT_NEAR(none.rteRotation(), 0.0, 1e-9);
}

TEST(TrajectoryMetrics, PosYawRemovesAYawRotationAndOffsetExactly) {
  const Trajectory gt = loop(500);
  const Eigen::Matrix3d R = yawQuaternion(37.0 * kDeg).toRotationMatrix();
  const Trajectory est = transformed(gt, R, Eigen::Vector3d(-2.0, 7.5, 0.4));
  const TrajectoryMetrics m = scoreTrajectory(est, gt);
  expectAllZero(m, 1e-9);
  // The transform found is the inverse of the one applied.
  EXPECT_NEAR((m.transform.R * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  // Without alignment, every pose is off by the yaw.
  EXPECT_NEAR(scoreTrajectory(est, gt, withAlignment(Alignment::None)).ateRotation(), 37.0, 1e-9);
}

TEST(TrajectoryMetrics, PosYawCannotRemoveARotationAboutX) {
  // Ground truth along y at z = 0; the estimate tilted by theta about x: p_est = R_x p_gt. The best yaw
  // is zero and the best translation the centroid difference, so pose k keeps the residual
  // (0, (s_k - mean)(1 - cos theta), -(s_k - mean) sin theta), of norm 2 sin(theta/2) |s_k - mean|.
  Trajectory gt;
  for (int k = 0; k <= 100; ++k) {
    PoseStamped p;
    p.t = 0.1 * k;
    p.position = Eigen::Vector3d(0.0, 0.2 * k, 0.0);
    p.orientation = yawQuaternion(M_PI / 2);
    gt.push_back(p);
  }
  const double theta = 10.0 * kDeg;
  const Trajectory est =
      transformed(gt, Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()).toRotationMatrix(), Eigen::Vector3d::Zero());
  double sum_sq = 0.0;  // of s_k - mean, with mean 10 m
  for (int k = 0; k <= 100; ++k) sum_sq += std::pow(0.2 * k - 10.0, 2);
  const double rms = std::sqrt(sum_sq / 101.0);

  const TrajectoryMetrics posyaw = scoreTrajectory(est, gt);
  EXPECT_NEAR(posyaw.ateTranslation(), 2.0 * std::sin(theta / 2.0) * rms, 1e-9);
  EXPECT_NEAR(posyaw.ateZ(), std::sin(theta) * rms, 1e-9);
  EXPECT_NEAR(posyaw.ateRotation(), 10.0, 1e-9);
  // se3 can rotate about x and removes it all.
  expectAllZero(scoreTrajectory(est, gt, withAlignment(Alignment::Se3)), 1e-9);
}

TEST(TrajectoryMetrics, ConstantScaleDriftGivesKnownRelativeErrors) {
  // 100 m straight, poses 0.5 m apart; the estimate reads (1 + k) times every distance. L = 10 .. 50 m.
  // A pair (i, j) has translation error k (d_j - d_i): k L for every i with d_i <= 100 - L, and
  // k (100 - d_i) near the end, where j is the last pose and accepted while 100 - d_i > 0.8 L.
  const double k = 0.03;
  const Trajectory gt = line(201, 0.5);
  Trajectory est = gt;
  for (PoseStamped& p : est) p.position *= 1.0 + k;
  const TrajectoryMetrics m = scoreTrajectory(est, gt);
  EXPECT_NEAR(m.path_length, 100.0, 1e-9);
  ASSERT_EQ(m.rte.lengths.size(), 5u);
  std::vector<double> pooled_sq;
  double pooled_pct = 0.0;
  std::size_t pooled_n = 0;
  for (std::size_t l = 0; l < 5; ++l) {
    const RelativeErrorsAtLength& r = m.rte.lengths[l];
    const double L = 10.0 * static_cast<double>(l + 1);
    SCOPED_TRACE("L = " + std::to_string(L));
    EXPECT_DOUBLE_EQ(r.length, L);
    EXPECT_NEAR(r.translation_stats.median, k * L, 1e-9);
    EXPECT_NEAR(r.translation_stats.max, k * L, 1e-9);
    EXPECT_NEAR(r.translation_pct_stats.median, 100.0 * k, 1e-7);
    EXPECT_NEAR(r.rotation_stats.max, 0.0, 1e-9);
    double sum_sq = 0.0, sum_pct = 0.0;
    std::size_t n = 0;
    for (int i = 0; i <= 200; ++i) {
      const double d = 0.5 * i, e = k * std::min(L, 100.0 - d);
      if (100.0 - d < 0.8 * L + 1e-9 && d > 100.0 - L) continue;  // the end pairs past the 0.2 L gate
      sum_sq += e * e;
      sum_pct += 100.0 * e / L;
      ++n;
    }
    EXPECT_EQ(r.translation_stats.count, n);
    EXPECT_NEAR(r.translation_stats.rmse, std::sqrt(sum_sq / static_cast<double>(n)), 1e-9);
    EXPECT_NEAR(r.translation_pct_stats.mean, sum_pct / static_cast<double>(n), 1e-7);
    pooled_sq.push_back(sum_sq);
    pooled_pct += sum_pct;
    pooled_n += n;
  }
  double total_sq = 0.0;
  for (double s : pooled_sq) total_sq += s;
  EXPECT_EQ(m.rte.translation_stats.count, pooled_n);
  EXPECT_NEAR(m.rteTranslation(), std::sqrt(total_sq / static_cast<double>(pooled_n)), 1e-9);
  EXPECT_NEAR(m.drift(), pooled_pct / static_cast<double>(pooled_n), 1e-7);
}

TEST(TrajectoryMetrics, Sim3RecoversAScale) {
  const Trajectory gt = loop(500);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(20.0 * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(5.0 * kDeg, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const Trajectory est = transformed(gt, R, Eigen::Vector3d(1.0, 2.0, 3.0), 0.8);
  const TrajectoryMetrics m = scoreTrajectory(est, gt, withAlignment(Alignment::Sim3));
  EXPECT_NEAR(m.transform.scale, 1.25, 1e-9);
  expectAllZero(m, 1e-8);  // the scale also corrects the relative translations, as in the toolbox
  // se3 cannot: the estimate stays 20 % small.
  EXPECT_GT(scoreTrajectory(est, gt, withAlignment(Alignment::Se3)).ateTranslation(), 0.5);
}

TEST(TrajectoryAssociation, PairsTheClosestStampWithinMaxDt) {
  // Ground truth at 10 Hz; an estimate 15 ms late pairs with the stamps it follows.
  const Trajectory gt = loop(300, 30.0);
  Trajectory est = gt;
  for (PoseStamped& p : est) p.t += 0.015;
  AssociatedTrajectory a = associate(est, gt);
  ASSERT_EQ(a.est.size(), gt.size());
  EXPECT_EQ(a.dropped, 0u);
  for (std::size_t k = 0; k < a.gt_index.size(); ++k) EXPECT_EQ(a.gt_index[k], k);
  EXPECT_NEAR(scoreTrajectory(est, gt).ateTranslation(), 0.0, 1e-9);

  // 30 ms late is outside 0.02 s (the next stamp is 70 ms away): nothing pairs.
  for (PoseStamped& p : est) p.t += 0.015;
  EXPECT_TRUE(associate(est, gt).est.empty());
  EXPECT_THROW(scoreTrajectory(est, gt), EvalError);
  // A wider max_dt takes them.
  TrajectoryMetricsOptions wide;
  wide.association.max_dt = 0.04;
  EXPECT_EQ(scoreTrajectory(est, gt, wide).associated_poses, gt.size());
}

TEST(TrajectoryAssociation, DropsAndCountsUnmatchedPosesAndUsesDenseGroundTruth) {
  // Ground truth at 1 kHz, estimate at 20 Hz running 2 s past the ground truth's end.
  const Trajectory gt = loop(30000, 30.0);
  Trajectory est;
  for (std::size_t k = 0; k < gt.size(); k += 50) est.push_back(gt[k]);
  const std::size_t inside = est.size();
  for (int k = 1; k <= 40; ++k) {
    PoseStamped p = est.back();
    p.t = gt.back().t + 0.05 * k;
    est.push_back(p);
  }
  const TrajectoryMetrics m = scoreTrajectory(est, gt);
  EXPECT_EQ(m.estimate_poses, inside + 40);
  EXPECT_EQ(m.associated_poses, inside);  // the first pose past the end is 50 ms after the last stamp
  EXPECT_EQ(m.dropped_poses, 40u);
  EXPECT_NEAR(m.ateTranslation(), 0.0, 1e-9);
  EXPECT_NEAR(m.ateRotation(), 0.0, 1e-9);
  EXPECT_NEAR(m.rteTranslation(), 0.0, 1e-9);
  EXPECT_EQ(m.ate.translation.size(), m.associated_poses);  // per-pose errors for an ATE-over-time plot
}

TEST(TrajectoryMetrics, InputThatCannotBeScoredIsAClearError) {
  const Trajectory gt = loop(100, 10.0);
  auto message = [](const Trajectory& est, const Trajectory& g) -> std::string {
    try {
      scoreTrajectory(est, g);
    } catch (const EvalError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(message({}, gt).find("no poses"), std::string::npos);
  EXPECT_NE(message(gt, {}).find("no poses"), std::string::npos);
  Trajectory later = gt;
  for (PoseStamped& p : later) p.t += 100.0;
  EXPECT_NE(message(later, gt).find("no overlap in time"), std::string::npos);
  Trajectory one(gt.begin(), gt.begin() + 1);
  EXPECT_NE(message(one, gt).find("too few associated poses: 1 of 1"), std::string::npos);
  Trajectory standing = gt;
  for (PoseStamped& p : standing) p.position = Eigen::Vector3d(1.0, 2.0, 0.5);
  EXPECT_NE(message(gt, standing).find("zero path length"), std::string::npos);
  Trajectory backwards = gt;
  std::swap(backwards[3], backwards[4]);
  EXPECT_NE(message(backwards, gt).find("the estimate's time does not increase at pose 5"), std::string::npos);
  Trajectory diverged = gt;
  diverged[7].position.x() = NAN;
  EXPECT_NE(message(diverged, gt).find("the estimate's pose 8 (t 0.700000) is not a finite pose"), std::string::npos);
  TrajectoryMetricsOptions sim3;
  sim3.alignment = Alignment::Sim3;
  EXPECT_THROW(scoreTrajectory(standing, gt, sim3), EvalError);
  EXPECT_THROW(parseAlignment("umeyama"), EvalError);
  EXPECT_EQ(parseAlignment("sim3"), Alignment::Sim3);
}

// A pair that overlaps and associates but gives no finite headline is UnscorableError, never a NaN or inf
// headline: two poses (one pair per length at most), a path under 5 cm, a wild last ground-truth pose that
// stretches the path length beyond what any pair spans, and positions of 1e155 m whose squares overflow.
TEST(TrajectoryMetrics, NoFiniteHeadlineIsUnscorable) {
  auto unscorable = [](const Trajectory& est, const Trajectory& gt) -> std::string {
    try {
      const TrajectoryMetrics m = scoreTrajectory(est, gt);
      return "(scored: RTE_t " + std::to_string(m.rteTranslation()) + ", ATE_t " + std::to_string(m.ateTranslation()) +
             ")";
    } catch (const UnscorableError& e) {
      return e.what();
    }
  };
  const Trajectory two = line(2, 1.0);
  EXPECT_NE(unscorable(two, two).find("no sub-trajectory length"), std::string::npos) << unscorable(two, two);
  const Trajectory short_path = line(3, 0.015);  // 3 cm: the lengths truncate to 0 or 1 cm, no pose 1 cm on
  EXPECT_NE(unscorable(short_path, short_path).find("has two pose pairs among the 3 associated poses"),
            std::string::npos)
      << unscorable(short_path, short_path);
  Trajectory wild = loop(100, 10.0);
  const Trajectory est = wild;
  wild.back().position.x() += 1e6;
  EXPECT_NE(unscorable(est, wild).find("no relative error"), std::string::npos) << unscorable(est, wild);
  Trajectory far = loop(100, 10.0);
  for (PoseStamped& p : far) p.position *= 1e155;
  EXPECT_NE(unscorable(far, loop(100, 10.0)).find("beyond double's range"), std::string::npos)
      << unscorable(far, loop(100, 10.0));
  // Each is still an EvalError, as every other pair that cannot be scored.
  EXPECT_THROW(scoreTrajectory(two, two), EvalError);
}

TEST(MetricsReport, EveryOutputNamesTheAlignmentAndTheJsonHasNullForMissingNumbers) {
  // A TUM round trip through msg::readTum, then every output.
  const test::ScratchDir dir("test_trajectory_metrics");
  const std::string path = (dir / "gt.tum").string();
  {
    std::ofstream out(path);
    out << "# t tx ty tz qx qy qz qw\n";
    for (const PoseStamped& p : loop(200, 20.0))
      out << p.t << ' ' << p.position.x() << ' ' << p.position.y() << ' ' << p.position.z() << ' '
          << p.orientation.x() << ' ' << p.orientation.y() << ' ' << p.orientation.z() << ' ' << p.orientation.w()
          << '\n';
  }
  const Trajectory gt = msg::readTum(path);
  const TrajectoryMetricsOptions options = withAlignment(Alignment::Se3);
  const TrajectoryMetrics m = scoreTrajectory(gt, gt, options);
  const ScoredFiles files{path, path};
  EXPECT_NE(metricsSummary(m, options).find("alignment se3"), std::string::npos);
  const std::string json = metricsJson(m, options, files);
  EXPECT_NE(json.find("\"alignment\": \"se3\""), std::string::npos);
  EXPECT_NE(json.find("\"ATE_t_m\""), std::string::npos);
  const std::string csv = metricsCsv(m, options, files);
  EXPECT_NE(csv.find(",se3,"), std::string::npos);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
  const std::string errors = absoluteErrorsCsv(m);
  EXPECT_EQ(errors.rfind("t,translation_m,rotation_deg,z_m,alignment\n", 0), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(errors.begin(), errors.end(), '\n')), m.associated_poses + 1);

  // Three poses equally far apart: only the 50 % length finds pairs (two); the 10 % length's statistics are
  // NaN, written as null, while the pooled headline numbers stay finite.
  const Trajectory three = {gt[0], gt[50], gt[100]};
  const TrajectoryMetrics sparse = scoreTrajectory(three, three, options);
  EXPECT_EQ(sparse.rte.lengths[0].translation_stats.count, 0u);
  EXPECT_EQ(sparse.rte.translation_stats.count, 2u);
  EXPECT_NE(metricsJson(sparse, options, files).find("null"), std::string::npos);
}

TEST(TrajectoryMetrics, ScoresASimulatedGroundTruth) {
  // 6 s of the stairs scenario: the simulator's own 1-kHz ground_truth.tum, read back with msg::readTum.
  const test::ScratchDir dir("test_trajectory_metrics_sim");
  const std::string root = coral::sourceDir().string();
  sim::World world(sim::loadScenario(root + "/scenarios/stairs.yaml"), coral::robotModelPath().string());
  sim::Simulation simulation(world);
  const sim::RunSummary summary = simulation.run(6.0, dir.path().string());
  const Trajectory gt = msg::readTum((dir / "ground_truth.tum").string());
  ASSERT_GT(gt.size(), 5000u);

  // An estimate at the radar's 20 Hz that reads every distance 5 % long, in a world frame turned and moved.
  Trajectory est;
  for (std::size_t k = 0; k < gt.size(); k += 50) est.push_back(gt[k]);
  if (est.back().t != gt.back().t) est.push_back(gt.back());  // so the estimate spans all of the truth
  const Eigen::Matrix3d R = yawQuaternion(-70.0 * kDeg).toRotationMatrix();
  est = transformed(est, R, Eigen::Vector3d(4.0, -3.0, 0.2), 1.05);

  const TrajectoryMetrics m = scoreTrajectory(est, gt, withAlignment(Alignment::Sim3));
  EXPECT_EQ(m.associated_poses, est.size());
  // The path length is the toolbox's: the polyline through the matched ground-truth poses (here every 50th),
  // a little shorter than the simulator's own 1-kHz trunk path (summary.json's distance_walked).
  double matched_length = 0.0;
  for (std::size_t k = 50; k < gt.size(); k += 50) matched_length += (gt[k].position - gt[k - 50].position).norm();
  const std::size_t last = (gt.size() - 1) / 50 * 50;
  if (last != gt.size() - 1) matched_length += (gt.back().position - gt[last].position).norm();
  EXPECT_NEAR(m.path_length, matched_length, 1e-9 * matched_length);
  EXPECT_LT(m.path_length, summary.distance_walked);
  EXPECT_GT(m.path_length, 0.99 * summary.distance_walked);
  EXPECT_NEAR(m.transform.scale, 1.0 / 1.05, 1e-12);
  expectAllZero(m, 1e-9);
  // Without the scale, each pair is off by 5 % of its chord |p_gt,j - p_gt,i|; the pairs span L to within
  // a pose spacing (4 cm) and the trunk's sway and bob make the path a little longer than the chord.
  const TrajectoryMetrics posyaw = scoreTrajectory(est, gt);
  std::printf("drift without the scale: %.4f %%\n", posyaw.drift());
  EXPECT_LT(posyaw.drift(), 5.0);
  EXPECT_GT(posyaw.drift(), 4.5);
  EXPECT_NEAR(posyaw.rteRotation(), 0.0, 1e-9);
  EXPECT_NEAR(posyaw.ateRotation(), 0.0, 1e-9);
}

// `coral eval` end to end: exit 0 and the three files on good input, exit 2 with a one-line error naming
// the file and line on bad input, and no overwriting of an earlier result.
TEST(CoralEval, ExitCodesAndOutputs) {
  const test::ScratchDir dir("test_coral_eval");
  auto writeTum = [&](const std::string& name, const Trajectory& tr) {
    std::ofstream out(dir / name);
    out.precision(17);
    for (const PoseStamped& p : tr)
      out << p.t << ' ' << p.position.x() << ' ' << p.position.y() << ' ' << p.position.z() << ' '
          << p.orientation.x() << ' ' << p.orientation.y() << ' ' << p.orientation.z() << ' ' << p.orientation.w()
          << '\n';
    return (dir / name).string();
  };
  const Trajectory gt = loop(400, 40.0);
  const std::string gt_path = writeTum("gt.tum", gt);
  const std::string est_path =
      writeTum("est.tum", transformed(gt, yawQuaternion(0.3).toRotationMatrix(), Eigen::Vector3d(1.0, 2.0, 0.0)));
  const std::string log = (dir / "log.txt").string();
  auto coral = [&](const std::string& args) {
    const int status = std::system((std::string(CORAL_BINARY) + " eval " + args + " > " + log + " 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  auto logText = [&] {
    std::ifstream in(log);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string json = (dir / "m.json").string(), csv = (dir / "m.csv").string(), errors = (dir / "e.csv").string();
  ASSERT_EQ(coral(est_path + " " + gt_path + " --json " + json + " --csv " + csv + " --errors " + errors), 0)
      << logText();
  EXPECT_NE(logText().find("alignment posyaw; 400 of 400"), std::string::npos) << logText();
  EXPECT_NE(logText().find("ATE_t 0.0000 m"), std::string::npos) << logText();
  for (const std::string& f : {json, csv, errors}) EXPECT_TRUE(std::filesystem::exists(f)) << f;
  // An existing result is kept.
  EXPECT_EQ(coral(est_path + " " + gt_path + " --json " + json), 2);
  EXPECT_NE(logText().find("already exists"), std::string::npos) << logText();
  EXPECT_EQ(coral(est_path + " " + gt_path + " --json " + json + " --force --align none"), 0) << logText();
  EXPECT_NE(logText().find("alignment none"), std::string::npos) << logText();
  // Bad input: a broken line, a missing file, an unknown alignment, no overlap.
  {
    std::ofstream bad(dir / "bad.tum");
    bad << "0 0 0 0 0 0 0 1\n0.1 1 0 zero 0 0 0 1\n";
  }
  EXPECT_EQ(coral((dir / "bad.tum").string() + " " + gt_path), 2);
  EXPECT_NE(logText().find("bad.tum:2: field 'tz'"), std::string::npos) << logText();
  EXPECT_EQ(coral((dir / "missing.tum").string() + " " + gt_path), 2);
  EXPECT_NE(logText().find("missing.tum"), std::string::npos) << logText();
  EXPECT_EQ(coral(est_path + " " + gt_path + " --align yawonly"), 2);
  Trajectory later = gt;
  for (PoseStamped& p : later) p.t += 1000.0;
  EXPECT_EQ(coral(writeTum("later.tum", later) + " " + gt_path), 2);
  EXPECT_NE(logText().find("no overlap in time"), std::string::npos) << logText();
  // A pair that cannot be scored is a failure (exit 1) with the reason, and no output file, not a NaN.
  const std::string two = writeTum("two.tum", line(2, 1.0));
  const std::string unscored = (dir / "unscored.json").string();
  EXPECT_EQ(coral(two + " " + two + " --json " + unscored), 1) << logText();
  EXPECT_NE(logText().find("cannot be scored: no relative error"), std::string::npos) << logText();
  EXPECT_EQ(logText().find("nan"), std::string::npos) << logText();
  EXPECT_FALSE(std::filesystem::exists(unscored));
}

}  // namespace
}  // namespace coral::eval
