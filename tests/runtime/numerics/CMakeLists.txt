# Numerics: the CVODE and explicit Runge-Kutta integrators, the matrix exponential, noise streams.
furuta_add_gtest(integrator_test SOURCES integrator_test.cpp LIBS furuta::runtime)
furuta_add_gtest(erk_integrator_test SOURCES erk_integrator_test.cpp LIBS furuta::runtime)
furuta_add_gtest(expm_test SOURCES expm_test.cpp LIBS furuta::runtime furuta::furuta_single)
furuta_add_gtest(random_test SOURCES random_test.cpp LIBS furuta::runtime)
