// Ground multipath of a radar frame (sensors/radar_multipath.hpp): mirror images of the direct hits
// below the floor, appended to the frame's returns before the resolution cells.
#include "sensors/radar_multipath.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sensors/radar.hpp"
#include "sensors/radar_math.hpp"
#include "sim/geom_groups.hpp"

namespace coral::sensors {

using radar_math::wrapBin;

double twoWayReflection(const GroundReflection& floor, double grazing, double wavelength) {
  const double s = std::sin(grazing), c = std::cos(grazing);
  const std::complex<double> eps = floor.permittivity;
  const std::complex<double> root = std::sqrt(eps - c * c);
  const double gh = std::norm((s - root) / (s + root));              // |Gamma_h|^2
  const double gv = std::norm((eps * s - root) / (eps * s + root));  // |Gamma_v|^2
  const double k = 2.0 * std::numbers::pi * floor.roughness * s / wavelength;
  const double rough = std::exp(-2.0 * k * k);  // Ament, on the amplitude
  const double r4 = rough * rough * rough * rough;
  return 0.5 * (gh * gh + gv * gv) * r4;
}

// Height of the terrain straight below p_W (world z), or NaN if there is none within max_range.
double Radar::groundHeightBelow(const mjData* d, const Eigen::Vector3d& p_W) const {
  const mjtNum pnt[3] = {p_W.x(), p_W.y(), p_W.z()};
  const mjtNum vec[3] = {0.0, 0.0, -1.0};
  double best = std::numeric_limits<double>::infinity();
  for (const int g : terrain_geoms_) {
    Eigen::Vector3d lo, hi;
    worldBox(d, g, lo, hi);
    if (m_->geom_type[g] != mjGEOM_PLANE &&
        (p_W.x() < lo.x() || p_W.x() > hi.x() || p_W.y() < lo.y() || p_W.y() > hi.y() || lo.z() > p_W.z()))
      continue;
    const double x = intersect(d, g, pnt, vec);
    if (x >= 0.0 && x < best) best = x;
  }
  if (!(best <= options_.max_range)) return std::numeric_limits<double>::quiet_NaN();
  return p_W.z() - best;
}

void Radar::addGroundImages(const mjData* d, const Eigen::Isometry3d& T_WR, const Eigen::Vector3d& v_W,
                            double t) {
  const RadarOptions& o = options_;
  const Eigen::Vector3d p = T_WR.translation();
  const Eigen::Matrix3d R_RW = T_WR.linear().transpose();
  const double floor_z = groundHeightBelow(d, p);
  if (!(p.z() - floor_z > 0.0)) return;
  const double min_power = std::pow(10.0, 0.1 * o.multipath_min_snr_db);
  const double lambda = o.link_budget.wavelength();
  const double half_channels = 0.5 * o.azimuth_channels;
  for (int k = 0; k < ray_hits_; ++k) {
    const Return direct = hits_[static_cast<std::size_t>(k)];
    if (m_->geom_group[direct.geom] == sim::kTerrainGroup) continue;
    const RadarRay& ray = rays_[static_cast<std::size_t>(direct.ray)];
    const Eigen::Vector3d target = p + ray.distance * ray.dir_W;
    if (!(target.z() > floor_z)) continue;
    const Eigen::Vector3d image(target.x(), target.y(), 2.0 * floor_z - target.z());
    const double length = (image - p).norm();  // the bounced path, one way
    if (length > o.max_range) continue;
    const Eigen::Vector3d u_in = (image - p) / length;            // radar -> specular point
    const Eigen::Vector3d u_out(u_in.x(), u_in.y(), -u_in.z());   // specular point -> target
    const Eigen::Vector3d u_R = R_RW * u_in;
    const double az = std::atan2(u_R.y(), u_R.x()), el = std::asin(std::clamp(u_R.z(), -1.0, 1.0));
    if (std::abs(az) > o.azimuth_fov || std::abs(el) > o.elevation_fov) continue;
    const double grazing = std::asin(std::clamp(-u_in.z(), -1.0, 1.0));
    const double a = az / o.azimuth_fov, e = el / o.elevation_fov;
    const double cos_inc = std::max(1e-6, std::abs(direct.normal_W.dot(u_out)));
    const double unreflected = meanPower(direct.geom, length, cos_inc, std::exp(taper_ * (a * a + e * e)));
    if (!(unreflected >= min_power)) continue;  // |Gamma| <= 1: cannot reach it
    const double power = unreflected * twoWayReflection(o.ground, grazing, lambda);
    if (!(power >= min_power)) continue;
    // The mirror holds only if the floor is there: a cast towards the specular point must meet terrain
    // at the floor height (so nothing beyond the floor's lowest accepted height needs testing).
    const double limit = (p.z() - floor_z + o.multipath_floor_tolerance) / -u_in.z() + 1e-9;
    double distance = std::numeric_limits<double>::infinity();
    const int geom = o.broad_phase ? nearestInCell(d, p, u_in, static_cast<std::size_t>(rowOf(el)) * cols_ +
                                                                  columnOf(az), distance, limit)
                                   : nearestOfAll(d, p, u_in, distance);
    if (geom < 0 || m_->geom_group[geom] != sim::kTerrainGroup) continue;
    if (std::abs(p.z() + distance * u_in.z() - floor_z) > o.multipath_floor_tolerance) continue;
    Return r = direct;
    r.multipath = true;
    r.range = length;
    r.azimuth = az;
    r.elevation = el;
    r.radial_velocity = targetVelocity(d, direct.geom, target, t).dot(u_out) - v_W.dot(u_in);
    r.mean_power = power;
    r.range_bin = std::lround(length / o.range_resolution);
    r.doppler_bin = wrapBin(std::lround(r.radial_velocity / o.velocity_resolution), o.doppler_bins);
    r.azimuth_cell = std::lround(std::sin(az) * half_channels);
    hits_.push_back(r);
  }
}

}  // namespace coral::sensors
