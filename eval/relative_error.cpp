#include "eval/relative_error.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "eval/absolute_error.hpp"

namespace coral::eval {
namespace {

Eigen::Isometry3d toIsometry(const msg::PoseStamped& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = p.orientation.normalized().toRotationMatrix();
  T.translation() = p.position;
  return T;
}

void append(std::vector<double>& to, const std::vector<double>& from) { to.insert(to.end(), from.begin(), from.end()); }

}  // namespace

RelativeErrors relativeErrors(const std::vector<msg::PoseStamped>& est, const std::vector<msg::PoseStamped>& gt,
                              double path_length, double scale, const RelativeErrorOptions& options) {
  const std::size_t n = gt.size();
  std::vector<double> d(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) d[k] = d[k - 1] + (gt[k].position - gt[k - 1].position).norm();

  RelativeErrors out;
  std::vector<double> pooled_t, pooled_pct, pooled_r;
  for (double fraction : options.length_fractions) {
    RelativeErrorsAtLength r;
    r.fraction = fraction;
    r.length = std::trunc(fraction * path_length * 100.0) / 100.0;  // the toolbox truncates to 2 decimals
    const double L = r.length;
    const double tolerance = options.max_length_mismatch * L;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < n && L > 0.0; ++i) {
      const double target = d[i] + L;
      // d is non-decreasing: the closest d_j is the first at or above the target or the last below it
      // (taken at its first occurrence, as the toolbox's forward scan keeps the first of equal errors).
      const std::size_t above = static_cast<std::size_t>(std::lower_bound(d.begin(), d.end(), target) - d.begin());
      std::size_t best = n;
      double best_error = tolerance;
      if (above > i) {
        const double below_d = d[above - 1];
        const std::size_t below =
            std::max(i, static_cast<std::size_t>(std::lower_bound(d.begin(), d.end(), below_d) - d.begin()));
        if (std::abs(below_d - target) < best_error) {
          best = below;
          best_error = std::abs(below_d - target);
        }
      }
      if (above < n && std::abs(d[above] - target) < best_error) best = above;
      if (best < n) pairs.emplace_back(i, best);
    }
    if (pairs.size() >= 2) {
      for (const auto& [i, j] : pairs) {
        const Eigen::Isometry3d gt_ij = toIsometry(gt[i]).inverse() * toIsometry(gt[j]);
        Eigen::Isometry3d est_ij = toIsometry(est[i]).inverse() * toIsometry(est[j]);
        est_ij.translation() *= scale;
        const Eigen::Isometry3d E = gt_ij.inverse() * est_ij;
        const double e_t = E.translation().norm();
        r.translation.push_back(e_t);
        r.translation_pct.push_back(100.0 * e_t / L);
        r.rotation_deg.push_back(rotationAngle(Eigen::Quaterniond(E.linear())) * 180.0 / M_PI);
      }
    }
    r.translation_stats = errorStatistics(r.translation);
    r.translation_pct_stats = errorStatistics(r.translation_pct);
    r.rotation_stats = errorStatistics(r.rotation_deg);
    append(pooled_t, r.translation);
    append(pooled_pct, r.translation_pct);
    append(pooled_r, r.rotation_deg);
    out.lengths.push_back(std::move(r));
  }
  out.translation_stats = errorStatistics(pooled_t);
  out.translation_pct_stats = errorStatistics(pooled_pct);
  out.rotation_stats = errorStatistics(pooled_r);
  return out;
}

}  // namespace coral::eval
