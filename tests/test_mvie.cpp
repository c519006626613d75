// Maximum-volume inscribed ellipse (planner/geometry/mvie.h) against an independent Ipopt formulation of the same
// problem (tests/reference/ipopt_mvie.h) and against closed-form answers.
#include <gtest/gtest.h>

#include "polygon_helpers.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "planner/geometry/hpolytope.h"
#include "planner/corridor/iris.h"
#include "planner/geometry/mvie.h"
#include "tests/reference/ipopt_mvie.h"

using namespace stride;

namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
double logUniform(Rng& rng, double lo, double hi) { return std::exp(uniform(rng, std::log(lo), std::log(hi))); }
int uniformInt(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R;
}

using test::fromCcw;

// Random unit normals around a random interior point (bounded: the normals leave no angular gap >= pi - 0.05),
// many faces redundant.
HPolytope randomNormalsPolytope(Rng& rng) {
  const Vec2 c(uniform(rng, -10, 10), uniform(rng, -10, 10));
  const double scale = logUniform(rng, 0.1, 20);
  for (;;) {
    const int k = uniformInt(rng, 3, 30);
    std::vector<double> ang(k);
    for (auto& a : ang) a = uniform(rng, 0, 2 * M_PI);
    std::sort(ang.begin(), ang.end());
    double gap = ang.front() + 2 * M_PI - ang.back();
    for (int i = 1; i < k; ++i) gap = std::max(gap, ang[i] - ang[i - 1]);
    if (gap >= M_PI - 0.05) continue;
    HPolytope h;
    for (double a : ang) {
      const Vec2 n(std::cos(a), std::sin(a));
      h.addFace(n, n.dot(c) + scale * uniform(rng, 0.1, 2.0));
    }
    return h;
  }
}

// Convex hull of random points, squeezed by an aspect ratio down to 1e-3, rotated, scaled and moved.
HPolytope randomHullPolytope(Rng& rng) {
  for (;;) {
    const int n = uniformInt(rng, 3, 40);
    const double aspect = logUniform(rng, 1e-3, 1.0);
    const double scale = logUniform(rng, 0.05, 50);
    const Eigen::Matrix2d T = scale * rotation(uniform(rng, 0, 2 * M_PI)) * Eigen::Vector2d(1, aspect).asDiagonal();
    const Vec2 c(uniform(rng, -20, 20), uniform(rng, -20, 20));
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) pts.push_back(T * Vec2(uniform(rng, -1, 1), uniform(rng, -1, 1)) + c);
    auto hull = convexHull(pts);
    if (hull.size() < 3) continue;
    return fromCcw(hull);
  }
}

// Many faces: a polygon with 50-150 vertices on an ellipse, sometimes with duplicate and far redundant faces.
HPolytope randomManyFacesPolytope(Rng& rng) {
  const int n = uniformInt(rng, 50, 150);
  const double aspect = logUniform(rng, 0.02, 1.0);
  const double scale = logUniform(rng, 0.2, 20);
  const Eigen::Matrix2d T = scale * rotation(uniform(rng, 0, 2 * M_PI)) * Eigen::Vector2d(1, aspect).asDiagonal();
  const Vec2 c(uniform(rng, -20, 20), uniform(rng, -20, 20));
  std::vector<double> ang(n);
  for (auto& a : ang) a = uniform(rng, 0, 2 * M_PI);
  std::vector<Vec2> pts;
  for (double a : ang) pts.push_back(T * Vec2(std::cos(a), std::sin(a)) + c);
  HPolytope h = fromCcw(convexHull(pts));
  if (uniformInt(rng, 0, 1) == 1) {
    const int f = h.faces();
    for (int j = 0; j < f; j += 3) h.addFace(h.P.row(j).transpose(), h.b(j));  // duplicates
    for (int j = 0; j < 5; ++j) {                                              // far, redundant faces
      const Vec2 a(std::cos(j * 1.3), std::sin(j * 1.3));
      h.addFace(a, a.dot(c) + 10 * scale);
    }
  }
  return h;
}

