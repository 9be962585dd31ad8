// Proves that the two descriptions of the robot agree: models/spot_like.xml (MJCF, what MuJoCo
// simulates) and models/spot_like.urdf (what the estimator reads through urdfdom). Both files are
// loaded with their real parsers (mj_loadXML, urdf::parseURDFFile); nothing about the robot's
// geometry is hard-coded here except the names of the frames that must exist.
//
// Checked:
//  1. Forward kinematics: at 500 random joint configurations (uniform within the joint limits,
//     fixed seed) the pose relative to `trunk` of every foot, of `radar` and `imu`, and of every
//     body/link agree (position to 1e-9 m, rotation matrix to 1e-9), as do the joint axes
//     expressed in the trunk frame. The URDF side chains joint origins and joint motions walking
//     the tree from `trunk` to the link; the MuJoCo side uses mj_kinematics.
//  2. Total mass, each body/link's mass, centre-of-mass position and inertia tensor agree.
//  3. Joint limits (and jnt_limited), joint axes, joint placement (parent/child, origin), and the
//     URDF effort limit equals the bound of the motor actuator with the joint's name.
//  4. Joint names, 12 actuated joints, foot sphere radius and foot position agree.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include "common/source_paths.hpp"
#include "tests/mujoco_models.hpp"

namespace {

constexpr double kFkTol = 1e-9;      // m (positions) and unitless (rotation matrix entries)
constexpr double kParamTol = 1e-12;  // parameters parsed from the same decimal text
constexpr int kNumConfigs = 500;
constexpr std::uint64_t kSeed = 20240611ULL;

const std::string kRootLink = "trunk";
const std::array<std::string, 4> kLegs = {"FL", "FR", "HL", "HR"};

std::string modelPath(const char* file) { return (coral::sourceDir() / "models" / file).string(); }

std::string fmtV(const Eigen::Vector3d& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%.12g, %.12g, %.12g)", v.x(), v.y(), v.z());
  return buf;
}

std::string fmtM(const Eigen::Matrix3d& m) {
  std::ostringstream os;
  os.precision(12);
  os << "[" << m.row(0) << "; " << m.row(1) << "; " << m.row(2) << "]";
  return os.str();
}

Eigen::Vector3d toEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Quaterniond toEigen(const urdf::Rotation& r) { return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized(); }

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = toEigen(p.rotation).toRotationMatrix();
  T.translation() = toEigen(p.position);
  return T;
}

Eigen::Vector3d mjVec(const mjtNum* v) { return {v[0], v[1], v[2]}; }

Eigen::Matrix3d mjMat(const mjtNum* m) {  // MuJoCo matrices are row-major 3x3
  Eigen::Matrix3d R;
  R << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return R;
}

Eigen::Quaterniond mjQuat(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized(); }

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// Angle-free comparison of two orientations: largest entry of the difference of rotation matrices.
double rotDiff(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return maxAbs(a - b); }

bool isMovable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
}

