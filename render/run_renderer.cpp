#include "render/run_renderer.hpp"

#include "common/so3.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "messages/run_folder.hpp"
#include "render/method_style.hpp"
#include "render/offscreen_context.hpp"
#include "render/path_strips.hpp"
#include "render/trajectory_alignment.hpp"
#include "render/view_culling.hpp"
#include "sim/geom_groups.hpp"

namespace fs = std::filesystem;

namespace coral::render {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The world as simulated: world.mjb holds it whole; world.xml lacks the trail height fields' data.
mjModel* loadWorld(const std::string& directory, const std::string& robot_mjcf, std::vector<std::string>& notes) {
  const fs::path mjb = msg::runFilePath(directory, msg::run_file::kWorldModel);
  char error[1024] = "";
  if (fs::exists(mjb)) {
    mjModel* m = mj_loadModel(mjb.c_str(), nullptr);
    if (!m) throw msg::DatasetError(mjb.string(), 0, "", "MuJoCo cannot load this compiled model");
    return m;
  }
  const fs::path xml = msg::runFilePath(directory, msg::run_file::kWorldXml);
  if (!fs::exists(xml))
    throw msg::DatasetError(xml.string(), 0, "", "missing: the run folder has neither world.mjb nor world.xml");
  notes.push_back("world.mjb missing (a run recorded before coral sim wrote it): trail height fields are drawn flat");
  std::ifstream in(xml, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  // MuJoCo 2.2.2 stores a file added by its whole path under its bare name (sim/world.cpp does the same),
  // which is how world.xml includes the robot.
  if (mj_addFileVFS(&vfs, nullptr, robot_mjcf.c_str()) != 0 ||
      mj_makeEmptyFileVFS(&vfs, "world.xml", static_cast<int>(text.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw std::runtime_error("cannot read the robot model '" + robot_mjcf + "'");
  }
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "world.xml")], text.data(), text.size());
  mjModel* m = mj_loadXML("world.xml", &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (!m) {
    std::string message(error);
    std::replace(message.begin(), message.end(), '\n', ' ');
    throw msg::DatasetError(xml.string(), 0, "", "MuJoCo cannot load it: " + message);
  }
  return m;
}

// A path to draw: vertices at least path_spacing apart, with the time each was reached.
struct DrawnPath {
  std::string label;
  Colour colour;
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  std::vector<msg::PoseStamped> poses;  // the full-rate trajectory, for the current position
};

double distanceToSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s = ab.squaredNorm() > 0.0 ? std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (x - (a + s * ab)).norm();
}

// Vertices at least `spacing` apart, then only those where the path bends: a vertex goes while every
// vertex it stands for stays within `tolerance` of the straight segment that replaces them.
DrawnPath makePath(std::string label, Colour colour, const std::vector<msg::PoseStamped>& poses, double spacing,
                   double tolerance) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  for (const msg::PoseStamped& q : poses)
    if (p.empty() || (q.position - p.back()).norm() >= spacing) t.push_back(q.t), p.push_back(q.position);
  DrawnPath path{std::move(label), colour, {}, {}, poses};
  if (p.empty()) return path;
  path.t.push_back(t[0]), path.p.push_back(p[0]);
  std::size_t from = 0;  // the last vertex kept
  for (std::size_t i = 1; i < p.size(); ++i) {
    bool straight = i + 1 < p.size();  // can the segment from -> i + 1 stand for the vertices up to i?
    for (std::size_t j = from + 1; straight && j <= i; ++j)
      straight = distanceToSegment(p[j], p[from], p[i + 1]) <= tolerance;
    if (!straight) path.t.push_back(t[i]), path.p.push_back(p[i]), from = i;
  }
  return path;
}

constexpr int kCameraShadowSize = 2048;  // px, the follow camera's shadow map (RenderOptions::shadow_size)

mjvGeom* addGeom(mjvScene& scene) { return scene.ngeom < scene.maxgeom ? scene.geoms + scene.ngeom++ : nullptr; }

