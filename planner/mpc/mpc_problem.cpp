#include "planner/mpc/mpc_problem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace stride {

double desiredHeading(const LipState& x0, const Vec2& w) {
  Vec2 d = w - outputOf(x0);
  double a = d.norm() > 1e-12 ? std::atan2(d.y(), d.x()) : x0(4);
  return x0(4) + std::remainder(a - x0(4), 2 * M_PI);
}

MpcProblem::MpcProblem(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params)
    : N_(params.N), n_(3 * params.N), first_(inst.first_foot), params_(params), theta0_(inst.x0(4)) {
  validate(params);
  const bool swept = params.moving_barriers == MovingBarriers::Swept;
  if ((params.dcm_safety || params.path_safety || (swept && !inst.swept.empty())) && !(lip.omega > 0 && lip.T > 0))
    throw std::invalid_argument("MPC instance: path and DCM safety and swept barriers need the LIP's omega and T "
                                "(use discretize())");
  if (inst.polytope.faces() == 0) throw std::invalid_argument("MPC instance: polytope H_i has no faces");
  for (const auto& m : inst.moving)
    if (static_cast<int>(m.size()) != N_ + 1)
      throw std::invalid_argument("MPC instance: a moving obstacle needs N + 1 predicted ellipses");
  for (const SweptObstacle& sw : inst.swept)
    if (sw.step < 0 || sw.step > N_) throw std::invalid_argument("MPC instance: a swept piece outside the horizon");
  if (inst.linearization.size() != 0 && inst.linearization.size() != n_)
    throw std::invalid_argument("MPC instance: the linearization point needs 3N inputs");
  // (3) condensed: x_{kappa+1} = A x_kappa + B u_kappa.
  xbar_.assign(N_ + 1, inst.x0);
  G_.assign(N_ + 1, Eigen::MatrixXd::Zero(5, n_));
  for (int k = 0; k < N_; ++k) {
    xbar_[k + 1] = lip.A * xbar_[k];
    G_[k + 1] = lip.A * G_[k];
    G_[k + 1].middleCols(3 * k, 3) += lip.B;
  }
  // (12)-(14): x_des in state order [wx, 0, wy, 0, theta_des]; S^T W S is diagonal in state order.
  LipState xdes;
  xdes << inst.waypoint.x(), 0, inst.waypoint.y(), 0, desiredHeading(inst.x0, inst.facing.value_or(inst.waypoint));
  if (params.desired_speed > 0) {  // x_des moving toward the waypoint (MpcParams::desired_speed)
    const Vec2 to_w = inst.waypoint - Vec2(inst.x0(0), inst.x0(2));
    const double d = to_w.norm();
    if (d > 1e-9) {
      const Vec2 v = to_w * (std::min(params.desired_speed, d / params.desired_speed_taper) / d);
      xdes(1) = v.x();
      xdes(3) = v.y();
    }
  }
  // The heading frame of step k: theta_0 + the turn toward theta_des that the u^theta bounds (5) allow by step k + 1.
  auto headingFrame = [&](int k) {
    const double turn = std::clamp(xdes(4) - theta0_, -(k + 1) * params.utheta_max, (k + 1) * params.utheta_max);
    return Eigen::Rotation2Dd(theta0_ + turn).toRotationMatrix();
  };
  auto stateWeights = [](const Eigen::Matrix<double, 5, 1>& w) {  // w is in S order [x, y, theta, xd, yd]
    Eigen::Matrix<double, 5, 1> s;
    s << w(0), w(3), w(1), w(4), w(2);
    return s;
  };
  Q_ = Eigen::MatrixXd::Zero(n_, n_);
  q_ = Eigen::VectorXd::Zero(n_);
  f0_ = 0;
  for (int k = 0; k <= N_; ++k) {
    Eigen::Matrix<double, 5, 1> w = stateWeights(k == N_ ? params.W1 : params.W2);  // (13) terminal, (14) running
    Eigen::Matrix<double, 5, 1> e = xbar_[k] - xdes;
    Q_ += 2 * G_[k].transpose() * w.asDiagonal() * G_[k];
    q_ += 2 * G_[k].transpose() * w.asDiagonal() * e;
    f0_ += e.dot(w.asDiagonal() * e);
  }
  // (14) u^T W3 u, the (u^x, u^y) block in the world frame or in the heading frame of step k.
  for (int k = 0; k < N_; ++k) {
    Eigen::Matrix3d W = params.W3.asDiagonal();
    if (params.input_weights_in_heading_frame) {
      const Eigen::Matrix2d R = headingFrame(k);
      W.topLeftCorner<2, 2>() = R * params.W3.head<2>().asDiagonal() * R.transpose();
    }
    Q_.block<3, 3>(3 * k, 3 * k) += 2 * W;
  }

  const HPolytope& H = inst.polytope;
  const int l = H.faces();
  const Eigen::Matrix<double, 2, 5> C = outputMatrix();
  const int D = params.dcm_safety ? 1 : 0;
  // The DCM xi = Cxi x, xi = (x + xd / omega, y + yd / omega).
  Cxi_ = C;
  if (lip.omega > 0) Cxi_(0, 1) = Cxi_(1, 3) = 1 / lip.omega;
  if (lip.omega > 0 && lip.T > 0) hull_ = stepHull(lip.omega, lip.T);
  const int hv = static_cast<int>(hull_.coefficients.size());
  int n_swept = 0;
  const bool capture = params.capture_lookahead > 0;  // the rows after the horizon (step N)
  for (const SweptObstacle& sw : inst.swept) n_swept += !swept ? 0 : sw.step < N_ ? hv + 1 : capture ? 2 : 0;
  // Path rows on step 0 only when the DCM rows hold the later steps: with x_k, xi_k, xi_{k+1} in H_i the step's
  // polygon is (it lies in their triangle), and only xi_0 is not placed by this program. A DCM outside H_i (after a
  // switch to MPC(i+1), a push or a re-plan) is brought back at the rate dcm_return_gamma, and until then the path
  // rows hold every step.
  const bool dcm_inside = !D || H.margin(dcmOf(inst.x0, lip.omega)) >= params.dcm_margin;
  const double dcm_rate = dcm_inside ? params.dcm_gamma : params.dcm_return_gamma;
  const int path_steps = params.path_safety ? (D && dcm_inside ? 1 : N_) : 0;
  const Eigen::VectorXd u_lin = inst.linearization.size() == n_ ? inst.linearization : nominalInputs();
  const int l0 = path_steps > 0 ? step0Polytope(inst, pathVertices(0), u_lin).faces() : 0;
  const int n_path = path_steps > 0 ? (hv - 1) * (l0 + (path_steps - 1) * l) : 0;
  lin_A_ = Eigen::MatrixXd::Zero(N_ * (2 + l) + N_ * D * l + n_path + n_swept, n_);
  lin_b_ = Eigen::VectorXd::Zero(lin_A_.rows());
  int r = 0;
  // The CBF rows of every face for the point y = Cy x of step k: (1 - rate) h_j(y_k) - h_j(y_{k+1}) <= 0 with
  // h_j(y) = b_j - margin - r_j^T y.
  auto addFaceCbfRows = [&](int k, const Eigen::Matrix<double, 2, 5>& Cy, double rate, double margin) {
    for (int j = 0; j < l; ++j) {
      Eigen::Matrix<double, 1, 5> rc = H.P.row(j) * Cy;
      double hk = H.b(j) - margin - rc * xbar_[k], hk1 = H.b(j) - margin - rc * xbar_[k + 1];
      lin_A_.row(r) = -(1 - rate) * rc * G_[k] + rc * G_[k + 1];
      lin_b_(r++) = (1 - rate) * hk - hk1;
    }
  };
  for (int k = 0; k < N_; ++k) {
    // (5) lb^theta <= u^theta <= ub^theta
    lin_A_(r, 3 * k + 2) = 1;
    lin_b_(r++) = -params.utheta_max;
    lin_A_(r, 3 * k + 2) = -1;
    lin_b_(r++) = -params.utheta_max;
    // (9) discrete-time CBF of each face: (1 - gamma) h_ij(x_k) - h_ij(x_{k+1}) <= 0, h_ij = b_j - r_j^T C x (7).
    addFaceCbfRows(k, C, params.gamma, 0.0);
    // DCM safety: (1 - dcm_gamma) h_ij(xi_k) - h_ij(xi_{k+1}) <= 0 (x(t) in conv{x_k, xi_k, xi_{k+1}}), with
    // h_ij shrunk by dcm_margin.
    if (D) addFaceCbfRows(k, Cxi_, dcm_rate, params.dcm_margin);
    // Path safety: every vertex of the step's path polygon inside H_i, h_ij(v) >= 0, so the whole continuous path
    // of the step is (its first vertex is x_k, given for k = 0 and the previous step's last for k > 0).
    if (k < path_steps) {
      const std::vector<Affine> v = pathVertices(k);
      const HPolytope& Hk = k == 0 ? step0Polytope(inst, v, u_lin) : H;
      for (size_t q = 1; q < v.size(); ++q)
        for (int j = 0; j < Hk.faces(); ++j) {  // r_j^T v - b_j <= 0
          lin_A_.row(r) = Hk.P.row(j) * v[q].E;
          lin_b_(r++) = Hk.P.row(j).dot(v[q].e) - Hk.b(j);
        }
    }
  }
  // Swept barriers: the step's triangle on the safe side of a line fixed at the linearization point.
  if (swept) {
    for (const SweptObstacle& sw : inst.swept)
      if (sw.step < N_ || capture) addSweptRows(sw, u_lin, &r);
  }
  for (int k = 0; k < N_; ++k) {
    // (5) delta_min <= |C x_{k+1} - C x_k| <= delta_max, squared so that it is smooth.
    Eigen::Vector2d d0 = C * (xbar_[k + 1] - xbar_[k]);
    Eigen::MatrixXd D = C * (G_[k + 1] - G_[k]);
    QuadRow up{2 * D.transpose() * D, 2 * D.transpose() * d0, d0.squaredNorm() - params.delta_max * params.delta_max};
    quad_.push_back(up);
    if (params.delta_min > 0) {
      QuadRow lo{-up.H, -up.g, params.delta_min * params.delta_min - d0.squaredNorm()};
      quad_.push_back(lo);
    }
    // (10) moving obstacles: (1 - gamma_nu) h^d_k(x_k) - h^d_{k+1}(x_{k+1}) <= 0 with h^d of (11).
    for (const auto& traj : inst.moving) {
      if (swept) break;
      QuadRow row{Eigen::MatrixXd::Zero(n_, n_), Eigen::VectorXd::Zero(n_), 0.0};
      addQuadForm(row, 1 - params.gamma_nu, k, traj[k].center, traj[k].P);
      row.c0 -= (1 - params.gamma_nu);
      addQuadForm(row, -1, k + 1, traj[k + 1].center, traj[k + 1].P);
      row.c0 += 1;
      quad_.push_back(row);
    }
  }
}

