// The base parameters of a regressor: a minimal set of combinations of π that the dynamics
// determine (Gautier and Khalil's base inertial parameters).
//
// The columns of Y (regressor.hpp) are linearly dependent: some parameters never appear
// (zero columns), others only in fixed combinations. With S the independent columns and
// each dependent column written as Y_k = Σ_{j∈S} β_jk Y_j,
//   Y π = Σ_{j∈S} Y_j (π_j + Σ_k β_jk π_k) = Y_base π_base,
// so base parameter j is π_j + Σ_k β_jk π_k.
//
// Method (numerical, then exact):
//  1. Y is evaluated at the spec's geometry at N ≥ 2p random (q, q̇, q̈, σ) and stacked
//     (nN × p); the columns are scaled to unit norm and the numerical rank is that of a
//     rank-revealing QR (Eigen::ColPivHouseholderQR, threshold `rank_tolerance`).
//  2. S is chosen greedily in a fixed preference order — bodies from the base outwards, in
//     each body the inertia entries (Ixx, Ixy, Ixz, Iyy, Iyz, Izz), then the first moments,
//     then the mass; the friction parameters last — a column joining S when it raises the
//     rank of the columns already chosen. So distal masses and first moments are grouped
//     into proximal inertias, as in the classic regrouping. |S| must equal the rank.
//  3. β at the spec's geometry by least squares on the stacked columns of S.
//  4. Exact β: the geometry symbols (every parameter in the DH a and d entries, and g) are
//     varied. When the lengths are all symbols, β is homogeneous in them (lengths and g
//     scaled together, g = length/time²) and its degree is read off a scaling by 2; otherwise
//     (numbers in the table that do not scale) every monomial of degree ≤ 2 is a candidate.
//     A polynomial in those monomials is fitted to β at random geometries, its coefficients
//     reconstructed as rationals (continued fractions, denominators ≤ 10⁴, to 1e-10: a
//     spurious p/q is off by about 1/q²), and it is accepted only if it reproduces β, to
//     1e-10, at every sampled geometry, at geometries not used in the fit and at the spec's
//     own. β that pass are exact (GiNaC expressions of the geometry symbols); the others
//     (e.g. sin 15° of a twisted axis, which is no polynomial in the lengths) keep their
//     number at the spec's geometry (exact = false).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "furuta/modeler/regressor.hpp"

namespace furuta {

struct BaseParameterTerm {
  int column = 0;        ///< index into Regressor::parameters
  GiNaC::ex beta = 1;    ///< coefficient (exact, in the geometry symbols, or a float)
  double value = 1;      ///< beta at the spec's parameter values
  /// |beta| as text in a fixed order (Poly, poly.hpp), negative: beta a single negative
  /// term; sum: more than one term.
  std::string text = "1";
  bool negative = false, sum = false;
};

struct BaseParameter {
  int column = 0;                       ///< its independent column j of Y
  std::vector<BaseParameterTerm> terms; ///< (j, 1) first, then the dependent columns k
  bool exact = true;                    ///< every beta reconstructed and verified
  GiNaC::ex expression;                 ///< Σ beta π in the spec's parameter symbols, expanded
  std::string expression_text;          ///< the same as text, in a fixed order
  double value = 0;                     ///< at the spec's parameter values
};

struct BaseParameterOptions {
  int samples = 0;               ///< random states N; 0 = 2p + 10
  double rank_tolerance = 1e-9;  ///< relative to the largest pivot of the scaled matrix
  unsigned seed = 1;             ///< of the random states and geometries
};

struct BaseParameters {
  std::vector<BaseParameter> base;    ///< in the order of their columns
  std::vector<int> absent;            ///< columns identically zero: parameters never seen
  int rank = 0;                       ///< numerical rank of the stacked regressor
  int samples = 0;                    ///< N
  std::vector<std::string> geometry;  ///< names of the geometry symbols varied
  /// The readable combination of base parameter j, e.g. "mcx_theta2 + a1*m_theta2"
  /// (deterministic: the same bytes on every run).
  std::string combination(const Regressor& r, int base_index) const;
};

/// Finds the base parameters of r (the method above). Throws std::runtime_error if the
/// greedy choice does not reach the numerical rank (an ill-conditioned geometry).
BaseParameters find_base_parameters(const Regressor& r, const BaseParameterOptions& options = {});

/// Y_base = the columns S of Y, n × |S| (in the order of `base`).
Eigen::MatrixXd base_regressor(const Eigen::MatrixXd& Y, const BaseParameters& b);

/// Stacks Y at `samples` random states (angles in [−π, π], q̇, q̈ in [−3, 3], σ in (−1, 1)):
/// (n · samples) × p. Throws std::invalid_argument unless samples ≥ 1.
Eigen::MatrixXd stacked_regressor(const RegressorEvaluator& evaluator, int n, int samples,
                                  unsigned seed);

/// The best rational approximation with denominator ≤ max_denominator, if it is within
/// tolerance · max(1, |x|) of x.
bool rational_approximation(double x, long max_denominator, double tolerance, long& numerator,
                            long& denominator);

}  // namespace furuta
