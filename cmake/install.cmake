# `cmake --install build --prefix P`: the executable, the libraries, the public headers and a CMake
# package, so a plugin builds out of tree against P (docs/plugins.md):
#   find_package(swarmform REQUIRED)          # CMAKE_PREFIX_PATH=P
#   swarmform_add_plugin(my_plugin my_plugin.cpp)
# The package's swarmform::sdk target gives the headers and C++20 only: a plugin links no swarmform
# library (it would get a private copy of the registries); its calls resolve against the executable.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS swarmform RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS swarmform_core swarmform_collision swarmform_planners ${SWARMFORM_PLANNER_LIBS} swarmform_formation
                swarmform_sim swarmform_report swarmform_benchmark
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}/swarmform)
# Headers keep their folder ("planners/registry.h"); those that need yaml-cpp or nlohmann/json (the
# scenario readers) and the OMPL adapters' stay out: a plugin never needs them.
foreach(folder core collision planners formation sim)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/swarmform/${folder}
          FILES_MATCHING PATTERN "*.h"
          PATTERN "ompl" EXCLUDE PATTERN "*_internal.h" EXCLUDE PATTERN "yaml_*.h" EXCLUDE
          PATTERN "json_errors.h" EXCLUDE)
endforeach()

# The plugin ABI version, read from the one place it is written.
file(STRINGS ${PROJECT_SOURCE_DIR}/sim/plugin.h abi_line REGEX "kPluginAbiVersion = [0-9]+")
string(REGEX REPLACE ".*kPluginAbiVersion = ([0-9]+).*" "\\1" SWARMFORM_PLUGIN_ABI_VERSION "${abi_line}")
set(SWARMFORM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/swarmform)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/swarmformConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/swarmformConfig.cmake INSTALL_DESTINATION ${SWARMFORM_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/swarmformConfigVersion.cmake VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/swarmformConfig.cmake ${PROJECT_BINARY_DIR}/swarmformConfigVersion.cmake
        DESTINATION ${SWARMFORM_CMAKE_DIR})
