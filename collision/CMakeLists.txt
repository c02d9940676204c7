# Obstacle geometry and queries. FCL is a private dependency: no public header includes it.
file(GLOB COLLISION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_collision STATIC ${COLLISION_SOURCES})
add_library(swarmform::collision ALIAS swarmform_collision)
target_include_directories(swarmform_collision PUBLIC ${SWARMFORM_INCLUDE_ROOT})
find_package(assimp REQUIRED)   # triangle meshes (STL, OBJ, PLY): collision/geometry_mesh.cpp
find_package(octomap REQUIRED)  # OctoMap trees: collision/geometry_octomap.cpp
target_link_libraries(swarmform_collision PUBLIC swarmform_core
                      PRIVATE fcl Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json assimp::assimp ${OCTOMAP_LIBRARIES})
target_include_directories(swarmform_collision SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
