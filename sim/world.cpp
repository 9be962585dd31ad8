// World building: one MJCF document generated from the scenario, compiled through a MuJoCo VFS
// together with the robot's MJCF.
//
// Terrain (group 0, priority 1 so that the terrain's friction, solref and solimp are the ones used in
// foot contacts, condim 3):
//   - a base plane 2 cm below the lowest terrain point (lowest route height minus the roughest trail's
//     roughness), so that feet standing on the route touch only the route's own pieces and a friction
//     patch is never mixed with the plane's friction;
//   - every route piece a solid, the full route width wide, from 0.1 m below the base plane up to its
//     walking surface. Only its top 0.5 m collides (static contact bits, in tiles at most 4 m
//     long); the fill below is drawn and hit by rays but does not collide (contype = conaffinity = 0),
//     which keeps MuJoCo's collision work small. Straights are boxes; stairs one box per tread; ramps a
//     tilted slab whose top face is the ramp surface, over a tilted fill and a filler up to the ramp's
//     low end; turns overlapping boxes (at most 10 degrees each, the first aligned with the turn's entry
//     and the last with its exit so that none pokes past the turn's ends) that are invisible (alpha 0:
//     not drawn, not hit by mj_ray) because their overlapping tops would flicker, under exact tiles of
//     the arc (3-degree convex mesh prisms, not colliding) that are drawn and hit by rays at the same
//     height; graded turns (spirals) the same with boxes tilted along the arc, each short enough that
//     its plane stays within kSpiralSeam of the helicoid, and sloping 1-degree tiles; trails one MuJoCo
//     height field each (grid at most 8 cm and wavelength / 8), and ramps with a cross_grade too (their
//     twisted ends are no plane); stairs with open risers a floor at the flight's lower end under treads
//     kOpenTreadThickness thick;
//   - pieces are split at ground patch boundaries, each with its own friction / softness;
//   - a pad of 1.5 m before the start and after the end of the route (the robot's hind feet stand
//     behind s = 0), left out when the route is a loop that closes on its start.
// Trail height fields: the mean surface (the route's grade) plus smooth value noise of peak amplitude
// `roughness` on a square lattice of spacing `wavelength`, quintic-interpolated, tapered to zero over
// the first and last min(1 m, length / 4); lattice values come from std::mt19937_64 seeded with the
// scenario seed mixed with the segment index (bit-for-bit deterministic).
// Surroundings are group-2 static geoms (they collide with the robot); walls and ceilings along turns are
// exact convex mesh tiles of the arc. Actors are group-3 mocap bodies.
// Bodies (see MjcfBuilder::openSegmentBody): the plane in the world body, colliding static geoms in one static
// body per route segment ("static_segK", "static_segK_hfield"), drawn-only geoms in "static_drawn",
// parked cars in "parkedN", actors in "actor_N". Static geoms never collide with each other: their
// contype bit (kStaticContype) is in no static geom's conaffinity, while the robot's contype is
// (sim/geom_groups.hpp). Excludes of each static body against those MuJoCo's broad phase could pair it with
// only save MuJoCo the pair tests (MjcfBuilder::overlapExcludes); one per pair of static bodies cost a load
// time quadratic in their number: 53 s for 400 segments.
#include "sim/world.hpp"

#include "sim/mujoco_messages.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

namespace coral::sim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPlaneBelowTerrain = 0.02;  // m, base plane below the lowest terrain point
constexpr double kBelowBase = 0.1;           // m, terrain solids reach this far below the base plane
constexpr double kTurnPiece = 10.0 * kPi / 180.0;  // rad, largest arc per turn box
constexpr double kTurnTile = 3.0 * kPi / 180.0;    // rad, largest arc per drawn turn tile (chord error
                                                   // 0.34 mm per metre of radius)
constexpr double kSlopePiece = 0.5;          // m, longest wall/ceiling piece along ramps and trails
constexpr double kPadLength = 1.5;           // m, terrain before the start and after the end
constexpr double kSlabDepth = 0.5;           // m, depth of the colliding top layer of terrain solids (>= 2 stair rises)
constexpr double kTileLength = 4.0;          // m, longest colliding terrain tile along the route
constexpr double kFootPenetration = 0.0005;  // m, initial foot penetration (so the feet are in contact)
// m, grid of a cross-graded ramp's height field (a trail's is trailGridSpacing, sim/scenario.hpp)
constexpr double kRampHfieldStep = 0.08;
// Bodies of a world: MuJoCo 2.2's broad phase pairs them on mjData's stack, nbody^2 / 2 numbers (8 M, 64 MB
// at the limit; a route of 1000 segments has about 1020 bodies).
constexpr std::size_t kMaxBodies = 4000;
// m, added to the distance within which two static bodies are excluded against each other (their enclosing
// spheres' test in MjcfBuilder::overlapExcludes): MuJoCo grows its boxes by the geoms' margins, and an
// exclude too many costs nothing.
constexpr double kExcludeMargin = 0.5;
constexpr const char* kDrawnBody = "static_drawn";  // the body of the geoms that are drawn and never collide
constexpr std::size_t kRobotBodies = 17;  // trunk, 4 x (hip, thigh, shank), imu_mount and a margin
constexpr double kSpiralSeam = 0.002;        // m, largest step between neighbouring tilted boxes of a spiral
constexpr double kSpiralStrip = 0.5;         // m, widest strip of a spiral's boxes across the route
constexpr double kSpiralTile = 1.0 * kPi / 180.0;  // rad, largest arc per drawn tile of a spiral (its twist)
// m, treads of stairs with open risers: a timber or steel-grating tread is 40-50 mm thick (assumed, no code
// sets it); with a 0.16 m rise the gap is 0.11 m, about the 102 mm sphere of IRC R311.7.5.1.
constexpr double kOpenTreadThickness = 0.05;
// Static bodies do not move, but MuJoCo still wants a mass for a body whose geoms have none (height
// fields); a token one keeps the compiler from deriving tonnes from the terrain's volume.
constexpr const char* kStaticInertial = "      <inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-6 1e-6 1e-6\"/>\n";

const char* const kLegs[] = {"FL", "FR", "HL", "HR"};
constexpr double kStandHipX = 0.0;
constexpr double kStandHipY = 0.745;
constexpr double kStandKnee = -1.49;

[[noreturn]] void fail(const Scenario& sc, const SourceMark& mark, const std::string& key,
                       const std::string& message) {
  std::ostringstream o;
  o << sc.file;
  if (mark.line > 0) o << ':' << mark.line << ':' << mark.column;
  o << ": ";
  if (!key.empty()) o << "key '" << key << "': ";
  o << message;
  throw ScenarioError(o.str());
}

