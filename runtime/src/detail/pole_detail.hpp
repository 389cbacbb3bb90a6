// Internal: validation of a requested pole set for acker/place (place.hpp). Not installed.
#pragma once

#include <Eigen/Dense>

#include "furuta/runtime/numerics/eigen_ref.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include "detail/checks.hpp"

namespace furuta::pole_detail {

/// Distance below which two poles count as equal (and an imaginary part as zero).
inline double pole_tolerance(std::complex<double> p) { return 1e-8 * std::max(1.0, std::abs(p)); }

/// Checks that there are n finite poles closed under conjugation, and returns them with
/// negligible imaginary parts set to 0 and each conjugate partner exactly p̄.
inline std::vector<std::complex<double>> normalize_poles(
    const char* who, const std::vector<std::complex<double>>& poles, Eigen::Index n) {
  using detail::num;
  if (static_cast<Eigen::Index>(poles.size()) != n)
    throw std::invalid_argument(std::string(who) + ": expected " + std::to_string(n) +
                                " poles (one per state), got " + std::to_string(poles.size()));
  std::vector<std::complex<double>> p = poles;
  for (std::complex<double>& z : p) {
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
      throw std::invalid_argument(std::string(who) + ": a pole is not finite");
    if (std::abs(z.imag()) <= pole_tolerance(z)) z = z.real();
  }
  std::vector<bool> matched(p.size(), false);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].imag() == 0.0 || matched[i]) continue;
    bool found = false;
    for (std::size_t j = 0; j < p.size() && !found; ++j) {
      if (j == i || matched[j] || p[j].imag() * p[i].imag() >= 0.0) continue;
      if (std::abs(p[j] - std::conj(p[i])) <= pole_tolerance(p[i])) {
        matched[i] = matched[j] = true;
        p[j] = std::conj(p[i]);
        found = true;
      }
    }
    if (!found)
      throw std::invalid_argument(std::string(who) +
                                  ": the poles must be closed under complex conjugation: " +
                                  num(p[i]) + " has no partner " + num(std::conj(p[i])));
  }
  return p;
}

}  // namespace furuta::pole_detail
