// Private to the runtime: the argument checks every routine shares, with one message format,
//   "<who>: <name> must be <r>×<c>, got <r'>×<c'>"     (matrices)
//   "<who>: <name> must have <n> entries, got <n'>"     (vectors)
//   "<who>: <name> has a non-finite entry"
//   "<who>: <name> must be symmetric" / "… must be positive (semi)definite (smallest eigenvalue …)"
// all as std::invalid_argument; number formatting for messages; and in-place symmetrisation.
// Not installed.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace furuta::detail {

/// A number with 6 significant digits ("0.95", "1.2e-17").
inline std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// "0.9", "1.2+0.3j", "1.2-0.3j".
inline std::string num(std::complex<double> z) {
  if (z.imag() == 0.0) return num(z.real());
  return num(z.real()) + (z.imag() < 0 ? "-" : "+") + num(std::abs(z.imag())) + "j";
}

/// "3×2".
inline std::string dims(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  return std::to_string(M.rows()) + "×" + std::to_string(M.cols());
}

/// Unless M is r×c.
inline void require_size(const char* who, const char* name,
                         const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Index r,
                         Eigen::Index c) {
  if (M.rows() != r || M.cols() != c)
    throw std::invalid_argument(std::string(who) + ": " + name + " must be " + std::to_string(r) +
                                "×" + std::to_string(c) + ", got " + dims(M));
}

/// Unless v has n entries.
inline void require_size(const char* who, const char* name,
                         const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Index n) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(who) + ": " + name + " must have " + std::to_string(n) +
                                " entries, got " + std::to_string(v.size()));
}

/// Unless M is square.
inline void require_square(const char* who, const char* name,
                           const Eigen::Ref<const Eigen::MatrixXd>& M) {
  if (M.rows() != M.cols())
    throw std::invalid_argument(std::string(who) + ": " + name + " must be square, got " + dims(M));
}

/// For NaN or ±∞ anywhere in M.
inline void require_finite(const char* who, const char* name,
                           const Eigen::Ref<const Eigen::MatrixXd>& M) {
  if (!M.allFinite())
    throw std::invalid_argument(std::string(who) + ": " + name + " has a non-finite entry");
}

/// require_size and require_finite together.
inline void require_finite_size(const char* who, const char* name,
                                const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Index r,
                                Eigen::Index c) {
  require_size(who, name, M, r, c);
  require_finite(who, name, M);
}
inline void require_finite_size(const char* who, const char* name,
                                const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Index n) {
  require_size(who, name, v, n);
  require_finite(who, name, v);
}

/// Unless M is symmetric (to 1e-10 relative) and positive semidefinite (eigenvalues ≥ −1e-12
/// relative), or positive definite if `definite`.
void require_covariance(const char* who, const char* name,
                        const Eigen::Ref<const Eigen::MatrixXd>& M, bool definite);

/// M ← (M + Mᵀ)/2 in place, without a temporary (M square).
inline void symmetrize(Eigen::MatrixXd& M) {
  for (Eigen::Index j = 0; j < M.cols(); ++j)
    for (Eigen::Index i = j + 1; i < M.rows(); ++i) M(i, j) = M(j, i) = 0.5 * (M(i, j) + M(j, i));
}

/// (M + Mᵀ)/2 (M square).
inline Eigen::MatrixXd symmetrized(Eigen::MatrixXd M) {
  symmetrize(M);
  return M;
}

}  // namespace furuta::detail
