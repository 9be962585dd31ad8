#pragma once
// Synthetic single-chip FMCW radar (TI AWR1843BOOST-like, the Co-RaL robot's radar): a sparse 4-D point
// cloud (x, y, z, Doppler, SNR) in the radar frame, made by casting rays over the field of view.
//
// One frame (scan()):
//   1. Geometry. A grid of rays over +-azimuth_fov x +-elevation_fov (columns jittered in azimuth,
//      rays in elevation, within their grid cells, every frame) from the radar origin is intersected
//      with every geom but the robot's own (geom group 1): terrain (0), surroundings (2), actors (3);
//      invisible geoms (alpha 0) are skipped as mj_ray does. Broad phase: geoms whose bounding sphere or
//      box is out of range or outside the FoV are culled, the rest are binned by the azimuth/elevation
//      interval they cover and tested nearest first behind a ray/box test, so each ray meets only the
//      few geoms in its direction. Exact: the same hits as testing every ray against every geom (tests/test_radar.cpp).
//      [radar_raycast.cpp, radar_broad_phase.cpp, radar_hfield_cast.cpp]
//   2. Doppler of each hit: the radial velocity of the surface point relative to the sensor, positive
//      moving away: (v_target - v_sensor) . u, u the unit ray direction; v_sensor the world velocity of
//      the radar origin (mj_objectVelocity of the site plus the lever arm of the mount offset); v_target
//      zero for static geoms, the actor's scripted velocity (Actors::state) for actor geoms.
//   3. Mean SNR of each return from a radar-equation model (range, incidence angle from the surface
//      normal, reflectivity of what was hit, antenna taper); with `signal_levels`, the AWR1843's radar
//      equation for a surface patch per ray (radar_signal_levels.hpp). With `multipath`, each hit on a
//      target above the floor may add its ground-bounce image (radar_multipath.hpp). [radar_detection.cpp]
//   4. Resolution: returns are binned by (range bin, Doppler bin after wrapping, azimuth resolution
//      cell); each occupied bin is one candidate carried by its strongest return (a radar resolves bins,
//      not rays; elevation is not resolved by this antenna, so returns at different elevations in one
//      bin merge; with `cell_elevation` the candidate carries the complex sum of all of them on the two
//      antenna rows, radar_cell_elevation.hpp). Swerling I fluctuation of each candidate's power.
//   5. Detection (RadarOptions::detector): CFAR on the range-Doppler map as the TI demo does it (CASO
//      along range, CA along Doppler, 15 dB), one or two objects per detected cell by angle; or plain
//      bin occupancy over the threshold. Detection probability so falls with range and grazing angle,
//      and extended returns (floors) are thinned to their edges and strong parts. [radar_detection.cpp]
//   6. Errors: range, azimuth, Doppler noise; poor elevation with a fraction of elevation outliers (or,
//      with `cell_elevation`, the elevation of the cell's two antenna rows with their thermal noise);
//      quantisation to the reported grid; Doppler wrapped into [-v_max, v_max). [radar_errors.cpp]
//   7. Spurious points: near-range clutter with near-zero Doppler, false alarms anywhere.
//   8. Cap: the max_points strongest are kept; points are listed by range, then azimuth.
// The three mechanisms (RadarOptions::cell_elevation, multipath, signal_levels) are the scenario's
// radar_cell_elevation, radar_multipath and radar_signal_levels (sim/error_mechanisms.hpp); with all three
// off the radar gives the earlier model's bits, draw for draw (tests/test_radar_golden.cpp).
// A point's intensity is its SNR over thermal noise in dB (after fluctuation): the strength of its azimuth
// cell's return (a detected range-Doppler cell sums several cells, so it may be a few dB under the
// CFAR threshold).
// Faults: setDropout(true) gives empty frames; setExtraClutter(k) multiplies clutter and false-alarm
// rates by k.
//
// The radar only reads mjData: it uses the kinematics there (site_xpos/xmat, geom_xpos/xmat, cvel) as
// computed by the last mj_forward or mj_step1/mj_step, and `t` for the actors' velocities.
//
// Randomness: one std::mt19937_64 per noise source (sensors/noise.hpp), seeded from (seed, source name):
// the same seed gives the same bits; other sensors never share these streams.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "messages/messages.hpp"
#include "messages/run_folder.hpp"
#include "sensors/noise.hpp"
#include "sensors/radar_cell_elevation.hpp"
#include "sensors/radar_options.hpp"
#include "sim/actors.hpp"

