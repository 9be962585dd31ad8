// Synthetic FMCW chip radar: ray casts with a broad phase, Doppler, resolution bins, a radar-equation
// detection model, chip-radar errors and spurious points. See sensors/radar.hpp for the model.
#include "sensors/radar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "sim/geom_groups.hpp"

namespace coral::sensors {

namespace {

constexpr int kHfieldBlock = 8;  // height field cells per block side (for skipping rays passing above)

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Map<const Eigen::Vector3d> vec3(const mjtNum* p) { return Eigen::Map<const Eigen::Vector3d>(p); }
Eigen::Matrix3d mat3(const mjtNum* p) { return Eigen::Map<const RowMajor3>(p); }

// Doppler bin index wrapped into [-n/2, n/2).
long wrapBin(long k, int n) {
  const long half = n / 2;
  long w = (k + half) % n;
  if (w < 0) w += n;
  return w - half;
}

// Continuous radial velocity wrapped into [-v_max, v_max).
double wrapVelocity(double v, double v_max) {
  const double span = 2.0 * v_max;
  double w = v - span * std::floor((v + v_max) / span);
  if (w >= v_max) w -= span;  // rounding at the upper edge
  return w;
}

bool visible(const mjModel* m, int g) {
  const int mat = m->geom_matid[g];
  if (mat < 0) return m->geom_rgba[4 * g + 3] != 0.0f;
  return m->mat_rgba[4 * mat + 3] != 0.0f;
}

bool supportedType(int type) {
  switch (type) {
    case mjGEOM_PLANE:
    case mjGEOM_HFIELD:
    case mjGEOM_SPHERE:
    case mjGEOM_CAPSULE:
    case mjGEOM_ELLIPSOID:
    case mjGEOM_CYLINDER:
    case mjGEOM_BOX:
    case mjGEOM_MESH: return true;
    default: return false;
  }
}

// Unit outward normal of an axis-aligned box [lo, hi] at a point on its surface (local frame).
Eigen::Vector3d boxNormal(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  int best = 0;
  double best_gap = std::numeric_limits<double>::infinity();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double gap_lo = std::abs(p[i] - lo[i]);
    const double gap_hi = std::abs(p[i] - hi[i]);
    if (gap_lo < best_gap) {
      best_gap = gap_lo;
      best = i;
      n = Eigen::Vector3d::Zero();
      n[best] = -1.0;
    }
    if (gap_hi < best_gap) {
      best_gap = gap_hi;
      best = i;
      n = Eigen::Vector3d::Zero();
      n[best] = 1.0;
    }
  }
  return n;
}

// Moller-Trumbore ray/triangle distance, or -1.
double rayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = u.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return -1.0;
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double bu = s.dot(p) * inv;
  if (bu < -1e-9 || bu > 1.0 + 1e-9) return -1.0;
  const Eigen::Vector3d q = s.cross(e1);
  const double bv = u.dot(q) * inv;
  if (bv < -1e-9 || bu + bv > 1.0 + 1e-9) return -1.0;
  return e2.dot(q) * inv;
}

}  // namespace