const char* urdfJointType(int t) {
  switch (t) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

class RobotModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    char err[1000] = "";
    mj_.reset(mj_loadXML(modelPath("spot_like.xml").c_str(), nullptr, err, sizeof err));
    mjError_ = err;
    try {
      urdf_ = urdf::parseURDFFile(modelPath("spot_like.urdf"));
    } catch (const std::exception& e) {
      urdfError_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    mj_.reset();
    urdf_.reset();
  }

  void SetUp() override {
    ASSERT_TRUE(mj_) << "mj_loadXML(" << modelPath("spot_like.xml") << ") failed: " << mjError_;
    ASSERT_TRUE(urdf_) << "urdf::parseURDFFile(" << modelPath("spot_like.urdf") << ") failed: " << urdfError_;
    ASSERT_TRUE(urdf_->getRoot());
    ASSERT_EQ(urdf_->getRoot()->name, kRootLink) << "URDF root link";
    data_.reset(mj_makeData(mj_.get()));
    ASSERT_TRUE(data_);
  }

  const mjModel* m() const { return mj_.get(); }
  mjData* d() const { return data_.get(); }

  int mjId(mjtObj type, const std::string& name) const { return mj_name2id(m(), type, name.c_str()); }
  std::string mjName(mjtObj type, int id) const {
    const char* n = mj_id2name(m(), type, id);
    return n ? n : "";
  }

  // All URDF joints that move (here: revolute), sorted by name.
  std::vector<urdf::JointConstSharedPtr> urdfMovableJoints() const {
    std::vector<urdf::JointConstSharedPtr> out;
    for (const auto& [name, j] : urdf_->joints_)
      if (isMovable(*j)) out.push_back(j);
    return out;
  }

  // Joints from `trunk` down to `tip`, in root-to-tip order, found by walking the URDF tree.
  std::vector<urdf::JointConstSharedPtr> urdfChain(const std::string& tip) const {
    std::vector<urdf::JointConstSharedPtr> chain;
    urdf::LinkConstSharedPtr link = urdf_->getLink(tip);
    if (!link) {
      ADD_FAILURE() << "URDF has no link '" << tip << "'";
      return chain;
    }
    while (link->name != kRootLink) {
      if (!link->parent_joint || !link->getParent()) {
        ADD_FAILURE() << "URDF link '" << tip << "' is not below '" << kRootLink << "'";
        return {};
      }
      chain.push_back(link->parent_joint);
      link = link->getParent();
    }
    std::reverse(chain.begin(), chain.end());
    return chain;
  }

  // Motion of a joint at position q, in the joint (= child link) frame.
  static Eigen::Isometry3d jointMotion(const urdf::Joint& j, double q) {
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis = toEigen(j.axis).normalized();
    switch (j.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: M.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix(); break;
      case urdf::Joint::PRISMATIC: M.translation() = q * axis; break;
      case urdf::Joint::FIXED: break;
      default: ADD_FAILURE() << "URDF joint '" << j.name << "' has unsupported type " << urdfJointType(j.type);
    }
    return M;
  }

  // Pose of URDF link `tip` in the `trunk` frame at joint positions q (by joint name).
  Eigen::Isometry3d urdfPoseInTrunk(const std::string& tip, const std::map<std::string, double>& q) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (const auto& j : urdfChain(tip)) {
      double qj = 0.0;
      if (isMovable(*j)) {
        auto it = q.find(j->name);
        if (it == q.end())
          ADD_FAILURE() << "no position for URDF joint '" << j->name << "'";
        else
          qj = it->second;
      }
      T = T * toEigen(j->parent_to_joint_origin_transform) * jointMotion(*j, qj);
    }
    return T;
  }

  // Sets MuJoCo qpos: free joint(s) at identity, named joints from q; runs mj_kinematics.
  void mjSetConfiguration(const std::map<std::string, double>& q) const {
    mju_copy(d()->qpos, m()->qpos0, m()->nq);
    for (int j = 0; j < m()->njnt; ++j) {
      if (m()->jnt_type[j] == mjJNT_FREE) {
        mjtNum* qp = d()->qpos + m()->jnt_qposadr[j];
        qp[0] = qp[1] = qp[2] = 0.0;
        qp[3] = 1.0;
        qp[4] = qp[5] = qp[6] = 0.0;
      }
    }
    for (const auto& [name, value] : q) {
      const int j = mjId(mjOBJ_JOINT, name);
      if (j < 0) {
        ADD_FAILURE() << "MJCF has no joint '" << name << "'";
        continue;
      }
      d()->qpos[m()->jnt_qposadr[j]] = value;
    }
    mj_kinematics(m(), d());
  }

  Eigen::Isometry3d mjTrunk() const {
    const int b = mjId(mjOBJ_BODY, kRootLink);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = mjMat(d()->xmat + 9 * b);
    T.translation() = mjVec(d()->xpos + 3 * b);
    return T;
  }

  // World pose of an MJCF site or body, relative to the trunk body.
  Eigen::Isometry3d mjSiteInTrunk(int s) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = mjMat(d()->site_xmat + 9 * s);
    T.translation() = mjVec(d()->site_xpos + 3 * s);
    return mjTrunk().inverse() * T;
  }
  Eigen::Isometry3d mjBodyInTrunk(int b) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = mjMat(d()->xmat + 9 * b);
    T.translation() = mjVec(d()->xpos + 3 * b);
    return mjTrunk().inverse() * T;
  }

  static coral::test::MjModelPtr mj_;
  static urdf::ModelInterfaceSharedPtr urdf_;
  static std::string mjError_;
  static std::string urdfError_;
  coral::test::MjDataPtr data_;
};

