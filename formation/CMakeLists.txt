# Shape discrete layers, negotiation (consensus) and the motion laws. Consumes a path; knows no planner.
file(GLOB FORMATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_formation STATIC ${FORMATION_SOURCES})
add_library(swarmform::formation ALIAS swarmform_formation)
target_include_directories(swarmform_formation PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_formation PUBLIC swarmform_collision PRIVATE yaml-cpp)
target_compile_options(swarmform_formation PRIVATE -fno-math-errno)  # lets sqrt vectorise in the hot loops
