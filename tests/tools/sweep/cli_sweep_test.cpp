// furuta sweep end to end: help, bad study files (exit 2, nothing written), a run with its
// files, no progress bar when stderr is not a terminal, Ctrl-C and --resume, shards and
// merge, the Slurm script.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../cli/cli_test_util.hpp"

namespace furuta::test {
namespace {
namespace fs = std::filesystem;

const std::string kStudy = std::string(FURUTA_SWEEP_TEST_DIR) + "/roundtrip_study.yaml";

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(CliSweep, HelpNamesTheOptions) {
  const CliRun r = furuta("sweep --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* o : {"--threads", "--resume", "--shard", "--slurm", "--array-size", "--partition", "merge"})
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
  EXPECT_EQ(furuta("sweep merge --help").exit_code, 0);
}

TEST(CliSweep, BadStudyExitsTwoAndWritesNothing) {
  const fs::path d = fresh_dir("sweep_bad");
  const fs::path bad = d / "bad.yaml";
  std::ofstream(bad) << "name: b\nspec: " << FURUTA_SOURCE_DIR << "/examples/furuta_single.yaml\n"
                     << "axes:\n  - {set: counts, values: [256, -3]}\n";
  const CliRun r = furuta("sweep " + q(bad) + " -o " + q(d / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":4:33: error: axes[0].values[1]: expected whole counts"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_EQ(furuta("sweep " + q(d / "absent.yaml")).exit_code, 2);
  EXPECT_EQ(furuta("sweep " + kStudy + " --shard 3/3 -o " + q(d / "out")).exit_code, 2);
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_EQ(furuta("sweep merge " + q(d)).exit_code, 2);
}

TEST(CliSweep, RunsTheStudyAndWritesItsFiles) {
  const fs::path d = fresh_dir("sweep_run");
  const CliRun r = furuta("sweep " + kStudy + " --threads 2 -o " + q(d / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("roundtrip: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("success [%]"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("runs/s  ETA"), std::string::npos) << "a progress bar on a file: " << r.err;
  for (const char* f : {"runs.csv", "runs.json", "summary.csv", "plots/success_map.png", "plots/success_map.svg",
                        "plots/times.png", "plots/times.svg"})
    EXPECT_TRUE(fs::exists(d / "r" / f)) << f;
  // The same folder again: refused without --resume, nothing to do with it.
  EXPECT_EQ(furuta("sweep " + kStudy + " -o " + q(d / "r")).exit_code, 2);
  const CliRun again = furuta("sweep " + kStudy + " --resume -o " + q(d / "r"));
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.out.find("already complete"), std::string::npos) << again.out;
}

TEST(CliSweep, InterruptKeepsFinishedRunsAndResumeCompletes) {
  const fs::path d = fresh_dir("sweep_int");
  // A longer study: the roundtrip one with 20 s runs (about a second of work in all).
  const fs::path study = d / "long.yaml";
  std::ifstream in(kStudy);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.replace(s.find("duration: 2"), 11, "duration: 20");
  s.replace(s.find("../../../examples"), 17, std::string(FURUTA_SOURCE_DIR) + "/examples");
  std::ofstream(study) << s;
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string out = (d / "r").string();
    execl(FURUTA_EXE, FURUTA_EXE, "sweep", study.c_str(), "--threads", "1", "--quiet", "-o", out.c_str(), (char*)nullptr);
    _exit(127);
  }
  // Wait for the journal to hold a few rows, then Ctrl-C.
  const fs::path journal = d / "r" / "runs.partial.csv";
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(journal)) continue;
    const std::string j = slurp(journal);
    if (std::count(j.begin(), j.end(), '\n') >= 4) break;  // the two header lines and two rows
  }
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(d / "r" / "runs.csv"));
  ASSERT_TRUE(fs::exists(journal));
  const CliRun r = furuta("sweep " + q(study) + " --resume --no-plots -o " + q(d / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("resumed)"), std::string::npos);
  EXPECT_EQ(r.out.find("(0 resumed)"), std::string::npos) << r.out;
  const CliRun ref = furuta("sweep " + q(study) + " --no-plots --quiet -o " + q(d / "ref"));
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  EXPECT_EQ(slurp(d / "r" / "runs.csv"), slurp(d / "ref" / "runs.csv"));
}

TEST(CliSweep, ShardsMergeAndTheSlurmScript) {
  const fs::path d = fresh_dir("sweep_shards");
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(furuta("sweep " + kStudy + " --quiet --shard " + std::to_string(i) + "/3 -o " + q(d / "s")).exit_code, 0);
  const CliRun m = furuta("sweep merge " + q(d / "s"));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find("merged 3 shards, 24 runs"), std::string::npos) << m.out;
  ASSERT_EQ(furuta("sweep " + kStudy + " --quiet --no-plots -o " + q(d / "l")).exit_code, 0);
  EXPECT_EQ(slurp(d / "s" / "runs.csv"), slurp(d / "l" / "runs.csv"));
  EXPECT_EQ(slurp(d / "s" / "runs.json"), slurp(d / "l" / "runs.json"));

  const CliRun s = furuta("sweep " + kStudy + " --slurm --array-size 6 --partition debug --time 00:10:00 -o " + q(d / "c"));
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string script = slurp(d / "c" / "sweep.sbatch");
  EXPECT_EQ(script.rfind("#!/bin/sh\n", 0), 0u);
  for (const char* line : {"#SBATCH --array=0-5\n", "#SBATCH --partition=debug\n", "#SBATCH --time=00:10:00\n",
                           "--shard \"${SLURM_ARRAY_TASK_ID}/6\" --resume --quiet"})
    EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
  EXPECT_NE(script.find(fs::canonical(kStudy).string()), std::string::npos);
  EXPECT_TRUE(fs::is_directory(d / "c" / "slurm"));
  EXPECT_EQ(furuta("sweep " + kStudy + " --slurm --array-size 25 -o " + q(d / "c2")).exit_code, 2);
}

}  // namespace
}  // namespace furuta::test