std::string num(double v) {
  std::ostringstream o;
  o.precision(10);
  o << (std::abs(v) < 1e-12 ? 0.0 : v);
  return o.str();
}
std::string v3(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string quat(double yaw, double pitch = 0.0) {
  const Eigen::Quaterniond q =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY());
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// A box's footprint: centre, half extents along its own x (yaw direction) and y, yaw; `along` is the
// segment's arc length u at the centre's place along the route (for the surface height of graded turns).
struct Footprint {
  Eigen::Vector2d centre;
  double hx = 0.0, hy = 0.0, yaw = 0.0;
  double along = 0.0;
};

// One segment's geometry in the world, reconstructed from the route.
struct SegmentFrame {
  const Segment* seg = nullptr;
  int index = 0;
  Eigen::Vector2d p0;  // start point (xy)
  double z0 = 0.0;     // surface height at the start, before any riser
  double h0 = 0.0;     // heading at the start
  Eigen::Vector2d t0, n0;
  Eigen::Vector2d centre;  // turns
  double sgn = 1.0;        // turns: +1 left, -1 right
  // Cross-graded ramps: tan of the cross slope where the segment starts and ends (it twists from these to
  // its own over the first and last `twist` metres).
  double cross_start = 0.0, cross_end = 0.0, twist = 0.0;

  SegmentFrame(const Route& route, const Segment& s, int i) : seg(&s), index(i) {
    const RoutePoint rp = route.at(s.s0);
    p0 = rp.position.head<2>();
    h0 = rp.heading;
    z0 = rp.position.z();
    if (s.type == SegmentType::Stairs) z0 -= (s.up ? 1.0 : -1.0) * s.rise;  // at(s0) is the first tread
    t0 = Eigen::Vector2d(std::cos(h0), std::sin(h0));
    n0 = Eigen::Vector2d(-t0.y(), t0.x());
    if (s.type == SegmentType::Turn) {
      sgn = s.angle > 0.0 ? 1.0 : -1.0;
      centre = p0 + sgn * s.radius * n0;
    }
  }

  int tread(double u) const {
    return std::min(seg->steps, static_cast<int>(std::floor(u / seg->run + 1e-9)) + 1);
  }
  // Mean walking surface height at u along the segment (stairs: the tread).
  double surface(double u) const {
    switch (seg->type) {
      case SegmentType::Stairs: return z0 + (seg->up ? 1.0 : -1.0) * seg->rise * tread(u);
      case SegmentType::Ramp:
      case SegmentType::Trail: return z0 + u * std::tan(seg->grade);
      case SegmentType::Turn: return seg->grade == 0.0 ? z0 : z0 + u * std::tan(seg->grade);
      default: return z0;
    }
  }
  bool crossGraded() const { return seg->type == SegmentType::Ramp && seg->cross_grade != 0.0; }
  // tan of the cross slope at u: the ramp's own, twisting (smoothstep) from the joints' at its ends.
  double crossSlope(double u) const {
    const double own = std::tan(seg->cross_grade);
    const double a = std::clamp(u / twist, 0.0, 1.0), b = std::clamp((seg->length - u) / twist, 0.0, 1.0);
    auto blend = [](double from, double to, double x) { return from + (to - from) * x * x * (3.0 - 2.0 * x); };
    return u < seg->length - u ? blend(cross_start, own, a) : blend(cross_end, own, b);
  }
  // Walking surface height at u and lateral offset lat (+ left): the centre line's, tilted across on a
  // cross-graded ramp.
  double surface(double u, double lat) const {
    return crossGraded() ? surface(u) + lat * crossSlope(u) : surface(u);
  }
  // Largest angle a turn's box over radii [rho_lo, rho_hi] may span. A spiral's box is tilted along its
  // tangent by the helicoid's slope at its mid radius rm, R tan(grade) / rm; at radius rm +- hs and
  // tangential distance t (up to (rm + hs) * angle) it is off the helicoid by R tan(grade) t hs / (rm (rm - hs)),
  // kept within half of kSpiralSeam.
  double turnPiece(double rho_lo, double rho_hi) const {
    if (seg->grade == 0.0) return kTurnPiece;
    const double rm = 0.5 * (rho_lo + rho_hi), hs = std::max(1e-6, 0.5 * (rho_hi - rho_lo));
    const double slope = seg->radius * std::abs(std::tan(seg->grade));
    return std::min(kTurnPiece, 0.5 * kSpiralSeam * rm * std::max(rm - hs, 1e-3) / (slope * hs * (rm + hs)));
  }

  // Box footprints covering the band [ua, ub] x [lat_lo, lat_hi] (lateral + left) of this segment.
  // Returns false when the band crosses the centre of a turn, unless clamp_inner, which then cuts the
  // band at the centre.
  bool footprints(double ua, double ub, double lat_lo, double lat_hi, std::vector<Footprint>& out,
                  bool clamp_inner = false) const {
    if (seg->type != SegmentType::Turn) {
      const Eigen::Vector2d c = p0 + 0.5 * (ua + ub) * t0 + 0.5 * (lat_lo + lat_hi) * n0;
      out.push_back({c, 0.5 * (ub - ua), 0.5 * (lat_hi - lat_lo), h0, 0.5 * (ua + ub)});
      return true;
    }
    const double R = seg->radius;
    // Radius about the turn centre of the band's edges: lateral + left, the centre is on the left of
    // a left turn.
    const double rho_lo = sgn > 0 ? R - lat_hi : R + lat_lo;
    const double rho_hi = sgn > 0 ? R - lat_lo : R + lat_hi;
    if (rho_lo < -1e-9 && !clamp_inner) return false;
    const double phi_a = ua / R, phi_b = ub / R;
    const double piece = turnPiece(std::max(0.0, rho_lo), rho_hi);
    const double rho_mid = 0.5 * (std::max(0.0, rho_lo) + rho_hi);
    const int n = std::max(2, static_cast<int>(std::ceil((phi_b - phi_a) / piece)));
    for (int k = 0; k < n; ++k) {
      const double fa = phi_a + (phi_b - phi_a) * k / n;
      const double fb = phi_a + (phi_b - phi_a) * (k + 1) / n;
      const double alpha = k == 0 ? fa : k == n - 1 ? fb : 0.5 * (fa + fb);
      const double dmin = fa - alpha, dmax = fb - alpha;
      // Bounding box of the annular sector in the frame (tangent, outward radial) at alpha.
      double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
      for (double rho : {rho_lo, rho_hi}) {
        for (double d : {dmin, dmax}) {
          tmin = std::min(tmin, rho * std::sin(d));
          tmax = std::max(tmax, rho * std::sin(d));
        }
      }
      const double rmin = std::max(0.0, rho_lo) * std::min(std::cos(dmin), std::cos(dmax));
      const double rmax = (dmin <= 0.0 && dmax >= 0.0) ? rho_hi : rho_hi * std::max(std::cos(dmin), std::cos(dmax));
      const double h = h0 + sgn * alpha;
      const Eigen::Vector2d t(std::cos(h), std::sin(h));
      const Eigen::Vector2d e = sgn * Eigen::Vector2d(std::sin(h), -std::cos(h));  // outward radial
      const Eigen::Vector2d c = centre + 0.5 * (rmin + rmax) * e + 0.5 * (tmin + tmax) * t;
      out.push_back({c, 0.5 * (tmax - tmin), 0.5 * (rmax - rmin), h, R * (alpha + 0.5 * (tmin + tmax) / rho_mid)});
    }
    return true;
  }
};

// Corners (xy) of the convex quadrilaterals that tile a turn's band exactly: inner start, outer start,
// outer end, inner end, pieces of at most `max_angle` with chords for arcs.
// `spans`, when given, receives each quad's arc lengths (u at its start and end).
using Quad = std::array<Eigen::Vector2d, 4>;
std::vector<Quad> arcQuads(const SegmentFrame& f, double ua, double ub, double lat_lo, double lat_hi,
                           double max_angle, std::vector<std::pair<double, double>>* spans = nullptr) {
  const double R = f.seg->radius;
  const double rho_lo = std::max(0.0, f.sgn > 0 ? R - lat_hi : R + lat_lo);
  const double rho_hi = f.sgn > 0 ? R - lat_lo : R + lat_hi;
  const double phi_a = ua / R, phi_b = ub / R;
  const int n = std::max(1, static_cast<int>(std::ceil((phi_b - phi_a) / max_angle)));
  auto point = [&](double phi, double rho) {
    const double h = f.h0 + f.sgn * phi;
    return Eigen::Vector2d(f.centre + rho * f.sgn * Eigen::Vector2d(std::sin(h), -std::cos(h)));
  };
  std::vector<Quad> out;
  for (int k = 0; k < n; ++k) {
    const double fa = phi_a + (phi_b - phi_a) * k / n, fb = phi_a + (phi_b - phi_a) * (k + 1) / n;
    out.push_back({point(fa, rho_lo), point(fa, rho_hi), point(fb, rho_hi), point(fb, rho_lo)});
    if (spans) spans->emplace_back(R * fa, R * fb);
  }
  return out;
}

// Smooth value noise on a lattice, values in [-1, 1].
class ValueNoise {
 public:
  ValueNoise(std::uint64_t seed, double length, double width, double wavelength)
      : lambda_(wavelength), half_width_(0.5 * width) {
    nx_ = static_cast<int>(std::ceil(length / wavelength)) + 2;
    ny_ = static_cast<int>(std::ceil(width / wavelength)) + 2;
    std::mt19937_64 rng(seed);
    values_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (double& v : values_) v = static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0;
  }
  double operator()(double u, double lat) const {
    const double gx = std::max(0.0, u / lambda_), gy = std::max(0.0, (lat + half_width_) / lambda_);
    const int i = std::min(nx_ - 2, static_cast<int>(gx));
    const int j = std::min(ny_ - 2, static_cast<int>(gy));
    const double fx = fade(std::clamp(gx - i, 0.0, 1.0)), fy = fade(std::clamp(gy - j, 0.0, 1.0));
    auto at = [&](int a, int b) { return values_[static_cast<std::size_t>(b) * nx_ + a]; };
    const double v0 = at(i, j) + fx * (at(i + 1, j) - at(i, j));
    const double v1 = at(i, j + 1) + fx * (at(i + 1, j + 1) - at(i, j + 1));
    return v0 + fy * (v1 - v0);
  }

 private:
  static double fade(double f) { return f * f * f * (f * (6.0 * f - 15.0) + 10.0); }
  double lambda_, half_width_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> values_;
};

struct HeightField {
  std::string name;
  int nrow = 0, ncol = 0;
  std::vector<float> data;  // row-major, row r at local y = -hy + r * 2 hy / (nrow - 1), column c along x
};

struct Material {
  double friction = 1.0;
  bool soft = false;
  std::string look = "route";
};

// Progress of a world build, on stderr once it has taken more than a second (long routes, many things):
// at most a line a second while the terrain is laid, a line before compiling, the total at the end.
class BuildProgress {
 public:
  explicit BuildProgress(std::string file) : file_(std::move(file)), start_(Clock::now()), last_(start_) {}
  void step(const char* what, std::size_t done, std::size_t total) {
    const Clock::time_point now = Clock::now();
    if (elapsed(now) < 1.0 || std::chrono::duration<double>(now - last_).count() < 1.0) return;
    last_ = now;
    line(std::string(what) + " " + std::to_string(done) + " of " + std::to_string(total));
  }
  void note(const std::string& what) {
    if (elapsed(Clock::now()) >= 1.0) line(what);
  }
  void finish(int geoms) {
    if (elapsed(Clock::now()) >= 1.0) line("built, " + std::to_string(geoms) + " geoms");
  }

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed(Clock::time_point now) const { return std::chrono::duration<double>(now - start_).count(); }
  void line(const std::string& what) {
    char seconds[32];
    std::snprintf(seconds, sizeof(seconds), " (%.1f s)", elapsed(Clock::now()));
    std::cerr << file_ << ": world: " << what << seconds << std::endl;
  }
  std::string file_;
  Clock::time_point start_, last_;
};

// A geom's bounding sphere, as MuJoCo's broad phase sees it (geom_xpos, geom_rbound).
struct Sphere {
  Eigen::Vector3d centre;
  double radius = 0.0;
};

// A static body's name and a sphere around its geoms' bounding spheres, for the excludes between static
// bodies; `all` when the broad phase pairs it with every body (a height field's).
struct BodyBounds {
  std::string name;
  Sphere sphere;
  bool all = false;
};

// The sphere around the box of `spheres`, grown to hold each of them.
Sphere enclosingSphere(const std::vector<Sphere>& spheres) {
  Eigen::AlignedBox3d box;
  const Eigen::Vector3d one = Eigen::Vector3d::Ones();
  for (const Sphere& s : spheres) box.extend(s.centre - s.radius * one).extend(s.centre + s.radius * one);
  Sphere out{box.center(), 0.0};
  for (const Sphere& s : spheres) out.radius = std::max(out.radius, (s.centre - out.centre).norm() + s.radius);
  return out;
}

class MjcfBuilder {
 public:
  MjcfBuilder(const Scenario& sc, const Route& route, const Actors& actors, const std::string& robot_file,
              const TouchdownSlipOptions& slip, BuildProgress& progress)
      : sc_(sc), route_(route), actors_(actors), robot_file_(robot_file), slip_(slip), progress_(progress) {
    for (std::size_t i = 0; i < sc.route.segments.size(); ++i) {
      frames_.emplace_back(route, sc.route.segments[i], static_cast<int>(i));
    }
    joinCrossSlopes();
    checkHeightFieldCells();
    // Base plane: below the lowest point of any terrain surface.
    const double hw = 0.5 * sc.route.width;
    double zmin = 0.0;
    for (const SegmentFrame& f : frames_) {
      const double len = f.seg->length;
      double lo = std::min(f.z0, f.surface(len));
      if (f.seg->type == SegmentType::Stairs) lo = std::min(lo, f.surface(0.0));
      if (f.seg->type == SegmentType::Trail) lo -= f.seg->roughness;
      if (f.crossGraded()) {
        lo -= hw * std::max({std::abs(std::tan(f.seg->cross_grade)), std::abs(f.cross_start), std::abs(f.cross_end)});
      }
      zmin = std::min(zmin, lo);
    }
    zmin = std::min(zmin, route.at(route.length()).position.z());
    plane_z_ = zmin - kPlaneBelowTerrain;
    bottom_ = plane_z_ - kBelowBase;
  }

  std::string build() {
    terrain();
    surroundings();
    std::ostringstream x;
    x << "<mujoco model=\"coral_world_" << xmlEscape(sc_.name) << "\">\n"
      << "  <include file=\"" << robot_file_ << "\"/>\n"
      << stackSize()
      << "  <option timestep=\"0.001\" cone=\"elliptic\" impratio=\"10\" iterations=\"50\" "
         "tolerance=\"1e-10\" solver=\"Newton\" integrator=\"Euler\"/>\n"
      << "  <visual>\n"
      << "    <global offwidth=\"1920\" offheight=\"1080\"/>\n"
      << "    <quality shadowsize=\"4096\"/>\n"
      << "    <headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.4 0.4 0.4\" specular=\"0.1 0.1 0.1\"/>\n"
      << "  </visual>\n"
      << "  <asset>\n"
      << "    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.9\" "
         "rgb2=\"0.1 0.15 0.25\" width=\"512\" height=\"3072\"/>\n"
      << "    <texture name=\"checker\" type=\"2d\" builtin=\"checker\" rgb1=\"0.34 0.38 0.32\" "
         "rgb2=\"0.28 0.32 0.27\" width=\"512\" height=\"512\" mark=\"edge\" markrgb=\"0.45 0.5 0.42\"/>\n"
      << "    <material name=\"ground\" texture=\"checker\" texrepeat=\"1 1\" texuniform=\"true\" "
         "reflectance=\"0.05\"/>\n"
      << "    <material name=\"route\" rgba=\"0.58 0.57 0.54 1\"/>\n"
      << "    <material name=\"stairs\" rgba=\"0.66 0.63 0.58 1\"/>\n"
      << "    <material name=\"ramp\" rgba=\"0.52 0.53 0.55 1\"/>\n"
      << "    <material name=\"trail\" rgba=\"0.46 0.4 0.3 1\"/>\n"
      << "    <material name=\"ice\" rgba=\"0.75 0.88 1 1\" reflectance=\"0.3\"/>\n"
      << "    <material name=\"soft\" rgba=\"0.42 0.3 0.18 1\"/>\n"
      << "    <material name=\"patch\" rgba=\"0.5 0.5 0.62 1\"/>\n"
      << "    <material name=\"wall\" rgba=\"0.78 0.75 0.7 1\"/>\n"
      << "    <material name=\"concrete\" rgba=\"0.62 0.62 0.64 1\"/>\n"
      << "    <material name=\"bark\" rgba=\"0.4 0.28 0.18 1\"/>\n"
      << "    <material name=\"leaves\" rgba=\"0.2 0.45 0.2 1\"/>\n"
      << assets_.str() << "  </asset>\n"
      << "  <worldbody>\n"
      << "    <light name=\"sun\" directional=\"true\" castshadow=\"true\" pos=\"0 0 50\" "
         "dir=\"-0.3 -0.2 -1\" diffuse=\"0.6 0.6 0.6\" specular=\"0.1 0.1 0.1\"/>\n"
      << world_.str();
    std::vector<BodyBounds> statics = parked_bodies_;
    for (const StaticBody& b : bodies_) {
      if (b.geoms.empty()) continue;
      x << "    <body name=\"" << b.name << "\">\n" << kStaticInertial << b.geoms << "    </body>\n";
      statics.push_back({b.name, enclosingSphere(b.spheres), b.hfield});
    }
    x << "    <body name=\"" << kDrawnBody << "\">\n" << kStaticInertial << visual_.str() << "    </body>\n"
      << parked_.str() << actors_.mjcf() << "  </worldbody>\n"
      << overlapExcludes(statics, nonColliding())
      << "  <keyframe>\n    <key name=\"start\"/>\n  </keyframe>\n"
      << "</mujoco>\n";
    return x.str();
  }

  // The contact bits already keep static geoms apart, but MuJoCo 2.2's collision step still pairs static
  // bodies whose boxes overlap and tests their geoms pair by pair: the Stair sequence stepped 2.2x slower
  // without excludes (10 s of it: 2.44 s against 1.09 s with every static pair excluded), the Under sequence
  // (63 parked cars) 2.6x. Its broad phase boxes each body's geoms' bounding spheres along the principal
  // axes of all the geoms' centres (mj_broadphase), which move with the robot; two boxes can overlap in some
  // such frame only if their bodies' enclosing spheres are closer than sqrt(3) times their radii summed. So
  // each static body is excluded against the world and against every static body that near: segments close
  // along the route, and those where it comes back past itself (Stair's flights above one another, 4
  // segments apart: excluding only segments up to 2 apart left 2 s of it at 3.45 G instructions in
  // MuJoCo's step against 1.94 G with every static pair excluded). A body with a height field is paired
  // with every body, so it is excluded against every static body. The list grows with the neighbours, not
  // with the square of the bodies. Bodies without a colliding geom (`never`: the drawn-only one, the actors)
  // are left out of the broad phase's boxes, but the world (its plane) and a height field's body are paired
  // with every body, so they are excluded against those. An exclude is only a hint here: a pair left out
  // costs time, never a contact.
  static std::string overlapExcludes(const std::vector<BodyBounds>& statics, const std::vector<std::string>& never) {
    std::ostringstream x;
    x << "  <contact>\n";
    auto exclude = [&x](const std::string& a, const std::string& b) {
      x << "    <exclude body1=\"" << a << "\" body2=\"" << b << "\"/>\n";
    };
    for (const std::string& n : never) exclude("world", n);
    for (std::size_t i = 0; i < statics.size(); ++i) {
      const Sphere& a = statics[i].sphere;
      exclude("world", statics[i].name);
      if (statics[i].all)
        for (const std::string& n : never) exclude(statics[i].name, n);
      for (std::size_t j = i + 1; j < statics.size(); ++j) {
        const Sphere& b = statics[j].sphere;
        const bool near = (a.centre - b.centre).norm() <= std::sqrt(3.0) * (a.radius + b.radius) + kExcludeMargin;
        if (near || statics[i].all || statics[j].all) exclude(statics[i].name, statics[j].name);
      }
    }
    x << "  </contact>\n";
    return x.str();
  }

  // Bodies none of whose geoms collide: the drawn-only one and the actors.
  std::vector<std::string> nonColliding() const {
    std::vector<std::string> names = {kDrawnBody};
    for (std::size_t i = 0; i < actors_.size(); ++i) names.push_back(actors_.name(i));
    return names;
  }

  std::vector<HeightField>& heightFields() { return hfields_; }

  // MuJoCo 2.2's collision step keeps a list of every pair of bodies on mjData's stack (nbody^2 / 2
  // numbers), more than its default stack once a world has about 2000 bodies (a static body per route
  // segment, parked cars, actors): such a world gets a stack to match, up to kMaxBodies.
  std::string stackSize() const {
    std::size_t used = 0;
    for (const StaticBody& body : bodies_) used += !body.geoms.empty();
    const std::size_t bodies = used + 2 + parked_bodies_.size() + actors_.size() + kRobotBodies;  // + world, static_drawn
    if (bodies > kMaxBodies) {
      fail(sc_, {}, "",
           "the world would have " + std::to_string(bodies) + " bodies (a static body per route segment, parked " +
               "cars, actors), more than the " + std::to_string(kMaxBodies) +
               " MuJoCo's collision step can pair (nbody^2 / 2 pairs on its stack): use fewer, longer segments");
    }
    if (bodies < 1000) return "";
    return "  <size nstack=\"" + std::to_string(bodies * bodies / 2 + 2'000'000) + "\"/>\n";
  }

 private:
  static std::string xmlEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') {
        out += c;
      } else {
        out += '_';
      }
    }
    return out;
  }

  // Terrain geom attributes. kSolid: collides and is drawn; kInvisible: collides, but is neither drawn
  // nor hit by rays (alpha 0); kSurface: drawn and hit by rays, never collides (fills under colliding
  // slabs, and the drawn tiles of turns over their invisible boxes).
  enum class Role { kSolid, kInvisible, kSurface };
  std::string terrainAttributes(const Material& m, Role role = Role::kSolid) const {
    std::ostringstream o;
    if (role == Role::kInvisible) {
      o << "rgba=\"0 0 0 0\"";
    } else {
      o << "material=\"" << m.look << "\"";
    }
    const bool collide = role != Role::kSurface;
    o << " group=\"" << kTerrainGroup << "\" contype=\"" << (collide ? kStaticContype : 0) << "\" conaffinity=\""
      << (collide ? kStaticConaffinity : 0) << "\" priority=\"1\" condim=\"3\" friction=\"" << num(m.friction)
      << " 0.005 0.0001\"";
    if (m.soft) o << " solref=\"0.05 1\" solimp=\"0.5 0.95 0.02\"";
    return o.str();
  }
  std::string surroundAttributes(const std::string& look) const {
    return "material=\"" + look + "\" group=\"" + std::to_string(kSurroundingsGroup) + "\" contype=\"" +
           std::to_string(kStaticContype) + "\" conaffinity=\"" + std::to_string(kStaticConaffinity) +
           "\" condim=\"3\"";
  }

  // Where static geoms go, for MuJoCo 2.2's collision detection, whose cost here is mostly bookkeeping
  // per candidate geom pair: its broad phase pairs the world body's geoms with every other body. So: the
  // world body holds only the plane; colliding static geoms live in one static body per route segment
  // (terrain and the surroundings along it; height fields in a body of their own), which the broad phase
  // prunes by its bounding box against the robot's bodies; geoms that only are drawn and hit by rays live
  // in one body that cannot collide. Static geoms carry the static contact bits (sim/geom_groups.hpp), so
  // no two of them make a contact. Bodies sit at the origin, so geom positions stay world positions.
  // The static body of segment `index` (its height field's when `hfield`) becomes the current one.
  void openSegmentBody(int index, bool hfield = false) {
    const std::string name = "static_seg" + std::to_string(index) + (hfield ? "_hfield" : "");
    auto it = std::find_if(bodies_.begin(), bodies_.end(), [&](const StaticBody& b) { return b.name == name; });
    if (it == bodies_.end()) it = bodies_.insert(bodies_.end(), StaticBody{name, std::string(), {}, hfield});
    current_ = static_cast<std::size_t>(std::distance(bodies_.begin(), it));
  }
  // A geom element with its bounding sphere: to the current static body, or to the drawn-only body when
  // it cannot collide.
  void emit(const std::string& xml, const std::string& attrs, const Sphere& bound) {
    if (attrs.find("contype=\"0\"") != std::string::npos) {
      visual_ << xml;
    } else {
      StaticBody& body = bodies_.at(current_);
      body.geoms += xml;
      body.spheres.push_back(bound);
    }
  }

  void box(const std::string& name, const Footprint& f, double z_lo, double z_hi, const std::string& attrs) {
    if (z_hi - z_lo < 1e-6 || f.hx < 1e-6 || f.hy < 1e-6) return;
    const Eigen::Vector3d centre(f.centre.x(), f.centre.y(), 0.5 * (z_lo + z_hi));
    const Eigen::Vector3d size(f.hx, f.hy, 0.5 * (z_hi - z_lo));
    emit("      <geom name=\"" + name + "\" type=\"box\" pos=\"" + v3(centre) + "\" size=\"" + v3(size) +
             "\" quat=\"" + quat(f.yaw) + "\" " + attrs + "/>\n",
         attrs, {centre, size.norm()});
  }

  // A terrain solid over a footprint up to `top`: colliding tiles (at most kTileLength long) of the top
  // kSlabDepth, and a drawn, ray-visible but non-colliding fill below them down to the bottom. Narrow
  // phase cost grows with every pair of overlapping bounding spheres, so colliding geoms are kept small.
  template <typename NameFn>
  void terrainColumn(NameFn& name, const Footprint& fp, double top, const Material& m) {
    const double slab_bottom = std::max(bottom_, top - kSlabDepth);
    const int n = std::max(1, static_cast<int>(std::ceil(2.0 * fp.hx / kTileLength)));
    const Eigen::Vector2d axis(std::cos(fp.yaw), std::sin(fp.yaw));
    const std::string solid = terrainAttributes(m, Role::kSolid);
    for (int k = 0; k < n; ++k) {
      Footprint tile = fp;
      tile.hx = fp.hx / n;
      tile.centre = fp.centre + (-fp.hx + (2 * k + 1) * tile.hx) * axis;
      box(name(), tile, slab_bottom, top, solid);
    }
    if (slab_bottom > bottom_ + 1e-6) box(name(), fp, bottom_, slab_bottom, terrainAttributes(m, Role::kSurface));
  }

  // A vertical prism over a convex quadrilateral (corners in either winding), as a mesh whose collision
  // shape is its convex hull, itself. Every face has its own vertices and normals so that it is drawn
  // flat-shaded like a box (shared, averaged corner normals would shade and self-shadow the top badly).
  void prism(const std::string& name, const Quad& quad, double z_lo, double z_hi, const std::string& attrs) {
    prism(name, quad, z_lo, {z_hi, z_hi, z_hi, z_hi}, attrs);
  }
  // The same with its top at its own height over each corner (a sloping top, two triangles).
  void prism(const std::string& name, const Quad& quad, double z_lo, std::array<double, 4> tops,
             const std::string& attrs) {
    if (*std::min_element(tops.begin(), tops.end()) - z_lo < 1e-6) return;
    Quad q = quad;
    const Eigen::Vector2d e1 = q[1] - q[0], e2 = q[2] - q[0];
    if (e1.x() * e2.y() - e1.y() * e2.x() < 0.0) {  // counter-clockwise
      std::reverse(q.begin(), q.end());
      std::reverse(tops.begin(), tops.end());
    }
    std::vector<Eigen::Vector3d> vertices, normals;
    std::vector<int> faces;
    auto face = [&](const std::array<Eigen::Vector3d, 4>& c, const Eigen::Vector3d& n) {
      const int base = static_cast<int>(vertices.size());
      for (const Eigen::Vector3d& v : c) {
        vertices.push_back(v);
        normals.push_back(n);
      }
      for (int k : {0, 1, 2, 0, 2, 3}) faces.push_back(base + k);
    };
    auto at = [&](int i, double z) { return Eigen::Vector3d(q[i].x(), q[i].y(), z); };
    const std::array<Eigen::Vector3d, 4> top = {at(0, tops[0]), at(1, tops[1]), at(2, tops[2]), at(3, tops[3])};
    const bool level = tops[0] == tops[1] && tops[1] == tops[2] && tops[2] == tops[3];
    const Eigen::Vector3d up = level ? Eigen::Vector3d::UnitZ()
                                     : Eigen::Vector3d((top[2] - top[0]).cross(top[3] - top[1]).normalized());
    face(top, up);
    face({at(3, z_lo), at(2, z_lo), at(1, z_lo), at(0, z_lo)}, -Eigen::Vector3d::UnitZ());
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      const Eigen::Vector2d edge = (q[j] - q[i]).normalized();
      face({at(i, z_lo), at(j, z_lo), top[j], top[i]}, Eigen::Vector3d(edge.y(), -edge.x(), 0.0));
    }
    assets_ << "    <mesh name=\"mesh_" << name << "\" vertex=\"";
    for (const Eigen::Vector3d& v : vertices) assets_ << v3(v) << "  ";
    assets_ << "\" normal=\"";
    for (const Eigen::Vector3d& n : normals) assets_ << v3(n) << "  ";
    assets_ << "\" face=\"";
    for (std::size_t k = 0; k < faces.size(); ++k) assets_ << faces[k] << (k % 3 == 2 ? "  " : " ");
    assets_ << "\"/>\n";
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& v : vertices) centre += v / static_cast<double>(vertices.size());
    double radius = 0.0;
    for (const Eigen::Vector3d& v : vertices) radius = std::max(radius, (v - centre).norm());
    // MuJoCo centres a mesh on its volume's centroid, within `radius` of this centre: its bounding sphere
    // is inside one of twice the radius.
    emit("      <geom name=\"" + name + "\" type=\"mesh\" mesh=\"mesh_" + name + "\" " + attrs + "/>\n", attrs,
         {centre, 2.0 * radius});
  }

  // The ground's friction where no patch lies: the scenario's, or rubber on concrete (touchdown_slip).
  double groundFriction() const {
    const double mu = sc_.ground.friction;
    return sc_.sensors.mechanisms.touchdown_slip ? sim::groundFriction(mu, false, slip_) : mu;
  }

  Material materialAt(double s, const Segment& seg) const {
    Material m;
    m.friction = groundFriction();
    m.look = seg.type == SegmentType::Stairs ? "stairs"
             : seg.type == SegmentType::Ramp ? "ramp"
             : seg.type == SegmentType::Trail ? "trail"
                                              : "route";
    if (const GroundPatch* p = sc_.ground.patchAt(s)) {
      m.friction = p->friction;
      m.soft = p->soft;
      m.look = p->soft ? "soft" : p->friction < 0.5 * sc_.ground.friction ? "ice" : "patch";
    }
    return m;
  }

  // [ua, ub] pieces of a segment split at ground patch boundaries.
  std::vector<std::pair<double, double>> patchSplit(const Segment& seg, double ua, double ub) const {
    std::vector<double> cuts = {ua, ub};
    for (const GroundPatch& p : sc_.ground.patches) {
      for (double s : {p.from, p.to}) {
        const double u = s - seg.s0;
        if (u > ua + 1e-9 && u < ub - 1e-9) cuts.push_back(u);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) out.emplace_back(cuts[i], cuts[i + 1]);
    return out;
  }

  // The base plane under everything and the pads at the route's two ends.
  void groundAndPads() {
    const double hw = 0.5 * sc_.route.width;
    // Base plane: covers the route's bounding box with a margin.
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (double s = 0.0;; s += 0.5) {
      const Eigen::Vector2d p = route_.at(std::min(s, route_.length())).position.head<2>();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      if (s >= route_.length()) break;
    }
    const Eigen::Vector2d c = 0.5 * (lo + hi);
    const Eigen::Vector2d half = 0.5 * (hi - lo) + Eigen::Vector2d::Constant(40.0);
    Material ground;
    ground.friction = groundFriction();
    ground.look = "ground";
    world_ << "    <geom name=\"ground\" type=\"plane\" pos=\"" << v3(Eigen::Vector3d(c.x(), c.y(), plane_z_))
           << "\" size=\"" << num(half.x()) << ' ' << num(half.y()) << " 0.5\" " << terrainAttributes(ground)
           << "/>\n";

    // Pads before the start and after the end (not needed where a loop closes on its start: there the
    // route's own last and first pieces are under the feet).
    const RoutePoint first = route_.at(0.0), final = route_.at(route_.length());
    const bool closed = (final.position - first.position).norm() < 1e-3 &&
                        std::abs(std::remainder(final.heading - first.heading, 2.0 * kPi)) < 1e-3;
    if (!closed) {
      Material m;
      m.friction = groundFriction();
      const RoutePoint a = route_.at(0.0);
      const Eigen::Vector2d ta(std::cos(a.heading), std::sin(a.heading));
      Footprint f{a.position.head<2>() - 0.5 * kPadLength * ta, 0.5 * kPadLength, hw, a.heading};
      openSegmentBody(0);
      auto pad_name = [n = 0]() mutable { return "pad_start_" + std::to_string(n++); };
      terrainColumn(pad_name, f, 0.0, m);  // the route starts at height 0
      const RoutePoint b = route_.at(route_.length());
      const Eigen::Vector2d tb(std::cos(b.heading), std::sin(b.heading));
      Footprint g{b.position.head<2>() + 0.5 * kPadLength * tb, 0.5 * kPadLength, hw, b.heading};
      openSegmentBody(static_cast<int>(frames_.size()) - 1);
      auto pad_end_name = [n = 0]() mutable { return "pad_end_" + std::to_string(n++); };
      terrainColumn(pad_end_name, g, b.position.z(), m);
    }
  }

  void terrain() {
    const double hw = 0.5 * sc_.route.width;
    groundAndPads();
    for (const SegmentFrame& f : frames_) {
      progress_.step("terrain: segment", f.index + 1, frames_.size());
      const Segment& seg = *f.seg;
      const std::string base = "seg" + std::to_string(f.index) + "_";
      int count = 0;
      auto name = [&]() { return base + std::to_string(count++); };
      openSegmentBody(f.index);
      for (const auto& [ua, ub] : patchSplit(seg, 0.0, seg.length)) {
        const Material m = materialAt(seg.s0 + 0.5 * (ua + ub), seg);
        const std::string attrs = terrainAttributes(m);
        switch (seg.type) {
          case SegmentType::Straight: {
            std::vector<Footprint> fps;
            f.footprints(ua, ub, -hw, hw, fps);
            for (const Footprint& fp : fps) terrainColumn(name, fp, f.z0, m);
            break;
          }
          case SegmentType::Turn: {
            if (seg.grade != 0.0) {
              spiralPiece(f, ua, ub, m, name);
              break;
            }
            // Feet collide with boxes (exact analytic contacts), which must overlap to cover an arc; their
            // overlapping top faces would flicker when drawn, so they are invisible, and exact tiles of
            // the arc (meshes, no collision) are what is drawn and what rays hit, at the same height.
            std::vector<Footprint> fps;
            f.footprints(ua, ub, -hw, hw, fps);
            const std::string hidden = terrainAttributes(m, Role::kInvisible);
            for (const Footprint& fp : fps) box(name(), fp, std::max(bottom_, f.z0 - kSlabDepth), f.z0, hidden);
            const std::string surface = terrainAttributes(m, Role::kSurface);
            for (const Quad& q : arcQuads(f, ua, ub, -hw, hw, kTurnTile)) prism(name(), q, bottom_, f.z0, surface);
            break;
          }
          case SegmentType::Stairs: {
            if (seg.open_risers) {
              openStairs(f, ua, ub, m, name);
              break;
            }
            for (int k = 0; k < seg.steps; ++k) {
              const double a = std::max(ua, k * seg.run), b = std::min(ub, (k + 1) * seg.run);
              if (b - a < 1e-9) continue;
              std::vector<Footprint> fps;
              f.footprints(a, b, -hw, hw, fps);
              for (const Footprint& fp : fps) terrainColumn(name, fp, f.surface(0.5 * (a + b)), m);
            }
            break;
          }
          case SegmentType::Ramp: {
            if (f.crossGraded()) {
              heightFieldPiece(f, ua, ub, attrs, name());
              break;
            }
            const int n = std::max(1, static_cast<int>(std::ceil((ub - ua) / kTileLength)));
            for (int k = 0; k < n; ++k) rampPiece(f, ua + (ub - ua) * k / n, ua + (ub - ua) * (k + 1) / n, m, name);
            break;
          }
          case SegmentType::Trail: heightFieldPiece(f, ua, ub, attrs, name()); break;
        }
      }
    }
  }

  // A ramp piece: a tilted colliding slab whose top face is the ramp surface from (ua, z(ua)) to
  // (ub, z(ub)), over a drawn, non-colliding tilted box and a filler from the bottom up to the piece's
  // low end (the tilted boxes' ends poke out below the surface into the neighbouring pieces, unseen).
  template <typename NameFn>
  void rampPiece(const SegmentFrame& f, double ua, double ub, const Material& m, NameFn& name) {
    const double hw = 0.5 * sc_.route.width;
    const double g = f.seg->grade;
    const double za = f.surface(ua), zb = f.surface(ub);
    std::vector<Footprint> fps;
    f.footprints(ua, ub, -hw, hw, fps);
    const std::string surface = terrainAttributes(m, Role::kSurface);
    box(name(), fps.front(), bottom_, std::min(za, zb), surface);
    // Tilted boxes between depths d0 and d1 below the ramp surface (measured perpendicular to it).
    const double um = 0.5 * (ua + ub), zm = 0.5 * (za + zb);
    auto tilted = [&](double d0, double d1, const std::string& attrs) {
      const double dc = 0.5 * (d0 + d1);
      const Eigen::Vector2d xy = f.p0 + (um + dc * std::sin(g)) * f.t0;
      const Eigen::Vector3d centre(xy.x(), xy.y(), zm - dc * std::cos(g));
      const Eigen::Vector3d size(0.5 * (ub - ua) / std::cos(g), hw, 0.5 * (d1 - d0));
      emit("      <geom name=\"" + name() + "\" type=\"box\" pos=\"" + v3(centre) + "\" size=\"" + v3(size) +
               "\" quat=\"" + quat(f.h0, -g) + "\" " + attrs + "/>\n",
           attrs, {centre, size.norm()});
    };
    tilted(0.0, kSlabDepth, terrainAttributes(m, Role::kSolid));
    // Down far enough (vertically, more than the piece's rise) to meet the filler.
    const double depth = kSlabDepth + std::abs(zb - za) * std::cos(g) + 0.02;
    tilted(kSlabDepth, depth, surface);
  }

  // A spiral (graded turn) piece: invisible colliding boxes in strips across the width at most kSpiralStrip
  // wide, each box tilted along its tangent by the helicoid's slope at its strip's mid radius and short
  // enough to stay within kSpiralSeam of the helicoid (SegmentFrame::turnPiece), under drawn tiles that
  // slope with the arc.
  template <typename NameFn>
  void spiralPiece(const SegmentFrame& f, double ua, double ub, const Material& m, NameFn& name) {
    const double w = sc_.route.width, hw = 0.5 * w, R = f.seg->radius;
    const std::string hidden = terrainAttributes(m, Role::kInvisible);
    const int strips = std::max(1, static_cast<int>(std::ceil(w / kSpiralStrip)));
    for (int j = 0; j < strips; ++j) {
      const double lat_lo = -hw + w * j / strips, lat_hi = -hw + w * (j + 1) / strips;
      const double rm = R - f.sgn * 0.5 * (lat_lo + lat_hi);  // the centre is on the left of a left turn
      const double slope = std::atan(R * std::tan(f.seg->grade) / rm);
      std::vector<Footprint> fps;
      f.footprints(ua, ub, lat_lo, lat_hi, fps);
      for (const Footprint& fp : fps) tiltedBox(name(), fp, slope, f.surface(fp.along), hidden);
    }
    std::vector<std::pair<double, double>> spans;
    const std::vector<Quad> quads = arcQuads(f, ua, ub, -hw, hw, kSpiralTile, &spans);
    const std::string surface = terrainAttributes(m, Role::kSurface);
    for (std::size_t k = 0; k < quads.size(); ++k) {
      const double za = f.surface(spans[k].first), zb = f.surface(spans[k].second);
      prism(name(), quads[k], bottom_, {za, za, zb, zb}, surface);  // inner start, outer start, outer end, ...
    }
  }

  // A box kSlabDepth deep whose top face, tilted by `grade` (rad) along the footprint's yaw, covers the
  // footprint and passes through height z_top over its centre.
  void tiltedBox(const std::string& name, const Footprint& fp, double grade, double z_top, const std::string& attrs) {
    const double dc = 0.5 * kSlabDepth;
    const Eigen::Vector2d xy = fp.centre + dc * std::sin(grade) * Eigen::Vector2d(std::cos(fp.yaw), std::sin(fp.yaw));
    const Eigen::Vector3d centre(xy.x(), xy.y(), z_top - dc * std::cos(grade));
    const Eigen::Vector3d size(fp.hx / std::cos(grade), fp.hy, dc);
    emit("      <geom name=\"" + name + "\" type=\"box\" pos=\"" + v3(centre) + "\" size=\"" + v3(size) +
             "\" quat=\"" + quat(fp.yaw, -grade) + "\" " + attrs + "/>\n",
         attrs, {centre, size.norm()});
  }

  // Stairs with open risers: a floor at the flight's lower end under the whole flight, and every tread
  // above it a slab kOpenTreadThickness thick, with nothing between the treads.
  template <typename NameFn>
  void openStairs(const SegmentFrame& f, double ua, double ub, const Material& m, NameFn& name) {
    const double hw = 0.5 * sc_.route.width;
    const Segment& seg = *f.seg;
    const double floor_z = std::min(f.z0, f.surface(seg.length));
    std::vector<Footprint> fps;
    f.footprints(ua, ub, -hw, hw, fps);
    for (const Footprint& fp : fps) terrainColumn(name, fp, floor_z, m);
    const std::string solid = terrainAttributes(m);
    for (int k = 0; k < seg.steps; ++k) {
      const double a = std::max(ua, k * seg.run), b = std::min(ub, (k + 1) * seg.run);
      const double top = f.surface(0.5 * (a + b));
      if (b - a < 1e-9 || top < floor_z + 1e-9) continue;
      std::vector<Footprint> tread;
      f.footprints(a, b, -hw, hw, tread);
      for (const Footprint& fp : tread) box(name(), fp, top - kOpenTreadThickness, top, solid);
    }
  }

  // Twist joints of cross-graded ramps: the mean of the two cross slopes next to another cross-graded
  // ramp, level next to anything else.
  void joinCrossSlopes() {
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      SegmentFrame& f = frames_[i];
      if (!f.crossGraded()) continue;
      const double own = std::tan(f.seg->cross_grade);
      f.twist = std::min(1.0, 0.25 * f.seg->length);
      if (i > 0 && frames_[i - 1].crossGraded()) {
        f.cross_start = 0.5 * (own + std::tan(frames_[i - 1].seg->cross_grade));
      }
      if (i + 1 < frames_.size() && frames_[i + 1].crossGraded()) {
        f.cross_end = 0.5 * (own + std::tan(frames_[i + 1].seg->cross_grade));
      }
    }
  }

  static double gridSpacing(const Segment& seg) {
    return seg.type == SegmentType::Trail ? trailGridSpacing(seg) : kRampHfieldStep;
  }
  // Columns and rows of a height field over `len` m of a segment (trail grid: min(8 cm, wavelength / 8)).
  std::pair<int, int> heightFieldGrid(const Segment& seg, double len) const {
    const double dx = gridSpacing(seg);
    const double cols = std::ceil(len / dx) + 1.0, rows = std::ceil(sc_.route.width / dx) + 1.0;
    if (cols > 1e9 || rows > 1e9) return {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
    return {std::max(2, static_cast<int>(cols)), std::max(2, static_cast<int>(rows))};
  }

  // Height fields are bounded (kMaxHeightFieldCells, sim/scenario.hpp, which the parser checks for the trails
  // alone): here cross-graded ramps count too, and the segment that goes past the bound is an error.
  void checkHeightFieldCells() const {
    double total = 0.0;
    for (const SegmentFrame& f : frames_) {
      const Segment& seg = *f.seg;
      if (seg.type != SegmentType::Trail && !f.crossGraded()) continue;
      double cells = 0.0;
      for (const auto& [ua, ub] : patchSplit(seg, 0.0, seg.length)) {
        const auto [cols, rows] = heightFieldGrid(seg, ub - ua);
        cells += static_cast<double>(cols) * rows;
      }
      total += cells;
      if (total <= kMaxHeightFieldCells) continue;
      std::ostringstream msg;
      msg << "this " << toString(seg.type) << "'s height field needs " << static_cast<long long>(cells) << " cells ("
          << num(seg.length) << " x " << num(sc_.route.width) << " m at a "
          << num(gridSpacing(seg))
          << " m grid), more than the " << static_cast<long long>(kMaxHeightFieldCells)
          << " all height fields together may have (" << static_cast<long long>(4 * kMaxHeightFieldCells / 1e6)
          << " MB)"
          << (seg.type == SegmentType::Trail ? ": make the wavelength longer (grid = min(0.08, wavelength / 8) m), "
                                               "the trail shorter or the route narrower"
                                             : ": make the ramp shorter or the route narrower");
      fail(sc_, seg.mark, seg.type == SegmentType::Trail ? "wavelength" : "cross_grade", msg.str());
    }
  }

  // A height field over [ua, ub]: a trail's surface with its noise, or a cross-graded ramp's twisted one.
  void heightFieldPiece(const SegmentFrame& f, double ua, double ub, const std::string& attrs,
                        const std::string& name) {
    const Segment& seg = *f.seg;
    const double w = sc_.route.width;
    const bool trail = seg.type == SegmentType::Trail;
    if (trail && (!noise_ || noise_segment_ != f.index)) {
      const std::uint64_t seed = sc_.seed ^ (0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(f.index + 1));
      noise_ = std::make_unique<ValueNoise>(seed, seg.length, w, seg.wavelength);
      noise_segment_ = f.index;
    }
    const double len = ub - ua;
    HeightField hf;
    hf.name = "hf_" + name;
    std::tie(hf.ncol, hf.nrow) = heightFieldGrid(seg, len);
    const double taper = std::min(1.0, 0.25 * seg.length);
    std::vector<double> h(static_cast<std::size_t>(hf.nrow) * hf.ncol);
    double hmin = std::numeric_limits<double>::infinity(), hmax = -hmin;
    for (int r = 0; r < hf.nrow; ++r) {
      const double lat = -0.5 * w + w * r / (hf.nrow - 1);
      for (int c = 0; c < hf.ncol; ++c) {
        const double u = ua + len * c / (hf.ncol - 1);
        const double edge = std::clamp(std::min(u, seg.length - u) / taper, 0.0, 1.0);
        const double fade = edge * edge * (3.0 - 2.0 * edge);
        const double z = trail ? f.surface(u) + seg.roughness * fade * (*noise_)(u, lat) : f.surface(u, lat);
        h[static_cast<std::size_t>(r) * hf.ncol + c] = z;
        hmin = std::min(hmin, z);
        hmax = std::max(hmax, z);
      }
    }
    const double range = std::max(hmax - hmin, 1e-3);
    hf.data.resize(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) hf.data[i] = static_cast<float>((h[i] - hmin) / range);
    const double depth = std::max(0.01, hmin - bottom_);
    assets_ << "    <hfield name=\"" << hf.name << "\" nrow=\"" << hf.nrow << "\" ncol=\"" << hf.ncol
            << "\" size=\"" << num(0.5 * len) << ' ' << num(0.5 * w) << ' ' << num(range) << ' ' << num(depth)
            << "\"/>\n";
    const Eigen::Vector2d xy = f.p0 + 0.5 * (ua + ub) * f.t0;
    const std::size_t previous = current_;
    openSegmentBody(f.index, /*hfield=*/true);  // a body with a height field collides with every body
    const Eigen::Vector3d origin(xy.x(), xy.y(), hmin);
    emit("      <geom name=\"" + name + "\" type=\"hfield\" hfield=\"" + hf.name + "\" pos=\"" + v3(origin) +
             "\" quat=\"" + quat(f.h0) + "\" " + attrs + "/>\n",
         attrs, {origin, Eigen::Vector3d(0.5 * len, 0.5 * w, std::max(range, depth)).norm()});
    current_ = previous;
    hfields_.push_back(std::move(hf));
  }

  // Boxes following the route over [from, to] in the lateral band [lat_lo, lat_hi]; `zrange` maps the
  // highest route surface under a piece to the piece's (bottom, top).
  template <typename ZRange>
  void ribbon(const std::string& prefix, double from, double to, double lat_lo, double lat_hi,
              const std::string& attrs, const SourceMark& mark, bool clamp_inner, ZRange zrange) {
    int count = 0;
    for (const SegmentFrame& f : frames_) {
      const Segment& seg = *f.seg;
      const double ua = std::max(0.0, from - seg.s0), ub = std::min(seg.length, to - seg.s0);
      if (ub - ua < 1e-9) continue;
      std::vector<std::pair<double, double>> parts;
      if (seg.type == SegmentType::Stairs) {
        for (int k = 0; k < seg.steps; ++k) {
          const double a = std::max(ua, k * seg.run), b = std::min(ub, (k + 1) * seg.run);
          if (b - a > 1e-9) parts.emplace_back(a, b);
        }
      } else if (seg.type == SegmentType::Ramp || seg.type == SegmentType::Trail ||
                 (seg.type == SegmentType::Turn && seg.grade != 0.0)) {
        const int n = std::max(1, static_cast<int>(std::ceil((ub - ua) / kSlopePiece)));
        for (int k = 0; k < n; ++k) parts.emplace_back(ua + (ub - ua) * k / n, ua + (ub - ua) * (k + 1) / n);
      } else {
        parts.emplace_back(ua, ub);
      }
      openSegmentBody(f.index);
      for (const auto& [a, b] : parts) {
        if (seg.type == SegmentType::Turn) {  // exact tiles of the arc (convex meshes): no overlaps
          const double R = seg.radius;
          const double rho_lo = f.sgn > 0 ? R - lat_hi : R + lat_lo;
          if (rho_lo < -1e-9 && !clamp_inner) {
            fail(sc_, mark, "offset",
                 "reaches past the centre of the turn (segment " + std::to_string(f.index + 1) + ", radius " +
                     num(seg.radius) + " m) at s = " + num(seg.s0 + a) + " m");
          }
          const auto [z_lo, z_hi] = zrange(seg.grade == 0.0 ? f.z0 : std::max(f.surface(a), f.surface(b)));
          for (const Quad& q : arcQuads(f, a, b, lat_lo, lat_hi, kTurnTile)) {
            prism(prefix + "_" + std::to_string(count++), q, z_lo, z_hi, attrs);
          }
          continue;
        }
        std::vector<Footprint> fps;
        if (!f.footprints(a, b, lat_lo, lat_hi, fps, clamp_inner)) {
          fail(sc_, mark, "offset",
               "reaches past the centre of the turn (segment " + std::to_string(f.index + 1) + ", radius " +
                   num(seg.radius) + " m) at s = " + num(seg.s0 + a) + " m");
        }
        const double zs = seg.type == SegmentType::Stairs ? f.surface(0.5 * (a + b))
                                                          : std::max(f.surface(a), f.surface(b));
        const auto [z_lo, z_hi] = zrange(zs);
        for (const Footprint& fp : fps) box(prefix + "_" + std::to_string(count++), fp, z_lo, z_hi, attrs);
      }
    }
  }

  void surroundings() {
    const Surroundings& s = sc_.surroundings;
    for (std::size_t i = 0; i < s.walls.size(); ++i) {
      progress_.step("surroundings: wall", i + 1, s.walls.size());
      const WallSpec& w = s.walls[i];
      const double height = w.height;
      ribbon("wall" + std::to_string(i), w.from, w.to, w.offset - 0.5 * w.thickness, w.offset + 0.5 * w.thickness,
             surroundAttributes("wall"), w.mark, false,
             [&](double zs) { return std::pair<double, double>(bottom_, zs + height); });
    }
    for (std::size_t i = 0; i < s.ceilings.size(); ++i) {
      const CeilingSpec& c = s.ceilings[i];
      ribbon("ceiling" + std::to_string(i), c.from, c.to, -0.5 * c.width, 0.5 * c.width,
             surroundAttributes("concrete"), c.mark, true, [&](double zs) {
               return std::pair<double, double>(zs + c.height, zs + c.height + c.thickness);
             });
    }
    for (std::size_t i = 0; i < s.partitions.size(); ++i) {
      const PartitionSpec& p = s.partitions[i];
      const RoutePoint rp = route_.at(p.s);
      const Eigen::Vector3d c = route_.toWorld(p.s, p.offset);
      Footprint f{c.head<2>(), 0.5 * p.length, 0.5 * p.thickness, rp.heading + p.yaw};
      openSegmentBody(rp.segment);
      box("partition" + std::to_string(i), f, bottom_, c.z() + p.height, surroundAttributes("wall"));
    }
    for (std::size_t i = 0; i < s.pillars.size(); ++i) {
      const PillarSpec& p = s.pillars[i];
      const Eigen::Vector3d c = route_.toWorld(p.s, p.offset);
      openSegmentBody(route_.at(p.s).segment);
      cylinder("pillar" + std::to_string(i), c, p.radius, c.z() + p.height, surroundAttributes("concrete"));
    }
    for (std::size_t i = 0; i < s.trees.size(); ++i) {
      const TreeSpec& t = s.trees[i];
      const Eigen::Vector3d c = route_.toWorld(t.s, t.offset);
      openSegmentBody(route_.at(t.s).segment);
      cylinder("tree" + std::to_string(i), c, t.radius, c.z() + t.height, surroundAttributes("bark"));
      if (t.crown > 0.0) {
        const std::string attrs = surroundAttributes("leaves");
        const Eigen::Vector3d crown(c.x(), c.y(), c.z() + t.height);
        emit("      <geom name=\"tree" + std::to_string(i) + "_crown\" type=\"sphere\" size=\"" + num(t.crown) +
                 "\" pos=\"" + v3(crown) + "\" " + attrs + "/>\n",
             attrs, {crown, t.crown});
      }
    }
    for (std::size_t i = 0; i < s.parked_cars.size(); ++i) {
      const ParkedCarSpec& p = s.parked_cars[i];
      const RoutePoint rp = route_.at(p.s);
      Eigen::Vector3d c = route_.toWorld(p.s, p.offset);
      if (std::abs(p.offset) > 0.5 * sc_.route.width) c.z() = plane_z_;  // off the route: on the ground
      const std::string name = "parked" + std::to_string(i);
      const ActorDimensions d = actorDimensions(p.type);
      parked_bodies_.push_back(
          {name, {c + Eigen::Vector3d(0.0, 0.0, 0.5 * d.height), 0.5 * Eigen::Vector3d(d.length, d.width, d.height).norm()}});
      parked_ << "    <body name=\"" << name << "\" pos=\"" << v3(c) << "\" quat=\"" << quat(rp.heading + p.yaw)
              << "\">\n"
              << actorGeomsXml(p.type, name, kSurroundingsGroup, kStaticContype, kStaticConaffinity)
              << "    </body>\n";
    }
  }

  void cylinder(const std::string& name, const Eigen::Vector3d& c, double radius, double z_top,
                const std::string& attrs) {
    const Eigen::Vector3d centre(c.x(), c.y(), 0.5 * (z_top + bottom_));
    const double half = 0.5 * (z_top - bottom_);
    emit("      <geom name=\"" + name + "\" type=\"cylinder\" size=\"" + num(radius) + " " + num(half) +
             "\" pos=\"" + v3(centre) + "\" " + attrs + "/>\n",
         attrs, {centre, std::hypot(radius, half)});
  }

  const Scenario& sc_;
  const Route& route_;
  const Actors& actors_;
  std::string robot_file_;
  TouchdownSlipOptions slip_;
  BuildProgress& progress_;
  std::vector<SegmentFrame> frames_;
  double plane_z_ = 0.0;
  double bottom_ = 0.0;
  std::ostringstream assets_;
  std::ostringstream world_;                                  // the plane
  struct StaticBody {
    std::string name;
    std::string geoms;
    std::vector<Sphere> spheres;  // its geoms' bounding spheres
    bool hfield = false;          // a height field's body
  };
  std::vector<StaticBody> bodies_;                            // static bodies, in the order first opened
  std::size_t current_ = 0;
  std::ostringstream visual_;                                 // drawn-only geoms
  std::ostringstream parked_;                                 // parked cars (bodies of their own)
  std::vector<BodyBounds> parked_bodies_;                     // each parked car's body
  std::vector<HeightField> hfields_;
  std::unique_ptr<ValueNoise> noise_;
  int noise_segment_ = -1;
};

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// Adds a file to the VFS from memory (its name without the path, as mj_addFileVFS stores it).
bool addTextVFS(mjVFS* vfs, const std::string& name, const std::string& text) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(text.size())) != 0) return false;
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs, name.c_str())], text.data(), text.size());
  return true;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return in ? text.str() : std::string();
}

