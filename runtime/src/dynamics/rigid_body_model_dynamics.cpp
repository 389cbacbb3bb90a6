// RigidBodyModel: the recursive spatial-vector algorithms (Featherstone 2008) on the current
// joint transforms ᵏX_{k−1} = [E 0; −E r× E] (E_, r_ filled by update_transforms).
//
// Spatial vectors are 6-vectors, angular part first: motion m = [ω; v_O], force f = [n_O; f].
// The joint motion subspace is S = e₂ = [0 0 1 0 0 0]ᵀ in every body frame J_k.
#include <stdexcept>
#include <string>

#include "furuta/runtime/dynamics/rigid_body_model.hpp"

#include <Eigen/Geometry>

namespace furuta {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Vector6d = RigidBodyModel::Vector6d;
using Matrix6d = RigidBodyModel::Matrix6d;

// X m, X = [E 0; −E r× E]: ω' = E ω, v' = E (v − r × ω).
Vector6d x_motion(const Matrix3d& E, const Vector3d& r, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = E * m.head<3>();
  out.tail<3>() = E * (m.tail<3>() - r.cross(m.head<3>()));
  return out;
}

// Xᵀ f (child coordinates → parent coordinates for a force): f = Eᵀ f', n = Eᵀ n' + r × f.
Vector6d xt_force(const Matrix3d& E, const Vector3d& r, const Vector6d& f) {
  Vector6d out;
  out.tail<3>() = E.transpose() * f.tail<3>();
  out.head<3>() = E.transpose() * f.head<3>() + r.cross(out.tail<3>());
  return out;
}

// v ×* f (force cross product, Featherstone eq. 2.32).
Vector6d cross_force(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

// v × (S q̇) (motion cross product, Featherstone eq. 2.31) with S = e₂: the velocity-product
// acceleration of a revolute joint about z.
Vector6d cross_joint(const Vector6d& v, double qd) {
  Vector6d out;
  out << v(1) * qd, -v(0) * qd, 0.0, v(4) * qd, -v(3) * qd, 0.0;
  return out;
}

// Xᵀ I X for a 6×6 inertia I given in child coordinates → parent coordinates.
Matrix6d xt_inertia_x(const Matrix3d& E, const Vector3d& r, const Matrix6d& I) {
  Matrix3d rx;
  rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  Matrix6d X;
  X << E, Matrix3d::Zero(), -E * rx, E;
  return X.transpose() * I * X;
}

// Base acceleration −a_g: gravity g along −z0 is modelled as the base accelerating up.
Vector6d base_acceleration(bool with_gravity, double g) {
  Vector6d a = Vector6d::Zero();
  if (with_gravity) a(5) = g;
  return a;
}

}  // namespace

// Recursive Newton–Euler, Featherstone table 5.1, for an unbranched chain (λ(k) = k − 1).
void RigidBodyModel::rnea(RigidBodyData& d, const double* qd, const double* qdd, bool with_gravity,
                          double* tau) const {
  const auto n = static_cast<std::size_t>(n_);
  const Vector6d a0 = base_acceleration(with_gravity, chain_.gravity);
  for (std::size_t k = 0; k < n; ++k) {
    const double w = qd ? qd[k] : 0.0;
    Vector6d& v = d.v[k];
    Vector6d& a = d.a[k];
    if (k == 0) {
      v.setZero();
      a = x_motion(d.E[k], d.r[k], a0);
    } else {
      v = x_motion(d.E[k], d.r[k], d.v[k - 1]);
      a = x_motion(d.E[k], d.r[k], d.a[k - 1]);
    }
    a += cross_joint(v, w);  // v_k × S q̇ with v_k before adding S q̇ (S × S = 0)
    v(2) += w;
    if (qdd) a(2) += qdd[k];
    const Matrix6d& I = inertia_[k];
    d.f[k] = I * a + cross_force(v, I * v);
  }
  for (std::size_t k = n; k-- > 0;) {
    tau[k] = d.f[k](2);
    if (k > 0) d.f[k - 1] += xt_force(d.E[k], d.r[k], d.f[k]);
  }
}

// Composite Rigid Body Algorithm, Featherstone table 6.2.
void RigidBodyModel::crba(RigidBodyData& d, MatRef H) const {
  const auto n = static_cast<std::size_t>(n_);
  for (std::size_t k = 0; k < n; ++k) d.IA[k] = inertia_[k];  // Iᶜ_k, composite inertia
  for (std::size_t k = n; k-- > 1;) d.IA[k - 1] += xt_inertia_x(d.E[k], d.r[k], d.IA[k]);
  for (std::size_t k = 0; k < n; ++k) {
    Vector6d F = d.IA[k].col(2);  // Iᶜ_k S
    const auto kk = static_cast<Eigen::Index>(k);
    H(kk, kk) = F(2);
    for (std::size_t j = k; j > 0; --j) {
      F = xt_force(d.E[j], d.r[j], F);  // into the frame of body j − 1
      const auto jj = static_cast<Eigen::Index>(j - 1);
      H(jj, kk) = H(kk, jj) = F(2);
    }
  }
}

// Articulated Body Algorithm, Featherstone table 7.1, joint forces tau (length n).
void RigidBodyModel::aba(RigidBodyData& d, const double* qd, const double* tau, double* qdd) const {
  const auto n = static_cast<std::size_t>(n_);
  // Pass 1: velocities, velocity-product accelerations c_k, bias forces pᴬ_k.
  for (std::size_t k = 0; k < n; ++k) {
    Vector6d& v = d.v[k];
    if (k == 0)
      v.setZero();
    else
      v = x_motion(d.E[k], d.r[k], d.v[k - 1]);
    d.c[k] = cross_joint(v, qd[k]);
    v(2) += qd[k];
    d.IA[k] = inertia_[k];
    d.pA[k] = cross_force(v, inertia_[k] * v);
  }
  // Pass 2: articulated inertias, inward.
  for (std::size_t k = n; k-- > 0;) {
    d.U[k] = d.IA[k].col(2);
    d.D[k] = d.U[k](2);
    if (!(d.D[k] > 0.0))
      throw std::runtime_error("RigidBodyModel::forward_dynamics_aba: articulated inertia of "
                               "joint " + std::to_string(k) + " is not positive");
    d.uA[k] = tau[k] - d.pA[k](2);
    if (k > 0) {
      const Matrix6d Ia = d.IA[k] - d.U[k] * d.U[k].transpose() / d.D[k];
      const Vector6d pa = d.pA[k] + Ia * d.c[k] + d.U[k] * (d.uA[k] / d.D[k]);
      d.IA[k - 1] += xt_inertia_x(d.E[k], d.r[k], Ia);
      d.pA[k - 1] += xt_force(d.E[k], d.r[k], pa);
    }
  }
  // Pass 3: accelerations, outward.
  const Vector6d a0 = base_acceleration(true, chain_.gravity);
  for (std::size_t k = 0; k < n; ++k) {
    Vector6d a = x_motion(d.E[k], d.r[k], k == 0 ? a0 : d.a[k - 1]) + d.c[k];
    qdd[k] = (d.uA[k] - d.U[k].dot(a)) / d.D[k];
    a(2) += qdd[k];
    d.a[k] = a;
  }
}

}  // namespace furuta
