// Internal helpers of the linear-control routines (expm … place): number formatting for error
// messages and the argument checks they share. Not installed.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>

namespace furuta::control_detail {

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
inline std::string dims(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "×" + std::to_string(M.cols());
}

/// Throws std::invalid_argument("<who>: <name> must be <r>×<c>, got …") unless M is r×c.
inline void require_size(const char* who, const char* name, const Eigen::MatrixXd& M,
                         Eigen::Index r, Eigen::Index c) {
  if (M.rows() != r || M.cols() != c)
    throw std::invalid_argument(std::string(who) + ": " + name + " must be " +
                                std::to_string(r) + "×" + std::to_string(c) + ", got " +
                                dims(M));
}

/// Throws std::invalid_argument("<who>: <name> must be square, got …") unless M is square.
inline void require_square(const char* who, const char* name, const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols())
    throw std::invalid_argument(std::string(who) + ": " + name + " must be square, got " +
                                dims(M));
}

/// Throws std::invalid_argument("<who>: <name> has a non-finite entry") for NaN or ±∞.
inline void require_finite(const char* who, const char* name, const Eigen::MatrixXd& M) {
  if (!M.allFinite())
    throw std::invalid_argument(std::string(who) + ": " + name + " has a non-finite entry");
}

}  // namespace furuta::control_detail
