# The report's claims and tools (no simulation) and the end-to-end `neurohex reproduce --smoke`.
neurohex_add_test(test_report
  SOURCES test_claims.cpp test_report_tools.cpp
  LIBS neurohex_report)
neurohex_add_test(test_reproduce
  SOURCES test_reproduce.cpp
  LIBS neurohex_report nlohmann_json::nlohmann_json)
add_dependencies(test_reproduce neurohex)
