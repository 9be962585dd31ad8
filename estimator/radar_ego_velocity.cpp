#include "estimator/radar_ego_velocity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace coral::estimator {

namespace {
constexpr int kLocalOptimisationRounds = 5;  // the set rarely grows more than twice

// MSAC scoring (Torr and Zisserman 2000): a point costs its squared residual, capped at the threshold's
// square, and the model of least total cost wins. Plain RANSAC's inlier count cannot tell the true model
// from a wrong one that a few zero-Doppler clutter points happen to fit when the static points span a narrow
// azimuth (seen on recorded scans: 16 against 15 inliers); the residuals can. Hypotheses are scored by cost
// alone; only the winner's inliers are collected (no allocation per hypothesis).
double msacCost(double residual, double threshold) { return std::min(residual * residual, threshold * threshold); }
}  // namespace

EgoVelocity toBody(const EgoVelocity& radar, const Eigen::Matrix3d& R_BR, const Eigen::Vector3d& t_BR,
                   const Eigen::Vector3d& omega_B) {
  EgoVelocity body = radar;
  body.velocity = R_BR * radar.velocity - omega_B.cross(t_BR);
  body.covariance = R_BR * radar.covariance * R_BR.transpose();
  return body;
}

RadarEgoVelocity::RadarEgoVelocity(RadarEgoVelocityOptions options, std::uint64_t seed)
    : options_(options), state_(seed) {}

// splitmix64: a deterministic stream for the minimal sets (the same scan gives the same estimate).
std::size_t RadarEgoVelocity::draw(std::size_t n) {
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return static_cast<std::size_t>((z ^ (z >> 31)) % n);
}

// RANSAC iterations to draw one all-inlier set of `sample_size` with the success probability.
int RadarEgoVelocity::iterations(int sample_size) const {
  const double good = std::pow(1.0 - options_.outlier_probability, sample_size);
  return static_cast<int>(std::ceil(std::log(1.0 - options_.success_probability) / std::log(1.0 - good)));
}

// H^T H of the model d_i = -u_i . v over the points `use` (H's rows are -u_i: the signs cancel), or no
// matrix when there are too few points or the geometry is ill-conditioned: cond(H^T H) = cond(H)^2 is the
// noise gain of the normal equations (reve tests H^T H, not H).
std::optional<Eigen::Matrix3d> RadarEgoVelocity::normalMatrix(const std::vector<Point>& points,
                                                              const std::vector<int>& use, std::string& reason) const {
  const int n = static_cast<int>(use.size());
  if (n < std::max(options_.min_inliers, 4)) {
    reason = "too few inliers (" + std::to_string(n) + ")";
    return std::nullopt;
  }
  Eigen::Matrix3d hth = Eigen::Matrix3d::Zero();
  for (const int k : use) hth.noalias() += points[k].u * points[k].u.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(hth, Eigen::EigenvaluesOnly);
  const double smallest = eigen.eigenvalues()(0), largest = eigen.eigenvalues()(2);
  if (!(smallest > 0.0) || !(largest < options_.max_condition_number * smallest)) {
    const double cond = smallest > 0.0 ? largest / smallest : INFINITY;
    reason = "ill-conditioned geometry (cond(H^T H) " + std::to_string(cond) + ")";
    return std::nullopt;
  }
  return hth;
}

// The residual variance's floor: uniform quantisation over one Doppler bin.
double RadarEgoVelocity::quantisationVariance() const {
  return options_.doppler_resolution * options_.doppler_resolution / 12.0;
}

// Least squares of d_i = -u_i . v on the points `use` through the normal equations (reve's Cholesky path);
// covariance s^2 (H^T H)^-1 with s^2 the residual variance, at least the Doppler quantisation's.
std::optional<EgoVelocity> RadarEgoVelocity::leastSquares(const std::vector<Point>& points, const std::vector<int>& use,
                                                          std::string& reason) const {
  const auto hth = normalMatrix(points, use, reason);
  if (!hth) return std::nullopt;
  Eigen::Vector3d htd = Eigen::Vector3d::Zero();
  for (const int k : use) htd -= points[k].u * points[k].doppler;
  EgoVelocity e;
  e.velocity = hth->ldlt().solve(htd);
  double sum_sq = 0.0;
  for (const int k : use) sum_sq += std::pow(points[k].residual(e.velocity), 2);
  const int n = static_cast<int>(use.size());
  e.covariance = std::max(sum_sq / (n - 3), quantisationVariance()) * hth->inverse();
  for (const int i : use) e.inliers.push_back(points[i].index);
  return e;
}

