# What every folder uses: Vec2, the input error, number parsing, RNG streams, image decoding.
# Also the thread pool and the YAML reading helpers (core/thread_pool.h, core/yaml_read.h).
# Depends on no other swarmform folder.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(swarmform_core STATIC ${CORE_SOURCES})
add_library(swarmform::core ALIAS swarmform_core)
target_include_directories(swarmform_core PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_core PUBLIC Threads::Threads PRIVATE PNG::PNG yaml-cpp ${CMAKE_DL_LIBS})
