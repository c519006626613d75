// The three-variable LP (planner/geometry/small_lp.h) and the Chebyshev ball built on it (chebyshev.h) against
// CGAL's exact LP solver; exit parameters and redundant faces of H-polytopes (hpolytope.h); obstacle inflation
// (inflate.h) against the exact Minkowski sum.
#include <gtest/gtest.h>

#include "polygon_helpers.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "planner/geometry/chebyshev.h"
#include "planner/geometry/hpolytope.h"
#include "planner/geometry/inflate.h"
#include "planner/geometry/polygon.h"
#include "planner/geometry/small_lp.h"

using namespace stride;

namespace {

using Rng = std::mt19937_64;
using MatX3 = Eigen::Matrix<double, Eigen::Dynamic, 3>;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
double logUniform(Rng& rng, double lo, double hi) { return std::exp(uniform(rng, std::log(lo), std::log(hi))); }
int uniformInt(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

// ---- exact reference: CGAL's LP solver on the double data read exactly (Gmpzf) ----

enum class RefStatus { Optimal, Infeasible, Unbounded };
struct RefLp {
  RefStatus status = RefStatus::Infeasible;
  double value = 0;  // max c.z, rounded from the exact rational
};

RefLp cgalMaximize(const Eigen::Vector3d& c, const MatX3& A, const Eigen::VectorXd& b) {
  // Rows A z <= b, every variable free (no default bounds).
  CGAL::Quadratic_program<double> lp(CGAL::SMALLER, false, 0, false, 0);
  for (int i = 0; i < A.rows(); ++i) {
    for (int j = 0; j < 3; ++j) lp.set_a(j, i, A(i, j));
    lp.set_b(i, b(i));
  }
  for (int j = 0; j < 3; ++j) {
    lp.set_c(j, -c(j));  // CGAL minimizes
    lp.set_l(j, false);
    lp.set_u(j, false);
  }
  const auto s = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  RefLp out;
  if (s.is_optimal()) {
    out.status = RefStatus::Optimal;
    out.value = -CGAL::to_double(s.objective_value());
  } else if (s.is_unbounded()) {
    out.status = RefStatus::Unbounded;
  } else {
    out.status = RefStatus::Infeasible;
  }
  return out;
}

// The Chebyshev LP of chebyshev.h, row for row: P_j y + |P_j| r <= b_j.
void chebyshevLp(const std::vector<const HPolytope*>& hs, MatX3& A, Eigen::VectorXd& b) {
  int m = 0;
  for (auto* h : hs) m += h->faces();
  A.resize(m, 3);
  b.resize(m);
  int row = 0;
  for (auto* h : hs)
    for (int f = 0; f < h->faces(); ++f, ++row) {
      A(row, 0) = h->P(f, 0);
      A(row, 1) = h->P(f, 1);
      A(row, 2) = h->P.row(f).norm();
      b(row) = h->b(f);
    }
}

// Largest violation of A z <= b, relative to max(1, |b_j|, |z|).
double worstViolation(const MatX3& A, const Eigen::VectorXd& b, const Eigen::Vector3d& z) {
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < A.rows(); ++i)
    worst = std::max(worst, (A.row(i).dot(z) - b(i)) / std::max({1.0, std::abs(b(i)), z.norm()}));
  return worst;
}

// ---- random polygons ----

using test::fromCcw;

// A random convex polygon (CCW hull), of size ~scale around c, aspect ratio down to `min_aspect`.
std::vector<Vec2> randomConvexPolygon(Rng& rng, const Vec2& c, double scale, double min_aspect, int max_points) {
  for (;;) {
    const int n = uniformInt(rng, 3, max_points);
    const double aspect = logUniform(rng, min_aspect, 1.0);
    const Eigen::Matrix2d T = scale * rotation(uniform(rng, 0, 2 * M_PI)) * Eigen::Vector2d(1, aspect).asDiagonal();
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) pts.push_back(T * Vec2(uniform(rng, -1, 1), uniform(rng, -1, 1)) + c);
    auto hull = convexHull(pts);
    if (hull.size() >= 3) return hull;
  }
}

// Random unit normals around c (bounded), many faces redundant.
HPolytope randomNormalsPolytope(Rng& rng, const Vec2& c, double scale) {
  for (;;) {
    const int k = uniformInt(rng, 3, 25);
    std::vector<double> ang(k);
    for (auto& a : ang) a = uniform(rng, 0, 2 * M_PI);
    std::sort(ang.begin(), ang.end());
    double gap = ang.front() + 2 * M_PI - ang.back();
    for (int i = 1; i < k; ++i) gap = std::max(gap, ang[i] - ang[i - 1]);
    if (gap >= M_PI - 0.05) continue;
    HPolytope h;
    for (double a : ang) {
      const Vec2 n(std::cos(a), std::sin(a));
      h.addFace(n, n.dot(c) + scale * uniform(rng, 0.1, 1.0));
    }
    return h;
  }
}

