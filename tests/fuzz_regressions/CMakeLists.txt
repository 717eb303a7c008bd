# Replays every input kept in fuzz/regressions/<target>/ (inputs that once crashed a fuzz
# target) and every seed in fuzz/corpus/<target>/ through the fuzz targets' entry points
# (fuzz/entry_points.cpp), under the normal gcc build.
neurohex_add_test(test_fuzz_regressions
  SOURCES test_fuzz_regressions.cpp ${CMAKE_SOURCE_DIR}/fuzz/entry_points.cpp
  LIBS neurohex_core neurohex_cpg neurohex_reservoir neurohex_control neurohex_sweep)
target_include_directories(test_fuzz_regressions PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
