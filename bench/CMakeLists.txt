# One Google Benchmark program per layer: bench_<layer>.cpp, linked against neurohex_<layer>.
foreach(layer reservoir cpg sim render control experiment sweep)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench_${layer}.cpp" AND TARGET neurohex_${layer})
    add_executable(bench_${layer} bench_${layer}.cpp)
    target_link_libraries(bench_${layer} PRIVATE neurohex_${layer} benchmark::benchmark)
    # Every benchmark runs once, briefly, in CTest, so none can rot (the numbers are not
    # checked here; run the binary alone for them).
    add_test(NAME bench_${layer}_runs COMMAND bench_${layer} --benchmark_min_time=0.001)
    set_tests_properties(bench_${layer}_runs PROPERTIES LABELS bench TIMEOUT 300)
  endif()
endforeach()
if(TARGET bench_sim)
  target_link_libraries(bench_sim PRIVATE neurohex_cpg neurohex_experiment)  # CPG loop, default gait
endif()
# The course scenes: contact filter on and off (sim/course_contact_filter.hpp).
if(TARGET neurohex_sim AND TARGET neurohex_experiment)
  add_executable(bench_course bench_course.cpp)
  target_link_libraries(bench_course PRIVATE neurohex_sim neurohex_cpg neurohex_experiment
                                             benchmark::benchmark)
  add_test(NAME bench_course_runs COMMAND bench_course --benchmark_min_time=0.001)
  set_tests_properties(bench_course_runs PROPERTIES LABELS bench TIMEOUT 300)
endif()
