// Hermite–Simpson direct collocation with IPOPT (see planning/collocation.hpp for the NLP).
#include "furuta/runtime/planning/collocation.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "furuta/runtime/numerics/erk_integrator.hpp"

namespace furuta {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Ipopt::Index;
using Ipopt::Number;

std::string status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "IPOPT_error_" + std::to_string(static_cast<int>(s));
  }
}

// The NLP of collocation.hpp. Points p = 0..N are the knots, p = N+1+k the midpoint of
// interval k; point p's variables z_p = [x_p (nx), u_p (nu)] start at p·nz; T (if free) is last.
class HermiteSimpsonNlp : public Ipopt::TNLP {
 public:
  HermiteSimpsonNlp(const DynamicsModel& model, const Eigen::VectorXd& x_from,
                    const Eigen::VectorXd& x_to, const PlanOptions& o)
      : model_(model), o_(o), x_from_(x_from), x_to_(x_to),
        nx_(model.num_states()), nu_(model.num_inputs()), nz_(nx_ + nu_), N_(o.intervals),
        np_(2 * N_ + 1), free_(o.free_time),
        n_(np_ * nz_ + (free_ ? 1 : 0)), m_(2 * N_ * nx_),
        f_(static_cast<std::size_t>(np_ * nx_)), A_(static_cast<std::size_t>(np_ * nx_ * nx_)),
        B_(static_cast<std::size_t>(np_ * nx_ * nu_)) {}

  void set_start(const std::vector<double>& z) { start_ = z; }
  const std::vector<double>& solution() const { return solution_; }
  int iterations() const { return iterations_; }

  int knot(int k) const { return k; }
  int mid(int k) const { return N_ + 1 + k; }
  double weight(int p) const { return p > N_ ? 4.0 : (p == 0 || p == N_) ? 1.0 : 2.0; }
  double duration(const Number* z) const { return free_ ? z[np_ * nz_] : o_.duration; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = n_;
    m = m_;
    const int t = free_ ? 1 : 0;
    nnz_jac = N_ * ((2 * nx_ * nz_ + nx_ + t * nx_) + (3 * nx_ * nz_ + t * nx_));
    nnz_h = o_.hessian == PlanHessian::kFiniteDifference && !free_ ? np_ * nz_ * (nz_ + 1) / 2 : 0;
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* lo, Number* hi, Index m, Number* g_l,
                       Number* g_u) override {
    const double inf = 1e19;
    for (Index i = 0; i < n; ++i) {
      lo[i] = -inf;
      hi[i] = inf;
    }
    for (int p = 0; p < np_; ++p) {
      if (std::isfinite(o_.torque_limit))
        for (int j = 0; j < nu_; ++j) {
          lo[p * nz_ + nx_ + j] = -o_.torque_limit;
          hi[p * nz_ + nx_ + j] = o_.torque_limit;
        }
      if (std::isfinite(o_.arm_limit)) {
        lo[p * nz_] = x_from_[0] - o_.arm_limit;
        hi[p * nz_] = x_from_[0] + o_.arm_limit;
      }
    }
    for (int i = 0; i < nx_; ++i) {
      lo[knot(0) * nz_ + i] = hi[knot(0) * nz_ + i] = x_from_[i];
      lo[knot(N_) * nz_ + i] = hi[knot(N_) * nz_ + i] = x_to_[i];
    }
    if (o_.zero_final_input)
      for (int j = 0; j < nu_; ++j) lo[knot(N_) * nz_ + nx_ + j] = hi[knot(N_) * nz_ + nx_ + j] = 0.0;
    if (free_) {
      lo[np_ * nz_] = o_.min_duration;
      hi[np_ * nz_] = o_.max_duration;
    }
    for (Index r = 0; r < m; ++r) g_l[r] = g_u[r] = 0;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index,
                          bool, Number*) override {
    if (init_x) std::copy(start_.begin(), start_.begin() + n, x);
    return true;
  }

