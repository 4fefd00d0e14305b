# The paper scenario is compiled in from configs/paper.yaml, so the file and the built-in copy
# can never disagree.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/paper.yaml)
file(READ ${PROJECT_SOURCE_DIR}/configs/paper.yaml SEXTIC_PAPER_CONFIG)
configure_file(paper_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_config.hpp @ONLY)

add_library(sextic STATIC
  problem/error.cpp
  problem/expression.cpp
  problem/obstacle.cpp
  problem/options.cpp
  problem/polynomial.cpp
  problem/problem.cpp
  problem/reference.cpp
  problem/robot.cpp
  problem/scenario.cpp
  problem/trajectory.cpp
  bench/generator.cpp
  bench/runner.cpp
  bench/statistics.cpp
  bench/suite.cpp
  collision/fcl_checker.cpp
  collision/registry.cpp
  collision/superquadric.cpp
  optimizers/ga.cpp
  optimizers/ipopt_optimizer.cpp
  optimizers/local_search.cpp
  optimizers/nlopt_optimizer.cpp
  optimizers/objective.cpp
  optimizers/registry.cpp
  optimizers/thread_pool.cpp
)
add_library(sextic::sextic ALIAS sextic)
target_include_directories(sextic
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sextic
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fcl NLopt::nlopt PkgConfig::IPOPT $<BUILD_INTERFACE:sextic_warnings>)
set_target_properties(sextic PROPERTIES POSITION_INDEPENDENT_CODE ON)
# No contraction of a*b+c into FMA: the batched and scalar kinematics, and the versions compiled
# for different instruction sets, then give the same bits (results do not depend on the machine).
target_compile_options(sextic PRIVATE -ffp-contract=off)
# Sanitizer and fuzzing flags travel with the target (and the installed package), so everything
# linked against it is instrumented alike.
if(SEXTIC_SANITIZE OR SEXTIC_FUZZ)
  set(SEXTIC_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(SEXTIC_FUZZ)
    list(APPEND SEXTIC_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  target_compile_options(sextic PUBLIC ${SEXTIC_SANITIZER_FLAGS})
  target_link_options(sextic PUBLIC ${SEXTIC_SANITIZER_FLAGS})
endif()

# Installable package: find_package(sextic) gives sextic::sextic.
include(CMakePackageConfigHelpers)
install(TARGETS sextic EXPORT sexticTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sextic DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT sexticTargets NAMESPACE sextic:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sextic)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/sexticConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sexticConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sextic)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sexticConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sexticConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sexticConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sextic)
