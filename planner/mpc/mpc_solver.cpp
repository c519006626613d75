#include "planner/mpc/mpc_solver.h"

#include <stdexcept>

namespace stride {

const char* toString(SolverKind k) { return k == SolverKind::Fast ? "fast" : "ipopt"; }

SolverKind solverKindFromString(const std::string& s) {
  if (s == "fast") return SolverKind::Fast;
  if (s == "ipopt") return SolverKind::Ipopt;
  throw std::invalid_argument("solver must be fast or ipopt, got '" + s + "'");
}

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return "optimal";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::IterationLimit: return "iteration_limit";
    case SolveStatus::TimeLimit: return "time_limit";
    case SolveStatus::Failed: return "failed";
  }
  return "failed";
}

SolveResult solveMpc(const MpcProblem& problem, const Eigen::VectorXd& u0, SolverKind kind,
                     const SolveOptions& options) {
  return kind == SolverKind::Fast ? solveSqp(problem, u0, options) : solveIpopt(problem, u0, options);
}

}  // namespace stride