// Smallest slack b_j - a_j.d - |C a_j| of an ellipse in a polytope (>= 0: inside).
double worstSlack(const HPolytope& h, const Ellipse& e) {
  double worst = std::numeric_limits<double>::infinity();
  for (int j = 0; j < h.faces(); ++j) {
    const Vec2 a = h.P.row(j).transpose();
    worst = std::min(worst, h.b(j) - a.dot(e.d) - (e.C * a).norm());
  }
  return worst;
}

double logDet(const Eigen::Matrix2d& C) { return std::log(C(0, 0) * C(1, 1) - C(0, 1) * C(1, 0)); }

Ellipse solveOurs(const HPolytope& h) {
  auto res = maximumVolumeInscribedEllipse(h);
  EXPECT_TRUE(res.has_value());
  if (!res) return Ellipse{};
  EXPECT_TRUE(res->converged);
  return res->ellipse;
}

}  // namespace

// The reference itself, on a case with a known answer (so a broken reference cannot make the comparison vacuous).
TEST(MvieReference, IpoptSolvesSquareAndTriangle) {
  const HPolytope square = boxPolytope(Box2{{1, 2}, {3, 4}});
  auto ref = reference::ipoptMvie(square);
  ASSERT_TRUE(ref.has_value());
  EXPECT_NEAR(ref->start_radius, 1.0, 1e-12);
  EXPECT_NEAR(ref->log_det, 0.0, 1e-9);
  EXPECT_LT((ref->d - Vec2(2, 3)).norm(), 1e-6);
  const std::vector<Vec2> tri = {{0, 0}, {4, 0}, {1, 3}};
  ref = reference::ipoptMvie(fromCcw(tri));
  ASSERT_TRUE(ref.has_value());
  EXPECT_NEAR(M_PI * std::exp(ref->log_det), M_PI / (3 * std::sqrt(3.0)) * 6.0, 1e-8);
  // An empty polytope has no ellipse.
  HPolytope empty = boxPolytope(Box2{{0, 0}, {1, 1}});
  empty.addFace(Vec2(1, 0), -1);
  EXPECT_FALSE(reference::ipoptMvie(empty).has_value());
}

TEST(MvieReference, RandomPolygonsAgreeWithIpopt) {
  Rng rng(20240611);
  struct Worst {
    double rel = 0, slack = std::numeric_limits<double>::infinity(), ref_slack = slack, center = 0, shape = 0;
    int ref_iterations = 0;
    double seconds_ref = 0;
    int count = 0;
  } worst[3];
  const char* names[3] = {"random normals", "hulls (aspect to 1e-3)", "many faces (50-150)"};
  const int counts[3] = {200, 200, 100};
  int failures = 0;
  double seconds_ours = 0, seconds_ref = 0;
  using Clock = std::chrono::steady_clock;
  for (int kind = 0; kind < 3; ++kind)
    for (int i = 0; i < counts[kind]; ++i) {
      const HPolytope h = kind == 0 ? randomNormalsPolytope(rng) : kind == 1 ? randomHullPolytope(rng)
                                                                            : randomManyFacesPolytope(rng);
      SCOPED_TRACE(testing::Message() << names[kind] << " #" << i << ", " << h.faces() << " faces");
      const auto t0 = Clock::now();
      auto ours = maximumVolumeInscribedEllipse(h);
      const auto t1 = Clock::now();
      auto ref = reference::ipoptMvie(h);
      seconds_ours += std::chrono::duration<double>(t1 - t0).count();
      seconds_ref += std::chrono::duration<double>(Clock::now() - t1).count();
      worst[kind].seconds_ref += std::chrono::duration<double>(Clock::now() - t1).count();
      ASSERT_TRUE(ref.has_value()) << "Ipopt failed";
      ASSERT_TRUE(ours.has_value());
      EXPECT_TRUE(ours->converged) << ours->newton_iterations << " Newton iterations, gap " << ours->gap
                                   << ", log det ours " << logDet(ours->ellipse.C) << " ref " << ref->log_det;
      const double ld_ours = logDet(ours->ellipse.C), ld_ref = ref->log_det;
      const double rel = std::abs(ld_ours - ld_ref) / std::max(1.0, std::abs(ld_ref));
      const double slack = worstSlack(h, ours->ellipse);
      const double ref_slack = worstSlack(h, Ellipse{ref->C, ref->d});
      EXPECT_GE(ref_slack, -1e-9) << "the reference violates a face";
      // The optimum is unique (strictly concave objective): the ellipses themselves agree too, loosely (their
      // distance is of the order of the square root of the objective error in flat directions).
      const double size = ref->C.norm();
      const double center = (ours->ellipse.d - ref->d).norm() / size;
      const double shape = (ours->ellipse.C - ref->C).norm() / size;
      EXPECT_LE(rel, 1e-6) << "log det ours " << ld_ours << " ref " << ld_ref;
      EXPECT_GE(slack, -1e-9);
      EXPECT_LE(center, 1e-3);
      EXPECT_LE(shape, 1e-3);
      EXPECT_TRUE(std::isfinite(ld_ours));
      if (rel > 1e-6 || slack < -1e-9) ++failures;
      Worst& w = worst[kind];
      w.rel = std::max(w.rel, rel);
      w.slack = std::min(w.slack, slack);
      w.ref_slack = std::min(w.ref_slack, ref_slack);
      w.ref_iterations = std::max(w.ref_iterations, ref->iterations);
      w.center = std::max(w.center, center);
      w.shape = std::max(w.shape, shape);
      ++w.count;
    }
  for (int kind = 0; kind < 3; ++kind)
    std::printf("[ MVIE vs Ipopt ] %-24s n=%d  max rel |dlogdet|=%.3g  min slack ours=%.3g ref=%.3g  "
                "max |dd|/|C|=%.3g  max |dC|/|C|=%.3g  max Ipopt iterations=%d (%.2f s)\n",
                names[kind], worst[kind].count, worst[kind].rel, worst[kind].slack, worst[kind].ref_slack,
                worst[kind].center, worst[kind].shape, worst[kind].ref_iterations, worst[kind].seconds_ref);
  std::printf("[ MVIE vs Ipopt ] time: ours %.3f s, Ipopt %.3f s\n", seconds_ours, seconds_ref);
  EXPECT_EQ(failures, 0);
}

