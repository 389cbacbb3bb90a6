// The kernels of a generated model, assembled on one Slp (see codegen.hpp for the math and
// kernel_table.hpp for the list of kernels).
#include <stdexcept>

#include "furuta/modeler/codegen.hpp"
#include "slp_builder.hpp"

namespace furuta {
namespace {

// LDLᵀ of a symmetric positive definite n×n matrix (row-major node ids, lower part used):
// H = L D Lᵀ, L unit lower triangular. d_j = H_jj − Σ_{k<j} L_jk W_jk with W_ik = L_ik d_k,
// L_ij = (H_ij − Σ_{k<j} W_ik L_jk) / d_j. Keeps 1/d_j for the solves.
struct Ldlt {
  int n;
  std::vector<int> L, W, inv_d;
};

Ldlt factor(Slp& s, const std::vector<int>& H, int n) {
  Ldlt f{n, std::vector<int>(n * n, s.constant(0)), std::vector<int>(n * n, s.constant(0)),
         std::vector<int>(n)};
  for (int j = 0; j < n; ++j) {
    int d = H[j * n + j];
    for (int k = 0; k < j; ++k) d = s.sub(d, s.mul(f.L[j * n + k], f.W[j * n + k]));
    f.inv_d[j] = s.div(s.constant(1), d);
    for (int i = j + 1; i < n; ++i) {
      int w = H[i * n + j];
      for (int k = 0; k < j; ++k) w = s.sub(w, s.mul(f.W[i * n + k], f.L[j * n + k]));
      f.W[i * n + j] = w;  // = L_ij d_j
      f.L[i * n + j] = s.mul(w, f.inv_d[j]);
    }
  }
  return f;
}

// x = H⁻¹ b: forward substitution with L, scaling by 1/d, back substitution with Lᵀ.
std::vector<int> solve(Slp& s, const Ldlt& f, const std::vector<int>& b) {
  const int n = f.n;
  std::vector<int> y(b);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < i; ++k) y[i] = s.sub(y[i], s.mul(f.L[i * n + k], y[k]));
  for (int i = 0; i < n; ++i) y[i] = s.mul(y[i], f.inv_d[i]);
  for (int i = n - 1; i >= 0; --i)
    for (int k = i + 1; k < n; ++k) y[i] = s.sub(y[i], s.mul(f.L[k * n + i], y[k]));
  return y;
}

Kernel array_kernel(KernelId id, const std::vector<std::vector<int>>& arrays) {
  Kernel k;
  k.id = id;
  for (size_t a = 0; a < arrays.size(); ++a)
    for (size_t i = 0; i < arrays[a].size(); ++i)
      k.outputs.push_back({static_cast<int>(a), static_cast<int>(i), arrays[a][i]});
  return k;
}

Kernel scalar_kernel(KernelId id, int node) {
  Kernel k;
  k.id = id;
  k.result = node;
  return k;
}

// Every kernel of the table, in its place, with outputs of the table's lengths.
void check_against_table(const Program& P, const ModelSizes& sizes) {
  if (static_cast<int>(P.kernels.size()) != kNumKernels)
    throw std::logic_error("build_program: not every kernel of the table is built");
  for (int i = 0; i < kNumKernels; ++i) {
    const Kernel& k = P.kernels[i];
    const KernelInfo& info = kernel_table()[i];
    if (static_cast<int>(k.id) != i)
      throw std::logic_error(std::string("build_program: kernel ") + info.name + " not built");
    if (info.scalar != (k.result >= 0))
      throw std::logic_error(std::string("build_program: result of ") + info.name);
    size_t expected = 0;
    for (const KernelArray& a : info.outputs) expected += array_length(a.length, sizes);
    if (k.outputs.size() != expected)
      throw std::logic_error(std::string("build_program: output lengths of ") + info.name);
  }
}

}  // namespace