// The robot's MJCF as the simulator builds it: the file, or with the IMU on its mount (imu_mount).
std::string robotText(const Scenario& sc, const std::string& path, const WorldOptions& options) {
  const std::string text = readText(path);
  if (text.empty()) throw ScenarioError(sc.file + ": cannot read the robot model '" + path + "'");
  try {
    return withImuMount(text, options.imu_mount);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(path + ": " + e.what());
  }
}

std::array<int, 4> footGeoms(const mjModel* m, const std::string& robot_path) {
  std::array<int, 4> feet{};
  for (int leg = 0; leg < 4; ++leg) {
    const std::string name = std::string(kLegs[leg]) + "_foot";
    feet[leg] = mj_name2id(m, mjOBJ_GEOM, name.c_str());
    if (feet[leg] < 0) throw ScenarioError(robot_path + ": the robot has no foot geom '" + name + "'");
  }
  return feet;
}

// What the builder did to the robot, as XML comments after the world's opening line.
void recordMechanisms(std::string& mjcf, const std::vector<std::string>& notes) {
  if (notes.empty()) return;
  std::string block;
  for (const std::string& n : notes) block += "  <!-- " + n + " -->\n";
  mjcf.insert(mjcf.find('\n') + 1, block);
}

}  // namespace

World::World(const Scenario& scenario, const std::string& robot_mjcf_path, const WorldOptions& options)
    : scenario_(scenario), faults_(scenario_), route_(scenario_) {
  scenario_.ground.patches = faults_.groundPatches(scenario_.ground);
  installMujocoMessageHandlers();
  BuildProgress progress(scenario_.file);
  actors_ = Actors(scenario_, route_);
  const std::size_t slash = robot_mjcf_path.find_last_of('/');
  const std::string robot_file = slash == std::string::npos ? robot_mjcf_path : robot_mjcf_path.substr(slash + 1);

  MjcfBuilder builder(scenario_, route_, actors_, robot_file, options.touchdown_slip, progress);
  mjcf_ = builder.build();
  progress.note("compiling " + std::to_string(mjcf_.size() / 1000) + " kB of MJCF");
  compile(robot_mjcf_path, robot_file, options);
  try {
    for (const HeightField& hf : builder.heightFields()) {
      const int id = mj_name2id(model_, mjOBJ_HFIELD, hf.name.c_str());
      if (id < 0 || model_->hfield_nrow[id] != hf.nrow || model_->hfield_ncol[id] != hf.ncol) {
        throw ScenarioError(scenario_.file + ": height field '" + hf.name + "' did not compile as expected");
      }
      std::copy(hf.data.begin(), hf.data.end(), model_->hfield_data + model_->hfield_adr[id]);
    }
    actors_.bind(model_);
    applyMechanisms(robot_mjcf_path, options);
    data_ = mj_makeData(model_);
    placeRobot(robot_mjcf_path);
  } catch (...) {
    if (data_) mj_deleteData(data_);
    mj_deleteModel(model_);
    data_ = nullptr;
    model_ = nullptr;
    throw;
  }
  progress.finish(model_->ngeom);
}

