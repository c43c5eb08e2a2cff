include(GNUInstallDirs)
file(GLOB RIGC_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rigc ${RIGC_TOOL_SOURCES})
target_link_libraries(rigc PRIVATE rigc_frontend rigc_passes rigc_backend rigc_runtime
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(rigc PRIVATE RIGC_VERSION="${PROJECT_VERSION}")
# Installed and exported as rigc::rigc, the executable rigc_add_rig() runs.
add_executable(rigc::rigc ALIAS rigc)
install(TARGETS rigc EXPORT rigcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
