# Layered libraries (docs/extending.md):
#   sextic_core      problem, superquadric checkers, optimizer framework, forms, GA   (always)
#   sextic_nlopt     NLopt back end                                (SEXTIC_WITH_NLOPT)
#   sextic_ipopt     Ipopt back end                                (SEXTIC_WITH_IPOPT)
#   sextic_fcl       FCL collision checker                         (SEXTIC_WITH_FCL)
#   sextic_pagmo     pagmo2 back end and the solver chain          (SEXTIC_WITH_PAGMO)
#   sextic_ompl      OMPL planners                                 (SEXTIC_WITH_OMPL)
#   sextic_backends  register_backends(): puts the built back ends in the registries
#   sextic_bench     suites, runs, statistics, scenario generator

# The paper scenario is compiled in from configs/paper.yaml, so the file and the built-in copy
# can never disagree.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/paper.yaml)
file(READ ${PROJECT_SOURCE_DIR}/configs/paper.yaml SEXTIC_PAPER_CONFIG)
configure_file(config/paper_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_config.hpp @ONLY)

function(sextic_library name alias)
  add_library(${name} STATIC ${ARGN})
  add_library(sextic::${alias} ALIAS ${name})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${alias})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:sextic_warnings>)
  # No contraction of a*b+c into FMA: the batched and scalar kinematics, and the versions compiled
  # for different instruction sets, then give the same bits (results do not depend on the machine).
  # No errno from math functions: nothing reads it, and with it a loop with a square root stays
  # scalar (sqrt is correctly rounded either way, so no value changes).
  target_compile_options(${name} PRIVATE -ffp-contract=off -fno-math-errno)
  sextic_unity(${name})
  # The hot path (the model, the checkers, the problem) compiles one file at a time, as without
  # unity builds: in a larger translation unit GCC's inlining budget runs out and small kernels
  # (the superquadric's Newton steps) become calls: 3 % more instructions per Panda fitness.
  # Instrumented builds (sanitizers, fuzzing) are not timed: everything goes in the unity groups.
  foreach(source ${ARGN})
    if(NOT SEXTIC_SANITIZER_FLAGS AND source MATCHES "^(model|collision|problem)/")
      set_source_files_properties(${source} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
  if(name STREQUAL "sextic_core")
    sextic_precompile(${name})
  else()
    sextic_precompile(${name} REUSE sextic_core)
  endif()
  sextic_instrument(${name})
endfunction()

sextic_library(sextic_core core
  support/error.cpp
  support/expression.cpp
  support/options.cpp
  model/obstacle.cpp
  model/obstacle_tree.cpp
  problem/polynomial.cpp
  problem/certification.cpp
  problem/parameterization.cpp
  problem/families.cpp
  problem/bernstein.cpp
  problem/trajectory.cpp
  problem/problem.cpp
  problem/smooth_terms.cpp
  problem/trajectory_problem.cpp
  problem/certify_kernels.cpp
  problem/joint_space.cpp
  problem/geometry_report.cpp
  model/robot.cpp
  model/robot_batch.cpp
  config/scenario_reader.cpp
  config/chain_reader.cpp
  config/urdf_loader.cpp
  model/link_geometry.cpp
  config/moveit_scene.cpp
  config/motionbenchmaker.cpp
  problem/sextic_joint.cpp
  collision/registry.cpp
  collision/self_collision.cpp
  collision/sphere_kernels.cpp
  collision/superquadric.cpp
  forms/constrained_form.cpp
  forms/penalty_form.cpp
  forms/sample_constraints_form.cpp
  optimizers/chain.cpp
  optimizers/ga.cpp
  optimizers/local_search.cpp
  optimizers/objective.cpp
  optimizers/registry.cpp
  optimizers/stop_reason.cpp
  support/thread_pool.cpp
  support/instruction_set.cpp
)
target_link_libraries(sextic_core
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
# The spheres' and the bulk certification's vector loops select with comparisons (min and max of
# distances), which GCC keeps as branches, and the loops scalar, below AVX-512 while a comparison
# may trap. Nothing in them traps or reads the floating-point flags, and no value changes
# (tests/test_sphere_kernels.cpp and tests/test_certify_kernels.cpp compare every one to the scalar
# expressions, to the bit). Their own flags: no precompiled header, no unity group.
set_source_files_properties(collision/sphere_kernels.cpp problem/certify_kernels.cpp PROPERTIES
  COMPILE_OPTIONS -fno-trapping-math SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)

if(SEXTIC_WITH_NLOPT)
  sextic_library(sextic_nlopt nlopt optimizers/nlopt_optimizer.cpp)
  target_link_libraries(sextic_nlopt PUBLIC sextic_core PRIVATE NLopt::nlopt)
endif()
if(SEXTIC_WITH_IPOPT)
  sextic_library(sextic_ipopt ipopt optimizers/ipopt_optimizer.cpp)
  target_link_libraries(sextic_ipopt PUBLIC sextic_core PRIVATE PkgConfig::IPOPT)
endif()
if(SEXTIC_WITH_PAGMO)
  sextic_library(sextic_pagmo pagmo optimizers/pagmo_optimizer.cpp optimizers/pagmo_catalogue.cpp optimizers/pareto_optimizer.cpp)
  target_link_libraries(sextic_pagmo PUBLIC sextic_core PRIVATE Pagmo::pagmo)
endif()
if(SEXTIC_WITH_FCL)
  sextic_library(sextic_fcl fcl collision/fcl_checker.cpp)
  target_link_libraries(sextic_fcl PUBLIC sextic_core PRIVATE fcl)
endif()
if(SEXTIC_WITH_OMPL)
  sextic_library(sextic_ompl ompl optimizers/ompl_optimizer.cpp)
  # OMPL 1.5's package gives include directories and library paths, not an imported target.
  target_include_directories(sextic_ompl SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(sextic_ompl PUBLIC sextic_core PRIVATE ${OMPL_LIBRARIES})
endif()
if(SEXTIC_WITH_URDF)
  sextic_library(sextic_urdf urdf config/urdf_robot.cpp config/srdf_reader.cpp)
  target_link_libraries(sextic_urdf PUBLIC sextic_core PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2
                        PkgConfig::TINYXML)
endif()

set(SEXTIC_BACKEND_TARGETS "")
foreach(backend nlopt ipopt fcl pagmo urdf ompl)
  if(TARGET sextic_${backend})
    list(APPEND SEXTIC_BACKEND_TARGETS sextic_${backend})
  endif()
endforeach()
sextic_library(sextic_backends backends backends.cpp)
target_link_libraries(sextic_backends PUBLIC sextic_core ${SEXTIC_BACKEND_TARGETS})
target_compile_definitions(sextic_backends PRIVATE ${SEXTIC_BACKEND_DEFINITIONS})

sextic_library(sextic_bench bench
  bench/generator.cpp
  bench/robot_scene_generator.cpp
  bench/runner.cpp
  bench/worker.cpp
  bench/statistics.cpp
  bench/suite.cpp
)
target_link_libraries(sextic_bench PUBLIC sextic_core PRIVATE yaml-cpp)

# Installable package: find_package(sextic COMPONENTS core nlopt ipopt fcl pagmo urdf ompl backends bench); each
# component has its own export set, so a consumer finds only the dependencies of what it asks for.
include(CMakePackageConfigHelpers)
set(SEXTIC_COMPONENTS core backends bench)
foreach(backend nlopt ipopt fcl pagmo urdf ompl)
  string(TOUPPER ${backend} upper)
  if(SEXTIC_WITH_${upper})
    list(APPEND SEXTIC_COMPONENTS ${backend})
  endif()
endforeach()
foreach(component ${SEXTIC_COMPONENTS})
  install(TARGETS sextic_${component} EXPORT sextic-${component}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT sextic-${component}-targets NAMESPACE sextic:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sextic)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sextic DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sexticConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sexticConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sextic)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sexticConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sexticConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sexticConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sextic)
