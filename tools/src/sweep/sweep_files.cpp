// Running a study into its folder, resuming, merging shards, the Slurm script; see
// sweep_files.hpp.
#include "furuta/tools/sweep/sweep_files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "furuta/tools/atomic_files.hpp"
#include "furuta/tools/sweep/run_plan.hpp"
#include "furuta/tools/sweep/sweep_plots.hpp"
#include "run_process.hpp"

namespace furuta::sweep {
namespace fs = std::filesystem;
namespace {

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw SweepError("cannot read " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes the files all or none (atomic_files.hpp); a failure is the user's folder's.
void write_all(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<std::pair<std::string, std::string>> named;
  for (const auto& [path, text] : files) named.emplace_back(path.string(), text);
  try {
    write_files_atomically("", named);
  } catch (const OutputError& e) {
    throw SweepError(e.what());
  }
}

std::string part_text(const std::optional<std::pair<int, int>>& shard) {
  return shard ? std::to_string(shard->first) + "/" + std::to_string(shard->second) : "all";
}

std::string journal_first_line(const Study& s, const std::string& backend, const std::optional<std::pair<int, int>>& shard,
                               long runs) {
  return "# furuta sweep journal study=" + study_hash(s) + " backend=" + backend + " part=" + part_text(shard) +
         " runs=" + std::to_string(runs);
}

// The rows of a journal or results file after its header line(s); a last line without its
// newline is dropped, and the file is cut there when `truncate`.
std::vector<RunRow> read_rows(const fs::path& p, std::size_t skip, std::size_t num_axes, bool truncate) {
  const std::string text = read_all(p);
  std::vector<RunRow> rows;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      if (truncate) fs::resize_file(p, pos);
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    ++line_no;
    if (line_no > skip) {
      try {
        rows.push_back(parse_row(line, num_axes));
      } catch (const std::invalid_argument& e) {
        throw SweepError(p.string() + ":" + std::to_string(line_no) + ": error: a result row: " + e.what());
      }
    }
    pos = nl + 1;
  }
  return rows;
}

// The second line of a journal, after checking the first against this study.
void check_journal(const fs::path& p, const std::string& expected_first) {
  std::ifstream in(p);
  std::string first;
  std::getline(in, first);
  if (first != expected_first)
    throw SweepError(p.string() + ":1: error: journal: expected '" + expected_first + "' (this study, backend and part), found '" +
                     first + "'; it is another study's or another backend's: use another -o");
}

void sort_by_run(std::vector<RunRow>& rows) {
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.index < b.index; });
}

}  // namespace

std::string shard_name(int shard, int count) { return "shard-" + std::to_string(shard) + "-of-" + std::to_string(count); }

