file(GLOB RIGC_IR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rigc_ir STATIC ${RIGC_IR_SOURCES})
target_link_libraries(rigc_ir PUBLIC rigc_support rigc_runtime)
