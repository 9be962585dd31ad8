#pragma once
// The outputs of one scoring: a text summary for people, JSON and a one-row CSV for machines, and the
// per-pose ATE errors (for an "ATE over time" plot). Every output names the alignment.
#include <string>

#include "eval/trajectory_metrics.hpp"

namespace coral::eval {

// Where the scored trajectories came from, carried into the outputs.
struct ScoredFiles {
  std::string estimate;
  std::string ground_truth;
};

// Several lines: alignment and counts, ATE_t/ATE_r/ATE_z, RTE_t/RTE_r/drift, then one line per length.
std::string metricsSummary(const TrajectoryMetrics& m, const TrajectoryMetricsOptions& options);

// {"estimate", "ground_truth", "alignment", "max_dt_s", counts, "path_length_m", "transform",
//  "ate": {"translation_m", "rotation_deg", "z_m": {rmse, mean, median, max, count}},
//  "rte": {"translation_m", "translation_pct", "rotation_deg" (pooled), "lengths": [...]},
//  "ATE_t_m", "ATE_r_deg", "ATE_z_m", "RTE_t_m", "RTE_r_deg", "drift_pct"}; NaN is written as null.
std::string metricsJson(const TrajectoryMetrics& m, const TrajectoryMetricsOptions& options, const ScoredFiles& files);

// A header line and one row: estimate,ground_truth,alignment,max_dt_s,estimate_poses,associated_poses,
// dropped_poses,path_length_m,ATE_t_m,ATE_r_deg,ATE_z_m,RTE_t_m,RTE_r_deg,drift_pct,rte_pairs.
std::string metricsCsv(const TrajectoryMetrics& m, const TrajectoryMetricsOptions& options, const ScoredFiles& files);

// t,translation_m,rotation_deg,z_m,alignment (z signed, z_gt - z_est), one row per associated pose.
std::string absoluteErrorsCsv(const TrajectoryMetrics& m);

}  // namespace coral::eval