const char* toString(RadarPointSource source) {
  switch (source) {
    case RadarPointSource::StaticSurface: return "static";
    case RadarPointSource::MovingActor: return "actor";
    case RadarPointSource::Clutter: return "clutter";
    case RadarPointSource::FalseAlarm: return "false_alarm";
  }
  return "?";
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
      rng_clutter_(seed, "radar/clutter") {
  const RadarOptions& o = options_;
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("RadarOptions: ") + what);
  };
  if (!m) throw std::invalid_argument("Radar: null model");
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

  const int ngeom = m->ngeom;
  reflectivity_db_.assign(ngeom, o.reflectivity_structure_db);
  actor_of_geom_.assign(ngeom, -1);
  bound_radius_.assign(ngeom, 0.0);
  for (int g = 0; g < ngeom; ++g) {
    const int group = m->geom_group[g];
    const int body = m->geom_bodyid[g];
    const int actor = actors.actorOfBody(body);
    actor_of_geom_[g] = actor;
    if (group == sim::kTerrainGroup) {
      reflectivity_db_[g] = o.reflectivity_terrain_db;
    } else if (actor >= 0) {
      reflectivity_db_[g] = actors.type(actor) == sim::ActorType::Pedestrian ? o.reflectivity_pedestrian_db
                                                                             : o.reflectivity_vehicle_db;
    } else {
      const char* name = mj_id2name(m, mjOBJ_BODY, body);
      if (name && std::string(name).rfind("parked", 0) == 0) reflectivity_db_[g] = o.reflectivity_vehicle_db;
    }
    const int type = m->geom_type[g];
    double r = m->geom_rbound[g];
    if (type == mjGEOM_HFIELD) {
      const mjtNum* s = m->hfield_size + 4 * m->geom_dataid[g];
      r = std::max(r, std::sqrt(s[0] * s[0] + s[1] * s[1] + std::max(s[2], s[3]) * std::max(s[2], s[3])));
    }
    // Local bounding box (centre, half extents) in the geom frame.
    Eigen::Vector3d bc = Eigen::Vector3d::Zero(), bh = Eigen::Vector3d::Constant(r);
    const mjtNum* sz = m->geom_size + 3 * g;
    switch (type) {
      case mjGEOM_BOX:
      case mjGEOM_ELLIPSOID: bh = Eigen::Vector3d(sz[0], sz[1], sz[2]); break;
      case mjGEOM_SPHERE: bh = Eigen::Vector3d::Constant(sz[0]); break;
      case mjGEOM_CYLINDER: bh = Eigen::Vector3d(sz[0], sz[0], sz[1]); break;
      case mjGEOM_CAPSULE: bh = Eigen::Vector3d(sz[0], sz[0], sz[1] + sz[0]); break;
      case mjGEOM_HFIELD: {
        const mjtNum* hs = m->hfield_size + 4 * m->geom_dataid[g];
        bc = Eigen::Vector3d(0.0, 0.0, 0.5 * (hs[2] - hs[3]));
        bh = Eigen::Vector3d(hs[0], hs[1], 0.5 * (hs[2] + hs[3]));
        break;
      }
      case mjGEOM_MESH: {
        const int mesh = m->geom_dataid[g];
        const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (int k = 0; k < m->mesh_vertnum[mesh]; ++k) {
          const Eigen::Vector3d x(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
          lo = lo.cwiseMin(x);
          hi = hi.cwiseMax(x);
        }
        if (m->mesh_vertnum[mesh] > 0) {
          bc = 0.5 * (lo + hi);
          bh = 0.5 * (hi - lo);
        }
        break;
      }
      default: break;
    }
    box_center_.push_back(bc);
    box_half_.push_back(bh);
    // Slightly inflated: a larger sphere only adds candidates, never changes a hit.
    bound_radius_[g] = type == mjGEOM_PLANE ? 0.0 : r * (1.0 + 1e-9) + 1e-9;
    if (group == sim::kRobotGroup || !visible(m, g) || !supportedType(type)) continue;
    eligible_.push_back(g);
  }
  // Face planes of convex meshes (the route's turn tiles, walls along turns).
  mesh_planes_.assign(m->nmesh, {});
  for (int k = 0; k < m->nmesh; ++k) {
    const float* vert = m->mesh_vert + 3 * m->mesh_vertadr[k];
    const int nvert = m->mesh_vertnum[k];
    const int* face = m->mesh_face + 3 * m->mesh_faceadr[k];
    auto vertex = [&](int i) { return Eigen::Vector3d(vert[3 * i], vert[3 * i + 1], vert[3 * i + 2]); };
    double scale = 0.0;
    for (int i = 0; i < nvert; ++i) scale = std::max(scale, vertex(i).norm());
    const double tol = 1e-6 * std::max(scale, 1e-3);
    std::vector<Eigen::Vector4d> planes;
    bool convex = m->mesh_facenum[k] > 0;
    for (int f = 0; f < m->mesh_facenum[k] && convex; ++f) {
      const Eigen::Vector3d a = vertex(face[3 * f]), b = vertex(face[3 * f + 1]), c = vertex(face[3 * f + 2]);
      Eigen::Vector3d n = (b - a).cross(c - a);
      const double len = n.norm();
      if (len < 1e-12 * std::max(scale * scale, 1e-12)) continue;  // degenerate face
      n /= len;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (int i = 0; i < nvert; ++i) {
        const double x = n.dot(vertex(i) - a);
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
      if (hi <= tol) {
        // outward already
      } else if (lo >= -tol) {
        n = -n;
      } else {
        convex = false;  // vertices on both sides of a face plane
        break;
      }
      const Eigen::Vector4d pl(n.x(), n.y(), n.z(), n.dot(a));
      const bool duplicate = std::any_of(planes.begin(), planes.end(), [&](const Eigen::Vector4d& q) {
        return q.head<3>().dot(n) > 1.0 - 1e-12 && std::abs(q[3] - pl[3]) <= tol;
      });
      if (!duplicate) planes.push_back(pl);
    }
    if (convex && planes.size() >= 4) mesh_planes_[k] = std::move(planes);
  }
  // Per height field: the highest of each cell's four corners (normalised), to skip cells a ray passes above.
  hfield_cell_max_.assign(m->nhfield, {});
  hfield_block_max_.assign(m->nhfield, {});
  for (int k = 0; k < m->nhfield; ++k) {
    const int nrow = m->hfield_nrow[k], ncol = m->hfield_ncol[k];
    const float* data = m->hfield_data + m->hfield_adr[k];
    std::vector<float>& bm = hfield_block_max_[k];
    const int blocks_c = (ncol - 2) / kHfieldBlock + 1, blocks_r = (nrow - 2) / kHfieldBlock + 1;
    bm.assign(static_cast<std::size_t>(blocks_c) * blocks_r, -std::numeric_limits<float>::infinity());
    for (int r = 0; r < nrow; ++r) {
      for (int c = 0; c < ncol; ++c) {
        // A vertex belongs to the blocks of every cell it is a corner of.
        for (int rr = std::max(0, r - 1); rr <= std::min(nrow - 2, r); ++rr) {
          for (int cc = std::max(0, c - 1); cc <= std::min(ncol - 2, c); ++cc) {
            float& x = bm[static_cast<std::size_t>(rr / kHfieldBlock) * blocks_c + cc / kHfieldBlock];
            x = std::max(x, data[r * ncol + c]);
          }
        }
      }
    }
    std::vector<float>& cm = hfield_cell_max_[k];
    cm.resize(static_cast<std::size_t>(std::max(0, nrow - 1)) * std::max(0, ncol - 1));
    for (int r = 0; r + 1 < nrow; ++r) {
      for (int c = 0; c + 1 < ncol; ++c) {
        cm[static_cast<std::size_t>(r) * (ncol - 1) + c] =
            std::max(std::max(data[r * ncol + c], data[r * ncol + c + 1]),
                     std::max(data[(r + 1) * ncol + c], data[(r + 1) * ncol + c + 1]));
      }
    }
  }
  range_bins_ = static_cast<int>(std::lround(o.max_range / o.range_resolution)) + 1;
  rays_.resize(static_cast<std::size_t>(rows_) * cols_);
  for (auto* v : {&col_az_, &col_cos_, &col_sin_, &col_gain_}) v->resize(cols_);
  ray_el_.resize(static_cast<std::size_t>(rows_) * cols_);
  ray_gain_.resize(ray_el_.size());
  gain_.resize(ngeom);
  for (int g = 0; g < ngeom; ++g) gain_[g] = std::pow(10.0, 0.1 * (o.snr_at_1m_db + reflectivity_db_[g]));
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

double Radar::intersect(const mjData* d, int g, const mjtNum pnt[3], const mjtNum vec[3]) const {
  switch (m_->geom_type[g]) {
    case mjGEOM_HFIELD: {
      const int h = m_->geom_dataid[g];
      if (m_->hfield_nrow[h] < 2 || m_->hfield_ncol[h] < 2) return mj_rayHfield(m_, d, g, pnt, vec);
      return rayHfield(d, g, pnt, vec);
    }
    case mjGEOM_MESH:
      if (!mesh_planes_[m_->geom_dataid[g]].empty()) return rayConvexMesh(d, g, pnt, vec);
      return mj_rayMesh(m_, d, g, pnt, vec);
    default:
      return mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m_->geom_size + 3 * g, pnt, vec,
                         m_->geom_type[g]);
  }
}

// Ray / height field, the surface MuJoCo's mj_rayHfield intersects: the base box below the grid
// ([-sx, sx] x [-sy, sy] x [-base, 0]), the grid's triangles (cell (c, r) split along its diagonal
// (c, r)-(c+1, r+1)) and the vertical side walls of the top box up to the border's height profile. The
// triangles are visited cell by cell along the ray's projection, nearest first (blocks of 8 x 8 cells
// the ray passes above are skipped whole), and the walk stops at the first column (or row) that starts
// beyond the best hit so far. (Unlike MuJoCo 2.2.2's mj_rayHfield, which tests every cell of the ray's
// bounding rectangle and reads the side walls' height profile with the row stride nrow instead of
// ncol, so that it reports phantom side-wall hits on non-square grids.)
double Radar::rayHfield(const mjData* d, int g, const mjtNum pnt[3], const mjtNum vec[3]) const {
  const int h = m_->geom_dataid[g];
  const int nrow = m_->hfield_nrow[h], ncol = m_->hfield_ncol[h];
  const mjtNum* hs = m_->hfield_size + 4 * h;
  const float* data = m_->hfield_data + m_->hfield_adr[h];
  const Eigen::Matrix3d R = mat3(d->geom_xmat + 9 * g);
  const Eigen::Vector3d p = R.transpose() * (vec3(pnt) - vec3(d->geom_xpos + 3 * g));
  const Eigen::Vector3d u = R.transpose() * vec3(vec);
  const double sx = hs[0], sy = hs[1], top = hs[2], base = hs[3];
  double best = std::numeric_limits<double>::infinity();

  // Slab test of an axis-aligned box: [t_in, t_out] of the ray inside it (false if it misses).
  auto slab = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double& t_in, double& t_out) {
    t_in = -std::numeric_limits<double>::infinity();
    t_out = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (std::abs(u[i]) < 1e-300) {
        if (p[i] < lo[i] || p[i] > hi[i]) return false;
        continue;
      }
      double a = (lo[i] - p[i]) / u[i], b = (hi[i] - p[i]) / u[i];
      if (a > b) std::swap(a, b);
      t_in = std::max(t_in, a);
      t_out = std::min(t_out, b);
    }
    return t_in <= t_out && t_out >= 0.0;
  };
  double t_in, t_out;
  if (base > 0.0 && slab({-sx, -sy, -base}, {sx, sy, 0.0}, t_in, t_out)) {
    best = t_in >= 0.0 ? t_in : t_out;
  }
  if (!slab({-sx, -sy, 0.0}, {sx, sy, top}, t_in, t_out)) return std::isfinite(best) ? best : -1.0;
  t_in = std::max(t_in, 0.0);

  const double dx = 2.0 * sx / (ncol - 1), dy = 2.0 * sy / (nrow - 1);
  auto height = [&](int c, int r) { return static_cast<double>(data[r * ncol + c]) * top; };
  auto vertex = [&](int c, int r) { return Eigen::Vector3d(c * dx - sx, r * dy - sy, height(c, r)); };
  const std::vector<float>& cell_max = hfield_cell_max_[h];
  double slice_zmin = -std::numeric_limits<double>::infinity();  // lowest ray height over the slice
  auto testCell = [&](int c, int r) {
    if (slice_zmin > static_cast<double>(cell_max[r * (ncol - 1) + c]) * top + 1e-9) return;  // passes above
    const Eigen::Vector3d v00 = vertex(c, r), v11 = vertex(c + 1, r + 1);
    for (const Eigen::Vector3d& v : {vertex(c + 1, r), vertex(c, r + 1)}) {
      const double x = rayTriangle(p, u, v00, v11, v);
      if (x >= 0.0 && x < best) best = x;
    }
  };
  // Side walls of the top box, up to the linear profile of the border vertices.
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(u[axis]) < 1e-300) continue;
    for (const double side : {-1.0, 1.0}) {
      const double bound = axis == 0 ? sx : sy;
      const double t = (side * bound - p[axis]) / u[axis];
      if (!(t >= 0.0) || t >= best) continue;
      const Eigen::Vector3d q = p + t * u;
      const int other = 1 - axis;
      const double other_bound = axis == 0 ? sy : sx;
      if (std::abs(q[other]) > other_bound || q.z() < 0.0 || q.z() > top) continue;
      const double step = axis == 0 ? dy : dx;
      const int n = axis == 0 ? nrow : ncol;
      const double gpos = (q[other] + other_bound) / step;
      const int k = std::clamp(static_cast<int>(std::floor(gpos)), 0, n - 2);
      const double f = gpos - k;
      const int edge = side < 0.0 ? 0 : (axis == 0 ? ncol - 1 : nrow - 1);
      const double h0 = axis == 0 ? height(edge, k) : height(k, edge);
      const double h1 = axis == 0 ? height(edge, k + 1) : height(k + 1, edge);
      if (q.z() <= h0 * (1.0 - f) + h1 * f) best = t;
    }
  }
  // Cells along the ray: slices across the major axis of its projection, nearest first.
  const int major = std::abs(u.x()) >= std::abs(u.y()) ? 0 : 1;
  const int minor = 1 - major;
  const double step_major = major == 0 ? dx : dy, step_minor = major == 0 ? dy : dx;
  const double half_major = major == 0 ? sx : sy, half_minor = major == 0 ? sy : sx;
  const int cells_major = (major == 0 ? ncol : nrow) - 1, cells_minor = (major == 0 ? nrow : ncol) - 1;
  auto cellAt = [&](int i_major, int i_minor) {
    if (major == 0) {
      testCell(i_major, i_minor);
    } else {
      testCell(i_minor, i_major);
    }
  };
  const double t_end = std::min(t_out, best);
  if (std::abs(u[major]) < 1e-12) {  // (nearly) vertical: the cells around the entry point
    const Eigen::Vector3d q = p + t_in * u;
    const int a = static_cast<int>(std::floor((q[major] + half_major) / step_major));
    const int b = static_cast<int>(std::floor((q[minor] + half_minor) / step_minor));
    for (int i = std::max(0, a - 1); i <= std::min(cells_major - 1, a + 1); ++i) {
      for (int j = std::max(0, b - 1); j <= std::min(cells_minor - 1, b + 1); ++j) cellAt(i, j);
    }
    return std::isfinite(best) ? best : -1.0;
  }
  const double a0 = (p[major] + t_in * u[major] + half_major) / step_major;
  const double a1 = (p[major] + t_end * u[major] + half_major) / step_major;
  const int dir = u[major] > 0.0 ? 1 : -1;
  int i = std::clamp(static_cast<int>(std::floor(a0)) - dir, 0, cells_major - 1);
  const int i_last = std::clamp(static_cast<int>(std::floor(a1)) + dir, 0, cells_major - 1);
  // Ray parameters [ta, tb] over the major-axis cells [i0, i1] (clipped to the top box), and the minor
  // cells (padded by one) the ray crosses there. False if the ray is not over them inside the box.
  auto slice = [&](int i0, int i1, double& ta, double& tb, int& j0, int& j1) {
    ta = ((i0 * step_major - half_major) - p[major]) / u[major];
    tb = (((i1 + 1) * step_major - half_major) - p[major]) / u[major];
    if (ta > tb) std::swap(ta, tb);
    const double entry = ta;
    ta = std::max(ta, t_in);
    tb = std::min(tb, t_out);
    if (!(ta <= tb + 1e-12)) {
      ta = entry;
      return false;
    }
    const double m0 = p[minor] + ta * u[minor], m1 = p[minor] + tb * u[minor];
    j0 = std::max(0, static_cast<int>(std::floor((std::min(m0, m1) + half_minor) / step_minor)) - 1);
    j1 = std::min(cells_minor - 1, static_cast<int>(std::floor((std::max(m0, m1) + half_minor) / step_minor)) + 1);
    slice_zmin = std::min(p.z() + ta * u.z(), p.z() + tb * u.z());
    return true;
  };
  const std::vector<float>& block_max = hfield_block_max_[h];
  const int blocks_c = (ncol - 2) / kHfieldBlock + 1;
  for (;;) {
    // A block of kHfieldBlock slices at a time: skipped whole when the ray passes above all of it.
    const int b_lo = (i / kHfieldBlock) * kHfieldBlock, b_hi = std::min(cells_major - 1, b_lo + kHfieldBlock - 1);
    const int i_end = dir > 0 ? std::min(b_hi, i_last) : std::max(b_lo, i_last);
    double ta, tb;
    int j0, j1;
    const bool over = slice(std::min(i, i_end), std::max(i, i_end), ta, tb, j0, j1);
    if (ta > best) break;
    bool skip = !over;
    if (over) {
      skip = true;
      const int bi = i / kHfieldBlock;
      for (int bj = j0 / kHfieldBlock; bj <= j1 / kHfieldBlock && skip; ++bj) {
        const int bc = major == 0 ? bi : bj, br = major == 0 ? bj : bi;
        if (!(slice_zmin > static_cast<double>(block_max[br * blocks_c + bc]) * top + 1e-9)) skip = false;
      }
    }
    if (!skip) {
      for (int k = i;; k += dir) {
        if (slice(k, k, ta, tb, j0, j1)) {
          if (ta > best) break;
          for (int j = j0; j <= j1; ++j) cellAt(k, j);
        } else if (ta > best) {
          break;
        }
        if (k == i_end) break;
      }
      if (ta > best) break;
    }
    if (i_end == i_last) break;
    i = i_end + dir;
  }
  return std::isfinite(best) ? best : -1.0;
}