// A square's MVIE is its inscribed disc.
TEST(MvieKnown, SquareIsInscribedDisc) {
  for (double s : {0.01, 1.0, 37.0}) {
    const HPolytope h = boxPolytope(Box2{{5 - s, -2 - s}, {5 + s, -2 + s}});
    const Ellipse e = solveOurs(h);
    EXPECT_LT((e.C - s * Eigen::Matrix2d::Identity()).norm() / s, 1e-7) << e.C;
    EXPECT_LT((e.d - Vec2(5, -2)).norm() / s, 1e-7);
    EXPECT_NEAR(logDet(e.C), 2 * std::log(s), 1e-8);
  }
}

// A rectangle's MVIE is the inscribed axis-aligned ellipse (also for a rotated rectangle).
TEST(MvieKnown, RectangleIsInscribedAxisAlignedEllipse) {
  for (double aspect : {1.0, 0.5, 0.1, 0.001}) {
    const double a = 3.0, b = 3.0 * aspect;
    const Ellipse e = solveOurs(boxPolytope(Box2{{1, 2}, {1 + a, 2 + b}}));
    const Eigen::Matrix2d expected = Eigen::Vector2d(a / 2, b / 2).asDiagonal();
    EXPECT_LT((e.C - expected).norm() / a, 1e-7) << "aspect " << aspect << "\n" << e.C;
    EXPECT_LT((e.d - Vec2(1 + a / 2, 2 + b / 2)).norm() / a, 1e-7);
    EXPECT_NEAR(logDet(e.C), std::log(a * b / 4), 1e-8);

    // Rotated by 0.7 rad about the origin.
    const Eigen::Matrix2d R = rotation(0.7);
    std::vector<Vec2> v = {{1, 2}, {1 + a, 2}, {1 + a, 2 + b}, {1, 2 + b}};
    for (auto& p : v) p = R * p;
    const Ellipse r = solveOurs(fromCcw(v));
    EXPECT_LT((r.C - R * expected * R.transpose()).norm() / a, 1e-7) << "aspect " << aspect << "\n" << r.C;
    EXPECT_LT((r.d - R * Vec2(1 + a / 2, 2 + b / 2)).norm() / a, 1e-7);
  }
}