  // f, A, B at every point, recomputed only for a new iterate (IPOPT's new_x, seen by any
  // eval_* call, invalidates them).
  void evaluate(const Number* z, bool new_x) {
    if (evaluated_ && !new_x) return;
    evaluated_ = true;
    for (int p = 0; p < np_; ++p)
      model_.dynamics_jacobians(z + p * nz_, z + p * nz_ + nx_, &f_[static_cast<std::size_t>(p * nx_)],
                                &A_[static_cast<std::size_t>(p * nx_ * nx_)],
                                &B_[static_cast<std::size_t>(p * nx_ * nu_)]);
  }
  const double* f(int p) const { return &f_[static_cast<std::size_t>(p * nx_)]; }
  double a(int p, int i, int j) const { return A_[static_cast<std::size_t>((p * nx_ + i) * nx_ + j)]; }
  double b(int p, int i, int j) const { return B_[static_cast<std::size_t>((p * nx_ + i) * nu_ + j)]; }

  bool eval_f(Index, const Number* z, bool new_x, Number& obj) override {
    if (new_x) evaluated_ = false;
    double s = 0;
    for (int p = 0; p < np_; ++p)
      for (int j = 0; j < nu_; ++j) s += weight(p) * z[p * nz_ + nx_ + j] * z[p * nz_ + nx_ + j];
    const double T = duration(z);
    obj = T / (6.0 * N_) * s + o_.time_weight * T;
    return true;
  }

  bool eval_grad_f(Index n, const Number* z, bool new_x, Number* g) override {
    if (new_x) evaluated_ = false;
    std::fill(g, g + n, 0.0);
    const double T = duration(z), h = T / N_;
    double s = 0;
    for (int p = 0; p < np_; ++p)
      for (int j = 0; j < nu_; ++j) {
        const double u = z[p * nz_ + nx_ + j];
        g[p * nz_ + nx_ + j] = h / 3.0 * weight(p) * u;
        s += weight(p) * u * u;
      }
    if (free_) g[np_ * nz_] = s / (6.0 * N_) + o_.time_weight;
    return true;
  }

  bool eval_g(Index, const Number* z, bool new_x, Index, Number* g) override {
    evaluate(z, new_x);
    const double h = duration(z) / N_;
    for (int k = 0; k < N_; ++k) {
      const Number *x0 = z + knot(k) * nz_, *x1 = z + knot(k + 1) * nz_, *xm = z + mid(k) * nz_;
      const double *f0 = f(knot(k)), *f1 = f(knot(k + 1)), *fm = f(mid(k));
      for (int i = 0; i < nx_; ++i) {
        g[2 * k * nx_ + i] = xm[i] - 0.5 * (x0[i] + x1[i]) - h / 8.0 * (f0[i] - f1[i]);
        g[(2 * k + 1) * nx_ + i] = x1[i] - x0[i] - h / 6.0 * (f0[i] + 4.0 * fm[i] + f1[i]);
      }
    }
    return true;
  }

  // The Jacobian's entries in one fixed order, for the structure (values == nullptr) and the
  // values. Interval k: midpoint rows, then Simpson rows.
  bool eval_jac_g(Index, const Number* z, bool new_x, Index, Index, Index* row, Index* col,
                  Number* v) override {
    double h = 0, dh = 1.0 / N_;
    if (v) {
      evaluate(z, new_x);
      h = duration(z) / N_;
    }
    Index e = 0;
    const auto put = [&](int r, int c, double value) {
      if (v) v[e] = value;
      else {
        row[e] = r;
        col[e] = c;
      }
      ++e;
    };
    // Block of rows r0.. (nx) against the nz variables of point p: c_I·I + c_f·[A_p, B_p].
    const auto block = [&](int r0, int p, double cI, double cf) {
      for (int i = 0; i < nx_; ++i)
        for (int j = 0; j < nz_; ++j) {
          double value = 0;
          if (v) value = (j < nx_ ? cf * a(p, i, j) + (i == j ? cI : 0.0) : cf * b(p, i, j - nx_));
          put(r0 + i, p * nz_ + j, value);
        }
    };
    for (int k = 0; k < N_; ++k) {
      const int rm = 2 * k * nx_, rs = (2 * k + 1) * nx_;
      const int p0 = knot(k), p1 = knot(k + 1), pm = mid(k);
      block(rm, p0, -0.5, -h / 8.0);
      block(rm, p1, -0.5, h / 8.0);
      for (int i = 0; i < nx_; ++i) put(rm + i, pm * nz_ + i, 1.0);
      if (free_)
        for (int i = 0; i < nx_; ++i)
          put(rm + i, np_ * nz_, v ? -dh / 8.0 * (f(p0)[i] - f(p1)[i]) : 0.0);
      block(rs, p0, -1.0, -h / 6.0);
      block(rs, p1, 1.0, -h / 6.0);
      block(rs, pm, 0.0, -2.0 * h / 3.0);
      if (free_)
        for (int i = 0; i < nx_; ++i)
          put(rs + i, np_ * nz_, v ? -dh / 6.0 * (f(p0)[i] + 4.0 * f(pm)[i] + f(p1)[i]) : 0.0);
    }
    return true;
  }

