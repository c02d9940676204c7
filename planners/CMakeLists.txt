# Planner interface, registry, grid A*, straight baseline, MovingAI problems, plugin loading.
# The OMPL adapters are their own target (ompl/), added by the top-level CMakeLists when OMPL is on.
file(GLOB PLANNERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_planners STATIC ${PLANNERS_SOURCES})
add_library(swarmform::planners ALIAS swarmform_planners)
target_include_directories(swarmform_planners PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_planners PUBLIC swarmform_collision ${CMAKE_DL_LIBS}
                      PRIVATE yaml-cpp)
