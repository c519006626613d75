#pragma once
// The bar chart of the paper's Fig. 4 for `stride bench corridor --methods iris,liu --png`: (a) Liu et al.'s union
// area as a percentage of ours, (b) average runtimes of both, per obstacle count. Drawn with PLplot's memory device
// (no display needed) and written with writePng (atomic: temporary file, then rename).
#include <string>
#include <vector>

namespace stride::app {

struct Fig4Group {
  std::string label;     ///< obstacle count
  double area_pct = 0;   ///< Liu union area / ours, %, mean over maps
  double iris_ms = 0;    ///< average runtime, Algorithm 1
  double liu_ms = 0;     ///< average runtime, Liu et al.
};

void writeFig4Png(const std::string& path, const std::vector<Fig4Group>& groups, int width = 1200, int height = 500);

}  // namespace stride::app
