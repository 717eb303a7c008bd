# The user docs stand alone: no reference outside the repository, no link to a missing file,
# every model.md §x.y exists (scripts/docs-check).
add_test(NAME docs_check COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/docs-check
         ${CMAKE_SOURCE_DIR})

# docs/cli.md is the binary's own --help (scripts/cli-doc); fails when they drift apart.
add_test(NAME cli_doc_check
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/cli-doc --cli $<TARGET_FILE:neurohex>
                 --check ${CMAKE_SOURCE_DIR}/docs/cli.md)
