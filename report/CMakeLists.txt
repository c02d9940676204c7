# A run's outputs: CSV/JSON writers, plot primitives (Cairo), the paper's figures, the replay page.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The replay viewer's HTML/CSS/JS (report/replay/) compiled in as string constants.
set(REPLAY_ASSETS ${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.css
                  ${CMAKE_CURRENT_SOURCE_DIR}/replay/viewer.js)
set(REPLAY_ASSETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
add_custom_command(OUTPUT ${REPLAY_ASSETS_CPP}
                   COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/replay -DOUT=${REPLAY_ASSETS_CPP}
                           -P ${CMAKE_CURRENT_SOURCE_DIR}/replay/embed.cmake
                   DEPENDS ${REPLAY_ASSETS} ${CMAKE_CURRENT_SOURCE_DIR}/replay/embed.cmake
                   COMMENT "Embedding the replay viewer")
add_library(swarmform_report STATIC ${REPORT_SOURCES} ${REPLAY_ASSETS_CPP})
add_library(swarmform::report ALIAS swarmform_report)
target_include_directories(swarmform_report PUBLIC ${SWARMFORM_INCLUDE_ROOT})
target_link_libraries(swarmform_report PUBLIC swarmform_sim PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO PNG::PNG)
