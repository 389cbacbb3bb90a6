// RigidBodyModel: construction from the DH table, forward kinematics, energies and the public
// wrappers. The recursive algorithms are in rigid_body_model_dynamics.cpp.
#include "furuta/runtime/dynamics/rigid_body_model.hpp"

#include "detail/checks.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>
#include <string>

namespace furuta {
namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;

Matrix4d rot_x(double t) {
  Matrix4d m = Matrix4d::Identity();
  const double c = std::cos(t), s = std::sin(t);
  m(1, 1) = c; m(1, 2) = -s;
  m(2, 1) = s; m(2, 2) = c;
  return m;
}

Matrix4d trans(double x, double y, double z) {
  Matrix4d m = Matrix4d::Identity();
  m(0, 3) = x; m(1, 3) = y; m(2, 3) = z;
  return m;
}

// A_i = Pre_i · Rz(θ_i) · Post_i.  Standard DH: Rz(θ) Tz(d) Tx(a) Rx(α) → Pre = 1,
// Post = Tz(d) Tx(a) Rx(α).  Modified DH: Rx(α) Tx(a) Rz(θ) Tz(d) = Rx(α) Tx(a) Tz(d) Rz(θ)
// (Rz and Tz commute) → Pre = Rx(α) Tx(a) Tz(d), Post = 1.
Matrix4d dh_pre(const ChainRow& r, bool modified) {
  return modified ? Matrix4d(rot_x(r.alpha) * trans(r.a, 0, 0) * trans(0, 0, r.d))
                  : Matrix4d(Matrix4d::Identity());
}

Matrix4d dh_post(const ChainRow& r, bool modified) {
  return modified ? Matrix4d(Matrix4d::Identity())
                  : Matrix4d(trans(0, 0, r.d) * trans(r.a, 0, 0) * rot_x(r.alpha));
}

// The DH matrix A_i(θ) written out, for forward kinematics (no temporaries).
Matrix4d dh_matrix(const ChainRow& r, double theta, bool modified) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(r.alpha), sa = std::sin(r.alpha);
  Matrix4d m;
  if (!modified) {
    m << ct, -st * ca, st * sa, r.a * ct,
         st, ct * ca, -ct * sa, r.a * st,
         0, sa, ca, r.d,
         0, 0, 0, 1;
  } else {
    m << ct, -st, 0, r.a,
         st * ca, ct * ca, -sa, -sa * r.d,
         st * sa, ct * sa, ca, ca * r.d,
         0, 0, 0, 1;
  }
  return m;
}

Matrix3d skew(const Vector3d& v) {
  Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

bool finite_row(const ChainRow& r) {
  bool ok = std::isfinite(r.a) && std::isfinite(r.d) && std::isfinite(r.alpha) &&
            std::isfinite(r.theta) && std::isfinite(r.friction) && std::isfinite(r.coulomb) &&
            std::isfinite(r.smoothing) && std::isfinite(r.offset) && std::isfinite(r.body.mass);
  for (double x : r.body.com) ok = ok && std::isfinite(x);
  for (double x : r.body.inertia) ok = ok && std::isfinite(x);
  return ok;
}

}  // namespace