// Ray / convex mesh by clipping against its face planes.
double Radar::rayConvexMesh(const mjData* d, int g, const mjtNum pnt[3], const mjtNum vec[3]) const {
  const Eigen::Matrix3d R = mat3(d->geom_xmat + 9 * g);
  const Eigen::Vector3d p = R.transpose() * (vec3(pnt) - vec3(d->geom_xpos + 3 * g));
  const Eigen::Vector3d u = R.transpose() * vec3(vec);
  double t_in = -std::numeric_limits<double>::infinity(), t_out = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector4d& pl : mesh_planes_[m_->geom_dataid[g]]) {
    const double denom = pl.head<3>().dot(u);
    const double dist = pl[3] - pl.head<3>().dot(p);  // >= 0 inside
    if (std::abs(denom) < 1e-300) {
      if (dist < 0.0) return -1.0;
      continue;
    }
    const double t = dist / denom;
    if (denom < 0.0) {
      t_in = std::max(t_in, t);
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return -1.0;
  }
  if (t_in >= 0.0) return t_in;
  return t_out >= 0.0 ? t_out : -1.0;
}

Eigen::Vector3d Radar::normal(const mjData* d, int g, const Eigen::Vector3d& p_W,
                              const Eigen::Vector3d& u_W) const {
  const Eigen::Matrix3d R = mat3(d->geom_xmat + 9 * g);
  const Eigen::Vector3d c = vec3(d->geom_xpos + 3 * g);
  const Eigen::Vector3d p = R.transpose() * (p_W - c);  // hit in the geom frame
  const mjtNum* s = m_->geom_size + 3 * g;
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  switch (m_->geom_type[g]) {
    case mjGEOM_PLANE: n = Eigen::Vector3d::UnitZ(); break;
    case mjGEOM_SPHERE: n = p; break;
    case mjGEOM_ELLIPSOID: n = Eigen::Vector3d(p.x() / (s[0] * s[0]), p.y() / (s[1] * s[1]), p.z() / (s[2] * s[2])); break;
    case mjGEOM_CAPSULE: n = p - Eigen::Vector3d(0.0, 0.0, std::clamp(p.z(), -s[1], s[1])); break;
    case mjGEOM_CYLINDER: {
      const double rho = std::hypot(p.x(), p.y());
      if (std::abs(std::abs(p.z()) - s[1]) < std::abs(rho - s[0])) {
        n = Eigen::Vector3d(0.0, 0.0, p.z() >= 0.0 ? 1.0 : -1.0);
      } else {
        n = Eigen::Vector3d(p.x(), p.y(), 0.0);
      }
      break;
    }
    case mjGEOM_BOX: n = boxNormal(p, -vec3(s), vec3(s)); break;
    case mjGEOM_HFIELD: {
      const int h = m_->geom_dataid[g];
      const int nrow = m_->hfield_nrow[h], ncol = m_->hfield_ncol[h];
      const mjtNum* hs = m_->hfield_size + 4 * h;
      const float* data = m_->hfield_data + m_->hfield_adr[h];
      const double dx = 2.0 * hs[0] / (ncol - 1), dy = 2.0 * hs[1] / (nrow - 1);
      const double gx = (p.x() + hs[0]) / dx, gy = (p.y() + hs[1]) / dy;
      const int cc = std::clamp(static_cast<int>(std::floor(gx)), 0, ncol - 2);
      const int rr = std::clamp(static_cast<int>(std::floor(gy)), 0, nrow - 2);
      const double fx = gx - cc, fy = gy - rr;
      const double h00 = data[rr * ncol + cc] * hs[2], h10 = data[rr * ncol + cc + 1] * hs[2];
      const double h01 = data[(rr + 1) * ncol + cc] * hs[2], h11 = data[(rr + 1) * ncol + cc + 1] * hs[2];
      // MuJoCo's triangles of cell (c, r): (c,r)-(c+1,r+1)-(c+1,r) where fx >= fy, else (c,r)-(c+1,r+1)-(c,r+1).
      double ax, ay, z;
      if (fx >= fy) {
        ax = h10 - h00;
        ay = h11 - h10;
      } else {
        ax = h11 - h01;
        ay = h01 - h00;
      }
      z = h00 + ax * fx + ay * fy;
      const bool inside = std::abs(p.x()) <= hs[0] + 1e-9 && std::abs(p.y()) <= hs[1] + 1e-9;
      if (inside && std::abs(p.z() - z) <= 1e-6 + 1e-6 * hs[2]) {
        n = Eigen::Vector3d(-ax / dx, -ay / dy, 1.0);
      } else {  // a side or the bottom of the base box
        n = boxNormal(p, Eigen::Vector3d(-hs[0], -hs[1], -hs[3]), Eigen::Vector3d(hs[0], hs[1], hs[2]));
      }
      break;
    }
    case mjGEOM_MESH: {
      const int mesh = m_->geom_dataid[g];
      if (!mesh_planes_[mesh].empty()) {  // convex: the face plane the hit lies on
        double best = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector4d& pl : mesh_planes_[mesh]) {
          const double gap = std::abs(pl.head<3>().dot(p) - pl[3]);
          if (gap < best) {
            best = gap;
            n = pl.head<3>();
          }
        }
        break;
      }
      // Otherwise the face the ray meets first.
      const Eigen::Vector3d o = R.transpose() * (p_W - c) - R.transpose() * u_W * 1.0;  // 1 m back
      const Eigen::Vector3d u = R.transpose() * u_W;
      const float* vert = m_->mesh_vert + 3 * m_->mesh_vertadr[mesh];
      const int* face = m_->mesh_face + 3 * m_->mesh_faceadr[mesh];
      double best = std::numeric_limits<double>::infinity();
      for (int f = 0; f < m_->mesh_facenum[mesh]; ++f) {
        const Eigen::Vector3d a(vert[3 * face[3 * f]], vert[3 * face[3 * f] + 1], vert[3 * face[3 * f] + 2]);
        const Eigen::Vector3d b(vert[3 * face[3 * f + 1]], vert[3 * face[3 * f + 1] + 1], vert[3 * face[3 * f + 1] + 2]);
        const Eigen::Vector3d cc(vert[3 * face[3 * f + 2]], vert[3 * face[3 * f + 2] + 1], vert[3 * face[3 * f + 2] + 2]);
        const double x = rayTriangle(o, u, a, b, cc);
        // Closest to the hit (at x = 1 m along this shifted ray).
        if (x >= 0.0 && std::abs(x - 1.0) < best) {
          best = std::abs(x - 1.0);
          n = (b - a).cross(cc - a);
        }
      }
      break;
    }
    default: break;
  }
  const double len = n.norm();
  if (!(len > 0.0)) return -u_W;  // degenerate: treat as head-on
  Eigen::Vector3d n_W = R * (n / len);
  if (n_W.dot(u_W) > 0.0) n_W = -n_W;  // facing the sensor
  return n_W;
}

