#include "sim/foothold_spot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace coral::sim {

FootholdSpot clearFootholdSpot(const TerrainProbe& probe, const Eigen::Vector2d& xy, const Eigen::Vector2d& along,
                               double from_z, double prefer, const FootholdMargins& margins,
                               const std::optional<LegOverFoothold>& leg) {
  constexpr double kSpacing = 0.01;        // m between terrain samples
  constexpr double kJump = 0.75 * kSpacing; // m between neighbouring samples: steeper than 37 deg, an edge
  constexpr int kHalf = 34;                // samples each side: the window covers shifts and margins
  constexpr int kMaxShift = 17;            // samples: a foothold moves at most half a 0.34 m tread
  constexpr int kShankBack = kMaxShift + 34;  // samples behind for a shank: the knee is within 0.34 m of the foot
  const int back = leg ? kShankBack : 0;   // samples behind the window (for the shank), h[-back .. 0)
  std::array<double, kShankBack + 2 * kHalf + 1> samples{};
  for (int k = -kHalf - back; k <= kHalf; ++k) {
    const Eigen::Vector2d p = xy + along * (k * kSpacing);
    samples[k + back + kHalf] = probe.height(p.x(), p.y(), from_z, 0.0);
  }
  const double* h = samples.data() + back;  // h[k + kHalf]: the sample k spacings along from xy
  // Edges between samples k-1 and k: +1 a rise toward +along, -1 a drop, 0 none.
  std::array<int, 2 * kHalf + 1> edge{};
  for (int k = 1; k <= 2 * kHalf; ++k) edge[k] = h[k] - h[k - 1] > kJump ? 1 : h[k] - h[k - 1] < -kJump ? -1 : 0;
  // How well sample c keeps the margins: the least of (distance to an edge / its margin) over the edges
  // near it; >= 1 keeps them all.
  auto keeps = [&](int c) {
    double worst = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= 2 * kHalf; ++k) {
      if (edge[k] == 0) continue;
      const bool ahead = k > c;
      const double distance = (ahead ? k - c - 0.5 : c - k + 0.5) * kSpacing;
      const bool riser = (edge[k] > 0) == ahead;  // the ground rises from the foot toward the edge
      const double margin = !riser ? margins.edge : ahead ? margins.riser_ahead : margins.riser_behind;
      worst = std::min(worst, distance / margin);
    }
    return worst;
  };
  // With the leg: how well sample c lets the shank clear the terrain over the stance (>= 1 clear). Below
  // `floor` the spot is out of the running, and the rest of the stance is not looked at.
  std::array<SagittalPoint, kShankBack + 2 * kHalf + 1> profile;
  for (int k = -kHalf - back; k <= kHalf; ++k) profile[k + kHalf + back] = {k * kSpacing, h[k + kHalf]};
  const std::span<const SagittalPoint> ground(profile.data(), static_cast<std::size_t>(back + 2 * kHalf + 1));
  auto sagittal = [&](const Eigen::Vector3d& p) { return SagittalPoint((p.head<2>() - xy).dot(along), p.z()); };
  const SagittalPoint hip_td = leg ? sagittal(leg->hip_at_touchdown) : SagittalPoint::Zero();
  const SagittalPoint hip_lo = leg ? sagittal(leg->hip_at_lift_off) : SagittalPoint::Zero();
  auto shankKeeps = [&](int c, double floor) {
    if (!leg) return 1.0;
    const SagittalPoint foot((c - kHalf) * kSpacing, h[c] + leg->foot_radius);
    // Clearances of the margin or more all keep it (the search caps keeps at 1): look no further than that.
    double clearance = shankClearance(hip_td, foot, leg->links, ground, margins.shank);
    for (const double w : {0.5, 1.0}) {  // the middle and the end of the stance, the foot rolled on
      if (clearance / margins.shank < floor) break;
      const SagittalPoint hip = hip_td + w * (hip_lo - hip_td);
      const SagittalPoint rolled = rolledFoot(hip_td, hip, foot, leg->foot_radius, leg->links);
      clearance = std::min(clearance, shankClearance(hip, rolled, leg->links, ground, margins.shank));
    }
    return clearance / margins.shank;
  };
  const int preferred = kHalf + std::clamp(static_cast<int>(std::lround(prefer / kSpacing)), -kMaxShift, kMaxShift);
  // Each candidate's edge keep, and its distance from the preferred spot. A spot ahead of and higher than the
  // preferred one counts its rise as distance too: a foot set on a tread above and ahead of the one under its
  // hip folds the leg, and the knee drops behind the tread's nose with the shank across it.
  constexpr int kCandidates = 2 * kMaxShift + 1;  // candidate i is the shift (i - kMaxShift) spacings
  std::array<double, kCandidates> edge_keep{}, distance{};
  for (int i = 0; i < kCandidates; ++i) {
    const double shift = (i - kMaxShift) * kSpacing;
    const double rise = shift > prefer ? std::max(0.0, h[kHalf - kMaxShift + i] - h[preferred]) : 0.0;
    distance[i] = std::abs(shift - prefer) + rise + 1e-6 * std::abs(shift);
    edge_keep[i] = std::min(1.0, keeps(kHalf - kMaxShift + i));
  }
  // The clear spot nearest the preferred one, looked for nearest first (the shank's check costs most).
  std::array<int, kCandidates> nearest{};
  for (int i = 0; i < kCandidates; ++i) nearest[i] = i;
  std::sort(nearest.begin(), nearest.end(), [&](int a, int b) {  // of two as near, the one further back
    return distance[a] < distance[b] || (distance[a] == distance[b] && a < b);
  });
  for (const int i : nearest) {
    if (edge_keep[i] >= 1.0 && shankKeeps(kHalf - kMaxShift + i, 1.0) >= 1.0)
      return {(i - kMaxShift) * kSpacing, true};
  }
  // None is clear: the spot that keeps the margins best, the nearest of equals.
  FootholdSpot best{0.0, false};
  double best_distance = std::numeric_limits<double>::infinity(), best_keep = -1.0;
  for (int i = 0; i < kCandidates; ++i) {
    auto wins = [&](double keep) {
      return keep > best_keep + 1e-9 || (keep >= best_keep - 1e-9 && distance[i] < best_distance);
    };
    if (!wins(edge_keep[i])) continue;  // the shank can only lower a spot's keep
    const double keep = std::min(edge_keep[i], shankKeeps(kHalf - kMaxShift + i, best_keep - 1e-9));
    if (wins(keep)) best = {(i - kMaxShift) * kSpacing, false}, best_distance = distance[i], best_keep = keep;
  }
  return best;
}

}  // namespace coral::sim
