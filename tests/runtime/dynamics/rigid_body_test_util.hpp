// Helpers shared by the rigid-body tests: chain builders and random chains.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>

#include "furuta/runtime/model/dh_table.hpp"

namespace furuta::test {

constexpr double kPi = 3.14159265358979323846;

inline ChainRow revolute_row(double a, double d, double alpha, double theta = 0.0) {
  ChainRow r;
  r.revolute = true;
  r.a = a;
  r.d = d;
  r.alpha = alpha;
  r.theta = theta;
  return r;
}

inline ChainRow fixed_row(double a, double d, double alpha, double theta) {
  ChainRow r = revolute_row(a, d, alpha, theta);
  r.revolute = false;
  return r;
}

inline void set_body(ChainRow& r, double m, Eigen::Vector3d com, const Eigen::Matrix3d& I) {
  r.has_body = true;
  r.body.mass = m;
  for (int i = 0; i < 3; ++i) r.body.com[static_cast<std::size_t>(i)] = com(i);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.body.inertia[static_cast<std::size_t>(3 * i + j)] = I(i, j);
}

// A physically valid inertia about the COM: R diag(I1, I2, I3) Rᵀ with the principal moments
// obeying the triangle inequality (from random positive second moments of the mass).
inline Eigen::Matrix3d random_inertia(std::mt19937& rng, double mass) {
  std::uniform_real_distribution<double> u(0.01, 0.1);
  const double sx = u(rng), sy = u(rng), sz = u(rng);  // ∫x² dm / m etc.
  const Eigen::Vector3d p(mass * (sy + sz), mass * (sx + sz), mass * (sx + sy));
  const Eigen::Quaterniond qr = Eigen::Quaterniond::UnitRandom();
  const Eigen::Matrix3d R = qr.toRotationMatrix();
  return R * p.asDiagonal() * R.transpose();
}

// A random chain of `joints` revolute rows (every one actuated when `all_actuated`, else only
// the first and some others), with fixed rows sprinkled in, some massless rows, random DH
// parameters and friction.
inline DhTable random_chain(std::mt19937& rng, int joints, bool modified,
                                 bool all_actuated = false) {
  std::uniform_real_distribution<double> len(-0.5, 0.5), ang(-kPi, kPi), mass(0.1, 2.0),
      coin(0.0, 1.0), fr(0.0, 0.3);
  DhTable c;
  c.name = "random";
  c.modified_dh = modified;
  c.gravity = 9.81;
  const auto rand_row = [&](bool revolute) {
    ChainRow r = revolute ? revolute_row(len(rng), len(rng), ang(rng), ang(rng))
                          : fixed_row(len(rng), len(rng), ang(rng), ang(rng));
    return r;
  };
  if (coin(rng) < 0.5) {  // a fixed row (with a body) before the first joint
    ChainRow r = rand_row(false);
    set_body(r, 1.0, Eigen::Vector3d(len(rng), len(rng), len(rng)), random_inertia(rng, 1.0));
    c.rows.push_back(r);
  }
  for (int k = 0; k < joints; ++k) {
    ChainRow r = rand_row(true);
    r.name = "j" + std::to_string(k);
    r.friction = fr(rng);
    r.actuated = all_actuated || k == 0 || coin(rng) < 0.3;
    // Every revolute row gets a body with inertia about all axes, so H is positive definite.
    const double m = mass(rng);
    set_body(r, m, Eigen::Vector3d(len(rng), len(rng), len(rng)), random_inertia(rng, m));
    c.rows.push_back(r);
    if (coin(rng) < 0.4) {  // a fixed row after it, with or without a body
      ChainRow f = rand_row(false);
      if (coin(rng) < 0.6) {
        const double mf = mass(rng);
        set_body(f, mf, Eigen::Vector3d(len(rng), len(rng), len(rng)), random_inertia(rng, mf));
      }
      c.rows.push_back(f);
    }
  }
  return c;
}

inline Eigen::VectorXd random_vector(std::mt19937& rng, Eigen::Index n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = u(rng);
  return v;
}

}  // namespace furuta::test