namespace coral::sensors {

// What produced a radar point (ground truth, never in the message): radar_truth.csv's enum, owned by the
// run folder (messages/run_folder.hpp). A Multipath point's truth geometry is the image's (range = the
// bounced path's length, direction = the image's; sensors/radar_multipath.hpp).
using msg::RadarPointSource;

struct RadarPointTruth {
  RadarPointSource source = RadarPointSource::StaticSurface;
  // Its elevation was drawn from the outlier model (or, with cell_elevation, is off its carrying return's
  // by more than elevation_outlier_min_error).
  bool elevation_outlier = false;
  // True geometry in the radar frame (of the return that carried the detection). For clutter and false
  // alarms, the values they were generated with (before noise and quantisation).
  double range = 0.0;      // m
  double azimuth = 0.0;    // rad, atan2(y, x)
  double elevation = 0.0;  // rad, asin(z / range)
  // True radial velocity (m/s, + moving away, not wrapped, not quantised). Clutter: the value it was
  // generated with; false alarms: NaN (there is no target).
  double radial_velocity = 0.0;
  double mean_snr_db = 0.0;  // of the model, before fluctuation
  int geom = -1;             // MuJoCo geom that was hit (-1 for clutter and false alarms)
  int actor = -1;            // index into sim::Actors of that geom's actor, or -1
};

struct RadarTruth {
  double t = 0.0;
  std::vector<RadarPointTruth> points;  // parallel to RadarScan::points
  Eigen::Isometry3d T_WR = Eigen::Isometry3d::Identity();  // radar pose in the world
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // world velocity of the radar origin, world frame
  Eigen::Vector3d v_R = Eigen::Vector3d::Zero();  // the same in the radar frame
  // Frame statistics.
  int rays = 0;                   // rays cast
  int ray_hits = 0;               // rays that hit something within [min_range, max_range]
  int candidates = 0;             // occupied (range, Doppler, azimuth-cell) bins
  int detections = 0;             // detected returns (before spurious points and the cap)
  int before_cap = 0;             // all points before the cap (detections + clutter + false alarms)
  int candidate_geoms = 0;        // geoms that survived the broad phase (all eligible geoms without it)
  bool dropout = false;
};

// One ray of the last frame (for tests and debugging).
struct RadarRay {
  Eigen::Vector3d dir_R = Eigen::Vector3d::UnitX();  // unit direction, radar frame
  Eigen::Vector3d dir_W = Eigen::Vector3d::UnitX();  // unit direction, world frame
  double distance = -1.0;  // m to the nearest hit within max_range, or -1
  int geom = -1;           // geom hit, or -1
};

class Radar {
 public:
  // `actors` must outlive the radar and be bound to `m` (sim::World does that). Throws
  // std::invalid_argument on bad options or a missing site.
  Radar(const mjModel* m, const sim::Actors& actors, RadarOptions options, std::uint64_t seed);

  // One frame at simulation time t from the state in d. `truth` (optional) receives the ground truth of
  // every point, parallel to the returned points.
  msg::RadarScan scan(const mjData* d, double t, RadarTruth* truth = nullptr);

  // Faults (wired by the scenario): no points at all while set; clutter and false-alarm rates times k
  // (k >= 0; 1 is normal).
  // Neither changes the random streams of the other sources (a dropout frame still draws its noise).
  void setDropout(bool dropout) { dropout_ = dropout; }
  bool dropout() const { return dropout_; }
  void setExtraClutter(double rate_multiplier) { clutter_multiplier_ = std::max(0.0, rate_multiplier); }
  double extraClutter() const { return clutter_multiplier_; }

  const RadarOptions& options() const { return options_; }
  double period() const { return 1.0 / options_.rate_hz; }
  int siteId() const { return site_; }
  // Pose of the radar frame in the frame of the site's body (for the robot: the trunk, T_BR).
  const Eigen::Isometry3d& extrinsic() const { return T_body_R_; }
  // Pose of the radar frame in the world from d (site pose composed with the mount).
  Eigen::Isometry3d pose(const mjData* d) const;
  // World velocity of the radar origin (m/s, world frame).
  Eigen::Vector3d velocity(const mjData* d) const;

