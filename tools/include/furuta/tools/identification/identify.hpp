// Identification of the base inertial and friction parameters from measured runs, by
// weighted least squares on the inverse dynamics (the regressor of regressor.hpp reduced to
// its base columns, base_parameters.hpp).
//
// Per log (identification_log.hpp), with T its sample period:
//  1. The torque u(k) is held over [t_k, t_{k+1}) (zero-order hold). The plant sees, below
//     the sampling frequency, u filtered by the hold, sinc(ωT/2) e^{−iωT/2}: the torque at
//     t_k, where the differences below are centred, is
//       h(k) = (u(k−1) + u(k)) / 2              (cos(ωT/2) e^{−iωT/2}),
//       ū(k) = (14 h(k) − h(k−1) − h(k+1)) / 12  (× (1 + (ωT)²/12): the hold's sinc, to O(T⁴)),
//     ū = u at the first and last sample (dropped anyway). The sampled angles are smooth
//     (the hold's ripple repeats every sample and shifts every sample alike), so their
//     high-order differences converge.
//  2. The angles are low-pass filtered by a zero-phase Butterworth filter
//     (zero_phase_filter.hpp) at f_d = min(3 f_c, 0.25/T); q̇ and q̈ are their five-point
//     central differences (with `logged_rates`, q̇ is the filtered logged rate and q̈ its
//     difference). Y_base(q, q̇, q̈, σ) (σ_i = tanh(q̇_i / v_i)) is evaluated at every sample.
//  3. Every entry of Y_base, as a series, and ū are filtered by the same zero-phase filter at
//     the cut-off f_c (`cutoff`, or choose_cutoff on the angles): τ = Y_base θ is linear in θ,
//     so filtering both sides alike keeps it exact whatever the filter does to the signal,
//     and the torque and the regressor are delayed alike (not at all). The noise of q̈, blue
//     (its spectrum grows as f⁴ up to f_d), enters Y_base mostly linearly and is removed by
//     this second filter, which keeps the errors in the regressor (the bias of least
//     squares) small without cutting the signal's own harmonics off the angles.
//  4. 2 + end_drop_samples(f_d) + end_drop_samples(f_c) samples are dropped at each end.
// Then, at every kept sample, the filtered Y_base and τ = B ū are
// stacked over all logs (rows joint by joint) into A θ = b (m rows, nb columns).
//
// Excitation: the columns of √W A are scaled to unit norm (W the weights below, identity
// for the first check) and their singular values taken; when the smallest is below
// kMinRelativeSingularValue times the largest, the logs do not excite the base
// parameters with large components in its right singular vector: IdentificationError
// naming them and the logs.
//
// Fit: θ0 = argmin ‖A θ − b‖ (unweighted); per joint i, σ̂_i² = Σ_{rows of i} r² / (m_i −
// nb m_i / m) from its residuals r; weights W = diag(1/σ̂_i²) on the rows of joint i and the
// weighted fit θ1; the σ̂_i recomputed from θ1's residuals and the weighted fit θ repeated
// once. Each fit solves the column-scaled problem by column-pivoting Householder QR.
// Reported: θ, its covariance σ̂² (Aᵀ W A)⁻¹ with σ̂² = rᵀ W r / (m − nb), the standard
// deviation of each parameter and its relative value std/|θ_j|, the RMS of the residuals
// per joint (N·m) and the condition number of the column-scaled √W A (largest over smallest
// singular value).
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "furuta/modeler/base_parameters.hpp"
#include "furuta/modeler/regressor.hpp"
#include "furuta/tools/identification/identification_log.hpp"

namespace furuta {

/// Below this ratio of singular values of the scaled, weighted regressor a direction of the
/// base parameters counts as not excited.
inline constexpr double kMinRelativeSingularValue = 1e-4;
/// f_d = min(kDifferentiationFactor f_c, 0.25 / T).
inline constexpr double kDifferentiationFactor = 3.0;

struct IdentifyOptions {
  double cutoff = 0;          ///< Hz; 0 = from the data (choose_cutoff), per log
  bool logged_rates = false;  ///< use the logs' <joint>_dot columns for q̇
  /// Fewest kept samples (after the ends are dropped) per log: max(this, 5 nb / n).
  long min_samples = 50;
};

struct IdentifiedParameter {
  std::string name;         ///< the base parameter's combination, e.g. "Izz_theta1 + …"
  double value = 0;         ///< identified θ_j
  double std_dev = 0;       ///< its standard deviation
  double relative = 0;      ///< std_dev / |value|
  double spec_value = 0;    ///< the combination at the spec's parameter values
};

struct LogSummary {
  std::string path;
  double cutoff = 0;   ///< f_c, Hz: the filter of the regressor and the torque
  double differentiation_cutoff = 0;  ///< f_d, Hz: the filter of the angles
  long samples = 0;    ///< kept
  long dropped = 0;    ///< at each end
};

struct IdentificationResult {
  std::vector<IdentifiedParameter> parameters;  ///< in the order of BaseParameters::base
  Eigen::VectorXd theta;                        ///< the identified values
  Eigen::MatrixXd covariance;                   ///< nb × nb
  std::vector<std::string> joints;
  std::vector<double> residual_rms;             ///< per joint, N·m
  std::vector<double> sigma;                    ///< σ̂_i of the last weights
  double condition = 0;
  std::vector<LogSummary> logs;
};

/// Identifies the base parameters `b` of the regressor `r` of `spec` from the logs (already
/// read, with the rates when options.logged_rates). Throws IdentificationError for a log
/// too short after the ends are dropped, a cut-off outside (0, 0.5/T), or too little
/// excitation.
IdentificationResult identify(const ModelSpec& spec, const Regressor& r, const BaseParameters& b,
                              const std::vector<IdentificationLog>& logs,
                              const IdentifyOptions& options);

}  // namespace furuta
