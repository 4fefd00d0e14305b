cmake_minimum_required(VERSION 3.25)
project(sextic VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SEXTIC_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SEXTIC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SEXTIC_SANITIZE "Instrument the libraries and the tool with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEXTIC_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Optional back ends (scripts/install-deps.sh installs all of them). With every one OFF the core
# (problem, superquadric checkers, optimizer framework, GA) builds and passes its tests alone.
option(SEXTIC_WITH_NLOPT "Build the NLopt optimizer back end" ON)
option(SEXTIC_WITH_IPOPT "Build the Ipopt optimizer back end" ON)
option(SEXTIC_WITH_FCL "Build the FCL collision checker" ON)
option(SEXTIC_WITH_PAGMO "Build the pagmo2 optimizer back end (DE, PSO, CMA-ES, ... and multi-objective)" ON)
option(SEXTIC_WITH_URDF "Build the URDF robot reader (urdfdom)" ON)
option(SEXTIC_WITH_OMPL "Build the OMPL planner back end (RRTConnect, RRTstar, BITstar, PRM, ...)" ON)
if(SEXTIC_WITH_URDF)
  find_package(urdfdom REQUIRED)
  find_package(tinyxml2 REQUIRED)  # the SRDF reader
  # TinyXML 1, the XML reader urdfdom 3 itself uses: the URDF's joint graph is checked on the same
  # tree (src/config/urdf_robot.cpp). urdfdom 4 reads with tinyxml2, so the check would read otherwise.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
  pkg_check_modules(URDFDOM_PC QUIET urdfdom)
  if(URDFDOM_PC_VERSION VERSION_GREATER_EQUAL 4)
    message(FATAL_ERROR "urdfdom ${URDFDOM_PC_VERSION} reads URDF with tinyxml2; Sextic's joint-graph check "
                        "reads it as urdfdom 3 does (TinyXML 1): use urdfdom 3 or -DSEXTIC_WITH_URDF=OFF")
  endif()
endif()
if(SEXTIC_WITH_FCL)
  find_package(fcl 0.7 REQUIRED)
endif()
if(SEXTIC_WITH_OMPL)
  find_package(ompl 1.5 REQUIRED)
endif()
if(SEXTIC_WITH_NLOPT)
  find_package(NLopt 2.7 REQUIRED)
endif()
if(SEXTIC_WITH_PAGMO)
  find_package(Pagmo 2.18 REQUIRED)
endif()
if(SEXTIC_WITH_IPOPT)
  find_package(PkgConfig REQUIRED)
  # Debian ships Ipopt 3.11 with a pkg-config file only.
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
# The Python module (python/, docs/python.md): built when Python 3's development files and pybind11
# are found. Debian's interpreter by default, where it exists: the module is built for one
# interpreter, and Debian's is the one with the numpy, scipy and pandas packages.
option(SEXTIC_WITH_PYTHON "Build the Python module when Python 3 development files and pybind11 are found" ON)
set(SEXTIC_BUILD_PYTHON OFF)
if(SEXTIC_WITH_PYTHON AND (SEXTIC_SANITIZE OR SEXTIC_FUZZ))
  # An instrumented module cannot load into an uninstrumented interpreter.
  message(STATUS "Python module not built in a sanitizer or fuzzing build")
elseif(SEXTIC_WITH_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python 3 interpreter the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(SEXTIC_BUILD_PYTHON ON)
  else()
    message(STATUS "Python module not built: needs Python 3 development files and pybind11 (python3-dev, pybind11-dev)")
  endif()
endif()

# SEXTIC_WITH_NLOPT=1 etc. for code that uses a back end where it is built (tests, benchmarks).
set(SEXTIC_BACKEND_DEFINITIONS "")
foreach(backend NLOPT IPOPT FCL PAGMO URDF OMPL)
  if(SEXTIC_WITH_${backend})
    list(APPEND SEXTIC_BACKEND_DEFINITIONS SEXTIC_WITH_${backend}=1)
  endif()
endforeach()

# Precompiled headers: the heavy headers nearly every translation unit includes (the standard
# library, Eigen, nlohmann-json; Catch2 for the tests, CLI11 for the tool) are parsed once per
# target instead of once per source file. They change no generated code, only the build's time.
option(SEXTIC_PRECOMPILED_HEADERS "Precompile the common heavy headers" ON)
set(SEXTIC_PCH_HEADERS <algorithm> <array> <cmath> <filesystem> <fstream> <functional> <limits> <map> <memory>
  <optional> <random> <span> <sstream> <stdexcept> <string> <string_view> <variant> <vector>
  <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>)
# sextic_precompile(target [REUSE other] [header...]): the common list plus the headers given, or
# the precompiled header of `other` (built with the same flags) instead of one of its own.
function(sextic_precompile target)
  if(NOT SEXTIC_PRECOMPILED_HEADERS)
    return()
  endif()
  cmake_parse_arguments(PCH "" "REUSE" "" ${ARGN})
  if(PCH_REUSE)
    target_precompile_headers(${target} REUSE_FROM ${PCH_REUSE})
  else()
    target_precompile_headers(${target} PRIVATE ${SEXTIC_PCH_HEADERS} ${PCH_UNPARSED_ARGUMENTS})
  endif()
endfunction()

# Unity builds: each library, the tool and the Python module compile as a few large translation
# units instead of one per source file, so the headers they share are parsed and their templates
# instantiated a few times rather than dozens (about half the compile time). The sources keep file-
# local names apart (no two anonymous-namespace helpers of one target share a name). The floating
# point is unchanged: no contraction, no fast-math, so inlining across files moves no bit (the
# suites are compared bit for bit). The tests' shared object library is one too (their common
# reference values live in tests/paper_fixtures.hpp for that reason).
option(SEXTIC_UNITY_BUILD "Compile the libraries, the tool, the Python module and the tests as unity builds" ON)
function(sextic_unity target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${SEXTIC_UNITY_BUILD})
endfunction()

# Sanitizers and fuzzing instrument Sextic's own code: the libraries, the tool and the fuzz targets
# compile with the flags below, at -O1 with line tables (what ASan's documentation recommends; half
# the compile time of -O2 -g). Everything linked against the libraries links the runtimes (a public
# link option), but the test code itself is compiled as in the plain build: it calls the
# instrumented libraries, whose bugs are what the sanitizer stage looks for, and its objects then
# come from the compiler cache the plain build filled.
set(SEXTIC_SANITIZER_FLAGS "")
if(SEXTIC_SANITIZE OR SEXTIC_FUZZ)
  set(SEXTIC_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(SEXTIC_FUZZ)
    list(APPEND SEXTIC_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
  endif()
endif()
function(sextic_instrument target)
  if(SEXTIC_SANITIZER_FLAGS)
    target_compile_options(${target} PRIVATE ${SEXTIC_SANITIZER_FLAGS} -O1 $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
    # Under ASan, Eigen stops trusting malloc's 16-byte alignment and frees with its own aligned
    # allocator; code compiled without ASan (the tests, Debian's libpagmo) frees with plain free.
    # ASan's malloc is 16-byte aligned on x86-64, as glibc's: both sides then allocate alike.
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    # GCC 12 under ASan reports uninitialized reads inside the standard library (std::function in
    # std::regex, std::variant) that cannot happen; they stay warnings here, errors in the main build.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
    endif()
    target_link_options(${target} PUBLIC ${SEXTIC_SANITIZER_FLAGS})
  endif()
endfunction()

add_library(sextic_warnings INTERFACE)
target_compile_options(sextic_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(SEXTIC_WARNINGS_AS_ERRORS)
  target_compile_options(sextic_warnings INTERFACE -Werror)
endif()

add_subdirectory(src)
add_subdirectory(apps)
if(SEXTIC_BUILD_TESTS OR SEXTIC_BUILD_BENCHMARKS)
  add_subdirectory(tests/oracles)
endif()
option(SEXTIC_BUILD_BENCHMARKS "Build the Google Benchmark binary sextic-perf" ON)
if(SEXTIC_BUILD_BENCHMARKS)
  add_subdirectory(perf)
endif()

if(SEXTIC_FUZZ)
  add_subdirectory(fuzz)
endif()

if(SEXTIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# After the tests: its pytest suites are ctest entries.
if(SEXTIC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
