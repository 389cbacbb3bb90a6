// Small fixed-size linear algebra of the controller: row-major arrays of S (float or double),
// sizes as template arguments, no heap, no exceptions. Dependency-free C++17 (<cmath>).
#ifndef FURUTA_FIRMWARE_MATRIX_HPP_
#define FURUTA_FIRMWARE_MATRIX_HPP_

#include <cmath>

namespace furuta {
namespace firmware {

/// out = a b with a R×K, b K×C, out R×C; out must not alias a or b. Each entry is the sum
/// over k in increasing order.
template <class S, int R, int K, int C>
void mul(const S* a, const S* b, S* out) noexcept {
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) {
      S s = 0;
      for (int k = 0; k < K; ++k) s += a[i * K + k] * b[k * C + j];
      out[i * C + j] = s;
    }
}

/// out = a bᵀ with a R×K, b C×K, out R×C; out must not alias a or b.
template <class S, int R, int K, int C>
void mul_transposed(const S* a, const S* b, S* out) noexcept {
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) {
      S s = 0;
      for (int k = 0; k < K; ++k) s += a[i * K + k] * b[j * K + k];
      out[i * C + j] = s;
    }
}

/// E = e^A for A N×N (E N×N, not aliasing A), by scaling and squaring: A/2^s with
/// ‖A/2^s‖₁ ≤ 1/2 (s ≤ 30), the Taylor series to the 12th power (truncation below 10⁻¹¹
/// relative: (1/2)¹³/13! ≈ 2·10⁻¹⁴), then s squarings.
template <class S, int N>
void exponential(const S* A, S* E) noexcept {
  S norm = 0;
  for (int j = 0; j < N; ++j) {
    S col = 0;
    for (int i = 0; i < N; ++i) col += std::fabs(A[i * N + j]);
    norm = norm > col ? norm : col;
  }
  int s = 0;
  S scale = 1;
  while (norm * scale > S(0.5) && s < 30) scale *= S(0.5), ++s;
  S X[N * N], term[N * N], tmp[N * N];
  for (int i = 0; i < N * N; ++i) X[i] = A[i] * scale;
  for (int i = 0; i < N * N; ++i) E[i] = term[i] = (i % (N + 1) == 0) ? S(1) : S(0);
  for (int k = 1; k <= 12; ++k) {
    mul<S, N, N, N>(term, X, tmp);
    for (int i = 0; i < N * N; ++i) term[i] = tmp[i] / S(k), E[i] += term[i];
  }
  for (int k = 0; k < s; ++k) {
    mul<S, N, N, N>(E, E, tmp);
    for (int i = 0; i < N * N; ++i) E[i] = tmp[i];
  }
}

/// x = A⁻¹ b for A N×N symmetric positive definite, b and x N×ncols (x not aliasing b), by
/// the Cholesky factor A = L Lᵀ and two triangular solves per column. Only the lower
/// triangle of A is read. Returns false (x untouched) when A is not positive definite.
template <class S, int N>
bool cholesky_solve(const S* A, const S* b, S* x, int ncols) noexcept {
  S L[N * N] = {};
  for (int j = 0; j < N; ++j) {
    S d = A[j * N + j];
    for (int k = 0; k < j; ++k) d -= L[j * N + k] * L[j * N + k];
    if (!(d > 0)) return false;
    L[j * N + j] = std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      S v = A[i * N + j];
      for (int k = 0; k < j; ++k) v -= L[i * N + k] * L[j * N + k];
      L[i * N + j] = v / L[j * N + j];
    }
  }
  for (int c = 0; c < ncols; ++c) {
    S y[N];
    for (int i = 0; i < N; ++i) {
      S v = b[i * ncols + c];
      for (int k = 0; k < i; ++k) v -= L[i * N + k] * y[k];
      y[i] = v / L[i * N + i];
    }
    for (int i = N - 1; i >= 0; --i) {
      S v = y[i];
      for (int k = i + 1; k < N; ++k) v -= L[k * N + i] * x[k * ncols + c];
      x[i * ncols + c] = v / L[i * N + i];
    }
  }
  return true;
}

}  // namespace firmware
}  // namespace furuta

#endif  // FURUTA_FIRMWARE_MATRIX_HPP_
