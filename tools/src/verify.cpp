#include "furuta/tools/verify.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>

#include "compiled_model.hpp"
#include "furuta/tools/dh_table_from_spec.hpp"
#include "furuta/modeler/symbolic_eval.hpp"
#include "furuta/runtime/numerics/integrator.hpp"
#include "furuta/runtime/dynamics/rigid_body_model.hpp"

namespace furuta {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEquivalenceTolerance = 1e-10;

// ‖a − b‖∞ / ‖b‖∞ (absolute when b = 0).
double rel(const MatrixXd& a, const MatrixXd& b) {
  const double d = (a - b).cwiseAbs().maxCoeff(), s = b.cwiseAbs().maxCoeff();
  return s > 0 ? d / s : d;
}
double rel(double a, double b) { return std::fabs(b) > 0 ? std::fabs(a - b) / std::fabs(b) : std::fabs(a - b); }

struct Quantities {
  MatrixXd H;
  VectorXd h, g, Q, qdd;
  double T = 0, U = 0;
};

double worst_difference(const Quantities& a, const Quantities& b, std::string& which) {
  const std::pair<const char*, double> errs[] = {
      {"H", rel(a.H, b.H)},       {"h", rel(a.h, b.h)}, {"g", rel(a.g, b.g)},
      {"Q", rel(a.Q, b.Q)},       {"qdd", rel(a.qdd, b.qdd)},
      {"T", rel(a.T, b.T)},       {"U", rel(a.U, b.U)}};
  double worst = 0;
  for (const auto& [name, e] : errs)
    if (e >= worst) worst = e, which = name;
  return worst;
}

struct Worst {
  double value = 0;
  std::string note;
  void update(double v, const std::string& n) {
    if (v > value || note.empty()) value = std::max(value, v), note = n;
  }
};

Quantities from_compiled(const CompiledFunctions& f, const VectorXd& q, const VectorXd& qd,
                         const VectorXd& u) {
  const int n = static_cast<int>(q.size());
  Quantities r;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> H(n, n);
  f.mass_matrix(q.data(), H.data());
  r.H = H;
  r.h.resize(n), r.g.resize(n), r.Q.resize(n), r.qdd.resize(n);
  f.bias_forces(q.data(), qd.data(), r.h.data());
  f.gravity_forces(q.data(), r.g.data());
  f.generalized_forces(qd.data(), u.data(), r.Q.data());
  f.forward_dynamics(q.data(), qd.data(), u.data(), r.qdd.data());
  r.T = f.kinetic_energy(q.data(), qd.data());
  r.U = f.potential_energy(q.data());
  return r;
}

Quantities from_reference(const RigidBodyModel& rb, const VectorXd& q, const VectorXd& qd,
                          const VectorXd& u) {
  const int n = static_cast<int>(q.size());
  Quantities r;
  r.H.resize(n, n), r.h.resize(n), r.g.resize(n), r.Q.resize(n), r.qdd.resize(n);
  RigidBodyData d(rb);
  rb.mass_matrix(d, q, r.H);
  rb.bias(d, q, qd, r.h);
  rb.gravity(d, q, r.g);
  rb.generalized_forces(qd, u, r.Q);
  rb.forward_dynamics_aba(d, q, qd, u, r.qdd);
  r.T = rb.kinetic_energy(d, q, qd);
  r.U = rb.potential_energy(d, q);
  return r;
}

Quantities from_symbolic(const SymbolicEvaluator& ev, const VectorXd& q, const VectorXd& qd,
                         const VectorXd& u) {
  const NumericDynamics d = ev.evaluate(q, qd, u);
  return Quantities{d.H, d.h, d.g, d.Q, d.qdd, d.kinetic, d.potential};
}

VerifyCheck check(const std::string& name, const Worst& w, double tol) {
  return VerifyCheck{name, w.value, tol, w.value <= tol, false, w.note};
}

VerifyCheck skipped(const std::string& name, const std::string& why) {
  return VerifyCheck{name, 0, 0, true, true, why};
}

// Central differences of f(x, u): A (nx×nx), B (nx×m), row-major like the generated code.
double jacobian_error(const CompiledFunctions& f, const VectorXd& x, const VectorXd& u) {
  const int nx = static_cast<int>(x.size()), m = static_cast<int>(u.size());
  std::vector<double> xd(nx), A(nx * nx), B(nx * m), fp(nx), fm(nx);
  f.dynamics_jacobians(x.data(), u.data(), xd.data(), A.data(), B.data());
  double err = 0, scale = 1;
  for (double a : A) scale = std::max(scale, std::fabs(a));
  for (double b : B) scale = std::max(scale, std::fabs(b));
  auto column = [&](VectorXd xp, VectorXd xm, VectorXd up, VectorXd um, double h, int col,
                    const std::vector<double>& J, int ncols) {
    f.dynamics(xp.data(), up.data(), fp.data());
    f.dynamics(xm.data(), um.data(), fm.data());
    for (int i = 0; i < nx; ++i)
      err = std::max(err, std::fabs((fp[i] - fm[i]) / (2 * h) - J[i * ncols + col]) / scale);
  };
  for (int j = 0; j < nx; ++j) {
    const double h = 1e-6 * std::max(1.0, std::fabs(x[j]));
    VectorXd xp = x, xm = x;
    xp[j] += h, xm[j] -= h;
    column(xp, xm, u, u, h, j, A, nx);
  }
  for (int j = 0; j < m; ++j) {
    const double h = 1e-6 * std::max(1.0, std::fabs(u[j]));
    VectorXd up = u, um = u;
    up[j] += h, um[j] -= h;
    column(x, x, up, um, h, j, B, m);
  }
  return err;
}

// CVODE, 10 s, no friction, no torque: max |E(t) − E(0)| / max(|E(0)|, max T).
double energy_drift(const CompiledFunctions& f, int n, int m, std::string& note) {
  const int nx = 2 * n;
  VectorXd x(nx);
  for (int k = 0; k < n; ++k) {
    x[2 * k] = k == 0 ? 0.0 : 1.0 + 0.3 * k;  // pendulum links well away from rest
    x[2 * k + 1] = k == 0 ? 1.0 : -0.5;
  }
  const std::vector<double> u(m, 0.0);
  CvodeIntegrator::Options opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-12;
  opt.max_num_steps = 1000000;
  CvodeIntegrator cv(
      nx, [&](double, const double* s, double* sd) { f.dynamics(s, u.data(), sd); },
      [&](double, const double* s, double* J) {
        std::vector<double> sd(nx), A(nx * nx), B(nx * m);
        f.dynamics_jacobians(s, u.data(), sd.data(), A.data(), B.data());
        for (int i = 0; i < nx; ++i)
          for (int j = 0; j < nx; ++j) J[j * nx + i] = A[i * nx + j];  // column-major
      },
      opt);
  auto energy = [&](const VectorXd& s, double* T) {
    VectorXd q(n), qd(n);
    for (int k = 0; k < n; ++k) q[k] = s[2 * k], qd[k] = s[2 * k + 1];
    *T = f.kinetic_energy(q.data(), qd.data());
    return *T + f.potential_energy(q.data());
  };
  double T0;
  const double E0 = energy(x, &T0);
  double scale = std::max(std::fabs(E0), T0), drift = 0;
  cv.reset(0.0, x.data());
  for (int i = 1; i <= 1000; ++i) {
    cv.advance_to(0.01 * i, x.data());
    double T;
    const double E = energy(x, &T);
    scale = std::max(scale, T);
    drift = std::max(drift, std::fabs(E - E0));
  }
  note = "E(0) = " + std::to_string(E0) + " J, energy scale " + std::to_string(scale) + " J";
  return drift / scale;
}

}  // namespace

