find_package(benchmark REQUIRED)
add_executable(msa_bench stiffness_bench.cpp parallel_bench.cpp)
target_link_libraries(msa_bench PRIVATE msa::msa benchmark::benchmark msa_warnings)
target_compile_definitions(msa_bench PRIVATE MSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            MSA_PROGRAM="$<TARGET_FILE:msa-stiffness>"
                                            MSA_PYTHON_PATH="${PROJECT_BINARY_DIR}/python")
# End to end: the program and the Python package as a user runs them.
add_dependencies(msa_bench msa-stiffness)
if(TARGET _core)
  add_dependencies(msa_bench _core)
endif()
