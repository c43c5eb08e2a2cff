# The runtime an engine links: C++ standard library only, nothing of the
# compiler. Sources are globbed so each component can add files freely.
# Its include directory is the source tree while building and
# <prefix>/include once installed, so the exported rigc::runtime target works
# from either place; the headers (every rigc/*.h and the X-macro .def files
# they include) are installed with the package.
include(GNUInstallDirs)
file(GLOB RIGC_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rigc_runtime STATIC ${RIGC_RUNTIME_SOURCES})
target_include_directories(rigc_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The headers use C++20 (<span>, constexpr tables): say so to consumers.
target_compile_features(rigc_runtime PUBLIC cxx_std_20)
set_target_properties(rigc_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME rigc_runtime)
add_library(rigc::runtime ALIAS rigc_runtime)

install(TARGETS rigc_runtime EXPORT rigcTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/rigc
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h" PATTERN "*.def")
