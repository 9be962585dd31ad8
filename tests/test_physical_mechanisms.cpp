// The physical error mechanisms of the simulated world (sim/imu_mount, sim/foot_compression,
// sim/touchdown_slip, sim/kinematic_calibration), each shown from its physics: the IMU mount rings at its
// design frequency, the stance foot sinks by the rubber's compression, a compliant rubber-on-concrete contact
// slides further at touchdown, and the robot's links are as long as drawn.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "common/source_paths.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"
#include "tests/mujoco_models.hpp"

namespace coral::sim {
namespace {

const std::string kRobot = coral::robotModelPath().string();
const char* const kLegs[] = {"FL", "FR", "HL", "HR"};

// A short scenario with only the named physical mechanisms on.
Scenario scenarioWith(const std::string& name, const std::vector<bool ErrorMechanisms::*>& on) {
  Scenario sc = loadScenario(coral::scenariosDir().string() + "/" + name + ".yaml");
  sc.sensors.mechanisms = ErrorMechanisms::ideal();
  for (auto flag : on) sc.sensors.mechanisms.*flag = true;
  return sc;
}

// |DFT| of x (sampled at `rate`) at frequency f.
double amplitudeAt(const std::vector<double>& x, double rate, double f) {
  std::complex<double> sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += x[i] * std::polar(1.0, -2.0 * std::numbers::pi * f * i / rate);
  return std::abs(sum);
}

// The frequency in [lo, hi] (0.5 Hz grid) where |DFT| peaks.
double peakFrequency(const std::vector<double>& x, double rate, double lo, double hi) {
  double best = lo, best_a = -1.0;
  for (double f = lo; f <= hi; f += 0.5) {
    const double a = amplitudeAt(x, rate, f);
    if (a > best_a) best_a = a, best = f;
  }
  return best;
}

// ------------------------------------------------------------------------------------------- imu_mount

TEST(ImuMount, StiffnessAndDampingFollowTheDesignPoint) {
  const ImuMountOptions o;
  EXPECT_NEAR(std::sqrt(o.stiffness() / o.mass) / (2.0 * std::numbers::pi), o.frequency, 1e-9);
  EXPECT_NEAR(o.damping() / (2.0 * std::sqrt(o.stiffness() * o.mass)), o.damping_ratio, 1e-12);
}

// A 30 kg trunk on a vertical slide, tapped once: the IMU site on its mount rings at the mount's resonance,
// decaying at its damping ratio, while the trunk itself only moves off.
TEST(ImuMount, TappedTrunkRingsAtTheDesignFrequency) {
  const std::string trunk = R"(<mujoco><option timestep="0.001" gravity="0 0 0" integrator="Euler"/>
  <worldbody><body name="trunk"><joint name="root" type="slide" axis="0 0 1"/>
  <inertial pos="0 0 0" mass="30" diaginertia="1 1 1"/><site name="imu" pos="0.1 0 0.05" size="0.01"/>
  </body></worldbody></mujoco>)";
  const ImuMountOptions o;
  const test::MjModelPtr model = test::compileMjcf(withImuMount(trunk, o));
  ASSERT_NE(model, nullptr);
  mjModel* m = model.get();
  const test::MjDataPtr data(mj_makeData(m));
  mjData* d = data.get();
  const int site = mj_name2id(m, mjOBJ_SITE, "imu");
  ASSERT_GE(site, 0);
  EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_BODY, m->site_bodyid[site])), "imu_mount");
  const int body = mj_name2id(m, mjOBJ_BODY, "trunk");
  std::vector<double> accel;
  double v_prev = 0.0;
  for (int i = 0; i < 1000; ++i) {
    d->xfrc_applied[6 * body + 2] = i == 0 ? 3000.0 : 0.0;  // a 3 N s tap
    mj_step(m, d);
    mjtNum v[6];
    mj_objectVelocity(m, d, mjOBJ_SITE, site, v, 0);
    accel.push_back((v[5] - v_prev) / m->opt.timestep);
    v_prev = v[5];
  }
  const double damped = o.frequency * std::sqrt(1.0 - o.damping_ratio * o.damping_ratio);
  EXPECT_NEAR(peakFrequency(accel, 1000.0, 5.0, 300.0), damped, 1.5);
  // Logarithmic decrement over ten periods gives the damping ratio back.
  auto peakIn = [&](std::size_t from) {
    double a = 0.0;
    const std::size_t to = from + static_cast<std::size_t>(1000.0 / damped) + 1;
    for (std::size_t i = from; i < to; ++i) a = std::max(a, std::abs(accel[i]));
    return a;
  };
  const std::size_t period = static_cast<std::size_t>(std::lround(1000.0 / damped));
  const double delta = std::log(peakIn(5) / peakIn(5 + 10 * period)) / 10.0;
  EXPECT_NEAR(delta / std::sqrt(4.0 * std::numbers::pi * std::numbers::pi + delta * delta), o.damping_ratio, 0.02);
}

