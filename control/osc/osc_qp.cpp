#include "control/osc/osc_qp.h"

#include <Eigen/Cholesky>

namespace stride::control {

OscLayout layoutOf(const OscQpInput& in) {
  OscLayout L;
  L.nv = static_cast<int>(in.D.rows());
  L.nu = static_cast<int>(in.S_T.cols());
  for (const OscContact& c : in.contacts) L.nf += 3 * static_cast<int>(c.point_J.size());
  L.nh = static_cast<int>(in.J_h.rows());
  return L;
}

namespace {

// Hv, gv: the cost over vdot, 1/2 vdot^T Hv vdot + gv^T vdot: the tasks and the acceleration regularization.
void vdotCost(const OscQpInput& in, int nv, Eigen::MatrixXd& Hv, Eigen::VectorXd& gv) {
  Hv.setZero(nv, nv);
  gv.setZero(nv);
  for (const OscTask& t : in.tasks) {
    const Eigen::VectorXd r0 = t.drift - t.a_des;  // residual at vdot = 0
    Hv.noalias() += 2.0 * t.J.transpose() * t.weight.asDiagonal() * t.J;
    gv.noalias() += 2.0 * t.J.transpose() * (t.weight.asDiagonal() * r0);
  }
  Hv.diagonal().array() += 2.0 * in.weights.acceleration;
}

// The effort and regularization terms on u = [tau; f; lambda], whose block starts at column `u0` of H.
void effortCost(const OscQpInput& in, const OscLayout& L, int u0, Eigen::MatrixXd& H) {
  H.diagonal().segment(u0, L.nu).array() += 2.0 * in.weights.torque;
  H.diagonal().segment(u0 + L.nu, L.nf).array() += 2.0 * in.weights.force;
  H.diagonal().segment(u0 + L.nu + L.nf, L.nh).array() += 2.0 * in.weights.constraint_force;
}

// 4 pyramid faces and the normal-force bounds per contact point, then the torque limits; u = [tau; f; lambda]
// starts at column u0.
void addInequalities(const OscQpInput& in, const OscLayout& L, int u0, qp::DenseQpProblem& p) {
  int mi = 2 * L.nu;
  for (const OscContact& c : in.contacts) mi += 6 * static_cast<int>(c.point_J.size());
  p.A_in.setZero(mi, p.H.rows());  // reuses the storage of the previous tick's QP when the size repeats
  p.b_in.setZero(mi);
  int row = 0;
  int col = u0 + L.nu;
  for (const OscContact& c : in.contacts) {
    for (size_t k = 0; k < c.point_J.size(); ++k, col += 3) {
      // +-f_x +- f_y <= mu f_z (flat ground, world z up): the 4-edge pyramid inscribed in the friction cone, the
      // shape of MuJoCo's own pyramidal cone (edges along +-x, +-y), so with mu below the model's friction the QP
      // never asks for a force the simulation cannot deliver.
      for (double sx : {1.0, -1.0})
        for (double sy : {1.0, -1.0}) {
          p.A_in(row, col) = sx;
          p.A_in(row, col + 1) = sy;
          p.A_in(row, col + 2) = -c.mu;
          ++row;
        }
      p.A_in(row, col + 2) = -1;  // -f_z <= -f_min
      p.b_in(row++) = -c.min_normal;
      p.A_in(row, col + 2) = 1;  // f_z <= f_max
      p.b_in(row++) = c.max_normal;
    }
  }
  for (int a = 0; a < L.nu; ++a) {
    p.A_in(row, u0 + a) = 1;
    p.b_in(row++) = in.tau_max(a);
    p.A_in(row, u0 + a) = -1;
    p.b_in(row++) = in.tau_max(a);
  }
}

}  // namespace

qp::DenseQpProblem buildOscQp(const OscQpInput& in) {
  const OscLayout L = layoutOf(in);
  const int n = L.size();
  qp::DenseQpProblem p;
  p.H = Eigen::MatrixXd::Zero(n, n);
  p.g = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd Hv;
  Eigen::VectorXd gv;
  vdotCost(in, L.nv, Hv, gv);
  p.H.topLeftCorner(L.nv, L.nv) = Hv;
  p.g.head(L.nv) = gv;
  effortCost(in, L, L.tau(), p.H);

  // Equalities: the dynamics (16), the stance-foot rows, the loop and spring rows.
  const int ncr = 6 * static_cast<int>(in.contacts.size());
  const int me = L.nv + ncr + L.nh;
  p.A_eq = Eigen::MatrixXd::Zero(me, n);
  p.b_eq = Eigen::VectorXd::Zero(me);
  p.A_eq.block(0, 0, L.nv, L.nv) = in.D;
  p.A_eq.block(0, L.tau(), L.nv, L.nu) = -in.S_T;
  int col = L.force();
  int row = L.nv;
  for (const OscContact& c : in.contacts) {
    for (const Eigen::MatrixXd& Jp : c.point_J) {
      p.A_eq.block(0, col, L.nv, 3) = -Jp.transpose();
      col += 3;
    }
    p.A_eq.block(row, 0, 6, L.nv) = c.J6;
    p.b_eq.segment(row, 6) = c.a6;
    row += 6;
  }
  if (L.nh > 0) {
    p.A_eq.block(0, L.lambda(), L.nv, L.nh) = -in.J_h.transpose();
    p.A_eq.block(row, 0, L.nh, L.nv) = in.J_h;
    p.b_eq.segment(row, L.nh) = in.a_h;
  }
  p.b_eq.head(L.nv) = -in.c;
  addInequalities(in, L, L.tau(), p);
  return p;
}

Eigen::VectorXd ReducedOscQp::full(const Eigen::VectorXd& u) const {
  Eigen::VectorXd x(layout.size());
  x.head(layout.nv) = v0;
  x.head(layout.nv).noalias() += G * u;
  x.tail(u.size()) = u;
  return x;
}

bool buildReducedOscQp(const OscQpInput& in, ReducedOscQp& r) {
  const OscLayout L = layoutOf(in);
  r.layout = L;
  const int m = L.size() - L.nv;
  // (16): D vdot + c = B u with B = [S^T, J_p^T ..., J_h^T].
  Eigen::MatrixXd B(L.nv, m);
  B.leftCols(L.nu) = in.S_T;
  int col = L.nu;
  for (const OscContact& c : in.contacts)
    for (const Eigen::MatrixXd& Jp : c.point_J) {
      B.middleCols(col, 3) = Jp.transpose();
      col += 3;
    }
  if (L.nh > 0) B.rightCols(L.nh) = in.J_h.transpose();
  const Eigen::LLT<Eigen::MatrixXd> llt(in.D);
  if (llt.info() != Eigen::Success) return false;
  r.G = llt.solve(B);
  r.v0 = -llt.solve(in.c);

  // Cost: 1/2 (G u + v0)^T Hv (G u + v0) + gv^T (G u + v0) + the effort terms. Hv = U^T U (Cholesky; Hv is positive
  // definite through the acceleration term), so G^T Hv G = (U G)^T (U G): a symmetric rank update, half the work of
  // the two products.
  Eigen::MatrixXd Hv;
  Eigen::VectorXd gv;
  vdotCost(in, L.nv, Hv, gv);
  const Eigen::LLT<Eigen::MatrixXd> lv(Hv);
  if (lv.info() != Eigen::Success) return false;
  const Eigen::MatrixXd UG = lv.matrixU() * r.G;
  qp::DenseQpProblem& p = r.qp;
  p.H.setZero(m, m);
  p.H.selfadjointView<Eigen::Lower>().rankUpdate(UG.transpose());
  for (int j = 1; j < m; ++j) p.H.col(j).head(j) = p.H.row(j).head(j).transpose();  // exactly symmetric
  effortCost(in, L, 0, p.H);
  gv.noalias() += Hv * r.v0;
  p.g.noalias() = r.G.transpose() * gv;

  // Equalities: the stance-foot rows and the loop and spring rows, J (G u + v0) = a.
  const int me = 6 * static_cast<int>(in.contacts.size()) + L.nh;
  p.A_eq.resize(me, m);
  p.b_eq.resize(me);
  int row = 0;
  for (const OscContact& c : in.contacts) {
    p.A_eq.middleRows(row, 6).noalias() = c.J6 * r.G;
    p.b_eq.segment(row, 6) = c.a6;
    p.b_eq.segment(row, 6).noalias() -= c.J6 * r.v0;
    row += 6;
  }
  if (L.nh > 0) {
    p.A_eq.middleRows(row, L.nh).noalias() = in.J_h * r.G;
    p.b_eq.segment(row, L.nh) = in.a_h;
    p.b_eq.segment(row, L.nh).noalias() -= in.J_h * r.v0;
  }
  addInequalities(in, L, 0, p);
  return true;
}

}  // namespace stride::control
