// Reproducible Gaussian noise for simulation: one std::mt19937_64 per noise source.
//
// A NoiseStream is identified by (seed, stream): the engine is seeded with
// std::seed_seq{seed_lo, seed_hi, stream_lo, stream_hi} (32-bit halves), so every noise source
// of a simulation (each actuator input, each sensor) draws from its own sequence and changing
// one source's σ, or adding a source, leaves the other sequences untouched. std::mt19937_64
// and std::seed_seq are fully specified by the C++ standard; the normal deviates are drawn by
// the code here (Marsaglia's polar method on 53-bit uniforms) rather than by
// std::normal_distribution, whose algorithm differs between standard libraries. The same
// (seed, stream) therefore gives the same sequence on every platform (up to the last bit of
// std::log and std::sqrt).
//
// One draw per call whatever σ is (σ = 0 still advances the stream), so a sequence stays
// aligned with the samples it belongs to.
#pragma once

#include <cstdint>
#include <random>

namespace furuta {

class NoiseStream {
 public:
  NoiseStream(std::uint64_t seed, std::uint64_t stream);

  /// Uniform on [0, 1), 53 random bits.
  double uniform();
  /// One N(0, 1) deviate.
  double standard_normal();
  /// One N(0, σ²) deviate: σ · standard_normal(). @throws std::invalid_argument for σ < 0
  /// or a non-finite σ.
  double normal(double sigma);

  std::uint64_t seed() const { return seed_; }
  std::uint64_t stream() const { return stream_; }

 private:
  std::uint64_t seed_, stream_;
  std::mt19937_64 engine_;
  double spare_ = 0.0;       // the polar method's second deviate
  bool has_spare_ = false;
};

}  // namespace furuta
