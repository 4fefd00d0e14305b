# The Python module `sextic` (docs/python.md): a package folder with the compiled extension
# _sextic and the pure-Python parts, laid out in the build tree exactly as installed, so that
# PYTHONPATH=<build>/python works without installing.

set(SEXTIC_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/sextic)

# NO_EXTRAS: no link-time optimization (the hot code is in the static libraries, built without it)
# and no stripping, which keeps the link short.
pybind11_add_module(sextic_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/problem_bindings.cpp
  src/solver_bindings.cpp
  src/bench_bindings.cpp
  src/benchmark_bindings.cpp
)
set_target_properties(sextic_python PROPERTIES
  OUTPUT_NAME _sextic
  LIBRARY_OUTPUT_DIRECTORY ${SEXTIC_PYTHON_PACKAGE_DIR})
# result.json, manifest.json, the bench's summary, report, replays and statistics come from the
# tool's own writers (sextic_outputs), so the two cannot drift apart.
target_link_libraries(sextic_python PRIVATE sextic_outputs sextic::backends sextic::bench nlohmann_json::nlohmann_json sextic_warnings)
target_compile_definitions(sextic_python PRIVATE SEXTIC_VERSION="${PROJECT_VERSION}")
# The same floating-point rules as the libraries: the module's own loops (fitness_batch) then give
# the CLI's bits.
target_compile_options(sextic_python PRIVATE -ffp-contract=off)
sextic_precompile(sextic_python <pybind11/numpy.h> <pybind11/pybind11.h> <pybind11/stl.h>)
sextic_unity(sextic_python)

set(SEXTIC_PYTHON_SOURCES __init__.py _errors.py _result.py bench.py)
foreach(file ${SEXTIC_PYTHON_SOURCES})
  configure_file(sextic/${file} ${SEXTIC_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# Where `cmake --install` puts the package: the interpreter's own folder for packages under the
# install prefix (Debian: lib/python3.X/dist-packages, which /usr/bin/python3 searches for the
# prefixes /usr and /usr/local), unless SEXTIC_PYTHON_INSTALL_DIR says otherwise.
if(NOT SEXTIC_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
    "import sys; print('dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages')"
    OUTPUT_VARIABLE sextic_python_packages OUTPUT_STRIP_TRAILING_WHITESPACE)
  # lib, not CMAKE_INSTALL_LIBDIR: Debian's multiarch lib/x86_64-linux-gnu is not where Python looks.
  set(SEXTIC_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${sextic_python_packages})
endif()
set(SEXTIC_PYTHON_INSTALL_DIR ${SEXTIC_PYTHON_INSTALL_DIR} CACHE STRING "Install folder of the Python package, relative to the prefix")
install(TARGETS sextic_python LIBRARY DESTINATION ${SEXTIC_PYTHON_INSTALL_DIR}/sextic)
foreach(file ${SEXTIC_PYTHON_SOURCES})
  install(FILES sextic/${file} DESTINATION ${SEXTIC_PYTHON_INSTALL_DIR}/sextic)
endforeach()

if(SEXTIC_BUILD_TESTS)
  # pytest from Debian's interpreter (the one the module is built for), on the build tree's package.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
    RESULT_VARIABLE sextic_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(sextic_no_pytest)
    message(STATUS "pytest not found for ${Python3_EXECUTABLE}: the Python tests are not registered (install python3-pytest)")
  else()
    foreach(suite problem plan solvers bench examples)
      add_test(NAME python_${suite}
        COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py)
      set_tests_properties(python_${suite} PROPERTIES
        ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SEXTIC_BINARY=$<TARGET_FILE:sextic_cli>;SEXTIC_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
    endforeach()
    # The GIL test times two threads against one: it needs both cores, not a neighbour's test on one.
    set_tests_properties(python_problem PROPERTIES RUN_SERIAL TRUE)
  endif()
  add_test(NAME python_install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DINSTALL_DIR=${SEXTIC_PYTHON_INSTALL_DIR}
            -DPYTHON=${Python3_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install.cmake)
endif()