RigidBodyModel::RigidBodyModel(const DhTable& chain) : chain_(chain) {
  n_ = chain_.num_joints();
  const int m = chain_.num_inputs();
  const auto n = static_cast<std::size_t>(n_);
  if (!std::isfinite(chain_.gravity)) throw std::invalid_argument("RigidBodyModel: gravity");
  B_ = Eigen::MatrixXd::Zero(n_, m);
  b_ = Eigen::VectorXd::Zero(n_);
  fc_ = Eigen::VectorXd::Zero(n_);
  vs_ = Eigen::VectorXd::Ones(n_);
  tau0_ = Eigen::VectorXd::Zero(n_);
  row_joint_.assign(chain_.rows.size(), -1);
  inertia_.assign(n, Matrix6d::Zero());

  // acc = transform of the current row frame relative to the current body frame J_k
  // (or to the base while no revolute row has been met).
  Matrix4d acc = Matrix4d::Identity();
  int k = -1, j = 0;
  for (std::size_t i = 0; i < chain_.rows.size(); ++i) {
    const ChainRow& row = chain_.rows[i];
    if (!finite_row(row) || row.body.mass < 0)
      throw std::invalid_argument("RigidBodyModel: row " + std::to_string(i) + " (" +
                                  row.name + ") has a negative mass or a non-finite number");
    if (row.revolute) {
      ++k;
      const Matrix4d C = acc * dh_pre(row, chain_.modified_dh);  // J_{k−1} → J_k before Rz
      Ct_.push_back(C.topLeftCorner<3, 3>().transpose());
      cp_.push_back(C.topRightCorner<3, 1>());
      joint_row_.push_back(static_cast<int>(i));
      acc = dh_post(row, chain_.modified_dh);  // frame i in J_k
      b_(k) = row.friction;
      if (row.coulomb != 0 && !(row.smoothing > 0))
        throw std::invalid_argument("RigidBodyModel: row " + std::to_string(i) + " (" + row.name +
                                    ") has Coulomb friction with a smoothing velocity <= 0");
      fc_(k) = row.coulomb;
      vs_(k) = row.smoothing;
      tau0_(k) = row.offset;
      if (row.actuated) B_(k, j++) = 1.0;
    } else {
      acc = acc * dh_matrix(row, row.theta, chain_.modified_dh);
    }
    row_joint_[i] = k;
    if (!row.has_body || k < 0) continue;
    // Body of row i, given in frame i = J_k · acc: spatial inertia about J_k's origin.
    const Matrix3d R = acc.topLeftCorner<3, 3>();
    const Vector3d c = R * Vector3d(row.body.com[0], row.body.com[1], row.body.com[2]) +
                       acc.topRightCorner<3, 1>();
    const Matrix3d Ic = R * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
                                row.body.inertia.data()) * R.transpose();
    const double mass = row.body.mass;
    const Matrix3d cx = skew(c);
    Matrix6d I;
    I << Ic + mass * cx * cx.transpose(), mass * cx, mass * cx.transpose(),
        mass * Matrix3d::Identity();
    inertia_[static_cast<std::size_t>(k)] += I;
  }
}

RigidBodyData::RigidBodyData(const RigidBodyModel& model) {
  const auto n = static_cast<std::size_t>(model.num_joints());
  const Eigen::Index nq = model.num_joints();
  E.assign(n, Matrix3d::Identity());
  r.assign(n, Vector3d::Zero());
  v.assign(n, Vector6d::Zero());
  a = f = c = pA = U = v;
  IA.assign(n, Matrix6d::Zero());
  D.assign(n, 0.0);
  uA.assign(n, 0.0);
  H = Eigen::MatrixXd::Zero(nq, nq);
  rhs = Q = qws = qdws = qddws = Eigen::VectorXd::Zero(nq);
  uws = Eigen::VectorXd::Zero(model.num_inputs());
  // The factorisation's storage, sized once: a factorisation of the identity (an LLT made by
  // its size constructor leaves its status m_info uninitialised, and assigning it reads it).
  llt.compute(Eigen::MatrixXd::Identity(nq, nq));
  kin.frames.assign(static_cast<std::size_t>(model.num_rows()) + 1, Eigen::Matrix4d::Identity());
  kin.joint_origins.setZero(3, nq);
  kin.joint_axes.setZero(3, nq);
  kin.coms.setZero(3, model.num_rows());
}

void RigidBodyModel::update_transforms(RigidBodyData& d, const ConstVecRef& q) const {
  for (std::size_t k = 0; k < static_cast<std::size_t>(n_); ++k) {
    const double t = q(static_cast<Eigen::Index>(k)) +
                     chain_.rows[static_cast<std::size_t>(joint_row_[k])].theta;
    const double c = std::cos(t), s = std::sin(t);
    // E = Rz(θ)ᵀ · R_Cᵀ: rotation taking J_{k−1} coordinates to J_k coordinates.
    const Matrix3d& Ct = Ct_[k];
    d.E[k].row(0) = c * Ct.row(0) + s * Ct.row(1);
    d.E[k].row(1) = -s * Ct.row(0) + c * Ct.row(1);
    d.E[k].row(2) = Ct.row(2);
    d.r[k] = cp_[k];
  }
}

void RigidBodyModel::forward_kinematics(const ConstVecRef& q, ChainKinematics& out) const {
  detail::require_size("RigidBodyModel::forward_kinematics", "q", q, n_);
  const std::size_t rows = chain_.rows.size();
  out.frames.resize(rows + 1);
  out.joint_origins.resize(3, n_);
  out.joint_axes.resize(3, n_);
  out.coms.resize(3, num_rows());
  Matrix4d T = Matrix4d::Identity();
  out.frames[0] = T;
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const ChainRow& row = chain_.rows[i];
    const double theta = row.revolute ? q(k) + row.theta : row.theta;
    if (row.revolute && !chain_.modified_dh) {  // axis z_{i−1}
      out.joint_origins.col(k) = T.topRightCorner<3, 1>();
      out.joint_axes.col(k) = T.block<3, 1>(0, 2);
    }
    T = T * dh_matrix(row, theta, chain_.modified_dh);
    out.frames[i + 1] = T;
    if (row.revolute && chain_.modified_dh) {  // axis z_i
      out.joint_origins.col(k) = T.topRightCorner<3, 1>();
      out.joint_axes.col(k) = T.block<3, 1>(0, 2);
    }
    if (row.revolute) ++k;
    out.coms.col(static_cast<Eigen::Index>(i)) =
        T.topLeftCorner<3, 3>() * Vector3d(row.body.com[0], row.body.com[1], row.body.com[2]) +
        T.topRightCorner<3, 1>();
  }
}

