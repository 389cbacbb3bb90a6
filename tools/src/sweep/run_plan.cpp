#include "furuta/tools/sweep/run_plan.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace furuta::sweep {
namespace {

constexpr std::uint64_t kRunStream = 0x72756e;        // "run"
constexpr std::uint64_t kPointStream = 0x706f696e74;  // "point"

std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// u ∈ [0, 1) from the top 53 bits.
double unit(std::uint64_t x) { return static_cast<double>(x >> 11) * 0x1.0p-53; }

// The value of axis a at u ∈ [0, 1): its range (linear or log), or one of its values.
double axis_value(const Axis& a, double u) {
  if (!a.has_range) {
    const std::size_t k = std::min(a.values.size() - 1, static_cast<std::size_t>(u * double(a.values.size())));
    return a.values[k];
  }
  double v = a.log_scale ? std::exp(std::log(a.from) + u * (std::log(a.to) - std::log(a.from)))
                         : a.from + u * (a.to - a.from);
  if (a.integer) v = std::round(v);
  return v;
}

}  // namespace

std::uint64_t random_index(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return splitmix(splitmix(splitmix(seed) + stream) + index);
}

long num_points(const Study& s) {
  if (s.sampling != Sampling::kGrid) return s.samples;
  long n = 1;
  for (const Axis& a : s.axes) n *= static_cast<long>(a.values.size());
  return n;
}

long num_runs(const Study& s) { return num_points(s) * s.seeds; }

std::vector<RunPoint> plan_runs(const Study& s) {
  const long points = num_points(s);
  const std::size_t d = s.axes.size();
  // values[p][j]: axis j at point p.
  std::vector<std::vector<double>> values(static_cast<std::size_t>(points), std::vector<double>(d));
  if (s.sampling == Sampling::kGrid) {
    for (long p = 0; p < points; ++p) {
      long rest = p;
      for (std::size_t j = d; j-- > 0;) {
        const long n = static_cast<long>(s.axes[j].values.size());
        values[static_cast<std::size_t>(p)][j] = s.axes[j].values[static_cast<std::size_t>(rest % n)];
        rest /= n;
      }
    }
  } else {
    std::uint64_t draw = 0;
    auto next = [&] { return random_index(s.seed, kPointStream, draw++); };
    for (std::size_t j = 0; j < d; ++j) {
      std::vector<long> strata(static_cast<std::size_t>(points));
      std::iota(strata.begin(), strata.end(), 0L);
      if (s.sampling == Sampling::kLatinHypercube)
        for (long i = points - 1; i > 0; --i)  // Fisher–Yates
          std::swap(strata[static_cast<std::size_t>(i)],
                    strata[static_cast<std::size_t>(next() % static_cast<std::uint64_t>(i + 1))]);
      for (long p = 0; p < points; ++p) {
        const double u = s.sampling == Sampling::kLatinHypercube
                             ? (double(strata[static_cast<std::size_t>(p)]) + unit(next())) / double(points)
                             : unit(next());
        values[static_cast<std::size_t>(p)][j] = axis_value(s.axes[j], std::min(u, 1.0 - 0x1.0p-53));
      }
    }
  }
  std::vector<RunPoint> runs;
  runs.reserve(static_cast<std::size_t>(points * s.seeds));
  for (long p = 0; p < points; ++p)
    for (int r = 0; r < s.seeds; ++r) {
      RunPoint run;
      run.index = p * s.seeds + r;
      run.point = p;
      run.replicate = r;
      run.seed = random_index(s.seed, kRunStream, static_cast<std::uint64_t>(run.index));
      run.values = values[static_cast<std::size_t>(p)];
      runs.push_back(std::move(run));
    }
  return runs;
}

std::vector<RunPoint> shard_runs(const std::vector<RunPoint>& runs, int shard, int count) {
  if (!(count >= 1 && shard >= 0 && shard < count))
    throw std::invalid_argument("shard " + std::to_string(shard) + "/" + std::to_string(count) +
                                ": expected 0 <= I < N");
  std::vector<RunPoint> out;
  for (const RunPoint& r : runs)
    if (r.index % count == shard) out.push_back(r);
  return out;
}

}  // namespace furuta::sweep
