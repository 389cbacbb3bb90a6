#include "furuta/runtime/planning/trajectory.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace furuta {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Interval index k and local s ∈ [0, 1] of time t (clamped).
void locate(const Trajectory& tr, double t, int& k, double& s) {
  const int n = tr.num_intervals();
  if (n == 0) {
    k = 0;
    s = 0;
    return;
  }
  const double tau = std::clamp(t / tr.dt, 0.0, static_cast<double>(n));
  k = std::min(static_cast<int>(std::floor(tau)), n - 1);
  s = tau - k;
}

}  // namespace

void Trajectory::check(const std::string& what) const {
  if (x.empty()) throw std::logic_error(what + ": no knots");
  const std::size_t n1 = x.size();
  if (u.size() != n1)
    throw std::logic_error(what + ": " + std::to_string(u.size()) + " inputs for " +
                           std::to_string(n1) + " knots");
  if (!u_mid.empty() && u_mid.size() + 1 != n1)
    throw std::logic_error(what + ": " + std::to_string(u_mid.size()) + " midpoint inputs for " +
                           std::to_string(n1 - 1) + " intervals");
  if (!xdot.empty() && xdot.size() != n1)
    throw std::logic_error(what + ": " + std::to_string(xdot.size()) + " state derivatives for " +
                           std::to_string(n1) + " knots");
  if (n1 > 1 && !(dt > 0 && std::isfinite(dt))) throw std::logic_error(what + ": dt must be > 0");
  const auto same = [&](const std::vector<Eigen::VectorXd>& v, Eigen::Index size, const char* name) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k].size() != size)
        throw std::logic_error(what + ": " + name + "[" + std::to_string(k) + "] has " +
                               std::to_string(v[k].size()) + " entries, expected " +
                               std::to_string(size));
      if (!v[k].allFinite())
        throw std::logic_error(what + ": " + name + "[" + std::to_string(k) + "] is not finite");
    }
  };
  same(x, x[0].size(), "x");
  same(u, u[0].size(), "u");
  same(u_mid, u[0].size(), "u_mid");
  same(xdot, x[0].size(), "xdot");
}

Eigen::VectorXd Trajectory::input_at(double t) const {
  check();
  int k;
  double s;
  locate(*this, t, k, s);
  if (num_intervals() == 0) return u[0];
  const Eigen::VectorXd& a = u[static_cast<std::size_t>(k)];
  const Eigen::VectorXd& b = u[static_cast<std::size_t>(k) + 1];
  if (u_mid.empty()) return (1 - s) * a + s * b;
  // Lagrange quadratic through s = 0, 1/2, 1.
  const Eigen::VectorXd& m = u_mid[static_cast<std::size_t>(k)];
  return (2 * (s - 0.5) * (s - 1)) * a + (-4 * s * (s - 1)) * m + (2 * s * (s - 0.5)) * b;
}

Eigen::VectorXd Trajectory::state_at(double t) const {
  check();
  int k;
  double s;
  locate(*this, t, k, s);
  if (num_intervals() == 0) return x[0];
  const auto i = static_cast<std::size_t>(k);
  if (xdot.empty()) return (1 - s) * x[i] + s * x[i + 1];
  // Cubic Hermite basis on [0, 1], slopes scaled by the interval length dt.
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
  const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
  return h00 * x[i] + (h10 * dt) * xdot[i] + h01 * x[i + 1] + (h11 * dt) * xdot[i + 1];
}

std::string trajectory_to_json(const Trajectory& tr, const TrajectoryNames& names) {
  tr.check();
  const std::size_t n1 = tr.x.size();
  std::ostringstream o;
  const auto vec = [&](const Eigen::VectorXd& v) {
    o << "[";
    for (Eigen::Index i = 0; i < v.size(); ++i) o << (i ? ", " : "") << num(v[i]);
    o << "]";
  };
  const auto list = [&](const std::vector<Eigen::VectorXd>& vs) {
    o << "[";
    for (std::size_t k = 0; k < vs.size(); ++k) {
      o << (k ? ",\n    " : "\n    ");
      vec(vs[k]);
    }
    o << (vs.empty() ? "]" : "\n  ]");
  };
  const auto strings = [&](const std::vector<std::string>& s) {
    o << nlohmann::json(s).dump();
  };
  o << "{\n  \"format\": \"furuta-trajectory\",\n  \"version\": 1,\n  \"dt\": " << num(tr.dt)
    << ",\n  \"knots\": " << n1 << ",\n  \"state_names\": ";
  strings(names.states);
  o << ",\n  \"input_names\": ";
  strings(names.inputs);
  o << ",\n  \"t\": [";
  for (std::size_t k = 0; k < n1; ++k) o << (k ? ", " : "") << num(tr.dt * static_cast<double>(k));
  o << "],\n  \"x\": ";
  list(tr.x);
  o << ",\n  \"u\": ";
  list(tr.u);
  o << ",\n  \"u_mid\": ";
  list(tr.u_mid);
  o << ",\n  \"xdot\": ";
  list(tr.xdot);
  o << "\n}\n";
  return o.str();
}