TEST(ImuMount, BadRobotTextIsAClearError) {
  EXPECT_THROW(withImuMount("<mujoco/>", {}), std::invalid_argument);
  ImuMountOptions o;
  o.mass = 0.0;
  EXPECT_THROW(withImuMount("<site name=\"imu\"/>", o), std::invalid_argument);
}

// Trotting on the flat: with the mount, the IMU site's vertical acceleration has its strongest component
// above the gait's band at the mount's resonance; on the rigid trunk (ideal) there is no such peak.
TEST(ImuMount, TrottingRobotsImuRingsAtTheMountsResonance) {
  std::vector<double> ratio;
  for (bool mounted : {false, true}) {
    World w(scenarioWith("flat_loop", mounted ? std::vector{&ErrorMechanisms::imu_mount}
                                              : std::vector<bool ErrorMechanisms::*>{}),
            kRobot);
    const mjModel* m = w.model();
    const int site = mj_name2id(m, mjOBJ_SITE, "imu");
    ASSERT_EQ(std::string(mj_id2name(m, mjOBJ_BODY, m->site_bodyid[site])), mounted ? "imu_mount" : "trunk");
    Simulation sim(w);
    std::vector<double> accel;
    double v_prev = 0.0;
    for (int i = 0; i < 4000; ++i) {
      ASSERT_TRUE(sim.step());
      mjtNum v[6];
      mj_objectVelocity(m, w.data(), mjOBJ_SITE, site, v, 0);
      if (i >= 1000) accel.push_back((v[5] - v_prev) / m->opt.timestep);  // after the first second
      v_prev = v[5];
    }
    if (mounted) {
      EXPECT_NEAR(peakFrequency(accel, 1000.0, 30.0, 300.0), ImuMountOptions{}.frequency, 6.0);
    }
    double band = 0.0, off = 0.0;  // the resonance band against the band just above it
    for (double f = 50.0; f <= 70.0; f += 1.0) band += amplitudeAt(accel, 1000.0, f);
    for (double f = 100.0; f <= 120.0; f += 1.0) off += amplitudeAt(accel, 1000.0, f);
    ratio.push_back(band / off);
  }
  std::cout << "50-70 Hz over 100-120 Hz acceleration amplitude: rigid " << ratio[0] << ", mounted " << ratio[1]
            << "\n";
  EXPECT_GT(ratio[1], 3.0 * ratio[0]);
}

TEST(ImuMount, TheLegsKeepTheirJointAddresses) {
  World ideal(scenarioWith("flat_loop", {}), kRobot);
  World mounted(scenarioWith("flat_loop", {&ErrorMechanisms::imu_mount}), kRobot);
  EXPECT_EQ(mounted.model()->nv, ideal.model()->nv + 3);
  for (const char* leg : kLegs) {
    for (const char* joint : {"_hip_x", "_hip_y", "_knee"}) {
      const std::string name = std::string(leg) + joint;
      const int a = mj_name2id(ideal.model(), mjOBJ_JOINT, name.c_str());
      const int b = mj_name2id(mounted.model(), mjOBJ_JOINT, name.c_str());
      EXPECT_EQ(ideal.model()->jnt_dofadr[a], mounted.model()->jnt_dofadr[b]) << name;
    }
  }
  EXPECT_NE(mounted.mjcf().find("<!-- imu_mount:"), std::string::npos);
  EXPECT_EQ(ideal.mjcf().find("<!--"), std::string::npos);
}

