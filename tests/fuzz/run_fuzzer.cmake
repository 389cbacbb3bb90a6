# cmake -DFUZZER=<exe> -DCORPUS=<dir> -DWORK=<dir> -DRUNS=<n> -DMAX_LEN=<bytes>
#       -DMAX_TIME=<s> -DUNIT_TIMEOUT=<s> -P run_fuzzer.cmake
# One fuzz CTest: libFuzzer runs every input of CORPUS (read only), then RUNS mutated inputs
# from seed 1, at most MAX_LEN bytes each, for at most MAX_TIME seconds; new inputs are written
# to WORK/new (emptied first), a crashing input to WORK/crash-* (kept for the report).
# Fails on a crash, a sanitizer report, an input slower than UNIT_TIMEOUT s or too much memory.
foreach(var IN ITEMS FUZZER CORPUS WORK RUNS MAX_LEN MAX_TIME UNIT_TIMEOUT)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_fuzzer.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK}/new)
file(MAKE_DIRECTORY ${WORK}/new)
execute_process(
  COMMAND ${FUZZER} -seed=1 -runs=${RUNS} -max_len=${MAX_LEN} -max_total_time=${MAX_TIME}
          -timeout=${UNIT_TIMEOUT} -rss_limit_mb=2048 -print_final_stats=1
          -artifact_prefix=${WORK}/ ${WORK}/new ${CORPUS}
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${FUZZER} failed (${result}); the input is in ${WORK}/")
endif()
