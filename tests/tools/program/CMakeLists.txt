# The interpreted kernels of a spec read at run time against the compiled generated code.
furuta_add_gtest(program_model_test SOURCES program_model_test.cpp
                 LIBS furuta::tools furuta::furuta_single furuta::furuta_double furuta::furuta_triple)
furuta_add_gtest(dh_table_from_spec_test SOURCES dh_table_from_spec_test.cpp LIBS furuta::tools)
# The generated code compiled at run time with run-time parameters, against the interpreted
# program.
furuta_add_gtest(compiled_dynamics_model_test SOURCES compiled_dynamics_model_test.cpp
                 LIBS furuta::tools)