void World::compile(const std::string& robot_mjcf_path, const std::string& robot_file, const WorldOptions& options) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (scenario_.sensors.mechanisms.imu_mount) {
    if (!addTextVFS(vfs.get(), robot_file, robotText(scenario_, robot_mjcf_path, options))) {
      throw ScenarioError(scenario_.file + ": cannot add the robot model to the MuJoCo VFS");
    }
  } else if (mj_addFileVFS(vfs.get(), nullptr, robot_mjcf_path.c_str()) != 0) {
    // MuJoCo 2.2.2's mj_addFileVFS reads `filename` rather than directory + filename (a bug fixed in
    // later versions), so pass the whole path as the file name: the VFS stores it without the path.
    throw ScenarioError(scenario_.file + ": cannot read the robot model '" + robot_mjcf_path + "'");
  }
  const char* kWorldFile = "coral_world.xml";
  if (!addTextVFS(vfs.get(), kWorldFile, mjcf_)) {
    throw ScenarioError(scenario_.file + ": cannot create the world file in the MuJoCo VFS");
  }
  char error[1024] = "";
  model_ = mj_loadXML(kWorldFile, vfs.get(), error, sizeof(error));
  if (!model_) {
    std::string msg(error);
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    throw ScenarioError(scenario_.file + ": cannot build the MuJoCo world: " + msg);
  }
}

