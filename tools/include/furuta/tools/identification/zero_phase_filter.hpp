// Zero-phase low-pass filtering and differentiation of sampled signals, for identification.
//
// Filter: a Butterworth low-pass of order 4 (two second-order sections, bilinear transform
// with the cut-off pre-warped, K = tan(π f_c T)), run forward and then backward over the
// signal (filtfilt): zero phase, magnitude |H(f)|² = 1 / (1 + (f/f_c)^8) of the analogue
// prototype (at the warped frequency). Before filtering, the signal is extended at each end
// by its odd reflection about the end value (x_{−k} = 2 x_0 − x_k, pad samples) and each
// section starts in its steady state for the first padded value, which keeps the end
// transients small; the pad is cut off afterwards. Samples within kEndDrop = 6 / (f_c T)
// of either end are still unreliable (the filter's impulse response lasts about 1/f_c)
// and the caller drops them.
//
// Derivatives: five-point central differences at sample k (step T),
//   ẋ_k = (−x_{k+2} + 8 x_{k+1} − 8 x_{k−1} + x_{k−2}) / 12T,
//   ẍ_k = (−x_{k+2} + 16 x_{k+1} − 30 x_k + 16 x_{k−1} − x_{k−2}) / 12T²,
// both O(T⁴) (a sine of frequency f: relative errors (ωT)⁴/30 and (ωT)⁴/90, ω = 2πf;
// the three-point forms have (ωT)²/6 and (ωT)²/12, 1.5e-5 at 2 Hz and 1 kHz); defined for
// 2 ≤ k ≤ N − 3.
//
// Cut-off from the data (choose_cutoff): per signal, the linear trend between its first
// and last sample is removed, a Hann window applied and the periodogram P(f) taken (FFT,
// zero-padded to a power of 2). The noise floor P0 is the median of P over [0.3, 0.5]/T
// (the upper part of the band, where a sampled mechanical signal has only noise); f_s is
// the highest frequency with P(f) ≥ 1000 P0 (at least 2 bins), and f_c = 1.5 f_s, the
// largest over the signals, clamped to [10/(N T), 0.2/T]. Noise-free signals have a tiny
// floor and get a
// high cut-off (little filtering); quantised, noisy ones a cut-off just above the band
// where the signal stands out of the noise.
#pragma once

#include <Eigen/Dense>

namespace furuta {

/// Order of the Butterworth filter.
inline constexpr int kButterworthOrder = 4;
/// Unreliable samples at each end, in units of 1 / (f_c T).
inline constexpr double kEndDrop = 6.0;

/// filtfilt of each column of x (N × m, N ≥ 2) with the cut-off f_c (Hz, 0 < f_c < 0.5/T)
/// at sample period T (s). Pad min(N − 1, ceil(kEndDrop / (f_c T))) samples at each end.
Eigen::MatrixXd zero_phase_lowpass(const Eigen::MatrixXd& x, double cutoff, double period);

/// Five-point central first and second differences of each column (N × m, N ≥ 5): rows
/// 2 … N − 3 of the result hold the derivatives, the two first and last rows are zero
/// (undefined).
Eigen::MatrixXd central_first_difference(const Eigen::MatrixXd& x, double period);
Eigen::MatrixXd central_second_difference(const Eigen::MatrixXd& x, double period);

/// The cut-off (Hz) chosen from the columns of x by the rule above.
double choose_cutoff(const Eigen::MatrixXd& x, double period);

/// The number of samples dropped at each end for a cut-off: ceil(kEndDrop / (f_c T)).
long end_drop_samples(double cutoff, double period);

}  // namespace furuta
