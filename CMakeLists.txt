cmake_minimum_required(VERSION 3.20)
project(rigc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(RIGC_BUILD_TESTS "Build the GoogleTest units and the lit suite" ON)
option(RIGC_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(RIGC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIGC_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# The runtime's numeric contract is one rounding per operation: never let the
# compiler contract a*b+c into an FMA behind our back.
add_compile_options(-ffp-contract=off)
if(RIGC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyxml2 REQUIRED)

# Every target includes from the project root: "ir/IR.h", "frontend/Parser.h".
include_directories(${PROJECT_SOURCE_DIR})

add_subdirectory(runtime)
add_subdirectory(support)
add_subdirectory(ir)
add_subdirectory(frontend)
add_subdirectory(passes)
add_subdirectory(backend)
add_subdirectory(tools)

if(RIGC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(RIGC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RIGC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- Install and package -------------------------------------------------
# `cmake --install` puts into any prefix: bin/rigc, the runtime library and
# its headers, the docs and examples, and a CMake package so a game's build
# says find_package(rigc) and gets rigc::runtime, rigc::rigc and
# rigc_add_rig() (cmake/RigcRig.cmake). test/install/ checks all of it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(RIGC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rigc)
# The .rigb format version the runtime reads, from its one definition.
file(STRINGS runtime/include/rigc/Format.h RIGC_FORMAT_VERSION_LINE REGEX "kVersion = [0-9]+;")
string(REGEX REPLACE ".*kVersion = ([0-9]+);.*" "\\1" RIGC_BYTECODE_FORMAT_VERSION
       "${RIGC_FORMAT_VERSION_LINE}")
install(EXPORT rigcTargets NAMESPACE rigc:: DESTINATION ${RIGC_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/rigcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/rigcConfig.cmake
  INSTALL_DESTINATION ${RIGC_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/rigcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/rigcConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/rigcConfigVersion.cmake
              cmake/RigcRig.cmake
        DESTINATION ${RIGC_INSTALL_CMAKEDIR})
# The same layout as the checkout, so the pages' relative links hold.
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
# `cpack -G DEB` (or TGZ) in the build tree: the same files as one package.
set(CPACK_PACKAGE_NAME rigc)
set(CPACK_PACKAGE_VENDOR "rigc")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Compiler and runtime for Maya rig expressions in game engines")
set(CPACK_PACKAGE_CONTACT "rigc maintainers")
set(CPACK_GENERATOR TGZ)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
# rigc_add_rig() is also defined in this build tree (it runs the rigc target built
# here), for rigs compiled as part of rigc's own build; test/install/ checks the
# installed package's copy.
include(cmake/RigcRig.cmake)
