# Example run-time plugin(s); see examples/README or the README section "Planner plugins".
file(GLOB EXAMPLE_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_plugin.cpp)
foreach(src ${EXAMPLE_PLUGIN_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_library(${name} MODULE ${src})
  target_include_directories(${name} PRIVATE ${SWARMFORM_INCLUDE_ROOT})
  set_target_properties(${name} PROPERTIES PREFIX "lib")
endforeach()
