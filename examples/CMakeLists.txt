# Example run-time plugin(s); see docs/plugins.md. A plugin is a MODULE library that does not link the
# swarmform libraries: it resolves PlannerRegistry::add and friends from the host executable
# (swarmform and the test binaries are linked with ENABLE_EXPORTS).
file(GLOB EXAMPLE_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_plugin.cpp)
foreach(src ${EXAMPLE_PLUGIN_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_library(${name} MODULE ${src})
  target_include_directories(${name} PRIVATE ${SWARMFORM_INCLUDE_ROOT})
  set_target_properties(${name} PROPERTIES PREFIX "lib")
endforeach()

# Broken plugins for the loader's error tests (test/planners/plugin_load_test.cpp); not installed.
if(SWARMFORM_BUILD_TESTS)
  file(GLOB TEST_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_plugins/*_plugin.cpp)
  set_property(GLOBAL APPEND PROPERTY SWARMFORM_TEST_PLUGINS example_plugin)
  foreach(src ${TEST_PLUGIN_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_library(${name} MODULE ${src})
    target_include_directories(${name} PRIVATE ${SWARMFORM_INCLUDE_ROOT})
    set_target_properties(${name} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins)
    set_property(GLOBAL APPEND PROPERTY SWARMFORM_TEST_PLUGINS ${name})
  endforeach()
endif()
