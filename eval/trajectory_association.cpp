#include "eval/trajectory_association.hpp"

#include <algorithm>
#include <cmath>

namespace coral::eval {

AssociatedTrajectory associate(const std::vector<msg::PoseStamped>& est, const std::vector<msg::PoseStamped>& gt,
                               const AssociationOptions& options) {
  AssociatedTrajectory out;
  out.est.reserve(est.size());
  out.gt.reserve(est.size());
  out.gt_index.reserve(est.size());
  for (const msg::PoseStamped& e : est) {
    // The closest stamp is the first one at or after t_est, or the one before it.
    const auto after = std::lower_bound(gt.begin(), gt.end(), e.t,
                                        [](const msg::PoseStamped& g, double t) { return g.t < t; });
    auto best = gt.end();
    if (after != gt.end()) best = after;
    if (after != gt.begin()) {
      const auto before = std::prev(after);
      if (best == gt.end() || e.t - before->t <= best->t - e.t) best = before;
    }
    if (best == gt.end() || !(std::abs(e.t - best->t) < options.max_dt)) {
      ++out.dropped;
      continue;
    }
    out.est.push_back(e);
    out.gt.push_back(*best);
    out.gt_index.push_back(static_cast<std::size_t>(best - gt.begin()));
  }
  return out;
}

}  // namespace coral::eval