const HPolytope& MpcProblem::step0Polytope(const MpcInstance& inst, const std::vector<Affine>& v,
                                           const Eigen::VectorXd& u_lin) const {
  if (inst.previous_polytope.faces() == 0) return inst.polytope;
  auto fit = [&](const HPolytope& h) {
    double m = 1e300;
    for (const Affine& a : v) m = std::min(m, h.margin(a.at(u_lin)));
    return m;
  };
  return fit(inst.previous_polytope) > fit(inst.polytope) ? inst.previous_polytope : inst.polytope;
}

std::vector<MpcProblem::Affine> MpcProblem::pathVertices(int k) const {
  const Eigen::Matrix<double, 2, 5> C = outputMatrix();
  const Affine x{C * xbar_[k], C * G_[k]}, xi{Cxi_ * xbar_[k], Cxi_ * G_[k]};
  if (k == N_) return {x, xi};
  Affine p = x;  // the foot: C x_k + (u^x_k, u^y_k)
  p.E(0, 3 * k) += 1;
  p.E(1, 3 * k + 1) += 1;
  std::vector<Affine> v;
  for (const Eigen::Vector2d& c : hull_.coefficients) {  // p + alpha (x - p) + beta (xi - p)
    const double a = c(0), b = c(1);
    v.push_back({(1 - a - b) * p.e + a * x.e + b * xi.e, (1 - a - b) * p.E + a * x.E + b * xi.E});
  }
  return v;
}

