# The interactive pages' scripts (web/dist, checked in) are compiled into the binary, so writing
# view.html and report.html needs neither node nor the web/ folder at run time.
set(SEXTIC_WEB_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
foreach(asset IN ITEMS view report)
  set(source ${PROJECT_SOURCE_DIR}/web/dist/${asset}.js)
  set(output ${SEXTIC_WEB_GENERATED}/web_${asset}_script.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${source} -DOUTPUT=${output} -DNAME=web_${asset}_script
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${source} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding web/dist/${asset}.js")
  list(APPEND SEXTIC_WEB_SOURCES ${output})
endforeach()

# What a run or a bench writes besides its log (result.json's fields, manifest.json, view.html,
# report.html and its replays, the statistics report): one library, so that the tool and the Python
# module write the same files with the same code.
add_library(sextic_outputs STATIC
  sextic/cli_common.cpp
  sextic/json_output.cpp
  sextic/output_files.cpp
  sextic/manifest.cpp
  sextic/statistics_report.cpp
  sextic/view_page.cpp
  sextic/bench_report.cpp
  ${SEXTIC_WEB_SOURCES}
)
set_target_properties(sextic_outputs PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sextic_outputs PUBLIC sextic)
sextic_unity(sextic_outputs)
sextic_instrument(sextic_outputs)

add_executable(sextic_cli
  sextic/main.cpp
  sextic/command_evaluate.cpp
  sextic/command_list.cpp
  sextic/command_plan.cpp
  sextic/command_bench.cpp
  sextic/command_scenarios.cpp
  sextic/command_view.cpp
  sextic/command_robot.cpp
)
target_include_directories(sextic_cli PRIVATE sextic)
set_target_properties(sextic_cli PROPERTIES OUTPUT_NAME sextic)
sextic_precompile(sextic_cli <CLI/CLI.hpp>)
sextic_unity(sextic_cli)
sextic_instrument(sextic_cli)

# What manifest.json reports: the commit checked out and the flags in use when CMake configures.
find_package(Git QUIET)
set(SEXTIC_GIT_COMMIT "")
set(SEXTIC_GIT_DIRTY 0)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE SEXTIC_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE SEXTIC_GIT_STATUS OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(SEXTIC_GIT_STATUS)
    set(SEXTIC_GIT_DIRTY 1)
  endif()
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" SEXTIC_BUILD_TYPE_UPPER)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SEXTIC_BUILD_TYPE_UPPER}} -ffp-contract=off" SEXTIC_CXX_FLAGS)
configure_file(sextic/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.hpp @ONLY)
target_include_directories(sextic_outputs PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Where a bench finds its statistics report (scripts/bench_stats.py): the source tree, or the
# installed copy.
target_compile_definitions(sextic_outputs PRIVATE
  SEXTIC_SOURCE_SCRIPTS="${PROJECT_SOURCE_DIR}/scripts"
  SEXTIC_INSTALLED_SCRIPTS="${CMAKE_INSTALL_FULL_DATADIR}/sextic")
install(FILES ${PROJECT_SOURCE_DIR}/scripts/bench_stats.py DESTINATION ${CMAKE_INSTALL_DATADIR}/sextic)
target_link_libraries(sextic_outputs PUBLIC sextic::backends sextic::bench nlohmann_json::nlohmann_json PRIVATE sextic_warnings)
target_link_libraries(sextic_cli PRIVATE sextic_outputs sextic::backends sextic::bench nlohmann_json::nlohmann_json CLI11::CLI11 sextic_warnings)
install(TARGETS sextic_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