// reve's result test: a fit is kept only if its stated sigma (before the offset) is under max_sigma on every
// axis. Ours: and only if its consensus (the decoupled RANSAC's: the xy stage's) holds at least the share the
// iteration count assumes, 1 - outlier_probability of the gated points; a smaller one contradicts that
// assumption (on the recorded stairs, 4-of-8 fits were off by up to 6.8 m/s with stated sigmas under 0.1).
// The kept fit's covariance gets reve's sigma offset.
std::optional<EgoVelocity> RadarEgoVelocity::accepted(std::optional<EgoVelocity> fit, std::size_t consensus,
                                                      std::size_t points, std::string& reason) const {
  if (!fit) return fit;
  if (static_cast<double>(consensus) < (1.0 - options_.outlier_probability) * static_cast<double>(points)) {
    reason = "no majority (" + std::to_string(consensus) + " of " + std::to_string(points) + " points)";
    return std::nullopt;
  }
  const Eigen::Vector3d sigma = fit->covariance.diagonal().cwiseSqrt();
  if ((sigma.array() < options_.max_sigma.array()).all()) {
    fit->covariance.diagonal() += options_.sigma_offset.cwiseAbs2();
    return fit;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "uncertain fit (sigma %.3f %.3f %.3f m/s)", sigma.x(), sigma.y(), sigma.z());
  reason = buf;
  return std::nullopt;
}

std::vector<RadarEgoVelocity::Point> RadarEgoVelocity::gate(const msg::RadarScan& scan) const {
  std::vector<Point> points;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    const msg::RadarPoint& p = scan.points[i];
    const double r = p.position.norm();
    if (!(r > options_.min_range && r < options_.max_range) || !std::isfinite(p.doppler)) continue;
    if (!(std::abs(std::atan2(p.position.y(), p.position.x())) < options_.max_azimuth)) continue;
    if (!(std::abs(std::asin(p.position.z() / r)) < options_.max_elevation)) continue;
    if (!(p.intensity > options_.min_intensity)) continue;
    points.push_back({p.position / r, p.position, p.doppler, static_cast<int>(i)});
  }
  return points;
}

// reve's standstill rule: more than standstill_share of the points have |Doppler| under the threshold (reve
// takes the element at index floor(share n) of the sorted |Doppler|s, which is the same test).
bool RadarEgoVelocity::standstill(const std::vector<Point>& points) const {
  const auto below = std::count_if(points.begin(), points.end(), [&](const Point& p) {
    return std::abs(p.doppler) < options_.zero_velocity_threshold;
  });
  return below > static_cast<long>(options_.standstill_share * static_cast<double>(points.size()));
}

// v = 0, with the covariance of the still points' Dopplers about zero (their mean square, at least the
// quantisation's) through their geometry: what they say about each axis, never exactly zero.
EgoVelocityResult RadarEgoVelocity::still(const std::vector<Point>& points) const {
  std::vector<int> still;
  double sum_sq = 0.0;
  for (int k = 0; k < static_cast<int>(points.size()); ++k)
    if (std::abs(points[k].doppler) < options_.zero_velocity_threshold)
      still.push_back(k), sum_sq += points[k].doppler * points[k].doppler;
  EgoVelocityResult result;
  const auto hth = normalMatrix(points, still, result.reason);
  if (!hth) return result;
  EgoVelocity e;
  e.covariance = std::max(sum_sq / static_cast<double>(still.size()), quantisationVariance()) * hth->inverse();
  for (const int k : still) e.inliers.push_back(points[k].index);
  e.zero_velocity = true;
  result.estimate = e;
  return result;
}

