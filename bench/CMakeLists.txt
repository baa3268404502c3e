find_package(benchmark REQUIRED)
add_executable(msa_bench stiffness_bench.cpp)
target_link_libraries(msa_bench PRIVATE msa::msa benchmark::benchmark msa_warnings)
target_compile_definitions(msa_bench PRIVATE MSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
