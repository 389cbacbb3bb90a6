// Zero-phase Butterworth filtering, central differences and the cut-off rule
// (zero_phase_filter.hpp).
#include "furuta/tools/identification/zero_phase_filter.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

namespace furuta {
namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;
};

// Second-order sections of the order-4 Butterworth low-pass: analogue poles at angles
// θ_k = π(2k + 1)/8 from the negative real axis, Q_k = 1 / (2 cos θ_k), bilinear transform
// with K = tan(π f_c T).
std::vector<Biquad> butterworth(double cutoff, double period) {
  const double K = std::tan(M_PI * cutoff * period);
  std::vector<Biquad> s;
  for (int k = 0; k < kButterworthOrder / 2; ++k) {
    const double theta = M_PI * (2 * k + 1) / (2.0 * kButterworthOrder);
    const double Q = 1.0 / (2.0 * std::cos(theta));
    const double norm = 1.0 + K / Q + K * K;
    Biquad b;
    b.b0 = K * K / norm;
    b.b1 = 2 * b.b0;
    b.b2 = b.b0;
    b.a1 = 2 * (K * K - 1) / norm;
    b.a2 = (1 - K / Q + K * K) / norm;
    s.push_back(b);
  }
  return s;
}

// One pass of the cascade (direct form II transposed), each section started in its steady
// state for x[0] (DC gain 1: z2 = (b2 − a2) x0, z1 = (b1 − a1) x0 + z2).
void run(const std::vector<Biquad>& sections, std::vector<double>& x) {
  for (const Biquad& b : sections) {
    const double x0 = x.front();
    double z2 = (b.b2 - b.a2) * x0;
    double z1 = (b.b1 - b.a1) * x0 + z2;
    for (double& v : x) {
      const double in = v;
      const double out = b.b0 * in + z1;
      z1 = b.b1 * in - b.a1 * out + z2;
      z2 = b.b2 * in - b.a2 * out;
      v = out;
    }
  }
}

void fft(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2 * M_PI / static_cast<double>(len);
    const std::complex<double> wl(std::cos(ang), std::sin(ang));
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> w(1);
      for (size_t j = 0; j < len / 2; ++j) {
        const std::complex<double> u = a[i + j], v = a[i + j + len / 2] * w;
        a[i + j] = u + v;
        a[i + j + len / 2] = u - v;
        w *= wl;
      }
    }
  }
}

}  // namespace

long end_drop_samples(double cutoff, double period) {
  return static_cast<long>(std::ceil(kEndDrop / (cutoff * period)));
}

Eigen::MatrixXd zero_phase_lowpass(const Eigen::MatrixXd& x, double cutoff, double period) {
  const long N = x.rows();
  if (N < 2) throw std::invalid_argument("zero_phase_lowpass: need at least 2 samples");
  if (!(cutoff > 0 && cutoff * period < 0.5))
    throw std::invalid_argument("zero_phase_lowpass: the cut-off must be in (0, 0.5/T)");
  const std::vector<Biquad> sections = butterworth(cutoff, period);
  const long pad = std::min(N - 1, end_drop_samples(cutoff, period));
  Eigen::MatrixXd y(N, x.cols());
  std::vector<double> s(static_cast<size_t>(N + 2 * pad));
  for (long c = 0; c < x.cols(); ++c) {
    for (long k = 0; k < pad; ++k) {
      s[k] = 2 * x(0, c) - x(pad - k, c);
      s[pad + N + k] = 2 * x(N - 1, c) - x(N - 2 - k, c);
    }
    for (long k = 0; k < N; ++k) s[pad + k] = x(k, c);
    run(sections, s);
    std::reverse(s.begin(), s.end());
    run(sections, s);
    std::reverse(s.begin(), s.end());
    for (long k = 0; k < N; ++k) y(k, c) = s[pad + k];
  }
  return y;
}

Eigen::MatrixXd central_first_difference(const Eigen::MatrixXd& x, double period) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  for (long k = 2; k + 2 < x.rows(); ++k)
    d.row(k) = (-x.row(k + 2) + 8 * x.row(k + 1) - 8 * x.row(k - 1) + x.row(k - 2)) / (12 * period);
  return d;
}

Eigen::MatrixXd central_second_difference(const Eigen::MatrixXd& x, double period) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  for (long k = 2; k + 2 < x.rows(); ++k)
    d.row(k) = (-x.row(k + 2) + 16 * x.row(k + 1) - 30 * x.row(k) + 16 * x.row(k - 1) - x.row(k - 2)) /
               (12 * period * period);
  return d;
}

double choose_cutoff(const Eigen::MatrixXd& x, double period) {
  const long N = x.rows();
  if (N < 8) throw std::invalid_argument("choose_cutoff: need at least 8 samples");
  size_t M = 1;
  while (M < static_cast<size_t>(N)) M <<= 1;
  const double df = 1.0 / (static_cast<double>(M) * period);
  const double lo = 10.0 / (static_cast<double>(N) * period), hi = 0.2 / period;
  double best = lo;
  for (long c = 0; c < x.cols(); ++c) {
    std::vector<std::complex<double>> a(M, 0.0);
    for (long k = 0; k < N; ++k) {
      const double trend = x(0, c) + (x(N - 1, c) - x(0, c)) * static_cast<double>(k) / static_cast<double>(N - 1);
      const double w = 0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(k) / static_cast<double>(N - 1));
      a[k] = w * (x(k, c) - trend);
    }
    fft(a);
    std::vector<double> P(M / 2 + 1);
    for (size_t i = 0; i <= M / 2; ++i) P[i] = std::norm(a[i]);
    std::vector<double> upper;
    for (size_t i = 0; i <= M / 2; ++i) {
      const double f = static_cast<double>(i) * df;
      if (f >= 0.3 / period && f <= 0.5 / period) upper.push_back(P[i]);
    }
    std::nth_element(upper.begin(), upper.begin() + upper.size() / 2, upper.end());
    const double floor = upper[upper.size() / 2];
    double fs = 0;
    for (size_t i = 1; i < M / 2; ++i)
      if (P[i] >= 1000 * floor && P[i + 1] >= 1000 * floor) fs = static_cast<double>(i + 1) * df;
    best = std::max(best, 1.5 * fs);
  }
  return std::min(hi, std::max(lo, best));
}

}  // namespace furuta