  // Lower triangle of each point's nz×nz block (fixed T only).
  bool eval_h(Index, const Number* z, bool new_x, Number sigma, Index, const Number* lambda, bool,
              Index, Index* row, Index* col, Number* v) override {
    if (new_x) evaluated_ = false;  // the cache of evaluate() is for eval_g and eval_jac_g
    Index e = 0;
    if (!v) {
      for (int p = 0; p < np_; ++p)
        for (int r = 0; r < nz_; ++r)
          for (int c = 0; c <= r; ++c) {
            row[e] = p * nz_ + r;
            col[e] = p * nz_ + c;
            ++e;
          }
      return true;
    }
    const double h = o_.duration / N_;
    Eigen::VectorXd mu(nx_), zp(nz_), gp(nz_), gm(nz_);
    Eigen::MatrixXd H(nz_, nz_);
    std::vector<double> xd(static_cast<std::size_t>(nx_)), A(static_cast<std::size_t>(nx_ * nx_)),
        B(static_cast<std::size_t>(nx_ * nu_));
    const auto grad = [&](const Eigen::VectorXd& zz, Eigen::VectorXd& g) {
      model_.dynamics_jacobians(zz.data(), zz.data() + nx_, xd.data(), A.data(), B.data());
      g.setZero();
      for (int i = 0; i < nx_; ++i) {
        for (int j = 0; j < nx_; ++j) g[j] += mu[i] * A[static_cast<std::size_t>(i * nx_ + j)];
        for (int j = 0; j < nu_; ++j) g[nx_ + j] += mu[i] * B[static_cast<std::size_t>(i * nu_ + j)];
      }
    };
    for (int p = 0; p < np_; ++p) {
      // μ_p: the multipliers times the coefficient of f_p in each constraint.
      mu.setZero();
      if (p > N_) {
        const int k = p - N_ - 1;
        for (int i = 0; i < nx_; ++i) mu[i] = -2.0 * h / 3.0 * lambda[(2 * k + 1) * nx_ + i];
      } else {
        if (p < N_)
          for (int i = 0; i < nx_; ++i)
            mu[i] += -h / 8.0 * lambda[2 * p * nx_ + i] - h / 6.0 * lambda[(2 * p + 1) * nx_ + i];
        if (p > 0)
          for (int i = 0; i < nx_; ++i)
            mu[i] += h / 8.0 * lambda[2 * (p - 1) * nx_ + i] - h / 6.0 * lambda[(2 * p - 1) * nx_ + i];
      }
      H.setZero();
      if (mu.lpNorm<Eigen::Infinity>() > 0) {
        for (int c = 0; c < nz_; ++c) {
          zp = Eigen::Map<const Eigen::VectorXd>(z + p * nz_, nz_);
          const double step = 1e-6 * std::max(1.0, std::abs(zp[c]));
          zp[c] += step;
          grad(zp, gp);
          zp[c] -= 2 * step;
          grad(zp, gm);
          H.col(c) = (gp - gm) / (2 * step);
        }
        H = 0.5 * (H + H.transpose()).eval();
      }
      for (int j = 0; j < nu_; ++j) H(nx_ + j, nx_ + j) += sigma * h / 3.0 * weight(p);
      for (int r = 0; r < nz_; ++r)
        for (int c = 0; c <= r; ++c) v[e++] = H(r, c);
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* z, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    solution_.assign(z, z + n);
  }

 private:
  const DynamicsModel& model_;
  const PlanOptions& o_;
  Eigen::VectorXd x_from_, x_to_;
  int nx_, nu_, nz_, N_, np_;
  bool free_;
  int n_, m_;
  std::vector<double> f_, A_, B_;
  std::vector<double> start_, solution_;
  int iterations_ = 0;
  bool evaluated_ = false;
};

// Variables of the NLP from a path: x(t), u(t) sampled at the knots and midpoints.
template <class X, class U>
std::vector<double> sample(int nx, int nu, int N, double T, bool free_time, X x_of, U u_of) {
  const int nz = nx + nu, np = 2 * N + 1;
  std::vector<double> z(static_cast<std::size_t>(np * nz + (free_time ? 1 : 0)));
  const double h = T / N;
  for (int p = 0; p < np; ++p) {
    const double t = p <= N ? p * h : (p - N - 1 + 0.5) * h;
    const Eigen::VectorXd x = x_of(t), u = u_of(t);
    for (int i = 0; i < nx; ++i) z[static_cast<std::size_t>(p * nz + i)] = x[i];
    for (int j = 0; j < nu; ++j) z[static_cast<std::size_t>(p * nz + nx + j)] = u[j];
  }
  if (free_time) z.back() = T;
  return z;
}

Trajectory to_trajectory(const DynamicsModel& model, const std::vector<double>& z, int N, double T) {
  const int nx = model.num_states(), nu = model.num_inputs(), nz = nx + nu;
  Trajectory tr;
  tr.dt = T / N;
  for (int p = 0; p <= N; ++p) {
    tr.x.emplace_back(Eigen::Map<const Eigen::VectorXd>(&z[static_cast<std::size_t>(p * nz)], nx));
    tr.u.emplace_back(Eigen::Map<const Eigen::VectorXd>(&z[static_cast<std::size_t>(p * nz + nx)], nu));
    tr.xdot.push_back(model.f(tr.x.back(), tr.u.back()));
  }
  for (int k = 0; k < N; ++k)
    tr.u_mid.emplace_back(
        Eigen::Map<const Eigen::VectorXd>(&z[static_cast<std::size_t>((N + 1 + k) * nz + nx)], nu));
  return tr;
}

std::string shortest(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string diagnose(const DynamicsModel& model, const std::vector<double>& z, int N, double T,
                     const PlanOptions& o, const Eigen::VectorXd& x_from, double defect) {
  const int nx = model.num_states(), nu = model.num_inputs(), nz = nx + nu, np = 2 * N + 1;
  int torque_active = 0, arm_active = 0;
  double max_u = 0;
  for (int p = 0; p < np; ++p) {
    for (int j = 0; j < nu; ++j) {
      const double u = std::abs(z[static_cast<std::size_t>(p * nz + nx + j)]);
      max_u = std::max(max_u, u);
      if (std::isfinite(o.torque_limit) && u >= o.torque_limit * (1 - 1e-3)) ++torque_active;
    }
    if (std::isfinite(o.arm_limit) &&
        std::abs(z[static_cast<std::size_t>(p * nz)] - x_from[0]) >= o.arm_limit * (1 - 1e-3))
      ++arm_active;
  }
  std::ostringstream s;
  s << "at IPOPT's last iterate ";
  std::vector<std::string> parts;
  if (std::isfinite(o.torque_limit))
    parts.push_back("|u| is at the torque limit " + shortest(o.torque_limit) +
                    " N·m at " + std::to_string(torque_active) + " of " + std::to_string(np) +
                    " knots and midpoints");
  if (std::isfinite(o.arm_limit))
    parts.push_back("|theta1 - theta1(0)| is at the arm limit " +
                    shortest(o.arm_limit) + " rad at " +
                    std::to_string(arm_active) + " points");
  if (o.free_time) {
    if (T <= o.min_duration * (1 + 1e-3)) parts.push_back("T is at its lower bound");
    if (T >= o.max_duration * (1 - 1e-3)) parts.push_back("T is at its upper bound");
  }
  for (std::size_t i = 0; i < parts.size(); ++i) s << (i ? ", " : "") << parts[i];
  if (parts.empty()) s << "no bound is active";
  s << "; max |u| " << max_u << " N·m; the collocation defect is " << defect
    << " (the dynamics are not met)";
  return s.str();
}

}  // namespace

double hermite_simpson_defect(const DynamicsModel& model, const Trajectory& tr) {
  try {
    tr.check();
  } catch (const std::logic_error& e) {
    throw std::invalid_argument(e.what());
  }
  const int N = tr.num_intervals();
  if (N > 0 && tr.u_mid.size() != static_cast<std::size_t>(N))
    throw std::invalid_argument("hermite_simpson_defect: the trajectory has no midpoint inputs");
  if (tr.x[0].size() != model.num_states() || tr.u[0].size() != model.num_inputs())
    throw std::invalid_argument("hermite_simpson_defect: trajectory and model sizes disagree");
  const double h = tr.dt;
  double worst = 0;
  for (int k = 0; k < N; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const Eigen::VectorXd f0 = model.f(tr.x[i], tr.u[i]), f1 = model.f(tr.x[i + 1], tr.u[i + 1]);
    const Eigen::VectorXd xm = 0.5 * (tr.x[i] + tr.x[i + 1]) + h / 8.0 * (f0 - f1);
    const Eigen::VectorXd fm = model.f(xm, tr.u_mid[i]);
    const Eigen::VectorXd d = tr.x[i + 1] - tr.x[i] - h / 6.0 * (f0 + 4.0 * fm + f1);
    worst = std::max(worst, d.lpNorm<Eigen::Infinity>());
  }
  return worst;
}

ReplayResult replay_open_loop(const DynamicsModel& model, const Trajectory& tr, double tolerance,
                              double horizon_tolerance) {
  try {
    tr.check();
  } catch (const std::logic_error& e) {
    throw std::invalid_argument(e.what());
  }
  const int nx = model.num_states(), nu = model.num_inputs(), N = tr.num_intervals();
  if (tr.x[0].size() != nx || tr.u[0].size() != nu)
    throw std::invalid_argument("replay_open_loop: trajectory and model sizes disagree");
  int k = 0;
  Eigen::VectorXd u(nu);
  const auto rhs = [&](double t, const double* x, double* xdot) {
    const double s = std::clamp(t / tr.dt - k, 0.0, 1.0);
    const auto i = static_cast<std::size_t>(k);
    if (tr.u_mid.empty()) u = (1 - s) * tr.u[i] + s * tr.u[i + 1];
    else
      u = (2 * (s - 0.5) * (s - 1)) * tr.u[i] + (-4 * s * (s - 1)) * tr.u_mid[i] +
          (2 * s * (s - 0.5)) * tr.u[i + 1];
    model.dynamics(x, u.data(), xdot);
  };
  ErkOptions eo;
  eo.rtol = tolerance;
  eo.atol = tolerance;
  eo.max_num_steps = 1000000;
  ErkIntegrator erk(nx, rhs, eo);
  ReplayResult r;
  double xmax = 1;
  for (const auto& x : tr.x) xmax = std::max(xmax, x.lpNorm<Eigen::Infinity>());
  Eigen::VectorXd x = tr.x[0], local(nx);
  r.x.push_back(x);
  r.horizon = N > 0 ? 0.0 : tr.duration();
  bool within = true;
  for (k = 0; k < N; ++k) {
    const auto i = static_cast<std::size_t>(k);
    // One interval from the collocation's own knot: the discretisation error alone.
    erk.reset(k * tr.dt, tr.x[i].data());
    erk.advance_to((k + 1) * tr.dt, local.data());
    r.max_local_error = std::max(r.max_local_error, (local - tr.x[i + 1]).lpNorm<Eigen::Infinity>());
    // The whole horizon from x_0.
    erk.reset(k * tr.dt, x.data());
    erk.advance_to((k + 1) * tr.dt, x.data());
    r.x.push_back(x);
    const double e = (x - tr.x[i + 1]).lpNorm<Eigen::Infinity>();
    r.max_error = std::max(r.max_error, e);
    within = within && e <= horizon_tolerance * xmax;
    if (within) r.horizon = (k + 1) * tr.dt;
  }
  r.final_error = (x - tr.x.back()).lpNorm<Eigen::Infinity>();
  return r;
}

Eigen::VectorXd planning_equilibrium(const DynamicsModel& model, const std::string& name) {
  const int nq = model.num_joints(), links = nq - 1;
  if (links < 1) throw std::invalid_argument("equilibrium: " + model.name() + " has no pendulum link");
  std::vector<double> absolute(static_cast<std::size_t>(links), 0.0), q(static_cast<std::size_t>(nq), 0.0);
  bool relative_given = false;
  if (name == "upright") {
  } else if (name == "hanging") {
    std::fill(absolute.begin(), absolute.end(), kPi);
  } else if (name.find(',') != std::string::npos || (links == 1 && name.find_first_of("0123456789") != std::string::npos)) {
    std::vector<std::string> items;
    std::stringstream ss(name);
    for (std::string item; std::getline(ss, item, ',');) items.push_back(item);
    if (static_cast<int>(items.size()) != links)
      throw std::invalid_argument("equilibrium \"" + name + "\": expected " + std::to_string(links) +
                                  " comma-separated pendulum-link angles in rad for " + model.name());
    for (int i = 0; i < links; ++i) {
      const std::string& item = items[static_cast<std::size_t>(i)];
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
        throw std::invalid_argument("equilibrium \"" + name + "\": angle " + std::to_string(i + 1) +
                                    " is not a finite number: \"" + item + "\"");
      q[static_cast<std::size_t>(i + 1)] = v;
    }
    relative_given = true;
  } else {
    std::vector<std::string> words;
    std::stringstream ss(name);
    for (std::string w; std::getline(ss, w, '-');) words.push_back(w);
    bool ok = static_cast<int>(words.size()) == links && links >= 2;
    for (std::size_t i = 0; ok && i < words.size(); ++i) {
      if (words[i] == "up") absolute[i] = 0;
      else if (words[i] == "down") absolute[i] = kPi;
      else ok = false;
    }
    if (!ok) {
      std::string mixed;
      if (links >= 2) {
        mixed = ", one of up/down per link joined by '-' (" + std::to_string(links) + " words, e.g. ";
        for (int i = 0; i < links; ++i) mixed += (i ? "-" : "") + std::string(i % 2 ? "up" : "down");
        mixed += ")";
      }
      throw std::invalid_argument("equilibrium \"" + name + "\": expected hanging, upright" + mixed +
                                  " or " + std::to_string(links) +
                                  " comma-separated pendulum-link angles in rad for " + model.name());
    }
  }
  if (!relative_given)
    for (int i = 0; i < links; ++i)
      q[static_cast<std::size_t>(i + 1)] =
          absolute[static_cast<std::size_t>(i)] - (i ? absolute[static_cast<std::size_t>(i - 1)] : 0.0);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * nq);
  for (int i = 0; i < nq; ++i) x[2 * i] = q[static_cast<std::size_t>(i)];
  return x;
}

