# RigcRig.cmake: rigc_add_rig(), compiling rigs as part of a game's build.
#
#   rigc_add_rig(TARGET name
#                SOURCES a.ma b.xml ...          # any input rigc compile reads
#                [OPTIONS -O2 --strict-fp ...]   # passed to rigc compile as given
#                [OUTPUT name.rigb]              # default ${CMAKE_CURRENT_BINARY_DIR}/name.rigb
#                [CPP name.h]                    # also write the rig as C++ (--emit=cpp)
#                [EXCLUDE_FROM_ALL])
#
# Adds a custom target `name` that builds the .rigb (and the header, when CPP
# is given). Each output is one add_custom_command that runs
# `rigc compile ... --depfile OUTPUT.d`: rigc lists every file it read in that
# depfile after a successful compile, and Ninja and Makefile builds rebuild
# the output when any of them changes, and only that rig's outputs. The
# sources are listed as DEPENDS too, so generators without depfile support
# are still correct, and so is the rigc executable, so a new compiler
# recompiles every rig. Relative SOURCES are relative to the current source
# directory, relative OUTPUT / CPP to the current binary directory.
#
# The target's properties RIGC_BYTECODE and RIGC_CPP hold the absolute paths
# of what it writes; a target that includes the header adds the directory of
# RIGC_CPP to its include path and add_dependencies() on the rig target.
#
# The compiler it runs is, in order: RIGC_EXECUTABLE if set, the rigc::rigc
# target (an installed package or this build tree).
include_guard(GLOBAL)

function(rigc_add_rig)
  cmake_parse_arguments(PARSE_ARGV 0 RIG "EXCLUDE_FROM_ALL" "TARGET;OUTPUT;CPP" "SOURCES;OPTIONS")
  if(RIG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rigc_add_rig: unknown arguments: ${RIG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT RIG_TARGET)
    message(FATAL_ERROR "rigc_add_rig: TARGET name is required")
  endif()
  if(NOT RIG_SOURCES)
    message(FATAL_ERROR "rigc_add_rig(${RIG_TARGET}): SOURCES is required")
  endif()

  if(RIGC_EXECUTABLE)
    set(rigc_command "${RIGC_EXECUTABLE}")
    set(rigc_dependency "${RIGC_EXECUTABLE}")
  elseif(TARGET rigc::rigc)
    # The target's name as COMMAND: CMake runs its file and, inside the rigc
    # build tree, builds it first.
    set(rigc_command rigc::rigc)
    set(rigc_dependency "$<TARGET_FILE:rigc::rigc>")
  else()
    message(FATAL_ERROR "rigc_add_rig(${RIG_TARGET}): no rigc: find_package(rigc) or set RIGC_EXECUTABLE")
  endif()

  set(sources "")
  foreach(source IN LISTS RIG_SOURCES)
    get_filename_component(absolute "${source}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND sources "${absolute}")
  endforeach()

  if(NOT RIG_OUTPUT)
    set(RIG_OUTPUT "${RIG_TARGET}.rigb")
  endif()
  get_filename_component(bytecode "${RIG_OUTPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  set(outputs "")

  # Depfiles work with Ninja and the Makefile generators (CMake >= 3.20), and
  # with Xcode and Visual Studio from 3.21.
  set(use_depfile TRUE)
  if(CMAKE_VERSION VERSION_LESS 3.21 AND NOT CMAKE_GENERATOR MATCHES "Ninja|Makefiles")
    set(use_depfile FALSE)
  endif()

  # One custom command per output: rigc_emit(<file> <extra rigc arguments>...)
  macro(rigc_emit file)
    get_filename_component(directory "${file}" DIRECTORY)
    get_filename_component(shown "${file}" NAME)
    set(depfile_arguments "")
    set(depfile_option "")
    if(use_depfile)
      set(depfile_arguments --depfile "${file}.d")
      set(depfile_option DEPFILE "${file}.d")
    endif()
    add_custom_command(OUTPUT "${file}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${directory}"
      COMMAND ${rigc_command} compile ${sources} ${RIG_OPTIONS} ${ARGN} -o "${file}" ${depfile_arguments}
      DEPENDS ${sources} ${rigc_dependency}
      ${depfile_option}
      COMMENT "rigc: compiling rig ${RIG_TARGET} -> ${shown}"
      VERBATIM COMMAND_EXPAND_LISTS)
    list(APPEND outputs "${file}")
  endmacro()

  rigc_emit("${bytecode}")
  set(header "")
  if(RIG_CPP)
    get_filename_component(header "${RIG_CPP}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    rigc_emit("${header}" --emit=cpp)
  endif()

  set(all ALL)
  if(RIG_EXCLUDE_FROM_ALL)
    set(all "")
  endif()
  add_custom_target(${RIG_TARGET} ${all} DEPENDS ${outputs} SOURCES ${sources})
  set_target_properties(${RIG_TARGET} PROPERTIES RIGC_BYTECODE "${bytecode}" RIGC_CPP "${header}")
endfunction()
