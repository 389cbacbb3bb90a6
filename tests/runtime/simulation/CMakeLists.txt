# Simulation tests: the CVODE plant, the simulation log and its metrics, and closed-loop
# outcomes of the controllers.
foreach(test IN ITEMS plant_test simulation_log_test closed_loop_test trajectory_supervisor_test)
  furuta_add_gtest(${test} SOURCES ${test}.cpp LIBS furuta::runtime furuta::furuta_single)
endforeach()
