find_package(Catch2 2 REQUIRED)
include(Catch)

# Test code is compiled at -O1: it checks the libraries, which keep the build type's flags (-O3 in
# Release), and its own arithmetic gives the same bits at any level (IEEE doubles, no FMA
# contraction, no reassociation); -O3 only made it slower to compile.
# Catch2 is precompiled too, except for the two runners (main.cpp, test_allocations.cpp), which
# define CATCH_CONFIG_RUNNER before including it.
# (GCC 12 at -O1 reports out-of-bounds copies inside std::string concatenation that cannot happen:
# its known false -Warray-bounds and -Wstringop-overflow positives, which -O3 hid.)
function(sextic_test_flags target)
  if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo)$")
    target_compile_options(${target} PRIVATE -O1)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)
    endif()
  endif()
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  sextic_precompile(${target} ${ARGN})
endfunction()

# The tests that need no back end's headers, in one object library: they ask at run time which
# back ends the build has (sextic_test::has_backend) and find the CLI beside their executable, so
# their compile commands do not depend on the build's options or folder, and the core-only check
# (make check-core) gets them from the compiler cache instead of compiling them again.
add_library(sextic_test_objects OBJECT
  test_expression.cpp
  test_polynomial.cpp
  test_trajectory.cpp
  test_robot.cpp
  test_chain.cpp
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
  test_extending.cpp
  test_motionbenchmaker.cpp
  test_ompl.cpp
  test_violation.cpp
  test_sphere_kernels.cpp
  test_certify_kernels.cpp
)
target_link_libraries(sextic_test_objects PUBLIC sextic::backends sextic::bench sextic_oracles Catch2::Catch2
  nlohmann_json::nlohmann_json sextic_warnings)
target_include_directories(sextic_test_objects PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(sextic_test_objects PUBLIC SEXTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sextic_test_flags(sextic_test_objects <catch2/catch.hpp>)
sextic_unity(sextic_test_objects)

# Catch's runner (with register_backends()), compiled once for every test executable.
add_library(sextic_catch_main OBJECT main.cpp)
target_link_libraries(sextic_catch_main PUBLIC sextic::backends Catch2::Catch2 sextic_warnings)
sextic_test_flags(sextic_catch_main)

# Each back end's own tests, which include its headers, in an object library of its own.
set(SEXTIC_BACKEND_TEST_OBJECTS "")
function(sextic_backend_tests name)
  add_library(${name} OBJECT ${ARGN})
  target_link_libraries(${name} PUBLIC sextic_test_objects)
  sextic_test_flags(${name} REUSE sextic_test_objects)
  set(SEXTIC_BACKEND_TEST_OBJECTS ${SEXTIC_BACKEND_TEST_OBJECTS} ${name} PARENT_SCOPE)
endfunction()
if(SEXTIC_WITH_NLOPT AND SEXTIC_WITH_IPOPT)
  sextic_backend_tests(sextic_nlopt_ipopt_tests test_backends.cpp)
endif()
if(SEXTIC_WITH_PAGMO)
  sextic_backend_tests(sextic_pagmo_tests test_pagmo.cpp)
  target_link_libraries(sextic_pagmo_tests PRIVATE Pagmo::pagmo)
endif()
if(SEXTIC_WITH_FCL)
  # Against FCL's own distance queries.
  sextic_backend_tests(sextic_fcl_tests test_fcl.cpp)
  target_link_libraries(sextic_fcl_tests PUBLIC fcl)
endif()
if(SEXTIC_WITH_URDF)
  sextic_backend_tests(sextic_urdf_tests test_urdf.cpp)
endif()

add_executable(sextic_tests)
target_link_libraries(sextic_tests PRIVATE sextic_catch_main sextic_test_objects ${SEXTIC_BACKEND_TEST_OBJECTS})
add_dependencies(sextic_tests sextic_cli)
catch_discover_tests(sextic_tests PROPERTIES LABELS catch)

add_test(NAME out_of_tree_example_solver
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.cmake)

# Its own executable: it replaces the global operator new to count allocations.
add_executable(sextic_alloc_tests test_allocations.cpp)
target_link_libraries(sextic_alloc_tests PRIVATE sextic::backends Catch2::Catch2 sextic_warnings)
target_compile_definitions(sextic_alloc_tests PRIVATE SEXTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sextic_test_flags(sextic_alloc_tests REUSE sextic_catch_main)
# GCC takes the replaced operators' malloc/free pairing for a mismatch.
target_compile_options(sextic_alloc_tests PRIVATE -Wno-mismatched-new-delete)
catch_discover_tests(sextic_alloc_tests PROPERTIES LABELS catch)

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
    add_executable(sextic_kdl_tests test_kdl.cpp)
    target_include_directories(sextic_kdl_tests SYSTEM PRIVATE ${KDL_PARSER_INCLUDE_DIR} ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(sextic_kdl_tests PRIVATE sextic::backends ${KDL_PARSER_LIBRARY} ${orocos_kdl_LIBRARIES}
      ${TINYXML_LIBRARY} ${TINYXML2_LIBRARY} sextic_catch_main Catch2::Catch2 sextic_warnings)
    target_compile_definitions(sextic_kdl_tests PRIVATE SEXTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    sextic_test_flags(sextic_kdl_tests REUSE sextic_test_objects)
    catch_discover_tests(sextic_kdl_tests PROPERTIES LABELS catch)
  else()
    message(STATUS "kdl_parser not found: the KDL forward-kinematics tests are not built")
  endif()
endif()

# The installed headers each compile on their own, included first and twice (nothing they need is
# left to an earlier include; the include guard holds), with only the public include folder, Eigen
# and nlohmann-json on the path and no precompiled header to hide a missing include.
file(GLOB_RECURSE SEXTIC_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/include/sextic/*.hpp)
set(SEXTIC_HEADER_CHECKS "")
foreach(header ${SEXTIC_PUBLIC_HEADERS})
  string(MAKE_C_IDENTIFIER ${header} stem)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/header_checks/${stem}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
  list(APPEND SEXTIC_HEADER_CHECKS ${source})
endforeach()
add_library(sextic_header_checks OBJECT ${SEXTIC_HEADER_CHECKS})
target_include_directories(sextic_header_checks PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(sextic_header_checks PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json sextic_warnings)
target_compile_options(sextic_header_checks PRIVATE -O0)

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

# The include graph against the layer order (scripts/check_layers.py, docs/extending.md).
add_test(NAME include_layers COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
# The bench's OMPL benchmark logs read back by OMPL's ompl_benchmark_statistics into a Planner
# Arena database (skipped, exit 77, where ompl-demos is not installed).
set(SEXTIC_ARENA_ARGS "")
if(SEXTIC_WITH_OMPL)
  set(SEXTIC_ARENA_ARGS --with-ompl)
endif()
add_test(NAME planner_arena_database
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_planner_arena.py $<TARGET_FILE:sextic_cli> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/planner_arena ${SEXTIC_ARENA_ARGS})
set_tests_properties(planner_arena_database PROPERTIES SKIP_RETURN_CODE 77)
# docs/extending.md's files, line counts and shape visits against the code.
add_test(NAME extending_doc COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_extending_doc.py ${PROJECT_SOURCE_DIR})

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
