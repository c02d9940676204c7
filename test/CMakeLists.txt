# One GoogleTest binary per library folder; tests mirror the source folders.
find_package(GTest REQUIRED)
include(GoogleTest)
set(SWARMFORM_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)
# Each suite links only the library it tests (and what that pulls in), so suites build independently.
# Suites that run planners by id also get the planner libraries (registered before main()).
set(test_libs_core swarmform_core)
set(test_libs_collision swarmform_collision)
set(test_libs_planners swarmform_planners ${SWARMFORM_PLANNER_STARTUP})
set(test_libs_planners_ompl swarmform_planners ${SWARMFORM_PLANNER_STARTUP})
set(test_libs_formation swarmform_formation)
set(test_libs_sim swarmform_sim ${SWARMFORM_PLANNER_STARTUP})
set(test_libs_report swarmform_report ${SWARMFORM_PLANNER_STARTUP})
set(test_libs_benchmark swarmform_benchmark ${SWARMFORM_PLANNER_STARTUP})
set(test_libs_apps swarmform_benchmark ${SWARMFORM_PLANNER_STARTUP})
set(test_suites core collision planners formation sim report benchmark apps)
if(SWARMFORM_WITH_OMPL)
  list(APPEND test_suites planners_ompl)
endif()
foreach(suite ${test_suites})
  file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*_test.cpp)
  if(suite_sources)
    add_executable(test_${suite} ${suite_sources})
    target_link_libraries(test_${suite} PRIVATE ${test_libs_${suite}}
                          GTest::gtest_main GTest::gmock yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
    target_include_directories(test_${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${suite} PRIVATE
      SWARMFORM_TEST_DATA="${SWARMFORM_TEST_DATA}"
      SWARMFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SWARMFORM_BINARY_DIR="${PROJECT_BINARY_DIR}")
    set_target_properties(test_${suite} PROPERTIES ENABLE_EXPORTS ON)
    if(TARGET swarmform)
      add_dependencies(test_${suite} swarmform)  # CLI tests run the built executable
    endif()
    gtest_discover_tests(test_${suite} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# The PNG encoder's test reads its files back with Cairo's own decoder.
if(TARGET test_report)
  target_link_libraries(test_report PRIVATE PkgConfig::CAIRO)
endif()

# --- ompl helper: the planner tests dlopen the example and fixture plugins (examples/) ---
get_property(swarmform_test_plugins GLOBAL PROPERTY SWARMFORM_TEST_PLUGINS)
if(TARGET test_planners AND swarmform_test_plugins)
  add_dependencies(test_planners ${swarmform_test_plugins})
endif()
if(TARGET test_apps AND swarmform_test_plugins)
  add_dependencies(test_apps ${swarmform_test_plugins})  # plugin_abi_test.cpp loads them through the CLI
endif()
# --- end ompl helper block ---

# The layering: the whole tree passes, and deliberately wrong includes fail with their file:line.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering.tree COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
         --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering.rejects_wrong_includes COMMAND ${Python3_EXECUTABLE}
         ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers_test.py)

# perf/compare.sh on one build against itself, cheap measurements only: it runs, prints one row per
# measurement with a ratio, and refuses a folder that is not a build with one line, exit 2.
if(SWARMFORM_BUILD_BENCH)  # it times the perf/ binaries
add_test(NAME perf.compare_script COMMAND bash -c
         "out=$(${PROJECT_SOURCE_DIR}/perf/compare.sh ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR} --reps 1 --filter 'cli/help|astar/Wall') && echo \"$out\" && echo \"$out\" | grep -Eq '^[|] cli/help [|].*[|] [0-9.]+ [|]$' && echo \"$out\" | grep -Eq '^[|] astar/Wall/1024 [|]' && { ${PROJECT_SOURCE_DIR}/perf/compare.sh /nonexistent ${PROJECT_BINARY_DIR} 2>&1; test $? -eq 2; }")
endif()

# The bench's statistics against SciPy's (Debian python3-scipy, scripts/install_deps.sh), computed at
# test time. The Debian interpreter has SciPy; another python3 first in PATH may not.
add_executable(stats_probe ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/stats_probe.cpp)
target_link_libraries(stats_probe PRIVATE swarmform_benchmark)
find_program(SCIPY_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SCIPY_PYTHON)
  set(SCIPY_PYTHON ${Python3_EXECUTABLE})
endif()
add_test(NAME benchmark.statistics_scipy COMMAND ${SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/statistics_scipy_test.py
         $<TARGET_FILE:stats_probe>)

# The plugin SDK (issue 28): install into build/sdk_test, build examples/plugins/ out of tree against
# the installed package, list, run and bench the four plugins with the installed executable.
if(TARGET swarmform)
  add_test(NAME sdk.plugins_out_of_tree COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sdk/plugin_sdk_test.py
           --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR})
  set_tests_properties(sdk.plugins_out_of_tree PROPERTIES TIMEOUT 600)
endif()

# Docs as tests (issue 13): every shell command of README.md and docs/*.md runs against this build;
# the harness itself must catch broken commands; stated facts agree with the code.
if(TARGET swarmform AND SWARMFORM_WITH_OMPL)
  add_test(NAME docs.commands COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/doc_commands.py
           --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.commands PROPERTIES TIMEOUT 900)
  add_test(NAME docs.harness COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_commands_test.py
           --build ${PROJECT_BINARY_DIR})
  # Every results block of README.md and docs/ is what the code produces now (scripts/doc_results.py).
  # Checked once, in the plain build: the sanitizer build would only run the same hundreds of runs slower.
  if(NOT SWARMFORM_SANITIZE)
    add_test(NAME docs.results COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/doc_results.py --check
             --build ${PROJECT_BINARY_DIR})
    set_tests_properties(docs.results PROPERTIES TIMEOUT 1800)
    # The screenshots and figures the docs show are what the code draws now (Chromium for the replay
    # screenshots, within a small pixel share; the Cairo figures exactly). The robustness figures rerun
    # that sweep (a few minutes).
    find_program(SWARMFORM_CHROMIUM chromium)
    find_program(SWARMFORM_FFMPEG ffmpeg)
    if(SWARMFORM_CHROMIUM AND SWARMFORM_FFMPEG)
      add_test(NAME docs.images COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/doc_results.py --check
               --images --build ${PROJECT_BINARY_DIR} --only
               docs/img/replay_t0.png,docs/img/replay_t8.png,docs/img/replay_t20.png,docs/img/replay_door_t5.png,docs/img/door_trajectories.png,docs/figures/robustness_neighbour_noise_success.png,docs/figures/robustness_faults_success.png)
      set_tests_properties(docs.images PROPERTIES TIMEOUT 1800)
    endif()
  endif()
  add_test(NAME docs.results_harness COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_results_test.py
           --build ${PROJECT_BINARY_DIR})
  add_test(NAME docs.facts COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/doc_facts_test.py
           --build ${PROJECT_BINARY_DIR})
endif()

# The MPI bench tests (test/apps/bench_mpi_test.cpp) run mpirun on the built CLI.
if(TARGET test_apps AND SWARMFORM_WITH_MPI)
  target_compile_definitions(test_apps PRIVATE SWARMFORM_WITH_MPI=1 SWARMFORM_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# replay.html in headless Chromium and the --video output (issue 17). The browser test also logs the
# load time of a 10,000-agent page, written by the report suite's decimation test (fixture).
if(TARGET swarmform AND TARGET test_report)
  set(replay_big_page ${CMAKE_CURRENT_BINARY_DIR}/replay_big_page.html)
  add_test(NAME report.replay_big_page COMMAND test_report --gtest_filter=ReplayData.TenThousandAgentsAreDecimatedInTime)
  set_tests_properties(report.replay_big_page PROPERTIES ENVIRONMENT SWARMFORM_REPLAY_BIG_PAGE=${replay_big_page}
                       FIXTURES_SETUP replay_big_page)
  add_test(NAME report.replay_browser COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/replay_browser_test.py
           --swarmform $<TARGET_FILE:swarmform> --source ${PROJECT_SOURCE_DIR} --big-page ${replay_big_page})
  set_tests_properties(report.replay_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 FIXTURES_REQUIRED replay_big_page)
  add_test(NAME report.video COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/video_test.py
           $<TARGET_FILE:swarmform> ${PROJECT_SOURCE_DIR})
  set_tests_properties(report.video PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The emitted Slurm scripts under a real Slurm on localhost (issue 32): the test starts munged,
# slurmctld and slurmd in a scratch folder and stops them; it skips (77) only without the binaries.
if(TARGET swarmform)
  add_test(NAME apps.slurm_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/apps/slurm_cluster_test.sh
           $<TARGET_FILE:swarmform> ${PROJECT_SOURCE_DIR})
  set_tests_properties(apps.slurm_cluster PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The Python API (issue 26): the pytest suite against the build's package (build/python) and CLI,
# the example notebook executed headless, and the README's pip install from another folder.
if(TARGET swarmform_python AND TARGET swarmform)
  set(SWARMFORM_PY_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "SWARMFORM_CLI=$<TARGET_FILE:swarmform>"
      "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python.api COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.api PROPERTIES ENVIRONMENT "${SWARMFORM_PY_ENV}" TIMEOUT 900)
  add_test(NAME python.notebook COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/notebook_check.py)
  set_tests_properties(python.notebook PROPERTIES ENVIRONMENT "${SWARMFORM_PY_ENV}" TIMEOUT 600)
  add_test(NAME python.pip_install COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_check.py
           ${PROJECT_BINARY_DIR})
  set_tests_properties(python.pip_install PROPERTIES TIMEOUT 900 RESOURCE_LOCK swarmform_python_build)
endif()
