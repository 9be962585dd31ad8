// Synthetic FMCW chip radar: set-up, the radar's pose and velocity, and one frame's stages in order
// (sensors/radar.hpp). Each stage lives in the file of its concern: ray casting (radar_raycast.cpp,
// radar_broad_phase.cpp, radar_hfield_cast.cpp), returns, cells and CFAR (radar_detection.cpp), ground
// multipath (radar_multipath.cpp), errors and spurious points (radar_errors.cpp).
#include "sensors/radar.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensors/radar_math.hpp"

namespace coral::sensors {

using radar_math::mat3;
using radar_math::vec3;

void Radar::validate(const RadarOptions& o) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("RadarOptions: ") + what);
  };
  require(o.rate_hz > 0.0, "rate_hz must be > 0");
  require(o.range_resolution > 0.0, "range_resolution must be > 0");
  require(o.min_range >= 0.0 && o.max_range > o.min_range, "need 0 <= min_range < max_range");
  require(o.velocity_resolution > 0.0, "velocity_resolution must be > 0");
  require(o.doppler_bins >= 2 && o.doppler_bins % 2 == 0, "doppler_bins must be even and >= 2");
  require(o.azimuth_channels >= 1, "azimuth_channels must be >= 1");
  require(o.angle_fft_bins >= 2, "angle_fft_bins must be >= 2");
  require(o.azimuth_fov > 0.0 && o.azimuth_fov < 0.5 * std::numbers::pi, "azimuth_fov must be in (0, 90) deg");
  require(o.elevation_fov > 0.0 && o.elevation_fov < 0.5 * std::numbers::pi,
          "elevation_fov must be in (0, 90) deg");
  require(o.ray_azimuth_step > 0.0 && o.ray_elevation_step > 0.0, "ray steps must be > 0");
  require(o.range_exponent >= 0.0 && o.incidence_exponent >= 0.0, "exponents must be >= 0");
  require(o.range_stddev >= 0.0 && o.azimuth_stddev >= 0.0 && o.elevation_stddev >= 0.0 &&
              o.doppler_stddev >= 0.0 && o.clutter_doppler_stddev >= 0.0,
          "standard deviations must be >= 0");
  require(o.elevation_outlier_fraction >= 0.0 && o.elevation_outlier_fraction <= 1.0,
          "elevation_outlier_fraction must be in [0, 1]");
  require(o.elevation_outlier_min_error >= 0.0 && o.elevation_outlier_min_error < o.elevation_fov,
          "elevation_outlier_min_error must be in [0, elevation_fov)");
  require(o.false_alarms_per_frame >= 0.0 && o.clutter_per_frame >= 0.0, "spurious rates must be >= 0");
  require(o.clutter_min_range > 0.0 && o.clutter_max_range >= o.clutter_min_range,
          "need 0 < clutter_min_range <= clutter_max_range");
  require(o.max_points >= 0, "max_points must be >= 0");
  require(o.cfar_range_window >= 1 && o.cfar_range_guard >= 0 && o.cfar_doppler_window >= 1 &&
              o.cfar_doppler_guard >= 0 && o.cfar_doppler_guard + o.cfar_doppler_window < o.doppler_bins / 2,
          "CFAR windows must be >= 1, guards >= 0, and the Doppler window must fit the Doppler axis");
  require(o.elevation_spacing_wavelengths > 0.0 && o.azimuth_row_channels >= 1 && o.elevation_row_channels >= 1,
          "elevation channels: spacing must be > 0 and both rows need >= 1 channel");
  require(o.ground.roughness >= 0.0 && o.multipath_floor_tolerance >= 0.0,
          "multipath: roughness and floor tolerance must be >= 0");
  require(o.link_budget.frequency_hz > 0.0 && o.link_budget.velocity_resolution > 0.0 &&
              o.link_budget.adc_fraction > 0.0 && o.link_budget.receivers >= 1,
          "link budget: frequency, velocity resolution, ADC fraction and receivers must be > 0");
}

