# The peer engines of bench/PeerBench.cpp: muparser, LuaJIT and Lua 5.4, each optional. A peer
# that is not installed is left out with a STATUS line, and rigc-bench builds without its
# benchmark. PeerSource.cpp (the IR -> muparser/Lua translator) is built when any peer is.
#
# LuaJIT and Lua 5.4 export the same lua_* symbols, so only Lua 5.4 is linked: LuaJIT is
# dlopen()ed at run time from the path found here (see PeerBench.cpp), and its headers are not
# put on the include path (they would shadow Lua 5.4's lua.hpp).
find_package(PkgConfig QUIET)
set(rigc_peer_sources)

if(PkgConfig_FOUND)
  pkg_check_modules(RIGC_MUPARSER QUIET IMPORTED_TARGET muparser)
  pkg_check_modules(RIGC_LUAJIT QUIET luajit)
  pkg_check_modules(RIGC_LUA54 QUIET IMPORTED_TARGET lua5.4)
  if(NOT RIGC_LUA54_FOUND)
    pkg_check_modules(RIGC_LUA54 QUIET IMPORTED_TARGET lua-5.4)
  endif()
endif()

if(RIGC_MUPARSER_FOUND)
  message(STATUS "rigc-bench: muparser ${RIGC_MUPARSER_VERSION} found: BM_Synthetic134_Muparser")
  target_compile_definitions(rigc-bench PRIVATE RIGC_HAVE_MUPARSER=1)
  target_link_libraries(rigc-bench PRIVATE PkgConfig::RIGC_MUPARSER)
  set(rigc_peer_sources ON)
else()
  message(STATUS "rigc-bench: muparser not found (libmuparser-dev): no BM_Synthetic134_Muparser")
endif()

if(RIGC_LUAJIT_FOUND)
  # The shared library itself, for dlopen().
  find_library(RIGC_LUAJIT_LIBRARY NAMES ${RIGC_LUAJIT_LIBRARIES}
               HINTS ${RIGC_LUAJIT_LIBRARY_DIRS} NO_CACHE)
endif()
if(RIGC_LUAJIT_FOUND AND RIGC_LUAJIT_LIBRARY)
  message(STATUS "rigc-bench: LuaJIT ${RIGC_LUAJIT_VERSION} found (${RIGC_LUAJIT_LIBRARY}): "
                 "BM_Synthetic134_LuaJIT, BM_Synthetic134_LuaJIT_RaisedTraces")
  target_compile_definitions(rigc-bench PRIVATE RIGC_HAVE_LUAJIT=1
                             RIGC_LUAJIT_LIBRARY="${RIGC_LUAJIT_LIBRARY}")
  target_link_libraries(rigc-bench PRIVATE ${CMAKE_DL_LIBS})
  set(rigc_peer_sources ON)
else()
  message(STATUS "rigc-bench: LuaJIT not found (libluajit-5.1-dev): no BM_Synthetic134_LuaJIT*")
endif()

if(RIGC_LUA54_FOUND)
  message(STATUS "rigc-bench: Lua ${RIGC_LUA54_VERSION} found: BM_Synthetic134_Lua54")
  target_compile_definitions(rigc-bench PRIVATE RIGC_HAVE_LUA54=1)
  target_link_libraries(rigc-bench PRIVATE PkgConfig::RIGC_LUA54)
  set(rigc_peer_sources ON)
else()
  message(STATUS "rigc-bench: Lua 5.4 not found (liblua5.4-dev): no BM_Synthetic134_Lua54")
endif()

if(rigc_peer_sources)
  target_sources(rigc-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/PeerSource.cpp
                 ${CMAKE_CURRENT_SOURCE_DIR}/PeerBench.cpp)
endif()