ChainKinematics RigidBodyModel::forward_kinematics(const Eigen::VectorXd& q) const {
  ChainKinematics out;
  forward_kinematics(q, out);
  return out;
}

void RigidBodyModel::mass_matrix(RigidBodyData& d, const ConstVecRef& q, MatRef H) const {
  detail::require_size("RigidBodyModel::mass_matrix", "q", q, n_);
  detail::require_size("RigidBodyModel::mass_matrix", "H", H, n_, n_);
  update_transforms(d, q);
  crba(d, H);
}

Eigen::MatrixXd RigidBodyModel::mass_matrix(const Eigen::VectorXd& q) const {
  RigidBodyData d(*this);
  Eigen::MatrixXd H(n_, n_);
  mass_matrix(d, q, H);
  return H;
}

void RigidBodyModel::inverse_dynamics(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd,
                                      const ConstVecRef& qdd, bool with_gravity, VecRef tau) const {
  detail::require_size("RigidBodyModel::inverse_dynamics", "q", q, n_);
  detail::require_size("RigidBodyModel::inverse_dynamics", "qd", qd, n_);
  detail::require_size("RigidBodyModel::inverse_dynamics", "qdd", qdd, n_);
  detail::require_size("RigidBodyModel::inverse_dynamics", "tau", tau, n_);
  update_transforms(d, q);
  rnea(d, qd.data(), qdd.data(), with_gravity, tau.data());
}

Eigen::VectorXd RigidBodyModel::inverse_dynamics(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd,
                                                 bool with_gravity) const {
  RigidBodyData d(*this);
  Eigen::VectorXd tau(n_);
  inverse_dynamics(d, q, qd, qdd, with_gravity, tau);
  return tau;
}

void RigidBodyModel::bias(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd,
                          VecRef h) const {
  detail::require_size("RigidBodyModel::bias", "q", q, n_);
  detail::require_size("RigidBodyModel::bias", "qd", qd, n_);
  detail::require_size("RigidBodyModel::bias", "h", h, n_);
  update_transforms(d, q);
  rnea(d, qd.data(), nullptr, false, h.data());
}

Eigen::VectorXd RigidBodyModel::bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  RigidBodyData d(*this);
  Eigen::VectorXd h(n_);
  bias(d, q, qd, h);
  return h;
}

void RigidBodyModel::gravity(RigidBodyData& d, const ConstVecRef& q, VecRef g) const {
  detail::require_size("RigidBodyModel::gravity", "q", q, n_);
  detail::require_size("RigidBodyModel::gravity", "g", g, n_);
  update_transforms(d, q);
  rnea(d, nullptr, nullptr, true, g.data());
}

Eigen::VectorXd RigidBodyModel::gravity(const Eigen::VectorXd& q) const {
  RigidBodyData d(*this);
  Eigen::VectorXd g(n_);
  gravity(d, q, g);
  return g;
}

void RigidBodyModel::generalized_forces(const ConstVecRef& qd, const ConstVecRef& u,
                                        VecRef Q) const {
  detail::require_size("RigidBodyModel::generalized_forces", "qd", qd, n_);
  detail::require_size("RigidBodyModel::generalized_forces", "u", u, B_.cols());
  detail::require_size("RigidBodyModel::generalized_forces", "Q", Q, n_);
  Q.noalias() = B_ * u;
  Q -= b_.cwiseProduct(qd);
  // Only the joints that have them: a model without changes none of its numbers (not even
  // the sign of a zero).
  for (int k = 0; k < n_; ++k) {
    if (fc_(k) != 0) Q(k) -= fc_(k) * std::tanh(qd(k) / vs_(k));
    if (tau0_(k) != 0) Q(k) += tau0_(k);
  }
}