bool VerifyReport::passed() const {
  for (const VerifyCheck& c : checks)
    if (!c.passed) return false;
  return true;
}

VerifyReport verify_model(const ModelSpec& spec, const VerifyOptions& options) {
  namespace fs = std::filesystem;
  VerifyReport report;
  report.model = spec.name;
  report.samples = options.samples;
  const SymbolicModel model = derive(spec);
  const SymbolicEvaluator ev(model);
  RigidBodyModel rb(to_dh_table(spec));
  const int n = model.n, m = model.m;

  // The compiled code: the spec (plus any compiled-only overrides) and a frictionless copy.
  std::unique_ptr<CompiledModel> compiled;
  std::string compile_note;
  std::string dir = options.work_dir;
  const bool temporary = dir.empty();
  if (options.compile) {
    try {
      if (temporary) {
        std::string tmpl = (fs::temp_directory_path() / "furuta-verify-XXXXXX").string();
        if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
        dir = tmpl;
      } else {
        fs::create_directories(dir);
      }
      std::vector<Override> ov;
      for (const std::string& o : spec.overrides) ov.push_back(parse_override(o));
      for (const std::string& o : options.compiled_overrides) ov.push_back(parse_override(o));
      ModelSpec for_code = parse_spec(spec.source_text, spec.source_path, ov);
      ModelSpec frictionless = for_code;
      for (DhRow& r : frictionless.rows) r.friction.value = r.coulomb.value = r.offset.value = 0;
      compiled = std::make_unique<CompiledModel>(
          for_code, frictionless,
          options.compiler.empty() ? default_compiler() : options.compiler, dir);
    } catch (const std::exception& e) {
      compile_note = e.what();
    }
  } else {
    compile_note = "not requested (--no-compile)";
  }

  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-5, 5);
  const double tau_max = spec.actuator ? spec.evaluate(spec.actuator->torque_limit) : 5.0;
  std::uniform_real_distribution<double> torque(-tau_max, tau_max);

  Worst gen_sym, sym_ref, gen_ref, asym, skew, hcq, power, jac;
  double min_ratio = 1;
  for (int s = 0; s < options.samples; ++s) {
    VectorXd q(n), qd(n), u(m);
    for (int k = 0; k < n; ++k) q[k] = angle(rng), qd[k] = speed(rng);
    for (int j = 0; j < m; ++j) u[j] = torque(rng);
    const std::string at = "sample " + std::to_string(s);
    const Quantities sym = from_symbolic(ev, q, qd, u), ref = from_reference(rb, q, qd, u);
    std::string which;
    double e = worst_difference(sym, ref, which);
    sym_ref.update(e, which + ", " + at);
    if (compiled) {
      const Quantities gen = from_compiled(compiled->model(), q, qd, u);
      e = worst_difference(gen, sym, which);
      gen_sym.update(e, which + ", " + at);
      e = worst_difference(gen, ref, which);
      gen_ref.update(e, which + ", " + at);
      VectorXd x(2 * n);
      for (int k = 0; k < n; ++k) x[2 * k] = q[k], x[2 * k + 1] = qd[k];
      jac.update(jacobian_error(compiled->model(), x, u), at);
    }
    // Physics of the symbolic model.
    asym.update(rel(sym.H, sym.H.transpose()), at);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(sym.H);
    min_ratio = std::min(min_ratio, eig.eigenvalues().minCoeff() / eig.eigenvalues().maxCoeff());
    const MatrixXd C = ev.coriolis(q, qd), Hd = ev.mass_matrix_rate(q, qd);
    const MatrixXd N = Hd - 2 * C;
    skew.update((N + N.transpose()).cwiseAbs().maxCoeff() / std::max(Hd.cwiseAbs().maxCoeff(), 1e-300), at);
    hcq.update(rel(C * qd, sym.h), at);
    const double p = qd.dot(sym.Q), scale = (qd.cwiseProduct(sym.Q)).cwiseAbs().sum();
    power.update(std::fabs(ev.energy_rate(q, qd, u) - p) / std::max(scale, 1e-300), at);
  }

  auto& c = report.checks;
  const std::string no_code = "generated code not available: " + compile_note;
  c.push_back(compiled ? check("generated code = symbolic model (H, h, g, Q, qdd, T, U)", gen_sym,
                               kEquivalenceTolerance)
                       : skipped("generated code = symbolic model", no_code));
  c.push_back(check("symbolic model = Newton-Euler/CRBA/ABA (H, h, g, Q, qdd, T, U)", sym_ref,
                    kEquivalenceTolerance));
  c.push_back(compiled ? check("generated code = Newton-Euler/CRBA/ABA", gen_ref,
                               kEquivalenceTolerance)
                       : skipped("generated code = Newton-Euler/CRBA/ABA", no_code));
  VerifyCheck spd = check("H symmetric positive definite", asym, 1e-14);
  spd.passed = spd.passed && min_ratio > 0;
  spd.note = "asymmetry shown; smallest lambda_min/lambda_max = " + std::to_string(min_ratio);
  c.push_back(spd);
  c.push_back(check("Hdot - 2C skew-symmetric", skew, 1e-10));
  c.push_back(check("h = C(q, qd) qd", hcq, 1e-10));
  c.push_back(check("dE/dt = qd' Q", power, 1e-10));
  if (compiled) {
    c.push_back(check("df/dx, df/du = central differences", jac, 1e-6));
    std::string note;
    const double drift = energy_drift(compiled->frictionless(), n, m, note);
    c.push_back(VerifyCheck{"energy conserved without friction and torque (CVODE, 10 s)", drift,
                            1e-8, drift < 1e-8, false, note});
    const bool clean = compiled->diagnostics().empty();
    c.push_back(VerifyCheck{"generated code compiles without warnings (-Wall -Wextra -Wpedantic)",
                            clean ? 0.0 : 1.0, 0, clean, false,
                            clean ? "" : compiled->diagnostics()});
  } else {
    c.push_back(skipped("df/dx, df/du = central differences", no_code));
    c.push_back(skipped("energy conserved without friction and torque (CVODE, 10 s)", no_code));
    // A compile check that was asked for and could not run is a failure, not a skip.
    c.push_back(options.compile
                    ? VerifyCheck{"generated code compiles without warnings (-Wall -Wextra -Wpedantic)",
                                  1.0, 0, false, false, "it did not compile: " + compile_note}
                    : skipped("generated code compiles without warnings", no_code));
  }
  compiled.reset();
  if (temporary && !dir.empty()) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return report;
}

}  // namespace furuta