void Radar::makeRays(const Eigen::Matrix3d& R_WR) {
  const RadarOptions& o = options_;
  // Azimuth jitter per column (the columns move within their cells every frame); antenna taper is
  // separable (column factor times elevation factor).
  const double taper = -o.antenna_edge_loss_db * 0.1 * std::log(10.0);
  for (int c = 0; c < cols_; ++c) {
    const double j = o.ray_jitter ? rng_jitter_.uniform() : 0.5;
    col_az_[c] = -o.azimuth_fov + (c + j) * col_step_;
    col_cos_[c] = std::cos(col_az_[c]);
    col_sin_[c] = std::sin(col_az_[c]);
    const double a = col_az_[c] / o.azimuth_fov;
    col_gain_[c] = std::exp(taper * a * a);
  }
  // Elevation per ray (so that a floor is sampled at many ranges in one frame), within its row's cell.
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols_ + c;
      const double j = o.ray_jitter ? rng_jitter_.uniform() : 0.5;
      const double el = -o.elevation_fov + (r + j) * row_step_;
      const double e = el / o.elevation_fov;
      ray_el_[i] = el;
      ray_gain_[i] = col_gain_[c] * std::exp(taper * e * e);
      const double ce = std::cos(el), se = std::sin(el);
      RadarRay& ray = rays_[i];
      ray.dir_R = Eigen::Vector3d(ce * col_cos_[c], ce * col_sin_[c], se);
      ray.dir_W = R_WR * ray.dir_R;
      ray.distance = -1.0;
      ray.geom = -1;
    }
  }
}

