# One Google Benchmark program per layer: bench_<layer>.cpp, linked against neurohex_<layer>.
foreach(layer reservoir cpg sim render control experiment sweep)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench_${layer}.cpp" AND TARGET neurohex_${layer})
    add_executable(bench_${layer} bench_${layer}.cpp)
    target_link_libraries(bench_${layer} PRIVATE neurohex_${layer} benchmark::benchmark)
  endif()
endforeach()
if(TARGET bench_sim)
  target_link_libraries(bench_sim PRIVATE neurohex_cpg neurohex_experiment)  # CPG loop, SPEC gaits
endif()
