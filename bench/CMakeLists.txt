# furuta_benchmarks: Google Benchmark timings of the generated models against the SymPy
# baseline (bench/baseline, written by scripts/sympy_baseline.py) and the numeric
# furuta::RigidBodyModel. scripts/bench_report.py runs it and prints the tables of
# docs/benchmarks.md. Everything here is compiled with the same flags (the build type's).

set(FURUTA_BENCH_MODELS single double triple)

# Our generated code with the parameters baked in as numbers, generated at build time by
# furuta_add_model() (cmake/FurutaGenerate.cmake) under the namespace bench_<model>_baked, so
# that it links next to the shipped furuta_<model> libraries.
set(FURUTA_BENCH_BAKED_TARGETS)
foreach(model IN LISTS FURUTA_BENCH_MODELS)
  furuta_add_model(bench_${model}_baked
    SPEC ${PROJECT_SOURCE_DIR}/examples/furuta_${model}.yaml
    BAKE_PARAMETERS)
  list(APPEND FURUTA_BENCH_BAKED_TARGETS bench_${model}_baked)
endforeach()

# SymPy's q-double-dot (C99), committed; regenerate with
#   python3 scripts/sympy_baseline.py --emit bench/baseline
add_library(furuta_bench_sympy STATIC
  baseline/sympy_2dof.c baseline/sympy_3dof.c baseline/sympy_4dof.c)
target_include_directories(furuta_bench_sympy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/baseline)
set_target_properties(furuta_bench_sympy PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
find_library(FURUTA_LIBM m)
if(FURUTA_LIBM)
  target_link_libraries(furuta_bench_sympy PUBLIC ${FURUTA_LIBM})
endif()

add_executable(furuta_benchmarks
  furuta_benchmarks.cpp bench_models.hpp bench_states.hpp
  finite_difference.cpp finite_difference.hpp
  runtime_benchmarks.cpp planning_benchmarks.cpp)
target_link_libraries(furuta_benchmarks PRIVATE
  benchmark::benchmark furuta::tools furuta::planning
  furuta::furuta_single furuta::furuta_double furuta::furuta_triple
  ${FURUTA_BENCH_BAKED_TARGETS} furuta_bench_sympy)
target_compile_options(furuta_benchmarks PRIVATE ${FURUTA_WARNINGS})
# The example specs, for furuta::RigidBodyModel (overridable at run time with the
# environment variable FURUTA_EXAMPLES_DIR).
target_compile_definitions(furuta_benchmarks PRIVATE
  FURUTA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