  // Rays of the last frame, row-major by elevation row then azimuth column.
  const std::vector<RadarRay>& lastRays() const { return rays_; }
  int rayColumns() const { return cols_; }
  int rayRows() const { return rows_; }

  // Height field cells per block side (for skipping rays passing above).
  static constexpr int kHfieldBlock = 8;

 private:
  struct Candidate {
    int geom;
    int span;     // index into spans_
    double near;  // lower bound of the distance to any point of the geom (m)
  };
  // A geom that survived the broad phase, the ray cells its bounding sphere covers and its world
  // axis-aligned bounding box (unbounded for planes).
  struct Span {
    int geom;
    double near;
    int c0, c1, r0, r1;
    Eigen::Vector3d lo, hi;
  };
  // A ray hit (or a ground-bounce image of one) turned into a candidate detection.
  struct Return {
    int ray = -1;
    int geom = -1;
    int actor = -1;
    bool multipath = false;  // a ground-bounce image (sensors/radar_multipath.hpp)
    double range = 0.0, azimuth = 0.0, elevation = 0.0;
    double radial_velocity = 0.0;
    double mean_power = 0.0;  // linear, thermal noise = 1
    double power = 0.0;       // after fluctuation
    long range_bin = 0, doppler_bin = 0, azimuth_cell = 0;
    Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  // surface normal at the hit (world, facing the ray)
    int cell_begin = 0, cell_end = 0;  // the cell's returns: keys_[cell_begin, cell_end) (candidates only)
  };
  struct CellKey {
    std::uint64_t key;  // range bin, Doppler bin, azimuth cell
    double power;
    int index;
  };
  // What a geom's surface is, for its reflectivity.
  enum class Surface { Terrain, Structure, Vehicle, Pedestrian };
  struct Point {
    msg::RadarPoint point;
    RadarPointTruth truth;
  };

  // Set-up (radar.cpp, radar_model.cpp).
  static void validate(const RadarOptions& o);
  void buildGeomTables(const sim::Actors& actors);
  void buildMeshPlanes();
  void buildHfieldMaxima();
  void buildSignalLevels();

