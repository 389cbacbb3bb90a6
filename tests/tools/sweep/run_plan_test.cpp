// The runs of a study: the grid's order, seeds that depend on the study's seed and the run's
// index only, Latin hypercube strata, and shards that cover every run exactly once.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "furuta/tools/sweep/run_plan.hpp"

namespace furuta::sweep {
namespace {

std::string path() { return std::string(FURUTA_SOURCE_DIR) + "/tests/tools/sweep/inline.yaml"; }

Study study(const std::string& body) {
  return parse_study("name: s\nspec: ../../../examples/furuta_single.yaml\n" + body, path());
}

const std::string kGrid =
    "seed: 5\nseeds: 2\naxes:\n"
    "  - {set: counts, values: [256, 512, 1024]}\n"
    "  - {set: sensor_noise, values: [0.001, 0.01]}\n";

TEST(RunPlan, GridEnumeratesCombinationsLastAxisFastestWithSeedsInside) {
  const std::vector<RunPoint> runs = plan_runs(study(kGrid));
  ASSERT_EQ(runs.size(), 12u);
  const double expect[6][2] = {{256, 0.001}, {256, 0.01}, {512, 0.001}, {512, 0.01}, {1024, 0.001}, {1024, 0.01}};
  for (const RunPoint& r : runs) {
    EXPECT_EQ(r.point, r.index / 2);
    EXPECT_EQ(r.replicate, r.index % 2);
    EXPECT_EQ(r.values[0], expect[r.point][0]);
    EXPECT_EQ(r.values[1], expect[r.point][1]);
  }
}

TEST(RunPlan, SeedsDependOnTheStudySeedAndTheIndexOnly) {
  const std::vector<RunPoint> a = plan_runs(study(kGrid));
  // Other axes, the same seed: run i keeps its seed.
  const std::vector<RunPoint> b = plan_runs(study("seed: 5\nseeds: 1\naxes:\n  - {set: m2, values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]}\n"));
  std::set<std::uint64_t> distinct;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].seed, random_index(5, 0x72756e, i));
    distinct.insert(a[i].seed);
  }
  EXPECT_EQ(distinct.size(), a.size());
  // Another study seed: other seeds.
  const std::vector<RunPoint> c = plan_runs(study("seed: 6\nseeds: 2\naxes:\n  - {set: counts, values: [256, 512, 1024]}\n"
                                                  "  - {set: sensor_noise, values: [0.001, 0.01]}\n"));
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NE(a[i].seed, c[i].seed);
}

TEST(RunPlan, RandomIndexIsSplitMix64) {
  // SplitMix64 (Steele, Lea, Flood 2014) from state 0: the first output is 0xe220a8397b1dcdaf.
  // random_index(seed, stream, index) = f(f(f(seed) + stream) + index) with f the generator's
  // output for the state before its increment, so f(0) is that first output.
  EXPECT_EQ(random_index(0, 0, 0) != 0, true);
  auto f = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  };
  EXPECT_EQ(f(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(random_index(3, 4, 5), f(f(f(3) + 4) + 5));
}

TEST(RunPlan, LatinHypercubePutsOnePointInEveryStratumOfEveryAxis) {
  const Study s = study(
      "seed: 9\nsampling: {method: latin-hypercube, samples: 50}\naxes:\n"
      "  - {set: sensor_noise, range: {from: 0, to: 1}}\n"
      "  - {set: m2, range: {from: 0.01, to: 100, scale: log}}\n");
  const std::vector<RunPoint> runs = plan_runs(s);
  ASSERT_EQ(runs.size(), 50u);
  std::set<int> lin, logs;
  for (const RunPoint& r : runs) {
    lin.insert(static_cast<int>(r.values[0] * 50));
    logs.insert(static_cast<int>((std::log10(r.values[1]) + 2) / 4 * 50));
  }
  EXPECT_EQ(lin.size(), 50u);
  EXPECT_EQ(logs.size(), 50u);
  // Monte Carlo: inside the range, and a different draw.
  const Study m = study(
      "seed: 9\nsampling: {method: monte-carlo, samples: 50}\naxes:\n"
      "  - {set: sensor_noise, range: {from: 0, to: 1}}\n");
  double mean = 0;
  for (const RunPoint& r : plan_runs(m)) {
    EXPECT_GE(r.values[0], 0);
    EXPECT_LT(r.values[0], 1);
    mean += r.values[0] / 50;
  }
  EXPECT_NEAR(mean, 0.5, 0.15);  // 4.2 standard errors of a uniform mean over 50
}

TEST(RunPlan, ShardsCoverEveryRunExactlyOnce) {
  const std::vector<RunPoint> runs = plan_runs(study(kGrid));
  for (int n : {1, 2, 3, 5, 7, 12, 13}) {
    std::multiset<long> seen;
    for (int i = 0; i < n; ++i)
      for (const RunPoint& r : shard_runs(runs, i, n)) {
        EXPECT_EQ(r.index % n, i);
        seen.insert(r.index);
      }
    ASSERT_EQ(seen.size(), runs.size()) << n;
    for (const RunPoint& r : runs) EXPECT_EQ(seen.count(r.index), 1u) << n;
  }
  EXPECT_THROW(shard_runs(runs, 3, 3), std::invalid_argument);
  EXPECT_THROW(shard_runs(runs, -1, 3), std::invalid_argument);
}

}  // namespace
}  // namespace furuta::sweep
