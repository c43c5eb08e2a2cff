include(GNUInstallDirs)
# Every command is in the rigc_tools library, so the tests (test/unit/tools) and the
# whole-command fuzz target (fuzz/fuzz_commands.cpp) call what the commands call; the
# executable is main() alone (tools/rigc.cpp).
#
# Except `rigc inspect`'s server: it is in rigc_inspect (tools/inspect/), linked into its own
# executable rigc-inspect, which `rigc inspect ARGS...` execs from rigc's directory
# (tools/InspectLauncher.cpp). Debian's libcpp-httplib.so pulls in libssl, libcrypto, Brotli and
# zlib: linked into rigc, their relocations and OpenSSL's initialisation (httplib's static
# constructor) cost every process ~9M of its 13.6M start-up instructions, ~40% of compiling a
# small rig, and asset pipelines run rigc once per file. So rigc and rigc_tools never link it.
file(GLOB RIGC_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM RIGC_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/rigc.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/rigc-inspect.cpp)
file(GLOB RIGC_INSPECT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inspect/*.cpp)

add_library(rigc_tools STATIC ${RIGC_TOOL_SOURCES})
target_link_libraries(rigc_tools PUBLIC rigc_frontend rigc_passes rigc_backend rigc_runtime
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(rigc_tools PRIVATE RIGC_VERSION="${PROJECT_VERSION}")
add_executable(rigc ${CMAKE_CURRENT_SOURCE_DIR}/rigc.cpp)
target_link_libraries(rigc PRIVATE rigc_tools)

# cpp-httplib for rigc-inspect (libcpp-httplib-dev). Debian ships it compiled
# (libcpp-httplib.so) with OpenSSL, zlib and Brotli support, and the header
# must be included with the same CPPHTTPLIB_* definitions the library was
# built with: its pkg-config file gives them. The runtime never links it.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(rigc_inspect STATIC ${RIGC_INSPECT_SOURCES})
target_link_libraries(rigc_inspect PUBLIC rigc_tools PkgConfig::CPP_HTTPLIB Threads::Threads)
# The page's files in the source tree, the inspector's default page directory
# in a build tree (tools/inspect/InspectServer.cpp findPageDir).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/inspect/InspectServer.cpp PROPERTIES
  COMPILE_DEFINITIONS RIGC_SOURCE_PAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/inspect/page")
add_executable(rigc-inspect ${CMAKE_CURRENT_SOURCE_DIR}/rigc-inspect.cpp)
target_link_libraries(rigc-inspect PRIVATE rigc_inspect)
# rigc execs it from its own directory, in the build tree and installed.
add_dependencies(rigc rigc-inspect)
install(TARGETS rigc-inspect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Installed and exported as rigc::rigc, the executable rigc_add_rig() runs.
add_executable(rigc::rigc ALIAS rigc)
install(TARGETS rigc EXPORT rigcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The inspector's page goes to share/rigc/inspector, where an installed rigc
# looks for it: its own files (tools/inspect/page/*.html, *.js, *.css; none
# yet in a tree without the page) and, when utils/setup.sh has installed
# them, the npm files the server's table names (only those, not node_modules).
set(RIGC_PAGE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/inspect/page)
file(GLOB RIGC_PAGE_FILES CONFIGURE_DEPENDS ${RIGC_PAGE_DIR}/*.html ${RIGC_PAGE_DIR}/*.js
     ${RIGC_PAGE_DIR}/*.css)
set(RIGC_INSPECTOR_DIR ${CMAKE_INSTALL_DATADIR}/rigc/inspector)
install(FILES ${RIGC_PAGE_FILES} DESTINATION ${RIGC_INSPECTOR_DIR})
install(FILES ${RIGC_PAGE_DIR}/node_modules/three/build/three.module.js
              ${RIGC_PAGE_DIR}/node_modules/three/build/three.core.js
        DESTINATION ${RIGC_INSPECTOR_DIR}/node_modules/three/build OPTIONAL)
install(FILES ${RIGC_PAGE_DIR}/node_modules/@viz-js/viz/dist/viz.js
        DESTINATION ${RIGC_INSPECTOR_DIR}/node_modules/@viz-js/viz/dist OPTIONAL)
