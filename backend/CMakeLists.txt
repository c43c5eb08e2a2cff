file(GLOB RIGC_BACKEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rigc_backend STATIC ${RIGC_BACKEND_SOURCES})
target_link_libraries(rigc_backend PUBLIC rigc_ir rigc_runtime PRIVATE nlohmann_json::nlohmann_json)