void addSphere(mjvScene& scene, int type, const Eigen::Vector3d& p, double radius, const Colour& c) {
  mjvGeom* g = addGeom(scene);
  if (!g) return;
  const mjtNum size[3] = {radius, radius, radius};
  const mjtNum pos[3] = {p.x(), p.y(), p.z()};
  const float rgba[4] = {kLitGain * c.r, kLitGain * c.g, kLitGain * c.b, 1.0f};
  mjv_initGeom(g, type, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
}

void addVertex(std::vector<float>& xyz, const Eigen::Vector3d& p) {
  xyz.insert(xyz.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
}

// The reflectance of the surface MuJoCo would mirror the scene in: its first opaque plane or box with any.
float firstReflectance(const mjvScene& scene) {
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& g = scene.geoms[i];
    if ((g.type == mjGEOM_PLANE || g.type == mjGEOM_BOX) && g.rgba[3] >= 1.0f && g.reflectance > 0.0f)
      return g.reflectance;
  }
  return 0.0f;
}

int textWidth(const mjrContext& con, const std::string& text) {
  int w = 0;
  for (unsigned char c : text) w += c < 127 ? con.charWidth[c] : 0;
  return w;
}

// One legend row: a colour swatch and the text on a dark panel, its top-left corner at (x, y_top).
void legendRow(const mjrContext& con, int x, int y_top, int width, const std::string& text, const Colour* swatch) {
  const int h = con.charHeight + 4;
  const mjrRect row{x, y_top - h, width, h};
  mjr_rectangle(row, 0.1f, 0.1f, 0.1f, 0.75f);
  const int sw = swatch ? h : 0;
  if (swatch) mjr_rectangle({x + 3, y_top - h + 3, sw - 6, h - 6}, swatch->r, swatch->g, swatch->b, 1.0f);
  const int tw = textWidth(con, text) + 6;
  mjr_label({x + sw, y_top - h, tw, h}, mjFONT_NORMAL, text.c_str(), 0.1f, 0.1f, 0.1f, 0.0f, 1.0f, 1.0f, 1.0f, &con);
}

void legend(const mjrContext& con, const mjrRect& viewport, bool right,
            const std::vector<std::pair<std::string, const Colour*>>& rows, int y_top) {
  const int h = con.charHeight + 4;
  int width = 0;
  for (const auto& r : rows) width = std::max(width, textWidth(con, r.first) + 12 + (r.second ? h : 0));
  const int x = right ? viewport.width - width - 6 : 6;
  for (const auto& r : rows) {
    legendRow(con, x, y_top, width, r.first, r.second);
    y_top -= h;
  }
}

}  // namespace

struct RunRenderer::Impl {
  const RunRecording& run;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  std::unique_ptr<OffscreenContext> context;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  int root_qpos = -1;
  std::array<int, msg::kJoints> joint_qpos{};
  std::vector<std::array<double, msg::kJoints>> joints;  // encoder angles, each holding its last valid value
  std::vector<int> actor_mocap;                          // per actors.csv body: its mocap index, or -1
  std::vector<DrawnPath> paths;                          // [0] the ground truth, then the estimates
  std::vector<PathStrip> strips;                         // per path, its vertices up to the frame's time
  std::vector<std::vector<RadarPointView>> radar;
  Eigen::Isometry3d T_BR = Eigen::Isometry3d::Identity();
  Eigen::Vector3d overview_lookat = Eigen::Vector3d::Zero();
  double overview_distance = 10.0;
  bool camera_shadow = false;  // the shadow map follows the camera's focus (RenderOptions::follow_shadow_radius)

  explicit Impl(const RunRecording& r) : run(r) {}
  ~Impl() {
    if (model) mjv_freeScene(&scene);
    context.reset();
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }

  void pose(double t);
  void place(double t, const RenderOptions& o);
  void decorate(double t, const RenderOptions& o);
  void centreShadows();
};

