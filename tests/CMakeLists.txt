find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(sextic_tests
  main.cpp
  test_expression.cpp
  test_polynomial.cpp
  test_trajectory.cpp
  test_robot.cpp
  test_chain.cpp
  test_urdf.cpp
  test_scene.cpp
  test_superquadric.cpp
  test_problem.cpp
  test_scenario.cpp
  test_cli.cpp
  test_optimizers.cpp
  test_plan_cli.cpp
  test_collision.cpp
  test_forms.cpp
  test_bench.cpp
  test_reliability.cpp
  test_fast_paths.cpp
  test_families.cpp
  test_bernstein.cpp
  test_manifest.cpp
  test_hostile.cpp
  test_broadphase.cpp
  test_outputs_doc.cpp
  test_generate.cpp
  test_robot_scenes.cpp
  test_bench_workers.cpp
  test_certification_bulk.cpp
  test_capsules.cpp
  test_position_limits.cpp
)
# The NLopt and Ipopt back ends' own tests; tests elsewhere that need a back end are guarded by
# SEXTIC_WITH_* so that a build with every back end OFF runs the core's tests.
if(SEXTIC_WITH_NLOPT AND SEXTIC_WITH_IPOPT)
  target_sources(sextic_tests PRIVATE test_backends.cpp)
endif()
if(SEXTIC_WITH_PAGMO)
  target_sources(sextic_tests PRIVATE test_pagmo.cpp)
endif()
target_link_libraries(sextic_tests PRIVATE sextic::backends sextic::bench sextic_oracles Catch2::Catch2
  nlohmann_json::nlohmann_json sextic_warnings)
if(SEXTIC_WITH_FCL)
  # The collision tests compare against FCL's own distance queries.
  target_link_libraries(sextic_tests PRIVATE fcl)
endif()
target_include_directories(sextic_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(sextic_tests PRIVATE
  SEXTIC_BINARY="$<TARGET_FILE:sextic_cli>"
  SEXTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ${SEXTIC_BACKEND_DEFINITIONS})
add_dependencies(sextic_tests sextic_cli)
catch_discover_tests(sextic_tests)

add_test(NAME out_of_tree_example_solver
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.cmake)

# Its own executable: it replaces the global operator new to count allocations.
add_executable(sextic_alloc_tests test_allocations.cpp)
target_link_libraries(sextic_alloc_tests PRIVATE sextic::backends Catch2::Catch2 sextic_warnings)
target_compile_definitions(sextic_alloc_tests PRIVATE ${SEXTIC_BACKEND_DEFINITIONS})
# GCC takes the replaced operators' malloc/free pairing for a mismatch.
target_compile_options(sextic_alloc_tests PRIVATE -Wno-mismatched-new-delete)
catch_discover_tests(sextic_alloc_tests)

# Forward kinematics of the shipped robots against Orocos KDL (a test-only dependency: kdl_parser
# reads the same URDF files). Built when URDF support is on and kdl_parser is installed (Debian's
# pkg-config file for it names ROS packages that are not there, so the pieces are found directly).
if(SEXTIC_WITH_URDF)
  find_package(orocos_kdl QUIET)
  find_path(KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
  find_library(KDL_PARSER_LIBRARY kdl_parser)
  find_library(TINYXML_LIBRARY tinyxml)
  find_library(TINYXML2_LIBRARY tinyxml2)
  if(orocos_kdl_FOUND AND KDL_PARSER_INCLUDE_DIR AND KDL_PARSER_LIBRARY AND TINYXML_LIBRARY AND TINYXML2_LIBRARY)
    add_executable(sextic_kdl_tests main.cpp test_kdl.cpp)
    target_include_directories(sextic_kdl_tests SYSTEM PRIVATE ${KDL_PARSER_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(sextic_kdl_tests PRIVATE sextic::backends ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES}
      ${TINYXML_LIBRARY} ${TINYXML2_LIBRARY} Catch2::Catch2 sextic_warnings)
    target_compile_definitions(sextic_kdl_tests PRIVATE SEXTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${SEXTIC_BACKEND_DEFINITIONS})
    catch_discover_tests(sextic_kdl_tests)
  else()
    message(STATUS "kdl_parser not found: the KDL forward-kinematics tests are not built")
  endif()
endif()

# The bench statistics (scripts/bench_stats.py) against independently computed values. The
# interpreter is the first python3 that has SciPy (a python3 earlier on PATH may lack it).
find_program(SEXTIC_PATH_PYTHON3 python3)
set(SEXTIC_TEST_PYTHON "")
foreach(candidate ${SEXTIC_PATH_PYTHON3} /usr/bin/python3)
  if(NOT SEXTIC_TEST_PYTHON AND EXISTS "${candidate}")
    execute_process(COMMAND ${candidate} -c "import scipy.stats, matplotlib" RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
    if(status EQUAL 0)
      set(SEXTIC_TEST_PYTHON ${candidate})
    endif()
  endif()
endforeach()
if(SEXTIC_TEST_PYTHON)
  add_test(NAME bench_stats_python COMMAND ${SEXTIC_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_bench_stats.py)
else()
  # Fails, saying why, rather than passing without having tested anything.
  add_test(NAME bench_stats_python
    COMMAND sh -c "echo 'python3 with SciPy and matplotlib not found: run scripts/install-deps.sh'; exit 1")
endif()

# The interactive pages in a real browser: headless Debian Chromium driven by playwright-core
# (web/test/pages.test.mjs), after the npm packages of web/package-lock.json are installed (a
# fixture; a no-op once done). Also checks that the checked-in bundles are built from web/src.
option(SEXTIC_BROWSER_TESTS "Test view.html and report.html in headless Chromium (needs node, npm, chromium)" ON)
if(SEXTIC_BROWSER_TESTS)
  find_program(SEXTIC_NODE node REQUIRED)
  add_test(NAME web_setup COMMAND ${PROJECT_SOURCE_DIR}/scripts/web-setup.sh)
  set_tests_properties(web_setup PROPERTIES FIXTURES_SETUP web_packages LABELS browser)
  add_test(NAME web_bundles_up_to_date
    COMMAND ${CMAKE_COMMAND} -DNODE=${SEXTIC_NODE} -DWEB=${PROJECT_SOURCE_DIR}/web -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web-bundles
            -P ${CMAKE_CURRENT_SOURCE_DIR}/web/check_bundles.cmake)
  set_tests_properties(web_bundles_up_to_date PROPERTIES FIXTURES_REQUIRED web_packages LABELS browser)
  add_test(NAME web_pages_in_chromium
    COMMAND ${SEXTIC_NODE} test/pages.test.mjs $<TARGET_FILE:sextic_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/web-pages
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
  # RUN_SERIAL: Chromium with software WebGL wants both cores for its minute.
  set_tests_properties(web_pages_in_chromium PROPERTIES FIXTURES_REQUIRED web_packages LABELS browser TIMEOUT 600 RUN_SERIAL ON)
endif()

# A bench sharded over GNU parallel and over a one-node Slurm cluster started for the test, merged,
# equals the unsharded bench run for run. Exit 77: the engine cannot run here (the test says why).
# (The suite holds Ipopt runs, whose worker processes are part of what is tested.)
if(SEXTIC_WITH_IPOPT)
  foreach(engine parallel slurm)
    add_test(NAME cluster_bench_${engine}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_bench.sh ${engine} $<TARGET_FILE:sextic_cli> ${PROJECT_SOURCE_DIR})
    set_tests_properties(cluster_bench_${engine} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
  endforeach()
endif()