std::string trajectory_to_csv(const Trajectory& tr, const TrajectoryNames& names) {
  tr.check();
  const Eigen::Index nx = tr.x[0].size(), nu = tr.u[0].size();
  if (static_cast<Eigen::Index>(names.states.size()) != nx ||
      static_cast<Eigen::Index>(names.inputs.size()) != nu)
    throw std::invalid_argument("trajectory CSV: expected " + std::to_string(nx) +
                                " state names and " + std::to_string(nu) + " input names");
  std::ostringstream o;
  o << "t";
  for (const auto& s : names.states) o << "," << s;
  for (const auto& s : names.inputs) o << "," << s;
  if (!tr.u_mid.empty())
    for (const auto& s : names.inputs) o << "," << s << "_mid";
  if (!tr.xdot.empty())
    for (const auto& s : names.states) o << ",d_" << s;
  o << "\n";
  for (std::size_t k = 0; k < tr.x.size(); ++k) {
    o << num(tr.dt * static_cast<double>(k));
    for (Eigen::Index i = 0; i < nx; ++i) o << "," << num(tr.x[k][i]);
    for (Eigen::Index i = 0; i < nu; ++i) o << "," << num(tr.u[k][i]);
    if (!tr.u_mid.empty())
      for (Eigen::Index i = 0; i < nu; ++i) o << "," << (k < tr.u_mid.size() ? num(tr.u_mid[k][i]) : "");
    if (!tr.xdot.empty())
      for (Eigen::Index i = 0; i < nx; ++i) o << "," << num(tr.xdot[k][i]);
    o << "\n";
  }
  return o.str();
}

namespace {

Eigen::VectorXd to_vector(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array()) throw std::invalid_argument("trajectory JSON: " + what + " is not a list");
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) throw std::invalid_argument("trajectory JSON: " + what + " holds a non-number");
    v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  }
  return v;
}

std::vector<Eigen::VectorXd> to_vectors(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array()) throw std::invalid_argument("trajectory JSON: \"" + what + "\" is not a list");
  std::vector<Eigen::VectorXd> vs;
  for (std::size_t k = 0; k < j.size(); ++k)
    vs.push_back(to_vector(j[k], what + "[" + std::to_string(k) + "]"));
  return vs;
}

Trajectory from_json(const std::string& text, TrajectoryNames* names) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("trajectory JSON: ") + e.what());
  }
  for (const char* key : {"dt", "x", "u"})
    if (!j.contains(key)) throw std::invalid_argument(std::string("trajectory JSON: no \"") + key + "\"");
  if (!j["dt"].is_number()) throw std::invalid_argument("trajectory JSON: \"dt\" is not a number");
  Trajectory tr;
  tr.dt = j["dt"].get<double>();
  tr.x = to_vectors(j["x"], "x");
  tr.u = to_vectors(j["u"], "u");
  if (j.contains("u_mid")) tr.u_mid = to_vectors(j["u_mid"], "u_mid");
  if (j.contains("xdot")) tr.xdot = to_vectors(j["xdot"], "xdot");
  if (names) {
    names->states.clear();
    names->inputs.clear();
    try {
      if (j.contains("state_names")) names->states = j["state_names"].get<std::vector<std::string>>();
      if (j.contains("input_names")) names->inputs = j["input_names"].get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(std::string("trajectory JSON: names: ") + e.what());
    }
  }
  try {
    tr.check("trajectory JSON");
  } catch (const std::logic_error& e) {
    throw std::invalid_argument(e.what());
  }
  return tr;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

