// libFuzzer target: the dense QP solver (control/qp) on QPs built from arbitrary bytes. Never a crash or a hang (the
// iteration cap), always one of the documented statuses, and:
//  - "feasible" mode (first byte even): H = M M^T + delta I (delta >= 1e-3) and right-hand sides built from a point
//    x0 with nonnegative slacks, so the QP is strictly convex and feasible: the status must be Optimal (or
//    MaxIterations) and the KKT residuals small;
//  - "raw" mode (first byte odd): every entry from 8 raw bytes (NaN, inf, indefinite H, inconsistent rows allowed;
//    finite values folded into |v| < 1e6 by fmod, since data spanning 1e-300..1e300 has no meaningful accuracy
//    target): any status, but an Optimal answer must satisfy the KKT conditions.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "control/qp/active_set_qp.h"
#include "control/qp/qp_kkt.h"

namespace {

struct Bytes {
  const uint8_t* p;
  size_t n, i = 0;
  uint8_t byte() { return i < n ? p[i++] : 0; }
  double unit() { return (byte() * 256 + byte()) / 65535.0 * 2 - 1; }  // [-1, 1]
  double raw() {
    double v = 0;
    uint8_t b[8];
    for (uint8_t& c : b) c = byte();
    std::memcpy(&v, b, 8);
    return std::isfinite(v) ? std::fmod(v, 1e6) : v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace stride::control::qp;
  Bytes in{data, size};
  const bool feasible = (in.byte() & 1) == 0;
  const int n = 1 + in.byte() % 12, me = in.byte() % (n + 3), mi = in.byte() % 17;
  DenseQpProblem p;
  p.H.resize(n, n), p.g.resize(n), p.A_eq.resize(me, n), p.b_eq.resize(me), p.A_in.resize(mi, n), p.b_in.resize(mi);
  if (feasible) {
    const double scale = std::pow(10.0, in.byte() % 7 - 3);  // 1e-3 .. 1e3
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = in.unit();
    p.H = M * M.transpose() + (1e-3 + std::abs(in.unit())) * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd x0(n);
    for (int i = 0; i < n; ++i) p.g(i) = scale * in.unit(), x0(i) = in.unit();
    for (int r = 0; r < me; ++r)
      for (int j = 0; j < n; ++j) p.A_eq(r, j) = in.unit();
    if (me > 1 && (in.byte() & 1)) p.A_eq.row(me - 1) = p.A_eq.row(0) * 2.0;  // a redundant (consistent) row
    p.b_eq = p.A_eq * x0;
    for (int r = 0; r < mi; ++r)
      for (int j = 0; j < n; ++j) p.A_in(r, j) = in.unit();
    p.b_in = p.A_in * x0;
    for (int r = 0; r < mi; ++r) p.b_in(r) += std::abs(in.unit());  // slack >= 0: x0 is feasible
  } else {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) p.H(i, j) = in.raw();
    for (int i = 0; i < n; ++i) p.g(i) = in.raw();
    for (int r = 0; r < me; ++r) {
      for (int j = 0; j < n; ++j) p.A_eq(r, j) = in.raw();
      p.b_eq(r) = in.raw();
    }
    for (int r = 0; r < mi; ++r) {
      for (int j = 0; j < n; ++j) p.A_in(r, j) = in.raw();
      p.b_in(r) = in.raw();
    }
  }
  ActiveSetQpSolver solver;
  const QpSolution s = solver.solve(p);
  if (feasible && s.status != QpStatus::Optimal && s.status != QpStatus::MaxIterations) {
    // A rank-deficient equality block can make x0's feasibility invisible only through round-off; report the rest.
    std::fprintf(stderr, "feasible strictly convex QP (n %d, me %d, mi %d) reported %s\n", n, me, mi,
                 toString(s.status));
    std::abort();
  }
  if (s.status == QpStatus::Optimal) {
    double data_scale = 1;
    for (const Eigen::MatrixXd* m : {&p.H, &p.A_eq, &p.A_in})
      if (m->size()) data_scale = std::max(data_scale, m->cwiseAbs().maxCoeff());
    for (const Eigen::VectorXd* v : {&p.g, &p.b_eq, &p.b_in})
      if (v->size()) data_scale = std::max(data_scale, v->cwiseAbs().maxCoeff());
    const double x_scale = 1 + s.x.cwiseAbs().maxCoeff();
    const KktResiduals k = kktResiduals(p, s);
    const double lam = 1 + (s.lambda_in.size() ? s.lambda_in.cwiseAbs().maxCoeff() : 0) +
                       (s.lambda_eq.size() ? s.lambda_eq.cwiseAbs().maxCoeff() : 0);
    const double tol = 1e-6 * data_scale * x_scale * lam;
    if (!(k.max() <= tol)) {
      std::fprintf(stderr, "optimal but KKT residual %.3g > %.3g (stat %.3g eq %.3g in %.3g dual %.3g comp %.3g)\n",
                   k.max(), tol, k.stationarity, k.equality, k.inequality, k.dual, k.complementarity);
      std::abort();
    }
  }
  return 0;
}