  // Stage 1, geometry (radar_raycast.cpp, radar_broad_phase.cpp, radar_hfield_cast.cpp).
  // Distance along the unit ray (pnt, vec) to the geom, or -1: mju_rayGeom for primitives, our own
  // exact casts for height fields (a cell walk along the ray, nearest first, instead of testing every
  // cell of the ray's bounding rectangle) and convex meshes (plane clipping), mj_rayMesh otherwise.
  double intersect(const mjData* d, int geom, const mjtNum pnt[3], const mjtNum vec[3]) const;
  double rayHfield(const mjData* d, int geom, const mjtNum pnt[3], const mjtNum vec[3]) const;
  double rayConvexMesh(const mjData* d, int geom, const mjtNum pnt[3], const mjtNum vec[3]) const;
  Eigen::Vector3d normal(const mjData* d, int geom, const Eigen::Vector3d& p_W,
                         const Eigen::Vector3d& u_W) const;
  Eigen::Vector3d hfieldNormal(int geom, const Eigen::Vector3d& p) const;
  Eigen::Vector3d meshNormal(int geom, const Eigen::Vector3d& p, const Eigen::Vector3d& u) const;
  void makeRays(const Eigen::Matrix3d& R_WR);
  void worldBox(const mjData* d, int geom, Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;
  bool spanOf(const mjData* d, int geom, const Eigen::Vector3d& c_R, const Eigen::Matrix3d& R_RW, Span& span) const;
  int columnOf(double az) const;
  int rowOf(double el) const;
  void buildCandidateLists();
  int nearestInCell(const mjData* d, const Eigen::Vector3d& p, const Eigen::Vector3d& u, std::size_t cell,
                    double& best, double limit = std::numeric_limits<double>::infinity()) const;
  int nearestOfAll(const mjData* d, const Eigen::Vector3d& p, const Eigen::Vector3d& u, double& best) const;
  void castBroadPhase(const mjData* d, const Eigen::Vector3d& p_WR, const Eigen::Matrix3d& R_WR);
  void castBruteForce(const mjData* d, const Eigen::Vector3d& p_WR);
  Eigen::Vector3d targetVelocity(const mjData* d, int geom, const Eigen::Vector3d& p_W, double t) const;

  // Stages 2-4 (radar_detection.cpp).
  double meanPower(int geom, double range, double cos_incidence, double antenna_gain) const;
  void collectReturns(const mjData* d, const Eigen::Vector3d& p_WR, const Eigen::Vector3d& v_W, double t);
  void resolveCells();
  void detect();
  bool cfarPasses(long range_bin, long doppler_bin, double cut) const;
  void pickAngles(std::size_t first, std::size_t end, double threshold);
  // Ground multipath (radar_multipath.cpp): images of the frame's direct hits, appended to hits_.
  void addGroundImages(const mjData* d, const Eigen::Isometry3d& T_WR, const Eigen::Vector3d& v_W, double t);
  double groundHeightBelow(const mjData* d, const Eigen::Vector3d& p_W) const;
  // Stages 5-7 (radar_errors.cpp).
  void measure();
  double measuredElevation(const Return& r, RadarPointTruth& truth);
  ElevationChannels cellChannels(const Return& candidate);
  void addSpurious();
  void capAndOrder();

  const mjModel* m_;
  const sim::Actors& actors_;
  RadarOptions options_;
  int site_ = -1;
  Eigen::Isometry3d T_site_R_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_body_R_ = Eigen::Isometry3d::Identity();
  int cols_ = 0, rows_ = 0;
  double col_step_ = 0.0, row_step_ = 0.0;

  // Per geom, fixed for the model.
  std::vector<int> eligible_;            // geoms the radar can see
  std::vector<int> terrain_geoms_;       // ... of them, the terrain (group 0): where the ground bounces
  std::vector<Surface> surface_;         // per geom (all geoms)
  std::vector<double> reflectivity_db_;  // per geom (all geoms)
  std::vector<double> gain_;             // per geom: 10^((snr_at_1m_db + reflectivity) / 10)
  std::vector<int> actor_of_geom_;       // per geom: actor index or -1
  std::vector<double> bound_radius_;     // per geom: bounding sphere radius about geom_xpos (0 = plane)
  std::vector<Eigen::Vector3d> box_center_, box_half_;  // per geom: bounding box in the geom frame
  // Per mesh: its face planes (n, d with n unit and outward, n . x <= d inside) when it is convex,
  // else empty (then mj_rayMesh is used).
  std::vector<std::vector<Eigen::Vector4d>> mesh_planes_;
  std::vector<std::vector<float>> hfield_cell_max_;   // per height field: max corner height per cell
  std::vector<std::vector<float>> hfield_block_max_;  // ... and per block of 8 x 8 cells
  // Exponents of the signal model in use (RadarOptions' own, or the radar equation's of a surface patch
  // when signal_levels is on).
  double range_exponent_ = 4.0, incidence_exponent_ = 2.0;
  // The antenna's gain is exp(taper_ ((az / azimuth_fov)^2 + (el / elevation_fov)^2)) (RadarOptions).
  double taper_ = 0.0;

  bool dropout_ = false;
  double clutter_multiplier_ = 1.0;

  // One stream per noise source.
  NoiseStream rng_jitter_, rng_fluctuation_, rng_range_, rng_azimuth_, rng_elevation_, rng_outlier_,
      rng_doppler_, rng_false_alarm_, rng_clutter_, rng_cell_phase_, rng_cell_noise_;

  // Work buffers reused between frames.
  std::vector<RadarRay> rays_;
  std::vector<Span> spans_;
  std::vector<Candidate> candidates_;
  std::vector<int> cell_start_, cell_fill_;
  std::vector<Return> hits_, returns_;
  std::vector<CellKey> keys_;
  std::vector<double> col_az_, col_cos_, col_sin_, col_gain_;  // per ray column
  std::vector<double> ray_el_;                                 // per ray
  std::vector<std::size_t> detected_;
  std::vector<double> rd_map_;  // range-Doppler power map, doppler-major
  std::vector<Point> points_;
  std::vector<std::size_t> order_;
  int range_bins_ = 0;
  int candidate_geoms_ = 0;
  int ray_hits_ = 0;    // direct hits of the frame (hits_ holds them first, then their ground images)
  int detections_ = 0;  // points_ that are detections (the rest are spurious)
};

}  // namespace coral::sensors