void MpcProblem::addSweptRows(const SweptObstacle& sw, const Eigen::VectorXd& u_lin, int* r) {
  const int k = sw.step;
  const std::vector<Affine> v = pathVertices(k);
  std::vector<Vec2> at_lin;
  for (const Affine& a : v) at_lin.push_back(a.at(u_lin));
  const Vec2 n = separatingNormal(at_lin, sw, params_.swept_lookahead);
  swept_normals_.push_back(n);
  const double beta = sweptSupport(sw, n);
  for (const Affine& a : v) {  // h(v) = n.(e + E u) - beta >= 0
    lin_A_.row(*r) = -n.transpose() * a.E;
    lin_b_(*r) = beta - n.dot(a.e);
    ++*r;
  }
  if (k == N_) return;
  // The rate of (10) on the COM against the same line: (1 - gamma_nu) h(C x_k) - h(C x_{k+1}) <= 0 (the first and
  // the last vertex), so that the robot slows down as it approaches; the vertex rows alone let it close the gap
  // within one step.
  const Affine &x0 = v.front(), &x1 = v.back();
  const double g = params_.gamma_nu;
  lin_A_.row(*r) = (1 - g) * n.transpose() * x0.E - n.transpose() * x1.E;
  lin_b_(*r) = (1 - g) * (n.dot(x0.e) - beta) - (n.dot(x1.e) - beta);
  ++*r;
}

