// Stage 1 of a radar frame (sensors/radar.hpp): the ray grid, the broad phase and the exact casts
// against MuJoCo's geom types, and the surface normal at a hit.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sensors/radar.hpp"
#include "sensors/radar_math.hpp"

namespace coral::sensors {
namespace {

using radar_math::mat3;
using radar_math::rayTriangle;
using radar_math::vec3;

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

}  // namespace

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

// Height-field normal at p (geom frame): the triangle's, or the base box's on a side or the bottom.
Eigen::Vector3d Radar::hfieldNormal(int g, const Eigen::Vector3d& p) const {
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
  double ax, ay;
  if (fx >= fy) {
    ax = h10 - h00;
    ay = h11 - h10;
  } else {
    ax = h11 - h01;
    ay = h01 - h00;
  }
  const double z = h00 + ax * fx + ay * fy;
  const bool inside = std::abs(p.x()) <= hs[0] + 1e-9 && std::abs(p.y()) <= hs[1] + 1e-9;
  if (inside && std::abs(p.z() - z) <= 1e-6 + 1e-6 * hs[2]) return Eigen::Vector3d(-ax / dx, -ay / dy, 1.0);
  return boxNormal(p, Eigen::Vector3d(-hs[0], -hs[1], -hs[3]), Eigen::Vector3d(hs[0], hs[1], hs[2]));
}

// Mesh normal at p (geom frame): the face plane it lies on (convex), else the face the ray (u, geom
// frame) meets first.
Eigen::Vector3d Radar::meshNormal(int g, const Eigen::Vector3d& p, const Eigen::Vector3d& u) const {
  const int mesh = m_->geom_dataid[g];
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double best = std::numeric_limits<double>::infinity();
  if (!mesh_planes_[mesh].empty()) {
    for (const Eigen::Vector4d& pl : mesh_planes_[mesh]) {
      const double gap = std::abs(pl.head<3>().dot(p) - pl[3]);
      if (gap < best) {
        best = gap;
        n = pl.head<3>();
      }
    }
    return n;
  }
  const Eigen::Vector3d o = p - u * 1.0;  // 1 m back
  const float* vert = m_->mesh_vert + 3 * m_->mesh_vertadr[mesh];
  const int* face = m_->mesh_face + 3 * m_->mesh_faceadr[mesh];
  auto vertex = [&](int i) { return Eigen::Vector3d(vert[3 * i], vert[3 * i + 1], vert[3 * i + 2]); };
  for (int f = 0; f < m_->mesh_facenum[mesh]; ++f) {
    const Eigen::Vector3d a = vertex(face[3 * f]), b = vertex(face[3 * f + 1]), cc = vertex(face[3 * f + 2]);
    const double x = rayTriangle(o, u, a, b, cc);
    // Closest to the hit (at x = 1 m along this shifted ray).
    if (x >= 0.0 && std::abs(x - 1.0) < best) {
      best = std::abs(x - 1.0);
      n = (b - a).cross(cc - a);
    }
  }
  return n;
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
    case mjGEOM_ELLIPSOID:
      n = Eigen::Vector3d(p.x() / (s[0] * s[0]), p.y() / (s[1] * s[1]), p.z() / (s[2] * s[2]));
      break;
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
    case mjGEOM_HFIELD: n = hfieldNormal(g, p); break;
    case mjGEOM_MESH: n = meshNormal(g, R.transpose() * (p_W - c), R.transpose() * u_W); break;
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
  // separable (column factor here, elevation factor for the rays that hit, in collectReturns).
  for (int c = 0; c < cols_; ++c) {
    const double j = o.ray_jitter ? rng_jitter_.uniform() : 0.5;
    col_az_[c] = -o.azimuth_fov + (c + j) * col_step_;
    col_cos_[c] = std::cos(col_az_[c]);
    col_sin_[c] = std::sin(col_az_[c]);
    const double a = col_az_[c] / o.azimuth_fov;
    col_gain_[c] = std::exp(taper_ * a * a);
  }
  // Elevation per ray (so that a floor is sampled at many ranges in one frame), within its row's cell.
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols_ + c;
      const double j = o.ray_jitter ? rng_jitter_.uniform() : 0.5;
      const double el = -o.elevation_fov + (r + j) * row_step_;
      ray_el_[i] = el;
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

int Radar::nearestOfAll(const mjData* d, const Eigen::Vector3d& p, const Eigen::Vector3d& u, double& best) const {
  const mjtNum pnt[3] = {p.x(), p.y(), p.z()};
  const mjtNum vec[3] = {u.x(), u.y(), u.z()};
  best = std::numeric_limits<double>::infinity();
  int best_geom = -1;
  for (const int g : eligible_) {
    const double x = intersect(d, g, pnt, vec);
    if (x >= 0.0 && (x < best || (x == best && g < best_geom))) {
      best = x;
      best_geom = g;
    }
  }
  return best_geom;
}

void Radar::castBruteForce(const mjData* d, const Eigen::Vector3d& p_WR) {
  candidate_geoms_ = static_cast<int>(eligible_.size());
  for (RadarRay& ray : rays_) {
    double best;
    const int best_geom = nearestOfAll(d, p_WR, ray.dir_W, best);
    if (best_geom >= 0 && best <= options_.max_range) {
      ray.distance = best;
      ray.geom = best_geom;
    }
  }
}

}  // namespace coral::sensors
