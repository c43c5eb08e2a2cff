include(GNUInstallDirs)
# Every command is in the rigc_tools library, so the tests (test/unit/tools) and the
# whole-command fuzz target (fuzz/fuzz_commands.cpp) call what the commands call; the
# executable is main() alone (tools/rigc.cpp).
file(GLOB RIGC_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM RIGC_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rigc.cpp)
add_library(rigc_tools STATIC ${RIGC_TOOL_SOURCES})
target_link_libraries(rigc_tools PUBLIC rigc_frontend rigc_passes rigc_backend rigc_runtime
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(rigc_tools PRIVATE RIGC_VERSION="${PROJECT_VERSION}")
add_executable(rigc ${CMAKE_CURRENT_SOURCE_DIR}/rigc.cpp)
target_link_libraries(rigc PRIVATE rigc_tools)
# Installed and exported as rigc::rigc, the executable rigc_add_rig() runs.
add_executable(rigc::rigc ALIAS rigc)
install(TARGETS rigc EXPORT rigcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