// ------------------------------------------------------------------------------------ foot_compression

TEST(FootCompression, RubberFiguresFollowTheirSources) {
  const FootCompressionOptions o;
  EXPECT_NEAR(o.youngsModulus(), 5.52e6, 0.02e6);  // Gent: 70 Shore A ~ 5.5 MPa
  const double d = o.compression(150.0, 0.04);
  const double e_star = o.youngsModulus() / (1.0 - o.poisson_ratio * o.poisson_ratio);
  EXPECT_NEAR(4.0 / 3.0 * e_star * std::sqrt(0.04) * std::pow(d, 1.5), 150.0, 1e-9);
  EXPECT_GT(d, 1e-3);
  EXPECT_LT(d, 3e-3);
  const double zeta = o.dampingRatio();  // a free oscillation of that damping loses 1 - e per half period
  EXPECT_NEAR(std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta)), o.restitution, 1e-12);
}

// Mean depth of FL's contact (the foot centre's drop below the nominal radius) against its normal force in
// settled stance (the foot centre's vertical speed under 1 cm/s: the rubber's damping carries no load), over
// 3 s of trot.
struct StanceDepth {
  double depth = 0.0, force = 0.0;
  int samples = 0;
};
StanceDepth stanceDepth(World& w, double lo, double hi) {
  Simulation sim(w);
  const mjModel* m = w.model();
  const mjData* d = w.data();
  const int foot = mj_name2id(m, mjOBJ_GEOM, "FL_foot");
  StanceDepth s;
  for (int i = 0; i < 4000 && sim.step(); ++i) {
    if (i < 1000) continue;
    mjtNum v[6];
    mj_objectVelocity(m, d, mjOBJ_GEOM, foot, v, 0);
    if (std::abs(v[5]) > 0.01) continue;
    for (int c = 0; c < d->ncon; ++c) {
      if (d->contact[c].geom1 != foot && d->contact[c].geom2 != foot) continue;
      mjtNum f[6];
      mj_contactForce(m, d, c, f);
      if (f[0] < lo || f[0] > hi) continue;
      s.depth += -d->contact[c].dist;
      s.force += f[0];
      ++s.samples;
    }
  }
  s.depth /= s.samples;
  s.force /= s.samples;
  return s;
}

TEST(FootCompression, StanceFootSinksByTheRubbersCompressionUnderTheRobotsWeight) {
  World w(scenarioWith("flat_loop", {&ErrorMechanisms::foot_compression}), kRobot);
  ASSERT_TRUE(w.footContactLaw().has_value());
  const FootContactLaw& law = *w.footContactLaw();
  // The design load is the robot's weight on two feet.
  double mass = 0.0;
  for (int b = 1; b < w.model()->nbody; ++b) mass += w.model()->body_mass[b];
  EXPECT_NEAR(law.design_load, 0.5 * mass * 9.81, 1.0);
  EXPECT_NEAR(law.compression, FootCompressionOptions{}.compression(law.design_load, 0.04), 1e-12);
  // The four feet are alike, so one law (from the first foot's inverse weight) is every foot's.
  const mjModel* m = w.model();
  const double w0 = m->body_invweight0[2 * m->geom_bodyid[mj_name2id(m, mjOBJ_GEOM, "FL_foot")]];
  for (const char* leg : kLegs) {
    const int g = mj_name2id(m, mjOBJ_GEOM, (std::string(leg) + "_foot").c_str());
    EXPECT_NEAR(m->body_invweight0[2 * m->geom_bodyid[g]], w0, 1e-3 * w0) << leg;
  }
  const StanceDepth s = stanceDepth(w, 0.8 * law.design_load, 1.2 * law.design_load);
  ASSERT_GT(s.samples, 50);
  std::cout << "stance: " << s.force << " N, foot centre " << 1e3 * s.depth << " mm below its radius (Hertz at "
            << law.design_load << " N: " << 1e3 * law.compression << " mm)\n";
  EXPECT_NEAR(s.depth, s.force / law.stiffness, 0.05 * s.depth);  // the rubber's spring, whatever the leg's pose
  EXPECT_NEAR(s.depth, law.compression, 0.2 * law.compression);
}

