#pragma once
// Random strictly convex QPs shaped like the Digit OSC-QP, with a known solution, for the tests (tests/test_qp.cpp)
// and `stride bench qp`. Not used by the controller.
//
// randomQp draws x*, an active set of `active` inequality rows and positive multipliers on them, and builds
//   H = B B^T / n + tikhonov I,   A_eq (n_eq rows, `redundant` of them linear combinations of the others, at
//   random positions),  b_eq = A_eq x*,  A_in x* = b_in on the active rows, slack U(0.1, 1) on the others,
//   g = -(H x* + A_eq^T lambda_eq + A_in^T lambda_in),
// so x* is the unique optimum (strict complementarity). drift() random-walks every datum by a relative `sigma`
// (a 400 Hz control loop: the optimum and the active set move a little), keeping the redundant rows redundant and
// consistent and H symmetric positive definite; x* is no longer the optimum after a drift.
#include <Eigen/Core>
#include <random>
#include <vector>

#include "control/qp/dense_qp_problem.h"

namespace stride::control::qp {

struct RandomQpSpec {
  int n = 110;          ///< variables
  int n_eq = 80;        ///< equality rows, redundant ones included
  int redundant = 3;    ///< equality rows that are linear combinations of two other rows
  int n_in = 90;        ///< inequality rows
  int active = 15;      ///< inequality rows active at x* (with multiplier in [0.5, 2])
  double tikhonov = 1e-2;  ///< added to the diagonal of H
};

struct RandomQp {
  DenseQpProblem problem;
  Eigen::VectorXd x_star;        ///< the optimum of the problem as drawn (before any drift)
  std::vector<int> active;       ///< inequality rows active at x_star
  // Generator state for drift().
  Eigen::MatrixXd B;             ///< H = B B^T / n + tikhonov I
  std::vector<int> redundant_rows;                  ///< equality rows that are combinations ...
  std::vector<std::pair<int, int>> combined_rows;   ///< ... of these two independent rows
  std::vector<std::pair<double, double>> weights;   ///< with these weights
  double tikhonov = 0;
};

/// A rows x cols matrix of independent standard normal entries, drawn column by column.
Eigen::MatrixXd gaussian(int rows, int cols, std::mt19937_64& rng);

/// A random feasible OSC-shaped QP with known optimum. spec.active + independent equality rows must be <= n.
RandomQp randomQp(const RandomQpSpec& spec, std::mt19937_64& rng);

/// Random-walks H, g, A_eq, b_eq, A_in, b_in by relative `sigma`, keeping redundant rows redundant and consistent.
void drift(RandomQp& qp, double sigma, std::mt19937_64& rng);

}  // namespace stride::control::qp