Program build_program(const SymbolicModel& M, const CodegenOptions& options) {
  if (M.dh_dq.empty()) throw std::invalid_argument("build_program: model derived without Jacobians");
  Program P;
  Slp& s = P.slp;
  SlpBuilder b(M, options, s);
  const int n = M.n, m = M.m;

  std::vector<int> H(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) H[i * n + j] = H[j * n + i] = b.build(M.H(i, j));
  std::vector<int> h(n), g(n), Q(n), r(n);
  for (int i = 0; i < n; ++i) {
    h[i] = b.build(M.h[i]);
    g[i] = b.build(M.g[i]);
    Q[i] = b.build(M.Q[i]);
    r[i] = s.sub(Q[i], s.add(h[i], g[i]));  // H q̈ = r = Q − h − g
  }
  const Ldlt f = factor(s, H, n);
  const std::vector<int> qdd = solve(s, f, r);

  std::vector<int> xdot(2 * n);
  for (int i = 0; i < n; ++i) xdot[2 * i] = b.qd(i), xdot[2 * i + 1] = qdd[i];

  // ∂f/∂x (2n×2n, row-major) and ∂f/∂u (2n×m).
  const int nx = 2 * n;
  std::vector<int> A(nx * nx, s.constant(0)), Bm(nx * m, s.constant(0));
  for (int i = 0; i < n; ++i) A[(2 * i) * nx + 2 * i + 1] = s.constant(1);
  for (int k = 0; k < n; ++k) {
    // ∂r/∂q_k − (∂H/∂q_k) q̈
    std::vector<int> vq(n), vqd(n);
    for (int i = 0; i < n; ++i) {
      // One node-creating call per statement: a fixed order of nodes on every compiler.
      const int dg = b.build(M.dg_dq[i][k]);
      int v = s.neg(s.add(b.build(M.dh_dq[i][k]), dg));
      for (int j = 0; j < n; ++j) v = s.sub(v, s.mul(b.build(M.dH[k](i, j)), qdd[j]));
      vq[i] = v;
      const int dh = b.build(M.dh_dqd[i][k]);
      vqd[i] = s.sub(b.build(M.Q[i].diff(M.qd[k])), dh);
    }
    const std::vector<int> dq = solve(s, f, vq), dqd = solve(s, f, vqd);
    for (int i = 0; i < n; ++i) {
      A[(2 * i + 1) * nx + 2 * k] = dq[i];
      A[(2 * i + 1) * nx + 2 * k + 1] = dqd[i];
    }
  }
  for (int j = 0; j < m; ++j) {
    std::vector<int> e(n, s.constant(0));
    for (int i = 0; i < n; ++i) e[i] = b.build(M.Q[i].diff(M.u[j]));
    const std::vector<int> du = solve(s, f, e);
    for (int i = 0; i < n; ++i) Bm[(2 * i + 1) * m + j] = du[i];
  }

  std::vector<int> C(n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) C[i * n + j] = b.build(M.coriolis(i, j));

  // T = ½ q̇ᵀ H q̇ from the mass matrix nodes.
  int T = s.constant(0);
  for (int i = 0; i < n; ++i) {
    int row = s.mul(H[i * n + i], b.qd(i));
    for (int j = i + 1; j < n; ++j) {
      const int qd = b.qd(j);
      row = s.add(row, s.mul(s.mul(s.constant(2), H[i * n + j]), qd));
    }
    T = s.add(T, s.mul(row, b.qd(i)));
  }
  T = s.mul(s.constant(0.5), T);
  const int U = b.build(M.U);

  std::vector<int> frames, coms;
  for (const Vec3& p : M.frame_origins)
    for (const GiNaC::ex& c : p) frames.push_back(b.build(c));
  for (const Vec3& p : M.com_positions)
    for (const GiNaC::ex& c : p) coms.push_back(b.build(c));

  using K = KernelId;
  P.kernels.resize(kNumKernels);
  auto put = [&](Kernel k) { P.kernels[static_cast<int>(k.id)] = std::move(k); };
  put(array_kernel(K::kMassMatrix, {H}));
  put(array_kernel(K::kBiasForces, {h}));
  put(array_kernel(K::kGravityForces, {g}));
  put(array_kernel(K::kGeneralizedForces, {Q}));
  put(array_kernel(K::kCoriolisMatrix, {C}));
  put(array_kernel(K::kForwardDynamics, {qdd}));
  put(array_kernel(K::kDynamics, {xdot}));
  put(array_kernel(K::kDynamicsJacobians, {xdot, A, Bm}));
  put(scalar_kernel(K::kKineticEnergy, T));
  put(scalar_kernel(K::kPotentialEnergy, U));
  put(scalar_kernel(K::kTotalEnergy, s.add(T, U)));
  put(array_kernel(K::kFrameOrigins, {frames}));
  put(array_kernel(K::kComPositions, {coms}));
  check_against_table(P, ModelSizes{n, m, static_cast<int>(M.frame_origins.size()),
                                    static_cast<int>(M.com_positions.size())});
  return P;
}

GiNaC::exmap exact_parameter_values(const ModelSpec& spec) {
  GiNaC::exmap direct;
  for (const Parameter& p : spec.parameters) direct[p.symbol] = p.value.value;
  GiNaC::exmap values;
  for (const Parameter& p : spec.parameters) {
    GiNaC::ex v = p.value.value;
    for (size_t pass = 0; pass <= spec.parameters.size(); ++pass) {
      const GiNaC::ex next = v.subs(direct);
      if (next.is_equal(v)) break;
      v = next;
    }
    values[p.symbol] = v;
  }
  return values;
}

}  // namespace furuta
