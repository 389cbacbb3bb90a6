// The pictures of a study's results, drawn by gnuplot (Debian's gnuplot-nox) as PNG and SVG
// into DIR/plots/, each with its gnuplot script (<file>.gp) so it can be restyled:
//   success_map.{png,svg}  the success rate over the plot's x and y axes (study.hpp,
//                          PlotRequest), one panel per value of its facet axis, runs of the
//                          other axes pooled; each cell says the rate and the number of runs.
//                          Grid axes use their values; a randomly sampled axis is cut into 8
//                          bins (logarithmic for a log range).
//   times.{png,svg}        the distribution of the catch time (swing-up) or the settling time
//                          (balance): a histogram of every run that has one, and the fraction
//                          of runs that have reached it by t, per value of the x axis.
#pragma once

#include <string>
#include <vector>

#include "furuta/tools/sweep/results.hpp"

namespace furuta::sweep {

/// Draws the pictures; returns the files written. @throws std::runtime_error when gnuplot is
/// missing or fails.
std::vector<std::string> draw_plots(const Study& study, const std::vector<RunRow>& rows, const std::string& dir);

/// The success map as text: a table per facet value of the success rate (%, runs of the other
/// axes pooled) with the x axis across and the y axis down; the categories as in the picture.
std::string success_table(const Study& study, const std::vector<RunRow>& rows);

}  // namespace furuta::sweep