void MpcProblem::addQuadForm(QuadRow& row, double s, int k, const Vec2& p, const Eigen::Matrix2d& P) const {
  // s * (z - p)^T P (z - p) with z = C xbar_k + C G_k u
  const Eigen::Matrix<double, 2, 5> C = outputMatrix();
  Eigen::Vector2d e = C * xbar_[k] - p;
  Eigen::MatrixXd Z = C * G_[k];
  row.H += 2 * s * Z.transpose() * P * Z;
  row.g += 2 * s * Z.transpose() * P * e;
  row.c0 += s * e.dot(P * e);
}

double MpcProblem::cost(const Eigen::VectorXd& u) const { return 0.5 * u.dot(Q_ * u) + q_.dot(u) + f0_; }

Eigen::VectorXd MpcProblem::costGradient(const Eigen::VectorXd& u) const { return Q_ * u + q_; }

double MpcProblem::phiAt(const Eigen::VectorXd& u, int k) const {
  double phi = theta0_;
  for (int j = 0; j <= k; ++j) phi += u(3 * j + 2);
  return phi;
}

void MpcProblem::constraints(const Eigen::VectorXd& u, Eigen::VectorXd* c, Eigen::MatrixXd* J) const {
  const int m = numConstraints(), nl = static_cast<int>(lin_b_.size()), nq = static_cast<int>(quad_.size());
  if (c) c->resize(m);
  if (J) J->setZero(m, n_);
  if (c) c->head(nl) = lin_A_ * u + lin_b_;
  if (J) J->topRows(nl) = lin_A_;
  for (int i = 0; i < nq; ++i) {
    const QuadRow& q = quad_[i];
    Eigen::VectorXd Hu = q.H * u;
    if (c) (*c)(nl + i) = 0.5 * u.dot(Hu) + q.g.dot(u) + q.c0;
    if (J) J->row(nl + i) = (Hu + q.g).transpose();
  }
  // (5) lb <= R(theta_k + u^theta_k)^T [u^x, u^y] <= ub, rectangle by foot.
  int r = nl + nq;
  for (int k = 0; k < N_; ++k) {
    double phi = phiAt(u, k), cs = std::cos(phi), sn = std::sin(phi);
    double ux = u(3 * k), uy = u(3 * k + 1);
    double rx = cs * ux + sn * uy, ry = -sn * ux + cs * uy;
    bool left = footAt(k) == Foot::Left;
    double ylo = left ? params_.reach_y_inner : -params_.reach_y_outer;
    double yhi = left ? params_.reach_y_outer : -params_.reach_y_inner;
    if (c) {
      (*c)(r) = rx - params_.reach_x_max;
      (*c)(r + 1) = params_.reach_x_min - rx;
      (*c)(r + 2) = ry - yhi;
      (*c)(r + 3) = ylo - ry;
    }
    if (J) {
      // d rx = (cs, sn, ry), d ry = (-sn, cs, -rx) in (u^x, u^y, phi); phi depends on u^theta_0..u^theta_k.
      for (int s = 0; s < 2; ++s) {
        double sg = s == 0 ? 1 : -1;
        (*J)(r + s, 3 * k) = sg * cs;
        (*J)(r + s, 3 * k + 1) = sg * sn;
        (*J)(r + 2 + s, 3 * k) = -sg * sn;
        (*J)(r + 2 + s, 3 * k + 1) = sg * cs;
        for (int j = 0; j <= k; ++j) {
          (*J)(r + s, 3 * j + 2) = sg * ry;
          (*J)(r + 2 + s, 3 * j + 2) = -sg * rx;
        }
      }
    }
    r += 4;
  }
}

