# report/: the paper report (`neurohex reproduce`) above experiment/.
add_library(neurohex_report
  settings.cpp
  format.cpp
  series_access.cpp
  stage_train.cpp
  stage_fig3.cpp
  stage_traces.cpp
  stage_tables.cpp
  stage_course.cpp
  stage_adapt.cpp
  claims.cpp
  figures.cpp
  run_plot.cpp
  markdown.cpp
  paths.cpp
  reproduce.cpp)
target_link_libraries(neurohex_report PUBLIC neurohex_experiment PRIVATE nlohmann_json::nlohmann_json)
# Where reproduce finds the plot scripts and the real recordings (ReproduceOptions).
set_source_files_properties(paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "NEUROHEX_REPORT_SOURCE_PLOTS_DIR=\"${CMAKE_SOURCE_DIR}/scripts/plots\";NEUROHEX_REPORT_INSTALLED_PLOTS_DIR=\"${CMAKE_INSTALL_PREFIX}/share/neurohex/plots\";NEUROHEX_REPORT_DATA_DIR=\"${NEUROHEX_DATA_DIR}\"")
