# Planner x scenario x seed sweeps: config, runner (threads, shards, MPI), tables and plots, OMPL log.
file(GLOB BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_benchmark STATIC ${BENCHMARK_SOURCES})
add_library(swarmform::benchmark ALIAS swarmform_benchmark)
target_include_directories(swarmform_benchmark PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_benchmark PUBLIC swarmform_report swarmform_sim Threads::Threads
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
if(SWARMFORM_WITH_MPI)
  # Only sweep_mpi.cpp includes mpi.h; everything else sees the SweepTransport interface.
  target_link_libraries(swarmform_benchmark PRIVATE MPI::MPI_CXX)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi.cpp PROPERTIES COMPILE_DEFINITIONS "SWARMFORM_WITH_MPI=1;OMPI_SKIP_MPICXX=1")
endif()