void Radar::worldBox(const mjData* d, int g, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
  const Eigen::Matrix3d R = mat3(d->geom_xmat + 9 * g);
  const Eigen::Vector3d c = vec3(d->geom_xpos + 3 * g) + R * box_center_[g];
  const Eigen::Vector3d h = R.cwiseAbs() * box_half_[g];
  const Eigen::Vector3d pad = (h.cwiseAbs().array() * 1e-9 + c.cwiseAbs().array() * 1e-12 + 1e-9).matrix();
  lo = c - h - pad;
  hi = c + h + pad;
}

void Radar::castBroadPhase(const mjData* d, const Eigen::Vector3d& p_WR, const Eigen::Matrix3d& R_WR) {
  const double A = options_.azimuth_fov, E = options_.elevation_fov;
  const double max_range = options_.max_range;
  constexpr double kEps = 1e-9;  // rad, margin on every angular interval
  std::vector<Span>& spans = spans_;
  spans.clear();
  auto colOf = [&](double az) {
    return std::clamp(static_cast<int>(std::floor((az + A) / col_step_)), 0, cols_ - 1);
  };
  auto rowOf = [&](double el) {
    return std::clamp(static_cast<int>(std::floor((el + E) / row_step_)), 0, rows_ - 1);
  };
  const Eigen::Matrix3d R_RW = R_WR.transpose();
  const double inf = std::numeric_limits<double>::infinity();
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> kNoBox{Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf)};
  for (const int g : eligible_) {
    const double rad = bound_radius_[g];
    if (m_->geom_type[g] == mjGEOM_PLANE) {  // unbounded: every ray
      spans.push_back({g, 0.0, 0, cols_ - 1, 0, rows_ - 1, kNoBox.first, kNoBox.second});
      continue;
    }
    const Eigen::Vector3d c = R_RW * (vec3(d->geom_xpos + 3 * g) - p_WR);
    const double rho = c.norm();
    if (rho - rad > max_range * (1.0 + 1e-12) + 1e-6) continue;  // out of range
    double near = 0.0;
    double az_lo = -inf, az_hi = inf, el_lo = -inf, el_hi = inf;
    if (rho > rad) {
      near = (rho - rad) * (1.0 - 1e-12) - 1e-9;
      // Elevation: the sphere subtends a cone of half-angle alpha about its centre's direction.
      const double alpha = std::asin(std::min(1.0, rad / rho));
      const double el_c = std::asin(std::clamp(c.z() / rho, -1.0, 1.0));
      el_lo = el_c - alpha;
      el_hi = el_c + alpha;
      // Azimuth: the sphere projects into a disc of radius rad about c_xy. (A < 90 deg and delta <=
      // 90 deg: an interval wrapping past +-180 deg cannot reach the FoV, so no wrapping is needed.)
      const double rho_h = std::hypot(c.x(), c.y());
      if (rho_h > rad) {
        const double delta = std::asin(std::min(1.0, rad / rho_h));
        const double az_c = std::atan2(c.y(), c.x());
        az_lo = az_c - delta;
        az_hi = az_c + delta;
      }
    }
    // The geom's box, as a box aligned with the radar frame: a tighter bound for flat or long geoms
    // (terrain tiles, walls) than the sphere.
    {
      const Eigen::Matrix3d R_RG = R_RW * mat3(d->geom_xmat + 9 * g);
      const Eigen::Vector3d centre = c + R_RG * box_center_[g];
      const Eigen::Vector3d half = R_RG.cwiseAbs() * box_half_[g];
      const Eigen::Vector3d pad = (half.array() * 1e-9 + centre.cwiseAbs().array() * 1e-12 + 1e-9).matrix();
      const Eigen::Vector3d lo = centre - half - pad, hi = centre + half + pad;
      const bool inside = (lo.array() <= 0.0).all() && (hi.array() >= 0.0).all();
      if (!inside) {
        if (hi.x() <= 0.0) continue;  // behind the radar: outside any FoV narrower than +-90 deg
        const Eigen::Vector3d gap = lo.cwiseMax(0.0) + (-hi).cwiseMax(0.0);  // per axis, to the box
        near = std::max(near, gap.norm() * (1.0 - 1e-12) - 1e-9);
        if (near > max_range * (1.0 + 1e-12) + 1e-6) continue;
        // Points of the box in front of the radar (x > 0): the rectangle [x0, x1] x [y0, y1].
        const double x0 = std::max(lo.x(), 0.0), x1 = hi.x(), y0 = lo.y(), y1 = hi.y();
        const double rho_min = std::hypot(x0, y0 > 0.0 ? y0 : (y1 < 0.0 ? -y1 : 0.0));
        const double rho_max = std::max(std::hypot(x1, y0), std::hypot(x1, y1));
        if (!(x0 <= 0.0 && y0 <= 0.0 && y1 >= 0.0)) {  // the z axis misses it: azimuth at its corners
          const double a00 = std::atan2(y0, x0), a01 = std::atan2(y1, x0);
          const double a10 = std::atan2(y0, x1), a11 = std::atan2(y1, x1);
          az_lo = std::max(az_lo, std::min(std::min(a00, a01), std::min(a10, a11)));
          az_hi = std::min(az_hi, std::max(std::max(a00, a01), std::max(a10, a11)));
        }
        // Elevation atan2(z, rho) over z in [lo.z, hi.z], rho in [rho_min, rho_max].
        el_hi = std::min(el_hi, std::atan2(hi.z(), hi.z() >= 0.0 ? rho_min : rho_max));
        el_lo = std::max(el_lo, std::atan2(lo.z(), lo.z() <= 0.0 ? rho_min : rho_max));
      }
    }
    el_lo -= kEps;
    el_hi += kEps;
    az_lo -= kEps;
    az_hi += kEps;
    if (el_hi < -E || el_lo > E || az_hi < -A || az_lo > A || az_lo > az_hi || el_lo > el_hi) continue;
    near = std::max(0.0, near);
    Eigen::Vector3d lo, hi;
    worldBox(d, g, lo, hi);
    spans.push_back({g, near, colOf(std::max(az_lo, -A)), colOf(std::min(az_hi, A)), rowOf(std::max(el_lo, -E)),
                     rowOf(std::min(el_hi, E)), lo, hi});
  }
  candidate_geoms_ = static_cast<int>(spans.size());
  // Nearest first, so that a ray stops at the first candidate that cannot beat its current hit.
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) {
    return a.near < b.near || (a.near == b.near && a.geom < b.geom);
  });
  // Per-ray candidate lists (CSR).
  const std::size_t nrays = rays_.size();
  cell_start_.assign(nrays + 1, 0);
  for (const Span& s : spans) {
    for (int r = s.r0; r <= s.r1; ++r) {
      for (int cc = s.c0; cc <= s.c1; ++cc) ++cell_start_[static_cast<std::size_t>(r) * cols_ + cc + 1];
    }
  }
  for (std::size_t i = 0; i < nrays; ++i) cell_start_[i + 1] += cell_start_[i];
  candidates_.resize(cell_start_[nrays]);
  std::vector<int>& fill = cell_fill_;
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t k = 0; k < spans.size(); ++k) {
    const Span& s = spans[k];
    for (int r = s.r0; r <= s.r1; ++r) {
      for (int cc = s.c0; cc <= s.c1; ++cc) {
        candidates_[fill[static_cast<std::size_t>(r) * cols_ + cc]++] = {s.geom, static_cast<int>(k), s.near};
      }
    }
  }
  const mjtNum pnt[3] = {p_WR.x(), p_WR.y(), p_WR.z()};
  for (std::size_t i = 0; i < nrays; ++i) {
    RadarRay& ray = rays_[i];
    const mjtNum vec[3] = {ray.dir_W.x(), ray.dir_W.y(), ray.dir_W.z()};
    double best = std::numeric_limits<double>::infinity();
    int best_geom = -1;
    const Eigen::Vector3d inv = ray.dir_W.cwiseInverse();
    for (int k = cell_start_[i]; k < cell_start_[i + 1]; ++k) {
      const Candidate& cand = candidates_[k];
      if (cand.near > best) break;
      // The ray must cross the geom's world bounding box before the best hit so far (conservative:
      // skips only geoms it cannot hit, or cannot hit nearer).
      const Span& sp = spans[static_cast<std::size_t>(cand.span)];
      double t0 = 0.0, t1 = best;
      bool miss = false;
      for (int a = 0; a < 3 && !miss; ++a) {
        if (!std::isfinite(sp.lo[a])) continue;
        if (ray.dir_W[a] == 0.0) {
          miss = p_WR[a] < sp.lo[a] || p_WR[a] > sp.hi[a];
          continue;
        }
        double ta = (sp.lo[a] - p_WR[a]) * inv[a], tb = (sp.hi[a] - p_WR[a]) * inv[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        miss = t0 > t1;
      }
      if (miss) continue;
      const double x = intersect(d, cand.geom, pnt, vec);
      if (x >= 0.0 && (x < best || (x == best && cand.geom < best_geom))) {
        best = x;
        best_geom = cand.geom;
      }
    }
    if (best_geom >= 0 && best <= max_range) {
      ray.distance = best;
      ray.geom = best_geom;
    }
  }
}

