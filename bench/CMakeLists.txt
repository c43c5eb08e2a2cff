# Google Benchmark suite (bench/README in docs/performance.md). The workloads are generated at
# build time: the synthetic character (utils/make_synthetic_rig.py, the seed's statistics) is
# compiled by the rigc just built, to bytecode for the VMs and to C++ compiled into the
# benchmark as the native-code reference.
# libbenchmark-dev is one of the required packages (utils/setup.sh); a build
# without it says -DRIGC_BUILD_BENCH=OFF.
find_package(benchmark REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(RIGC_BENCH_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(synthetic_xml ${RIGC_BENCH_GEN}/synthetic134.xml)
set(synthetic_rigb ${RIGC_BENCH_GEN}/synthetic134.rigb)
set(synthetic255_xml ${RIGC_BENCH_GEN}/synthetic255.xml)
set(synthetic255_rigb ${RIGC_BENCH_GEN}/synthetic255.rigb)
set(seed_xml ${PROJECT_SOURCE_DIR}/examples/seed-rig.xml)
set(seed_rigb ${RIGC_BENCH_GEN}/seedrig.rigb)
foreach(n 134 255)
  add_custom_command(
    OUTPUT ${RIGC_BENCH_GEN}/synthetic${n}.xml
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RIGC_BENCH_GEN}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
            --expressions ${n} --seed 1 > ${RIGC_BENCH_GEN}/synthetic${n}.xml
    DEPENDS ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
    COMMENT "Generating the synthetic ${n}-expression character")
endforeach()
# Each rig: -O2 bytecode for the VMs, C++ (its own namespace) for the reference.
set(workload_outputs)
foreach(w "synthetic134;rig" "synthetic255;s255" "seedrig;seedrig")
  list(GET w 0 stem)
  list(GET w 1 ns)
  if(stem STREQUAL "seedrig")
    set(xml ${seed_xml})
  else()
    set(xml ${RIGC_BENCH_GEN}/${stem}.xml)
  endif()
  add_custom_command(
    OUTPUT ${RIGC_BENCH_GEN}/${stem}.rigb ${RIGC_BENCH_GEN}/${stem}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RIGC_BENCH_GEN}
    COMMAND rigc compile ${xml} -O2 -o ${RIGC_BENCH_GEN}/${stem}.rigb
    COMMAND rigc compile ${xml} -O2 --emit=cpp --cpp-namespace ${ns} -o ${RIGC_BENCH_GEN}/${stem}.h
    DEPENDS rigc ${xml}
    COMMENT "Compiling ${stem} to bytecode and C++")
  list(APPEND workload_outputs ${RIGC_BENCH_GEN}/${stem}.rigb ${RIGC_BENCH_GEN}/${stem}.h)
endforeach()
set(synthetic_cpp ${RIGC_BENCH_GEN}/synthetic134.h)
add_custom_target(rigc-bench-workloads DEPENDS ${workload_outputs})

add_executable(rigc-bench RigBench.cpp)
target_include_directories(rigc-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(rigc-bench rigc-bench-workloads)
target_include_directories(rigc-bench PRIVATE ${RIGC_BENCH_GEN})
target_compile_definitions(rigc-bench PRIVATE
  RIGC_SYNTHETIC_XML="${synthetic_xml}" RIGC_SYNTHETIC_RIGB="${synthetic_rigb}"
  RIGC_SYNTHETIC255_XML="${synthetic255_xml}" RIGC_SYNTHETIC255_RIGB="${synthetic255_rigb}"
  RIGC_SEED_XML="${seed_xml}" RIGC_SEED_RIGB="${seed_rigb}")
target_link_libraries(rigc-bench PRIVATE rigc_frontend rigc_passes rigc_backend rigc_runtime
                      benchmark::benchmark)

# The peer engines (muparser, LuaJIT, Lua 5.4: optional, found when installed) and the whole-job,
# compile-time and size benchmarks add their sources to rigc-bench from their own files.
include(${CMAKE_CURRENT_SOURCE_DIR}/peers.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/jobs.cmake OPTIONAL)