RunRenderer::RunRenderer(const RunRecording& run, const std::string& robot_mjcf, RenderOptions options)
    : impl_(std::make_unique<Impl>(run)), options_(options) {
  Impl& s = *impl_;
  s.model = loadWorld(run.directory, robot_mjcf, notes_);
  s.data = mj_makeData(s.model);
  const int root = mj_name2id(s.model, mjOBJ_JOINT, "root");
  if (root < 0 || s.model->jnt_type[root] != mjJNT_FREE)
    throw std::runtime_error(run.directory + ": the world's robot has no free joint named 'root'");
  s.root_qpos = s.model->jnt_qposadr[root];
  for (int j = 0; j < msg::kJoints; ++j) {
    const int id = mj_name2id(s.model, mjOBJ_JOINT, msg::kJointNames[j]);
    if (id < 0) throw std::runtime_error(run.directory + ": the world's robot has no joint " + msg::kJointNames[j]);
    s.joint_qpos[j] = s.model->jnt_qposadr[id];
  }
  // Encoder angles; before a joint's first valid reading it stands at the model's reference posture.
  std::array<double, msg::kJoints> held{};
  for (int j = 0; j < msg::kJoints; ++j) held[j] = s.model->qpos0[s.joint_qpos[j]];
  for (const msg::JointState& js : run.dataset.joints) {
    for (int j = 0; j < msg::kJoints; ++j)
      if (js.valid[j] && std::isfinite(js.position[j])) held[j] = js.position[j];
    s.joints.push_back(held);
  }
  if (run.dataset.joints.empty()) notes_.push_back("no joint encoder data: the legs stand in the model's posture");

  for (const std::string& body : run.actors.bodies) {
    const int id = mj_name2id(s.model, mjOBJ_BODY, body.c_str());
    s.actor_mocap.push_back(id >= 0 ? s.model->body_mocapid[id] : -1);
    if (s.actor_mocap.back() < 0) notes_.push_back("actors.csv names '" + body + "', which the world has not as a mocap body");
  }
  if (run.actors.t.empty() && s.model->nmocap > 0)
    notes_.push_back("actors.csv missing: the actors stand where the world placed them at t = 0");

  s.paths.push_back(makePath("ground truth", kTruthVideoColour, run.dataset.ground_truth, options_.path_spacing,
                             options_.path_tolerance));
  for (std::size_t i = 0; i < run.estimates.size(); ++i)
    s.paths.push_back(makePath(run.estimates[i].name, methodColour(run.estimates[i].name, static_cast<int>(i)),
                               alignAtFirstPose(run.estimates[i].poses, run.dataset.ground_truth),
                               options_.path_spacing, options_.path_tolerance));
  s.radar = classifyRadarPoints(run);
  s.T_BR.linear() = run.dataset.meta.T_BR.rotation.normalized().toRotationMatrix();
  s.T_BR.translation() = run.dataset.meta.T_BR.translation;

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const msg::PoseStamped& p : run.dataset.ground_truth) lo = lo.cwiseMin(p.position), hi = hi.cwiseMax(p.position);
  s.overview_lookat = 0.5 * (lo + hi);
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 4.0}) + 4.0;  // m, with a margin around the path
  s.overview_distance = 0.5 * extent / std::tan(0.5 * s.model->vis.global.fovy * kDeg) / std::cos(
      (90.0 + options_.overview_elevation) * kDeg);

  s.model->vis.quality.offsamples = std::max(0, options_.multisamples);
  if (options_.slices > 0) s.model->vis.quality.numslices = options_.slices;
  if (options_.stacks > 0) s.model->vis.quality.numstacks = options_.stacks;
  if (options_.box_quads > 0) s.model->vis.quality.numquads = options_.box_quads;
  // The follow camera's shadow map (RenderOptions::follow_shadow_radius): MuJoCo's spans stat.extent times
  // vis.map.shadowclip either side of the sun's axis, which render() moves onto the camera's focus. Only
  // where its texels are no coarser than the world's map's: a short scenario's world (extent 15-25 m)
  // keeps its own.
  const int camera_size = options_.shadow_size > 0 ? options_.shadow_size : kCameraShadowSize;
  const int world_size = options_.shadow_size > 0 ? options_.shadow_size : s.model->vis.quality.shadowsize;
  s.camera_shadow = options_.camera == CameraView::Follow && options_.follow_shadow_radius > 0.0 &&
                    options_.follow_shadow_radius / camera_size <= s.model->stat.extent / world_size;
  if (s.camera_shadow) {
    s.model->vis.map.shadowclip = static_cast<float>(options_.follow_shadow_radius / s.model->stat.extent);
    s.model->vis.quality.shadowsize = camera_size;
  } else if (options_.shadow_size > 0) {
    s.model->vis.quality.shadowsize = options_.shadow_size;
  }
  s.context = std::make_unique<OffscreenContext>(s.model, options_.width, options_.height);
  mjv_defaultScene(&s.scene);
  mjv_makeScene(s.model, &s.scene, options_.max_geoms);
  mjv_defaultOption(&s.option);
  s.option.geomgroup[sim::kActorGroup] = 1;  // hidden by MuJoCo's default options
  mjv_defaultCamera(&s.camera);
  s.camera.type = mjCAMERA_FREE;
}

RunRenderer::~RunRenderer() = default;

double RunRenderer::startTime() const { return impl_->run.dataset.ground_truth.front().t; }
double RunRenderer::endTime() const { return impl_->run.dataset.ground_truth.back().t; }

