// Helpers shared by the physics tests: the shipped generated models as a type list, seeded
// random states, and the error measure every comparison uses.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "furuta/modeler/spec.hpp"
#include "furuta/modeler/symbolic_eval.hpp"
#include "furuta/modeler/symbolic_model.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"
#include "furuta_triple.hpp"

namespace furuta::physics_test {

constexpr double kPi = 3.14159265358979323846;

/// The shipped example spec of a generated model, e.g. examples/furuta_single.yaml.
inline std::string example_path(const std::string& model) {
  return std::string(FURUTA_SOURCE_DIR) + "/examples/" + model + ".yaml";
}

/// Relative error ‖a − b‖∞ / max(‖b‖∞, floor). The floor keeps the measure meaningful where the
/// reference is (nearly) zero, e.g. the gravity vector with every link upright: there only
/// rounding remains, and it is bounded relative to the size of the terms that cancelled
/// (≈ m g l ~ 0.1–1 N·m), not relative to their tiny sum.
inline double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  const double den = std::max(b.cwiseAbs().maxCoeff(), floor);
  return (a - b).cwiseAbs().maxCoeff() / den;
}
inline double rel_err(double a, double b, double floor) {
  return std::abs(a - b) / std::max(std::abs(b), floor);
}

/// Seeded random states: angles in [−π, π], velocities in [−5, 5] rad/s, torque in
/// [−5, 5] N·m (the actuator's saturation).
struct StateSampler {
  explicit StateSampler(unsigned seed) : rng(seed) {}
  Eigen::VectorXd uniform(int n, double lo, double hi) {
    std::uniform_real_distribution<double> d(lo, hi);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = d(rng);
    return v;
  }
  Eigen::VectorXd angles(int n) { return uniform(n, -kPi, kPi); }
  Eigen::VectorXd velocities(int n) { return uniform(n, -5.0, 5.0); }
  Eigen::VectorXd torques(int m) { return uniform(m, -5.0, 5.0); }
  std::mt19937 rng;
};

/// x = [q0, q̇0, q1, q̇1, …] from q and q̇, and back.
inline Eigen::VectorXd interleave(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Eigen::VectorXd x(2 * q.size());
  for (Eigen::Index k = 0; k < q.size(); ++k) x[2 * k] = q[k], x[2 * k + 1] = qd[k];
  return x;
}

/// Row-major n×m array → Eigen matrix.
inline Eigen::MatrixXd from_row_major(const double* a, int rows, int cols) {
  Eigen::MatrixXd M(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) M(i, j) = a[i * cols + j];
  return M;
}

/// Thin wrappers of a generated model (furuta_single::Model etc.) in Eigen types.
template <class M>
struct Gen {
  using P = typename M::Parameters;
  static constexpr int n = M::kNumJoints, nx = M::kNumStates, nu = M::kNumInputs;
  static Eigen::MatrixXd H(const Eigen::VectorXd& q, const P& p = {}) {
    double a[n * n];
    M::mass_matrix(q.data(), p, a);
    return from_row_major(a, n, n);
  }
  static Eigen::MatrixXd C(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const P& p = {}) {
    double a[n * n];
    M::coriolis_matrix(q.data(), qd.data(), p, a);
    return from_row_major(a, n, n);
  }
  static Eigen::VectorXd h(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const P& p = {}) {
    Eigen::VectorXd v(n);
    M::bias_forces(q.data(), qd.data(), p, v.data());
    return v;
  }
  static Eigen::VectorXd g(const Eigen::VectorXd& q, const P& p = {}) {
    Eigen::VectorXd v(n);
    M::gravity_forces(q.data(), p, v.data());
    return v;
  }
  static Eigen::VectorXd Q(const Eigen::VectorXd& qd, const Eigen::VectorXd& u, const P& p = {}) {
    Eigen::VectorXd v(n);
    M::generalized_forces(qd.data(), u.data(), p, v.data());
    return v;
  }
  static Eigen::VectorXd qdd(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& u, const P& p = {}) {
    Eigen::VectorXd v(n);
    M::forward_dynamics(q.data(), qd.data(), u.data(), p, v.data());
    return v;
  }
  static Eigen::VectorXd f(const Eigen::VectorXd& x, const Eigen::VectorXd& u, const P& p = {}) {
    Eigen::VectorXd v(nx);
    M::dynamics(x.data(), u.data(), p, v.data());
    return v;
  }
};

/// The shipped models, with the name of their example spec.
struct Single {
  using Model = furuta_single::Model;
  static constexpr const char* kName = "furuta_single";
};
struct Double {
  using Model = furuta_double::Model;
  static constexpr const char* kName = "furuta_double";
};
struct Triple {
  using Model = furuta_triple::Model;
  static constexpr const char* kName = "furuta_triple";
};
using ShippedModels = ::testing::Types<Single, Double, Triple>;

class ModelNames {
 public:
  template <class T>
  static std::string GetName(int) {
    return T::kName;
  }
};

/// The example spec derived symbolically, once per model and process (derivation of the
/// triple takes seconds). The evaluator refers to the model, so both live here.
struct Derived {
  std::unique_ptr<SymbolicModel> model;
  std::unique_ptr<SymbolicEvaluator> eval;
};
template <class T>
const Derived& derived() {
  static const Derived d = [] {
    Derived r;
    r.model = std::make_unique<SymbolicModel>(derive(load_spec(example_path(T::kName))));
    r.eval = std::make_unique<SymbolicEvaluator>(*r.model);
    return r;
  }();
  return d;
}

}  // namespace furuta::physics_test
