# libFuzzer targets (clang only): configure with
#   cmake -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DBROWNOUT_FUZZ=ON
# and run them with tools/fuzz.sh.
foreach(target scene yaml cluster_csv trajectory_csv wind_table)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE brownout_io)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE BROWNOUT_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes")
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
