#include "control/osc/osc_qp.h"

namespace stride::control {

OscLayout layoutOf(const OscQpInput& in) {
  OscLayout L;
  L.nv = static_cast<int>(in.D.rows());
  L.nu = static_cast<int>(in.S_T.cols());
  for (const OscContact& c : in.contacts) L.nf += 3 * static_cast<int>(c.point_J.size());
  L.nh = static_cast<int>(in.J_h.rows());
  return L;
}

qp::DenseQpProblem buildOscQp(const OscQpInput& in) {
  const OscLayout L = layoutOf(in);
  const int n = L.size();
  qp::DenseQpProblem p;
  p.H = Eigen::MatrixXd::Zero(n, n);
  p.g = Eigen::VectorXd::Zero(n);

  // Cost: tasks on vdot, then the effort and regularization terms.
  auto Hv = p.H.topLeftCorner(L.nv, L.nv);
  auto gv = p.g.head(L.nv);
  for (const OscTask& t : in.tasks) {
    const Eigen::VectorXd r0 = t.drift - t.a_des;  // residual at vdot = 0
    Hv.noalias() += 2.0 * t.J.transpose() * t.weight.asDiagonal() * t.J;
    gv.noalias() += 2.0 * t.J.transpose() * (t.weight.asDiagonal() * r0);
  }
  Hv.diagonal().array() += 2.0 * in.weights.acceleration;
  p.H.block(L.tau(), L.tau(), L.nu, L.nu).diagonal().array() += 2.0 * in.weights.torque;
  p.H.block(L.force(), L.force(), L.nf, L.nf).diagonal().array() += 2.0 * in.weights.force;
  p.H.block(L.lambda(), L.lambda(), L.nh, L.nh).diagonal().array() += 2.0 * in.weights.constraint_force;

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

  // Inequalities: 4 pyramid faces and the normal-force bounds per contact point, then the torque limits.
  int mi = 2 * L.nu;
  for (const OscContact& c : in.contacts) mi += 6 * static_cast<int>(c.point_J.size());
  p.A_in = Eigen::MatrixXd::Zero(mi, n);
  p.b_in = Eigen::VectorXd::Zero(mi);
  row = 0;
  col = L.force();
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
    p.A_in(row, L.tau() + a) = 1;
    p.b_in(row++) = in.tau_max(a);
    p.A_in(row, L.tau() + a) = -1;
    p.b_in(row++) = in.tau_max(a);
  }
  return p;
}

}  // namespace stride::control
