#include "planner/corridor/grid_seed_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <queue>

#include "planner/corridor/free_grid.h"
#include "planner/corridor/zeroed_array.h"

namespace stride {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kNeighbours[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
constexpr int kTerminalReach = 2;  // start and goal connect to free cells up to this many cells away

// The free cells within kTerminalReach cells of p whose centre p sees exactly (obstacles.segmentFree).
std::vector<int> terminalCells(const FreeGrid& grid, const ObstacleIndex& obstacles, const Vec2& p) {
  std::vector<int> out;
  const int c = grid.cellOf(p);
  for (int dj = -kTerminalReach; dj <= kTerminalReach; ++dj)
    for (int di = -kTerminalReach; di <= kTerminalReach; ++di) {
      const int i = grid.col(c) + di, j = grid.row(c) + dj;
      if (grid.free(i, j) && obstacles.segmentFree(p, grid.center(grid.index(i, j))))
        out.push_back(grid.index(i, j));
    }
  return out;
}

// Lazy Theta* (A. Nash, S. Koenig and C. Tovey, "Lazy Theta*: Any-Angle Path Planning and Path Length Analysis in
// 3D", AAAI 2010): a cell takes its predecessor's parent as its own, and the line of sight is checked only when the
// cell is expanded (one check per expansion instead of one per neighbour). From the cells `sources` (cost: their
// distance to the start) to the goal, entered from the cells `sinks`.
struct ThetaStar {
  enum Flag : std::uint8_t { kHasG = 1, kClosed = 2, kSink = 4 };
  const FreeGrid& grid;
  Vec2 start, goal;
  ProgressSink* progress;
  long expansions_before;  // on the coarser grids, for the progress reports
  double weight;           // of the heuristic (GridSearchOptions::heuristic_weight)
  ZeroedArray<double> g;       // valid where kHasG
  ZeroedArray<int> parent;     // valid where kHasG
  ZeroedArray<std::uint8_t> flags;
  long expansions = 0;

  using Item = std::pair<double, int>;  // (f, cell): ties broken by the cell index, so the search is deterministic
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;

  ThetaStar(const FreeGrid& grid, const Vec2& start, const Vec2& goal, ProgressSink* progress, long before,
            double weight)
      : grid(grid),
        start(start),
        goal(goal),
        progress(progress),
        expansions_before(before),
        weight(weight),
        g(cells()),
        parent(cells()),
        flags(cells()) {}
  size_t cells() const { return grid.ids(); }

  double gOf(int c) const { return flags[c] & kHasG ? g[c] : kInf; }
  bool closed(int c) const { return flags[c] & kClosed; }
  void setG(int c, double v, int p) { g[c] = v, parent[c] = p, flags[c] |= kHasG; }
  double h(const Vec2& centre) const { return weight * (centre - goal).norm(); }
  double h(int c) const { return h(grid.center(c)); }

  // f(cell, its centre) for each free neighbour of s.
  template <class F>
  void forNeighbours(int s, F f) const {
    const int si = grid.col(s), sj = grid.row(s);
    for (const auto& d : kNeighbours) {
      const int i = si + d[0], j = sj + d[1];
      if (grid.free(i, j)) f(grid.index(i, j), grid.center(i, j));
    }
  }

  // Returns the last cell before the goal (-1 if none is reached).
  int run(const std::vector<int>& sources, const std::vector<int>& sinks) {
    for (int c : sinks) flags[c] |= kSink;
    for (int c : sources) {
      setG(c, (grid.center(c) - start).norm(), c);
      open.push({g[c] + h(c), c});
    }
    double best = kInf;
    int best_sink = -1;
    while (!open.empty() && open.top().first < best) {
      const int s = open.top().second;
      open.pop();
      if (closed(s)) continue;
      flags[s] |= kClosed;
      if ((++expansions & 4095) == 0)
        reportProgress(progress, "corridor: seed path", double(expansions_before + expansions), 0);
      setVertex(s);
      if (flags[s] & kSink) {  // the goal, entered from s, costs g + |s - goal| (its f: h(goal) = 0)
        const double via = g[s] + (grid.center(s) - goal).norm();
        if (via < best) best = via, best_sink = s;
      }
      const int p = parent[s];
      const Vec2 cp = grid.center(p);
      forNeighbours(s, [&](int nb, const Vec2& cnb) {
        const double cost = g[p] + (cp - cnb).norm();  // assumed seen from p; checked when nb is expanded
        if (!closed(nb) && cost < gOf(nb)) {
          setG(nb, cost, p);
          open.push({cost + h(cnb), nb});
        }
      });
    }
    return best_sink;
  }

  // If s's parent does not see it, the best closed neighbour becomes its parent (a grid move, always free).
  void setVertex(int s) {
    if (grid.lineOfSight(parent[s], s)) return;
    g[s] = kInf;
    const Vec2 cs = grid.center(s);
    forNeighbours(s, [&](int nb, const Vec2& cnb) {
      const double via = g[nb] + (cnb - cs).norm();
      if (closed(nb) && via < g[s]) g[s] = via, parent[s] = nb;
    });
  }

  std::vector<Vec2> path(int last) const {
    std::vector<Vec2> rev{goal};
    for (int c = last;; c = parent[c]) {
      rev.push_back(grid.center(c));
      if (parent[c] == c) break;
    }
    rev.push_back(start);
    return {rev.rbegin(), rev.rend()};
  }
};

// Whether the start's region of non-solid cells (8-connected: a path may cross a grid corner) holds the goal.
bool reachable(const FreeGrid& grid, const Vec2& start, const Vec2& goal) {
  ZeroedArray<std::uint8_t> seen(grid.ids());
  std::vector<int> stack;
  auto around = [&](const Vec2& p, const std::function<void(int)>& f) {
    const int c = grid.cellOf(p);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int i = grid.col(c) + di, j = grid.row(c) + dj;
        if (grid.inside(i, j) && grid.cellContains(grid.index(i, j), p)) f(grid.index(i, j));
      }
  };
  around(start, [&](int c) {
    if (!grid.solid(grid.col(c), grid.row(c))) seen[c] = 1, stack.push_back(c);
  });
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    for (const auto& d : kNeighbours) {
      const int i = grid.col(s) + d[0], j = grid.row(s) + d[1];
      if (!grid.inside(i, j) || grid.solid(i, j) || seen[grid.index(i, j)]) continue;
      seen[grid.index(i, j)] = 1;
      stack.push_back(grid.index(i, j));
    }
  }
  bool hit = false;
  around(goal, [&](int c) { hit = hit || seen[c]; });
  return hit;
}

