# Google Benchmark suite (bench/README in docs/performance.md). The workloads are generated at
# build time: the synthetic character (utils/make_synthetic_rig.py, the seed's statistics) is
# compiled by the rigc just built, to bytecode for the VMs and to C++ compiled into the
# benchmark as the native-code reference.
find_package(benchmark QUIET)
find_package(Python3 QUIET COMPONENTS Interpreter)
if(NOT benchmark_FOUND OR NOT Python3_FOUND)
  message(STATUS "rigc: Google Benchmark or Python not found; bench/ is skipped")
  return()
endif()

set(RIGC_BENCH_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(synthetic_xml ${RIGC_BENCH_GEN}/synthetic134.xml)
set(synthetic_rigb ${RIGC_BENCH_GEN}/synthetic134.rigb)
set(synthetic_cpp ${RIGC_BENCH_GEN}/synthetic134.h)
add_custom_command(
  OUTPUT ${synthetic_xml}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RIGC_BENCH_GEN}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
          --expressions 134 --seed 1 > ${synthetic_xml}
  DEPENDS ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
  COMMENT "Generating the synthetic 134-expression character")
add_custom_command(
  OUTPUT ${synthetic_rigb} ${synthetic_cpp}
  COMMAND rigc compile ${synthetic_xml} -o ${synthetic_rigb}
  COMMAND rigc compile ${synthetic_xml} --emit=cpp -o ${synthetic_cpp}
  DEPENDS rigc ${synthetic_xml}
  COMMENT "Compiling the synthetic character to bytecode and C++")
add_custom_target(rigc-bench-workloads DEPENDS ${synthetic_rigb} ${synthetic_cpp})

file(GLOB RIGC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rigc-bench ${RIGC_BENCH_SOURCES})
add_dependencies(rigc-bench rigc-bench-workloads)
target_include_directories(rigc-bench PRIVATE ${RIGC_BENCH_GEN})
target_compile_definitions(rigc-bench PRIVATE
  RIGC_SYNTHETIC_XML="${synthetic_xml}" RIGC_SYNTHETIC_RIGB="${synthetic_rigb}")
target_link_libraries(rigc-bench PRIVATE rigc_frontend rigc_passes rigc_backend rigc_runtime
                      benchmark::benchmark)
