# libFuzzer targets, one executable per input format, and one for the whole command path
# (see docs/reliability.md).
#
# Configure a separate build dir with clang:
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
#         -DRIGC_BUILD_FUZZERS=ON -DRIGC_BUILD_TESTS=OFF -DRIGC_BUILD_BENCH=OFF
# utils/fuzz.sh does that and runs each target for N seconds.
#
# The libraries are built before this directory is added, so their coverage
# and sanitizer flags are attached here, per target: every rigc library gets
# -fsanitize=fuzzer-no-link (edge coverage for libFuzzer) plus ASan + UBSan,
# and every executable that links them (rigc, rigc-inspect, these targets) links
# the sanitizer runtimes. UBSan does not recover: a finding aborts, so
# libFuzzer records it as a crash.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RIGC_BUILD_FUZZERS needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()

if(RIGC_BUILD_TESTS OR RIGC_BUILD_BENCH)
  # Their executables would link the instrumented libraries without the sanitizer runtimes.
  message(FATAL_ERROR "configure the fuzz build with -DRIGC_BUILD_TESTS=OFF -DRIGC_BUILD_BENCH=OFF")
endif()

set(RIGC_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
# utils/fuzz_coverage.sh: the same targets with clang's source-based coverage,
# to replay the corpora and report the lines they reach.
option(RIGC_FUZZ_COVERAGE "Instrument the fuzz targets for llvm-cov" OFF)
if(RIGC_FUZZ_COVERAGE)
  list(APPEND RIGC_FUZZ_SANITIZERS -fprofile-instr-generate -fcoverage-mapping)
endif()
foreach(lib rigc_support rigc_ir rigc_frontend rigc_passes rigc_backend rigc_runtime rigc_tools
        rigc_inspect)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${RIGC_FUZZ_SANITIZERS})
endforeach()
foreach(exe rigc rigc-inspect)
  target_link_options(${exe} PRIVATE -fsanitize=address,undefined
                      $<$<BOOL:${RIGC_FUZZ_COVERAGE}>:-fprofile-instr-generate>)
endforeach()

# rigc_add_fuzzer(<name> <libraries...>): fuzz/<name>.cpp -> executable <name>.
function(rigc_add_fuzzer name)
  add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${RIGC_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                      $<$<BOOL:${RIGC_FUZZ_COVERAGE}>:-fprofile-instr-generate>)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

rigc_add_fuzzer(fuzz_expr rigc_frontend)
rigc_add_fuzzer(fuzz_xml rigc_frontend)
rigc_add_fuzzer(fuzz_ir rigc_ir)
rigc_add_fuzzer(fuzz_maya rigc_frontend)
rigc_add_fuzzer(fuzz_rigb rigc_runtime)
rigc_add_fuzzer(fuzz_differential rigc_frontend rigc_passes rigc_backend rigc_runtime)
rigc_add_fuzzer(fuzz_rig_json rigc_frontend)
# The whole command path: reader, compile, .rigb write and load, every engine, JSON, disasm,
# pose (fuzz/fuzz_commands.cpp), through the commands' own library.
rigc_add_fuzzer(fuzz_commands rigc_tools)
