#include "messages/tum_writer.hpp"

#include <cmath>
#include <fstream>

#include "messages/csv.hpp"
#include "messages/dataset.hpp"

namespace coral::msg {

void writeTum(const std::string& path, const std::vector<PoseStamped>& poses) {
  std::string text = "# t tx ty tz qx qy qz qw\n";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const PoseStamped& p = poses[i];
    const Eigen::Vector4d q = p.orientation.coeffs();  // x, y, z, w: the TUM order
    const int line = static_cast<int>(i) + 2;          // the line this pose would take
    if (!std::isfinite(p.t) || !p.position.allFinite() || !q.allFinite())
      throw DatasetError(path, line, "", "refusing to write a non-finite pose (t " + std::to_string(p.t) + ")");
    if (i > 0 && !(p.t > poses[i - 1].t)) throw DatasetError(path, line, "t", "time does not increase");
    if (std::abs(q.norm() - 1.0) > 1e-3) throw DatasetError(path, line, "qw", "not a unit quaternion");
    appendNumber(text, p.t);
    for (int k = 0; k < 3; ++k) text += ' ', appendNumber(text, p.position(k));
    for (int k = 0; k < 4; ++k) text += ' ', appendNumber(text, q(k));
    text += '\n';
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw DatasetError(path, 0, "", "cannot open for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw DatasetError(path, 0, "", "write failed");
}

}  // namespace coral::msg
