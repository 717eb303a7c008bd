# Every cmd_<name>.cpp is one sub-command that registers itself (see command.hpp).
file(GLOB NEUROHEX_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(neurohex main.cpp ${NEUROHEX_COMMANDS})
target_link_libraries(neurohex PRIVATE CLI11::CLI11 neurohex_core)
foreach(layer reservoir cpg sim render control experiment report sweep)
  if(TARGET neurohex_${layer})
    target_link_libraries(neurohex PRIVATE neurohex_${layer})
  endif()
endforeach()
# `cmake --install build` puts it on PATH (<prefix>/bin, default /usr/local/bin).
install(TARGETS neurohex RUNTIME DESTINATION bin COMPONENT runtime)
