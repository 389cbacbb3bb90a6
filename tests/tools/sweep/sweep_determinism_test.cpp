// The results of a study do not depend on how it was run: one thread or two, interrupted and
// resumed, or as shards merged — the same bytes, run for run. And merging refuses what does
// not make a whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "furuta/tools/sweep/run_plan.hpp"
#include "furuta/tools/sweep/sweep_files.hpp"

namespace furuta::sweep {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("furuta_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

const Study& study() {
  static const Study s = load_study(std::string(FURUTA_SWEEP_TEST_DIR) + "/roundtrip_study.yaml");
  return s;
}

SweepReport run(const fs::path& dir, int threads, std::optional<std::pair<int, int>> shard = {}, bool resume = false,
                const std::atomic<bool>* stop = nullptr, std::function<void(long, long)> progress = {}) {
  SweepOptions o;
  o.dir = dir.string();
  o.threads = threads;
  o.shard = shard;
  o.resume = resume;
  o.stop = stop;
  o.progress = std::move(progress);
  o.plots = false;
  return run_sweep(study(), o);
}

// The reference: one thread, in one go.
const std::string& reference() {
  static const std::string csv = [] {
    const fs::path d = fresh("one_thread");
    const SweepReport r = run(d, 1);
    EXPECT_TRUE(r.complete);
    return slurp(d / "runs.csv");
  }();
  return csv;
}

TEST(SweepDeterminism, TheStudyHasRunsThatDiffer) {
  // 24 runs with a header; some held and some not (0.1 rad noise on 64 counts is too much), so
  // that equality below compares outcomes that depend on the settings.
  const std::string& csv = reference();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 25);
  const std::vector<RunPoint> runs = plan_runs(study());
  long successes = 0;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) successes += parse_row(line, 2).success;
  EXPECT_GT(successes, 0);
  EXPECT_LT(successes, 24);
}

TEST(SweepDeterminism, TwoThreadsGiveTheOneThreadBytes) {
  const fs::path d = fresh("two_threads");
  const SweepReport r = run(d, 2);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.ran, 24);
  EXPECT_EQ(slurp(d / "runs.csv"), reference());
  EXPECT_TRUE(fs::exists(d / "runs.json"));
  EXPECT_TRUE(fs::exists(d / "summary.csv"));
  EXPECT_FALSE(fs::exists(d / "runs.partial.csv"));
}

TEST(SweepDeterminism, AnInterruptedRunResumesToTheSameBytes) {
  const fs::path d = fresh("resume");
  std::atomic<bool> stop{false};
  const SweepReport first = run(d, 2, {}, false, &stop, [&](long done, long) { if (done >= 5) stop = true; });
  EXPECT_FALSE(first.complete);
  EXPECT_GE(first.ran, 5);
  EXPECT_LT(first.ran, 24);
  EXPECT_FALSE(fs::exists(d / "runs.csv"));
  ASSERT_TRUE(fs::exists(d / "runs.partial.csv"));
  // Without --resume the folder is refused; a journal cut in the middle of a line is repaired.
  EXPECT_THROW(run(d, 2), SweepError);
  {
    std::ofstream j(d / "runs.partial.csv", std::ios::app | std::ios::binary);
    j << "23,11,1,123,4096,0.1,1,1";  // a row cut short (no newline)
  }
  const SweepReport second = run(d, 1, {}, true);
  ASSERT_TRUE(second.complete);
  EXPECT_EQ(second.resumed, first.ran);
  EXPECT_EQ(second.resumed + second.ran, 24);
  EXPECT_EQ(slurp(d / "runs.csv"), reference());
  // Resuming what is complete does nothing.
  const SweepReport third = run(d, 1, {}, true);
  EXPECT_TRUE(third.complete);
  EXPECT_EQ(third.ran, 0);
}

