# libFuzzer harnesses (clang; `make fuzz`). The whole build gets -fsanitize=fuzzer-no-link with
# AddressSanitizer and UBSan (top-level CMakeLists.txt); the harnesses link libFuzzer's main.
foreach(name design poses command_line study mechanism parallel)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE msa::msa msa_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_command_line PRIVATE msa_cli)
target_compile_definitions(fuzz_study PRIVATE MSA_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
