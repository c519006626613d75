#include "app/gui/view_camera.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace stride::app::gui {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// MuJoCo's free camera frame: forward, up and right unit vectors.
void cameraFrame(const render::OrbitCamera& c, Eigen::Vector3d& fwd, Eigen::Vector3d& up, Eigen::Vector3d& right) {
  const double az = c.azimuth * kDeg, el = c.elevation * kDeg;
  fwd = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  up = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
  right = fwd.cross(up);
}

}  // namespace

void orbit(render::OrbitCamera& cam, double dx, double dy) {
  cam.azimuth -= 0.3 * dx;
  cam.elevation = std::clamp(cam.elevation - 0.3 * dy, -90.0, -5.0);
}

void pan(render::OrbitCamera& cam, double dx, double dy, int height, double fovy) {
  // Metres per pixel at the look-at distance; the ground moves with the mouse.
  const double m = 2 * cam.distance * std::tan(0.5 * fovy * kDeg) / std::max(1, height);
  const double az = cam.azimuth * kDeg;
  const Vec2 ahead(std::cos(az), std::sin(az)), right(std::sin(az), -std::cos(az));
  const Vec2 d = m * (-dx * right + dy * ahead);
  cam.lookat[0] += d.x();
  cam.lookat[1] += d.y();
}

void zoom(render::OrbitCamera& cam, double clicks) {
  cam.distance = std::clamp(cam.distance * std::pow(0.9, clicks), 0.5, 500.0);
}

std::optional<Vec2> groundPoint(const render::OrbitCamera& cam, double fovy, int width, int height, double px,
                                double py) {
  Eigen::Vector3d fwd, up, right;
  cameraFrame(cam, fwd, up, right);
  const Eigen::Vector3d lookat(cam.lookat[0], cam.lookat[1], cam.lookat[2]);
  const Eigen::Vector3d eye = lookat - cam.distance * fwd;
  const double t = std::tan(0.5 * fovy * kDeg), half_h = 0.5 * height;
  const Eigen::Vector3d dir =
      fwd + right * ((px - 0.5 * width) / half_h * t) + up * ((half_h - py) / half_h * t);
  if (dir.z() > -1e-9) return std::nullopt;
  const double s = -eye.z() / dir.z();
  const Eigen::Vector3d hit = eye + s * dir;
  return Vec2(hit.x(), hit.y());
}

}  // namespace stride::app::gui
