// The generated base regressor (emit_regressor.hpp), compiled by the host compiler with
// warnings as errors beside the model's generated code and loaded, against the regressor's
// own evaluation (RegressorEvaluator, the base columns) and the base parameter values.
#include "furuta/modeler/emit_regressor.hpp"

#include <gtest/gtest.h>

#include <random>

#include "furuta/tools/host_compiler.hpp"
#include "shared_library.hpp"

namespace furuta {
namespace {

using YFn = void (*)(const double*, const double*, const double*, const double*, double*);
using PiFn = void (*)(double*);
using NFn = int (*)();

void check_example(const std::string& name) {
  const ModelSpec spec = load_spec(std::string(FURUTA_SOURCE_DIR) + "/examples/" + name + ".yaml");
  const Regressor r = derive_regressor(spec);
  const BaseParameters b = find_base_parameters(r);
  const GeneratedFiles model = generate_cpp(spec, EmitOptions{});
  const GeneratedFiles reg = emit_base_regressor_cpp(r, b);
  EXPECT_EQ(reg.header_name, name + "_regressor.hpp");
  EXPECT_NE(reg.header.find("base_regressor"), std::string::npos);
  EXPECT_NE(reg.header.find("Operation counts"), std::string::npos);
  EXPECT_EQ(reg.source.find("new "), std::string::npos);  // no allocation
  EXPECT_EQ(reg.source.find("std::vector"), std::string::npos);

  TemporaryDirectory dir("furuta_regressor_test");
  const std::string d = dir.path() + "/";
  write_text_file(d + model.header_name, model.header);
  write_text_file(d + model.source_name, model.source);
  write_text_file(d + reg.header_name, reg.header);
  write_text_file(d + reg.source_name, reg.source);
  const std::string ns = name;
  write_text_file(d + "entry.cpp",
                  "#include \"" + reg.header_name + "\"\n"
                  "#define ENTRY extern \"C\" __attribute__((visibility(\"default\")))\n"
                  "ENTRY void y_base(const double* q, const double* qd, const double* qdd,\n"
                  "                  const double* s, double* Y) {\n"
                  "  " + ns + "::base_regressor(q, qd, qdd, s, " + ns + "::Parameters{}, Y);\n}\n"
                  "ENTRY void pi_base(double* pi) { " + ns + "::base_parameters(" + ns +
                  "::Parameters{}, pi); }\n"
                  "ENTRY int num_base() { return " + ns + "::kNumBaseParameters; }\n");
  run_compiler({default_compiler(), "-std=c++17", "-O2", "-fPIC", "-shared",
                "-fvisibility=hidden", "-Wall", "-Wextra", "-Wpedantic", "-Werror",
                d + model.source_name, d + reg.source_name, d + "entry.cpp", "-o", d + "lib.so"},
               d + "log.txt");
  const SharedLibrary lib(d + "lib.so");
  const auto y_base = reinterpret_cast<YFn>(lib.symbol("y_base"));
  const auto pi_base = reinterpret_cast<PiFn>(lib.symbol("pi_base"));
  const int nb = reinterpret_cast<NFn>(lib.symbol("num_base"))();
  ASSERT_EQ(nb, static_cast<int>(b.base.size()));

  std::vector<double> pib(nb);
  pi_base(pib.data());
  for (int j = 0; j < nb; ++j)
    EXPECT_NEAR(pib[j], b.base[j].value, 1e-14 * (1 + std::abs(b.base[j].value))) << j;

  const RegressorEvaluator E(r);
  const int n = r.n;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(-3, 3);
  double worst = 0;
  for (int s = 0; s < 200; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n), sigma(n);
    for (int i = 0; i < n; ++i) q[i] = U(rng), qd[i] = U(rng), qdd[i] = U(rng), sigma[i] = U(rng) / 3;
    const Eigen::MatrixXd ref = base_regressor(E.evaluate(q, qd, qdd, sigma), b);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Y(n, nb);
    y_base(q.data(), qd.data(), qdd.data(), sigma.data(), Y.data());
    worst = std::max(worst, (Y - ref).cwiseAbs().maxCoeff() / (1 + ref.cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst, 1e-13) << name;
}

TEST(EmitBaseRegressor, CompiledSingle) { check_example("furuta_single"); }
TEST(EmitBaseRegressor, CompiledTripleRig) { check_example("furuta_triple_rig"); }

}  // namespace
}  // namespace furuta