Radar::Radar(const mjModel* m, const sim::Actors& actors, RadarOptions options, std::uint64_t seed)
    : m_(m),
      actors_(actors),
      options_(std::move(options)),
      rng_jitter_(seed, "radar/ray_jitter"),
      rng_fluctuation_(seed, "radar/fluctuation"),
      rng_range_(seed, "radar/range"),
      rng_azimuth_(seed, "radar/azimuth"),
      rng_elevation_(seed, "radar/elevation"),
      rng_outlier_(seed, "radar/elevation_outlier"),
      rng_doppler_(seed, "radar/doppler"),
      rng_false_alarm_(seed, "radar/false_alarm"),
      rng_clutter_(seed, "radar/clutter"),
      rng_cell_phase_(seed, "radar/cell_phase"),
      rng_cell_noise_(seed, "radar/cell_noise") {
  const RadarOptions& o = options_;
  if (!m) throw std::invalid_argument("Radar: null model");
  validate(o);
  site_ = mj_name2id(m, mjOBJ_SITE, o.site.c_str());
  if (site_ < 0) throw std::invalid_argument("Radar: the model has no site '" + o.site + "'");
  T_site_R_.linear() = (Eigen::AngleAxisd(o.mount_rpy.z(), Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(o.mount_rpy.y(), Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(o.mount_rpy.x(), Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  T_site_R_.translation() = o.mount_offset;
  Eigen::Isometry3d T_body_site = Eigen::Isometry3d::Identity();
  const mjtNum* q = m->site_quat + 4 * site_;
  T_body_site.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  T_body_site.translation() = vec3(m->site_pos + 3 * site_);
  T_body_R_ = T_body_site * T_site_R_;

  cols_ = std::max(1, static_cast<int>(std::ceil(2.0 * o.azimuth_fov / o.ray_azimuth_step - 1e-9)));
  rows_ = std::max(1, static_cast<int>(std::ceil(2.0 * o.elevation_fov / o.ray_elevation_step - 1e-9)));
  col_step_ = 2.0 * o.azimuth_fov / cols_;
  row_step_ = 2.0 * o.elevation_fov / rows_;
  taper_ = -o.antenna_edge_loss_db * 0.1 * std::log(10.0);

  buildGeomTables(actors);
  buildMeshPlanes();
  buildHfieldMaxima();
  range_bins_ = static_cast<int>(std::lround(o.max_range / o.range_resolution)) + 1;
  rays_.resize(static_cast<std::size_t>(rows_) * cols_);
  for (auto* v : {&col_az_, &col_cos_, &col_sin_, &col_gain_}) v->resize(cols_);
  ray_el_.resize(static_cast<std::size_t>(rows_) * cols_);
  buildSignalLevels();
}

// Per-geom gain of the signal model: the earlier model's (snr_at_1m_db + reflectivity, point-target
// exponents), or the radar equation's for a surface patch of one ray's solid angle (signal_levels).
void Radar::buildSignalLevels() {
  const RadarOptions& o = options_;
  const int ngeom = m_->ngeom;
  gain_.resize(ngeom);
  range_exponent_ = o.range_exponent;
  incidence_exponent_ = o.incidence_exponent;
  if (!o.signal_levels) {
    for (int g = 0; g < ngeom; ++g) gain_[g] = std::pow(10.0, 0.1 * (o.snr_at_1m_db + reflectivity_db_[g]));
    return;
  }
  const RadarLinkBudget& b = o.link_budget;
  range_exponent_ = 2.0;      // beam-filling surface patch: area R^2 dOmega over the R^-4 of the equation
  incidence_exponent_ = 1.0;  // Lambertian cos^2 over the patch's 1 / cos area
  const double patch_db = 10.0 * std::log10(col_step_ * row_step_);
  for (int g = 0; g < ngeom; ++g) {
    double gamma = b.gamma_structure_db;
    switch (surface_[g]) {
      case Surface::Terrain: gamma = b.gamma_terrain_db; break;
      case Surface::Structure: gamma = b.gamma_structure_db; break;
      case Surface::Vehicle: gamma = b.gamma_vehicle_db; break;
      case Surface::Pedestrian: gamma = b.gamma_pedestrian_db; break;
    }
    gain_[g] = std::pow(10.0, 0.1 * (b.snrAt1mDb() + patch_db + gamma));
  }
}

Eigen::Isometry3d Radar::pose(const mjData* d) const {
  Eigen::Isometry3d T_WS = Eigen::Isometry3d::Identity();
  T_WS.linear() = mat3(d->site_xmat + 9 * site_);
  T_WS.translation() = vec3(d->site_xpos + 3 * site_);
  return T_WS * T_site_R_;
}

Eigen::Vector3d Radar::velocity(const mjData* d) const {
  mjtNum res[6];
  mj_objectVelocity(m_, d, mjOBJ_SITE, site_, res, 0);  // [angular; linear] at the site, world frame
  const Eigen::Vector3d w(res[0], res[1], res[2]);
  const Eigen::Vector3d v(res[3], res[4], res[5]);
  const Eigen::Vector3d lever = mat3(d->site_xmat + 9 * site_) * T_site_R_.translation();
  return v + w.cross(lever);
}

Eigen::Vector3d Radar::targetVelocity(const mjData* d, int g, const Eigen::Vector3d& p_W, double t) const {
  const int actor = actor_of_geom_[g];
  if (actor >= 0) return actors_.velocity(static_cast<std::size_t>(actor), t);
  const int body = m_->geom_bodyid[g];
  if (m_->body_weldid[body] == 0) return Eigen::Vector3d::Zero();  // static (or a non-actor mocap body)
  mjtNum res[6];
  mj_objectVelocity(m_, d, mjOBJ_XBODY, body, res, 0);
  const Eigen::Vector3d w(res[0], res[1], res[2]);
  const Eigen::Vector3d v(res[3], res[4], res[5]);
  return v + w.cross(p_W - vec3(d->xpos + 3 * body));
}

msg::RadarScan Radar::scan(const mjData* d, double t, RadarTruth* truth) {
  msg::RadarScan out;
  out.t = t;
  const Eigen::Isometry3d T_WR = pose(d);
  const Eigen::Vector3d p_WR = T_WR.translation();
  const Eigen::Matrix3d R_WR = T_WR.linear();
  const Eigen::Vector3d v_W = velocity(d);

  makeRays(R_WR);  // 1. geometry
  if (options_.broad_phase) {
    castBroadPhase(d, p_WR, R_WR);
  } else {
    castBruteForce(d, p_WR);
  }
  collectReturns(d, p_WR, v_W, t);  // 2-3. Doppler and mean SNR of every hit
  if (options_.multipath) addGroundImages(d, T_WR, v_W, t);
  resolveCells();   // 4. one candidate per (range, Doppler, azimuth) cell, Swerling I
  detect();         // 5. CFAR or bin occupancy
  measure();        // 6. measurement errors
  addSpurious();    // 7. clutter and false alarms
  const int before_cap = static_cast<int>(points_.size());
  capAndOrder();    // 8. the strongest max_points, by range then azimuth

  if (truth) {
    truth->t = t;
    truth->points.clear();
    truth->T_WR = T_WR;
    truth->v_W = v_W;
    truth->v_R = R_WR.transpose() * v_W;
    truth->rays = static_cast<int>(rays_.size());
    truth->ray_hits = ray_hits_;
    truth->candidates = static_cast<int>(returns_.size());
    truth->detections = detections_;
    truth->before_cap = before_cap;
    truth->candidate_geoms = candidate_geoms_;
    truth->dropout = dropout_;
  }
  if (dropout_) return out;
  out.points.reserve(order_.size());
  for (const std::size_t i : order_) {
    out.points.push_back(points_[i].point);
    if (truth) truth->points.push_back(points_[i].truth);
  }
  return out;
}

}  // namespace coral::sensors