void World::placeRobot(const std::string& robot_mjcf_path) {
  // Robot standing at the route start, facing along the route, feet just touching the surface.
  const int root = mj_name2id(model_, mjOBJ_JOINT, "root");
  if (root < 0 || model_->jnt_type[root] != mjJNT_FREE) {
    throw ScenarioError(robot_mjcf_path + ": the robot has no free joint named 'root'");
  }
  const RoutePoint start = route_.at(0.0);
  double* q = data_->qpos + model_->jnt_qposadr[root];
  q[0] = start.position.x();
  q[1] = start.position.y();
  q[2] = start.position.z() + 0.6;
  q[3] = std::cos(0.5 * start.heading);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * start.heading);
  for (const char* leg : kLegs) {
    const std::pair<const char*, double> joints[] = {
        {"_hip_x", kStandHipX}, {"_hip_y", kStandHipY}, {"_knee", kStandKnee}};
    for (const auto& [suffix, value] : joints) {
      const std::string name = std::string(leg) + suffix;
      const int j = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
      if (j < 0) throw ScenarioError(robot_mjcf_path + ": the robot has no joint '" + name + "'");
      data_->qpos[model_->jnt_qposadr[j]] = value;
    }
  }
  // Height so that the foot over the highest ground touches it (all four on a flat start): the ground
  // under each foot is found by a ray down onto the terrain.
  mj_kinematics(model_, data_);
  const mjtByte terrain_only[mjNGROUP] = {1, 0, 0, 0, 0, 0};
  double trunk_z = -std::numeric_limits<double>::infinity();
  for (const char* leg : kLegs) {
    const std::string name = std::string(leg) + "_foot";
    const int g = mj_name2id(model_, mjOBJ_GEOM, name.c_str());
    if (g < 0) throw ScenarioError(robot_mjcf_path + ": the robot has no foot geom '" + name + "'");
    const double* c = data_->geom_xpos + 3 * g;
    const mjtNum from[3] = {c[0], c[1], c[2] + 2.0};
    const mjtNum down[3] = {0.0, 0.0, -1.0};
    int hit = -1;
    const double dist = mj_ray(model_, data_, from, down, terrain_only, 1, -1, &hit);
    const double ground = dist >= 0.0 ? from[2] - dist : start.position.z();
    const double below_trunk = q[2] - (c[2] - model_->geom_size[3 * g]);  // trunk to foot bottom
    trunk_z = std::max(trunk_z, ground - kFootPenetration + below_trunk);
  }
  q[2] = trunk_z;

  // The start pose is also keyframe 0 ("start"): mj_resetDataKeyframe(m, d, 0) returns here. (qpos0
  // stays the model's: it is the hinges' reference angle, so changing it would change kinematics.)
  actors_.update(0.0, data_);
  if (model_->nkey > 0) {
    std::copy(data_->qpos, data_->qpos + model_->nq, model_->key_qpos);
    std::copy(data_->mocap_pos, data_->mocap_pos + 3 * model_->nmocap, model_->key_mpos);
    std::copy(data_->mocap_quat, data_->mocap_quat + 4 * model_->nmocap, model_->key_mquat);
  }
  mj_forward(model_, data_);
}

