// The three benchmarked models (examples/furuta_{single,double,triple}.yaml) with every
// implementation of their dynamics: the shipped generated code (parameters in a struct), the
// same generated with --bake-parameters (bench/CMakeLists.txt), SymPy's q̈ in both parameter
// forms (bench/baseline) and the numeric furuta::RigidBodyModel built from the spec.
#pragma once

#include <cstdlib>
#include <string>

#include "bench_single_baked.hpp"
#include "bench_double_baked.hpp"
#include "bench_triple_baked.hpp"
#include "furuta_double.hpp"
#include "furuta_single.hpp"
#include "furuta_triple.hpp"
#include "sympy_2dof.h"
#include "sympy_3dof.h"
#include "sympy_4dof.h"

namespace furuta::bench {

/// Path of an example spec: $FURUTA_EXAMPLES_DIR/<file>, else the source tree's examples/.
inline std::string example_path(const char* file) {
  const char* dir = std::getenv("FURUTA_EXAMPLES_DIR");
  return std::string(dir != nullptr ? dir : FURUTA_EXAMPLES_DIR) + "/" + file;
}

// Each model: kName, kSpec, kJoints, Generated / Baked (generated Model types), and the
// SymPy q̈ with the parameters as numbers (sympy_numbers) and as an argument (sympy_params,
// given the spec's values). All q̈ functions: (q[n], qd[n], u[1]) -> qdd[n].

struct Single {
  static constexpr const char* kName = "single";
  static constexpr const char* kSpec = "furuta_single.yaml";
  static constexpr int kJoints = 2;
  using Generated = furuta_single::Model;
  using Baked = bench_single_baked::Model;
  static void sympy_numbers(const double* q, const double* qd, const double* u, double* qdd) {
    sympy_2dof_qdd(q, qd, u, qdd);
  }
  static void sympy_params(const double* q, const double* qd, const double* u, double* qdd) {
    sympy_2dof_qdd_params(q, qd, u, &sympy_2dof_default_params, qdd);
  }
};

struct Double {
  static constexpr const char* kName = "double";
  static constexpr const char* kSpec = "furuta_double.yaml";
  static constexpr int kJoints = 3;
  using Generated = furuta_double::Model;
  using Baked = bench_double_baked::Model;
  static void sympy_numbers(const double* q, const double* qd, const double* u, double* qdd) {
    sympy_3dof_qdd(q, qd, u, qdd);
  }
  static void sympy_params(const double* q, const double* qd, const double* u, double* qdd) {
    sympy_3dof_qdd_params(q, qd, u, &sympy_3dof_default_params, qdd);
  }
};

struct Triple {
  static constexpr const char* kName = "triple";
  static constexpr const char* kSpec = "furuta_triple.yaml";
  static constexpr int kJoints = 4;
  using Generated = furuta_triple::Model;
  using Baked = bench_triple_baked::Model;
  static void sympy_numbers(const double* q, const double* qd, const double* u, double* qdd) {
    sympy_4dof_qdd(q, qd, u, qdd);
  }
  static void sympy_params(const double* q, const double* qd, const double* u, double* qdd) {
    sympy_4dof_qdd_params(q, qd, u, &sympy_4dof_default_params, qdd);
  }
};

}  // namespace furuta::bench
