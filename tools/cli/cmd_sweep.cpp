// furuta sweep STUDY [-o DIR] [--threads N] [--resume] [--shard I/N] [--quiet] [--model M]
// furuta sweep STUDY --slurm [--array-size N] [--partition P] [--time T] [-o DIR]
// furuta sweep merge DIR
// Robustness studies: many closed-loop runs over noise, quantisation, sample period, torque
// limit, parameter error and seeds (furuta/tools/sweep/, docs/sweeps.md).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli_common.hpp"
#include "furuta/tools/sweep/run_plan.hpp"
#include "furuta/tools/sweep/sweep_files.hpp"
#include "furuta/tools/sweep/sweep_plots.hpp"

namespace furuta::cli {
namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_stop.store(true);
}

struct Options {
  std::string study, dir, shard, model = "auto", partition, time_limit;
  int threads = 0, array_size = 0;
  bool resume = false, quiet = false, slurm = false, no_plots = false;
  std::string merge_dir;
};

std::pair<int, int> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t a = 0, b = 0;
      const int i = std::stoi(text.substr(0, slash), &a), n = std::stoi(text.substr(slash + 1), &b);
      if (a == slash && b == text.size() - slash - 1 && n >= 1 && i >= 0 && i < n) return {i, n};
    }
  } catch (const std::exception&) {
  }
  throw UsageError("--shard: expected I/N with 0 <= I < N (e.g. 3/8), found '" + text + "'");
}

std::string duration_text(double s) {
  char b[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return b;
}

// "  1234/10000 [#####.....]  123.4 runs/s  ETA 0:01:12" on one terminal line, redrawn.
class Progress {
 public:
  explicit Progress(bool on) : on_(on), start_(std::chrono::steady_clock::now()) {}
  void update(long done, long total) {
    const auto now = std::chrono::steady_clock::now();
    if (first_ < 0) first_ = done, start_ = now;  // the rate of the runs, not of the model's build
    if (!on_) return;
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? double(done - first_) / elapsed : 0;
    const int width = 30, filled = total > 0 ? static_cast<int>(width * done / total) : width;
    std::fprintf(stderr, "\r%8ld/%ld [%s%s] %8.1f runs/s  ETA %s ", done, total, std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), rate,
                 rate > 0 ? duration_text(double(total - done) / rate).c_str() : "?");
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_, drawn_ = false;
  long first_ = -1;
  std::chrono::steady_clock::time_point start_, last_{};
};

sweep::ModelBackend backend(const std::string& m) {
  if (m == "auto") return sweep::ModelBackend::kAuto;
  if (m == "compiled") return sweep::ModelBackend::kCompiled;
  if (m == "interpreted") return sweep::ModelBackend::kInterpreted;
  throw UsageError("--model: expected auto, compiled or interpreted, found '" + m + "'");
}

void print_results(const sweep::Study& s, const std::vector<sweep::RunRow>& rows, const std::vector<std::string>& written) {
  long k = 0;
  for (const sweep::RunRow& r : rows) k += r.success;
  const auto [lo, hi] = sweep::wilson_interval(k, static_cast<long>(rows.size()));
  std::printf("%s: %ld of %zu runs succeeded (%.1f %%, 95 %% interval %.1f-%.1f %%)\n", s.name.c_str(), k, rows.size(),
              rows.empty() ? 0.0 : 100.0 * double(k) / double(rows.size()), 100 * lo, 100 * hi);
  std::fputs(sweep::success_table(s, rows).c_str(), stdout);
  for (const std::string& f : written) std::printf("wrote %s\n", f.c_str());
}

std::string self_path() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("furuta") : p.string();
}

