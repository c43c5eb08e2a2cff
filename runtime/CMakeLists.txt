# The runtime an engine links: C++ standard library only, nothing of the
# compiler. Sources are globbed so each component can add files freely.
file(GLOB RIGC_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(RIGC_RUNTIME_SOURCES)
  add_library(rigc_runtime STATIC ${RIGC_RUNTIME_SOURCES})
  target_include_directories(rigc_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
else()
  add_library(rigc_runtime INTERFACE)
  target_include_directories(rigc_runtime INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
