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
if(RIGC_BUILD_FUZZERS AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