HPolytope randomPolytope(Rng& rng, const Vec2& c, double scale) {
  return uniformInt(rng, 0, 1) ? randomNormalsPolytope(rng, c, scale)
                               : fromCcw(randomConvexPolygon(rng, c, scale, 1e-2, 30));
}

// The faces of h, to the last bit, for failure messages.
std::string describe(const HPolytope& h) {
  std::string out;
  char buf[128];
  for (int f = 0; f < h.faces(); ++f) {
    std::snprintf(buf, sizeof buf, "  face %d: (%.17g, %.17g) . y <= %.17g\n", f, h.P(f, 0), h.P(f, 1), h.b(f));
    out += buf;
  }
  return out;
}

// Shuffles the faces of h.
HPolytope shuffled(const HPolytope& h, Rng& rng) {
  std::vector<int> order(h.faces());
  for (int i = 0; i < h.faces(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  HPolytope out;
  for (int i : order) out.addFace(h.P.row(i).transpose(), h.b(i));
  return out;
}

// Compares our Chebyshev ball with CGAL's on the same LP. Returns |r_ours - r_ref| / max(1, |r_ref|) (inf if ours
// failed) and records the reference radius.
double compareChebyshev(const std::vector<const HPolytope*>& hs, double* ref_radius = nullptr,
                        double* violation = nullptr) {
  MatX3 A;
  Eigen::VectorXd b;
  chebyshevLp(hs, A, b);
  const RefLp ref = cgalMaximize(Eigen::Vector3d(0, 0, 1), A, b);
  EXPECT_EQ(ref.status, RefStatus::Optimal);
  auto ours = hs.size() == 1 ? chebyshevBall(*hs[0]) : chebyshevBall(*hs[0], *hs[1]);
  EXPECT_TRUE(ours.has_value());
  if (ref_radius) *ref_radius = ref.value;
  if (!ours) return std::numeric_limits<double>::infinity();
  const double v = worstViolation(A, b, Eigen::Vector3d(ours->center.x(), ours->center.y(), ours->radius));
  if (violation) *violation = v;
  EXPECT_LE(v, 1e-9) << "our Chebyshev ball violates a face";
  const double diff = std::abs(ours->radius - ref.value) / std::max(1.0, std::abs(ref.value));
  EXPECT_LE(diff, 1e-9) << "radius ours " << ours->radius << " exact " << ref.value;
  return diff;
}

// Compares solveLp3 with CGAL on max c.z s.t. A z <= b. Returns the relative value difference when both are
// optimal (0 otherwise).
struct LpTally {
  int optimal = 0, unbounded = 0, infeasible = 0;
  double max_diff = 0, max_violation = -std::numeric_limits<double>::infinity();
  int max_iterations = 0;
};

void compareLp(const Eigen::Vector3d& c, const MatX3& A, const Eigen::VectorXd& b, LpTally& tally) {
  const RefLp ref = cgalMaximize(c, A, b);
  const LpResult ours = solveLp3(c, A, b);
  tally.max_iterations = std::max(tally.max_iterations, ours.iterations);
  EXPECT_NE(ours.status, LpStatus::IterationLimit) << "Bland's rule must terminate; " << ours.iterations << " pivots";
  switch (ref.status) {
    case RefStatus::Optimal: {
      ++tally.optimal;
      ASSERT_EQ(ours.status, LpStatus::Optimal) << "exact optimum " << ref.value;
      const double diff = std::abs(ours.value - ref.value) / std::max(1.0, std::abs(ref.value));
      const double viol = worstViolation(A, b, ours.z);
      EXPECT_LE(diff, 1e-9) << "value ours " << ours.value << " exact " << ref.value;
      EXPECT_LE(viol, 1e-9);
      EXPECT_NEAR(ours.value, c.dot(ours.z), 1e-12 * std::max(1.0, std::abs(ours.value)));
      tally.max_diff = std::max(tally.max_diff, diff);
      tally.max_violation = std::max(tally.max_violation, viol);
      break;
    }
    case RefStatus::Unbounded:
      ++tally.unbounded;
      EXPECT_EQ(ours.status, LpStatus::Unbounded);
      break;
    case RefStatus::Infeasible:
      // small_lp.h reports a primal-infeasible problem as Infeasible, or as Unbounded when its dual is infeasible
      // too (documented in small_lp.cpp); never as Optimal.
      ++tally.infeasible;
      EXPECT_TRUE(ours.status == LpStatus::Infeasible || ours.status == LpStatus::Unbounded);
      break;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Chebyshev balls vs CGAL

TEST(ChebyshevReference, PairsOfRandomPolytopesAgreeWithCgal) {
  Rng rng(1234);
  int disjoint = 0, overlapping = 0;
  double max_diff = 0, max_violation = -1;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const double s1 = logUniform(rng, 0.1, 10), s2 = logUniform(rng, 0.1, 10);
    const Vec2 c1(uniform(rng, -20, 20), uniform(rng, -20, 20));
    const double dist = uniform(rng, 0, 1.5) * (s1 + s2);
    const double dir = uniform(rng, 0, 2 * M_PI);
    const Vec2 c2 = c1 + dist * Vec2(std::cos(dir), std::sin(dir));
    const HPolytope h1 = randomPolytope(rng, c1, s1), h2 = randomPolytope(rng, c2, s2);
    SCOPED_TRACE(testing::Message() << "pair #" << i << " (" << h1.faces() << " + " << h2.faces() << " faces)");
    double r = 0, v = 0;
    max_diff = std::max(max_diff, compareChebyshev({&h1, &h2}, &r, &v));
    max_violation = std::max(max_violation, v);
    (r < 0 ? disjoint : overlapping)++;
  }
  std::printf("[ Chebyshev vs CGAL ] %d pairs (%d disjoint, %d overlapping): max rel |dr|=%.3g, max violation=%.3g\n",
              n, disjoint, overlapping, max_diff, max_violation);
  EXPECT_GE(disjoint, 200);
  EXPECT_GE(overlapping, 200);
}

TEST(ChebyshevReference, SinglePolytopesAgreeWithCgal) {
  Rng rng(99);
  double max_diff = 0;
  for (int i = 0; i < 300; ++i) {
    const HPolytope h =
        randomPolytope(rng, Vec2(uniform(rng, -50, 50), uniform(rng, -50, 50)), logUniform(rng, 0.01, 30));
    SCOPED_TRACE(testing::Message() << "polytope #" << i);
    double r = 0;
    max_diff = std::max(max_diff, compareChebyshev({&h}, &r));
    EXPECT_GT(r, 0);
  }
  std::printf("[ Chebyshev vs CGAL ] 300 single polytopes: max rel |dr|=%.3g\n", max_diff);
}

TEST(ChebyshevReference, KnownBalls) {
  // Rectangle: radius = half the short side, centre anywhere on the mid segment (not unique).
  const HPolytope rect = boxPolytope(Box2{{0, 0}, {4, 1}});
  auto ball = chebyshevBall(rect);
  ASSERT_TRUE(ball.has_value());
  EXPECT_NEAR(ball->radius, 0.5, 1e-12);
  EXPECT_NEAR(ball->center.y(), 0.5, 1e-12);
  EXPECT_GE(ball->center.x(), 0.5 - 1e-12);
  EXPECT_LE(ball->center.x(), 3.5 + 1e-12);
  // Two unit squares 3 apart along x: they must grow by 1 to touch, radius -1... measured as the LP defines it:
  // max r s.t. y in both grown by -r; x <= 1 + (-r), x >= 3 - (-r)  =>  r = -1.
  const HPolytope a = boxPolytope(Box2{{0, 0}, {1, 1}}), b = boxPolytope(Box2{{3, 0}, {4, 1}});
  ball = chebyshevBall(a, b);
  ASSERT_TRUE(ball.has_value());
  EXPECT_NEAR(ball->radius, -1.0, 1e-12);
  EXPECT_NEAR(ball->center.x(), 2.0, 1e-12);
  // Overlap [0.5, 1] x [0, 1] of two boxes: radius 0.25.
  const HPolytope c = boxPolytope(Box2{{0.5, -1}, {2, 2}});
  ball = chebyshevBall(a, c);
  ASSERT_TRUE(ball.has_value());
  EXPECT_NEAR(ball->radius, 0.25, 1e-12);
  EXPECT_NEAR(ball->center.x(), 0.75, 1e-12);
  // Unbounded polytope: nullopt.
  HPolytope half;
  half.addFace(Vec2(0, 1), 1);
  EXPECT_FALSE(chebyshevBall(half).has_value());
}

// Degenerate Chebyshev LPs: duplicate faces, parallel faces, many faces through one point, regular polygons (every
// face tight at the optimum), boxes (opposite parallel faces: degenerate dual bases).
TEST(ChebyshevReference, DegenerateCasesTerminateAndAgree) {
  Rng rng(5);
  int cases = 0;
  double max_diff = 0;
  auto check = [&](const HPolytope& h1, const HPolytope* h2) {
    ++cases;
    std::vector<const HPolytope*> hs = {&h1};
    if (h2) hs.push_back(h2);
    max_diff = std::max(max_diff, compareChebyshev(hs));
  };
  for (int i = 0; i < 60; ++i) {
    SCOPED_TRACE(testing::Message() << "degenerate round " << i);
    const Vec2 c(uniform(rng, -5, 5), uniform(rng, -5, 5));
    // Duplicates: every face 1-4 times, shuffled.
    const HPolytope base = fromCcw(randomConvexPolygon(rng, c, 2.0, 0.1, 12));
    HPolytope dup;
    for (int f = 0; f < base.faces(); ++f)
      for (int k = uniformInt(rng, 1, 4); k > 0; --k) dup.addFace(base.P.row(f).transpose(), base.b(f));
    check(shuffled(dup, rng), nullptr);
    // Parallel faces: each face also with larger offsets (redundant), and the polytope paired with itself.
    HPolytope par = base;
    for (int f = 0; f < base.faces(); ++f)
      for (int k = 1; k <= 3; ++k) par.addFace(base.P.row(f).transpose(), base.b(f) + 0.1 * k);
    check(shuffled(par, rng), &base);
    // A fan of faces through one vertex p of a triangle-like region (many lines meeting in p).
    HPolytope fan;
    const Vec2 p = c;
    const double a0 = uniform(rng, 0, 2 * M_PI);
    const int k = uniformInt(rng, 5, 20);
    for (int j = 0; j < k; ++j) {
      const double a = a0 + 0.5 * M_PI * j / (k - 1);  // normals spanning a quarter turn: p is a vertex
      const Vec2 n(std::cos(a), std::sin(a));
      fan.addFace(n, n.dot(p));
    }
    const Vec2 back(-std::cos(a0 + M_PI / 4), -std::sin(a0 + M_PI / 4));
    fan.addFace(back, back.dot(p) + uniform(rng, 0.5, 3));
    check(shuffled(fan, rng), nullptr);
    // Two fans meeting in the same point (disjoint except for p: radius <= 0).
    HPolytope fan2;
    for (int f = 0; f < fan.faces(); ++f) {
      const Vec2 n = -fan.P.row(f).transpose();
      fan2.addFace(n, n.dot(p) + (f == fan.faces() - 1 ? uniform(rng, 0.5, 3) : 0.0));
    }
    check(fan, &fan2);
    // Regular n-gon around c: every face tight at the optimum.
    const int n = uniformInt(rng, 3, 24);
    HPolytope reg;
    const double rr = uniform(rng, 0.1, 5), off = uniform(rng, 0, 1);
    for (int j = 0; j < n; ++j) {
      const Vec2 a(std::cos(2 * M_PI * j / n + off), std::sin(2 * M_PI * j / n + off));
      reg.addFace(a, a.dot(c) + rr);
    }
    check(reg, nullptr);
    check(reg, &reg);  // identical polytopes: every face duplicated
    // Boxes with integer corners, overlapping, touching or disjoint.
    const Box2 b1{{double(uniformInt(rng, -3, 0)), double(uniformInt(rng, -3, 0))},
                  {double(uniformInt(rng, 1, 3)), double(uniformInt(rng, 1, 3))}};
    const Box2 b2{{double(uniformInt(rng, -1, 3)), double(uniformInt(rng, -1, 3))},
                  {double(uniformInt(rng, 4, 6)), double(uniformInt(rng, 4, 6))}};
    check(boxPolytope(b1), nullptr);
    const HPolytope bp2 = boxPolytope(b2);
    check(boxPolytope(b1), &bp2);
  }
  std::printf("[ Chebyshev vs CGAL ] %d degenerate problems: max rel |dr|=%.3g\n", cases, max_diff);
}

// ---------------------------------------------------------------------------------------------------------------
// solveLp3 vs CGAL on general three-variable LPs (optimal, unbounded and infeasible)

TEST(SmallLpReference, RandomLpsAgreeWithCgal) {
  Rng rng(777);
  std::normal_distribution<double> gauss;
  LpTally tally;
  const int n = 600;
  for (int i = 0; i < n; ++i) {
    const int m = uniformInt(rng, 3, 30);
    MatX3 A(m, 3);
    Eigen::VectorXd b(m);
    const Eigen::Vector3d z0(uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5));
    const bool feasible = uniformInt(rng, 0, 3) != 0;
    for (int r = 0; r < m; ++r) {
      Eigen::Vector3d a(gauss(rng), gauss(rng), gauss(rng));
      if (uniformInt(rng, 0, 1)) a.normalize();
      A.row(r) = a.transpose();
      b(r) = feasible ? a.dot(z0) + uniform(rng, 0, 3) : uniform(rng, -3, 1);
    }
    const Eigen::Vector3d c(gauss(rng), gauss(rng), gauss(rng));
    SCOPED_TRACE(testing::Message() << "LP #" << i << " (" << m << " rows)");
    compareLp(c, A, b, tally);
  }
  std::printf("[ solveLp3 vs CGAL ] %d LPs (%d optimal, %d unbounded, %d infeasible): max rel |dvalue|=%.3g, "
              "max violation=%.3g, max pivots=%d\n",
              n, tally.optimal, tally.unbounded, tally.infeasible, tally.max_diff, tally.max_violation,
              tally.max_iterations);
  EXPECT_GE(tally.optimal, 200);
  EXPECT_GE(tally.unbounded, 20);
  EXPECT_GE(tally.infeasible, 20);
}

// Small-integer data: many exact ties in the ratio test and degenerate vertices; Bland's rule must terminate.
TEST(SmallLpReference, IntegerDegenerateLpsAgreeWithCgal) {
  Rng rng(31337);
  LpTally tally;
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    const int m = uniformInt(rng, 3, 25);
    MatX3 A(m, 3);
    Eigen::VectorXd b(m);
    for (int r = 0; r < m; ++r) {
      for (int j = 0; j < 3; ++j) A(r, j) = uniformInt(rng, -2, 2);
      b(r) = uniformInt(rng, 0, 2);  // z = 0 feasible, often tight: degenerate
    }
    // Duplicated rows.
    if (m > 4 && uniformInt(rng, 0, 1)) A.row(m - 1) = A.row(0), b(m - 1) = b(0);
    const Eigen::Vector3d c(uniformInt(rng, -2, 2), uniformInt(rng, -2, 2), uniformInt(rng, -2, 2));
    SCOPED_TRACE(testing::Message() << "integer LP #" << i);
    compareLp(c, A, b, tally);
  }
  std::printf("[ solveLp3 vs CGAL ] %d integer LPs (%d optimal, %d unbounded, %d infeasible): max rel "
              "|dvalue|=%.3g, max pivots=%d\n",
              n, tally.optimal, tally.unbounded, tally.infeasible, tally.max_diff, tally.max_iterations);
  EXPECT_GE(tally.optimal, 100);
}

// Many planes through the optimal vertex (highly primal-degenerate optimum). Integer data, so that the planes
// pass exactly through z in double arithmetic too.
TEST(SmallLpReference, ManyPlanesThroughTheOptimum) {
  Rng rng(8);
  LpTally tally;
  for (int i = 0; i < 150; ++i) {
    const Eigen::Vector3d z(uniformInt(rng, -5, 5), uniformInt(rng, -5, 5), uniformInt(rng, -5, 5));
    // Rows (p, q, 1) for a symmetric set of integer (p, q) including (0, 0): z is optimal with value z3, and
    // every one of these rows is tight there.
    std::vector<std::pair<Eigen::Vector3d, int>> rows;  // (normal, slack)
    const int span = uniformInt(rng, 1, 3);
    for (int p = -span; p <= span; ++p)
      for (int q = -span; q <= span; ++q)
        if (uniformInt(rng, 0, 2) > 0 || (p == 0 && q == 0)) {
          rows.push_back({Eigen::Vector3d(p, q, 1), 0});
          rows.push_back({Eigen::Vector3d(-p, -q, 1), 0});
        }
    const int fan = static_cast<int>(rows.size());
    // Further rows through z or with integer slack, with arbitrary integer normals (the feasible set may shrink to
    // the single point z).
    for (int k = uniformInt(rng, 0, 10); k > 0; --k)
      rows.push_back({Eigen::Vector3d(uniformInt(rng, -2, 2), uniformInt(rng, -2, 2), uniformInt(rng, -2, 2)),
                      uniformInt(rng, 0, 2)});
    std::shuffle(rows.begin(), rows.end(), rng);
    MatX3 A(rows.size(), 3);
    Eigen::VectorXd b(rows.size());
    for (size_t j = 0; j < rows.size(); ++j) {
      A.row(j) = rows[j].first.transpose();
      b(j) = rows[j].first.dot(z) + rows[j].second;
    }
    SCOPED_TRACE(testing::Message() << "fan LP #" << i << " (" << fan << " fan rows, " << rows.size() << " rows)");
    const RefLp ref = cgalMaximize(Eigen::Vector3d(0, 0, 1), A, b);
    compareLp(Eigen::Vector3d(0, 0, 1), A, b, tally);
    EXPECT_EQ(ref.status, RefStatus::Optimal);
    EXPECT_EQ(ref.value, z(2));  // the row (0, 0, 1) caps z3, and z is feasible
  }
  EXPECT_EQ(tally.optimal, 150);
  std::printf("[ solveLp3 vs CGAL ] 150 fan LPs: max rel |dvalue|=%.3g, max pivots=%d\n", tally.max_diff,
              tally.max_iterations);
}

TEST(SmallLpReference, StatusOnTinyProblems) {
  // Box |z_k| <= 1, maximize z1 + 2 z2 - z3: value 4 at (1, 1, -1).
  MatX3 A(6, 3);
  A << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  Eigen::VectorXd b = Eigen::VectorXd::Ones(6);
  LpResult r = solveLp3(Eigen::Vector3d(1, 2, -1), A, b);
  ASSERT_EQ(r.status, LpStatus::Optimal);
  EXPECT_NEAR(r.value, 4.0, 1e-12);
  EXPECT_LT((r.z - Eigen::Vector3d(1, 1, -1)).norm(), 1e-12);
  // Unbounded: drop the z3 >= -1 row.
  r = solveLp3(Eigen::Vector3d(1, 2, -1), A.topRows(5), b.head(5));
  EXPECT_EQ(r.status, LpStatus::Unbounded);
  // Infeasible (dual feasible): z1 <= -1 and z1 >= 1 inside the box.
  MatX3 B(8, 3);
  B << A, 1, 0, 0, -1, 0, 0;
  Eigen::VectorXd bb(8);
  bb << b, -1, -1;
  r = solveLp3(Eigen::Vector3d(1, 2, -1), B, bb);
  EXPECT_EQ(r.status, LpStatus::Infeasible);
  // An iteration limit of 0 pivots cannot solve it.
  r = solveLp3(Eigen::Vector3d(1, 2, -1), A, b, 0);
  EXPECT_EQ(r.status, LpStatus::IterationLimit);
}

// ---------------------------------------------------------------------------------------------------------------
// hpolytope.h

TEST(HPolytopeFaces, ExitParameterOnBox) {
  const HPolytope box = boxPolytope(Box2{{0, 0}, {2, 2}});
  EXPECT_NEAR(exitParameter(box, Vec2(1, 1), Vec2(5, 1)), 0.25, 1e-15);
  EXPECT_NEAR(exitParameter(box, Vec2(1, 1), Vec2(1, -3)), 0.25, 1e-15);
  EXPECT_NEAR(exitParameter(box, Vec2(1, 1), Vec2(3, 4)), 1.0 / 3.0, 1e-15);  // y-face first
  EXPECT_EQ(exitParameter(box, Vec2(1, 1), Vec2(1.5, 0.5)), 1.0);             // stays inside
  EXPECT_EQ(exitParameter(box, Vec2(1, 1), Vec2(2, 2)), 1.0);                 // ends on the corner
  EXPECT_EQ(exitParameter(box, Vec2(1, 1), Vec2(1, 1)), 1.0);                 // zero-length segment
  EXPECT_EQ(exitParameter(box, Vec2(2, 1), Vec2(3, 1)), 0.0);                 // on the boundary, heading out
  EXPECT_EQ(exitParameter(box, Vec2(2, 1), Vec2(1, 1)), 1.0);                 // on the boundary, heading in
}

TEST(HPolytopeFaces, ExitParameterRandom) {
  Rng rng(17);
  for (int i = 0; i < 300; ++i) {
    const Vec2 c(uniform(rng, -5, 5), uniform(rng, -5, 5));
    const double scale = logUniform(rng, 0.1, 10);
    const HPolytope h = randomPolytope(rng, c, scale);
    const Vec2 p1 = c + 0.05 * scale * Vec2(uniform(rng, -1, 1), uniform(rng, -1, 1));
    if (!h.contains(p1)) continue;
    const Vec2 p2 = p1 + 3 * scale * Vec2(uniform(rng, -1, 1), uniform(rng, -1, 1));
    const double s = exitParameter(h, p1, p2);
    ASSERT_GE(s, 0.0);
    ASSERT_LE(s, 1.0);
    const Vec2 exit = p1 + s * (p2 - p1);
    if (s < 1) {
      EXPECT_NEAR(h.margin(exit), 0.0, 1e-12 * std::max(1.0, scale + c.norm())) << i;
    } else {
      EXPECT_GE(h.margin(exit), 0.0) << i;
    }
    for (double f : {0.25, 0.5, 0.9, 0.999}) EXPECT_GE(h.margin(p1 + f * s * (p2 - p1)), -1e-12) << i;
    if (s < 1) {
      EXPECT_LT(h.margin(p1 + std::min(1.0, s * 1.001 + 1e-9) * (p2 - p1)), 0.0) << i;
    }
  }
}

TEST(HPolytopeFaces, WithoutRedundantFacesOnSimpleCases) {
  HPolytope h = boxPolytope(Box2{{0, 0}, {1, 1}});
  h.addFace(Vec2(1, 0), 5);      // far parallel face
  h.addFace(Vec2(0, 2), 2);      // duplicate of y <= 1 (not unit: normalized by addFace)
  h.addFace(Vec2(1, 1), 2);      // touches the corner (1, 1) only
  h.addFace(Vec2(-1, -1), 100);  // far
  const HPolytope r = withoutRedundantFaces(h);
  ASSERT_EQ(r.faces(), 4);
  // The kept faces are the four box faces (as sets of half-planes).
  for (int f = 0; f < r.faces(); ++f) {
    const Vec2 a = r.P.row(f).transpose();
    EXPECT_NEAR(a.norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::abs(a.x()) + std::abs(a.y()), 1.0, 1e-15) << a.transpose();
  }
  const auto v = vertices(r);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(polygonArea(v), 1.0, 1e-12);
  EXPECT_NEAR(polygonArea(vertices(h)), 1.0, 1e-12);
  // A face cutting a corner off is kept.
  h.addFace(Vec2(1, 1), 1.5);
  EXPECT_EQ(withoutRedundantFaces(h).faces(), 5);
  EXPECT_NEAR(polygonArea(vertices(h)), 1.0 - 0.125, 1e-12);
}

TEST(HPolytopeFaces, WithoutRedundantFacesRandom) {
  Rng rng(23);
  for (int i = 0; i < 200; ++i) {
    const Vec2 c(uniform(rng, -5, 5), uniform(rng, -5, 5));
    const double scale = logUniform(rng, 0.1, 10);
    const auto hull = randomConvexPolygon(rng, c, scale, 0.05, 25);
    HPolytope h = fromCcw(hull);
    // Redundant faces: supporting lines at the hull vertices (touch only a vertex) and lines beyond the hull.
    for (int k = uniformInt(rng, 0, 10); k > 0; --k) {
      const Vec2 a(uniform(rng, -1, 1), uniform(rng, -1, 1));
      if (a.norm() < 1e-3) continue;
      double support = -std::numeric_limits<double>::infinity();
      for (const auto& p : hull) support = std::max(support, a.dot(p));
      h.addFace(a, support + (k % 2 ? 0.0 : uniform(rng, 0.01, 1) * scale));
    }
    const HPolytope s = shuffled(h, rng);
    const HPolytope r = withoutRedundantFaces(s);
    SCOPED_TRACE(testing::Message() << "polygon #" << i << ", hull " << hull.size() << " vertices, input:\n"
                                    << describe(s));
    EXPECT_EQ(r.faces(), static_cast<int>(hull.size()));
    const auto v = vertices(r);
    EXPECT_NEAR(polygonArea(v), polygonArea(hull), 1e-9 * scale * scale);
    // Same set: every hull vertex on the boundary of r, every vertex of r a hull vertex.
    for (const auto& p : hull) EXPECT_NEAR(r.margin(p), 0.0, 1e-9 * std::max(1.0, scale + c.norm()));
    for (const auto& p : v) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& q : hull) best = std::min(best, (p - q).norm());
      EXPECT_LT(best, 1e-9 * std::max(1.0, scale + c.norm()));
    }
  }
}

