#pragma once
// Radar ego-velocity: the velocity of the radar, in its own frame, from one scan's Doppler, assuming most
// points are static. A static point at unit direction u seen from a radar moving with v has Doppler
// d = -(u . v) (messages.hpp's sign).
//
// Two estimators (paper Sec. III-A):
//   Single RANSAC (Kellner et al. 2013; the EKF-RIO baseline): the 3-D model d_i = -u_i . v fitted by
//     RANSAC on 3-point minimal sets, then least squares on the inliers.
//   Decoupled RANSAC (the paper's):
//     1. xy plane: each point's Doppler projected to the plane,
//        d_i r_i / r_xy,i = -(cos a_i v_x + sin a_i v_y) with a_i its azimuth (the sinusoid of Kellner 2014),
//        RANSAC on 2-point sets -> (v_x, v_y), which removes dynamic points and noise without trusting
//        elevation (the model leaves v_z out: a point at elevation e carries sin(e) v_z as residual here);
//     2. z: with (v_x, v_y) held fixed, the full model d_i = -(x_i v_x + y_i v_y + z_i v_z) / r_i leaves one
//        unknown; every stage-1 inlier proposes v_z and the proposal the points agree with best (within the
//        tighter elevation_inlier_threshold) wins, which removes points whose elevation is wrong (the
//        paper holds v_x fixed in an xz-plane fit; holding v_y too keeps the model exact sideways);
//     3. least squares of the 3-D model on what remains. Its covariance also holds its difference to the full
//        3-D model refitted from it: the xy stage's model error when the radar moves vertically (the .cpp).
// Every RANSAC stage scores its hypotheses by MSAC (Torr and Zisserman 2000: squared residuals capped at the
// threshold) rather than by the inlier count, and refits a hypothesis on its inliers until the set stops
// growing (LO-RANSAC, Chum et al. 2003): on recorded scans whose static points span a narrow azimuth, the
// count alone often preferred a wrong model that a few zero-Doppler clutter points fit (x/y RMSE on the
// flat loop 0.13/0.23 m/s before, 0.10/0.17 after). Both RANSACs get the same scoring, so the comparison
// between them stays the paper's.
// Both return "no estimate" with a reason instead of a wild number: too few points, ill-conditioned
// geometry (cond(H^T H) at or over max_condition_number), a fit whose stated sigma on some axis is at or
// over max_sigma (reve: without that test its own v_z RMSE on the recorded stairs rose from 0.25 to 0.46
// m/s), or a consensus of fewer than 1 - outlier_probability of the points (ours). The covariance is the
// inliers' residual variance times (H^T H)^-1, the residual variance floored at the Doppler quantisation's,
// resolution^2 / 12 (quantised Dopplers of a still radar are often all 0, and a zero covariance would claim
// a certainty the bins do not give), plus reve's sigma offset on the diagonal.
// Standstill (reve's rule): when more than standstill_share of the gated points have |Doppler| under
// zero_velocity_threshold, the estimate is v = 0 with the still points' covariance, and is marked.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "estimator/method_switches.hpp"
#include "messages/messages.hpp"