SweepReport run_sweep(const Study& study, const SweepOptions& o) {
  const fs::path dir(o.dir);
  std::vector<RunPoint> runs = plan_runs(study);
  if (o.shard) runs = shard_runs(runs, o.shard->first, o.shard->second);
  const fs::path base = o.shard ? dir / "shards" / shard_name(o.shard->first, o.shard->second) : dir / "runs";
  const fs::path journal = base.string() + ".partial.csv", result = base.string() + ".csv";
  SweepReport rep;
  rep.total = static_cast<long>(runs.size());
  std::error_code ec;
  if (fs::exists(result, ec)) {
    if (!o.resume)
      throw SweepError(result.string() + ": the results of this study are already there; --resume accepts them, "
                       "or choose another -o");
    rep.complete = true;
    rep.resumed = rep.total;
    return rep;
  }
  if (fs::exists(journal, ec) && !o.resume)
    throw SweepError(journal.string() + ": an unfinished run of this folder; --resume continues it, or choose another -o");

  // A journal's runs were made with its backend: with --model auto the rest are too (a
  // machine without a compiler may have started what one with a compiler resumes).
  ModelBackend backend = o.backend;
  if (backend == ModelBackend::kAuto && fs::exists(journal, ec)) {
    std::ifstream in(journal);
    std::string first;
    std::getline(in, first);
    if (first.find(" backend=compiled ") != std::string::npos) backend = ModelBackend::kCompiled;
    if (first.find(" backend=interpreted ") != std::string::npos) backend = ModelBackend::kInterpreted;
  }
  const auto setup_start = std::chrono::steady_clock::now();
  const StudyRunner runner(study, backend);
  rep.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();
  // Stopped while the model was built (Ctrl-C or scancel reach the compiler too, and auto
  // would then fall back to the interpreter): nothing is started, nothing written.
  if (o.stop && o.stop->load()) return rep;
  rep.backend = runner.backend();
  const std::string first = journal_first_line(study, rep.backend, o.shard, rep.total);
  std::vector<RunRow> rows;
  if (fs::exists(journal, ec)) {
    check_journal(journal, first);
    rows = read_rows(journal, 2, study.axes.size(), /*truncate=*/true);
  }
  std::set<long> done;
  for (const RunRow& r : rows) done.insert(r.index);
  rep.resumed = static_cast<long>(done.size());
  std::vector<RunPoint> todo;
  for (const RunPoint& r : runs)
    if (!done.count(r.index)) todo.push_back(r);

  fs::create_directories(journal.parent_path(), ec);
  std::FILE* j = std::fopen(journal.c_str(), "ab");
  if (!j) throw SweepError("cannot write " + journal.string());
  if (std::ftell(j) == 0) {
    const std::string head = first + "\n" + csv_header(study) + "\n";
    std::fwrite(head.data(), 1, head.size(), j);
    std::fflush(j);
  }
  const std::atomic<bool> never{false};
  long finished = rep.resumed;
  if (o.progress) o.progress(finished, rep.total);
  try {
    rep.ran = run_parallel(runner, todo, o.threads, o.stop ? *o.stop : never, [&](const RunOutcome& out) {
      const std::string line = csv_row(out) + "\n";
      std::fwrite(line.data(), 1, line.size(), j);
      std::fflush(j);
      rows.push_back(parse_row(line.substr(0, line.size() - 1), study.axes.size()));
      ++finished;
      if (o.progress) o.progress(finished, rep.total);
    });
  } catch (...) {
    std::fclose(j);
    throw;
  }
  std::fclose(j);
  if (static_cast<long>(rows.size()) < rep.total) return rep;  // stopped: the journal keeps them
  sort_by_run(rows);  // finished in any order; the summary and pictures read them in run order

  std::vector<std::pair<fs::path, std::string>> files{{result, runs_csv(study, rows)}};
  const std::string sidecar = sidecar_json(study, rep.backend);
  if (o.shard) {
    nlohmann::ordered_json s;
    s["shard"] = o.shard->first;
    s["shards"] = o.shard->second;
    s["runs_in_shard"] = rep.total;
    s["complete"] = true;
    s["results"] = nlohmann::ordered_json::parse(sidecar);
    files.emplace_back(base.string() + ".json", s.dump(2) + "\n");
  } else {
    files.emplace_back(dir / "runs.json", sidecar);
    files.emplace_back(dir / "summary.csv", summary_csv(study, rows));
  }
  write_all(files);
  fs::remove(journal, ec);
  for (const auto& f : files) rep.written.push_back(f.first.string());
  rep.complete = true;
  rep.rows = rows;
  if (!o.shard && o.plots) {
    try {
      for (const std::string& p : draw_plots(study, rows, (dir / "plots").string())) rep.written.push_back(p);
    } catch (const std::exception& e) {
      rep.warnings.push_back(std::string("no plots: ") + e.what());
    }
  }
  return rep;
}