TEST(HPolytopeFaces, VerticesOfTriangleAreCcw) {
  HPolytope h;
  h.addFace(Vec2(0, -1), 0);   // y >= 0
  h.addFace(Vec2(-1, 0), 0);   // x >= 0
  h.addFace(Vec2(1, 1), 1);    // x + y <= 1
  const auto v = vertices(h);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR(polygonArea(v), 0.5, 1e-12);
  EXPECT_FALSE(polygonProblem(v).has_value());
  HPolytope empty = h;
  empty.addFace(Vec2(1, 1), -1);
  EXPECT_TRUE(vertices(empty).empty());
}

// ---------------------------------------------------------------------------------------------------------------
// inflate.h: the outer polygon contains poly ⊕ disc(r), is convex and CCW, and is not much larger.

namespace {

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * e)).norm();
}

// Distance from a point outside a convex polygon to it.
double distanceToPolygon(const std::vector<Vec2>& v, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0, n = v.size(); i < n; ++i) d = std::min(d, segmentDistance(p, v[i], v[(i + 1) % n]));
  return d;
}

}  // namespace

TEST(InflateMinkowski, ContainsExactSumOfRandomPolygons) {
  Rng rng(4242);
  int polygons = 0;
  long samples = 0;
  double worst_inside = std::numeric_limits<double>::infinity(), worst_excess = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec2 c(uniform(rng, -20, 20), uniform(rng, -20, 20));
    const double scale = logUniform(rng, 0.05, 10);
    std::vector<Vec2> hull = randomConvexPolygon(rng, c, scale, i % 5 == 0 ? 1e-3 : 0.05, i % 7 == 0 ? 200 : 20);
    // Sometimes add repeated and collinear vertices (as clipped maps have).
    std::vector<Vec2> poly;
    for (size_t k = 0; k < hull.size(); ++k) {
      poly.push_back(hull[k]);
      if (i % 3 == 0) poly.push_back(hull[k]);
      if (i % 4 == 0) poly.push_back(0.5 * (hull[k] + hull[(k + 1) % hull.size()]));
    }
    const double r = logUniform(rng, 0.01, 3);
    InflateOptions opt;
    opt.max_arc_step = i % 3 == 0 ? M_PI / 8 : i % 3 == 1 ? M_PI / 2 : M_PI / 32;
    const ConvexPolygon out = inflate(ConvexPolygon{poly}, r, opt);
    SCOPED_TRACE(testing::Message() << "polygon #" << i << " (" << hull.size() << " vertices, r=" << r << ")");
    ++polygons;
    EXPECT_FALSE(polygonProblem(out.vertices).has_value()) << *polygonProblem(out.vertices);
    EXPECT_GT(signedArea(out.vertices), 0);
    const double tol = 1e-9 * std::max(1.0, c.norm() + scale + r);
    // Points at distance exactly r: offsets of the edges, and arcs around the vertices.
    const size_t n = hull.size();
    for (size_t k = 0; k < n; ++k) {
      const Vec2 p = hull[k], q = hull[(k + 1) % n];
      const Vec2 e = q - p;
      const Vec2 normal = Vec2(e.y(), -e.x()).normalized();
      for (double t : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
        const Vec2 x = p + t * e + r * normal;
        EXPECT_TRUE(contains(out, x, tol)) << "edge point " << x.transpose();
        ++samples;
      }
      // Arc at q between the normals of edges k and k+1.
      const Vec2 e1 = hull[(k + 2) % n] - q;
      const double a0 = std::atan2(normal.y(), normal.x());
      double turn = std::atan2(-e1.x(), e1.y()) - a0;
      while (turn < 0) turn += 2 * M_PI;
      for (int j = 0; j <= 16; ++j) {
        const double a = a0 + turn * j / 16;
        const Vec2 x = q + r * Vec2(std::cos(a), std::sin(a));
        EXPECT_TRUE(contains(out, x, tol)) << "arc point " << x.transpose() << " at vertex " << q.transpose();
        // Signed distance of x to the outer polygon's edges (>= 0: inside).
        double inside = std::numeric_limits<double>::infinity();
        for (size_t u = 0, no = out.vertices.size(); u < no; ++u) {
          const Vec2 eo = out.vertices[(u + 1) % no] - out.vertices[u];
          if (eo.norm() > 0) inside = std::min(inside, cross(eo, x - out.vertices[u]) / eo.norm());
        }
        worst_inside = std::min(worst_inside, inside / std::max(1.0, r));
        ++samples;
      }
    }
    // Not much larger: every outer vertex within (r + rounding margin) / cos(max_arc_step / 2) of the polygon, and
    // at least r away.
    const double bound = (r + opt.rounding_margin) / std::cos(opt.max_arc_step / 2);
    for (const auto& v : out.vertices) {
      const double d = distanceToPolygon(hull, v);
      EXPECT_LE(d, bound + tol) << "outer vertex " << v.transpose();
      EXPECT_GE(d, r - tol) << "outer vertex " << v.transpose();
      worst_excess = std::max(worst_excess, (d - r) / r);
    }
  }
  std::printf("[ inflate ] %d polygons, %ld points at distance r: min inside margin/r=%.3g, max vertex excess/r=%.3g\n",
              polygons, samples, worst_inside, worst_excess);
}

