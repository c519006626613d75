#include "tests/reference/ipopt_mvie.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace stride::reference {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kInf = 1e20;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19): no bound

// A strictly interior start, computed by brute force: the mean of all vertices (pairwise intersections of face
// lines satisfying every face), and the largest disc about it. Returns (centre x, centre y, radius), radius <= 0
// if there is no interior.
Eigen::Vector3d interiorDisc(const HPolytope& h) {
  const int m = h.faces();
  double bmax = 1;
  for (int j = 0; j < m; ++j) bmax = std::max(bmax, std::abs(h.b(j)));
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int j = 0; j < m; ++j)
    for (int k = j + 1; k < m; ++k) {
      Eigen::Matrix2d A;
      A << h.P(j, 0), h.P(j, 1), h.P(k, 0), h.P(k, 1);
      if (std::abs(A.determinant()) < 1e-12) continue;
      const Eigen::Vector2d x = A.inverse() * Eigen::Vector2d(h.b(j), h.b(k));
      bool inside = true;
      for (int f = 0; f < m && inside; ++f) inside = h.P.row(f).dot(x) <= h.b(f) + 1e-9 * bmax;
      if (inside) sum += x, ++count;
    }
  if (count == 0) return Eigen::Vector3d(0, 0, -1);
  const Eigen::Vector2d c = sum / count;
  double r = std::numeric_limits<double>::infinity();
  for (int j = 0; j < m; ++j) r = std::min(r, (h.b(j) - h.P.row(j).dot(c)) / h.P.row(j).norm());
  return Eigen::Vector3d(c.x(), c.y(), r > 1e-12 * bmax ? r : -1.0);
}

// x = (C11, C12, C22, d1, d2).   min -log det C   s.t.  |M_j c| + a_j.d <= b_j,  M_j = [a1 a2 0; 0 a1 a2].
class MvieNlp : public Ipopt::TNLP {
 public:
  MvieNlp(const HPolytope& h, const Eigen::Vector3d& ball) : h_(h), ball_(ball) {}
  Eigen::Matrix<double, 5, 1> solution = Eigen::Matrix<double, 5, 1>::Zero();
  bool finished = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = 5;
    m = h_.faces();
    nnz_jac_g = 5 * m;
    nnz_h_lag = 6;  // lower triangle of the (C11, C12, C22) block; d enters linearly
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = -kInf, x_u[i] = kInf;
    for (Index j = 0; j < m; ++j) g_l[j] = -kInf, g_u[j] = h_.b(j);
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    x[0] = 0.5 * ball_(2);
    x[1] = 0;
    x[2] = 0.5 * ball_(2);
    x[3] = ball_(0);
    x[4] = ball_(1);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    const double D = x[0] * x[2] - x[1] * x[1];
    if (!(x[0] > 0) || !(D > 0)) return false;  // outside the domain of log det (or the negative-definite branch)
    f = -std::log(D);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    const double D = x[0] * x[2] - x[1] * x[1];
    if (!(D > 0)) return false;
    g[0] = -x[2] / D;
    g[1] = 2 * x[1] / D;
    g[2] = -x[0] / D;
    g[3] = g[4] = 0;
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index j = 0; j < m; ++j) {
      const double a1 = h_.P(j, 0), a2 = h_.P(j, 1);
      g[j] = std::hypot(x[0] * a1 + x[1] * a2, x[1] * a1 + x[2] * a2) + a1 * x[3] + a2 * x[4];
    }
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) override {
    for (Index j = 0; j < m; ++j) {
      if (values == nullptr) {
        for (Index k = 0; k < 5; ++k) iRow[5 * j + k] = j, jCol[5 * j + k] = k;
        continue;
      }
      const double a1 = h_.P(j, 0), a2 = h_.P(j, 1);
      const double g1 = x[0] * a1 + x[1] * a2, g2 = x[1] * a1 + x[2] * a2;
      const double ng = std::hypot(g1, g2);
      if (!(ng > 0)) return false;
      const double u1 = g1 / ng, u2 = g2 / ng;
      // d|g|/dc = M^T g/|g|
      values[5 * j + 0] = a1 * u1;
      values[5 * j + 1] = a2 * u1 + a1 * u2;
      values[5 * j + 2] = a2 * u2;
      values[5 * j + 3] = a1;
      values[5 * j + 4] = a2;
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      Index k = 0;
      for (Index r = 0; r < 3; ++r)
        for (Index c = 0; c <= r; ++c, ++k) iRow[k] = r, jCol[k] = c;
      return true;
    }
    const double D = x[0] * x[2] - x[1] * x[1];
    if (!(D > 0)) return false;
    // Objective: -log D,  Hessian = dD dD^T / D^2 - ddD / D.
    const Eigen::Vector3d dD(x[2], -2 * x[1], x[0]);
    Eigen::Matrix3d ddD;
    ddD << 0, 0, 1, 0, -2, 0, 1, 0, 0;
    Eigen::Matrix3d H = obj_factor * (dD * dD.transpose() / (D * D) - ddD / D);
    // Constraint j: |M c|,  Hessian = M^T (I - u u^T) M / |M c|.
    for (Index j = 0; j < m; ++j) {
      if (lambda[j] == 0) continue;
      const double a1 = h_.P(j, 0), a2 = h_.P(j, 1);
      Eigen::Matrix<double, 2, 3> M;
      M << a1, a2, 0, 0, a1, a2;
      const Eigen::Vector2d g = M * Eigen::Vector3d(x[0], x[1], x[2]);
      const double ng = g.norm();
      if (!(ng > 0)) return false;
      const Eigen::Vector2d u = g / ng;
      H += lambda[j] * M.transpose() * (Eigen::Matrix2d::Identity() - u * u.transpose()) * M / ng;
    }
    Index k = 0;
    for (Index r = 0; r < 3; ++r)
      for (Index c = 0; c <= r; ++c, ++k) values[k] = H(r, c);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    for (int i = 0; i < 5; ++i) solution(i) = x[i];
    finished = true;
  }

 private:
  const HPolytope& h_;
  Eigen::Vector3d ball_;
};

