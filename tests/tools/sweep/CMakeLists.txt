# furuta sweep: study files, the runs' plan, determinism (threads, resumption, shards),
# merging, a known answer, the command end to end; the Slurm and GNU parallel round trips.
foreach(name IN ITEMS study_file_test run_plan_test sweep_results_test)
  furuta_add_gtest(${name} SOURCES ${name}.cpp LIBS furuta::tools)
endforeach()
foreach(name IN ITEMS sweep_determinism_test sweep_known_answer_test cli_sweep_test)
  furuta_add_gtest(${name} SOURCES ${name}.cpp LIBS furuta::tools LABELS sweep)
  target_compile_definitions(${name} PRIVATE FURUTA_EXE="$<TARGET_FILE:furuta>"
                                             FURUTA_SWEEP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(${name} furuta)
endforeach()
furuta_add_gtest(sweep_controllers_test SOURCES sweep_controllers_test.cpp LIBS furuta::tools LABELS "sweep;long")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/roundtrip_tests.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/roundtrip_tests.cmake)
endif()
