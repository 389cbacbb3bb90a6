# The numeric rigid-body reference (recursive Newton-Euler, CRBA, ABA).
furuta_add_gtest(rigid_body_closed_form_test SOURCES rigid_body_closed_form_test.cpp LIBS furuta::runtime)
furuta_add_gtest(rigid_body_random_test SOURCES rigid_body_random_test.cpp LIBS furuta::runtime)

# The allocation check compiles the rigid-body sources itself, with Eigen's run-time malloc
# guard and with assertions on (the guard reports through eigen_assert, which NDEBUG removes).
furuta_add_gtest(rigid_body_nomalloc_test
  SOURCES rigid_body_nomalloc_test.cpp
          ${PROJECT_SOURCE_DIR}/runtime/src/dynamics/rigid_body_model.cpp
          ${PROJECT_SOURCE_DIR}/runtime/src/dynamics/rigid_body_model_dynamics.cpp
          ${PROJECT_SOURCE_DIR}/runtime/src/model/dh_table.cpp
  LIBS Eigen3::Eigen)
target_include_directories(rigid_body_nomalloc_test PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include
                                                            ${PROJECT_SOURCE_DIR}/runtime/src)
target_compile_definitions(rigid_body_nomalloc_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(rigid_body_nomalloc_test PRIVATE -UNDEBUG)
