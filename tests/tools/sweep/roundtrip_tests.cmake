# The round trips of `furuta sweep` through a cluster's tools (docs/sweeps-cluster.md): the study
# roundtrip_study.yaml run locally, then sharded, merged, and compared byte for byte (runs.csv,
# runs.json) with the local run, once with all shards and once with one shard stopped mid-run,
# refused by merge, then resumed.
#   sweep_slurm_roundtrip     a Slurm job array on a one-node cluster the test starts on this
#                             machine (slurm-wlm and munge, installed when missing)
#   sweep_parallel_roundtrip  GNU parallel, 5 shards two at a time (parallel, installed when missing)
# Each script exits 77 (skipped) where it cannot run: not root and the packages missing, apt-get
# failing, or the daemons not starting. Included by tests/tools/sweep/CMakeLists.txt. In a
# sanitized build they get its environment (cmake/FurutaSanitize.cmake), which sbatch hands on to
# the jobs (--export=ALL) and parallel to its commands.
foreach(tool IN ITEMS slurm parallel)
  add_test(NAME sweep_${tool}_roundtrip
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/${tool}_roundtrip.sh
                   $<TARGET_FILE:furuta> ${CMAKE_CURRENT_LIST_DIR}/roundtrip_study.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/${tool}_roundtrip)
  # Both keep the machine's cores busy (two shards at a time, or the node's CPUs): run alone.
  set_tests_properties(sweep_${tool}_roundtrip PROPERTIES
    LABELS ${tool} SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
  if(FURUTA_SANITIZE)
    set_property(TEST sweep_${tool}_roundtrip APPEND PROPERTY ENVIRONMENT ${FURUTA_SANITIZER_ENV})
  endif()
endforeach()
