# A run's outputs: CSV/JSON writers, plot primitives (Cairo), the paper's figures.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_report STATIC ${REPORT_SOURCES})
add_library(swarmform::report ALIAS swarmform_report)
target_include_directories(swarmform_report PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_report PUBLIC swarmform_sim PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
