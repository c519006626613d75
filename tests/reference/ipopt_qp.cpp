#include "tests/reference/ipopt_qp.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>

namespace stride::reference {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr Number kInf = 1e20;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19): no bound

class QpNlp : public Ipopt::TNLP {
 public:
  explicit QpNlp(const control::qp::DenseQpProblem& p) : p_(p) {}
  Eigen::VectorXd x, lambda;
  bool finished = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = p_.variables();
    m = p_.equalities() + p_.inequalities();
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = -kInf, x_u[i] = kInf;
    const int me = p_.equalities();
    for (Index j = 0; j < me; ++j) g_l[j] = g_u[j] = p_.b_eq(j);
    for (Index j = me; j < m; ++j) g_l[j] = -kInf, g_u[j] = p_.b_in(j - me);
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x0, bool, Number*, Number*, Index, bool, Number*) override {
    std::fill(x0, x0 + n, 0.0);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = p_.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) = p_.H * Eigen::Map<const Eigen::VectorXd>(x, n) + p_.g;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> X(x, n);
    const int me = p_.equalities();
    if (me > 0) Eigen::Map<Eigen::VectorXd>(g, me) = p_.A_eq * X;
    if (m > me) Eigen::Map<Eigen::VectorXd>(g + me, m - me) = p_.A_in * X;
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) override {
    const int me = p_.equalities();
    Index k = 0;
    for (Index r = 0; r < m; ++r)
      for (Index c = 0; c < n; ++c, ++k) {
        if (values == nullptr)
          iRow[k] = r, jCol[k] = c;
        else
          values[k] = r < me ? p_.A_eq(r, c) : p_.A_in(r - me, c);
      }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    Index k = 0;
    for (Index r = 0; r < n; ++r)
      for (Index c = 0; c <= r; ++c, ++k) {
        if (values == nullptr)
          iRow[k] = r, jCol[k] = c;
        else
          values[k] = obj_factor * p_.H(r, c);
      }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* xs, const Number*, const Number*, Index m,
                         const Number*, const Number* lam, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x = Eigen::Map<const Eigen::VectorXd>(xs, n);
    lambda = Eigen::Map<const Eigen::VectorXd>(lam, m);
    finished = true;
  }

 private:
  const control::qp::DenseQpProblem& p_;
};

Ipopt::IpoptApplication& app(double tol) {
  static Ipopt::SmartPtr<Ipopt::IpoptApplication> instance = [] {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
    auto opts = a->Options();
    opts->SetIntegerValue("print_level", 0);
    opts->SetStringValue("sb", "yes");
    opts->SetNumericValue("bound_relax_factor", 0.0);  // the reference must satisfy the constraints as stated
    opts->SetIntegerValue("max_iter", 500);
    opts->SetStringValue("jac_c_constant", "yes");
    opts->SetStringValue("jac_d_constant", "yes");
    opts->SetStringValue("hessian_constant", "yes");
    opts->SetStringValue("mu_strategy", "adaptive");
    a->Initialize();
    return a;
  }();
  instance->Options()->SetNumericValue("tol", tol);
  instance->Options()->SetNumericValue("acceptable_tol", std::max(tol, 1e-9));
  return *instance;
}

}  // namespace

std::optional<IpoptQp> ipoptQp(const control::qp::DenseQpProblem& p, double tol) {
  if (!p.consistentSizes() || p.variables() == 0) return std::nullopt;
  Ipopt::IpoptApplication& solver = app(tol);
  Ipopt::SmartPtr<QpNlp> nlp = new QpNlp(p);
  const Ipopt::ApplicationReturnStatus s = solver.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  if ((s != Ipopt::Solve_Succeeded && s != Ipopt::Solved_To_Acceptable_Level) || !nlp->finished)
    return std::nullopt;
  IpoptQp out;
  out.x = nlp->x;
  out.lambda_eq = nlp->lambda.head(p.equalities());
  out.lambda_in = nlp->lambda.tail(p.inequalities());
  out.objective = p.objective(out.x);
  out.status = static_cast<int>(s);
  out.iterations = Ipopt::IsValid(solver.Statistics()) ? solver.Statistics()->IterationCount() : -1;
  return out;
}

}  // namespace stride::reference