MergeReport merge_shards(const std::string& dir_text, bool plots) {
  const fs::path dir(dir_text), shards = dir / "shards";
  std::error_code ec;
  if (!fs::is_directory(shards, ec))
    throw SweepError(shards.string() + ": no shards here (furuta sweep STUDY --shard I/N -o " + dir_text + " writes them)");
  const std::regex name(R"(shard-(\d+)-of-(\d+)\.(json|partial\.csv))");
  std::map<int, fs::path> sidecars;
  std::map<int, std::string> partial;
  int count = -1;
  std::string count_from;
  std::vector<fs::path> entries;
  for (const fs::directory_entry& e : fs::directory_iterator(shards)) entries.push_back(e.path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    std::smatch m;
    const std::string f = p.filename().string();
    if (!std::regex_match(f, m, name)) continue;
    const int i = std::stoi(m[1]), n = std::stoi(m[2]);
    if (count < 0) count = n, count_from = f;
    if (n != count)
      throw SweepError(p.string() + ": a shard of " + std::to_string(n) + ", but " + count_from + " is of " +
                       std::to_string(count) + ": shards of different partitions (remove one set)");
    if (m[3] == "json") sidecars[i] = p;
    else partial[i] = p.string();
  }
  if (count < 0) throw SweepError(shards.string() + ": no shard files (shard-I-of-N.json)");
  std::vector<std::string> missing;
  for (int i = 0; i < count; ++i)
    if (!sidecars.count(i))
      missing.push_back(shard_name(i, count) + (partial.count(i) ? " (unfinished: rerun it with --resume)" : " (never run)"));
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw SweepError(shards.string() + ": missing " + std::to_string(missing.size()) + " of " + std::to_string(count) +
                     " shards: " + list);
  }
  nlohmann::ordered_json results;
  std::string results_from;
  for (const auto& [i, p] : sidecars) {
    nlohmann::ordered_json s;
    try {
      s = nlohmann::ordered_json::parse(read_all(p));
    } catch (const nlohmann::json::exception& e) {
      throw SweepError(p.string() + ": error: expected a shard's JSON sidecar: " + e.what());
    }
    if (!s.contains("results") || !s.contains("shard") || !s.contains("complete") || s["complete"] != true ||
        s["shard"] != i || s["shards"] != count)
      throw SweepError(p.string() + ": error: expected the sidecar of a finished " + shard_name(i, count));
    if (results.is_null()) results = s["results"], results_from = p.filename().string();
    else if (s["results"] != results)
      throw SweepError(p.string() + ": error: another study than " + results_from + "'s (study hash " +
                       s["results"]["study"]["hash"].dump() + " against " + results["study"]["hash"].dump() +
                       ", backend " + s["results"]["model_backend"].dump() + " against " + results["model_backend"].dump() + ")");
  }
  const std::string study_file = results["study"]["file"].get<std::string>();
  Study study;
  try {
    study = load_study(study_file);
  } catch (const std::exception& e) {
    throw SweepError("the shards' study " + study_file + " cannot be read: " + e.what());
  }
  if (study_hash(study) != results["study"]["hash"].get<std::string>())
    throw SweepError(study_file + ": changed since the shards ran (study hash " + study_hash(study) + ", the shards' " +
                     results["study"]["hash"].get<std::string>() + ")");
  const std::vector<RunPoint> all = plan_runs(study);
  std::vector<RunRow> rows;
  std::map<long, std::string> owner;
  for (const auto& [i, p] : sidecars) {
    const fs::path csv = fs::path(p).replace_extension(".csv");
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    if (header != csv_header(study))
      throw SweepError(csv.string() + ":1: error: expected the header '" + csv_header(study) + "', found '" + header + "'");
    const std::vector<RunRow> part = read_rows(csv, 1, study.axes.size(), false);
    for (const RunRow& r : part) {
      if (r.index % count != i || r.index >= static_cast<long>(all.size()))
        throw SweepError(csv.string() + ": error: run " + std::to_string(r.index) + " does not belong to " + shard_name(i, count));
      const auto [it, fresh] = owner.emplace(r.index, csv.filename().string());
      if (!fresh) throw SweepError(csv.string() + ": error: run " + std::to_string(r.index) + " duplicated (also in " + it->second + ")");
      rows.push_back(r);
    }
    const long expected = static_cast<long>(shard_runs(all, i, count).size());
    if (static_cast<long>(part.size()) != expected)
      throw SweepError(csv.string() + ": error: expected " + std::to_string(expected) + " runs, found " + std::to_string(part.size()));
  }
  sort_by_run(rows);
  MergeReport rep;
  rep.shards = count;
  rep.runs = static_cast<long>(rows.size());
  const std::vector<std::pair<fs::path, std::string>> files{{dir / "runs.csv", runs_csv(study, rows)},
                                                             {dir / "runs.json", results.dump(2) + "\n"},
                                                             {dir / "summary.csv", summary_csv(study, rows)}};
  write_all(files);
  for (const auto& f : files) rep.written.push_back(f.first.string());
  rep.rows = rows;
  rep.study = study;
  if (plots) {
    try {
      for (const std::string& p : draw_plots(study, rows, (dir / "plots").string())) rep.written.push_back(p);
    } catch (const std::exception& e) {
      rep.warnings.push_back(std::string("no plots: ") + e.what());
    }
  }
  return rep;
}

std::string sbatch_script(const Study& study, const std::string& furuta, const std::string& dir, int array_size,
                          int threads, const std::string& partition, const std::string& time_limit) {
  std::error_code ec;
  const std::string exe = fs::weakly_canonical(furuta, ec).string();
  const std::string study_file = fs::weakly_canonical(study.source_path, ec).string();
  const std::string out = fs::weakly_canonical(fs::absolute(dir), ec).string();
  std::ostringstream s;
  s << "#!/bin/sh\n"
    << "# The study " << study.name << " (" << num_runs(study) << " runs) as a Slurm job array of " << array_size
    << " shards.\n"
    << "# Submit: sbatch " << shell_quote(out + "/sweep.sbatch") << "\n"
    << "# A failed or cancelled task resumes where it stopped: sbatch --array=I " << shell_quote(out + "/sweep.sbatch") << "\n"
    << "# When every task has finished: " << shell_quote(exe) << " sweep merge " << shell_quote(out) << "\n"
    << "#SBATCH --job-name=furuta-" << study.name << "\n"
    << "#SBATCH --array=0-" << array_size - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << threads << "\n"
    << "#SBATCH --output=" << out << "/slurm/shard-%a.log\n";
  if (!partition.empty()) s << "#SBATCH --partition=" << partition << "\n";
  if (!time_limit.empty()) s << "#SBATCH --time=" << time_limit << "\n";
  s << "exec " << shell_quote(exe) << " sweep " << shell_quote(study_file) << " --shard \"${SLURM_ARRAY_TASK_ID}/"
    << array_size << "\" --resume --quiet --threads \"${SLURM_CPUS_PER_TASK:-" << threads << "}\" -o "
    << shell_quote(out) << "\n";
  return s.str();
}

}  // namespace furuta::sweep
