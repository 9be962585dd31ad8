#include "eval/absolute_error.hpp"

#include <cmath>

namespace coral::eval {

double rotationAngle(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond u = q.normalized();
  return 2.0 * std::atan2(u.vec().norm(), std::abs(u.w()));
}

AbsoluteErrors absoluteErrors(const std::vector<msg::PoseStamped>& est_aligned,
                              const std::vector<msg::PoseStamped>& gt) {
  AbsoluteErrors a;
  const std::size_t n = est_aligned.size();
  a.t.reserve(n);
  a.translation.reserve(n);
  a.rotation_deg.reserve(n);
  a.z.reserve(n);
  std::vector<double> z_abs;
  z_abs.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const msg::PoseStamped& e = est_aligned[k];
    const msg::PoseStamped& g = gt[k];
    a.t.push_back(e.t);
    a.translation.push_back((g.position - e.position).norm());
    a.rotation_deg.push_back(rotationAngle(e.orientation.normalized() * g.orientation.normalized().conjugate()) *
                             180.0 / M_PI);
    a.z.push_back(g.position.z() - e.position.z());
    z_abs.push_back(std::abs(a.z.back()));
  }
  a.translation_stats = errorStatistics(a.translation);
  a.rotation_stats = errorStatistics(a.rotation_deg);
  a.z_stats = errorStatistics(z_abs);
  return a;
}

}  // namespace coral::eval