Eigen::MatrixXd MpcProblem::constraintHessian(const Eigen::VectorXd& u, const Eigen::VectorXd& lambda) const {
  Eigen::MatrixXd Hs = Eigen::MatrixXd::Zero(n_, n_);
  const int nl = static_cast<int>(lin_b_.size()), nq = static_cast<int>(quad_.size());
  for (int i = 0; i < nq; ++i)
    if (lambda(nl + i) != 0) Hs += lambda(nl + i) * quad_[i].H;
  int r = nl + nq;
  for (int k = 0; k < N_; ++k, r += 4) {
    double wx = lambda(r) - lambda(r + 1), wy = lambda(r + 2) - lambda(r + 3);  // weights of rx and ry
    if (wx == 0 && wy == 0) continue;
    double phi = phiAt(u, k), cs = std::cos(phi), sn = std::sin(phi);
    double ux = u(3 * k), uy = u(3 * k + 1);
    double rx = cs * ux + sn * uy, ry = -sn * ux + cs * uy;
    // local Hessians in (u^x, u^y, phi): rx: [0 0 -sn; 0 0 cs; -sn cs -rx], ry: [0 0 -cs; 0 0 -sn; -cs -sn -ry]
    Eigen::Matrix3d Hl;
    Hl << 0, 0, -wx * sn - wy * cs, 0, 0, wx * cs - wy * sn, -wx * sn - wy * cs, wx * cs - wy * sn,
        -wx * rx - wy * ry;
    Eigen::MatrixXd Jl = Eigen::MatrixXd::Zero(3, n_);
    Jl(0, 3 * k) = 1;
    Jl(1, 3 * k + 1) = 1;
    for (int j = 0; j <= k; ++j) Jl(2, 3 * j + 2) = 1;
    Hs += Jl.transpose() * Hl * Jl;
  }
  return Hs;
}

double MpcProblem::maxViolation(const Eigen::VectorXd& u) const {
  Eigen::VectorXd c;
  constraints(u, &c, nullptr);
  return std::max(0.0, c.size() ? c.maxCoeff() : 0.0);
}

std::vector<LipState> MpcProblem::states(const Eigen::VectorXd& u) const {
  std::vector<LipState> xs;
  for (int k = 1; k <= N_; ++k) xs.push_back(xbar_[k] + G_[k] * u);
  return xs;
}

Eigen::VectorXd MpcProblem::nominalInputs() const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n_);
  for (int k = 0; k < N_; ++k) {
    double y = (footAt(k) == Foot::Left ? 1 : -1) * 0.5 * (params_.reach_y_inner + params_.reach_y_outer);
    u(3 * k) = -std::sin(theta0_) * y;  // lateral offset in the heading frame, rotated to the world
    u(3 * k + 1) = std::cos(theta0_) * y;
  }
  return u;
}

}  // namespace stride
