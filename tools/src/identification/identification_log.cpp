// Reading a CSV log for identification (identification_log.hpp).
#include "furuta/tools/identification/identification_log.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace furuta {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    while (!field.empty() && (field.back() == '\r' || field.back() == ' ')) field.pop_back();
    while (!field.empty() && field.front() == ' ') field.erase(field.begin());
    out.push_back(field);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string where(const std::string& path, long line) {
  return path + ":" + std::to_string(line) + ": error: ";
}

}  // namespace

IdentificationLog read_identification_log(const std::string& path,
                                          const std::vector<std::string>& joints,
                                          int num_inputs, bool rates) {
  std::ifstream in(path);
  if (!in) throw IdentificationError(path + ": error: cannot read the log file");
  IdentificationLog log;
  log.path = path;
  std::string line;
  if (!std::getline(in, line)) throw IdentificationError(where(path, 1) + "empty log (no header row)");
  const std::vector<std::string> header = split(line);
  auto find = [&](const std::string& name) -> int {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  };
  auto require = [&](const std::string& name, const std::string& what) {
    const int c = find(name);
    if (c < 0)
      throw IdentificationError(where(path, 1) + "missing column '" + name + "' (" + what + ")");
    return c;
  };
  const int n = static_cast<int>(joints.size());
  const int ct = require("t", "the sample time, s");
  std::vector<int> cq, cqd, cu;
  for (const std::string& j : joints) cq.push_back(require("y_" + j, "the encoder reading of joint " + j + ", rad"));
  if (rates)
    for (const std::string& j : joints)
      cqd.push_back(require(j + "_dot", "the logged rate of joint " + j + ", asked for by --use-logged-rates"));
  std::vector<std::string> names;
  for (int i = 0; i < num_inputs; ++i) names.push_back(num_inputs == 1 ? "u" : "u" + std::to_string(i));
  const bool commanded = find(names[0]) >= 0;
  for (const std::string& nm : names) {
    const std::string col = commanded ? nm : nm + "_applied";
    if (find(col) < 0)
      throw IdentificationError(where(path, 1) + "missing column '" + nm + "' (or '" + nm +
                                "_applied'): the input torque, N·m");
    cu.push_back(find(col));
  }
  log.input_column = commanded ? names[0] : names[0] + "_applied";

  std::vector<std::vector<double>> rows;
  std::vector<long> lines;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = split(line);
    if (f.size() < header.size())
      throw IdentificationError(where(path, number) + "expected " + std::to_string(header.size()) +
                                " fields, found " + std::to_string(f.size()));
    auto value = [&](int c) {
      const std::string& s = f[c];
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || errno == ERANGE)
        throw IdentificationError(where(path, number) + "column '" + header[c] +
                                  "': expected a finite number, found '" + s + "'");
      return v;
    };
    std::vector<double> r;
    r.push_back(value(ct));
    for (int c : cq) r.push_back(value(c));
    for (int c : cqd) r.push_back(value(c));
    for (int c : cu) r.push_back(value(c));
    rows.push_back(std::move(r));
    lines.push_back(number);
    if (rows.size() >= 2) {
      const double dt = rows.back()[0] - rows[rows.size() - 2][0];
      if (!(dt > 0))
        throw IdentificationError(where(path, number) + "column 't': expected a time after " +
                                  std::to_string(rows[rows.size() - 2][0]) + " s, found " +
                                  std::to_string(rows.back()[0]) + " s (time must increase)");
    }
  }
  const long N = static_cast<long>(rows.size());
  if (N < 3)
    throw IdentificationError(where(path, number) + "too short: " + std::to_string(N) +
                              " sample rows, need at least 3");
  log.period = (rows.back()[0] - rows.front()[0]) / static_cast<double>(N - 1);
  for (long k = 1; k < N; ++k) {
    const double dt = rows[k][0] - rows[k - 1][0];
    if (std::abs(dt - log.period) > 1e-6 * log.period) {
      char msg[200];
      std::snprintf(msg, sizeof msg,
                    "column 't': expected a uniform step of %.9g s, found %.9g s from the row before "
                    "(identification needs a uniformly sampled log)",
                    log.period, dt);
      throw IdentificationError(where(path, lines[k]) + msg);
    }
  }
  log.t.resize(N);
  log.q.resize(N, n);
  if (rates) log.qd.resize(N, n);
  log.u.resize(N, num_inputs);
  for (long k = 0; k < N; ++k) {
    int c = 0;
    log.t[k] = rows[k][c++];
    for (int i = 0; i < n; ++i) log.q(k, i) = rows[k][c++];
    if (rates)
      for (int i = 0; i < n; ++i) log.qd(k, i) = rows[k][c++];
    for (int i = 0; i < num_inputs; ++i) log.u(k, i) = rows[k][c++];
  }
  return log;
}

}  // namespace furuta
