// A study's results as files other tools read: one CSV row per run with a JSON sidecar that
// says what the columns are, and a summary per point.
//
// runs.csv: a header, then one row per run in run order. Columns:
//   run, point, replicate, seed                 the run (run_plan.hpp)
//   <axis names>                                the point's values, in the study's order
//   success, held, caught, completed            0 or 1 (study_runner.hpp)
//   catch_time, settling_time                   s ("nan" when there is none)
//   max_abs_u, max_abs_u_applied                N·m
//   rms_est_angles, rms_est_rates               rad, rad/s
//   final_<state>                               x at the end (rad, rad/s)
// Numbers are written with the fewest of 15, 16 or 17 significant digits that read back as the
// same double, so a value read back is the value written and a row's text is the same wherever
// it was computed.
//
// summary.csv: one row per point: point, the axis values, runs, successes, success_rate,
// wilson_low, wilson_high (the Wilson score interval at 95 %, z = 1.959964), and the medians
// over the point's runs of catch_time (caught runs), settling_time (settled runs), max_abs_u
// and rms_est_angles ("nan" where no run has the value).
#pragma once

#include <string>
#include <vector>

#include "furuta/tools/sweep/study.hpp"
#include "furuta/tools/sweep/study_runner.hpp"

namespace furuta::sweep {

/// The header line of runs.csv (without the newline).
std::string csv_header(const Study& s);
/// One row (without the newline).
std::string csv_row(const RunOutcome& o);

/// A row read back: the numbers the summary and the plots use, and the row's text.
struct RunRow {
  long index = -1, point = -1;
  std::vector<double> values;  ///< axis values
  bool success = false, caught = false;
  double catch_time = 0, settling_time = 0, max_abs_u = 0, rms_est_angles = 0;
  std::string text;
};
/// Parses a row of a study with `num_axes` axes; std::invalid_argument naming what is wrong.
RunRow parse_row(const std::string& line, std::size_t num_axes);

/// The Wilson score interval of k successes in n trials at 95 %: [low, high] (0, 1 for n = 0).
std::pair<double, double> wilson_interval(long successes, long trials);

/// runs.csv: the header and the rows, sorted by run index, each followed by a newline.
std::string runs_csv(const Study& s, std::vector<RunRow> rows);
/// summary.csv from the rows (any order).
std::string summary_csv(const Study& s, const std::vector<RunRow>& rows);

/// The sidecar (runs.json): the study (name, file, hash, spec, controller, settings, axes,
/// sampling, success criteria), the backend, the number of runs, and every column of runs.csv
/// with its unit and meaning. Pretty-printed JSON with a final newline.
std::string sidecar_json(const Study& s, const std::string& backend);

}  // namespace furuta::sweep
