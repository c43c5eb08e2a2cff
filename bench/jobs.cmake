# The whole-job, compile-time and allocation benchmarks (included by bench/CMakeLists.txt after
# rigc-bench exists). Their workloads are generated at build time with the rigc just built:
#   * the synthetic 147-joint character (utils/make_synthetic_character.py: 68 animated joints,
#     79 helpers, 134 expressions) compiled to the .rigc an engine loads, by `rigc pose
#     --write-character`, for bench/JobBench.cpp;
#   * the same rig at 134, 1340 and 13400 expressions (utils/make_synthetic_rig.py) for the
#     in-process compile-time growth of bench/CompileBench.cpp;
#   * examples/world/world.ma (an arm whose helpers are driven by constraints and matrix nodes)
#     built by `rigc character`, and the same scene's skeleton alone (bench/joints_only_scene.py:
#     its joints, no other node; the arm's four joints animated, the helpers at their bind pose),
#     so the job's cost is timed with and without the world-space nodes;
#   * a 45-character "game" (45 seeds, one joint-name prefix each so their plugs never collide,
#     6030 expressions) that BM_CompileGame_Process compiles by running the rigc executable.
set(job_dir ${RIGC_BENCH_GEN}/job)
set(character_json ${job_dir}/synthetic147.json)
set(character_xml ${job_dir}/synthetic147.xml)
set(character_rigc ${job_dir}/synthetic147.rigc)
add_custom_command(
  OUTPUT ${character_json} ${character_xml}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/utils/make_synthetic_character.py
          --out-dir ${job_dir} --name synthetic147 --seed 1
  DEPENDS ${PROJECT_SOURCE_DIR}/utils/make_synthetic_character.py
          ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
  COMMENT "Generating the synthetic 147-joint character")
add_custom_command(
  OUTPUT ${character_rigc}
  COMMAND rigc pose ${character_json} --write-character ${character_rigc}
  DEPENDS rigc ${character_json} ${character_xml}
  COMMENT "Compiling the synthetic character to a .rigc")

set(world_scene ${PROJECT_SOURCE_DIR}/examples/world/world.ma)
set(world_rigc ${job_dir}/world.rigc)
set(world_joints_scene ${job_dir}/world-joints.ma)
set(world_joints_rigc ${job_dir}/world-joints.rigc)
add_custom_command(
  OUTPUT ${world_rigc}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${job_dir}
  COMMAND rigc character ${world_scene} -o ${world_rigc}
  DEPENDS rigc ${world_scene}
  COMMENT "Building the world-space character examples/world/world.ma")
add_custom_command(
  OUTPUT ${world_joints_rigc}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${job_dir}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/joints_only_scene.py ${world_scene}
          > ${world_joints_scene}
  COMMAND rigc character ${world_joints_scene} --allow-empty --animated root,shoulder,elbow,wrist
          -o ${world_joints_rigc}
  DEPENDS rigc ${world_scene} ${CMAKE_CURRENT_SOURCE_DIR}/joints_only_scene.py
  COMMENT "Building the world scene's skeleton alone")

# What `rigc compile -O<level>` writes for the character's rig: BM_Compile's in-process
# compile must give these bytes exactly.
set(character_rigbs)
foreach(level 0 1 2)
  set(rigb ${job_dir}/synthetic147-O${level}.rigb)
  add_custom_command(
    OUTPUT ${rigb}
    COMMAND rigc compile ${character_xml} -O${level} -o ${rigb}
    DEPENDS rigc ${character_xml}
    COMMENT "Compiling the synthetic character at -O${level}")
  list(APPEND character_rigbs ${rigb})
endforeach()

set(growth_files)
foreach(n 134 1340 13400)
  set(xml ${job_dir}/growth${n}.xml)
  add_custom_command(
    OUTPUT ${xml}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${job_dir}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
            --expressions ${n} --seed 1 > ${xml}
    DEPENDS ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
    COMMENT "Generating the ${n}-expression rig")
  list(APPEND growth_files ${xml})
endforeach()

set(game_dir ${job_dir}/game)
set(game_files)
# Prefixes c01_ .. c45_. The 45 rigs share one plug table, 16382 plugs, and a .rigb identifies
# plugs by a 32-bit FNV-1a hash, so a chance collision (about 3% likely at this size) makes rigc
# refuse the merged rig: the unpadded c1_ .. c45_ collide ('c14_LeftHand_DYN.translateY' and
# 'c2_RightThumb2.rotateY'), these do not.
foreach(k RANGE 1 45)
  if(k LESS 10)
    set(prefix c0${k}_)
  else()
    set(prefix c${k}_)
  endif()
  set(xml ${game_dir}/character${k}.xml)
  add_custom_command(
    OUTPUT ${xml}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${game_dir}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
            --expressions 134 --seed ${k} --helpers 79 --prefix ${prefix} > ${xml}
    DEPENDS ${PROJECT_SOURCE_DIR}/utils/make_synthetic_rig.py
    COMMENT "Generating game character ${k}")
  list(APPEND game_files ${xml})
endforeach()
# The argument list of the one `rigc compile` the process benchmark runs, one path per line.
set(game_list ${game_dir}/files.txt)
string(REPLACE ";" "\n" game_lines "${game_files}")
file(GENERATE OUTPUT ${game_list} CONTENT "${game_lines}\n")

add_custom_target(rigc-bench-job-workloads
  DEPENDS ${character_rigc} ${character_xml} ${character_rigbs} ${growth_files} ${game_files}
          ${world_rigc} ${world_joints_rigc})
add_dependencies(rigc-bench rigc-bench-job-workloads rigc)

target_sources(rigc-bench PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/JobBench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/CompileBench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/GrowthBench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/AllocCounter.cpp)
target_compile_definitions(rigc-bench PRIVATE
  RIGC_JOB_CHARACTER_RIGC="${character_rigc}"
  RIGC_JOB_CHARACTER_XML="${character_xml}"
  RIGC_JOB_WORLD_RIGC="${world_rigc}"
  RIGC_JOB_WORLD_JOINTS_RIGC="${world_joints_rigc}"
  RIGC_JOB_GROWTH_DIR="${job_dir}"
  RIGC_JOB_CHARACTER_RIGB_PREFIX="${job_dir}/synthetic147-O"
  RIGC_JOB_GAME_LIST="${game_list}"
  RIGC_JOB_GAME_OUTPUT="${game_dir}/game.rigb"
  RIGC_EXECUTABLE="$<TARGET_FILE:rigc>")