coral::test::MjModelPtr RobotModel::mj_;
urdf::ModelInterfaceSharedPtr RobotModel::urdf_;
std::string RobotModel::mjError_;
std::string RobotModel::urdfError_;

std::vector<std::string> footNames() {
  std::vector<std::string> out;
  for (const auto& leg : kLegs) out.push_back(leg + "_foot");
  return out;
}

std::string fmtConfig(const std::map<std::string, double>& q) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& [n, v] : q) os << n << "=" << v << " ";
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// 1. Forward kinematics
// ---------------------------------------------------------------------------------------------

TEST_F(RobotModel, ForwardKinematicsAgreeAtRandomConfigurations) {
  const auto joints = urdfMovableJoints();
  ASSERT_FALSE(joints.empty());
  for (const auto& j : joints) ASSERT_TRUE(j->limits) << "URDF joint '" << j->name << "' has no <limit>";

  // Frames compared: URDF link <-> MJCF site of the same name.
  std::vector<std::string> frames = footNames();
  frames.push_back("radar");
  frames.push_back("imu");
  std::vector<int> siteIds;
  for (const auto& f : frames) {
    ASSERT_TRUE(urdf_->getLink(f)) << "URDF has no link '" << f << "'";
    const int s = mjId(mjOBJ_SITE, f);
    ASSERT_GE(s, 0) << "MJCF has no site '" << f << "'";
    siteIds.push_back(s);
  }
  // Bodies compared: every MJCF body except world <-> URDF link of the same name.
  std::vector<int> bodyIds;
  for (int b = 1; b < m()->nbody; ++b) {
    ASSERT_TRUE(urdf_->getLink(mjName(mjOBJ_BODY, b))) << "URDF has no link for MJCF body '" << mjName(mjOBJ_BODY, b) << "'";
    bodyIds.push_back(b);
  }

  struct Worst {
    double pos = 0, rot = 0;
    std::map<std::string, double> qPos, qRot;
    Eigen::Vector3d urdfP, mjP;
    Eigen::Matrix3d urdfR, mjR;
  };
  std::map<std::string, Worst> worst;  // by frame / body / joint-axis key
  auto record = [&](const std::string& key, const Eigen::Isometry3d& u, const Eigen::Isometry3d& mj,
                    const std::map<std::string, double>& q) {
    Worst& w = worst[key];
    const double dp = maxAbs(u.translation() - mj.translation());
    const double dr = rotDiff(u.linear(), mj.linear());
    if (dp >= w.pos) {
      w.pos = dp;
      w.qPos = q;
      w.urdfP = u.translation();
      w.mjP = mj.translation();
    }
    if (dr >= w.rot) {
      w.rot = dr;
      w.qRot = q;
      w.urdfR = u.linear();
      w.mjR = mj.linear();
    }
  };
  std::map<std::string, double> worstAxis;
  std::map<std::string, std::string> worstAxisMsg;

  std::mt19937_64 rng(kSeed);
  for (int k = 0; k < kNumConfigs; ++k) {
    std::map<std::string, double> q;
    for (const auto& j : joints) {
      std::uniform_real_distribution<double> u(j->limits->lower, j->limits->upper);
      q[j->name] = u(rng);
    }
    mjSetConfiguration(q);

    for (size_t i = 0; i < frames.size(); ++i)
      record("site " + frames[i], urdfPoseInTrunk(frames[i], q), mjSiteInTrunk(siteIds[i]), q);
    for (int b : bodyIds) {
      const std::string name = mjName(mjOBJ_BODY, b);
      record("body " + name, urdfPoseInTrunk(name, q), mjBodyInTrunk(b), q);
    }
    // Joint axes in the trunk frame: URDF axis is in the child-link (joint) frame.
    const Eigen::Matrix3d Rtrunk = mjTrunk().linear();
    for (const auto& j : joints) {
      const int jid = mjId(mjOBJ_JOINT, j->name);
      if (jid < 0) continue;  // reported by the joint tests
      const Eigen::Vector3d au = urdfPoseInTrunk(j->child_link_name, q).linear() * toEigen(j->axis).normalized();
      const Eigen::Vector3d am = Rtrunk.transpose() * mjVec(d()->xaxis + 3 * jid);
      const double e = maxAbs(au - am);
      if (e >= worstAxis[j->name]) {
        worstAxis[j->name] = e;
        worstAxisMsg[j->name] = "URDF " + fmtV(au) + " vs MJCF " + fmtV(am) + " at " + fmtConfig(q);
      }
    }
  }

  double maxPos = 0, maxRot = 0, maxAx = 0;
  for (const auto& [key, w] : worst) maxPos = std::max(maxPos, w.pos), maxRot = std::max(maxRot, w.rot);
  for (const auto& [name, e] : worstAxis) maxAx = std::max(maxAx, e);
  std::printf("[ INFO     ] %d configurations, %zu frames/bodies: max position error %.3g m, max |dR| %.3g, max axis error %.3g\n",
              kNumConfigs, worst.size(), maxPos, maxRot, maxAx);

  for (const auto& [key, w] : worst) {
    EXPECT_LE(w.pos, kFkTol) << key << ": position relative to trunk differs by " << w.pos << " m; URDF "
                             << fmtV(w.urdfP) << " vs MJCF " << fmtV(w.mjP) << " at " << fmtConfig(w.qPos);
    EXPECT_LE(w.rot, kFkTol) << key << ": orientation relative to trunk differs (max |dR| " << w.rot << "); URDF "
                             << fmtM(w.urdfR) << " vs MJCF " << fmtM(w.mjR) << " at " << fmtConfig(w.qRot);
  }
  for (const auto& [name, e] : worstAxis)
    EXPECT_LE(e, kFkTol) << "joint '" << name << "': axis in trunk frame differs by " << e << ": " << worstAxisMsg[name];
  EXPECT_EQ(worst.size(), frames.size() + bodyIds.size());
}

