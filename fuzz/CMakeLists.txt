# libFuzzer targets, built with clang: cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DSEXTIC_FUZZ=ON
foreach(target fuzz_config fuzz_evaluate)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sextic::backends)
  sextic_instrument(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
