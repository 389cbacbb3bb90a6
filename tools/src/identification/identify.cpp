// Weighted least-squares identification of the base parameters (identify.hpp).
#include "furuta/tools/identification/identify.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "furuta/tools/identification/zero_phase_filter.hpp"

namespace furuta {
namespace {

struct Stack {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  std::vector<int> joint;  // per row
};

std::string number(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.6g", v);
  return s;
}

Eigen::VectorXd column_scales(const Eigen::MatrixXd& A) {
  Eigen::VectorXd d(A.cols());
  for (long j = 0; j < A.cols(); ++j) {
    const double nrm = A.col(j).norm();
    d(j) = nrm > 0 ? 1.0 / nrm : 1.0;
  }
  return d;
}

// Row weights √w from per-joint σ.
Eigen::VectorXd row_weights(const Stack& s, const std::vector<double>& sigma) {
  Eigen::VectorXd w(s.b.size());
  for (long k = 0; k < w.size(); ++k) w(k) = 1.0 / sigma[s.joint[k]];
  return w;
}

// Throws when the scaled, weighted columns have a singular value below the threshold.
double check_excitation(const Stack& s, const Eigen::VectorXd& sqrt_w, const BaseParameters& b,
                        const Regressor& r, const std::vector<IdentificationLog>& logs) {
  Eigen::MatrixXd M = sqrt_w.asDiagonal() * s.A;
  M = M * column_scales(M).asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  const double largest = sv(0);
  std::string unseen;
  double worst = 1;
  for (long i = 0; i < sv.size(); ++i) {
    const double ratio = largest > 0 ? sv(i) / largest : 0;
    worst = std::min(worst, ratio);
    if (ratio >= kMinRelativeSingularValue) continue;
    const Eigen::VectorXd v = svd.matrixV().col(i).cwiseAbs();
    const double vmax = v.maxCoeff();
    std::string names;
    for (long j = 0; j < v.size(); ++j)
      if (v(j) >= 0.3 * vmax)
        names += (names.empty() ? "" : ", ") + b.combination(r, static_cast<int>(j));
    unseen += "\n  singular value " + number(ratio) + " of the largest: " + names;
  }
  if (!unseen.empty()) {
    std::string files;
    for (const IdentificationLog& l : logs) files += (files.empty() ? "" : ", ") + l.path;
    throw IdentificationError(files + ": error: too little excitation: the runs do not determine "
                              "these base parameters (relative singular value of the scaled "
                              "regressor below " + number(kMinRelativeSingularValue) + "):" +
                              unseen);
  }
  return worst > 0 ? 1.0 / worst : INFINITY;
}

Eigen::VectorXd solve(const Stack& s, const Eigen::VectorXd& sqrt_w) {
  Eigen::MatrixXd M = sqrt_w.asDiagonal() * s.A;
  const Eigen::VectorXd d = column_scales(M);
  M = M * d.asDiagonal();
  const Eigen::VectorXd rhs = sqrt_w.asDiagonal() * s.b;
  return d.asDiagonal() * Eigen::VectorXd(M.colPivHouseholderQr().solve(rhs));
}

std::vector<double> joint_sigma(const Stack& s, const Eigen::VectorXd& theta, int n) {
  const Eigen::VectorXd res = s.A * theta - s.b;
  const double m = static_cast<double>(res.size()), nb = static_cast<double>(theta.size());
  std::vector<double> ss(n, 0.0), count(n, 0.0), sigma(n);
  for (long k = 0; k < res.size(); ++k) {
    ss[s.joint[k]] += res(k) * res(k);
    count[s.joint[k]] += 1;
  }
  double largest = 0;
  for (int i = 0; i < n; ++i) {
    sigma[i] = std::sqrt(ss[i] / (count[i] - nb * count[i] / m));
    largest = std::max(largest, sigma[i]);
  }
  for (int i = 0; i < n; ++i) sigma[i] = std::max({sigma[i], 1e-12 * largest, 1e-300});
  return sigma;
}

}  // namespace

IdentificationResult identify(const ModelSpec& spec, const Regressor& r, const BaseParameters& b,
                              const std::vector<IdentificationLog>& logs,
                              const IdentifyOptions& options) {
  const int n = r.n;
  const int nb = static_cast<int>(b.base.size());
  const std::vector<int> rows = spec.joint_rows();
  const std::vector<int> actuated = spec.actuated_joints();
  const GiNaC::exmap values = spec.parameter_values();
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = evaluate_with(spec.rows[rows[i]].smoothing, values);
  const RegressorEvaluator evaluator(r, values);

  IdentificationResult out;
  for (int i = 0; i < n; ++i) out.joints.push_back(spec.rows[rows[i]].name);
  std::vector<Eigen::MatrixXd> blocks;  // per log: kept samples × (n rows each) × nb
  std::vector<Eigen::VectorXd> taus;
  long total = 0;
  for (const IdentificationLog& log : logs) {
    const double T = log.period;
    const long N = static_cast<long>(log.t.size());
    LogSummary summary;
    summary.path = log.path;
    summary.cutoff = options.cutoff > 0 ? options.cutoff : choose_cutoff(log.q, T);
    if (!(summary.cutoff * T < 0.5))
      throw IdentificationError(log.path + ": error: --cutoff: expected a frequency below the "
                                "Nyquist frequency " + number(0.5 / T) + " Hz, found " +
                                number(summary.cutoff) + " Hz");
    summary.differentiation_cutoff = std::min(kDifferentiationFactor * summary.cutoff, 0.25 / T);
    summary.dropped = 2 + end_drop_samples(summary.differentiation_cutoff, T) +
                      end_drop_samples(summary.cutoff, T);
    const long need = std::max(options.min_samples, static_cast<long>(5 * nb / n + 1));
    const long kept = N - 2 * summary.dropped;
    if (kept < need)
      throw IdentificationError(log.path + ": error: too short: " + std::to_string(N) +
                                " samples, need at least " + std::to_string(need + 2 * summary.dropped) +
                                " (" + std::to_string(need) + " kept after dropping " +
                                std::to_string(summary.dropped) + " at each end for the filters at " +
                                number(summary.differentiation_cutoff) + " and " +
                                number(summary.cutoff) + " Hz)");
    summary.samples = kept;
    Eigen::MatrixXd half = log.u, ubar = log.u;
    for (long k = 1; k < N; ++k) half.row(k) = 0.5 * (log.u.row(k - 1) + log.u.row(k));
    ubar = half;
    for (long k = 1; k + 1 < N; ++k)
      ubar.row(k) = (14 * half.row(k) - half.row(k - 1) - half.row(k + 1)) / 12;
    const double fd = summary.differentiation_cutoff;
    const Eigen::MatrixXd qf = zero_phase_lowpass(log.q, fd, T);
    Eigen::MatrixXd qd, qdd;
    if (options.logged_rates) {
      qd = zero_phase_lowpass(log.qd, fd, T);
      qdd = central_first_difference(qd, T);
    } else {
      qd = central_first_difference(qf, T);
      qdd = central_second_difference(qf, T);
    }
    // Y_base at every sample where the differences exist (2 … N − 3), as N series per
    // (joint row, column): all[k, i nb + j]. The rows at the two first and last samples
    // repeat their neighbours' (dropped in the end).
    Eigen::MatrixXd all(N, n * nb);
    for (long k = 2; k + 2 < N; ++k) {
      const Eigen::VectorXd q = qf.row(k).transpose(), w = qd.row(k).transpose(),
                            a = qdd.row(k).transpose();
      Eigen::VectorXd sigma(n);
      for (int i = 0; i < n; ++i) sigma(i) = std::tanh(w(i) / v(i));
      const Eigen::MatrixXd Yb = base_regressor(evaluator.evaluate(q, w, a, sigma), b);
      for (int i = 0; i < n; ++i) all.row(k).segment(i * nb, nb) = Yb.row(i);
    }
    for (long k : {0L, 1L}) all.row(k) = all.row(2);
    for (long k : {N - 2, N - 1}) all.row(k) = all.row(N - 3);
    const Eigen::MatrixXd Yf = zero_phase_lowpass(all, summary.cutoff, T);
    const Eigen::MatrixXd uf = zero_phase_lowpass(ubar, summary.cutoff, T);
    Eigen::MatrixXd A(kept * n, nb);
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(kept * n);
    for (long s = 0; s < kept; ++s) {
      const long k = s + summary.dropped;
      for (int i = 0; i < n; ++i) A.row(s * n + i) = Yf.row(k).segment(i * nb, nb);
      for (size_t i = 0; i < actuated.size(); ++i) tau(s * n + actuated[i]) = uf(k, static_cast<long>(i));
    }
    blocks.push_back(std::move(A));
    taus.push_back(std::move(tau));
    total += kept;
    out.logs.push_back(summary);
  }
  Stack s;
  s.A.resize(total * n, nb);
  s.b.resize(total * n);
  long at = 0;
  for (size_t l = 0; l < blocks.size(); ++l) {
    s.A.middleRows(at, blocks[l].rows()) = blocks[l];
    s.b.segment(at, taus[l].size()) = taus[l];
    at += blocks[l].rows();
  }
  for (long k = 0; k < s.b.size(); ++k) s.joint.push_back(static_cast<int>(k % n));

  check_excitation(s, Eigen::VectorXd::Ones(s.b.size()), b, r, logs);
  Eigen::VectorXd theta = solve(s, Eigen::VectorXd::Ones(s.b.size()));
  std::vector<double> sigma = joint_sigma(s, theta, n);
  for (int pass = 0; pass < 2; ++pass) {
    theta = solve(s, row_weights(s, sigma));
    if (pass == 0) sigma = joint_sigma(s, theta, n);
  }
  const Eigen::VectorXd sqrt_w = row_weights(s, sigma);
  out.condition = check_excitation(s, sqrt_w, b, r, logs);

  const Eigen::VectorXd res = s.A * theta - s.b;
  const Eigen::VectorXd wres = sqrt_w.asDiagonal() * res;
  const double m = static_cast<double>(res.size());
  const double s2 = wres.squaredNorm() / (m - nb);
  const Eigen::MatrixXd M = sqrt_w.asDiagonal() * s.A;
  const Eigen::VectorXd d = column_scales(M);
  const Eigen::MatrixXd Ms = M * d.asDiagonal();
  const Eigen::MatrixXd info = Ms.transpose() * Ms;
  out.covariance = s2 * d.asDiagonal() *
                   info.ldlt().solve(Eigen::MatrixXd::Identity(nb, nb)) * d.asDiagonal();
  out.theta = theta;
  out.sigma = sigma;
  for (int i = 0; i < n; ++i) {
    double ss = 0, c = 0;
    for (long k = i; k < res.size(); k += n) ss += res(k) * res(k), c += 1;
    out.residual_rms.push_back(std::sqrt(ss / c));
  }
  for (int j = 0; j < nb; ++j) {
    IdentifiedParameter p;
    p.name = b.combination(r, j);
    p.value = theta(j);
    p.std_dev = std::sqrt(std::max(0.0, out.covariance(j, j)));
    p.relative = p.value != 0 ? p.std_dev / std::abs(p.value) : INFINITY;
    p.spec_value = b.base[j].value;
    out.parameters.push_back(p);
  }
  return out;
}

}  // namespace furuta