// The robot's recorded posture and the actors' poses at t, and the kinematics MuJoCo draws from.
void RunRenderer::Impl::pose(double t) {
  const msg::PoseStamped trunk = poseAt(run.dataset.ground_truth, t);
  mjtNum* q = data->qpos + root_qpos;
  q[0] = trunk.position.x(), q[1] = trunk.position.y(), q[2] = trunk.position.z();
  const Eigen::Quaterniond r = trunk.orientation.normalized();
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  const auto& js = run.dataset.joints;
  const auto after = std::upper_bound(js.begin(), js.end(), t, [](double time, const msg::JointState& s) { return time < s.t; });
  if (after != js.begin())
    for (int j = 0; j < msg::kJoints; ++j) data->qpos[joint_qpos[j]] = joints[after - js.begin() - 1][j];

  const msg::ActorTrack& a = run.actors;
  if (!a.t.empty()) {
    const std::size_t k1 = std::min<std::size_t>(std::upper_bound(a.t.begin(), a.t.end(), t) - a.t.begin(), a.t.size() - 1);
    const std::size_t k0 = k1 > 0 ? k1 - 1 : 0;
    const double s = k1 == k0 ? 0.0 : std::clamp((t - a.t[k0]) / (a.t[k1] - a.t[k0]), 0.0, 1.0);
    for (std::size_t b = 0; b < actor_mocap.size(); ++b) {
      if (actor_mocap[b] < 0) continue;
      const double* p0 = a.poses[k0].data() + 7 * b;
      const double* p1 = a.poses[k1].data() + 7 * b;
      for (int i = 0; i < 3; ++i) data->mocap_pos[3 * actor_mocap[b] + i] = (1 - s) * p0[i] + s * p1[i];
      const Eigen::Quaterniond q0(p0[3], p0[4], p0[5], p0[6]), q1(p1[3], p1[4], p1[5], p1[6]);
      const Eigen::Quaterniond qs = q0.normalized().slerp(s, q1.normalized());
      mjtNum* mq = data->mocap_quat + 4 * actor_mocap[b];
      mq[0] = qs.w(), mq[1] = qs.x(), mq[2] = qs.y(), mq[3] = qs.z();
    }
  }
  data->time = t;
  mj_kinematics(model, data);
  mj_comPos(model, data);
  mj_camlight(model, data);
}

void RunRenderer::Impl::place(double t, const RenderOptions& o) {
  if (o.camera == CameraView::Overview) {
    for (int i = 0; i < 3; ++i) camera.lookat[i] = overview_lookat[i];
    camera.distance = overview_distance;
    camera.azimuth = 90.0;  // looking along world +y, so world x runs across the frame
    camera.elevation = o.overview_elevation;
    return;
  }
  // Looks at the trunk's mean position over the last 0.5 s and turns with its mean heading over
  // follow_heading_window: the trot's sway and yaw wobble stay out of the camera.
  const auto& gt = run.dataset.ground_truth;
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();
  Eigen::Vector2d heading = Eigen::Vector2d::Zero();
  constexpr int kSamples = 16;
  for (int i = 0; i < kSamples; ++i) {
    const double f = static_cast<double>(i) / (kSamples - 1);
    lookat += poseAt(gt, t - 0.5 * f).position / kSamples;
    const double yaw = coral::yawOf(poseAt(gt, t - o.follow_heading_window * f).orientation.toRotationMatrix());
    heading += Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  }
  for (int i = 0; i < 3; ++i) camera.lookat[i] = lookat[i];
  camera.azimuth = std::atan2(heading.y(), heading.x()) / kDeg + o.follow_azimuth;
  camera.elevation = o.follow_elevation;
  // Terrain or walls between the robot and the camera (behind it on a descent, in a narrow passage): the
  // camera moves in to just before them, as a game camera does, instead of showing a solid's inside.
  const double az = camera.azimuth * kDeg, el = camera.elevation * kDeg;
  const mjtNum back[3] = {-std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), -std::sin(el)};
  mjtByte groups[mjNGROUP] = {};
  groups[sim::kTerrainGroup] = groups[sim::kSurroundingsGroup] = 1;
  int geom = -1;
  const mjtNum hit = mj_ray(model, data, camera.lookat, back, groups, 1, -1, &geom);
  camera.distance = hit >= 0 ? std::clamp(hit - 0.3, 0.5, o.follow_distance) : o.follow_distance;
}

// A directional light's shadow map is centred on its axis through the light's position: the axis is moved
// through the camera's focus, the light a world's extent up it, above everything that casts a shadow.
void RunRenderer::Impl::centreShadows() {
  for (int i = 0; i < scene.nlight; ++i) {
    mjvLight& light = scene.lights[i];
    if (!light.directional || !light.castshadow) continue;
    for (int k = 0; k < 3; ++k)
      light.pos[k] = static_cast<float>(camera.lookat[k] - light.dir[k] * model->stat.extent);
  }
}