TEST(InflateMinkowski, SquareWithQuarterArcs) {
  const ConvexPolygon sq{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  InflateOptions opt;
  opt.max_arc_step = M_PI / 2;  // one outer vertex per corner: the square grown by r (+ rounding margin)
  const ConvexPolygon out = inflate(sq, 0.5, opt);
  ASSERT_EQ(out.vertices.size(), 4u);
  const double side = 2.0 + 2 * opt.rounding_margin;
  EXPECT_NEAR(signedArea(out.vertices), side * side, 1e-12);
  for (const auto& v : out.vertices)  // corners at (-r, -r), (1 + r, -r), ...
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(std::min(std::abs(v(k)), std::abs(v(k) - 1)), 0.5 + opt.rounding_margin, 1e-12) << v.transpose();
  // Default step pi/8: 4 vertices per corner, area between the exact sum's and the square grown by r/cos(pi/16).
  const ConvexPolygon fine = inflate(sq, 0.5);
  EXPECT_EQ(fine.vertices.size(), 16u);
  const double exact = 1 + 4 * 0.5 + M_PI * 0.25;
  EXPECT_GT(signedArea(fine.vertices), exact);
  EXPECT_LT(signedArea(fine.vertices), exact * 1.02);
  // r <= 0 returns the polygon itself.
  EXPECT_EQ(inflate(sq, 0.0).vertices.size(), 4u);
}
