# libFuzzer targets for the parsers (docs/hardening.md). Needs clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DNEUROHEX_FUZZ=ON \
#         -DNEUROHEX_BUILD_TESTS=OFF -DNEUROHEX_BUILD_BENCH=OFF
# scripts/fuzz builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "NEUROHEX_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

set(NEUROHEX_FUZZ_SANITIZERS address,undefined)
set(NEUROHEX_FUZZ_COMMON -fno-omit-frame-pointer -fno-sanitize-recover=all -g)
# clang warns about a few things gcc does not; these are for this build only.
set(NEUROHEX_FUZZ_NOWARN)

# The libraries whose code the targets reach, compiled with coverage and sanitizers.
set(NEUROHEX_FUZZ_LIBS neurohex_core neurohex_cpg neurohex_reservoir neurohex_control neurohex_sweep)
foreach(lib IN LISTS NEUROHEX_FUZZ_LIBS)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,${NEUROHEX_FUZZ_SANITIZERS}
                                        ${NEUROHEX_FUZZ_COMMON} ${NEUROHEX_FUZZ_NOWARN})
endforeach()

add_library(neurohex_fuzz_entry STATIC entry_points.cpp)
target_compile_options(neurohex_fuzz_entry PRIVATE
  -fsanitize=fuzzer-no-link,${NEUROHEX_FUZZ_SANITIZERS} ${NEUROHEX_FUZZ_COMMON} ${NEUROHEX_FUZZ_NOWARN})
target_link_libraries(neurohex_fuzz_entry PUBLIC ${NEUROHEX_FUZZ_LIBS})

foreach(target fuzz_series fuzz_config fuzz_model fuzz_weights fuzz_sweep_spec)
  add_executable(${target} fuzz_main.cpp)
  target_compile_definitions(${target} PRIVATE NEUROHEX_FUZZ_ENTRY=${target})
  target_compile_options(${target} PRIVATE
    -fsanitize=fuzzer,${NEUROHEX_FUZZ_SANITIZERS} ${NEUROHEX_FUZZ_COMMON} ${NEUROHEX_FUZZ_NOWARN})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,${NEUROHEX_FUZZ_SANITIZERS})
  target_link_libraries(${target} PRIVATE neurohex_fuzz_entry)
endforeach()
add_custom_target(fuzz_all DEPENDS fuzz_series fuzz_config fuzz_model fuzz_weights fuzz_sweep_spec)

# Seed corpus maker (not a fuzz target): writes small real models and weights files.
add_executable(fuzz_make_corpus make_corpus.cpp)
target_compile_options(fuzz_make_corpus PRIVATE
  -fsanitize=${NEUROHEX_FUZZ_SANITIZERS} ${NEUROHEX_FUZZ_COMMON} ${NEUROHEX_FUZZ_NOWARN})
target_link_options(fuzz_make_corpus PRIVATE -fsanitize=${NEUROHEX_FUZZ_SANITIZERS})
target_link_libraries(fuzz_make_corpus PRIVATE neurohex_control)
