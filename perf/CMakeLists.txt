# Google Benchmark targets: performance targets live here, never in timed unit tests.
file(GLOB PERF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(NOT SWARMFORM_WITH_OMPL)
  list(FILTER PERF_SOURCES EXCLUDE REGEX "ompl_bench\\.cpp$")
endif()
foreach(src ${PERF_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE swarmform_benchmark swarmform_report swarmform_sim swarmform_planners swarmform_formation swarmform_collision
                        ${SWARMFORM_PLANNER_STARTUP} benchmark::benchmark Threads::Threads)
  # The bundled scenarios are found from the source tree (not __FILE__, which a compiler cache may
  # rewrite to a relative path).
  target_compile_definitions(${name} PRIVATE SWARMFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
