// A study run into a results folder, locally or as one shard of many, with a journal that
// survives an interruption; merging shards; the Slurm job-array script.
//
// Folder layout (DIR):
//   runs.csv, runs.json, summary.csv, plots/   the results (results.hpp, sweep_plots.hpp)
//   runs.partial.csv                           the journal of an unfinished local run
//   shards/shard-I-of-N.csv, .json             a finished shard: its rows, and the sidecar with
//                                              the shard's number and the study's description
//   shards/shard-I-of-N.partial.csv            the journal of an unfinished shard
//   sweep.sbatch, slurm/                        the job-array script and its tasks' logs
// A journal starts with "# furuta sweep journal study=<hash> backend=<b> part=<I/N or all>
// runs=<n>" and the CSV header; each finished run appends its row (one write, flushed), in
// the order runs finish. On resume the rows read back are kept (a last line cut short is
// dropped) and only the other runs are done; when every run of the part is there, the
// results are written (each to a temporary file, then renamed) and the journal removed.
// Rows are the same text whichever thread or process computed them (results.hpp), so the
// results do not depend on the threads, the order or the interruptions.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "furuta/tools/sweep/results.hpp"
#include "furuta/tools/sweep/study.hpp"
#include "furuta/tools/sweep/study_runner.hpp"

namespace furuta::sweep {

/// Bad input found while running or merging (a folder of another study, missing shards, …):
/// the furuta command exits 2 on it.
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SweepOptions {
  std::string dir;
  int threads = 1;
  bool resume = false;
  std::optional<std::pair<int, int>> shard;  ///< (I, N)
  ModelBackend backend = ModelBackend::kAuto;
  bool plots = true;  ///< draw the pictures of a finished local run
  /// Called after each finished run with (runs done in this part, runs in this part).
  std::function<void(long, long)> progress;
  /// When set, no further run starts (Ctrl-C); finished runs stay in the journal.
  const std::atomic<bool>* stop = nullptr;
};

struct SweepReport {
  long total = 0;         ///< runs of this part (the study, or the shard)
  long resumed = 0;       ///< rows found in the journal
  long ran = 0;           ///< runs done now
  bool complete = false;  ///< every run of the part is done and the results are written
  std::string backend;
  double setup_seconds = 0;           ///< building the model and the nominal design (wall)
  std::vector<std::string> written;   ///< files written
  std::vector<std::string> warnings;  ///< e.g. a plot gnuplot could not draw
  std::vector<RunRow> rows;           ///< every row, when complete (empty for a finished part found as it was)
};

/// Runs the study (or its shard) into options.dir. Without `resume`, a folder that already
/// holds a journal or results of this part is refused; with it, a journal of another study or
/// backend is refused (with ModelBackend::kAuto the journal's backend is used), and finished
/// results are left as they are (nothing to do). A stop requested while the model is being
/// built returns before anything is written.
/// @throws SweepError, SpecError, std::runtime_error.
SweepReport run_sweep(const Study& study, const SweepOptions& options);

struct MergeReport {
  int shards = 0;
  long runs = 0;
  std::vector<std::string> written, warnings;
  std::vector<RunRow> rows;
  Study study;  ///< the shards' study, read again from its file
};
/// Combines DIR/shards/* into DIR's results, equal byte for byte to a local run's. Refuses
/// (SweepError, nothing written) shards of different studies or partitions, missing or
/// unfinished shards, duplicated or misplaced runs, and a study file changed since.
MergeReport merge_shards(const std::string& dir, bool plots = true);

/// The sbatch script of a job array running the study's shards: one task per shard, each
/// `furuta sweep STUDY --shard $SLURM_ARRAY_TASK_ID/N --resume --quiet -o DIR --threads T`
/// (absolute paths), logs in DIR/slurm/shard-%a.log. partition/time empty = Slurm's defaults.
std::string sbatch_script(const Study& study, const std::string& furuta, const std::string& dir, int array_size,
                          int threads, const std::string& partition, const std::string& time_limit);

/// The file name of shard I of N: "shard-I-of-N".
std::string shard_name(int shard, int count);

}  // namespace furuta::sweep
