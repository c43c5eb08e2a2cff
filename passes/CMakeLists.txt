file(GLOB RIGC_PASSES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rigc_passes STATIC ${RIGC_PASSES_SOURCES})
target_link_libraries(rigc_passes PUBLIC rigc_ir)