TEST_F(RobotModel, RadarAndImuFramesAgreeAndAreAxisAligned) {
  mjSetConfiguration({});
  for (const std::string f : {"radar", "imu"}) {
    SCOPED_TRACE(f);
    ASSERT_TRUE(urdf_->getLink(f)) << "URDF has no link '" << f << "'";
    const int s = mjId(mjOBJ_SITE, f);
    ASSERT_GE(s, 0) << "MJCF has no site '" << f << "'";
    const auto chain = urdfChain(f);
    for (const auto& j : chain)
      EXPECT_EQ(j->type, urdf::Joint::FIXED) << f << " is attached to the trunk through movable joint " << j->name;
    const Eigen::Isometry3d u = urdfPoseInTrunk(f, {});
    const Eigen::Isometry3d mj = mjSiteInTrunk(s);
    EXPECT_LE(maxAbs(u.translation() - mj.translation()), kFkTol)
        << f << " position in trunk: URDF " << fmtV(u.translation()) << " vs MJCF " << fmtV(mj.translation());
    EXPECT_LE(rotDiff(u.linear(), Eigen::Matrix3d::Identity()), kParamTol) << f << " URDF orientation " << fmtM(u.linear());
    EXPECT_LE(rotDiff(mj.linear(), Eigen::Matrix3d::Identity()), kParamTol) << f << " MJCF orientation " << fmtM(mj.linear());
    EXPECT_EQ(m()->site_bodyid[s], mjId(mjOBJ_BODY, kRootLink)) << "MJCF site " << f << " is not on the trunk body";
  }
}