void Radar::castBruteForce(const mjData* d, const Eigen::Vector3d& p_WR) {
  candidate_geoms_ = static_cast<int>(eligible_.size());
  const mjtNum pnt[3] = {p_WR.x(), p_WR.y(), p_WR.z()};
  for (RadarRay& ray : rays_) {
    const mjtNum vec[3] = {ray.dir_W.x(), ray.dir_W.y(), ray.dir_W.z()};
    double best = std::numeric_limits<double>::infinity();
    int best_geom = -1;
    for (const int g : eligible_) {
      const double x = intersect(d, g, pnt, vec);
      if (x >= 0.0 && (x < best || (x == best && g < best_geom))) {
        best = x;
        best_geom = g;
      }
    }
    if (best_geom >= 0 && best <= options_.max_range) {
      ray.distance = best;
      ray.geom = best_geom;
    }
  }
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
  const RadarOptions& o = options_;
  msg::RadarScan out;
  out.t = t;

  const Eigen::Isometry3d T_WR = pose(d);
  const Eigen::Vector3d p_WR = T_WR.translation();
  const Eigen::Matrix3d R_WR = T_WR.linear();
  const Eigen::Vector3d v_W = velocity(d);

  // 1. Geometry.
  makeRays(R_WR);
  if (o.broad_phase) {
    castBroadPhase(d, p_WR, R_WR);
  } else {
    castBruteForce(d, p_WR);
  }

  // 2. Returns with Doppler and mean SNR (linear power, thermal noise = 1).
  std::vector<Return>& hits = hits_;
  hits.clear();
  const double A = o.azimuth_fov, E = o.elevation_fov;
  const double half_channels = 0.5 * o.azimuth_channels;
  const bool square_incidence = o.incidence_exponent == 2.0, quartic_range = o.range_exponent == 4.0;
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
      const Eigen::Vector3d n_W = normal(d, ray.geom, p_W, ray.dir_W);
      const double cos_inc = std::max(1e-6, std::abs(n_W.dot(ray.dir_W)));
      r.radial_velocity = (targetVelocity(d, ray.geom, p_W, t) - v_W).dot(ray.dir_W);
      const double range = std::max(1e-3, r.range);
      const double incidence = square_incidence ? cos_inc * cos_inc : std::pow(cos_inc, o.incidence_exponent);
      const double spreading = quartic_range ? 1.0 / ((range * range) * (range * range)) : std::pow(range, -o.range_exponent);
      r.mean_power = gain_[ray.geom] * incidence * spreading * ray_gain_[i];
      r.range_bin = std::lround(r.range / o.range_resolution);
      r.doppler_bin = wrapBin(std::lround(r.radial_velocity / o.velocity_resolution), o.doppler_bins);
      r.azimuth_cell = std::lround(col_sin_[col] * half_channels);
      hits.push_back(r);
    }
  }
  const int ray_hits = static_cast<int>(hits.size());

  // 3. Angle cells: one candidate per occupied (range bin, Doppler bin, azimuth cell), carried by its
  //    strongest return; candidates of one range-Doppler cell are contiguous.
  const long half_doppler = o.doppler_bins / 2;
  std::vector<CellKey>& keys = keys_;
  keys.resize(hits.size());
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const Return& r = hits[i];
    keys[i].key = (static_cast<std::uint64_t>(r.range_bin) << 32) |
                  (static_cast<std::uint64_t>(r.doppler_bin + half_doppler) << 16) |
                  static_cast<std::uint64_t>(r.azimuth_cell + 0x8000);
    keys[i].power = r.mean_power;
    keys[i].index = static_cast<int>(i);
  }
  std::sort(keys.begin(), keys.end(), [](const CellKey& a, const CellKey& b) {
    if (a.key != b.key) return a.key < b.key;
    if (a.power != b.power) return a.power > b.power;
    return a.index < b.index;  // = ray order
  });
  std::vector<Return>& returns = returns_;
  returns.clear();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i == 0 || keys[i].key != keys[i - 1].key) returns.push_back(hits[static_cast<std::size_t>(keys[i].index)]);
  }
  const std::size_t n_candidates = returns.size();
  // Swerling I fluctuation.
  for (Return& r : returns) {
    r.power = r.mean_power;
    if (o.fluctuation) r.power *= rng_fluctuation_.exponential();
  }

  // 4. Detection: the indices of the candidates that become points, in candidate order.
  const double threshold = std::pow(10.0, 0.1 * o.cfar_threshold_db);
  std::vector<std::size_t>& detected = detected_;
  detected.clear();
  if (o.detector == RadarOptions::Detector::BinOccupancy) {
    for (std::size_t i = 0; i < returns.size(); ++i) {
      if (returns[i].power >= threshold) detected.push_back(i);
    }
  } else {
    const int nd = o.doppler_bins, nr = range_bins_, half = nd / 2;
    if (rd_map_.size() != static_cast<std::size_t>(nd) * nr) rd_map_.assign(static_cast<std::size_t>(nd) * nr, 1.0);
    auto at = [&](long db, long rb) -> double& {
      return rd_map_[static_cast<std::size_t>(db + half) * nr + static_cast<std::size_t>(rb)];
    };
    for (const Return& r : returns) at(r.doppler_bin, r.range_bin) += r.power;
    auto wrapD = [&](long db) { return wrapBin(db, nd); };
    for (std::size_t i = 0; i < returns.size();) {
      std::size_t j = i;
      while (j < returns.size() && returns[j].range_bin == returns[i].range_bin &&
             returns[j].doppler_bin == returns[i].doppler_bin) {
        ++j;
      }
      const long rb = returns[i].range_bin, db = returns[i].doppler_bin;
      const double cut = at(db, rb);
      // Range direction: CASO (smaller of the two one-sided averages), not cyclic: at the ends of the
      // range axis only the side that exists is used.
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
      bool pass = cut >= threshold * noise_r;
      if (pass && o.cfar_peak_grouping) {
        if (rb > 0 && at(db, rb - 1) > cut) pass = false;
        if (rb + 1 < nr && at(db, rb + 1) > cut) pass = false;
      }
      // Doppler direction: CA, cyclic.
      if (pass) {
        double sum = 0.0;
        for (int k = o.cfar_doppler_guard + 1; k <= o.cfar_doppler_guard + o.cfar_doppler_window; ++k) {
          sum += at(wrapD(db - k), rb) + at(wrapD(db + k), rb);
        }
        const double noise_d = o.cfar_doppler_window > 0 ? sum / (2.0 * o.cfar_doppler_window) : 1.0;
        pass = cut >= threshold * noise_d;
        if (pass && o.cfar_peak_grouping) {
          if (at(wrapD(db - 1), rb) > cut || at(wrapD(db + 1), rb) > cut) pass = false;
        }
      }
      if (pass) {
        // Angle estimation: the strongest azimuth cell, and the second if close enough.
        std::size_t first = i, second = returns.size();
        for (std::size_t k = i + 1; k < j; ++k) {
          if (returns[k].power > returns[first].power) {
            second = first;
            first = k;
          } else if (second == returns.size() || returns[k].power > returns[second].power) {
            second = k;
          }
        }
        detected.push_back(first);
        if (o.multi_object_ratio > 0.0 && second < returns.size() && returns[second].power >= threshold &&
            returns[second].power >= o.multi_object_ratio * o.multi_object_ratio * returns[first].power) {
          detected.push_back(second);
        }
      }
      i = j;
    }
    for (const Return& r : returns) at(r.doppler_bin, r.range_bin) = 1.0;  // back to thermal noise
  }

  struct Point {
    msg::RadarPoint point;
    RadarPointTruth truth;
  };
  std::vector<Point> points;
  points.reserve(returns.size() + 16);
  const double v_max = o.maxRadialVelocity();
  const double half_fft = 0.5 * o.angle_fft_bins;
  auto reportRange = [&](double r) {
    if (!o.quantize) return std::max(r, 0.0);
    return static_cast<double>(std::max(1L, std::lround(r / o.range_resolution))) * o.range_resolution;
  };
  auto reportAzimuth = [&](double az) {
    if (!o.quantize) return az;
    return std::asin(std::clamp(std::round(std::sin(az) * half_fft) / half_fft, -1.0, 1.0));
  };
  auto reportDoppler = [&](double v) {
    if (!o.quantize) return wrapVelocity(v, v_max);
    return static_cast<double>(wrapBin(std::lround(v / o.velocity_resolution), o.doppler_bins)) *
           o.velocity_resolution;
  };
  auto place = [](double range, double az, double el) {
    return Eigen::Vector3d(range * std::cos(el) * std::cos(az), range * std::cos(el) * std::sin(az),
                           range * std::sin(el));
  };
  // 5. Measurement errors of the detected points.
  for (const std::size_t index : detected) {
    const Return& r = returns[index];
    const double snr = 10.0 * std::log10(r.power);
    Point p;
    p.truth.source = r.actor >= 0 ? RadarPointSource::MovingActor : RadarPointSource::StaticSurface;
    p.truth.range = r.range;
    p.truth.azimuth = r.azimuth;
    p.truth.elevation = r.elevation;
    p.truth.radial_velocity = r.radial_velocity;
    p.truth.mean_snr_db = 10.0 * std::log10(r.mean_power);
    p.truth.geom = r.geom;
    p.truth.actor = r.actor;
    const double range = reportRange(r.range + rng_range_.gaussian(o.range_stddev));
    const double az = reportAzimuth(r.azimuth + rng_azimuth_.gaussian(o.azimuth_stddev));
    double el;
    if (o.elevation_outlier_fraction > 0.0 && rng_outlier_.bernoulli(o.elevation_outlier_fraction)) {
      p.truth.elevation_outlier = true;
      // Uniform over [-E, E] minus the band within min_error of the truth (by inverse transform).
      const double lo = std::max(-E, r.elevation - o.elevation_outlier_min_error);
      const double hi = std::min(E, r.elevation + o.elevation_outlier_min_error);
      const double below = std::max(0.0, lo + E), above = std::max(0.0, E - hi);
      const double x = rng_outlier_.uniform() * (below + above);
      el = x < below ? -E + x : hi + (x - below);
    } else {
      el = r.elevation + rng_elevation_.gaussian(o.elevation_stddev);
    }
    el = std::clamp(el, -0.5 * std::numbers::pi, 0.5 * std::numbers::pi);
    p.point.position = place(range, az, el);
    p.point.doppler = reportDoppler(r.radial_velocity + rng_doppler_.gaussian(o.doppler_stddev));
    p.point.intensity = snr;
    points.push_back(p);
  }
  const int detections = static_cast<int>(points.size());

  // 6. Spurious points: drawn by the caller (each source from its own stream), reported like detections.
  auto spurious = [&](RadarPointSource source, double range, double az, double el, double doppler,
                      double true_radial_velocity, double snr) {
    Point p;
    p.truth.source = source;
    p.truth.range = range;
    p.truth.azimuth = az;
    p.truth.elevation = el;
    p.truth.radial_velocity = true_radial_velocity;
    p.truth.mean_snr_db = snr;
    p.point.position = place(reportRange(range), reportAzimuth(az), el);
    p.point.doppler = reportDoppler(doppler);
    p.point.intensity = snr;
    return p;
  };
  {
    const int n = rng_clutter_.poisson(o.clutter_per_frame * clutter_multiplier_);
    for (int k = 0; k < n; ++k) {
      const double range = rng_clutter_.uniform(o.clutter_min_range, o.clutter_max_range);
      const double az = rng_clutter_.uniform(-A, A);
      const double el = rng_clutter_.uniform(-E, E);
      const double dop = rng_clutter_.gaussian(o.clutter_doppler_stddev);
      const double snr = o.cfar_threshold_db + rng_clutter_.uniform(0.0, 20.0);
      points.push_back(spurious(RadarPointSource::Clutter, range, az, el, dop, dop, snr));
    }
  }
  {
    const int n = rng_false_alarm_.poisson(o.false_alarms_per_frame * clutter_multiplier_);
    for (int k = 0; k < n; ++k) {
      const double range = rng_false_alarm_.uniform(o.min_range, o.max_range);
      const double az = rng_false_alarm_.uniform(-A, A);
      const double el = rng_false_alarm_.uniform(-E, E);
      const double dop = rng_false_alarm_.uniform(-v_max, v_max);
      const double snr = o.cfar_threshold_db + 3.0 * rng_false_alarm_.exponential();
      points.push_back(spurious(RadarPointSource::FalseAlarm, range, az, el, dop,
                                std::numeric_limits<double>::quiet_NaN(), snr));
    }
  }
  const int before_cap = static_cast<int>(points.size());

  // 7. Cap (strongest kept), then list by range and azimuth like the chip's range-major output.
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (points.size() > static_cast<std::size_t>(o.max_points)) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return points[a].point.intensity > points[b].point.intensity;
    });
    order.resize(static_cast<std::size_t>(o.max_points));
  }
  auto rangeOf = [&](std::size_t i) { return points[i].point.position.norm(); };
  auto azOf = [&](std::size_t i) { return std::atan2(points[i].point.position.y(), points[i].point.position.x()); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ra = rangeOf(a), rb = rangeOf(b);
    if (ra != rb) return ra < rb;
    return azOf(a) < azOf(b);
  });

  if (truth) {
    truth->t = t;
    truth->points.clear();
    truth->T_WR = T_WR;
    truth->v_W = v_W;
    truth->v_R = R_WR.transpose() * v_W;
    truth->rays = static_cast<int>(rays_.size());
    truth->ray_hits = ray_hits;
    truth->candidates = static_cast<int>(n_candidates);
    truth->detections = detections;
    truth->before_cap = before_cap;
    truth->candidate_geoms = candidate_geoms_;
    truth->dropout = dropout_;
  }
  if (dropout_) return out;
  out.points.reserve(order.size());
  for (const std::size_t i : order) {
    out.points.push_back(points[i].point);
    if (truth) truth->points.push_back(points[i].truth);
  }
  return out;
}

}  // namespace coral::sensors
