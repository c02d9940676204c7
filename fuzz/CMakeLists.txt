# libFuzzer targets (issue 7): one per parser. Configure the whole tree with clang and
# -DSWARMFORM_FUZZ=ON -DSWARMFORM_SANITIZE=ON -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link
# (scripts/fuzz_smoke.sh does this); each target links -fsanitize=fuzzer. Seed corpora: corpus/<target>/,
# dictionaries: dict/<target>.dict, every finding kept as a regression input: regressions/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SWARMFORM_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
endif()

set(fuzz_targets fuzz_scenario fuzz_bench_config fuzz_image fuzz_movingai fuzz_geojson fuzz_ros_map fuzz_positions_csv
    fuzz_shape_file fuzz_bench_results fuzz_replay_page fuzz_trajectory_csv fuzz_placement_file fuzz_slurm_script
    fuzz_set_override fuzz_mesh fuzz_octomap)
foreach(t ${fuzz_targets})
  add_executable(${t} ${t}.cpp)
  target_include_directories(${t} PRIVATE ${SWARMFORM_INCLUDE_ROOT})
  target_compile_definitions(${t} PRIVATE SWARMFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${t} PRIVATE swarmform_benchmark swarmform_sim swarmform_planners swarmform_formation swarmform_collision ${SWARMFORM_PLANNER_STARTUP}
                        yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
endforeach()
target_link_libraries(fuzz_positions_csv PRIVATE CLI11::CLI11)
add_custom_target(fuzz_all DEPENDS ${fuzz_targets})