TEST(FootCompression, SoftPatchesKeepTheirOwnGive) {
  Scenario sc = parseScenario(R"(name: soft
seed: 1
duration: 5
speed: 0.85
route: {width: 2.0, segments: [{straight: {length: 6}}]}
ground: {patches: [{from: 2, to: 4, soft: true}]}
sensors: {profile: ideal, mechanisms: {foot_compression: true}}
)",
                              "soft.yaml");
  const World w(sc, kRobot);
  const mjModel* m = w.model();
  int soft = 0, rubber = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_priority[g] < 1 || m->geom_contype[g] == 0) continue;
    if (m->geom_solref[mjNREF * g] == 0.05) ++soft;
    if (m->geom_solref[mjNREF * g] < 0.0) ++rubber;
  }
  EXPECT_GT(soft, 0);
  EXPECT_GT(rubber, 0);
}

// A shank or thigh on the terrain is a rigid link's contact, not the rubber's: the links outrank the terrain.
TEST(FootCompression, OnlyTheFeetAreRubber) {
  const World w(scenarioWith("stairs", {&ErrorMechanisms::foot_compression}), kRobot);
  const mjModel* m = w.model();
  for (const char* leg : kLegs) {
    for (const char* part : {"_foot", "_shank", "_thigh"}) {
      const int g = mj_name2id(m, mjOBJ_GEOM, (std::string(leg) + part).c_str());
      ASSERT_GE(g, 0);
      EXPECT_EQ(m->geom_priority[g], std::string(part) == "_foot" ? 0 : 2) << leg << part;
      EXPECT_DOUBLE_EQ(m->geom_solref[mjNREF * g], 0.02);
    }
  }
}

// ------------------------------------------------------------------------------------- touchdown_slip

// How far the feet's contact points slide (mm per touchdown) in the first 30 ms of their stances, over 7 s
// of trot.
double touchdownSlide(World& w) {
  Simulation sim(w);
  const mjModel* m = w.model();
  const mjData* d = w.data();
  double slide = 0.0;
  int touchdowns = 0;
  std::array<double, 4> touchdown{-1.0, -1.0, -1.0, -1.0};
  std::array<bool, 4> before{};
  std::array<int, 4> feet{};
  for (int f = 0; f < 4; ++f) feet[f] = mj_name2id(m, mjOBJ_GEOM, (std::string(kLegs[f]) + "_foot").c_str());
  for (int i = 0; i < 8000 && sim.step(); ++i) {
    for (int f = 0; f < 4; ++f) {
      int contact = -1;
      for (int c = 0; c < d->ncon; ++c)
        if (d->contact[c].geom1 == feet[f] || d->contact[c].geom2 == feet[f]) contact = c;
      if (contact >= 0 && !before[f] && d->time > 1.0) touchdown[f] = d->time, ++touchdowns;
      before[f] = contact >= 0;
      if (contact < 0 || touchdown[f] < 0.0 || d->time - touchdown[f] >= 0.03) continue;
      mjtNum v[6];  // the foot's velocity at the contact point
      mj_objectVelocity(m, d, mjOBJ_GEOM, feet[f], v, 0);
      const double* p = d->contact[contact].pos;
      const double* c = d->geom_xpos + 3 * feet[f];
      const double r[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
      slide += std::hypot(v[3] + v[1] * r[2] - v[2] * r[1], v[4] + v[2] * r[0] - v[0] * r[2]) * m->opt.timestep;
    }
  }
  return 1e3 * slide / touchdowns;
}

TEST(TouchdownSlip, RubberOnConcreteFrictionOnTheDefaultGroundOnly) {
  const World w(scenarioWith("flat_loop", {&ErrorMechanisms::touchdown_slip}), kRobot);
  const mjModel* m = w.model();
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_priority[g] >= 1) {
      EXPECT_DOUBLE_EQ(m->geom_friction[3 * g], 0.7) << g;
    }
  EXPECT_DOUBLE_EQ(groundFriction(1.0, false, {}), 0.7);
  EXPECT_DOUBLE_EQ(groundFriction(1.0, true, {}), 1.0);  // a patch's friction is its own
  EXPECT_DOUBLE_EQ(groundFriction(0.4, false, {}), 0.4);  // so is a scenario's ground friction
}