Trajectory from_csv(const std::string& text, TrajectoryNames* names) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument("trajectory CSV: empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split(line);
  if (header.empty() || header[0] != "t") throw std::invalid_argument("trajectory CSV: the first column must be t");
  // Columns: t, states (those with a matching d_ column, or up to the first *_mid / input),
  // inputs. Without names we tell states from inputs by the d_ columns or the _mid columns.
  std::vector<std::string> mids, dots, plain;
  for (std::size_t c = 1; c < header.size(); ++c) {
    const std::string& h = header[c];
    if (h.size() > 4 && h.compare(h.size() - 4, 4, "_mid") == 0) mids.push_back(h);
    else if (h.rfind("d_", 0) == 0) dots.push_back(h);
    else plain.push_back(h);
  }
  std::size_t nu;
  if (!mids.empty()) nu = mids.size();
  else if (!dots.empty() && dots.size() < plain.size()) nu = plain.size() - dots.size();
  else throw std::invalid_argument(
      "trajectory CSV: cannot tell states from inputs (no <input>_mid or d_<state> columns)");
  if (nu >= plain.size()) throw std::invalid_argument("trajectory CSV: no state columns");
  const std::size_t nx = plain.size() - nu;
  if (!dots.empty() && dots.size() != nx)
    throw std::invalid_argument("trajectory CSV: " + std::to_string(dots.size()) +
                                " d_ columns for " + std::to_string(nx) + " states");
  std::vector<double> t;
  Trajectory tr;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw std::invalid_argument("trajectory CSV: row " + std::to_string(row) + " has " +
                                  std::to_string(cells.size()) + " cells, the header " +
                                  std::to_string(header.size()));
    std::vector<double> v(cells.size(), std::nan(""));
    bool mid_empty = false;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (cells[c].empty()) {
        if (c >= 1 + nx + nu && c < 1 + nx + 2 * nu && !mids.empty()) {
          mid_empty = true;
          continue;
        }
        throw std::invalid_argument("trajectory CSV: row " + std::to_string(row) + " has an empty cell");
      }
      char* end = nullptr;
      v[c] = std::strtod(cells[c].c_str(), &end);
      if (end != cells[c].c_str() + cells[c].size() || !std::isfinite(v[c]))
        throw std::invalid_argument("trajectory CSV: row " + std::to_string(row) + ": not a number: \"" + cells[c] + "\"");
    }
    t.push_back(v[0]);
    std::size_t c = 1;
    Eigen::VectorXd x(static_cast<Eigen::Index>(nx)), u(static_cast<Eigen::Index>(nu));
    for (std::size_t i = 0; i < nx; ++i) x[static_cast<Eigen::Index>(i)] = v[c++];
    for (std::size_t i = 0; i < nu; ++i) u[static_cast<Eigen::Index>(i)] = v[c++];
    tr.x.push_back(x);
    tr.u.push_back(u);
    if (!mids.empty()) {
      if (!mid_empty) {
        Eigen::VectorXd m(static_cast<Eigen::Index>(nu));
        for (std::size_t i = 0; i < nu; ++i) m[static_cast<Eigen::Index>(i)] = v[c + i];
        tr.u_mid.push_back(m);
      }
      c += nu;
    }
    if (!dots.empty()) {
      Eigen::VectorXd d(static_cast<Eigen::Index>(nx));
      for (std::size_t i = 0; i < nx; ++i) d[static_cast<Eigen::Index>(i)] = v[c++];
      tr.xdot.push_back(d);
    }
  }
  if (t.empty()) throw std::invalid_argument("trajectory CSV: no rows");
  tr.dt = t.size() > 1 ? t[1] - t[0] : 0.0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::abs(t[k] - t[0] - tr.dt * static_cast<double>(k)) > 1e-9 * std::max(tr.dt, 1e-300) + 1e-12)
      throw std::invalid_argument("trajectory CSV: t is not uniform at row " + std::to_string(k + 2));
  if (names) {
    names->states.assign(header.begin() + 1, header.begin() + 1 + static_cast<long>(nx));
    names->inputs.assign(header.begin() + 1 + static_cast<long>(nx),
                         header.begin() + 1 + static_cast<long>(nx + nu));
  }
  try {
    tr.check("trajectory CSV");
  } catch (const std::logic_error& e) {
    throw std::invalid_argument(e.what());
  }
  return tr;
}

}  // namespace

Trajectory trajectory_from_text(const std::string& text, TrajectoryNames* names) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return from_json(text, names);
  return from_csv(text, names);
}

void write_trajectory(const std::string& path, const Trajectory& trajectory,
                      const TrajectoryNames& names) {
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  const std::string text = json ? trajectory_to_json(trajectory, names) : trajectory_to_csv(trajectory, names);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

Trajectory read_trajectory(const std::string& path, TrajectoryNames* names) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return trajectory_from_text(s.str(), names);
}

}  // namespace furuta
