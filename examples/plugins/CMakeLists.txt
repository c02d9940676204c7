# The example plugins, one per kind, built out of tree against an installed swarmform:
#   cmake -S examples/plugins -B /tmp/plugins -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build /tmp/plugins
cmake_minimum_required(VERSION 3.22)
project(swarmform_example_plugins LANGUAGES CXX)
find_package(swarmform REQUIRED)

swarmform_add_plugin(arc_wall_geometry arc_wall_geometry.cpp)
swarmform_add_plugin(pursuit_controller pursuit_controller.cpp)
swarmform_add_plugin(spread_metric spread_metric.cpp)
swarmform_add_plugin(regular_polygon_shape regular_polygon_shape.cpp)