// Paths up to t, each method's current position, and the latest radar scan.
void RunRenderer::Impl::decorate(double t, const RenderOptions& o) {
  strips.resize(paths.size());
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const DrawnPath& path = paths[k];
    PathStrip& strip = strips[k];
    strip.xyz.clear();
    strip.colour = pathColour(path.colour);
    if (path.poses.empty() || t < path.poses.front().t) continue;
    const std::size_t n = std::upper_bound(path.t.begin(), path.t.end(), t) - path.t.begin();
    for (std::size_t i = 0; i < n; ++i) addVertex(strip.xyz, path.p[i]);
    const Eigen::Vector3d now = poseAt(path.poses, t).position;
    addVertex(strip.xyz, now);
    addSphere(scene, mjGEOM_SPHERE, now, 0.06, path.colour);
  }
  const auto& scans = run.dataset.radar;
  const auto after = std::upper_bound(scans.begin(), scans.end(), t, [](double time, const msg::RadarScan& s) { return time < s.t; });
  if (after == scans.begin() || t - (after - 1)->t > o.radar_hold) return;
  const std::size_t s = static_cast<std::size_t>(after - scans.begin() - 1);
  const msg::PoseStamped body = poseAt(run.dataset.ground_truth, scans[s].t);
  const Eigen::Isometry3d T_WR = Eigen::Translation3d(body.position) * body.orientation.normalized() * T_BR;
  for (std::size_t i = 0; i < scans[s].points.size(); ++i) {
    const RadarPointView& v = radar[s][i];
    const Colour& c = v.status == RadarPointStatus::Dynamic            ? kRadarDynamicColour
                      : v.status == RadarPointStatus::ElevationOutlier ? kRadarElevationColour
                      : v.status == RadarPointStatus::Inlier           ? kRadarInlierColour
                                                                       : kRadarOutlierColour;
    addSphere(scene, v.ransac_inlier ? mjGEOM_SPHERE : mjGEOM_BOX, T_WR * scans[s].points[i].position,
              v.ransac_inlier ? o.radar_point_size : 0.8 * o.radar_point_size, c);
  }
}

void RunRenderer::render(double t, std::vector<std::uint8_t>& rgb) {
  Impl& s = *impl_;
  s.pose(t);
  s.place(t, options_);
  mjv_updateScene(s.model, s.data, &s.option, nullptr, &s.camera, mjCAT_ALL, &s.scene);
  s.scene.flags[mjRND_SHADOW] = options_.shadows;
  if (s.camera_shadow) s.centreShadows();
  s.scene.flags[mjRND_REFLECTION] = firstReflectance(s.scene) >= options_.min_reflectance;
  s.decorate(t, options_);
  mjrContext& con = s.context->mjr();
  const mjrRect viewport = s.context->viewport();
  if (options_.cull_unseen && !s.scene.flags[mjRND_REFLECTION])
    cullUnseenGeoms(s.model, s.scene, static_cast<double>(viewport.width) / viewport.height);
  mjr_render(viewport, &s.scene, &con);
  drawPathStrips(s.strips, options_.path_width * con.lineWidth);

  char clock[64];
  std::snprintf(clock, sizeof(clock), "%.2f s", t);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "time\ncamera",
              (std::string(clock) + "\n" + (options_.camera == CameraView::Follow ? "follow" : "overview")).c_str(),
              &con);
  // Below 400 rows the 18-px font leaves no room for titles: the legends shrink to their entries.
  const bool compact = viewport.height < 400;
  std::vector<std::pair<std::string, const Colour*>> paths;
  if (!compact) paths.push_back({"paths (aligned at first pose)", nullptr});
  for (const DrawnPath& p : s.paths) paths.push_back({p.label, &p.colour});
  legend(con, viewport, true, paths, viewport.height - 4);
  if (!s.run.dataset.radar.empty()) {
    std::vector<std::pair<std::string, const Colour*>> radar = {
        {compact ? "inlier" : "RANSAC inlier", &kRadarInlierColour},
        {compact ? "outlier" : "RANSAC outlier (static)", &kRadarOutlierColour},
        {compact ? "dynamic" : "dynamic (actor)", &kRadarDynamicColour},
        {compact ? "elevation" : "elevation outlier", &kRadarElevationColour}};
    if (!compact) radar.insert(radar.begin(), {"radar: sphere kept, cube rejected", nullptr});
    legend(con, viewport, false, radar, static_cast<int>(radar.size()) * (con.charHeight + 4) + 4);
  }
  s.context->readRgb(rgb);
}

}  // namespace coral::render