PlanResult plan_trajectory(const DynamicsModel& model, const Eigen::VectorXd& x_from,
                           const Eigen::VectorXd& x_to, const PlanOptions& o) {
  const int nx = model.num_states(), nu = model.num_inputs(), N = o.intervals;
  if (x_from.size() != nx || x_to.size() != nx)
    throw std::invalid_argument("plan_trajectory: x_from and x_to need " + std::to_string(nx) + " entries");
  if (!x_from.allFinite() || !x_to.allFinite())
    throw std::invalid_argument("plan_trajectory: x_from and x_to must be finite");
  if (N < 2) throw std::invalid_argument("plan_trajectory: need at least 2 intervals");
  if (!(o.duration > 0) || !std::isfinite(o.duration))
    throw std::invalid_argument("plan_trajectory: the duration must be > 0");
  if (!(o.torque_limit > 0)) throw std::invalid_argument("plan_trajectory: the torque limit must be > 0");
  if (!(o.arm_limit > 0)) throw std::invalid_argument("plan_trajectory: the arm limit must be > 0");
  if (o.free_time && !(o.min_duration > 0 && o.min_duration <= o.duration && o.duration <= o.max_duration &&
                       std::isfinite(o.max_duration)))
    throw std::invalid_argument("plan_trajectory: free time needs 0 < min_duration <= duration <= max_duration");
  if (std::abs(x_to[0] - x_from[0]) > o.arm_limit)
    throw std::invalid_argument("plan_trajectory: the target arm angle is outside the arm limit");

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", o.print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", o.tol);
  app->Options()->SetNumericValue("constr_viol_tol", o.tol);
  app->Options()->SetNumericValue("acceptable_tol", 1e-7);
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", 1e-10);
  app->Options()->SetIntegerValue("max_iter", o.max_iterations);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // Exact bounds: IPOPT's default relaxation (1e-8) would let |u| pass the limit by 5e-8
  // N·m, and projecting the result back onto the bounds would leave defects of that order.
  app->Options()->SetNumericValue("bound_relax_factor", 0.0);
  const bool exact = o.hessian == PlanHessian::kFiniteDifference && !o.free_time;
  app->Options()->SetStringValue("hessian_approximation", exact ? "exact" : "limited-memory");
  // No options file: an ipopt.opt in the working directory must not change the plan.
  if (app->Initialize(std::string()) != Ipopt::Solve_Succeeded)
    throw std::runtime_error("plan_trajectory: IPOPT could not be initialised");

  // The guesses.
  std::vector<std::vector<double>> starts;
  std::vector<int> labels;
  if (o.initial_guess.num_intervals() > 0) {
    const Trajectory& g = o.initial_guess;
    starts.push_back(sample(nx, nu, N, o.duration, o.free_time,
                            [&](double t) { return g.state_at(t * g.duration() / o.duration); },
                            [&](double t) { return g.input_at(t * g.duration() / o.duration); }));
    labels.push_back(-1);
  }
  for (std::size_t gi = 0; gi < o.guess_arm_amplitudes.size(); ++gi) {
    const double amp = o.guess_arm_amplitudes[gi], T = o.duration;
    starts.push_back(sample(
        nx, nu, N, T, o.free_time,
        [&](double t) {
          const double s = t / T, w = 2 * kPi / T;
          Eigen::VectorXd x(nx);
          for (int i = 0; i < nx; i += 2) {
            x[i] = x_from[i] + s * (x_to[i] - x_from[i]);
            x[i + 1] = (x_to[i] - x_from[i]) / T;
          }
          double a = amp;
          if (std::isfinite(o.arm_limit)) a = std::clamp(a, -0.9 * o.arm_limit, 0.9 * o.arm_limit);
          x[0] += a * std::sin(w * t);
          x[1] += a * w * std::cos(w * t);
          return x;
        },
        [&](double) { return Eigen::VectorXd::Zero(nu).eval(); }));
    labels.push_back(static_cast<int>(gi));
  }
  if (starts.empty()) throw std::invalid_argument("plan_trajectory: no initial guess");

  PlanResult best;
  bool have = false;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t s = 0; s < starts.size(); ++s) {
    Ipopt::SmartPtr<HermiteSimpsonNlp> nlp = new HermiteSimpsonNlp(model, x_from, x_to, o);
    nlp->set_start(starts[s]);
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    PlanResult r;
    r.status = status_name(status);
    r.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
    r.iterations = nlp->iterations();
    r.guess_used = labels[s];
    const std::vector<double>& z = nlp->solution().empty() ? starts[s] : nlp->solution();
    const double T = o.free_time ? z.back() : o.duration;
    r.trajectory = to_trajectory(model, z, N, T);
    r.max_defect = hermite_simpson_defect(model, r.trajectory);
    double xmax = 1;
    for (const auto& x : r.trajectory.x) xmax = std::max(xmax, x.lpNorm<Eigen::Infinity>());
    r.max_defect_relative = r.max_defect / xmax;
    double J = 0;
    for (int k = 0; k < N; ++k) {
      const auto i = static_cast<std::size_t>(k);
      J += T / N / 6.0 * (r.trajectory.u[i].squaredNorm() + 4 * r.trajectory.u_mid[i].squaredNorm() +
                          r.trajectory.u[i + 1].squaredNorm());
      r.max_abs_u = std::max({r.max_abs_u, r.trajectory.u[i].lpNorm<Eigen::Infinity>(),
                              r.trajectory.u_mid[i].lpNorm<Eigen::Infinity>(),
                              r.trajectory.u[i + 1].lpNorm<Eigen::Infinity>()});
    }
    r.objective = J + o.time_weight * T;
    if (!r.converged) r.diagnosis = diagnose(model, z, N, T, o, x_from, r.max_defect);
    best.total_iterations += r.iterations;
    const int total = best.total_iterations;
    // Keep the first converged one (or, with keep_best, the lowest objective); a failure is
    // kept only while nothing converged (the last failure, for its diagnosis).
    if (!have || (r.converged && (!best.converged || (o.keep_best && r.objective < best.objective))) ||
        (!r.converged && !best.converged)) {
      best = r;
      have = true;
    }
    best.total_iterations = total;
    best.guesses_tried = static_cast<int>(s) + 1;
    if (best.converged && !o.keep_best) break;
  }
  best.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return best;
}

}  // namespace furuta
