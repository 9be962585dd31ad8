#include "sim/route_follower.hpp"

#include <algorithm>
#include <cmath>

namespace coral::sim {
namespace {

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

RouteFollower::RouteFollower(const Route& route, RouteFollowerOptions options)
    : route_(route),
      options_(options),
      surface_(static_cast<std::size_t>(std::ceil(route.length() / options.map_spacing)) + 2, std::nan("")) {}

// The surface at arc length s, linear between the map's points, probed from above the trunk at trunk_z;
// where a ray hits nothing (past the world's edge) the surface is taken as the trunk's height allows.
double RouteFollower::surface(double s, const TerrainProbe& probe, double trunk_z) {
  const double x = std::clamp(s, 0.0, route_.length()) / options_.map_spacing;
  const std::size_t k = static_cast<std::size_t>(x);
  auto probed = [&](std::size_t i) {
    if (std::isnan(surface_[i])) {
      const Eigen::Vector3d q = route_.toWorld(static_cast<double>(i) * options_.map_spacing, 0.0);
      surface_[i] = probe.height(q.x(), q.y(), trunk_z + kProbeStartAboveTrunk, trunk_z - options_.trunk_height);
    }
    return surface_[i];
  };
  const double w = x - static_cast<double>(k);
  return (1.0 - w) * probed(k) + w * probed(k + 1);
}

GaitCommand RouteFollower::command(double t, double dt, const Eigen::Vector3d& p, double yaw, const TerrainProbe& probe) {
  const RouteProjection projection = route_.project(p.head<2>(), s_);
  s_ = std::max(s_, projection.s);  // progress never runs backwards (a loop's start is also its end)
  lateral_ = projection.lateral;
  const RoutePoint here = route_.at(s_);
  heading_error_ = wrapAngle(here.heading - yaw);

  // Surface under the hips: the mean centre-line height over each pair of hips' stance region, front and
  // hind; the trunk's height and pitch follow the line through them, so the legs reach the treads they
  // will stand on (a fit around the trunk's centre lags at the top and the bottom of a flight).
  auto meanHeight = [&](double centre) {
    constexpr int kSamples = 9;
    double sum = 0.0;
    for (int k = 0; k < kSamples; ++k)
      sum += surface(centre + options_.stance_window * (2.0 * k / (kSamples - 1) - 1.0), probe, p.z());
    return sum / kSamples;
  };
  const double front = meanHeight(s_ + options_.hip_distance), hind = meanHeight(s_ - options_.hip_distance);
  const double slope = (front - hind) / (2.0 * options_.hip_distance);
  const double mean = 0.5 * (front + hind);
  const double blend = initialised_ ? std::min(1.0, dt / options_.smoothing_time) : 1.0;
  height_ += (mean - height_) * blend;
  slope_ += (slope - slope_) * blend;
  initialised_ = true;

  // Speed: ramp up after the start delay, ramp down to stop at the end.
  const double remaining = route_.length() - s_;
  const double ramp_up = options_.acceleration * std::max(0.0, t - options_.start_delay);
  const double ramp_down = std::sqrt(2.0 * options_.acceleration * std::max(0.0, remaining - options_.stop_tolerance));
  speed_ = std::min({here.speed, ramp_up, ramp_down});
  if (remaining <= options_.stop_tolerance) finished_ = true;
  if (finished_) speed_ = 0.0;

  // Pure pursuit: head for a point on the centre line ahead, which pulls the trunk back onto the line.
  const Eigen::Vector3d target = route_.toWorld(s_ + options_.lookahead, 0.0);
  Eigen::Vector2d direction = target.head<2>() - p.head<2>();
  direction = direction.norm() > 1e-6 ? direction.normalized() : Eigen::Vector2d(std::cos(here.heading), std::sin(here.heading));
  const double ahead = std::min(0.2, remaining);
  const double curvature = wrapAngle(route_.at(s_ + ahead).heading - route_.at(s_ - 0.2).heading) / (ahead + 0.2);

  GaitCommand c;
  c.walk = t >= options_.start_delay && !finished_;
  c.velocity = speed_ * direction;
  c.yaw = here.heading;
  c.yaw = yaw + wrapAngle(c.yaw - yaw);  // nearest equivalent angle: no spin through 2 pi
  c.yaw_rate = speed_ * curvature;
  const double stair_slope = std::tan(29.0 * M_PI / 180.0);
  c.height = height_ + options_.trunk_height + options_.slope_raise * std::min(1.0, std::abs(slope_) / stair_slope);
  c.climb_rate = speed_ * slope_;
  c.pitch = -std::atan(slope_);  // nose up (negative pitch about y) when the surface rises ahead
  return c;
}

}  // namespace coral::sim