EgoVelocityResult RadarEgoVelocity::estimate(const msg::RadarScan& scan) {
  const std::vector<Point> points = gate(scan);
  if (static_cast<int>(points.size()) < options_.min_points) {
    EgoVelocityResult result;
    result.reason = "too few points after gating (" + std::to_string(points.size()) + ")";
    return result;
  }
  if (standstill(points)) return still(points);
  return options_.ransac == EgoVelocityRansac::Single ? single(points) : decoupled(points);
}

// The points whose 3-D model residual at v is under the inlier threshold.
std::vector<int> RadarEgoVelocity::inliersOf(const std::vector<Point>& points, const Eigen::Vector3d& v) const {
  std::vector<int> inliers;
  for (int k = 0; k < static_cast<int>(points.size()) && v.allFinite(); ++k)
    if (std::abs(points[k].residual(v)) < options_.inlier_threshold) inliers.push_back(k);
  return inliers;
}

// Refit the 3-D model on the set and recount its inliers over all points, until the set stops growing; the
// last fit is the one on the set returned.
RadarEgoVelocity::Consensus RadarEgoVelocity::grownConsensus(const std::vector<Point>& points,
                                                             std::vector<int> set) const {
  Consensus c;
  for (int round = 0;; ++round) {
    c.fit = leastSquares(points, set, c.reason);
    if (!c.fit || round == kLocalOptimisationRounds) break;
    std::vector<int> inliers = inliersOf(points, c.fit->velocity);
    if (inliers.size() <= set.size()) break;
    set = std::move(inliers);
  }
  c.set = std::move(set);
  return c;
}

EgoVelocityResult RadarEgoVelocity::single(const std::vector<Point>& points) {
  const std::size_t n = points.size();
  Eigen::Vector3d best_v = Eigen::Vector3d::Constant(NAN);
  double best_cost = INFINITY;
  for (int it = 0; it < iterations(3); ++it) {
    const std::size_t a = draw(n), b = draw(n), c = draw(n);
    if (a == b || b == c || a == c) continue;
    Eigen::Matrix3d h;
    h << -points[a].u.transpose(), -points[b].u.transpose(), -points[c].u.transpose();
    if (std::abs(h.determinant()) < 1e-6) continue;  // degenerate minimal set
    const Eigen::Vector3d v = h.inverse() * Eigen::Vector3d(points[a].doppler, points[b].doppler, points[c].doppler);
    double cost = 0.0;
    for (const Point& q : points) cost += msacCost(q.residual(v), options_.inlier_threshold);
    if (cost < best_cost) best_v = v, best_cost = cost;
  }
  // Local optimisation (Chum et al. 2003, LO-RANSAC): a minimal set's model is noisy, more so when the
  // static points span a narrow azimuth.
  Consensus best = grownConsensus(points, inliersOf(points, best_v));
  EgoVelocityResult result;
  result.reason = std::move(best.reason);
  result.estimate = accepted(std::move(best.fit), best.set.size(), points.size(), result.reason);
  return result;
}

