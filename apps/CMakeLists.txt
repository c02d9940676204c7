# The swarmform command-line tool: one file per subcommand; loads plugins and planner libraries.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(swarmform ${APP_SOURCES})
target_link_libraries(swarmform PRIVATE swarmform_benchmark swarmform_report swarmform_sim swarmform_planners
                      ${SWARMFORM_PLANNER_LIBS} swarmform_formation swarmform_collision swarmform_core
                      CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp PkgConfig::CAIRO Threads::Threads)
# Plugins resolve swarmform's registry symbols from the executable.
set_target_properties(swarmform PROPERTIES ENABLE_EXPORTS ON)
