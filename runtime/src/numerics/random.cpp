#include "furuta/runtime/numerics/random.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace furuta {
namespace {

std::mt19937_64 make_engine(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  return std::mt19937_64(seq);
}

}  // namespace

NoiseStream::NoiseStream(std::uint64_t seed, std::uint64_t stream)
    : seed_(seed), stream_(stream), engine_(make_engine(seed, stream)) {}

double NoiseStream::uniform() {
  // The top 53 bits of one 64-bit word, scaled by 2⁻⁵³: exactly representable, in [0, 1).
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double NoiseStream::standard_normal() {
  // Marsaglia & Bray (1964), "A convenient method for generating normal variables",
  // SIAM Review 6(3), doi:10.1137/1006063: (v1, v2) uniform in the unit disc, s = v1² + v2²,
  // then v1·√(−2 ln s / s) and v2·√(−2 ln s / s) are independent N(0, 1).
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double v1, v2, s;
  do {
    v1 = 2.0 * uniform() - 1.0;
    v2 = 2.0 * uniform() - 1.0;
    s = v1 * v1 + v2 * v2;
  } while (s >= 1.0 || s == 0.0);
  const double m = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v2 * m;
  has_spare_ = true;
  return v1 * m;
}

double NoiseStream::normal(double sigma) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument("NoiseStream::normal: sigma must be finite and >= 0, got " +
                                std::to_string(sigma));
  return sigma * standard_normal();
}

}  // namespace furuta