// ---------------------------------------------------------------------------------------------
// 2. Mass and inertia
// ---------------------------------------------------------------------------------------------

TEST_F(RobotModel, MassesCentresOfMassAndInertiasAgree) {
  double urdfTotal = 0.0;
  std::set<std::string> urdfMassive;
  for (const auto& [name, link] : urdf_->links_) {
    if (link->inertial && link->inertial->mass > 0.0) {
      urdfTotal += link->inertial->mass;
      urdfMassive.insert(name);
    }
  }
  EXPECT_NEAR(urdfTotal, mj_getTotalmass(m()), kParamTol) << "total mass: URDF " << urdfTotal << " kg vs MJCF "
                                                         << mj_getTotalmass(m()) << " kg";

  // Expected bodies: trunk + 4 x (hip, thigh, shank).
  std::set<std::string> expected = {kRootLink};
  for (const auto& leg : kLegs)
    for (const char* part : {"_hip", "_thigh", "_shank"}) expected.insert(leg + part);
  std::set<std::string> mjBodies;
  for (int b = 1; b < m()->nbody; ++b) mjBodies.insert(mjName(mjOBJ_BODY, b));
  EXPECT_EQ(mjBodies, expected) << "MJCF bodies (without world)";
  EXPECT_EQ(urdfMassive, expected) << "URDF links with mass";

  for (int b = 1; b < m()->nbody; ++b) {
    const std::string name = mjName(mjOBJ_BODY, b);
    SCOPED_TRACE("body/link " + name);
    const auto link = urdf_->getLink(name);
    ASSERT_TRUE(link) << "URDF has no link '" << name << "'";
    ASSERT_TRUE(link->inertial) << "URDF link '" << name << "' has no <inertial>";
    const urdf::Inertial& in = *link->inertial;

    EXPECT_NEAR(in.mass, m()->body_mass[b], kParamTol) << name << " mass: URDF " << in.mass << " vs MJCF " << m()->body_mass[b];

    const Eigen::Vector3d cu = toEigen(in.origin.position);
    const Eigen::Vector3d cm = mjVec(m()->body_ipos + 3 * b);
    EXPECT_LE(maxAbs(cu - cm), kParamTol) << name << " centre of mass: URDF " << fmtV(cu) << " vs MJCF " << fmtV(cm);

    // Inertia tensors about the COM, expressed in the link/body frame.
    Eigen::Matrix3d Iu;
    Iu << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d Ru = toEigen(in.origin.rotation).toRotationMatrix();
    Iu = Ru * Iu * Ru.transpose();
    const Eigen::Matrix3d Rm = mjQuat(m()->body_iquat + 4 * b).toRotationMatrix();
    const Eigen::Matrix3d Im = Rm * mjVec(m()->body_inertia + 3 * b).asDiagonal() * Rm.transpose();
    EXPECT_LE(maxAbs(Iu - Im), kParamTol) << name << " inertia: URDF " << fmtM(Iu) << " vs MJCF " << fmtM(Im);
    EXPECT_LE(maxAbs(Iu - Eigen::Matrix3d(Iu.diagonal().asDiagonal())), kParamTol)
        << name << " URDF inertia is not diagonal in the link frame: " << fmtM(Iu);
  }
}

// ---------------------------------------------------------------------------------------------
// 3. Joints and actuators
// ---------------------------------------------------------------------------------------------

