# Runtime tests: the numeric rigid-body reference and the CVODE wrapper.
furuta_add_gtest(rigid_body_closed_form_test SOURCES rigid_body_closed_form_test.cpp LIBS furuta::runtime)
furuta_add_gtest(rigid_body_random_test SOURCES rigid_body_random_test.cpp LIBS furuta::runtime)
furuta_add_gtest(integrator_test SOURCES integrator_test.cpp LIBS furuta::runtime)
furuta_add_gtest(erk_integrator_test SOURCES erk_integrator_test.cpp LIBS furuta::runtime)

# The allocation check compiles the rigid-body sources itself, with Eigen's run-time malloc
# guard and with assertions on (the guard reports through eigen_assert, which NDEBUG removes).
furuta_add_gtest(rigid_body_nomalloc_test
  SOURCES rigid_body_nomalloc_test.cpp
          ${PROJECT_SOURCE_DIR}/runtime/src/rigid_body_chain.cpp
          ${PROJECT_SOURCE_DIR}/runtime/src/rigid_body_chain_dynamics.cpp
          ${PROJECT_SOURCE_DIR}/runtime/src/chain.cpp
  LIBS Eigen3::Eigen)
target_include_directories(rigid_body_nomalloc_test PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)
target_compile_definitions(rigid_body_nomalloc_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(rigid_body_nomalloc_test PRIVATE -UNDEBUG)
