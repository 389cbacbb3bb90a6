# Tests of furuta::runtime, one folder per topic of its headers.
foreach(topic IN ITEMS dynamics numerics control estimation simulation planning)
  add_subdirectory(${topic})
endforeach()
