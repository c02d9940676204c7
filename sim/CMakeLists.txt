# Scenario -> validated setup, placement, the step loop, spatial index, reference motion, metrics.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_sim STATIC ${SIM_SOURCES})
add_library(swarmform::sim ALIAS swarmform_sim)
target_include_directories(swarmform_sim PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_sim PUBLIC swarmform_formation swarmform_planners swarmform_collision Threads::Threads
                      PRIVATE yaml-cpp)
