#include "app/fig4_chart.h"

#include <plstream.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/image.h"

namespace stride::app {
namespace {

double niceMax(double v) {
  if (!(v > 0)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0})
    if (m * p >= v * 1.15) return m * p;
  return 10 * p;
}

void bar(plstream& pls, double x0, double x1, double y, int colour) {
  PLFLT xs[5] = {x0, x1, x1, x0, x0}, ys[5] = {0, 0, y, y, 0};
  pls.col0(colour);
  pls.fill(4, xs, ys);
  pls.col0(1);
  pls.line(5, xs, ys);
}

}  // namespace

void writeFig4Png(const std::string& path, const std::vector<Fig4Group>& groups, int width, int height) {
  render::Image img;
  img.width = width, img.height = height;
  img.rgb.assign(static_cast<size_t>(width) * height * 3, 255);  // the memory device draws on what is there
  const int n = static_cast<int>(groups.size());
  {
    plstream pls;
    pls.sdev("mem");
    pls.smem(width, height, img.rgb.data());
    pls.scol0(0, 255, 255, 255);
    pls.scol0(1, 0, 0, 0);
    pls.scol0(2, 31, 119, 180);   // blue: Liu et al. (as in the paper's Fig. 4)
    pls.scol0(3, 255, 127, 14);   // orange: Algorithm 1
    pls.scol0(4, 120, 120, 120);
    pls.init();
    pls.schr(0, 0.85);
    pls.adv(0);
    char buf[64];
    // (a) corridor size
    double amax = 100;
    for (const auto& g : groups) amax = std::max(amax, g.area_pct);
    amax = niceMax(amax);
    pls.vpor(0.08, 0.47, 0.13, 0.88);
    pls.wind(0, std::max(1, n), 0, amax);
    for (int i = 0; i < n; ++i) {
      bar(pls, i + 0.25, i + 0.75, groups[i].area_pct, 2);
      std::snprintf(buf, sizeof buf, "%.1f%%", groups[i].area_pct);
      pls.ptex(i + 0.5, groups[i].area_pct + 0.02 * amax, 1, 0, 0.5, buf);
      pls.mtex("b", 1.5, (i + 0.5) / std::max(1, n), 0.5, groups[i].label.c_str());
    }
    pls.col0(4);
    PLFLT hx[2] = {0, static_cast<PLFLT>(std::max(1, n))}, hy[2] = {100, 100};
    pls.lsty(2);
    pls.line(2, hx, hy);
    pls.lsty(1);
    pls.col0(1);
    pls.box("bc", 0, 0, "bcnstv", 0, 0);
    pls.mtex("b", 3.2, 0.5, 0.5, "number of obstacles");
    pls.mtex("l", 3.7, 0.5, 0.5, "union area Liu / ours (%)");
    pls.mtex("t", 1.2, 0.5, 0.5, "(a) size of Liu et al. [22] as % of ours");
    // (b) runtimes
    double tmax = 0;
    for (const auto& g : groups) tmax = std::max({tmax, g.iris_ms, g.liu_ms});
    tmax = niceMax(1.35 * tmax);  // headroom for the legend
    pls.vpor(0.58, 0.98, 0.13, 0.88);
    pls.wind(0, std::max(1, n), 0, tmax);
    for (int i = 0; i < n; ++i) {
      bar(pls, i + 0.12, i + 0.5, groups[i].liu_ms, 2);
      bar(pls, i + 0.5, i + 0.88, groups[i].iris_ms, 3);
      std::snprintf(buf, sizeof buf, "%.2f", groups[i].liu_ms);
      pls.ptex(i + 0.31, groups[i].liu_ms + 0.02 * tmax, 1, 0, 0.5, buf);
      std::snprintf(buf, sizeof buf, "%.2f", groups[i].iris_ms);
      pls.ptex(i + 0.69, groups[i].iris_ms + 0.02 * tmax, 1, 0, 0.5, buf);
      pls.mtex("b", 1.5, (i + 0.5) / std::max(1, n), 0.5, groups[i].label.c_str());
    }
    pls.box("bc", 0, 0, "bcnstv", 0, 0);
    pls.mtex("b", 3.2, 0.5, 0.5, "number of obstacles");
    pls.mtex("l", 3.2, 0.5, 0.5, "average runtime (ms)");
    pls.mtex("t", 1.2, 0.5, 0.5, "(b) average corridor runtime");
    // legend, top left of (b)
    const double lx = 0.1, ly = 0.93 * tmax, dy = 0.07 * tmax, w = 0.25;
    PLFLT bx1[5] = {lx, lx + w, lx + w, lx, lx}, by1[5] = {ly, ly, ly + 0.04 * tmax, ly + 0.04 * tmax, ly};
    pls.col0(2), pls.fill(4, bx1, by1), pls.col0(1), pls.line(5, bx1, by1);
    pls.ptex(lx + w + 0.08, ly + 0.01 * tmax, 1, 0, 0, "Liu et al. [22]");
    PLFLT by2[5] = {ly - dy, ly - dy, ly - dy + 0.04 * tmax, ly - dy + 0.04 * tmax, ly - dy};
    pls.col0(3), pls.fill(4, bx1, by2), pls.col0(1), pls.line(5, bx1, by2);
    pls.ptex(lx + w + 0.08, ly - dy + 0.01 * tmax, 1, 0, 0, "Algorithm 1 (ours)");
  }  // ~plstream ends the plot: the buffer is complete
  render::writePng(img, path);
}

}  // namespace stride::app
