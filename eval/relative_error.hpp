#pragma once
// Relative trajectory error (RTE) over sub-trajectories, after the rpg trajectory evaluation toolbox
// (Zhang and Scaramuzza, IROS 2018, Sec. IV-B):
//   - d_k: the ground-truth distance travelled from the first associated pose to pose k, summed over the
//     associated ground-truth positions;
//   - sub-trajectory lengths L = fraction * (the ground truth's path length), truncated to centimetres as
//     the toolbox does, for fractions 10, 20, 30, 40, 50 %;
//   - for every pose i, the pose j >= i whose d_j is closest to d_i + L (the first such on ties), kept
//     only if |d_j - (d_i + L)| < 0.2 L; a length with fewer than two pairs gives no errors (toolbox);
//   - error E = (T_gt,i^-1 T_gt,j)^-1 (T_est,i^-1 T_est,j), on the unaligned estimate (relative motion
//     does not depend on a rigid alignment; a sim3 alignment's scale multiplies the estimate's relative
//     translation, as the toolbox does); translation ||t_E|| (m) and 100 ||t_E|| / L (%), rotation the
//     angle of R_E (deg).
// Reported per length and pooled over all lengths: RTE_t and RTE_r are the RMSE of the pooled
// translation (m) and rotation (deg) errors, drift the mean of the pooled translation errors in % of L.
#include <vector>

#include "eval/error_statistics.hpp"
#include "messages/messages.hpp"

namespace coral::eval {

struct RelativeErrorOptions {
  // Fractions of the ground truth's path length (the toolbox's default_boxplot_perc).
  std::vector<double> length_fractions = {0.1, 0.2, 0.3, 0.4, 0.5};
  double max_length_mismatch = 0.2;  // accept |d_j - (d_i + L)| < this * L (the toolbox's 0.2 L)
};

struct RelativeErrorsAtLength {
  double fraction = 0.0;  // of the path length
  double length = 0.0;    // L, m
  std::vector<double> translation;      // m, one per pair (i, j)
  std::vector<double> translation_pct;  // % of L
  std::vector<double> rotation_deg;     // deg
  ErrorStatistics translation_stats, translation_pct_stats, rotation_stats;
};

struct RelativeErrors {
  std::vector<RelativeErrorsAtLength> lengths;
  ErrorStatistics translation_stats;      // pooled over all lengths; .rmse is RTE_t (m)
  ErrorStatistics translation_pct_stats;  // pooled; .mean is the drift (% of L)
  ErrorStatistics rotation_stats;         // pooled; .rmse is RTE_r (deg)
};

// est[k] and gt[k] are associated poses; path_length (m, > 0) is the ground truth's over the same span;
// scale multiplies the estimate's relative translations (1 but for sim3).
RelativeErrors relativeErrors(const std::vector<msg::PoseStamped>& est, const std::vector<msg::PoseStamped>& gt,
                              double path_length, double scale = 1.0, const RelativeErrorOptions& options = {});

}  // namespace coral::eval
