// Controllability and observability of x(k+1) = A x + B u, y = C x (or ẋ = A x + B u: the
// tests are the same in continuous and discrete time; thesis §1.3 writes A = Φ, B = Γ, C = D).
//
//  - Kalman matrices: 𝒞 = [B AB … Aⁿ⁻¹B] (n×nm) and 𝒪 = [C; CA; …; CAⁿ⁻¹] (np×n); (A, B) is
//    controllable iff rank 𝒞 = n, (A, C) observable iff rank 𝒪 = n.
//  - Numerical rank from the singular values: rank = #{σᵢ > tol}, by default
//    tol = max(rows, cols) · ε · σ_max (ε = 2⁻⁵², as MATLAB's rank). Sampled systems have
//    badly scaled 𝒞 (Φ ≈ I for a short T), so prefer the PBH margins below.
//  - Popov–Belevitch–Hautus test, mode by mode: λ ∈ eig(A) is controllable iff
//    rank [λI − A, B] = n, observable iff rank [λI − A; C] = n. The margin
//        controllability:  σ_min([λI − A, B]) / ‖[A B]‖₂
//        observability:    σ_min([λI − A; C]) / ‖[A; C]‖₂
//    (σ_min the n-th singular value) is the relative size of the smallest perturbation of
//    (A, B) that makes λ uncontrollable with λ kept fixed (Paige 1981, "Properties of numerical
//    algorithms related to computing controllability", IEEE TAC 26(1):130–138; the distance to
//    uncontrollability is its minimum over all λ ∈ ℂ). A mode whose margin is ≤ the tolerance
//    is reported as not full rank; one just above it is controllable only nominally.
//  - The margin depends on units: rescaling a state (rad → mrad, s → ms in a rate) or an input
//    (N·m → mN·m) changes ‖[A B]‖ and σ_min differently. The scaled margin
//        max over positive diagonal D (n×n), S (m×m) of the margin of (D⁻¹AD, D⁻¹BS)
//    is the margin in the units that suit the mode best, the same for every choice of units
//    (a change of units is such a D, S). It is computed by a pattern search on log₂ D, log₂ S
//    from D = I, S = I down to steps of 2^(1/128), so two unit systems agree to about 1 %.
//    "Nearly uncontrollable" (large gains in any units) is judged on it.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <limits>
#include <vector>

#include "furuta/runtime/numerics/eigen_ref.hpp"

namespace furuta {

/// 𝒞 = [B AB … Aⁿ⁻¹B], n×(n·m), for A n×n, B n×m.
/// @throws std::invalid_argument if A is not square or B does not have n rows.
Eigen::MatrixXd controllability_matrix(const ConstMatrixRef& A, const ConstMatrixRef& B);

/// 𝒪 = [C; CA; …; CAⁿ⁻¹], (n·p)×n, for A n×n, C p×n.
/// @throws std::invalid_argument if A is not square or C does not have n columns.
Eigen::MatrixXd observability_matrix(const ConstMatrixRef& A, const ConstMatrixRef& C);

struct NumericalRank {
  int rank = 0;                     ///< #{σᵢ > tolerance}
  Eigen::VectorXd singular_values;  ///< σ₁ ≥ σ₂ ≥ … ≥ 0, min(rows, cols) of them
  double tolerance = 0.0;           ///< the threshold used
};

/// Numerical rank of M by JacobiSVD. A negative `tolerance` selects the default
/// max(rows, cols) · ε · σ_max.
/// @throws std::invalid_argument if an entry of M is not finite.
NumericalRank numerical_rank(const ConstMatrixRef& M, double tolerance = -1.0);

/// Below this scaled PBH margin a mode is reported as nearly uncontrollable (or unobservable):
/// a relative change of 1 % of [A B], in the units that suit the mode best, makes it
/// uncontrollable — less than a rig's parameters are known to. Measured: the thesis's single
/// pendulum 0.026 and the Quanser QUBE-Servo 2 0.030 (worst mode) are above; the thesis's
/// double 0.0012 (b2 = b3 = 0.1 N·m·s/rad) and triple 0.0016 are below.
inline constexpr double kNearlyUncontrollableMargin = 1e-2;

/// One eigenvalue of A with its PBH margin (see above).
struct PbhMode {
  std::complex<double> eigenvalue;  ///< λ (each eigenvalue as often as its multiplicity)
  double margin = 0.0;              ///< σ_min([λI − A, B]) / ‖[A B]‖₂ (or the dual)
  bool full_rank = false;           ///< margin > tolerance: controllable (resp. observable)
  /// The margin in the best units: max over diagonal state and input scalings (see above),
  /// ≥ margin; NaN unless computed (pbh_controllability_in_best_units).
  double scaled_margin = std::numeric_limits<double>::quiet_NaN();
};

/// A mode controllable (observable) only nominally: its scaled margin is below
/// kNearlyUncontrollableMargin, whatever the units of the states and inputs (false when the
/// scaled margin was not computed).
inline bool nearly_uncontrollable(const PbhMode& mode) {
  return mode.scaled_margin < kNearlyUncontrollableMargin;
}

/// Default PBH tolerance: exactly uncontrollable modes give margins of order ε·cond(λ)
/// (≈ 1e-16 … 1e-13 for the models here), so anything at or below 1e-10 counts as lost.
inline constexpr double kPbhTolerance = 1e-10;

/// PBH controllability test of every eigenvalue of A (n×n) with B (n×m).
/// @throws std::invalid_argument if A is not square, B does not have n rows, or an entry
///         is not finite.
std::vector<PbhMode> pbh_controllability(const ConstMatrixRef& A, const ConstMatrixRef& B,
                                         double tolerance = kPbhTolerance);

/// The same, with PbhMode::scaled_margin of every mode: a search over scalings per mode, about
/// 2,000 margin evaluations each (tens of ms for 6 states), for reports and warnings.
std::vector<PbhMode> pbh_controllability_in_best_units(const ConstMatrixRef& A, const ConstMatrixRef& B,
                                                       double tolerance = kPbhTolerance);

/// PBH observability test of every eigenvalue of A (n×n) with C (p×n).
/// @throws std::invalid_argument if A is not square, C does not have n columns, or an
///         entry is not finite.
std::vector<PbhMode> pbh_observability(const ConstMatrixRef& A, const ConstMatrixRef& C,
                                       double tolerance = kPbhTolerance);

}  // namespace furuta
