# OMPL 1.5.2 adapters: the only target that includes OMPL. Built when SWARMFORM_WITH_OMPL is ON.
file(GLOB PLANNERS_OMPL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_planners_ompl STATIC ${PLANNERS_OMPL_SOURCES})
add_library(swarmform::planners_ompl ALIAS swarmform_planners_ompl)
target_include_directories(swarmform_planners_ompl PUBLIC ${SWARMFORM_INCLUDE_ROOT})
# Debian's omplConfig.cmake lists /usr/include itself; as -I it breaks libstdc++'s #include_next <math.h>.
set(SWARMFORM_OMPL_INCLUDE_DIRS ${OMPL_INCLUDE_DIRS})
list(REMOVE_ITEM SWARMFORM_OMPL_INCLUDE_DIRS /usr/include /usr/local/include)
# As system headers, so the build shows only the project's own warnings.
target_include_directories(swarmform_planners_ompl SYSTEM PRIVATE ${SWARMFORM_OMPL_INCLUDE_DIRS})
target_link_libraries(swarmform_planners_ompl PUBLIC swarmform_planners
                      PRIVATE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
target_compile_definitions(swarmform_planners_ompl PUBLIC SWARMFORM_WITH_OMPL=1)

# For test, benchmark and fuzz executables: an object that registers the OMPL adapters in the
# process-wide registry before main(), so they see the same planners as the CLI (which registers
# them explicitly). An OBJECT library, so the linker keeps its initializer.
add_library(swarmform_planners_ompl_startup OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/startup/register_at_startup.cpp)
target_link_libraries(swarmform_planners_ompl_startup PUBLIC swarmform_planners_ompl)
