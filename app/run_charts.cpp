#include "app/run_charts.h"

#include <plstream.h>

#include <algorithm>
#include <cmath>

#include "render/image.h"

namespace stride::app {
namespace {

render::Image blank(int width, int height) {
  render::Image img;
  img.width = width, img.height = height;
  img.rgb.assign(static_cast<size_t>(width) * height * 3, 255);  // the memory device draws on what is there
  return img;
}

void palette(plstream& pls) {
  pls.scol0(0, 255, 255, 255);
  pls.scol0(1, 0, 0, 0);
  pls.scol0(2, 214, 39, 40);    // x: red (the paper's Fig. 7(b))
  pls.scol0(3, 44, 160, 44);    // y: green
  pls.scol0(4, 31, 119, 180);   // z: blue
  pls.scol0(5, 150, 150, 150);  // obstacles
  pls.scol0(6, 120, 150, 200);  // other paths
  pls.scol0(7, 255, 150, 60);   // corridor
  pls.scol0(8, 200, 0, 0);      // failures
  pls.scol0(9, 170, 90, 200);   // moving obstacles' paths
}

void fillObstacles(plstream& pls, const Scene& scene) {
  pls.col0(5);
  pls.psty(0);  // solid
  for (const ConvexPolygon& o : scene.static_obstacles) {
    std::vector<double> x, y;
    for (const Vec2& v : o.vertices) x.push_back(v.x()), y.push_back(v.y());
    pls.fill(static_cast<PLINT>(x.size()), x.data(), y.data());
  }
}

void polyline(plstream& pls, const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() >= 2) pls.line(static_cast<PLINT>(x.size()), const_cast<PLFLT*>(x.data()), const_cast<PLFLT*>(y.data()));
}

}  // namespace

void writeTrackingErrorPng(const std::string& path, const ErrorSeries& e, int width, int height) {
  render::Image img = blank(width, height);
  {
    plstream pls;
    pls.sdev("mem");
    pls.smem(width, height, img.rgb.data());
    palette(pls);
    pls.init();
    pls.schr(0, 0.9);
    pls.adv(0);
    double ymax = 0.01;
    for (size_t i = 0; i < e.t.size(); ++i)
      ymax = std::max({ymax, std::abs(e.ex[i]), std::abs(e.ey[i]), std::abs(e.ez[i])});
    ymax *= 1.15;
    const double t0 = e.t.empty() ? 0 : e.t.front(), t1 = e.t.empty() ? 1 : std::max(e.t.back(), t0 + 1e-3);
    pls.vpor(0.08, 0.97, 0.14, 0.88);
    pls.wind(t0, t1, -ymax, ymax);
    pls.col0(1);
    pls.box("bcnst", 0, 0, "bcnstv", 0, 0);
    pls.col0(2);
    polyline(pls, e.t, e.ex);
    pls.col0(3);
    polyline(pls, e.t, e.ey);
    pls.col0(4);
    polyline(pls, e.t, e.ez);
    pls.col0(1);
    std::vector<double> ys(e.mpc_times.size(), -0.92 * ymax);
    if (!ys.empty())
      pls.poin(static_cast<PLINT>(ys.size()), const_cast<PLFLT*>(e.mpc_times.data()), ys.data(), 17);
    pls.mtex("b", 3.0, 0.5, 0.5, "t (s)");
    pls.mtex("l", 4.5, 0.5, 0.5, "COM - LIP reference (m)");
    pls.mtex("t", 1.2, 0.5, 0.5, "tracking error: x red, y green, z blue; dots: MPC solutions");
  }
  render::writePng(img, path);
}

void writeComPathsPng(const std::string& path, const Scene& scene, const Corridor* corridor,
                      const std::vector<std::vector<Vec2>>& paths, int width, int height) {
  render::Image img = blank(width, height);
  {
    plstream pls;
    pls.sdev("mem");
    pls.smem(width, height, img.rgb.data());
    palette(pls);
    pls.init();
    pls.adv(0);
    pls.vpor(0.1, 0.95, 0.1, 0.95);
    pls.wind(scene.workspace.min.x(), scene.workspace.max.x(), scene.workspace.min.y(), scene.workspace.max.y());
    fillObstacles(pls, scene);
    if (corridor) {
      pls.col0(7);
      for (const CorridorPolytope& p : corridor->polytopes) {
        std::vector<double> x, y;
        for (const Vec2& v : vertices(p.polytope, 1e3)) x.push_back(v.x()), y.push_back(v.y());
        if (!x.empty()) x.push_back(x.front()), y.push_back(y.front());
        polyline(pls, x, y);
      }
    }
    for (size_t k = paths.size(); k-- > 0;) {
      std::vector<double> x, y;
      for (const Vec2& p : paths[k]) x.push_back(p.x()), y.push_back(p.y());
      pls.col0(k == 0 ? 4 : 6);
      pls.width(k == 0 ? 2.0 : 1.0);
      polyline(pls, x, y);
    }
    pls.width(1.0);
    pls.col0(1);
    PLFLT sx = scene.start.x(), sy = scene.start.y(), gx = scene.goal.x(), gy = scene.goal.y();
    pls.poin(1, &sx, &sy, 4);
    pls.poin(1, &gx, &gy, 5);
    pls.box("bcnst", 0, 0, "bcnstv", 0, 0);
    pls.mtex("b", 3.0, 0.5, 0.5, "x (m)");
    pls.mtex("l", 3.5, 0.5, 0.5, "y (m)");
  }
  render::writePng(img, path);
}

void writeScenePanelsPng(const std::string& path, const std::vector<ScenePanel>& panels, int panel_size) {
  const int n = std::max<int>(1, static_cast<int>(panels.size()));
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), rows = (n + cols - 1) / cols;
  render::Image img = blank(cols * panel_size, rows * panel_size);
  {
    plstream pls;
    pls.sdev("mem");
    pls.smem(img.width, img.height, img.rgb.data());
    palette(pls);
    pls.ssub(cols, rows);
    pls.init();
    pls.schr(0, 0.6);
    for (const ScenePanel& p : panels) {
      pls.adv(0);
      pls.vpor(0.08, 0.95, 0.08, 0.88);
      const Box2& w = p.scene.workspace;
      pls.wind(w.min.x(), w.max.x(), w.min.y(), w.max.y());
      fillObstacles(pls, p.scene);
      pls.col0(9);
      pls.lsty(2);
      for (const MovingObstacle& o : p.scene.moving_obstacles) {
        std::vector<double> x, y;
        for (const auto& wp : o.path) x.push_back(wp.p.x()), y.push_back(wp.p.y());
        polyline(pls, x, y);
      }
      pls.lsty(1);
      std::vector<double> x, y;
      for (const Vec2& q : p.path) x.push_back(q.x()), y.push_back(q.y());
      pls.col0(p.failed ? 8 : 4);
      pls.width(1.5);
      polyline(pls, x, y);
      pls.width(1.0);
      if (p.failed && !x.empty()) pls.poin(1, &x.back(), &y.back(), 5);
      pls.col0(1);
      PLFLT sx = p.scene.start.x(), sy = p.scene.start.y(), gx = p.scene.goal.x(), gy = p.scene.goal.y();
      pls.poin(1, &sx, &sy, 4);
      pls.poin(1, &gx, &gy, 17);
      pls.box("bc", 0, 0, "bc", 0, 0);
      pls.col0(p.failed ? 8 : 1);
      pls.mtex("t", 0.8, 0.5, 0.5, p.title.c_str());
    }
  }
  render::writePng(img, path);
}

}  // namespace stride::app
