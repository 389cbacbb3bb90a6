// expm: scaling and squaring with Padé approximants.
//
// Algorithm: N. J. Higham, "The scaling and squaring method for the matrix exponential
// revisited", SIAM J. Matrix Anal. Appl. 26(4):1179–1193, 2005, doi:10.1137/04061101X,
// Algorithm 2.3 (without the optional balancing). Coefficients b_k of the [m/m] Padé
// approximant and the thresholds θ_m are those of its Table 2.3 and eq. (2.4).
#include "furuta/runtime/numerics/expm.hpp"

#include <algorithm>
#include <cmath>

#include "detail/checks.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;

// θ_m: the largest ‖A‖₁ for which the backward error of r_m is at most u = 2⁻⁵³ (Table 2.3).
constexpr double kTheta3 = 1.495585217958292e-2;
constexpr double kTheta5 = 2.539398330063230e-1;
constexpr double kTheta7 = 9.504178996162932e-1;
constexpr double kTheta9 = 2.097847961257068e0;
constexpr double kTheta13 = 5.371920351148152e0;

// Padé coefficients b_0 … b_m: p_m(x) = Σ b_k x^k, q_m(x) = p_m(−x).
constexpr double kB3[] = {120.0, 60.0, 12.0, 1.0};
constexpr double kB5[] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
constexpr double kB7[] = {17297280.0, 8648640.0, 1995840.0, 277200.0,
                          25200.0,    1512.0,    56.0,      1.0};
constexpr double kB9[] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0,
                          2162160.0,     110880.0,     3960.0,       90.0,        1.0};
constexpr double kB13[] = {64764752532480000.0,
                           32382376266240000.0,
                           7771770303897600.0,
                           1187353796428800.0,
                           129060195264000.0,
                           10559470521600.0,
                           670442572800.0,
                           33522128640.0,
                           1323241920.0,
                           40840800.0,
                           960960.0,
                           16380.0,
                           182.0,
                           1.0};

}  // namespace

MatrixXd expm(const ConstMatrixRef& A) {
  detail::require_square("expm", "A", A);
  detail::require_finite("expm", "A", A);
  if (A.size() == 0) return MatrixXd(0, 0);
  ExpmWorkspace w(A.rows());
  MatrixXd E(A.rows(), A.cols());
  w.compute(A, E);
  return E;
}

ExpmWorkspace::ExpmWorkspace(Eigen::Index n)
    : n_(n),
      As_(n, n),
      A2_(n, n),
      A4_(n, n),
      A6_(n, n),
      P_(n, n),
      T_(n, n),
      U_(n, n),
      V_(n, n),
      lu_(n) {}

// Products are coefficient-based (lazyProduct): for the small matrices of this project
// that is faster than the blocked matrix-matrix kernel and allocates nothing.
void ExpmWorkspace::compute(const ConstMatrixRef& A, Eigen::Ref<MatrixXd> E) {
  if (n_ == 0) return;
  const auto I = MatrixXd::Identity(n_, n_);
  // ‖A‖₁ = max_j Σ_i |a_ij| selects the degree.
  const double norm1 = A.cwiseAbs().colwise().sum().maxCoeff();
  int s = 0;
  if (norm1 <= kTheta9) {
    // Degrees 3, 5, 7, 9: U = A Σ_{k odd} b_k A^{k−1}, V = Σ_{k even} b_k A^k (eq. 2.5),
    // from the even powers A², A⁴, … only.
    const double* b = norm1 <= kTheta3 ? kB3 : norm1 <= kTheta5 ? kB5 : norm1 <= kTheta7 ? kB7 : kB9;
    const int m = norm1 <= kTheta3 ? 3 : norm1 <= kTheta5 ? 5 : norm1 <= kTheta7 ? 7 : 9;
    A2_.noalias() = A.lazyProduct(A);
    P_ = I;                 // A^(2j)
    T_ = b[1] * I;          // odd part / A
    V_ = b[0] * I;          // even part
    for (int k = 2; k <= m; k += 2) {
      A4_.noalias() = P_.lazyProduct(A2_);
      P_ = A4_;
      V_ += b[k] * P_;
      T_ += b[k + 1] * P_;
    }
    U_.noalias() = A.lazyProduct(T_);
  } else {
    // s = max(0, ⌈log₂(‖A‖₁/θ₁₃)⌉); A ← 2⁻ˢ A (exact: a power of two). Degree 13 with six
    // products (eq. 2.6): U = A [A₆(b₁₃A₆ + b₁₁A₄ + b₉A₂) + b₇A₆ + b₅A₄ + b₃A₂ + b₁I],
    // V = A₆(b₁₂A₆ + b₁₀A₄ + b₈A₂) + b₆A₆ + b₄A₄ + b₂A₂ + b₀I.
    const double* b = kB13;
    s = std::max(0, static_cast<int>(std::ceil(std::log2(norm1 / kTheta13))));
    As_ = A * std::ldexp(1.0, -s);
    A2_.noalias() = As_.lazyProduct(As_);
    A4_.noalias() = A2_.lazyProduct(A2_);
    A6_.noalias() = A4_.lazyProduct(A2_);
    T_ = b[13] * A6_ + b[11] * A4_ + b[9] * A2_;
    P_.noalias() = A6_.lazyProduct(T_);
    P_ += b[7] * A6_ + b[5] * A4_ + b[3] * A2_ + b[1] * I;
    U_.noalias() = As_.lazyProduct(P_);
    T_ = b[12] * A6_ + b[10] * A4_ + b[8] * A2_;
    V_.noalias() = A6_.lazyProduct(T_);
    V_ += b[6] * A6_ + b[4] * A4_ + b[2] * A2_ + b[0] * I;
  }
  // r_m(A) = (V − U)⁻¹ (V + U).
  T_ = V_ - U_;
  lu_.compute(T_);
  P_ = V_ + U_;
  E.noalias() = lu_.solve(P_);
  // e^A = r₁₃(2⁻ˢA)^(2ˢ) by s repeated squarings.
  for (int k = 0; k < s; ++k) {
    T_.noalias() = E.lazyProduct(E);
    E = T_;
  }
}

}  // namespace furuta
