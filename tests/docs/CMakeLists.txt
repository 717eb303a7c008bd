# The user docs stand alone: no reference outside the repository, no link to a missing file,
# every model.md §x.y exists (scripts/docs-check).
add_test(NAME docs_check COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/docs-check
         ${CMAKE_SOURCE_DIR})

# docs/cli.md is the binary's own --help (scripts/cli-doc); fails when they drift apart.
add_test(NAME cli_doc_check
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/cli-doc --cli $<TARGET_FILE:neurohex>
                 --check ${CMAKE_SOURCE_DIR}/docs/cli.md)

# The README's gap story and claim count, and docs/media/gap_signals.png's record, are what the
# commands make today (scripts/readme-facts reruns the demo's train + gap run, ≈ 15 s idle).
add_test(NAME readme_facts_check
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/readme-facts
                 --cli $<TARGET_FILE:neurohex> --check)
set_tests_properties(readme_facts_check PROPERTIES TIMEOUT 600)

# docs/sim.md's table of the pure CPG on the scenarios and its gallery caption are what the
# commands make today (scripts/sim-facts reruns 16 pure-CPG runs).
add_test(NAME sim_facts_check
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/sim-facts
                 --cli $<TARGET_FILE:neurohex> --check)
set_tests_properties(sim_facts_check PROPERTIES TIMEOUT 900)
