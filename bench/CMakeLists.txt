find_package(benchmark REQUIRED)
add_executable(sextic_perf perf.cpp)
set_target_properties(sextic_perf PROPERTIES OUTPUT_NAME sextic-perf)
target_link_libraries(sextic_perf PRIVATE sextic benchmark::benchmark sextic_warnings)
target_compile_definitions(sextic_perf PRIVATE SEXTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(sextic_agreement checker_agreement.cpp)
set_target_properties(sextic_agreement PROPERTIES OUTPUT_NAME sextic-agreement)
target_link_libraries(sextic_agreement PRIVATE sextic sextic_warnings)
