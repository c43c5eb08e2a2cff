find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary per area: test/unit/<area>/*.cpp -> rigc-<area>-tests.
# Areas link everything (the tests are small); ctest runs each binary once.
file(GLOB RIGC_TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/unit
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(area ${RIGC_TEST_AREAS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area})
    file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${area}/*.cpp)
    if(area_sources)
      add_executable(rigc-${area}-tests ${area_sources})
      target_link_libraries(rigc-${area}-tests PRIVATE rigc_tools rigc_frontend rigc_passes
                            rigc_backend rigc_runtime nlohmann_json::nlohmann_json GTest::gtest_main)
      target_compile_definitions(rigc-${area}-tests PRIVATE
        RIGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RIGC_BINARY_DIR="${PROJECT_BINARY_DIR}")
      add_test(NAME unit-${area} COMMAND rigc-${area}-tests)
    endif()
  endif()
endforeach()

# The lit + FileCheck suite.
find_program(LIT_COMMAND NAMES lit lit.py lit-14 PATHS /usr/lib/llvm-14/build/utils/lit NO_DEFAULT_PATH)
if(NOT LIT_COMMAND)
  find_program(LIT_COMMAND NAMES lit lit.py lit-14)
endif()
find_program(FILECHECK_COMMAND FileCheck PATHS /usr/lib/llvm-14/bin REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(NOT LIT_COMMAND)
  message(FATAL_ERROR "lit not found: run utils/setup.sh (package llvm-14-tools)")
endif()
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py @ONLY)
add_test(NAME lit
  COMMAND ${Python3_EXECUTABLE} ${LIT_COMMAND} -sv ${CMAKE_CURRENT_BINARY_DIR})
