#include "furuta/modeler/symbolic_model.hpp"

#include <stdexcept>

#include "kinematics.hpp"

namespace furuta {
namespace {

using GiNaC::ex;
using GiNaC::matrix;

// Linear Jacobian (3×n, world) of a point, and angular Jacobian (3×n, body frame).
struct BodyJacobians {
  matrix JL, JW;
};

BodyJacobians body_jacobians(const Kinematics& kin, const TrigBasis& basis, int body_row,
                             const Vec3& com, int n) {
  BodyJacobians J{matrix(3, n), matrix(3, n)};
  const matrix& Tb = kin.frames[body_row + 1];
  for (int k = 0; k < n; ++k) {
    if (kin.joint_row[k] > body_row) break;  // joints after the body do not move it
    for (unsigned i = 0; i < 3; ++i) J.JL(i, k) = basis.diff_q(com[i], k);
    const Vec3& z = kin.joint_axis[k];
    for (unsigned i = 0; i < 3; ++i) {
      ex v = 0;
      for (unsigned j = 0; j < 3; ++j) v += Tb(j, i) * z[j];  // R_bᵀ z
      J.JW(i, k) = basis.reduce(v);
    }
  }
  return J;
}

}  // namespace

ex SymbolicModel::christoffel(int i, int j, int k) const {
  return (dH[k](i, j) + dH[j](i, k) - dH[i](j, k)) / 2;
}

ex SymbolicModel::coriolis(int i, int j) const {
  ex c = 0;
  for (int k = 0; k < n; ++k) c += christoffel(i, j, k) * qd[k];
  return c.expand();
}

SymbolicModel derive(const ModelSpec& spec, const DeriveOptions& options) {
  SymbolicModel M(spec);
  const TrigBasis& B = M.basis;
  M.n = B.num_joints();
  if (M.n == 0) throw std::invalid_argument("derive: the chain has no revolute joint");
  const int n = M.n;
  for (int k = 0; k < n; ++k) M.qd.push_back(GiNaC::symbol("qd" + std::to_string(k)));
  const std::vector<int> jr = spec.joint_rows();
  for (int k : spec.actuated_joints()) {
    M.input_joint.push_back(k);
    M.u.push_back(GiNaC::symbol("u" + std::to_string(M.u.size())));
  }
  M.m = static_cast<int>(M.u.size());
  for (int k = 0; k < n; ++k) {
    const DhRow& row = spec.rows[jr[k]];
    M.friction.push_back(row.friction.value);
    M.coulomb.push_back(row.coulomb.value);
    M.smoothing.push_back(row.smoothing.value);
    M.offset.push_back(row.offset.value);
  }

  const Kinematics kin = forward_kinematics(spec, B);
  for (const matrix& F : kin.frames) M.frame_origins.push_back({F(0, 3), F(1, 3), F(2, 3)});

  // Mass matrix and potential energy, body by body.
  matrix H(n, n);
  ex U = 0;
  const ex gravity = spec.gravity.value;
  for (size_t r = 0; r < spec.rows.size(); ++r) {
    const auto& body = spec.rows[r].body;
    if (!body) continue;
    const int row = static_cast<int>(r);
    const Vec3 p = kin.point_in_world(row, {body->com[0].value, body->com[1].value,
                                            body->com[2].value}, B);
    M.body_rows.push_back(row);
    M.com_positions.push_back(p);
    const ex mass = body->mass.value;
    U += mass * gravity * p[2];
    const BodyJacobians J = body_jacobians(kin, B, row, p, n);
    matrix I(3, 3);
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) I(i, j) = body->inertia[i][j].value;
    H = H.add(J.JL.transpose().mul(J.JL).mul_scalar(mass))
            .add(J.JW.transpose().mul(I).mul(J.JW));
  }
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const ex e = B.reduce(H(i, j));
      H(i, j) = e;
      H(j, i) = e;
    }
  M.H = H;
  M.U = B.reduce(U);

  // ∂H/∂q_k (symmetric), then the Christoffel terms h_i = Σ_jk (∂H_ij/∂q_k − ½∂H_jk/∂q_i) q̇_j q̇_k.
  M.dH.assign(n, matrix(n, n));
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) {
        const ex d = B.diff_q(H(i, j), k);
        M.dH[k](i, j) = d;
        M.dH[k](j, i) = d;
      }
  for (int i = 0; i < n; ++i) {
    ex hi = 0;
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        hi += (M.dH[k](i, j) - M.dH[i](j, k) / 2) * M.qd[j] * M.qd[k];
    M.h.push_back(hi.expand());
    M.g.push_back(B.diff_q(M.U, i));
    ex Qi = -M.friction[i] * M.qd[i];
    if (!M.coulomb[i].is_zero()) Qi -= M.coulomb[i] * GiNaC::tanh(M.qd[i] / M.smoothing[i]);
    if (!M.offset[i].is_zero()) Qi += M.offset[i];
    for (int j = 0; j < M.m; ++j)
      if (M.input_joint[j] == i) Qi += M.u[j];
    M.Q.push_back(Qi);
  }
  ex T = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) T += H(i, j) * M.qd[i] * M.qd[j];
  M.T = (T / 2).expand();

  if (options.jacobians) {
    M.dh_dq.assign(n, std::vector<ex>(n));
    M.dh_dqd.assign(n, std::vector<ex>(n));
    M.dg_dq.assign(n, std::vector<ex>(n));
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) {
        M.dh_dq[i][k] = B.diff_q(M.h[i], k);
        M.dh_dqd[i][k] = M.h[i].diff(M.qd[k]).expand();
        M.dg_dq[i][k] = B.diff_q(M.g[i], k);
      }
  }
  return M;
}

}  // namespace furuta