// The study; a file that cannot be read is bad input too (exit 2).
sweep::Study load(const std::string& path) {
  try {
    return sweep::load_study(path);
  } catch (const SpecError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
}

int run(const Options& o) {
  const sweep::Study study = load(o.study);
  const std::string dir = o.dir.empty() ? study.name : o.dir;
  const int threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  if (o.slurm) {
    if (!o.shard.empty()) throw UsageError("--slurm writes the job array of every shard: leave out --shard");
    const int n = o.array_size > 0 ? o.array_size : 4;
    if (n > sweep::num_runs(study))
      throw UsageError("--array-size: " + std::to_string(n) + " shards for " + std::to_string(sweep::num_runs(study)) +
                       " runs; expected at most one shard per run");
    const std::string script = sweep::sbatch_script(study, self_path(), dir, n, o.threads > 0 ? o.threads : 1,
                                                    o.partition, o.time_limit);
    write_files_atomically(dir, {{"sweep.sbatch", script}});
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(dir) / "slurm", ec);
    std::printf("wrote %s/sweep.sbatch: %ld runs in %d array tasks\nsubmit:  sbatch %s/sweep.sbatch\nthen:    furuta sweep merge %s\n",
                dir.c_str(), sweep::num_runs(study), n, dir.c_str(), dir.c_str());
    return 0;
  }
  sweep::SweepOptions so;
  so.dir = dir;
  so.threads = threads;
  so.resume = o.resume;
  if (!o.shard.empty()) so.shard = parse_shard(o.shard);
  so.backend = backend(o.model);
  so.plots = !o.no_plots;
  Progress progress(!o.quiet && ::isatty(STDERR_FILENO));
  so.progress = [&progress](long done, long total) { progress.update(done, total); };
  so.stop = &g_stop;
  const auto start = std::chrono::steady_clock::now();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  sweep::SweepReport rep;
  try {
    rep = sweep::run_sweep(study, so);
  } catch (const sweep::SweepError& e) {
    progress.finish();
    throw UsageError(e.what());
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& w : rep.warnings) std::fprintf(stderr, "furuta: warning: %s\n", w.c_str());
  if (!rep.complete) {
    std::fprintf(stderr, "furuta: interrupted: %ld of %ld runs done and kept in %s; --resume continues\n",
                 rep.resumed + rep.ran, rep.total, dir.c_str());
    return 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT);
  }
  if (rep.ran == 0 && rep.rows.empty()) {
    if (!o.quiet) std::printf("%s: already complete in %s (%ld runs)\n", study.name.c_str(), dir.c_str(), rep.total);
    return 0;
  }
  if (!o.quiet) {
    std::printf("%ld runs (%ld resumed) in %.1f s (%.1f s building the model and the controller): %.1f runs/s on %d threads, %s model\n",
                rep.total, rep.resumed, seconds, rep.setup_seconds, double(rep.ran) / std::max(seconds - rep.setup_seconds, 1e-9),
                threads, rep.backend.c_str());
    if (so.shard) {
      for (const std::string& f : rep.written) std::printf("wrote %s\n", f.c_str());
    } else {
      print_results(study, rep.rows, rep.written);
    }
  }
  return 0;
}

int merge(const Options& o) {
  sweep::MergeReport rep;
  try {
    rep = sweep::merge_shards(o.merge_dir, !o.no_plots);
  } catch (const sweep::SweepError& e) {
    throw UsageError(e.what());
  }
  for (const std::string& w : rep.warnings) std::fprintf(stderr, "furuta: warning: %s\n", w.c_str());
  std::printf("merged %d shards, %ld runs\n", rep.shards, rep.runs);
  if (!o.quiet) print_results(rep.study, rep.rows, rep.written);
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a robustness study: closed-loop runs over the axes of a study file (sensor noise, encoder counts, sample "
      "period, actuator noise, torque limit, spec parameters, initial state) and seeds, on every core, with results "
      "as CSV + JSON, a summary and pictures (docs/sweeps.md)");
  cmd->add_option("STUDY", o->study, "Study file (YAML)");
  cmd->add_option("-o,--output", o->dir, "Results folder (default: the study's name)");
  cmd->add_option("--threads", o->threads, "Worker threads (default: the number of cores)")->check(CLI::Range(1, 1024));
  cmd->add_flag("--resume", o->resume, "Continue an interrupted run of the same study in the folder");
  cmd->add_option("--shard", o->shard, "Run only shard I of N (runs with index = I mod N), e.g. 3/8");
  cmd->add_flag("--quiet", o->quiet, "No progress bar and no summary");
  cmd->add_option("--model", o->model,
                  "Dynamics: compiled (the generated C++ built by the host compiler), interpreted, or auto (compiled "
                  "when a compiler works)");
  cmd->add_flag("--no-plots", o->no_plots, "Do not draw the pictures");
  cmd->add_flag("--slurm", o->slurm, "Write DIR/sweep.sbatch, a Slurm job array of the study's shards, instead of running");
  cmd->add_option("--array-size", o->array_size, "Shards of the Slurm job array (default 4)")->check(CLI::Range(1, 100000));
  cmd->add_option("--partition", o->partition, "Slurm partition (default: the cluster's)");
  cmd->add_option("--time", o->time_limit, "Slurm time limit per task, e.g. 01:00:00 (default: the partition's)");
  CLI::App* m = cmd->add_subcommand("merge", "Combine the shards in DIR/shards into DIR's results, as one local run writes them");
  m->add_option("DIR", o->merge_dir, "Results folder of the shards")->required();
  m->add_flag("--no-plots", o->no_plots, "Do not draw the pictures");
  m->callback([o] { exit_code() = run_guarded([o] { return merge(*o); }); });
  cmd->callback([o, cmd, m] {
    if (m->parsed()) return;
    if (o->study.empty()) {
      exit_code() = run_guarded([] () -> int { throw UsageError("sweep: expected a STUDY file (or: furuta sweep merge DIR)"); });
      return;
    }
    exit_code() = run_guarded([o] { return run(*o); });
  });
}

}  // namespace furuta::cli
