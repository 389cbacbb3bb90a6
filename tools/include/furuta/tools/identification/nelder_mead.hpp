// A derivative-free minimiser: Nelder and Mead's simplex method with restarts, deterministic.
//
// Method (Nelder and Mead 1965, with the standard coefficients: reflection 1, expansion 2,
// contraction ½, shrink ½; inside and outside contraction as in Lagarias et al. 1998):
//  - the first simplex is x0 and x0 + s_i e_i (i = 1 … d), s = `step`;
//  - a run ends when the spread of the simplex's values max f − min f ≤ `f_tolerance` and
//    its largest edge from the best vertex ≤ `x_tolerance`, or when the evaluation budget
//    is spent;
//  - a restart builds a new simplex about the best point found so far, with the steps `step`
//    given random signs and random lengths in [½, 1] · step (a NoiseStream from `seed`), so
//    that a run stuck in a degenerate simplex or a local valley is started afresh.
// f may return +inf (or NaN, treated as +inf) for a point it refuses; the result is always
// the best finite value seen (x0's when none is better).
// Sizes: x0 and step have d ≥ 1 entries, every step entry > 0.
#pragma once

#include <Eigen/Dense>

#include <cstdint>
#include <functional>

namespace furuta {

struct NelderMeadOptions {
  int max_evaluations = 300;  ///< total over every run, x0's evaluation included
  int restarts = 3;           ///< runs after the first (each only while budget remains)
  double f_tolerance = 1e-6;
  double x_tolerance = 1e-6;
  std::uint64_t seed = 1;     ///< of the restarts' random simplexes
};

struct NelderMeadResult {
  Eigen::VectorXd x;     ///< best point
  double f = 0.0;        ///< f(x)
  double f0 = 0.0;       ///< f(x0)
  int evaluations = 0;   ///< calls of f
  int runs = 0;          ///< simplex runs started (1 + restarts used)
};

/// Minimises f from x0. @throws std::invalid_argument for empty x0, a step of another size
/// or a step entry ≤ 0, or max_evaluations < 1.
NelderMeadResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                             const Eigen::VectorXd& x0, const Eigen::VectorXd& step,
                             const NelderMeadOptions& options = {});

}  // namespace furuta
