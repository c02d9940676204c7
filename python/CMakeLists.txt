# The Python API: the extension module swarmform._core (pybind11) over the libraries below, and the
# pure-Python package around it, laid out in the build tree as an importable package
# (build/python/swarmform/), which `pip install` copies (setup.py).
file(GLOB SWARMFORM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
pybind11_add_module(swarmform_python MODULE ${SWARMFORM_PY_SOURCES})
target_include_directories(swarmform_python PRIVATE ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_python PRIVATE swarmform_benchmark swarmform_report swarmform_sim swarmform_planners
                      ${SWARMFORM_PLANNER_LIBS} swarmform_formation swarmform_collision swarmform_core
                      nlohmann_json::nlohmann_json yaml-cpp PkgConfig::CAIRO Threads::Threads)
set(SWARMFORM_PY_PACKAGE ${CMAKE_BINARY_DIR}/python/swarmform)
set_target_properties(swarmform_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${SWARMFORM_PY_PACKAGE})

# The package's Python files and stubs beside the module, refreshed on every build.
file(GLOB SWARMFORM_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmform/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/swarmform/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/swarmform/py.typed)
add_custom_target(swarmform_python_files
                  COMMAND ${CMAKE_COMMAND} -E make_directory ${SWARMFORM_PY_PACKAGE}
                  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${SWARMFORM_PY_FILES} ${SWARMFORM_PY_PACKAGE}
                  DEPENDS ${SWARMFORM_PY_FILES}
                  COMMENT "swarmform Python package files")
add_dependencies(swarmform_python swarmform_python_files)
set(SWARMFORM_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
