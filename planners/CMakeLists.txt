# Planner interface, registry, grid A*, straight baseline, and (in ompl/) the OMPL adapters.
# OMPL is included only by planners/ompl/*.cpp.
file(GLOB PLANNERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB PLANNERS_OMPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ompl/*.cpp)
add_library(swarmform_planners STATIC ${PLANNERS_SOURCES} ${PLANNERS_OMPL_SOURCES})
add_library(swarmform::planners ALIAS swarmform_planners)
target_include_directories(swarmform_planners PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_planners PUBLIC swarmform_collision ${CMAKE_DL_LIBS}
                      PRIVATE yaml-cpp)
if(PLANNERS_OMPL_SOURCES)
  # Debian's omplConfig.cmake lists /usr/include itself; as -I it breaks libstdc++'s #include_next <math.h>.
  set(SWARMFORM_OMPL_INCLUDE_DIRS ${OMPL_INCLUDE_DIRS})
  list(REMOVE_ITEM SWARMFORM_OMPL_INCLUDE_DIRS /usr/include /usr/local/include)
  set_source_files_properties(${PLANNERS_OMPL_SOURCES} PROPERTIES INCLUDE_DIRECTORIES "${SWARMFORM_OMPL_INCLUDE_DIRS}")
  target_link_libraries(swarmform_planners PRIVATE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
endif()
