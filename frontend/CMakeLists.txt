file(GLOB RIGC_FRONTEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rigc_frontend STATIC ${RIGC_FRONTEND_SOURCES})
target_link_libraries(rigc_frontend PUBLIC rigc_ir PRIVATE tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
