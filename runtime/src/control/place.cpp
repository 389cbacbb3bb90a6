// place, observer_gain: robust pole assignment.
//
// Algorithm: J. Kautsky, N. K. Nichols, P. Van Dooren, "Robust pole assignment in linear
// state feedback", Int. J. Control 41(5):1129–1155, 1985, doi:10.1080/0020718508961188,
// §4 (method 0). With B = [U₀ U₁][Z; 0] (QR, Z m×m nonsingular), λ is a closed-loop
// eigenvalue with eigenvector x iff x ∈ 𝒮(λ) = ker U₁ᵀ(A − λI) (dimension m). Method 0
// sweeps over the eigenvectors, replacing each x_j by the normalised projection onto 𝒮(λ_j)
// of a vector orthogonal to all the others, which increases |det X| of the normalised X.
// Then A − BK = XΛX⁻¹ gives K = Z⁻¹U₀ᵀ(A − XΛX⁻¹) (eq. 2.4).
//
// Complex pairs are kept real: a pair λ, λ̄ with eigenvectors z, z̄ (z = u + iv ∈ 𝒮(λ))
// occupies two columns [u v] of a real X, and Λ holds the block [a b; −b a] (λ = a + ib),
// since (A − BK)[u v] = [u v][a b; −b a]. Its update projects w₁ ± i w₂ (w₁, w₂ orthonormal,
// orthogonal to the other columns) onto 𝒮(λ), as in the complex form of method 0, and
// rotates z by a phase that makes u ⊥ v.
#include "furuta/runtime/control/place.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "detail/checks.hpp"
#include "furuta/runtime/control/controllability.hpp"
#include "detail/pole_detail.hpp"

namespace furuta {
namespace {

using detail::num;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using cd = std::complex<double>;

// One distinct eigenvalue slot: a real pole (one column of X) or a pair λ, λ̄ (two).
struct Slot {
  cd lambda;
  bool pair = false;
  Eigen::Index column = 0;  // first column in X
  MatrixXcd S;              // orthonormal basis of 𝒮(λ), n×m
};

// u + iv ← e^{iφ}(u + iv) with φ chosen so that u ⊥ v: tan 2φ = −2uᵀv / (uᵀu − vᵀv).
void orthogonalize_pair(Eigen::Ref<Eigen::VectorXd> u, Eigen::Ref<Eigen::VectorXd> v) {
  const double phi = 0.5 * std::atan2(-2.0 * u.dot(v), u.squaredNorm() - v.squaredNorm());
  const Eigen::VectorXd u0 = u, v0 = v;
  u = std::cos(phi) * u0 - std::sin(phi) * v0;
  v = std::sin(phi) * u0 + std::cos(phi) * v0;
}

// |det X| with every column scaled to unit norm: KNV's conditioning measure (0 when a
// column vanishes).
double normalized_det(const ConstMatrixRef& X) {
  const Eigen::RowVectorXd norms = X.colwise().norm();
  if (!(norms.minCoeff() > 0.0)) return 0.0;
  return std::abs((X * norms.cwiseInverse().asDiagonal()).determinant());
}

MatrixXd place_impl(const char* who, const char* inputs, const char* controllable,
                    const ConstMatrixRef& A, const ConstMatrixRef& B,
                    const std::vector<cd>& poles) {
  detail::require_square(who, "A", A);
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n < 1) throw std::invalid_argument(std::string(who) + ": A must have at least one state");
  if (B.rows() != n || m < 1)
    throw std::invalid_argument(std::string(who) + ": expected an " + std::to_string(n) +
                                "×m input matrix with m ≥ 1, got " + detail::dims(B));
  detail::require_finite(who, "A", A);
  detail::require_finite(who, "the input matrix", B);
  if (numerical_rank(B).rank < m)
    throw std::invalid_argument(std::string(who) + ": the " + std::to_string(m) + " " +
                                inputs + " are not independent (rank < " +
                                std::to_string(m) + ")");
  const std::vector<cd> p = pole_detail::normalize_poles(who, poles, n);

  // Every pole may be used at most m times (𝒮(λ) has dimension m).
  for (const cd& z : p) {
    int count = 0;
    for (const cd& w : p) count += std::abs(w - z) <= pole_detail::pole_tolerance(z);
    if (count > m)
      throw std::invalid_argument(std::string(who) + ": pole " + num(z) + " repeated " +
                                  std::to_string(count) + " times exceeds the number of " +
                                  inputs + " (" + std::to_string(m) + ")");
  }
  for (const PbhMode& mode : pbh_controllability(A, B))
    if (!mode.full_rank)
      throw std::invalid_argument(std::string(who) + ": " + controllable + ": the mode λ = " +
                                  num(mode.eigenvalue) + " has PBH margin " +
                                  num(mode.margin) + " ≤ " + num(kPbhTolerance));

  // B = [U₀ U₁][Z; 0].
  const Eigen::HouseholderQR<MatrixXd> qr(B);
  const MatrixXd U = qr.householderQ() * MatrixXd::Identity(n, n);
  const MatrixXd U0 = U.leftCols(m), U1 = U.rightCols(n - m);
  const MatrixXd Z = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();

