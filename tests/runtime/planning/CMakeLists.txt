# furuta::planning: Hermite–Simpson collocation (analytic cases, the double and triple
# swing-ups, replay), the trajectory type and its files.
furuta_add_gtest(collocation_test SOURCES collocation_test.cpp
  LIBS furuta::planning furuta::furuta_single furuta::furuta_double furuta::furuta_triple)
furuta_add_gtest(trajectory_test SOURCES trajectory_test.cpp LIBS furuta::planning)
