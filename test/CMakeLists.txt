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
      if(area STREQUAL "inspect") # the server's pieces (tools/CMakeLists.txt)
        target_link_libraries(rigc-${area}-tests PRIVATE rigc_inspect)
      endif()
      add_test(NAME unit-${area} COMMAND rigc-${area}-tests)
    endif()
  endif()
endforeach()

# The lit + FileCheck suite.
find_program(LIT_COMMAND lit.py PATHS /usr/lib/llvm-14/build/utils/lit NO_DEFAULT_PATH)
find_program(FILECHECK_COMMAND FileCheck PATHS /usr/lib/llvm-14/bin REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
if(NOT LIT_COMMAND)
  message(FATAL_ERROR "lit not found: run utils/setup.sh (package llvm-14-tools)")
endif()
configure_file(lit.site.cfg.py.in ${CMAKE_CURRENT_BINARY_DIR}/lit.site.cfg.py @ONLY)
add_test(NAME lit
  COMMAND ${Python3_EXECUTABLE} ${LIT_COMMAND} -sv ${CMAKE_CURRENT_BINARY_DIR})

# The runtime built the way many engines build all their code, without exceptions or RTTI
# (docs/runtime-api.md, "Exceptions"): a second copy of its sources compiled with
# -fno-exceptions -fno-rtti, which fails to compile if any of them throws, catches or uses
# typeid/dynamic_cast, and the example engine's programs built the same way against it;
# test/runtime/no-exceptions.test runs the first two, test/runtime/live-reload.test rig-live.
get_target_property(rigc_runtime_sources rigc_runtime SOURCES)
add_library(rigc_runtime_noexceptions STATIC ${rigc_runtime_sources})
target_include_directories(rigc_runtime_noexceptions PUBLIC ${PROJECT_SOURCE_DIR}/runtime/include)
target_compile_options(rigc_runtime_noexceptions PUBLIC -fno-exceptions -fno-rtti)
find_package(Threads REQUIRED)
foreach(program engine character live)
  if(program STREQUAL "engine")
    set(program_source ${PROJECT_SOURCE_DIR}/examples/engine/main.cpp)
  else()
    set(program_source ${PROJECT_SOURCE_DIR}/examples/engine/${program}.cpp)
  endif()
  add_executable(rig-${program}-noexceptions ${program_source})
  target_link_libraries(rig-${program}-noexceptions PRIVATE rigc_runtime_noexceptions Threads::Threads)
endforeach()

# Hot reload (rigc/Reload.h): the rigs and characters test/unit/runtime/ReloadThreadTest.cpp
# alternates, compiled by rigc in the build, and that test again with ThreadSanitizer on the
# runtime (cmake/ThreadSanitizerTest.cmake; ctest runs it as tsan-reload).
set(reload_rig_sources ${CMAKE_CURRENT_SOURCE_DIR}/unit/runtime/reload-rigs)
set(reload_rigs)
foreach(rig double triple)
  set(rigb ${CMAKE_CURRENT_BINARY_DIR}/reload-rigs/${rig}.rigb)
  add_custom_command(OUTPUT ${rigb}
    COMMAND rigc compile ${reload_rig_sources}/${rig}.expr -o ${rigb}
    DEPENDS ${reload_rig_sources}/${rig}.expr rigc
    COMMENT "rigc: compiling the reload test rig ${rig}.rigb"
    VERBATIM)
  list(APPEND reload_rigs ${rigb})
endforeach()
foreach(character slow fast)
  set(rigc ${CMAKE_CURRENT_BINARY_DIR}/reload-rigs/character-${character}.rigc)
  set(description ${reload_rig_sources}/character-${character}.json)
  add_custom_command(OUTPUT ${rigc}
    COMMAND rigc pose ${description} --write-character ${rigc}
    DEPENDS ${description} ${reload_rig_sources}/character-${character}.expr rigc
    COMMENT "rigc: compiling the reload test character character-${character}.rigc"
    VERBATIM)
  list(APPEND reload_rigs ${rigc})
endforeach()
add_custom_target(reload_test_rigs DEPENDS ${reload_rigs})
add_dependencies(rigc-runtime-tests reload_test_rigs)
include(${PROJECT_SOURCE_DIR}/cmake/ThreadSanitizerTest.cmake)
rigc_add_tsan_test(NAME tsan-reload
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/unit/runtime/ReloadThreadTest.cpp
  DEPENDS reload_test_rigs)
# The batch pose job's tests, the engine-job-system pattern among them (four
# std::threads on interleaved ranges), under ThreadSanitizer. The compiler
# libraries build the test characters, on the main thread only.
rigc_add_tsan_test(NAME tsan-crowd
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/unit/pose/CharacterBatchTest.cpp
  LIBRARIES rigc_backend rigc_frontend rigc_passes)
