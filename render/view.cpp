#include "render/view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace stride::render {
namespace {

/// The next geom of the scene, every field set (mjv_initGeom leaves camdist, transparent, objtype, objid and segid
/// as they were, and a value left from an earlier use of the memory would change the transparent geoms' drawing
/// order from one process to another); nullptr, counted in `dropped`, when the scene is full.
mjvGeom* nextGeom(mjvScene& scn, int& dropped) {
  if (scn.ngeom >= scn.maxgeom) {
    ++dropped;
    return nullptr;
  }
  mjvGeom* g = scn.geoms + scn.ngeom;
  std::memset(g, 0, sizeof(mjvGeom));
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = scn.ngeom++;
  g->category = mjCAT_DECOR;
  return g;
}

// Each adder counts in `dropped` what does not fit in the scene.
void addGeom(mjvScene& scn, int& dropped, int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9],
             const float rgba[4]) {
  if (mjvGeom* g = nextGeom(scn, dropped)) mjv_initGeom(g, type, size, pos, mat, rgba);
}

void addSegment(mjvScene& scn, int& dropped, const Vec2& a, double za, const Vec2& b, double zb, double width,
                const float rgba[4]) {
  if ((a - b).norm() < 1e-9) return;
  mjvGeom* g = nextGeom(scn, dropped);
  if (!g) return;
  mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(g, mjGEOM_CAPSULE, width, a.x(), a.y(), za, b.x(), b.y(), zb);
}

void addPolyline(mjvScene& scn, int& dropped, const std::vector<Vec2>& pts, double z, double width,
                 const float rgba[4]) {
  for (size_t i = 1; i < pts.size(); ++i) addSegment(scn, dropped, pts[i - 1], z, pts[i], z, width, rgba);
}

}  // namespace

CameraPreset cameraFromString(const std::string& s) {
  if (s == "top") return CameraPreset::Top;
  if (s == "follow") return CameraPreset::Follow;
  if (s == "track") return CameraPreset::Track;
  throw std::invalid_argument("unknown camera \"" + s + "\" (expected top, follow or track)");
}

