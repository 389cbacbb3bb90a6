#include "furuta/runtime/simulation/simulation_log.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace furuta {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check(const Eigen::VectorXd& v, Eigen::Index n, const char* where, const char* what) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(where) + ": wrong size of " + what + ": expected " +
                                std::to_string(n) + ", got " + std::to_string(v.size()));
}

void put(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  out += buf;
}

std::vector<std::string> input_names(int nu, const char* suffix) {
  std::vector<std::string> n;
  for (int i = 0; i < nu; ++i)
    n.push_back((nu == 1 ? std::string("u") : "u" + std::to_string(i)) + suffix);
  return n;
}

}  // namespace

SimulationLog::SimulationLog(std::vector<std::string> state_names,
                             std::vector<std::string> output_names, int num_inputs)
    : state_names_(std::move(state_names)), output_names_(std::move(output_names)),
      nu_(num_inputs) {
  if (state_names_.empty() || state_names_.size() % 2 != 0)
    throw std::invalid_argument("SimulationLog: the number of states must be even and > 0, got " +
                                std::to_string(state_names_.size()));
  if (nu_ < 1)
    throw std::invalid_argument("SimulationLog: num_inputs must be >= 1, got " +
                                std::to_string(nu_));
}

void SimulationLog::append(LogRow row) {
  constexpr const char* kWhere = "SimulationLog::append";
  const Eigen::Index nx = num_states();
  check(row.x, nx, kWhere, "x");
  if (row.x_hat.size() == 0) row.x_hat = Eigen::VectorXd::Constant(nx, kNaN);
  check(row.x_hat, nx, kWhere, "x_hat");
  check(row.y, num_outputs(), kWhere, "y");
  check(row.u, nu_, kWhere, "u");
  check(row.u_applied, nu_, kWhere, "u_applied");
  rows_.push_back(std::move(row));
}

void SimulationLog::set_final(double t, const Eigen::VectorXd& x) {
  check(x, num_states(), "SimulationLog::set_final", "x");
  final_t_ = t;
  final_x_ = x;
}

Eigen::VectorXd SimulationLog::final_state() const {
  if (final_x_.size() > 0) return final_x_;
  if (!rows_.empty()) return rows_.back().x;
  return Eigen::VectorXd();
}

std::vector<std::string> SimulationLog::csv_header() const {
  std::vector<std::string> h{"t"};
  for (const std::string& s : state_names_) h.push_back(s);
  for (const std::string& s : state_names_) h.push_back(s + "_hat");
  for (const std::string& s : output_names_) h.push_back(s);
  for (const std::string& s : input_names(nu_, "")) h.push_back(s);
  for (const std::string& s : input_names(nu_, "_applied")) h.push_back(s);
  h.push_back("mode");
  h.push_back("energy");
  h.push_back("potential");
  return h;
}

std::string SimulationLog::csv() const {
  std::string out;
  const std::vector<std::string> header = csv_header();
  for (std::size_t i = 0; i < header.size(); ++i) out += (i ? "," : "") + header[i];
  out += '\n';
  for (const LogRow& r : rows_) {
    put(out, r.t);
    for (const Eigen::VectorXd* v : {&r.x, &r.x_hat, &r.y, &r.u, &r.u_applied})
      for (Eigen::Index i = 0; i < v->size(); ++i) {
        out += ',';
        put(out, (*v)[i]);
      }
    out += ',' + std::to_string(r.mode) + ',';
    put(out, r.energy);
    out += ',';
    put(out, r.potential);
    out += '\n';
  }
  return out;
}

void SimulationLog::write_csv(const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("SimulationLog::write_csv: cannot open " + path);
  f << csv();
  if (!f) throw std::runtime_error("SimulationLog::write_csv: cannot write " + path);
}

double settling_time(const SimulationLog& log, const Eigen::VectorXd& target,
                     const Eigen::VectorXd& band) {
  check(target, log.num_states(), "settling_time", "target");
  check(band, log.num_states(), "settling_time", "band");
  const auto inside = [&](const Eigen::VectorXd& x) {
    return ((x - target).cwiseAbs().array() <= band.array()).all();
  };
  const Eigen::VectorXd xf = log.final_state();
  if (log.size() == 0 || !inside(xf)) return kNaN;
  // Walk back from the end to the last row outside the band.
  const std::vector<LogRow>& rows = log.rows();
  std::size_t first = rows.size();
  while (first > 0 && inside(rows[first - 1].x)) --first;
  if (first == rows.size()) return log.final_time();  // settled only at the end
  return rows[first].t;
}

Eigen::VectorXd max_abs_input(const SimulationLog& log, bool applied) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(log.num_inputs());
  for (const LogRow& r : log.rows())
    m = m.cwiseMax((applied ? r.u_applied : r.u).cwiseAbs());
  return m;
}

Eigen::VectorXd rms_estimation_error(const SimulationLog& log, double from_time) {
  const Eigen::Index nx = log.num_states();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(nx);
  long n = 0;
  for (const LogRow& r : log.rows()) {
    if (r.t < from_time || !r.x_hat.allFinite()) continue;
    sum += (r.x - r.x_hat).cwiseAbs2();
    ++n;
  }
  if (n == 0) return Eigen::VectorXd::Constant(nx, kNaN);
  return (sum / static_cast<double>(n)).cwiseSqrt();
}

double wrap_angle(double theta) {
  double w = std::remainder(theta, 2 * kPi);  // [−π, π]
  if (w <= -kPi) w += 2 * kPi;
  return w;
}

bool stayed_up(const SimulationLog& log, const UprightCriteria& criteria) {
  const int nq = log.num_states() / 2;
  std::vector<int> joints = criteria.joints;
  if (joints.empty())
    for (int j = 1; j < nq; ++j) joints.push_back(j);
  for (int j : joints)
    if (j < 0 || j >= nq)
      throw std::invalid_argument("stayed_up: joint " + std::to_string(j) +
                                  " outside the model's " + std::to_string(nq) + " joints");
  if (log.size() == 0) return false;
  const auto within = [&](const Eigen::VectorXd& x, double lim) {
    for (int j : joints)
      if (!(std::abs(wrap_angle(x[2 * j])) <= lim)) return false;
    return true;
  };
  for (const LogRow& r : log.rows())
    if (!within(r.x, criteria.limit)) return false;
  return within(log.final_state(), criteria.final_window);
}

SimulationSummary summarize(const SimulationLog& log, const SummaryOptions& options) {
  const Eigen::Index nx = log.num_states();
  const Eigen::VectorXd target =
      options.target.size() ? options.target : Eigen::VectorXd::Zero(nx).eval();
  const Eigen::VectorXd band =
      options.band.size() ? options.band : Eigen::VectorXd::Constant(nx, 0.02).eval();
  SimulationSummary s;
  s.settling_time = settling_time(log, target, band);
  s.max_abs_u = max_abs_input(log, false);
  s.max_abs_u_applied = max_abs_input(log, true);
  s.rms_estimation_error = rms_estimation_error(log, options.rms_from);
  s.stayed_up = stayed_up(log, options.upright);
  s.final_state = log.final_state();
  s.stop_reason = log.stop_reason();
  s.completed = s.stop_reason.empty();
  s.stayed_up = s.stayed_up && s.completed;
  return s;
}

}  // namespace furuta