EgoVelocityResult RadarEgoVelocity::decoupled(const std::vector<Point>& points) {
  const std::size_t n = points.size();
  EgoVelocityResult result;
  // 1. xy plane: w_i = d_i r_i / r_xy,i = -(cos a_i v_x + sin a_i v_y); residuals scaled back to Doppler.
  std::vector<double> w(n), ca(n), sa(n), scale(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double rxy = points[k].p.head<2>().norm(), r = points[k].p.norm();
    ca[k] = points[k].p.x() / rxy, sa[k] = points[k].p.y() / rxy;
    w[k] = points[k].doppler * r / rxy;
    scale[k] = rxy / r;
  }
  auto planar = [&](const Eigen::Vector2d& v, std::size_t k) {
    return std::abs(w[k] + ca[k] * v.x() + sa[k] * v.y()) * scale[k];
  };
  Eigen::Vector2d best_v = Eigen::Vector2d::Constant(NAN);
  double best_cost = INFINITY;
  for (int it = 0; it < iterations(2); ++it) {
    const std::size_t a = draw(n), b = draw(n);
    Eigen::Matrix2d h;
    h << -ca[a], -sa[a], -ca[b], -sa[b];
    if (a == b || std::abs(h.determinant()) < 1e-3) continue;
    const Eigen::Vector2d v = h.inverse() * Eigen::Vector2d(w[a], w[b]);
    double cost = 0.0;
    for (std::size_t k = 0; k < n; ++k) cost += msacCost(planar(v, k), options_.inlier_threshold);
    if (cost < best_cost) best_v = v, best_cost = cost;
  }
  std::vector<int> best;
  for (std::size_t k = 0; k < n && best_v.allFinite(); ++k)
    if (planar(best_v, k) < options_.inlier_threshold) best.push_back(static_cast<int>(k));
  if (static_cast<int>(best.size()) < options_.min_inliers) {
    result.reason = "no consensus in the xy plane (" + std::to_string(best.size()) + " inliers)";
    return result;
  }
  // The plane fit on the inliers, with the same local optimisation as the single RANSAC.
  auto fitPlane = [&](const std::vector<int>& use) {
    Eigen::MatrixXd h(use.size(), 2);
    Eigen::VectorXd b(use.size());
    for (std::size_t k = 0; k < use.size(); ++k) {
      h.row(k) << -ca[use[k]], -sa[use[k]];
      b(k) = w[use[k]];
    }
    return Eigen::Vector2d(h.colPivHouseholderQr().solve(b));
  };
  Eigen::Vector2d vxy = fitPlane(best);
  for (int round = 0; round < kLocalOptimisationRounds; ++round) {
    std::vector<int> inliers;
    for (std::size_t k = 0; k < n; ++k)
      if (planar(vxy, k) < options_.inlier_threshold) inliers.push_back(static_cast<int>(k));
    if (inliers.size() <= best.size()) break;
    best = std::move(inliers);
    vxy = fitPlane(best);
  }

  // 2. z with (v_x, v_y) held: every inlier proposes v_z; keep the proposal most points agree with.
  Eigen::Vector3d kept_v = Eigen::Vector3d::Constant(NAN);
  double kept_cost = INFINITY;
  for (const int k : best) {
    const Point& q = points[k];
    if (std::abs(q.p.z()) < 1e-3 * q.p.norm()) continue;  // on the horizon: says nothing about v_z
    const double vz = -(q.doppler * q.p.norm() + q.p.x() * vxy.x() + q.p.y() * vxy.y()) / q.p.z();
    const Eigen::Vector3d v(vxy.x(), vxy.y(), vz);
    double cost = 0.0;
    for (const int j : best) cost += msacCost(points[j].residual(v), options_.elevation_inlier_threshold);
    if (cost < kept_cost) kept_v = v, kept_cost = cost;
  }
  std::vector<int> kept;
  for (const int j : best)
    if (kept_v.allFinite() && std::abs(points[j].residual(kept_v)) < options_.elevation_inlier_threshold)
      kept.push_back(j);
  // 3. Least squares of the 3-D model on what remains.
  std::optional<EgoVelocity> fit = leastSquares(points, kept, result.reason);
  // The xy stage's model leaves v_z out, so a point at elevation e carries tan(e) v_z there. When the radar
  // moves vertically (on the robot: the trunk pitching carries it, 0.56 m ahead of the body origin, at up
  // to 0.6 m/s on the stairs), the stage-1 consensus can split by elevation band, and the 3-D fit on one
  // band errs along its weak v_x / v_z direction with residuals that do not show it (stairs, seed 21,
  // t = 12.65 s: 0.67 m/s off in v_z at a stated 0.115). The same points refitted by the full 3-D model from
  // this estimate (the single RANSAC's local optimisation) sample that model error, or the pull of the wrong
  // elevations stage 2 removed: which of the two is wrong the scan cannot say. Their difference joins the
  // covariance after the max_sigma test, as reve's offset does (that test judges the data's spread); the
  // estimate stays the paper's.
  Eigen::Vector3d model_error = Eigen::Vector3d::Zero();
  if (fit) {
    if (const auto full = grownConsensus(points, inliersOf(points, fit->velocity)).fit)
      model_error = full->velocity - fit->velocity;
  }
  result.estimate = accepted(std::move(fit), best.size(), points.size(), result.reason);
  if (result.estimate) result.estimate->covariance += model_error * model_error.transpose();
  return result;
}

}  // namespace coral::estimator