// One application for all solves (creating and initializing one costs ~10 ms, far more than a solve); the
// tolerance is set per solve. Not thread-safe, like the tests that use it.
Ipopt::IpoptApplication& app(double tol) {
  static Ipopt::SmartPtr<Ipopt::IpoptApplication> instance = [] {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
    auto opts = a->Options();
    opts->SetIntegerValue("print_level", 0);
    opts->SetStringValue("sb", "yes");                 // no banner
    opts->SetNumericValue("bound_relax_factor", 0.0);  // the reference must satisfy the constraints as stated
    opts->SetIntegerValue("max_iter", 3000);
    opts->SetStringValue("hessian_approximation", "exact");
    opts->SetIntegerValue("mumps_mem_percent", 5);  // MUMPS's default 1000 % workspace dominates these tiny solves
    a->Initialize();
    return a;
  }();
  instance->Options()->SetNumericValue("tol", tol);
  instance->Options()->SetNumericValue("acceptable_tol", std::max(tol, 1e-9));
  return *instance;
}

bool acceptable(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
}

}  // namespace

std::optional<IpoptEllipse> ipoptMvie(const HPolytope& h, double tol) {
  if (h.faces() < 3) return std::nullopt;
  const Eigen::Vector3d ball = interiorDisc(h);
  if (!(ball(2) > 0)) return std::nullopt;
  Ipopt::IpoptApplication& solver = app(tol);
  Ipopt::SmartPtr<MvieNlp> nlp = new MvieNlp(h, ball);
  const Ipopt::ApplicationReturnStatus s = solver.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  if (!acceptable(s) || !nlp->finished) return std::nullopt;
  IpoptEllipse out;
  const auto& v = nlp->solution;
  out.C << v(0), v(1), v(1), v(2);
  out.d = Eigen::Vector2d(v(3), v(4));
  out.log_det = std::log(v(0) * v(2) - v(1) * v(1));
  out.start_radius = ball(2);
  out.status = static_cast<int>(s);
  out.iterations = Ipopt::IsValid(solver.Statistics()) ? solver.Statistics()->IterationCount() : -1;
  return out;
}

}  // namespace stride::reference