// A triangle's MVIE (the affine image of an equilateral triangle's incircle) has area pi / (3 sqrt 3) times the
// triangle's and is centred at the centroid.
TEST(MvieKnown, TriangleAreaRatioAndCentroid) {
  Rng rng(7);
  for (int i = 0; i < 50; ++i) {
    std::vector<Vec2> v;
    for (int k = 0; k < 3; ++k) v.push_back(Vec2(uniform(rng, -5, 5), uniform(rng, -5, 5)));
    double area = 0.5 * cross(v[1] - v[0], v[2] - v[0]);
    if (std::abs(area) < 0.5) continue;
    if (area < 0) std::swap(v[1], v[2]), area = -area;
    const Ellipse e = solveOurs(fromCcw(v));
    EXPECT_NEAR(e.area() / area, M_PI / (3 * std::sqrt(3.0)), 1e-8) << i;
    const Vec2 centroid = (v[0] + v[1] + v[2]) / 3;
    EXPECT_LT((e.d - centroid).norm(), 1e-6) << i;
  }
}

// A regular n-gon's MVIE is its inscribed disc (by symmetry and uniqueness).
TEST(MvieKnown, RegularPolygonIsInscribedDisc) {
  for (int n = 5; n <= 12; ++n) {
    HPolytope h;
    for (int j = 0; j < n; ++j) {
      const Vec2 a(std::cos(2 * M_PI * j / n + 0.3), std::sin(2 * M_PI * j / n + 0.3));
      h.addFace(a, 2.0 + a.dot(Vec2(-1, 4)));
    }
    const Ellipse e = solveOurs(h);
    EXPECT_LT((e.C - 2.0 * Eigen::Matrix2d::Identity()).norm(), 1e-7) << n << "\n" << e.C;
    EXPECT_LT((e.d - Vec2(-1, 4)).norm(), 1e-7) << n;
  }
}

// MVIE(T P + t) = T MVIE(P) + t: log det shifts by log |det T|.
TEST(MvieKnown, AffineCovariance) {
  Rng rng(11);
  for (int i = 0; i < 30; ++i) {
    std::vector<Vec2> pts;
    for (int k = 0; k < 12; ++k) pts.push_back(Vec2(uniform(rng, -1, 1), uniform(rng, -1, 1)));
    const auto hull = convexHull(pts);
    Eigen::Matrix2d T;
    T << uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3), uniform(rng, -3, 3);
    if (std::abs(T.determinant()) < 0.3) continue;
    if (T.determinant() < 0) T.col(0) *= -1;  // keep the orientation CCW
    const Vec2 t(uniform(rng, -5, 5), uniform(rng, -5, 5));
    std::vector<Vec2> moved;
    for (const auto& p : hull) moved.push_back(T * p + t);
    const Ellipse e0 = solveOurs(fromCcw(hull)), e1 = solveOurs(fromCcw(moved));
    EXPECT_NEAR(logDet(e1.C), logDet(e0.C) + std::log(T.determinant()), 1e-8) << i;
    EXPECT_LT((e1.d - (T * e0.d + t)).norm(), 1e-5) << i;
  }
}

// The warm-start overload converges to the same ellipse, from a valid start and from an invalid one (fallback).
TEST(MvieKnown, WarmStartGivesSameAnswer) {
  Rng rng(3);
  for (int i = 0; i < 40; ++i) {
    const HPolytope h = i % 2 ? randomHullPolytope(rng) : randomNormalsPolytope(rng);
    auto cold = maximumVolumeInscribedEllipse(h);
    ASSERT_TRUE(cold.has_value());
    // A valid start: the cold answer shrunk by 1/2 towards its centre, then shifted a little inside.
    Ellipse start = cold->ellipse;
    start.C *= 0.5;
    auto warm = maximumVolumeInscribedEllipse(h, start);
    ASSERT_TRUE(warm.has_value());
    EXPECT_TRUE(warm->converged);
    EXPECT_NEAR(logDet(warm->ellipse.C), logDet(cold->ellipse.C),
                1e-8 * std::max(1.0, std::abs(logDet(cold->ellipse.C))));
    EXPECT_GE(worstSlack(h, warm->ellipse), -1e-9);
    // Warm start from the optimum itself (on the boundary: not strictly inside, so it must fall back or cope).
    auto again = maximumVolumeInscribedEllipse(h, cold->ellipse);
    ASSERT_TRUE(again.has_value());
    EXPECT_NEAR(logDet(again->ellipse.C), logDet(cold->ellipse.C),
                1e-8 * std::max(1.0, std::abs(logDet(cold->ellipse.C))));
    EXPECT_GE(worstSlack(h, again->ellipse), -1e-9);
    // An invalid start far outside: falls back to the Chebyshev disc.
    Ellipse outside;
    outside.C = 1e3 * Eigen::Matrix2d::Identity();
    outside.d = Vec2(1e4, 1e4);
    auto fallback = maximumVolumeInscribedEllipse(h, outside);
    ASSERT_TRUE(fallback.has_value());
    EXPECT_NEAR(logDet(fallback->ellipse.C), logDet(cold->ellipse.C),
                1e-8 * std::max(1.0, std::abs(logDet(cold->ellipse.C))));
  }
}

