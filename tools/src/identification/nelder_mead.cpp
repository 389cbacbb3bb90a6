#include "furuta/tools/identification/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "furuta/runtime/numerics/random.hpp"

namespace furuta {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class Counted {
 public:
  Counted(const std::function<double(const Eigen::VectorXd&)>& f, int budget, NelderMeadResult& r)
      : f_(f), budget_(budget), r_(r) {}
  bool spent() const { return r_.evaluations >= budget_; }
  double operator()(const Eigen::VectorXd& x) {
    ++r_.evaluations;
    double v = f_(x);
    if (std::isnan(v)) v = kInf;
    if (v < r_.f) r_.f = v, r_.x = x;
    return v;
  }

 private:
  const std::function<double(const Eigen::VectorXd&)>& f_;
  int budget_;
  NelderMeadResult& r_;
};

// One simplex run from the vertices given (d + 1 of them; the first one's value f0 known).
void run_simplex(Counted& f, std::vector<Eigen::VectorXd> v, double f0, const NelderMeadOptions& o) {
  const std::size_t m = v.size(), d = m - 1;
  std::vector<double> fv(m);
  fv[0] = f0;
  for (std::size_t i = 1; i < m; ++i) {
    if (f.spent()) return;
    fv[i] = f(v[i]);
  }
  std::vector<std::size_t> idx(m);
  while (!f.spent()) {
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return fv[a] < fv[b]; });
    std::vector<Eigen::VectorXd> sv(m);
    std::vector<double> sf(m);
    for (std::size_t i = 0; i < m; ++i) sv[i] = v[idx[i]], sf[i] = fv[idx[i]];
    v = std::move(sv), fv = std::move(sf);
    double edge = 0;
    for (std::size_t i = 1; i < m; ++i) edge = std::max(edge, (v[i] - v[0]).cwiseAbs().maxCoeff());
    const double spread = fv[d] - fv[0];
    if (std::isfinite(fv[d]) && spread <= o.f_tolerance && edge <= o.x_tolerance) return;
    if (edge <= o.x_tolerance * 1e-3) return;  // collapsed (e.g. around refused points)

    Eigen::VectorXd c = Eigen::VectorXd::Zero(v[0].size());
    for (std::size_t i = 0; i < d; ++i) c += v[i];
    c /= static_cast<double>(d);
    const Eigen::VectorXd xr = c + (c - v[d]);
    const double fr = f(xr);
    if (fr < fv[0]) {
      if (f.spent()) return;
      const Eigen::VectorXd xe = c + 2.0 * (c - v[d]);
      const double fe = f(xe);
      if (fe < fr) v[d] = xe, fv[d] = fe;
      else v[d] = xr, fv[d] = fr;
      continue;
    }
    if (fr < fv[d - 1]) {
      v[d] = xr, fv[d] = fr;
      continue;
    }
    if (f.spent()) return;
    // Contraction: outside when the reflected point beats the worst, inside otherwise.
    const bool outside = fr < fv[d];
    const Eigen::VectorXd xc = outside ? Eigen::VectorXd(c + 0.5 * (xr - c)) : Eigen::VectorXd(c + 0.5 * (v[d] - c));
    const double fc = f(xc);
    if (fc < (outside ? fr : fv[d])) {
      v[d] = xc, fv[d] = fc;
      continue;
    }
    for (std::size_t i = 1; i < m; ++i) {
      if (f.spent()) return;
      v[i] = v[0] + 0.5 * (v[i] - v[0]);
      fv[i] = f(v[i]);
    }
  }
}

}  // namespace

NelderMeadResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                             const Eigen::VectorXd& x0, const Eigen::VectorXd& step,
                             const NelderMeadOptions& options) {
  if (x0.size() == 0) throw std::invalid_argument("nelder_mead: expected a start point with at least one entry");
  if (step.size() != x0.size())
    throw std::invalid_argument("nelder_mead: expected " + std::to_string(x0.size()) + " steps, found " +
                                std::to_string(step.size()));
  if (!(step.array() > 0).all()) throw std::invalid_argument("nelder_mead: expected every step > 0");
  if (options.max_evaluations < 1) throw std::invalid_argument("nelder_mead: expected max_evaluations >= 1");
  NelderMeadResult r;
  r.x = x0;
  r.f = kInf;
  Counted counted(f, options.max_evaluations, r);
  r.f0 = counted(x0);
  r.x = x0, r.f = std::isnan(r.f0) ? kInf : r.f0;
  NoiseStream random(options.seed, 0x4e4d);
  const auto d = x0.size();
  for (int run = 0; run <= options.restarts && !counted.spent(); ++run) {
    ++r.runs;
    std::vector<Eigen::VectorXd> v{r.x};
    for (Eigen::Index i = 0; i < d; ++i) {
      Eigen::VectorXd x = r.x;
      double s = step[i];
      if (run > 0) s *= (random.uniform() < 0.5 ? -1.0 : 1.0) * (0.5 + 0.5 * random.uniform());
      x[i] += s;
      v.push_back(x);
    }
    run_simplex(counted, std::move(v), r.f, options);
  }
  return r;
}

}  // namespace furuta
