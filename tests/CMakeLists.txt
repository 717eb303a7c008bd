include(GoogleTest)

# Every test's temporary files go under this build tree (TMPDIR), so two build trees testing
# at once (a developer's and a CI clone on the same machine) never share a scratch folder.
set(NEUROHEX_TEST_TMPDIR "${CMAKE_BINARY_DIR}/test-tmp")
file(MAKE_DIRECTORY "${NEUROHEX_TEST_TMPDIR}")

# neurohex_add_test(NAME SOURCES... LIBS ... [LABELS ...]): one GoogleTest executable registered
# with CTest (LABELS: CTest labels of every test in it, e.g. soak).
function(neurohex_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    NEUROHEX_DEFAULT_DATA_DIR="${NEUROHEX_DATA_DIR}"
    NEUROHEX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    NEUROHEX_CLI="$<TARGET_FILE:neurohex>")
  set(labels "")
  if(T_LABELS)
    set(labels LABELS ${T_LABELS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 900 ENVIRONMENT "TMPDIR=${NEUROHEX_TEST_TMPDIR}" ${labels})
endfunction()

foreach(layer core reservoir cpg sim render control experiment report sweep install integration fuzz_regressions
        bad_inputs docs cli)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()

# Every C++ file is clang-formatted (the repo's .clang-format), so a change that is not fails CI.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME clang_format_check
           COMMAND sh -c "find apps bench fuzz include python src tests \\( -name '*.cpp' -o -name '*.hpp' \\) -print0 | xargs -0 '${CLANG_FORMAT}' --dry-run -Werror"
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endif()