TEST_F(RobotModel, JointLimitsAxesPlacementAndEffortAgree) {
  for (const auto& j : urdfMovableJoints()) {
    SCOPED_TRACE("joint " + j->name);
    const int jid = mjId(mjOBJ_JOINT, j->name);
    ASSERT_GE(jid, 0) << "MJCF has no joint '" << j->name << "'";
    ASSERT_EQ(j->type, urdf::Joint::REVOLUTE) << j->name << " URDF type " << urdfJointType(j->type);
    EXPECT_EQ(m()->jnt_type[jid], mjJNT_HINGE) << j->name << " MJCF type " << m()->jnt_type[jid];
    ASSERT_TRUE(j->limits) << "URDF joint '" << j->name << "' has no <limit>";

    // Limits.
    EXPECT_TRUE(m()->jnt_limited[jid]) << j->name << " is not limited in MJCF";
    const mjtNum* range = m()->jnt_range + 2 * jid;
    EXPECT_NEAR(j->limits->lower, range[0], kParamTol)
        << j->name << " lower limit: URDF " << j->limits->lower << " vs MJCF " << range[0];
    EXPECT_NEAR(j->limits->upper, range[1], kParamTol)
        << j->name << " upper limit: URDF " << j->limits->upper << " vs MJCF " << range[1];
    EXPECT_LT(range[0], range[1]) << j->name << " empty range";

    // Axis (both in the child link / body frame).
    const Eigen::Vector3d au = toEigen(j->axis).normalized();
    const Eigen::Vector3d am = mjVec(m()->jnt_axis + 3 * jid);
    EXPECT_LE(maxAbs(au - am), kParamTol) << j->name << " axis: URDF " << fmtV(au) << " vs MJCF " << fmtV(am);
    EXPECT_LE(maxAbs(mjVec(m()->jnt_pos + 3 * jid)), kParamTol)
        << j->name << " MJCF joint is offset from its body origin by " << fmtV(mjVec(m()->jnt_pos + 3 * jid))
        << " (URDF joints sit at the child link origin)";

    // Placement: the joint moves the child link relative to the parent link, at the same origin.
    const int b = m()->jnt_bodyid[jid];
    EXPECT_EQ(mjName(mjOBJ_BODY, b), j->child_link_name) << j->name << " child";
    EXPECT_EQ(mjName(mjOBJ_BODY, m()->body_parentid[b]), j->parent_link_name) << j->name << " parent";
    EXPECT_EQ(m()->body_jntnum[b], 1) << "MJCF body " << mjName(mjOBJ_BODY, b) << " has " << m()->body_jntnum[b] << " joints";
    const Eigen::Vector3d pu = toEigen(j->parent_to_joint_origin_transform.position);
    const Eigen::Vector3d pm = mjVec(m()->body_pos + 3 * b);
    EXPECT_LE(maxAbs(pu - pm), kParamTol) << j->name << " origin: URDF " << fmtV(pu) << " vs MJCF body_pos " << fmtV(pm);
    const Eigen::Matrix3d Ru = toEigen(j->parent_to_joint_origin_transform.rotation).toRotationMatrix();
    const Eigen::Matrix3d Rm = mjQuat(m()->body_quat + 4 * b).toRotationMatrix();
    EXPECT_LE(rotDiff(Ru, Rm), kParamTol) << j->name << " origin rotation: URDF " << fmtM(Ru) << " vs MJCF " << fmtM(Rm);

    // Effort limit == bound of the motor actuator with the joint's name (gear 1: ctrl is torque).
    const int a = mjId(mjOBJ_ACTUATOR, j->name);
    ASSERT_GE(a, 0) << "MJCF has no actuator named '" << j->name << "'";
    EXPECT_EQ(m()->actuator_trntype[a], mjTRN_JOINT) << "actuator " << j->name;
    EXPECT_EQ(m()->actuator_trnid[2 * a], jid) << "actuator " << j->name << " drives joint "
                                                << mjName(mjOBJ_JOINT, m()->actuator_trnid[2 * a]);
    // A <motor>: no activation dynamics, fixed gain 1, no bias.
    EXPECT_EQ(m()->actuator_dyntype[a], mjDYN_NONE) << "actuator " << j->name;
    EXPECT_EQ(m()->actuator_gaintype[a], mjGAIN_FIXED) << "actuator " << j->name;
    EXPECT_EQ(m()->actuator_biastype[a], mjBIAS_NONE) << "actuator " << j->name;
    EXPECT_EQ(m()->actuator_gainprm[mjNGAIN * a], 1.0) << "actuator " << j->name;
    const double gear = m()->actuator_gear[6 * a];
    EXPECT_EQ(gear, 1.0) << "actuator " << j->name << " gear " << gear;
    EXPECT_TRUE(m()->actuator_ctrllimited[a]) << "actuator " << j->name << " is not ctrllimited";
    const mjtNum* cr = m()->actuator_ctrlrange + 2 * a;
    EXPECT_NEAR(gear * cr[0], -j->limits->effort, kParamTol)
        << j->name << ": URDF effort " << j->limits->effort << " vs MJCF torque lower bound " << gear * cr[0];
    EXPECT_NEAR(gear * cr[1], j->limits->effort, kParamTol)
        << j->name << ": URDF effort " << j->limits->effort << " vs MJCF torque upper bound " << gear * cr[1];
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Names, counts, feet
// ---------------------------------------------------------------------------------------------

TEST_F(RobotModel, JointNamesAndActuatedJointCountAgree) {
  std::set<std::string> expected;
  for (const auto& leg : kLegs)
    for (const char* j : {"_hip_x", "_hip_y", "_knee"}) expected.insert(leg + j);

  std::set<std::string> urdfJoints;
  for (const auto& j : urdfMovableJoints()) urdfJoints.insert(j->name);

  std::set<std::string> mjJoints;
  int nFree = 0;
  for (int j = 0; j < m()->njnt; ++j) {
    if (m()->jnt_type[j] == mjJNT_FREE) {
      ++nFree;
      EXPECT_EQ(mjName(mjOBJ_BODY, m()->jnt_bodyid[j]), kRootLink) << "free joint not on the trunk";
      continue;
    }
    mjJoints.insert(mjName(mjOBJ_JOINT, j));
  }
  std::set<std::string> mjActuated;
  for (int a = 0; a < m()->nu; ++a) {
    EXPECT_EQ(m()->actuator_trntype[a], mjTRN_JOINT) << "actuator " << mjName(mjOBJ_ACTUATOR, a);
    const std::string jn = mjName(mjOBJ_JOINT, m()->actuator_trnid[2 * a]);
    EXPECT_EQ(mjName(mjOBJ_ACTUATOR, a), jn) << "actuator name differs from the joint it drives";
    mjActuated.insert(jn);
  }

  EXPECT_EQ(urdfJoints.size(), 12u);
  EXPECT_EQ(urdfJoints, expected) << "URDF movable joints";
  EXPECT_EQ(mjJoints, expected) << "MJCF non-free joints";
  EXPECT_EQ(urdfJoints, mjJoints);
  EXPECT_EQ(m()->nu, 12) << "MJCF actuators";
  EXPECT_EQ(mjActuated, expected) << "MJCF actuated joints";
  EXPECT_EQ(nFree, 1) << "MJCF free joints";
  EXPECT_EQ(m()->nq, 7 + 12);
  EXPECT_EQ(m()->nv, 6 + 12);
}

TEST_F(RobotModel, FootSphereRadiusAndPositionAgree) {
  for (const auto& leg : kLegs) {
    const std::string shank = leg + "_shank", foot = leg + "_foot";
    SCOPED_TRACE(foot);

    // URDF: the (single) collision sphere on the shank, and the foot frame link.
    const auto link = urdf_->getLink(shank);
    ASSERT_TRUE(link) << "URDF has no link '" << shank << "'";
    std::vector<urdf::CollisionSharedPtr> spheres;
    for (const auto& c : link->collision_array)
      if (c && c->geometry && c->geometry->type == urdf::Geometry::SPHERE) spheres.push_back(c);
    ASSERT_EQ(spheres.size(), 1u) << "URDF link '" << shank << "' must have exactly one collision sphere";
    const double ru = std::static_pointer_cast<urdf::Sphere>(spheres[0]->geometry)->radius;
    const Eigen::Vector3d pu = toEigen(spheres[0]->origin.position);

    // MJCF: sphere geom named like the foot, on the shank body.
    const int g = mjId(mjOBJ_GEOM, foot);
    ASSERT_GE(g, 0) << "MJCF has no geom '" << foot << "'";
    EXPECT_EQ(m()->geom_type[g], mjGEOM_SPHERE) << "MJCF geom " << foot << " type " << m()->geom_type[g];
    EXPECT_EQ(mjName(mjOBJ_BODY, m()->geom_bodyid[g]), shank) << "MJCF geom " << foot << " body";
    const double rm = m()->geom_size[3 * g];
    const Eigen::Vector3d pm = mjVec(m()->geom_pos + 3 * g);

    EXPECT_NEAR(ru, rm, kParamTol) << foot << " radius: URDF " << ru << " m vs MJCF " << rm << " m";
    EXPECT_LE(maxAbs(pu - pm), kParamTol) << foot << " sphere centre in " << shank << ": URDF " << fmtV(pu) << " vs MJCF "
                                          << fmtV(pm);

    // The foot frame (URDF link / MJCF site) is the sphere centre in both files.
    const auto footLink = urdf_->getLink(foot);
    ASSERT_TRUE(footLink && footLink->parent_joint) << "URDF has no link '" << foot << "' with a parent joint";
    EXPECT_EQ(footLink->parent_joint->type, urdf::Joint::FIXED) << foot << " joint type";
    EXPECT_EQ(footLink->parent_joint->parent_link_name, shank) << foot << " parent";
    const Eigen::Vector3d fu = toEigen(footLink->parent_joint->parent_to_joint_origin_transform.position);
    EXPECT_LE(maxAbs(fu - pu), kParamTol) << "URDF " << foot << " frame " << fmtV(fu) << " vs sphere centre " << fmtV(pu);
    const int s = mjId(mjOBJ_SITE, foot);
    ASSERT_GE(s, 0) << "MJCF has no site '" << foot << "'";
    EXPECT_EQ(mjName(mjOBJ_BODY, m()->site_bodyid[s]), shank) << "MJCF site " << foot << " body";
    const Eigen::Vector3d fm = mjVec(m()->site_pos + 3 * s);
    EXPECT_LE(maxAbs(fm - pm), kParamTol) << "MJCF " << foot << " site " << fmtV(fm) << " vs sphere centre " << fmtV(pm);
    EXPECT_LE(maxAbs(fu - fm), kParamTol) << foot << " frame in " << shank << ": URDF " << fmtV(fu) << " vs MJCF " << fmtV(fm);
  }
}

// Massless URDF links are frames; each must be an MJCF site (and vice versa), so no frame is
// silently present in only one file.
TEST_F(RobotModel, FrameLinksAndSitesCorrespond) {
  std::set<std::string> urdfFrames, mjSites;
  for (const auto& [name, link] : urdf_->links_)
    if (!link->inertial || link->inertial->mass <= 0.0) urdfFrames.insert(name);
  for (int s = 0; s < m()->nsite; ++s) mjSites.insert(mjName(mjOBJ_SITE, s));
  EXPECT_EQ(urdfFrames, mjSites) << "massless URDF links vs MJCF sites";
  std::set<std::string> expected = {"radar", "imu"};
  for (const auto& f : footNames()) expected.insert(f);
  EXPECT_EQ(urdfFrames, expected);
}

}  // namespace
