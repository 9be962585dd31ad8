// Stages 2-5 of a radar frame (sensors/radar.hpp): Doppler and mean SNR of every hit, the resolution
// cells (with the elevation rows of radar_cell_elevation.hpp), Swerling I fluctuation, and detection by
// the TI demo's CFAR or by bin occupancy.
#include <algorithm>
#include <cmath>

#include "sensors/radar.hpp"
#include "sensors/radar_math.hpp"

namespace coral::sensors {

using radar_math::wrapBin;

// Mean SNR (linear) of a return from geom g at `range` with the given incidence cosine and antenna gain.
double Radar::meanPower(int g, double range, double cos_inc, double antenna_gain) const {
  range = std::max(1e-3, range);
  double incidence, spreading;
  if (incidence_exponent_ == 2.0) {
    incidence = cos_inc * cos_inc;
  } else if (incidence_exponent_ == 1.0) {
    incidence = cos_inc;
  } else {
    incidence = std::pow(cos_inc, incidence_exponent_);
  }
  if (range_exponent_ == 4.0) {
    spreading = 1.0 / ((range * range) * (range * range));
  } else if (range_exponent_ == 2.0) {
    spreading = 1.0 / (range * range);
  } else {
    spreading = std::pow(range, -range_exponent_);
  }
  return gain_[g] * incidence * spreading * antenna_gain;
}

void Radar::collectReturns(const mjData* d, const Eigen::Vector3d& p_WR, const Eigen::Vector3d& v_W, double t) {
  const RadarOptions& o = options_;
  hits_.clear();
  const double half_channels = 0.5 * o.azimuth_channels;
  for (int row = 0; row < rows_; ++row) {
    for (int col = 0; col < cols_; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * cols_ + col;
      const RadarRay& ray = rays_[i];
      if (ray.geom < 0 || ray.distance < o.min_range) continue;
      Return r;
      r.ray = static_cast<int>(i);
      r.geom = ray.geom;
      r.actor = actor_of_geom_[ray.geom];
      r.range = ray.distance;
      r.azimuth = col_az_[col];
      r.elevation = ray_el_[i];
      const Eigen::Vector3d p_W = p_WR + ray.distance * ray.dir_W;
      r.normal_W = normal(d, ray.geom, p_W, ray.dir_W);
      const double cos_inc = std::max(1e-6, std::abs(r.normal_W.dot(ray.dir_W)));
      r.radial_velocity = (targetVelocity(d, ray.geom, p_W, t) - v_W).dot(ray.dir_W);
      const double e = r.elevation / o.elevation_fov;
      r.mean_power = meanPower(ray.geom, r.range, cos_inc, col_gain_[col] * std::exp(taper_ * e * e));
      r.range_bin = std::lround(r.range / o.range_resolution);
      r.doppler_bin = wrapBin(std::lround(r.radial_velocity / o.velocity_resolution), o.doppler_bins);
      r.azimuth_cell = std::lround(col_sin_[col] * half_channels);
      hits_.push_back(r);
    }
  }
  ray_hits_ = static_cast<int>(hits_.size());
}

// One candidate per occupied (range bin, Doppler bin, azimuth cell), carried by its strongest return;
// candidates of one range-Doppler cell are contiguous. Each candidate knows its cell's returns (for the
// elevation rows of cell_elevation, summed only for the candidates that are detected).
void Radar::resolveCells() {
  const long half_doppler = options_.doppler_bins / 2;
  keys_.resize(hits_.size());
  for (std::size_t i = 0; i < hits_.size(); ++i) {
    const Return& r = hits_[i];
    keys_[i].key = (static_cast<std::uint64_t>(r.range_bin) << 32) |
                   (static_cast<std::uint64_t>(r.doppler_bin + half_doppler) << 16) |
                   static_cast<std::uint64_t>(r.azimuth_cell + 0x8000);
    keys_[i].power = r.mean_power;
    keys_[i].index = static_cast<int>(i);
  }
  std::sort(keys_.begin(), keys_.end(), [](const CellKey& a, const CellKey& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.power != b.power) return a.power > b.power;
    return a.index < b.index;  // = ray order
  });
  returns_.clear();
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (i == 0 || keys_[i].key != keys_[i - 1].key) {
      returns_.push_back(hits_[static_cast<std::size_t>(keys_[i].index)]);
      returns_.back().cell_begin = static_cast<int>(i);
    }
    returns_.back().cell_end = static_cast<int>(i) + 1;
  }
  const RadarOptions& o = options_;
  // Swerling I fluctuation.
  for (Return& r : returns_) {
    r.power = r.mean_power;
    if (o.fluctuation) r.power *= rng_fluctuation_.exponential();
  }
}