TEST(SweepDeterminism, ShardsMergeToTheLocalRunsBytes) {
  const fs::path local = fresh("local");
  ASSERT_TRUE(run(local, 2).complete);
  for (int n : {1, 3, 5}) {
    const fs::path d = fresh("shards" + std::to_string(n));
    for (int i = 0; i < n; ++i) ASSERT_TRUE(run(d, 1, std::make_pair(i, n)).complete);
    const MergeReport m = merge_shards(d.string(), false);
    EXPECT_EQ(m.shards, n);
    EXPECT_EQ(m.runs, 24);
    EXPECT_EQ(slurp(d / "runs.csv"), reference()) << n;
    EXPECT_EQ(slurp(d / "runs.json"), slurp(local / "runs.json")) << n;
    EXPECT_EQ(slurp(d / "summary.csv"), slurp(local / "summary.csv")) << n;
  }
}

// The message of the SweepError merging `d` throws; and nothing written.
std::string refusal(const fs::path& d) {
  try {
    merge_shards(d.string(), false);
  } catch (const SweepError& e) {
    EXPECT_FALSE(fs::exists(d / "runs.csv"));
    return e.what();
  }
  ADD_FAILURE() << "merged " << d;
  return "";
}

TEST(SweepDeterminism, MergeRefusesMissingUnfinishedDuplicatedAndMismatchedShards) {
  const fs::path d = fresh("bad_shards");
  for (int i : {0, 2}) ASSERT_TRUE(run(d, 1, std::make_pair(i, 3)).complete);
  EXPECT_NE(refusal(d).find("missing 1 of 3 shards: shard-1-of-3 (never run)"), std::string::npos) << refusal(d);
  // An unfinished shard.
  std::atomic<bool> stop{false};
  run(d, 1, std::make_pair(1, 3), false, &stop, [&](long done, long) { if (done >= 2) stop = true; });
  EXPECT_NE(refusal(d).find("shard-1-of-3 (unfinished: rerun it with --resume)"), std::string::npos) << refusal(d);
  ASSERT_TRUE(run(d, 1, std::make_pair(1, 3), true).complete);
  // A shard of another partition.
  const fs::path other = fresh("other_partition");
  ASSERT_TRUE(run(other, 1, std::make_pair(0, 2)).complete);
  fs::copy_file(other / "shards/shard-0-of-2.json", d / "shards/shard-0-of-2.json");
  EXPECT_NE(refusal(d).find("shards of different partitions"), std::string::npos) << refusal(d);
  fs::remove(d / "shards/shard-0-of-2.json");
  // A run duplicated into another shard's rows.
  const std::string shard2 = slurp(d / "shards/shard-2-of-3.csv");
  {
    std::ofstream f(d / "shards/shard-2-of-3.csv", std::ios::app | std::ios::binary);
    std::istringstream in(slurp(d / "shards/shard-0-of-3.csv"));
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    f << row << "\n";
  }
  EXPECT_NE(refusal(d).find("does not belong to shard-2-of-3"), std::string::npos) << refusal(d);
  // The same run twice in its own shard.
  {
    std::istringstream in(shard2);
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    std::ofstream(d / "shards/shard-2-of-3.csv", std::ios::binary) << shard2 << row << "\n";
  }
  EXPECT_NE(refusal(d).find("duplicated"), std::string::npos) << refusal(d);
  std::ofstream(d / "shards/shard-2-of-3.csv", std::ios::binary) << shard2;
  ASSERT_EQ(merge_shards(d.string(), false).runs, 24);
  fs::remove(d / "runs.csv");
  // A shard of another study (its sidecar's hash changed).
  std::string json = slurp(d / "shards/shard-1-of-3.json");
  const std::string hash = study_hash(study());
  json.replace(json.find(hash), hash.size(), "0123456789abcdef");
  std::ofstream(d / "shards/shard-1-of-3.json", std::ios::binary) << json;
  EXPECT_NE(refusal(d).find("another study"), std::string::npos) << refusal(d);
}

}  // namespace
}  // namespace furuta::sweep
