// GeneratedModel<M>: a DynamicsModel over code from `furuta generate`, where M is the
// generated `<namespace>::Model` struct (double or float; float models are converted at the
// boundary). Holds a copy of M::Parameters (the spec's values unless given).
#pragma once

#include <array>

#include "furuta/runtime/model/model.hpp"

namespace furuta {

template <class M>
class GeneratedModel final : public DynamicsModel {
 public:
  using Scalar = typename M::Scalar;
  using Parameters = typename M::Parameters;
  static constexpr int nq = M::kNumJoints, nx = M::kNumStates, nu = M::kNumInputs;

  explicit GeneratedModel(const Parameters& p = Parameters{}) : p_(p) {}

  const Parameters& parameters() const { return p_; }
  Parameters& parameters() { return p_; }

  std::string name() const override { return M::name(); }
  int num_joints() const override { return nq; }
  int num_inputs() const override { return nu; }
  std::vector<std::string> joint_names() const override {
    std::vector<std::string> n;
    for (int k = 0; k < nq; ++k) n.emplace_back(M::joint_name(k));
    return n;
  }
  void dynamics(const double* x, const double* u, double* xdot) const override {
    std::array<Scalar, nx> xs, xd;
    std::array<Scalar, nu> us;
    copy(x, xs.data(), nx);
    copy(u, us.data(), nu);
    M::dynamics(xs.data(), us.data(), p_, xd.data());
    copy(xd.data(), xdot, nx);
  }
  void dynamics_jacobians(const double* x, const double* u, double* xdot, double* A,
                          double* B) const override {
    std::array<Scalar, nx> xs, xd;
    std::array<Scalar, nu> us;
    std::array<Scalar, nx * nx> as;
    std::array<Scalar, nx * nu> bs;
    copy(x, xs.data(), nx);
    copy(u, us.data(), nu);
    M::dynamics_jacobians(xs.data(), us.data(), p_, xd.data(), as.data(), bs.data());
    copy(xd.data(), xdot, nx);
    copy(as.data(), A, nx * nx);
    copy(bs.data(), B, nx * nu);
  }
  void mass_matrix(const double* q, double* H) const override {
    std::array<Scalar, nq> qs;
    std::array<Scalar, nq * nq> hs;
    copy(q, qs.data(), nq);
    M::mass_matrix(qs.data(), p_, hs.data());
    copy(hs.data(), H, nq * nq);
  }
  double kinetic_energy(const double* q, const double* qd) const override {
    std::array<Scalar, nq> qs, qds;
    copy(q, qs.data(), nq);
    copy(qd, qds.data(), nq);
    return M::kinetic_energy(qs.data(), qds.data(), p_);
  }
  double potential_energy(const double* q) const override {
    std::array<Scalar, nq> qs;
    copy(q, qs.data(), nq);
    return M::potential_energy(qs.data(), p_);
  }

 private:
  template <class A, class B>
  static void copy(const A* from, B* to, int n) {
    for (int i = 0; i < n; ++i) to[i] = static_cast<B>(from[i]);
  }
  Parameters p_;
};

}  // namespace furuta