// The result is the centre of the last centering step, whatever the path to it: IRIS's options (first centering
// at t = 50, loose intermediate centres) give the ellipse of the t = 1 sequence with every centre found to
// round-off, on random polytopes from warm starts as IRIS gives them (an inner ellipse shrunk towards its centre),
// in fewer Newton iterations.
TEST(MvieKnown, IrisOptionsGiveTheEllipseOfTightCenteringFromTOne) {
  Rng rng(11);
  const MvieOptions fast = IrisOptions{}.mvie;
  MvieOptions tight = fast;
  tight.initial_t = 1;
  tight.centering = tight.final_centering;
  long iterations_fast = 0, iterations_tight = 0;
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    const HPolytope h = i % 3 == 0 ? randomHullPolytope(rng) : i % 3 == 1 ? randomNormalsPolytope(rng)
                                                                         : randomManyFacesPolytope(rng);
    auto cold = maximumVolumeInscribedEllipse(h);
    ASSERT_TRUE(cold.has_value());
    Ellipse start = cold->ellipse;
    start.C *= uniform(rng, 0.05, 0.9);
    auto a = maximumVolumeInscribedEllipse(h, start, fast);
    auto b = maximumVolumeInscribedEllipse(h, start, tight);
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(a->converged && b->converged);
    const double size = b->ellipse.C.norm();
    const double diff = ((a->ellipse.C - b->ellipse.C).norm() + (a->ellipse.d - b->ellipse.d).norm()) / size;
    EXPECT_LE(diff, 1e-6) << "polytope " << i << ", " << h.faces() << " faces";
    worst = std::max(worst, diff);
    iterations_fast += a->newton_iterations;
    iterations_tight += b->newton_iterations;
  }
  std::printf("[ MVIE ] IRIS options: %.1f Newton iterations per ellipse, tight centering from t = 1: %.1f; "
              "largest difference %.3g of |C|\n", iterations_fast / 300.0, iterations_tight / 300.0, worst);
  EXPECT_LT(iterations_fast, iterations_tight);
}

TEST(MvieKnown, EmptyOrUnboundedPolytopeHasNoEllipse) {
  HPolytope disjoint;  // x <= 0 and x >= 1
  disjoint.addFace(Vec2(1, 0), 0);
  disjoint.addFace(Vec2(-1, 0), -1);
  disjoint.addFace(Vec2(0, 1), 1);
  disjoint.addFace(Vec2(0, -1), 1);
  EXPECT_FALSE(maximumVolumeInscribedEllipse(disjoint).has_value());
  Ellipse start;
  start.C = 0.1 * Eigen::Matrix2d::Identity();
  EXPECT_FALSE(maximumVolumeInscribedEllipse(disjoint, start).has_value());

  HPolytope flat = disjoint;  // x <= 0 and x >= 0: no interior
  flat.b(1) = 0;
  EXPECT_FALSE(maximumVolumeInscribedEllipse(flat).has_value());

  HPolytope halfplane;  // unbounded
  halfplane.addFace(Vec2(1, 1), 2);
  EXPECT_FALSE(maximumVolumeInscribedEllipse(halfplane).has_value());
  HPolytope strip;  // unbounded along y
  strip.addFace(Vec2(1, 0), 1);
  strip.addFace(Vec2(-1, 0), 1);
  EXPECT_FALSE(maximumVolumeInscribedEllipse(strip).has_value());
}