void RigidBodyModel::forward_dynamics(RigidBodyData& d, const ConstVecRef& q, const ConstVecRef& qd,
                                      const ConstVecRef& u, VecRef qdd) const {
  detail::require_size("RigidBodyModel::forward_dynamics", "q", q, n_);
  detail::require_size("RigidBodyModel::forward_dynamics", "qdd", qdd, n_);
  generalized_forces(qd, u, d.Q);
  update_transforms(d, q);
  crba(d, d.H);
  rnea(d, qd.data(), nullptr, true, d.rhs.data());  // h + g
  d.llt.compute(d.H);
  if (d.llt.info() != Eigen::Success)
    throw std::runtime_error("RigidBodyModel::forward_dynamics: H(q) is not positive definite");
  qdd = d.Q - d.rhs;
  d.llt.solveInPlace(qdd);
}

Eigen::VectorXd RigidBodyModel::forward_dynamics(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& u) const {
  RigidBodyData d(*this);
  Eigen::VectorXd qdd(n_);
  forward_dynamics(d, q, qd, u, qdd);
  return qdd;
}

void RigidBodyModel::forward_dynamics_aba(RigidBodyData& d, const ConstVecRef& q,
                                          const ConstVecRef& qd, const ConstVecRef& u,
                                          VecRef qdd) const {
  detail::require_size("RigidBodyModel::forward_dynamics_aba", "q", q, n_);
  detail::require_size("RigidBodyModel::forward_dynamics_aba", "qdd", qdd, n_);
  generalized_forces(qd, u, d.Q);
  update_transforms(d, q);
  aba(d, qd.data(), d.Q.data(), qdd.data());
}

Eigen::VectorXd RigidBodyModel::forward_dynamics_aba(const Eigen::VectorXd& q,
                                                     const Eigen::VectorXd& qd,
                                                     const Eigen::VectorXd& u) const {
  RigidBodyData d(*this);
  Eigen::VectorXd qdd(n_);
  forward_dynamics_aba(d, q, qd, u, qdd);
  return qdd;
}

double RigidBodyModel::kinetic_energy(RigidBodyData& d, const ConstVecRef& q,
                                      const ConstVecRef& qd) const {
  detail::require_size("RigidBodyModel::kinetic_energy", "qd", qd, n_);
  forward_kinematics(q, d.kin);
  double T = 0.0;
  for (std::size_t i = 0; i < chain_.rows.size(); ++i) {
    const ChainRow& row = chain_.rows[i];
    const int k = row_joint_[i];
    if (!row.has_body || k < 0) continue;
    const Vector3d c = d.kin.coms.col(static_cast<Eigen::Index>(i));
    Vector3d w = Vector3d::Zero(), v = Vector3d::Zero();
    for (Eigen::Index j = 0; j <= k; ++j) {  // all joints up to this body's
      const Vector3d z = d.kin.joint_axes.col(j);
      w += z * qd(j);
      v += z.cross(c - d.kin.joint_origins.col(j)) * qd(j);
    }
    const Matrix3d R = d.kin.frames[i + 1].topLeftCorner<3, 3>();
    const Matrix3d Iw = R *
                        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
                            row.body.inertia.data()) *
                        R.transpose();
    T += 0.5 * (row.body.mass * v.squaredNorm() + w.dot(Iw * w));
  }
  return T;
}

double RigidBodyModel::potential_energy(RigidBodyData& d, const ConstVecRef& q) const {
  forward_kinematics(q, d.kin);
  double U = 0.0;
  for (std::size_t i = 0; i < chain_.rows.size(); ++i)
    if (chain_.rows[i].has_body)
      U += chain_.rows[i].body.mass * chain_.gravity * d.kin.coms(2, static_cast<Eigen::Index>(i));
  return U;
}

void RigidBodyModel::state_derivative(RigidBodyData& d, const double* x, const double* u,
                                      double* xdot) const {
  for (Eigen::Index k = 0; k < n_; ++k) {
    d.qws(k) = x[2 * k];
    d.qdws(k) = x[2 * k + 1];
  }
  const Eigen::Map<const Eigen::VectorXd> um(u, B_.cols());
  forward_dynamics(d, d.qws, d.qdws, um, d.qddws);
  for (Eigen::Index k = 0; k < n_; ++k) {
    xdot[2 * k] = d.qdws(k);
    xdot[2 * k + 1] = d.qddws(k);
  }
}

double RigidBodyModel::kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
  RigidBodyData d(*this);
  return kinetic_energy(d, q, qd);
}

double RigidBodyModel::potential_energy(const Eigen::VectorXd& q) const {
  RigidBodyData d(*this);
  return potential_energy(d, q);
}

}  // namespace furuta