void World::applyMechanisms(const std::string& robot_mjcf_path, const WorldOptions& options) {
  const ErrorMechanisms& on = scenario_.sensors.mechanisms;
  std::vector<std::string> notes;
  if (on.imu_mount) {
    const ImuMountOptions& o = options.imu_mount;
    char line[256];
    std::snprintf(line, sizeof(line), "imu_mount: the imu site on body imu_mount, %.4g kg on x/y/z slides of %.6g N/m, "
                  "%.6g N s/m (%.4g Hz, damping ratio %.3g)", o.mass, o.stiffness(), o.damping(), o.frequency,
                  o.damping_ratio);
    notes.push_back(line);
  }
  if (on.kinematic_calibration) {
    link_errors_ = drawLinkLengthErrors(scenario_.seed, options.kinematic_calibration);
    try {
      applyLinkLengthErrors(model_, *link_errors_);
    } catch (const std::invalid_argument& e) {
      throw ScenarioError(robot_mjcf_path + ": " + e.what());
    }
    notes.push_back("kinematic_calibration: link length errors " + describe(*link_errors_));
  }
  if (on.foot_compression) {
    foot_law_ = applyFootCompression(model_, footGeoms(model_, robot_mjcf_path), options.foot_compression);
    char line[256];
    std::snprintf(line, sizeof(line), "foot_compression: terrain contact %.6g N/m, %.6g N s/m (%.3g mm at %.4g N), "
                  "impratio %.6g", foot_law_->stiffness, foot_law_->damping, 1e3 * foot_law_->compression,
                  foot_law_->design_load, foot_law_->impratio);
    notes.push_back(line);
  }
  if (on.touchdown_slip) {
    char line[128];
    std::snprintf(line, sizeof(line), "touchdown_slip: ground friction %.3g where the scenario gives the default",
                  options.touchdown_slip.rubber_on_concrete);
    notes.push_back(line);
  }
  recordMechanisms(mjcf_, notes);
}

World::~World() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

}  // namespace coral::sim
