// The pictures of a study's results; see sweep_plots.hpp.
#include "furuta/tools/sweep/sweep_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "furuta/tools/studies/plot.hpp"

namespace furuta::sweep {
namespace {

constexpr int kBins = 8;

std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// The categories of an axis: its grid values, or kBins bins of its range; `of` maps a value
// to its category.
struct Categories {
  std::vector<std::string> labels;
  std::vector<double> centres;
  int of(double v) const {
    if (!binned) return static_cast<int>(std::lower_bound(values.begin(), values.end(), v) - values.begin());
    double u = log ? (std::log(v) - std::log(lo)) / (std::log(hi) - std::log(lo)) : (v - lo) / (hi - lo);
    return std::clamp(static_cast<int>(u * kBins), 0, kBins - 1);
  }
  bool binned = false, log = false;
  double lo = 0, hi = 1;
  std::vector<double> values;
};

Categories categories(const Study& s, int axis) {
  Categories c;
  const Axis& a = s.axes[static_cast<std::size_t>(axis)];
  if (s.sampling == Sampling::kGrid || !a.has_range) {
    c.values = a.values;
    std::sort(c.values.begin(), c.values.end());
    c.values.erase(std::unique(c.values.begin(), c.values.end()), c.values.end());
    for (double v : c.values) c.labels.push_back(g(v)), c.centres.push_back(v);
    return c;
  }
  c.binned = true;
  c.log = a.log_scale;
  c.lo = a.from;
  c.hi = a.to;
  for (int k = 0; k < kBins; ++k) {
    auto at = [&](double u) { return c.log ? std::exp(std::log(c.lo) + u * (std::log(c.hi) - std::log(c.lo))) : c.lo + u * (c.hi - c.lo); };
    c.labels.push_back(g(at(double(k) / kBins)) + "-" + g(at(double(k + 1) / kBins)));
    c.centres.push_back(at((k + 0.5) / kBins));
  }
  return c;
}

int axis_index(const Study& s, const std::string& name) {
  for (std::size_t j = 0; j < s.axes.size(); ++j)
    if (s.axes[j].name == name) return static_cast<int>(j);
  return -1;
}

std::string tics(const Categories& c) {
  std::string t = "(";
  for (std::size_t k = 0; k < c.labels.size(); ++k) t += (k ? ", " : "") + gnuplot_quoted(c.labels[k]) + " " + std::to_string(k);
  return t + ")";
}

std::string terminal(const std::string& file, int w, int h) {
  const bool svg = file.size() > 4 && file.substr(file.size() - 4) == ".svg";
  return svg ? "set terminal svg size " + std::to_string(w) + "," + std::to_string(h) +
                   " dynamic noenhanced font 'sans,10' background rgb 'white'\n"
             : "set terminal pngcairo size " + std::to_string(w) + "," + std::to_string(h) +
                   " noenhanced font 'sans,10' background rgb 'white'\n";
}

// The categories of axis `axis`, or, when the plot has no such axis (−1), one category named
// `label` that every run falls in.
Categories categories_or_one(const Study& s, int axis, const std::string& label) {
  return axis >= 0 ? categories(s, axis) : Categories{{label}, {0}, false, false, 0, 1, {0}};
}

// The success map's counts: for each (facet, x, y) category, (successes, runs), other axes
// pooled. Used by the picture and by the text table alike.
struct SuccessGrid {
  int xi, yi, fi;
  Categories cx, cy, cf;
  std::map<std::tuple<int, int, int>, std::pair<long, long>> cells;
};

SuccessGrid success_grid(const Study& s, const std::vector<RunRow>& rows) {
  const int xi = axis_index(s, s.plot.x), yi = axis_index(s, s.plot.y), fi = axis_index(s, s.plot.facet);
  SuccessGrid g{xi, yi, fi, categories(s, xi), categories_or_one(s, yi, ""), categories_or_one(s, fi, ""), {}};
  auto at = [](const Categories& c, int axis, const RunRow& r) {
    return axis >= 0 ? c.of(r.values[static_cast<std::size_t>(axis)]) : 0;
  };
  for (const RunRow& r : rows) {
    auto& c = g.cells[{at(g.cf, fi, r), at(g.cx, xi, r), at(g.cy, yi, r)}];
    c.first += r.success;
    c.second += 1;
  }
  return g;
}

std::string success_map(const Study& s, const std::vector<RunRow>& rows, const std::string& file) {
  const SuccessGrid grid = success_grid(s, rows);
  const int yi = grid.yi, fi = grid.fi;
  const Categories &cx = grid.cx, &cy = grid.cy, &cf = grid.cf;
  const auto& cells = grid.cells;
  // Cells of equal size say their rate; otherwise successes/runs.
  long cell_n = -1;
  bool same_n = true;
  for (const auto& [key, c] : cells) {
    if (cell_n >= 0 && c.second != cell_n) same_n = false;
    cell_n = c.second;
  }
  const int nf = static_cast<int>(cf.labels.size());
  const int w = std::max(520, 160 + nf * (100 + 62 * static_cast<int>(cx.labels.size())));
  const int h = 170 + 46 * static_cast<int>(cy.labels.size());
  std::ostringstream gp;
  gp << "# The success rate of the study " << s.name << ": drawn by furuta sweep\n"
     << terminal(file, w, h) << "set output " << gnuplot_quoted(file) << "\n"
     << "set palette defined (0 '#b2182b', 0.5 '#f7f7f7', 1 '#1a9850')\nset cbrange [0:100]\n"
     << "set cblabel 'success [%]'\nunset key\nset tics scale 0\n"
     << "set xlabel " << gnuplot_quoted(s.plot.x) << "\nset ylabel " << gnuplot_quoted(yi >= 0 ? s.plot.y : "") << "\n"
     << "set xtics " << tics(cx) << "\nset ytics " << tics(cy) << "\n"
     << "set xrange [-0.5:" << cx.labels.size() - 0.5 << "]\nset yrange [-0.5:" << cy.labels.size() - 0.5 << "]\n";
  for (int f = 0; f < nf; ++f) {
    gp << "$cells" << f << " << EOD\n";
    for (int y = 0; y < static_cast<int>(cy.labels.size()); ++y) {
      for (int x = 0; x < static_cast<int>(cx.labels.size()); ++x) {
        const auto it = cells.find({f, x, y});
        if (it == cells.end()) continue;
        const auto [k, n] = it->second;
        char label[48];
        if (same_n) std::snprintf(label, sizeof label, "%.0f%%", 100.0 * double(k) / double(n));
        else std::snprintf(label, sizeof label, "%ld/%ld", k, n);
        gp << x << " " << y << " " << 100.0 * double(k) / double(n) << " \"" << label << "\"\n";
      }
    }
    gp << "EOD\n";
  }
  const std::string title = "Success rate: " + s.name + (same_n ? " (" + std::to_string(cell_n) + " runs per cell)" : " (successes/runs)");
  gp << "set multiplot layout 1," << nf << " title " << gnuplot_quoted(title) << " font ',12'\n";
  for (int f = 0; f < nf; ++f) {
    gp << "set title " << gnuplot_quoted(fi >= 0 ? s.plot.facet + " = " + cf.labels[static_cast<std::size_t>(f)] : "") << "\n";
    if (f + 1 < nf) gp << "unset colorbox\n";
    else gp << "set colorbox\n";
    // Each cell a square coloured by its rate, with the rate and the number of runs on it.
    gp << "plot $cells" << f << " using 1:2:(0.5):(0.5):3 with boxxy fc palette fs solid 1.0 border lc rgb '#ffffff', "
       << "'' using 1:2:4 with labels font ',9'\n";
  }
  return gp.str() + "unset multiplot\n";
}

std::string times(const Study& s, const std::vector<RunRow>& rows, const std::string& file) {
  const bool swing = s.controller != ControllerKind::kBalance;
  const std::string what = swing ? "catch time" : "settling time";
  const int xi = axis_index(s, s.plot.x);
  const Categories cx = categories_or_one(s, xi, "all");
  std::vector<std::vector<double>> by(cx.labels.size());
  std::vector<long> totals(cx.labels.size(), 0);
  std::vector<double> all;
  for (const RunRow& r : rows) {
    const int k = xi >= 0 ? cx.of(r.values[static_cast<std::size_t>(xi)]) : 0;
    ++totals[static_cast<std::size_t>(k)];
    const double t = swing ? (r.caught ? r.catch_time : NAN) : r.settling_time;
    if (std::isnan(t)) continue;
    by[static_cast<std::size_t>(k)].push_back(t);
    all.push_back(t);
  }
  const double t_max = all.empty() ? s.duration : *std::max_element(all.begin(), all.end());
  const double width = std::max(t_max, 1e-3) / 30.0;
  std::ostringstream gp;
  gp << "# The " << what << " of the study " << s.name << ": drawn by furuta sweep\n"
     << terminal(file, 1000, 380) << "set output " << gnuplot_quoted(file) << "\n"
     << "set grid lc rgb '#dddddd'\nset border lc rgb '#555555'\n"
     << "set multiplot layout 1,2 title " << gnuplot_quoted(what + ": " + s.name + " (" + std::to_string(all.size()) + " of " +
                                                              std::to_string(rows.size()) + " runs have one)") << " font ',12'\n";
  gp << "$all << EOD\n";
  for (double t : all) gp << t << "\n";
  gp << "EOD\n";
  gp << "set title 'Histogram'\nset xlabel '" << what << " [s]'\nset ylabel 'runs'\nunset key\nset style fill solid 0.6\n"
     << "set boxwidth " << width << " absolute\n"
     << "bin(x) = " << width << " * (floor(x / " << width << ") + 0.5)\n"
     << "plot $all using (bin($1)):(1) smooth frequency with boxes lc rgb '#2166ac'\n";
  gp << "set title 'Reached by t, per " << (xi >= 0 ? s.plot.x : std::string("study")) << "'\nset ylabel 'fraction of runs'\n"
     << "set yrange [0:1.05]\nset key bottom right box opaque font ',9'\n";
  std::string plot = "plot ";
  for (std::size_t k = 0; k < by.size(); ++k) {
    std::vector<double> v = by[k];
    std::sort(v.begin(), v.end());
    gp << "$ecdf" << k << " << EOD\n0 0\n";
    for (std::size_t i = 0; i < v.size(); ++i) gp << v[i] << " " << double(i + 1) / double(std::max(1L, totals[k])) << "\n";
    gp << t_max << " " << double(v.size()) / double(std::max(1L, totals[k])) << "\nEOD\n";
    plot += (k ? ", " : "") + std::string("$ecdf") + std::to_string(k) + " using 1:2 with steps lw 1.5 title " +
            gnuplot_quoted((xi >= 0 ? s.plot.x + " = " : "") + cx.labels[k]);
  }
  gp << plot << "\nunset multiplot\n";
  return gp.str();
}

}  // namespace

std::string success_table(const Study& s, const std::vector<RunRow>& rows) {
  if (axis_index(s, s.plot.x) < 0) return "";
  const SuccessGrid grid = success_grid(s, rows);
  const int yi = grid.yi, fi = grid.fi;
  const Categories &cx = grid.cx, &cy = grid.cy, &cf = grid.cf;
  const auto& cells = grid.cells;
  std::size_t w0 = (yi >= 0 ? s.plot.y.size() : 0), w = 6;
  for (const std::string& l : cy.labels) w0 = std::max(w0, l.size());
  for (const std::string& l : cx.labels) w = std::max(w, l.size() + 1);
  std::ostringstream t;
  for (std::size_t f = 0; f < cf.labels.size(); ++f) {
    t << "success [%]" << (fi >= 0 ? ", " + s.plot.facet + " = " + cf.labels[f] : "") << "; across: " << s.plot.x << "\n";
    const std::string corner = yi >= 0 ? s.plot.y : "";
    t << corner << std::string(w0 - corner.size(), ' ');
    for (const std::string& l : cx.labels) t << std::string(w - l.size(), ' ') << l;
    t << "\n";
    for (std::size_t y = 0; y < cy.labels.size(); ++y) {
      const std::string& l = cy.labels[y];
      t << l << std::string(w0 - l.size(), ' ');
      for (std::size_t x = 0; x < cx.labels.size(); ++x) {
        const auto it = cells.find({int(f), int(x), int(y)});
        std::string v = "-";
        if (it != cells.end()) {
          char b[16];
          std::snprintf(b, sizeof b, "%.0f", 100.0 * double(it->second.first) / double(it->second.second));
          v = b;
        }
        t << std::string(w - v.size(), ' ') << v;
      }
      t << "\n";
    }
  }
  return t.str();
}

std::vector<std::string> draw_plots(const Study& s, const std::vector<RunRow>& rows, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::vector<std::string> written;
  for (const char* ext : {".png", ".svg"}) {
    if (!s.plot.x.empty()) {
      const std::string f = dir + "/success_map" + ext;
      run_gnuplot(success_map(s, rows, f), f);
      written.push_back(f);
    }
    const std::string f = dir + "/times" + ext;
    run_gnuplot(times(s, rows, f), f);
    written.push_back(f);
  }
  return written;
}

}  // namespace furuta::sweep
