#include "render/scene_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/digit/mujoco_xml.h"
#include "planner/geometry/hpolytope.h"

namespace stride::render {
namespace {

std::string prismVertices(const std::vector<Vec2>& poly, double z0, double z1) {
  std::ostringstream s;
  s.precision(9);
  for (double z : {z0, z1})
    for (const auto& v : poly) s << v.x() << " " << v.y() << " " << z << " ";
  return s.str();
}

std::vector<Vec2> ellipsePolygon(const Vec2& axes, int n = 32) {
  std::vector<Vec2> v;
  for (int i = 0; i < n; ++i) {
    double a = 2 * M_PI * i / n;
    v.push_back(Vec2(axes.x() * std::cos(a), axes.y() * std::sin(a)));
  }
  return v;
}

// Distinct, calm hues for the corridor polytopes.
void hue(int i, double& r, double& g, double& b) {
  const double h = std::fmod(i * 0.61803398875, 1.0) * 6;
  const double x = 1 - std::abs(std::fmod(h, 2.0) - 1);
  double rgb[6][3] = {{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}};
  const int k = static_cast<int>(h) % 6;
  r = 0.25 + 0.6 * rgb[k][0], g = 0.25 + 0.6 * rgb[k][1], b = 0.25 + 0.6 * rgb[k][2];
}

}  // namespace

void polytopeColor(int index, double& r, double& g, double& b) { hue(index, r, g, b); }

SceneModel::SceneModel(const Scene& scene, const Corridor* corridor, const SceneModelOptions& opt)
    : scene_(scene), options_(opt) {
  const Vec2 c = 0.5 * (scene.workspace.min + scene.workspace.max);
  const Vec2 half = 0.5 * scene.workspace.size();
  std::ostringstream x;
  x.precision(9);
  x << "<mujoco model=\"stride\">\n"
    << "<visual><global offwidth=\"" << opt.offscreen_width << "\" offheight=\"" << opt.offscreen_height
    << "\"/><quality offsamples=\"" << opt.offscreen_samples << "\" shadowsize=\"" << opt.shadow_size
    << "\"/><headlight ambient=\".45 .45 .45\" diffuse=\".5 .5 .5\"/>"
    << "<map znear=\"0.01\" zfar=\"500\"/></visual>\n<asset>\n"
    << "<texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\".93 .93 .91\" rgb2=\".87 .87 .85\" "
       "width=\"256\" height=\"256\"/>\n"
    << "<material name=\"ground\" texture=\"grid\" texrepeat=\"" << half.x() << " " << half.y()
    << "\" reflectance=\"0\"/>\n";
  for (size_t i = 0; i < scene.static_obstacles.size(); ++i)
    x << "<mesh name=\"obstacle" << i << "\" vertex=\""
      << prismVertices(simplified(scene.static_obstacles[i]).vertices, 0, opt.obstacle_height) << "\"/>\n";
  for (size_t i = 0; i < scene.moving_obstacles.size(); ++i)
    x << "<mesh name=\"moving" << i << "\" vertex=\""
      << prismVertices(ellipsePolygon(scene.moving_obstacles[i].semi_axes), 0, opt.moving_height) << "\"/>\n";
  std::vector<std::vector<Vec2>> polys;
  if (corridor)
    for (const auto& p : corridor->polytopes) polys.push_back(vertices(p.polytope));
  for (size_t i = 0; i < polys.size(); ++i) {
    const double z0 = 0.002 + 0.0015 * static_cast<double>(i % 8);
    x << "<mesh name=\"polytope" << i << "\" vertex=\"" << prismVertices(polys[i], z0, z0 + 0.004) << "\"/>\n";
  }
  x << "</asset>\n<worldbody>\n"
    << "<light directional=\"true\" pos=\"" << c.x() << " " << c.y() << " 30\" dir=\"0.2 0.3 -1\" diffuse=\".5 .5 .5\" "
       "castshadow=\"" << (opt.shadow_size > 0 ? "true" : "false") << "\"/>\n"
    << "<geom name=\"ground\" type=\"plane\" pos=\"" << c.x() << " " << c.y() << " 0\" size=\"" << half.x() << " "
    << half.y() << " 2\" material=\"ground\"/>\n";
  // Workspace border.
  const double w = 0.04;
  const Vec2 lo = scene.workspace.min, hi = scene.workspace.max;
  x << "<geom type=\"box\" pos=\"" << c.x() << " " << lo.y() - w << " 0.05\" size=\"" << half.x() + 2 * w << " " << w
    << " 0.05\" rgba=\".3 .3 .3 1\"/>\n"
    << "<geom type=\"box\" pos=\"" << c.x() << " " << hi.y() + w << " 0.05\" size=\"" << half.x() + 2 * w << " " << w
    << " 0.05\" rgba=\".3 .3 .3 1\"/>\n"
    << "<geom type=\"box\" pos=\"" << lo.x() - w << " " << c.y() << " 0.05\" size=\"" << w << " " << half.y()
    << " 0.05\" "
    << "rgba=\".3 .3 .3 1\"/>\n"
    << "<geom type=\"box\" pos=\"" << hi.x() + w << " " << c.y() << " 0.05\" size=\"" << w << " " << half.y()
    << " 0.05\" "
    << "rgba=\".3 .3 .3 1\"/>\n";
  for (size_t i = 0; i < scene.static_obstacles.size(); ++i)
    x << "<geom name=\"obstacle" << i << "\" type=\"mesh\" mesh=\"obstacle" << i << "\" rgba=\".42 .45 .52 1\"/>\n";
  for (size_t i = 0; i < polys.size(); ++i) {
    double r, g, b;
    hue(static_cast<int>(i), r, g, b);
    x << "<geom name=\"polytope" << i << "\" type=\"mesh\" mesh=\"polytope" << i << "\" rgba=\"" << r << " " << g << " "
      << b << " 0.28\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  if (corridor) {
    for (size_t i = 0; i < corridor->waypoints.size(); ++i) {
      const Vec2& p = corridor->waypoints[i];
      const bool goal = i + 1 == corridor->waypoints.size();
      x << "<geom name=\"waypoint" << i << "\" type=\"sphere\" size=\"" << (goal ? 0.16 : 0.1) << "\" pos=\"" << p.x()
        << " " << p.y() << " 0.1\" rgba=\"" << (goal ? "0.1 0.7 0.2 1" : "0.95 0.6 0.05 1")
        << "\" contype=\"0\" conaffinity=\"0\"/>\n";
    }
    const auto& sp = corridor->seed_path;
    for (size_t i = 1; i < sp.size(); ++i)
      x << "<geom type=\"capsule\" size=\"0.025\" fromto=\"" << sp[i - 1].x() << " " << sp[i - 1].y() << " 0.03 "
        << sp[i].x() << " " << sp[i].y() << " 0.03\" rgba=\"0.15 0.15 0.15 0.8\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  x << "<geom name=\"start\" type=\"cylinder\" size=\"0.12 0.01\" pos=\"" << scene.start.x() << " " << scene.start.y()
    << " 0.01\" rgba=\"0.1 0.3 0.9 1\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "<geom name=\"goal\" type=\"cylinder\" size=\"0.2 0.01\" pos=\"" << scene.goal.x() << " " << scene.goal.y()
    << " 0.01\" rgba=\"0.1 0.7 0.2 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  for (size_t i = 0; i < scene.moving_obstacles.size(); ++i) {
    auto pose = scene.moving_obstacles[i].poseAt(0);
    x << "<body name=\"moving" << i << "\" mocap=\"true\" pos=\"" << pose.center.x() << " " << pose.center.y()
      << " 0\"><geom type=\"mesh\" mesh=\"moving" << i
      << "\" rgba=\"0.85 0.22 0.2 0.9\" contype=\"0\" conaffinity=\"0\"/></body>\n";
  }
  x << "<body name=\"robot\" mocap=\"true\" pos=\"" << scene.start.x() << " " << scene.start.y() << " 0\">"
    << "<geom type=\"sphere\" size=\"0.09\" pos=\"0 0 " << opt.com_height << "\" rgba=\"0.1 0.3 0.9 1\" contype=\"0\" "
       "conaffinity=\"0\" group=\"" << kRobotMarkerGroup << "\"/>"
    << "<geom type=\"cylinder\" size=\"" << std::max(0.05, scene.robot_radius) << " 0.004\" pos=\"0 0 0.02\" "
       "rgba=\"0.1 0.3 0.9 0.3\" contype=\"0\" conaffinity=\"0\" group=\"" << kRobotMarkerGroup << "\"/></body>\n"
    << "</worldbody>\n</mujoco>\n";
  xml_ = x.str();

  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(xml_.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot allocate the model file");
  const int f = mj_findFileVFS(&vfs, "scene.xml");
  std::copy(xml_.begin(), xml_.end(), static_cast<char*>(vfs.filedata[f]));
  char err[1024] = "";
  model_ = control::loadMujocoXml("scene.xml", &vfs, err, sizeof err);
  mj_deleteVFS(&vfs);
  if (!model_) throw std::runtime_error(std::string("MuJoCo: cannot build the scene model: ") + err);
  data_ = mj_makeData(model_);
  robot_mocap_ = model_->body_mocapid[mj_name2id(model_, mjOBJ_BODY, "robot")];
  for (size_t i = 0; i < scene.moving_obstacles.size(); ++i)
    moving_mocap_.push_back(
        model_->body_mocapid[mj_name2id(model_, mjOBJ_BODY, ("moving" + std::to_string(i)).c_str())]);
  for (size_t i = 0; i < polys.size(); ++i) {
    int id = mj_name2id(model_, mjOBJ_GEOM, ("polytope" + std::to_string(i)).c_str());
    polytope_geoms_.push_back(id);
  }
  update(0, scene.start);
}

SceneModel::~SceneModel() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void SceneModel::update(double t, const Vec2& com) {
  for (size_t i = 0; i < moving_mocap_.size(); ++i) {
    auto pose = scene_.moving_obstacles[i].poseAt(t);
    mjtNum* p = data_->mocap_pos + 3 * moving_mocap_[i];
    p[0] = pose.center.x(), p[1] = pose.center.y(), p[2] = 0;
    mjtNum* q = data_->mocap_quat + 4 * moving_mocap_[i];
    q[0] = std::cos(pose.yaw / 2), q[1] = 0, q[2] = 0, q[3] = std::sin(pose.yaw / 2);
  }
  mjtNum* r = data_->mocap_pos + 3 * robot_mocap_;
  r[0] = com.x(), r[1] = com.y(), r[2] = 0;
  data_->time = t;
  mj_kinematics(model_, data_);
}

void SceneModel::highlightPolytope(int index) {
  for (size_t i = 0; i < polytope_geoms_.size(); ++i)
    model_->geom_rgba[4 * polytope_geoms_[i] + 3] = static_cast<int>(i) == index ? 0.55f : 0.22f;
}

}  // namespace stride::render