// Does the cell (range_bin, doppler_bin) of power `cut` pass both CFAR directions?
bool Radar::cfarPasses(long rb, long db, double cut) const {
  const RadarOptions& o = options_;
  const int nd = o.doppler_bins, nr = range_bins_, half = nd / 2;
  const double threshold = std::pow(10.0, 0.1 * o.cfar_threshold_db);
  auto at = [&](long dbin, long rbin) {
    return rd_map_[static_cast<std::size_t>(dbin + half) * nr + static_cast<std::size_t>(rbin)];
  };
  // Range direction: CASO (smaller of the two one-sided averages), not cyclic: at the ends of the range
  // axis only the side that exists is used.
  double sum_lo = 0.0, sum_hi = 0.0;
  int n_lo = 0, n_hi = 0;
  for (int k = o.cfar_range_guard + 1; k <= o.cfar_range_guard + o.cfar_range_window; ++k) {
    if (rb - k >= 0) {
      sum_lo += at(db, rb - k);
      ++n_lo;
    }
    if (rb + k < nr) {
      sum_hi += at(db, rb + k);
      ++n_hi;
    }
  }
  double noise_r = 1.0;
  if (n_lo > 0 && n_hi > 0) {
    noise_r = std::min(sum_lo / n_lo, sum_hi / n_hi);
  } else if (n_lo > 0) {
    noise_r = sum_lo / n_lo;
  } else if (n_hi > 0) {
    noise_r = sum_hi / n_hi;
  }
  if (!(cut >= threshold * noise_r)) return false;
  if (o.cfar_peak_grouping) {
    if (rb > 0 && at(db, rb - 1) > cut) return false;
    if (rb + 1 < nr && at(db, rb + 1) > cut) return false;
  }
  // Doppler direction: CA, cyclic.
  double sum = 0.0;
  for (int k = o.cfar_doppler_guard + 1; k <= o.cfar_doppler_guard + o.cfar_doppler_window; ++k) {
    sum += at(wrapBin(db - k, nd), rb) + at(wrapBin(db + k, nd), rb);
  }
  const double noise_d = o.cfar_doppler_window > 0 ? sum / (2.0 * o.cfar_doppler_window) : 1.0;
  if (!(cut >= threshold * noise_d)) return false;
  if (o.cfar_peak_grouping && (at(wrapBin(db - 1, nd), rb) > cut || at(wrapBin(db + 1, nd), rb) > cut)) return false;
  return true;
}

// Angle estimation of a detected range-Doppler cell (candidates [first, end)): the strongest azimuth
// cell, and the second if close enough (multiObjBeamForming).
void Radar::pickAngles(std::size_t i, std::size_t j, double threshold) {
  const RadarOptions& o = options_;
  std::size_t first = i, second = returns_.size();
  for (std::size_t k = i + 1; k < j; ++k) {
    if (returns_[k].power > returns_[first].power) {
      second = first;
      first = k;
    } else if (second == returns_.size() || returns_[k].power > returns_[second].power) {
      second = k;
    }
  }
  detected_.push_back(first);
  if (o.multi_object_ratio > 0.0 && second < returns_.size() && returns_[second].power >= threshold &&
      returns_[second].power >= o.multi_object_ratio * o.multi_object_ratio * returns_[first].power) {
    detected_.push_back(second);
  }
}

// The indices of the candidates that become points, in candidate order.
void Radar::detect() {
  const RadarOptions& o = options_;
  const double threshold = std::pow(10.0, 0.1 * o.cfar_threshold_db);
  detected_.clear();
  if (o.detector == RadarOptions::Detector::BinOccupancy) {
    for (std::size_t i = 0; i < returns_.size(); ++i) {
      if (returns_[i].power >= threshold) detected_.push_back(i);
    }
    return;
  }
  const int nd = o.doppler_bins, nr = range_bins_, half = nd / 2;
  if (rd_map_.size() != static_cast<std::size_t>(nd) * nr) rd_map_.assign(static_cast<std::size_t>(nd) * nr, 1.0);
  auto at = [&](long db, long rb) -> double& {
    return rd_map_[static_cast<std::size_t>(db + half) * nr + static_cast<std::size_t>(rb)];
  };
  for (const Return& r : returns_) at(r.doppler_bin, r.range_bin) += r.power;
  for (std::size_t i = 0; i < returns_.size();) {
    std::size_t j = i;
    while (j < returns_.size() && returns_[j].range_bin == returns_[i].range_bin &&
           returns_[j].doppler_bin == returns_[i].doppler_bin) {
      ++j;
    }
    const long rb = returns_[i].range_bin, db = returns_[i].doppler_bin;
    if (cfarPasses(rb, db, at(db, rb))) pickAngles(i, j, threshold);
    i = j;
  }
  for (const Return& r : returns_) at(r.doppler_bin, r.range_bin) = 1.0;  // back to thermal noise
}

}  // namespace coral::sensors