// On the rubber's compliant contact the normal load builds up over the compression while the foot still
// moves, and mu N limits the friction: with rubber on concrete (mu 0.7 against 1.0) the landing feet slide
// further (about 10 % on the flat trot: most touchdowns stay inside the friction cone).
TEST(TouchdownSlip, LandingFootSlidesFurtherOnRubberOnConcrete) {
  World grip(scenarioWith("flat_loop", {&ErrorMechanisms::foot_compression}), kRobot);
  World slip(scenarioWith("flat_loop", {&ErrorMechanisms::foot_compression, &ErrorMechanisms::touchdown_slip}),
             kRobot);
  const double a = touchdownSlide(grip), b = touchdownSlide(slip);
  std::cout << "contact point slides " << a << " mm (mu 1.0) and " << b << " mm (mu 0.7) per touchdown\n";
  EXPECT_GT(b, 1.05 * a);
}

// ------------------------------------------------------------------------------- kinematic_calibration

TEST(KinematicCalibration, ErrorsAreDrawnOncePerSeedAtTheirSpread) {
  const KinematicCalibrationOptions o;
  const LinkLengthErrors a = drawLinkLengthErrors(7, o), b = drawLinkLengthErrors(7, o), c = drawLinkLengthErrors(8, o);
  EXPECT_EQ(a.thigh, b.thigh);
  EXPECT_EQ(a.shank, b.shank);
  EXPECT_NE(a.thigh, c.thigh);
  double sum_sq = 0.0, worst = 0.0;
  const int seeds = 500;
  for (int s = 0; s < seeds; ++s) {
    const LinkLengthErrors e = drawLinkLengthErrors(s, o);
    for (int leg = 0; leg < 4; ++leg) {
      for (double x : {e.thigh[leg], e.shank[leg]}) sum_sq += x * x, worst = std::max(worst, std::abs(x));
    }
  }
  EXPECT_NEAR(std::sqrt(sum_sq / (8 * seeds)), o.link_length_std, 0.1 * o.link_length_std);
  EXPECT_LE(worst, o.clip * o.link_length_std);
}

// The simulated robot's knee-to-foot and hip-to-knee distances are the nominal ones plus the drawn errors.
TEST(KinematicCalibration, TheSimulatedRobotsLinksHaveTheDrawnLengths) {
  const World ideal(scenarioWith("stairs", {}), kRobot);
  const World w(scenarioWith("stairs", {&ErrorMechanisms::kinematic_calibration}), kRobot);
  ASSERT_TRUE(w.linkLengthErrors().has_value());
  const LinkLengthErrors& e = *w.linkLengthErrors();
  auto norm = [](const mjtNum* p) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); };
  for (int leg = 0; leg < 4; ++leg) {
    const std::string name = kLegs[leg];
    const int shank = mj_name2id(w.model(), mjOBJ_BODY, (name + "_shank").c_str());
    const int foot = mj_name2id(w.model(), mjOBJ_SITE, (name + "_foot").c_str());
    EXPECT_NEAR(norm(w.model()->body_pos + 3 * shank), norm(ideal.model()->body_pos + 3 * shank) + e.thigh[leg], 1e-12);
    EXPECT_NEAR(norm(w.model()->site_pos + 3 * foot), norm(ideal.model()->site_pos + 3 * foot) + e.shank[leg], 1e-12);
    EXPECT_GT(std::abs(e.thigh[leg]) + std::abs(e.shank[leg]), 0.0);
  }
  // The longest leg stands on the ground; the others hang at most their length difference above it.
  const mjData* d = w.data();
  int touching = 0;
  for (const char* leg : kLegs) {
    const int g = mj_name2id(w.model(), mjOBJ_GEOM, (std::string(leg) + "_foot").c_str());
    for (int c = 0; c < d->ncon; ++c) touching += d->contact[c].geom1 == g || d->contact[c].geom2 == g;
  }
  EXPECT_GE(touching, 1);
  EXPECT_NE(w.mjcf().find("<!-- kinematic_calibration:"), std::string::npos);
}

}  // namespace
}  // namespace coral::sim