FrameRenderer::FrameRenderer(SceneModel& model, int width, int height)
    : model_(model), width_(width), height_(height) {
  if (width > model.model()->vis.global.offwidth || height > model.model()->vis.global.offheight)
    throw std::runtime_error("frame size exceeds the model's offscreen buffer");
  mjv_defaultScene(&scn_);
  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjr_defaultContext(&con_);
  mjv_makeScene(model.model(), &scn_, model.model()->ngeom + kOverlayGeoms);
  mjr_makeContext(model.model(), &con_, mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo: no offscreen framebuffer");
}

FrameRenderer::~FrameRenderer() {
  if (robot_data_) mj_deleteData(robot_data_);
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void FrameRenderer::setCamera(const FrameSnapshot& snap, const ViewOptions& options, double aspect) {
  const Scene& s = model_.scene();
  cam_.type = mjCAMERA_FREE;
  if (options.orbit) {
    for (int i = 0; i < 3; ++i) cam_.lookat[i] = options.orbit->lookat[i];
    cam_.distance = options.orbit->distance;
    cam_.azimuth = options.orbit->azimuth;
    cam_.elevation = options.orbit->elevation;
  } else if (options.camera != CameraPreset::Follow) {
    // From straight above: the workspace's centre and all of it (Top), or the robot and a fixed window (Track).
    const bool top = options.camera == CameraPreset::Top;
    const Vec2 c = top ? Vec2(0.5 * (s.workspace.min + s.workspace.max)) : snap.com;
    const double fovy = model_.model()->vis.global.fovy * M_PI / 180.0;
    const double need_h =
        top ? std::max(s.workspace.size().y(), s.workspace.size().x() / aspect) * 1.06 : options.track_window;
    cam_.lookat[0] = c.x(), cam_.lookat[1] = c.y(), cam_.lookat[2] = 0;
    cam_.distance = 0.5 * need_h / std::tan(fovy / 2);
    cam_.elevation = -90;
    cam_.azimuth = 90;
  } else {
    cam_.lookat[0] = snap.com.x(), cam_.lookat[1] = snap.com.y(), cam_.lookat[2] = 0.5;
    cam_.distance = options.follow_distance;
    cam_.elevation = -55;
    // Look along the robot's way: towards the goal (the camera's azimuth is its viewing direction).
    const Vec2 dir = model_.scene().goal - snap.com;
    cam_.azimuth = dir.norm() > 1e-6 ? std::atan2(dir.y(), dir.x()) * 180.0 / M_PI : 45.0;
  }
}

void FrameRenderer::addOverlays(const FrameSnapshot& snap) {
  dropped_ = 0;
  const float exec_rgba[4] = {0.1f, 0.3f, 0.9f, 1.0f};
  const float pred_rgba[4] = {0.95f, 0.15f, 0.6f, 1.0f};
  const float leg_rgba[4] = {0.15f, 0.15f, 0.15f, 1.0f};
  const float moving_rgba[4] = {0.85f, 0.22f, 0.2f, 0.35f};
  for (const auto& pl : snap.polylines) {
    addPolyline(scn_, dropped_, pl.points, pl.z, pl.width, pl.rgba.data());
    if (pl.closed && pl.points.size() > 2)
      addSegment(scn_, dropped_, pl.points.back(), pl.z, pl.points.front(), pl.z, pl.width, pl.rgba.data());
  }
  for (const auto& d : snap.discs) {
    const mjtNum size[3] = {d.radius, d.flat ? 0.002 : 0.0, 0}, pos[3] = {d.center.x(), d.center.y(), d.z};
    addGeom(scn_, dropped_, d.flat ? mjGEOM_CYLINDER : mjGEOM_SPHERE, size, pos, nullptr, d.rgba.data());
  }
  addPolyline(scn_, dropped_, snap.executed_path, 0.04, 0.03, exec_rgba);
  addPolyline(scn_, dropped_, snap.predicted_path, 0.05, 0.035, pred_rgba);
  for (const auto& pred : snap.moving_predictions)
    for (const auto& p : pred) {
      const mjtNum size[3] = {0.06, 0, 0}, pos[3] = {p.x(), p.y(), 0.06};
      addGeom(scn_, dropped_, mjGEOM_SPHERE, size, pos, nullptr, moving_rgba);
    }
  for (const auto& f : snap.footsteps) {
    const float rgba[4] = {f.left ? 0.2f : 0.9f, f.left ? 0.7f : 0.75f, f.left ? 0.3f : 0.1f, 0.9f};
    const mjtNum size[3] = {0.12, 0.04, 0.008}, pos[3] = {f.position.x(), f.position.y(), 0.012};
    const double c = std::cos(f.yaw), s = std::sin(f.yaw);
    const mjtNum mat[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
    addGeom(scn_, dropped_, mjGEOM_BOX, size, pos, mat, rgba);
  }
  if (snap.has_stance && snap.show_robot)
    addSegment(scn_, dropped_, snap.com, 0.95, snap.stance_foot, 0.0, 0.02, leg_rgba);
  if (dropped_ > 0 && !warned_) {
    std::fprintf(stderr, "warning: render: %d overlay geoms of a frame did not fit in the %d the renderer keeps for "
                 "overlays and were not drawn (reported once)\n", dropped_, kOverlayGeoms);
    warned_ = true;
  }
}

void FrameRenderer::setRobotModel(const mjModel* robot) {
  if (robot_data_) mj_deleteData(robot_data_);
  mjv_freeScene(&scn_);  // room for the robot's geoms too
  mjv_makeScene(model_.model(), &scn_, model_.model()->ngeom + (robot ? robot->ngeom : 0) + kOverlayGeoms);
  robot_ = robot;
  robot_data_ = robot ? mj_makeData(robot) : nullptr;
}

OrbitCamera FrameRenderer::lastCamera() const {
  OrbitCamera c;
  for (int i = 0; i < 3; ++i) c.lookat[i] = cam_.lookat[i];
  c.distance = cam_.distance;
  c.azimuth = cam_.azimuth;
  c.elevation = cam_.elevation;
  return c;
}

Image FrameRenderer::render(const FrameSnapshot& snap, const ViewOptions& options) {
  const mjrRect viewport{0, 0, width_, height_};
  draw(snap, options, viewport, mjFB_OFFSCREEN);
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgb.resize(static_cast<size_t>(width_) * height_ * 3);
  mjr_readPixels(img.rgb.data(), nullptr, viewport, &con_);
  for (int y = 0; y < height_ / 2; ++y)  // OpenGL rows are bottom-up: flip in place
    std::swap_ranges(img.pixel(0, y), img.pixel(0, y) + width_ * 3, img.pixel(0, height_ - 1 - y));
  return img;
}

void FrameRenderer::renderToWindow(const FrameSnapshot& snap, const ViewOptions& options, const mjrRect& viewport) {
  draw(snap, options, viewport, mjFB_WINDOW);
}

Image FrameRenderer::readWindow(const mjrRect& rect) {
  mjr_setBuffer(mjFB_WINDOW, &con_);
  Image img;
  img.width = rect.width;
  img.height = rect.height;
  img.rgb.resize(static_cast<size_t>(rect.width) * rect.height * 3);
  std::vector<unsigned char> raw(img.rgb.size());
  mjr_readPixels(raw.data(), nullptr, rect, &con_);
  for (int y = 0; y < rect.height; ++y)  // OpenGL rows are bottom-up
    std::copy_n(raw.data() + static_cast<size_t>(rect.height - 1 - y) * rect.width * 3, rect.width * 3,
                img.pixel(0, y));
  return img;
}

void FrameRenderer::draw(const FrameSnapshot& snap, const ViewOptions& options, const mjrRect& viewport, int buffer) {
  model_.update(snap.t, snap.com);
  model_.highlightPolytope(snap.active_polytope);
  setCamera(snap, options, static_cast<double>(viewport.width) / viewport.height);
  const bool draw_robot = robot_ && static_cast<int>(snap.robot_qpos.size()) == robot_->nq;
  opt_.geomgroup[kRobotMarkerGroup] = draw_robot ? 0 : 1;
  mjv_updateScene(model_.model(), model_.data(), &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  if (draw_robot) {
    mju_copy(robot_data_->qpos, snap.robot_qpos.data(), robot_->nq);
    mj_kinematics(robot_, robot_data_);
    mjv_addGeoms(robot_, robot_data_, &opt_, nullptr, mjCAT_DYNAMIC, &scn_);
  }
  addOverlays(snap);
  mjr_setBuffer(buffer, &con_);
  mjr_render(viewport, &scn_, &con_);
  if (options.hud && !snap.hud_left.empty()) {
    std::string l, r;
    for (size_t i = 0; i < snap.hud_left.size(); ++i) {
      l += (i ? "\n" : "") + snap.hud_left[i];
      r += (i ? "\n" : "") + (i < snap.hud_right.size() ? snap.hud_right[i] : std::string());
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, l.c_str(), r.c_str(), &con_);
  }
  if (options.chart) {
    mjvFigure fig;
    mjv_defaultFigure(&fig);
    std::snprintf(fig.title, sizeof fig.title, "COM tracking error (m)");
    std::snprintf(fig.xlabel, sizeof fig.xlabel, "t (s)");
    fig.figurergba[3] = 0.6f;
    fig.linergb[0][0] = 0.9f, fig.linergb[0][1] = 0.2f, fig.linergb[0][2] = 0.2f;
    const int n = std::min<int>(mjMAXLINEPNT, static_cast<int>(snap.tracking_error.size()));
    const int first = static_cast<int>(snap.tracking_error.size()) - n;
    for (int i = 0; i < n; ++i) {
      fig.linedata[0][2 * i] = snap.tracking_error_t[first + i];
      fig.linedata[0][2 * i + 1] = snap.tracking_error[first + i];
    }
    fig.linepnt[0] = n;
    fig.range[1][0] = 0, fig.range[1][1] = 0.05;
    fig.flg_extend = 1;
    const int w = viewport.width, h = viewport.height;
    const mjrRect chart{viewport.left + w - w / 3 - 10, viewport.bottom + 10, w / 3, h / 4};
    mjr_figure(chart, &fig, &con_);
  }
}

}  // namespace stride::render