std::string metres(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g m", x);
  return buf;
}

}  // namespace

GridSearchResult gridSearch(const ObstacleIndex& obstacles, const Vec2& start, const Vec2& goal,
                            const GridSearchOptions& opt, ProgressSink* progress) {
  GridSearchResult res;
  const Vec2 size = obstacles.obstacles().bounds.size();
  for (double cell = opt.grid_cell;; cell *= 0.5) {
    if (std::ceil(size.x() / cell) * std::ceil(size.y() / cell) > static_cast<double>(opt.max_grid_cells)) {
      res.reason += (res.reason.empty() ? "" : "; ") + std::string("a ") + metres(cell) +
                    " grid would exceed max_grid_cells = " + std::to_string(opt.max_grid_cells);
      return res;
    }
    const FreeGrid grid(obstacles, cell);
    reportProgress(progress, "corridor: seed path", double(res.expansions), 0);
    ThetaStar search(grid, start, goal, progress, res.expansions, opt.heuristic_weight);
    const int last = search.run(terminalCells(grid, obstacles, start), terminalCells(grid, obstacles, goal));
    res.expansions += search.expansions;
    if (last >= 0) {
      res.found = true;
      res.reason.clear();
      res.path = search.path(last);
      return res;
    }
    if (!reachable(grid, start, goal)) {
      res.reason = "the goal is unreachable: the start's free region does not hold it (proven on a " +
                   metres(cell) + " grid)";
      return res;
    }
    res.reason = "Theta* found no path down to a " + metres(cell) + " grid";
    if (cell * 0.5 < opt.min_grid_cell) {
      res.reason += " (min_grid_cell = " + metres(opt.min_grid_cell) + ")";
      return res;
    }
  }
}

}  // namespace stride