  // Slots and the initial X: the k-th use of a pole takes the k-th basis vector of 𝒮(λ).
  std::vector<Slot> slots;
  MatrixXd X(n, n);
  Eigen::Index col = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].imag() < 0.0) continue;  // the partner of a pair
    Slot s;
    s.lambda = p[i];
    s.pair = p[i].imag() > 0.0;
    s.column = col;
    int occurrence = 0;
    for (std::size_t j = 0; j < i; ++j)
      occurrence += std::abs(p[j] - p[i]) <= pole_detail::pole_tolerance(p[i]);
    // 𝒮(λ) = ker U₁ᵀ(A − λI) = range(N)^⊥ with N = (U₁ᵀ(A − λI))ᴴ: the last m columns of
    // the unitary factor of N = Q R.
    if (m == n) {
      s.S = MatrixXcd::Identity(n, n);
    } else {
      MatrixXcd Al = A.cast<cd>();
      Al.diagonal().array() -= s.lambda;
      const MatrixXcd N = (U1.transpose().cast<cd>() * Al).adjoint();
      const Eigen::HouseholderQR<MatrixXcd> qn(N);
      s.S = (qn.householderQ() * MatrixXcd::Identity(n, n)).rightCols(m);
    }
    Eigen::VectorXcd z = s.S.col(occurrence);
    if (s.pair) {
      // A genuinely complex start (𝒮(λ) may have a real basis, e.g. when m = n); the sweeps
      // below make the columns independent.
      if (m > 1) z += cd(0, 1) * s.S.col((occurrence + 1) % m);
      X.col(col) = z.real();
      X.col(col + 1) = z.imag();
      orthogonalize_pair(X.col(col), X.col(col + 1));
    } else {
      X.col(col) = z.real() / z.real().norm();  // 𝒮(λ) of a real λ has a real basis
    }
    col += s.pair ? 2 : 1;
    slots.push_back(s);
  }

  // Method 0 sweeps until |det X| (normalised) changes by less than 0.1 %.
  double det = normalized_det(X);
  MatrixXd best = X;
  double best_det = det;
  for (int sweep = 0; sweep < 30 && m > 1; ++sweep) {
    for (const Slot& s : slots) {
      const Eigen::Index k = s.pair ? 2 : 1;
      // X without the slot's columns, and an orthonormal basis W of its complement.
      MatrixXd Xo(n, n - k);
      Xo << X.leftCols(s.column), X.rightCols(n - s.column - k);
      const Eigen::HouseholderQR<MatrixXd> qo(Xo);
      const MatrixXd W = (qo.householderQ() * MatrixXd::Identity(n, n)).rightCols(k);
      if (!s.pair) {
        // x_j = P y / ‖P y‖ with P = S Sᴴ the projector onto 𝒮(λ_j) (real for real λ).
        const Eigen::VectorXd y = (s.S * (s.S.adjoint() * W.col(0).cast<cd>())).real();
        if (y.norm() > 1e-12) X.col(s.column) = y / y.norm();
      } else {
        // z = P(w₁ ± i w₂) / ‖…‖, whichever sign projects with the larger norm.
        const Eigen::VectorXcd zp = W.col(0).cast<cd>() + cd(0, 1) * W.col(1).cast<cd>();
        const Eigen::VectorXcd zm = W.col(0).cast<cd>() - cd(0, 1) * W.col(1).cast<cd>();
        const Eigen::VectorXcd yp = s.S * (s.S.adjoint() * zp);
        const Eigen::VectorXcd ym = s.S * (s.S.adjoint() * zm);
        const Eigen::VectorXcd& y = yp.norm() >= ym.norm() ? yp : ym;
        if (y.norm() > 1e-12) {
          X.col(s.column) = y.real() / y.norm();
          X.col(s.column + 1) = y.imag() / y.norm();
          orthogonalize_pair(X.col(s.column), X.col(s.column + 1));
        }
      }
    }
    const double det_new = normalized_det(X);
    if (det_new > best_det) best = X, best_det = det_new;
    const bool done = std::abs(det_new - det) <= 1e-3 * det_new;
    det = det_new;
    if (done) break;
  }
  X = best;

  // Λ: λ on the diagonal for a real slot, [a b; −b a] for a pair.
  MatrixXd Lambda = MatrixXd::Zero(n, n);
  for (const Slot& s : slots) {
    const Eigen::Index c = s.column;
    Lambda(c, c) = s.lambda.real();
    if (s.pair) {
      Lambda(c, c + 1) = s.lambda.imag();
      Lambda(c + 1, c) = -s.lambda.imag();
      Lambda(c + 1, c + 1) = s.lambda.real();
    }
  }
  // M = A − BK = X Λ X⁻¹, i.e. Mᵀ = X⁻ᵀ (XΛ)ᵀ.
  const Eigen::PartialPivLU<MatrixXd> lu(X.transpose());
  if (!(lu.rcond() > 1e-14))
    throw std::runtime_error(std::string(who) +
                             ": no independent set of closed-loop eigenvectors was found "
                             "(rcond " + num(lu.rcond()) + ")");
  const MatrixXd M = lu.solve((X * Lambda).transpose()).transpose();
  // K = Z⁻¹ U₀ᵀ (A − M).
  return Z.triangularView<Eigen::Upper>().solve(U0.transpose() * (A - M));
}

}  // namespace

MatrixXd place(const ConstMatrixRef& A, const ConstMatrixRef& B, const std::vector<cd>& poles) {
  return place_impl("place", "inputs", "(A, B) is not controllable", A, B, poles);
}

MatrixXd observer_gain(const ConstMatrixRef& A, const ConstMatrixRef& C,
                       const std::vector<cd>& poles) {
  detail::require_square("observer_gain", "A", A);
  if (C.cols() != A.rows())
    throw std::invalid_argument("observer_gain: C must have " + std::to_string(A.rows()) +
                                " columns (those of A), got " + detail::dims(C));
  // eig(A − LC) = eig(Aᵀ − CᵀLᵀ): L = place(Aᵀ, Cᵀ)ᵀ.
  return place_impl("observer_gain", "outputs", "(A, C) is not observable", A.transpose(),
                    C.transpose(), poles)
      .transpose();
}

}  // namespace furuta
