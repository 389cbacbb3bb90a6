// The runs of a study, numbered 0 … N−1, each with its point's axis values and its seed.
//
// Grid: point p enumerates the combinations of the axes' values with the last axis fastest
// (p = Σ_j i_j Π_{k>j} n_k); random sampling: point p is the p-th of `samples` draws. Each
// point has `seeds` runs: run i is replicate i mod seeds of point ⌊i / seeds⌋.
//
// Every number derives from the study's seed s and an index alone, so a run is the same
// whatever runs before, beside or after it (threads, shards, resumption):
//   run seed      = mix(s, 0x72756e, i)          (the plant's noise streams, PlantConfig::seed)
//   random points = mix(s, 0x706f696e74, j)      for the j-th number of the draws, turned into
//                   u ∈ [0, 1) by its top 53 bits (Latin hypercube: one permutation of the
//                   strata per axis, Fisher–Yates from the same stream, then one u per point)
// with mix a SplitMix64 finaliser chain (random_index below): no state is shared between
// runs, and no standard-library distribution (whose output differs between libraries) is used.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "furuta/tools/sweep/study.hpp"

namespace furuta::sweep {

struct RunPoint {
  long index = 0;      ///< run number, 0 … num_runs − 1
  long point = 0;      ///< grid or sample point
  int replicate = 0;   ///< 0 … seeds − 1
  std::uint64_t seed = 0;
  std::vector<double> values;  ///< one per axis, in the study's order
};

/// A well-mixed 64-bit number from (seed, stream, index): SplitMix64's finaliser applied to
/// seed, then to the result plus stream, then plus index.
std::uint64_t random_index(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

/// Points × seeds.
long num_runs(const Study& s);
long num_points(const Study& s);

/// Every run of the study, in index order.
std::vector<RunPoint> plan_runs(const Study& s);

/// A shard of N: the runs with index ≡ shard (mod N), in index order. Round robin spreads
/// each part of the grid over every shard, so shards take about the same time.
/// @throws std::invalid_argument unless 0 ≤ shard < count.
std::vector<RunPoint> shard_runs(const std::vector<RunPoint>& runs, int shard, int count);

}  // namespace furuta::sweep