namespace coral::estimator {

// Defaults are reve's (the ego-velocity estimator of EKF-RIO, Doer and Trommer 2020; its
// params_demo_dataset.yaml and radar_ego_velocity_estimator.cpp), in this project's radar frame (x boresight,
// y left, z up; reve's is x right, y forward, z up), except where marked "ours" with the reason.
struct RadarEgoVelocityOptions {
  EgoVelocityRansac ransac = EgoVelocityRansac::Decoupled;
  double min_range = 0.25, max_range = 100.0;  // m (reve min_dist / max_dist)
  double max_azimuth = 60.0 * M_PI / 180.0;    // rad, |azimuth| gate (reve azimuth_thresh_deg)
  // rad, |elevation| gate (reve elevation_thresh_deg). It was 15 deg here: that dropped 25 % of the real
  // TI recording's points and 31-47 % of the simulated ones and left v_z poorly observed.
  double max_elevation = 60.0 * M_PI / 180.0;
  double min_intensity = 5.0;      // dB SNR gate (reve min_db)
  double inlier_threshold = 0.15;  // m/s Doppler residual (reve inlier_thresh)
  // m/s, ours: the decoupled RANSAC's z stage: with (v_x, v_y) held, one parameter is left and the test can
  // be tight; a wrong elevation shifts the Doppler by about v_z times the elevation error, so 0.06 m/s (two
  // sigma of a chip radar's Doppler noise and quantisation, ~0.03 m/s) rejects errors beyond ~8 deg at
  // stair-climbing v_z. Assumed.
  double elevation_inlier_threshold = 0.06;
  // Assumed share of outliers, for the iteration count (reve outlier_prob) and the majority test (ours).
  double outlier_probability = 0.4;
  double success_probability = 0.9999;  // (reve success_prob): 37 iterations for 3-point sets
  // Standstill: more than standstill_share of the gated points under zero_velocity_threshold (reve
  // thresh_zero_velocity 0.05 m/s and allowed_outlier_percentage 0.25).
  double zero_velocity_threshold = 0.05;  // m/s
  double standstill_share = 0.75;
  double max_condition_number = 1e3;  // of H^T H, the normal equations' matrix (reve's test on H^T H)
  // m/s, largest stated sigma per axis (reve max_sigma_x/y/z = 0.2 right, 0.15 forward, 0.2 up, here x
  // forward, y left, z up).
  Eigen::Vector3d max_sigma = Eigen::Vector3d(0.15, 0.2, 0.2);
  // m/s per axis added in quadrature to a moving fit's stated sigma (reve sigma_offset_radar_x/y/z = 0.05
  // right, 0.025 forward, 0.05 up): what the residual spread does not see, mostly v_z pulled towards zero
  // by wrong elevations (errors in the regressors; a bias, not noise). Of the recorded stairs estimates
  // (seed 3) beyond 5 stated sigmas when it was added: single 6.4 % without it, 1.7 % with it; decoupled 19.5 %
  // and 5.6 %.
  Eigen::Vector3d sigma_offset = Eigen::Vector3d(0.025, 0.05, 0.05);
  // m/s, Doppler bin width: the floor of the residual variance is doppler_resolution^2 / 12. Ours (reve
  // states a fixed 0.025 m/s per axis at standstill instead): 0.08 m/s, the Co-RaL AWR1843 configuration
  // (sensors/radar_options.hpp [CoRaL]), which the simulated radar uses too; the TI demo recording's bins are 0.125 m/s.
  double doppler_resolution = 0.08;
  int min_points = 5;   // ours: gated points needed to try (reve: 3)
  int min_inliers = 4;  // inliers needed to accept (reve: 4, its residual variance divides by n - 3)
};

struct EgoVelocity {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // m/s, radar frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // (m/s)^2
  std::vector<int> inliers;                                  // indices into the scan's points
  bool zero_velocity = false;
};

struct EgoVelocityResult {
  std::optional<EgoVelocity> estimate;  // empty: no estimate, see `reason`
  std::string reason;
};

// The body's velocity from the radar's: the radar at t_BR (rotation R_BR) on a body turning at omega_B moves
// at v_R = R_BR^T (v_B + omega_B x t_BR), so v_B = R_BR v_R - omega_B x t_BR; the covariance rotates with
// it (the gyro's noise, ~1e-3 rad/s at a 0.56 m lever arm, is negligible beside the radar's).
EgoVelocity toBody(const EgoVelocity& radar, const Eigen::Matrix3d& R_BR, const Eigen::Vector3d& t_BR,
                   const Eigen::Vector3d& omega_B);

class RadarEgoVelocity {
 public:
  explicit RadarEgoVelocity(RadarEgoVelocityOptions options = {}, std::uint64_t seed = 1);
  EgoVelocityResult estimate(const msg::RadarScan& scan);
  const RadarEgoVelocityOptions& options() const { return options_; }

 private:
  struct Point {
    Eigen::Vector3d u;  // unit direction
    Eigen::Vector3d p;  // position
    double doppler;
    int index;
    // The Doppler residual of the model d = -u . v at v.
    double residual(const Eigen::Vector3d& v) const { return doppler + u.dot(v); }
  };
  // A local optimisation's result: its set and the 3-D fit on it (none, with the reason, when that fails).
  struct Consensus {
    std::vector<int> set;
    std::optional<EgoVelocity> fit;
    std::string reason;
  };
  int iterations(int sample_size) const;
  std::size_t draw(std::size_t n);
  std::optional<Eigen::Matrix3d> normalMatrix(const std::vector<Point>& points, const std::vector<int>& use,
                                             std::string& reason) const;
  double quantisationVariance() const;
  std::optional<EgoVelocity> leastSquares(const std::vector<Point>& points, const std::vector<int>& use,
                                          std::string& reason) const;
  std::optional<EgoVelocity> accepted(std::optional<EgoVelocity> fit, std::size_t consensus, std::size_t points,
                                      std::string& reason) const;
  std::vector<int> inliersOf(const std::vector<Point>& points, const Eigen::Vector3d& v) const;
  Consensus grownConsensus(const std::vector<Point>& points, std::vector<int> set) const;
  std::vector<Point> gate(const msg::RadarScan& scan) const;
  bool standstill(const std::vector<Point>& points) const;
  EgoVelocityResult still(const std::vector<Point>& points) const;
  EgoVelocityResult single(const std::vector<Point>& points);
  EgoVelocityResult decoupled(const std::vector<Point>& points);

  RadarEgoVelocityOptions options_;
  std::uint64_t state_;  // splitmix64 state: the RANSAC's own deterministic sample stream
};

}  // namespace coral::estimator
