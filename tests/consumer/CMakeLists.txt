# A separate project that uses an installed msa through find_package(msa).
# MSA_CONSUMER_ENGINE_ONLY: it asks for the engine component alone and links msa::engine
# (run_consumer_test.cmake configures it so with NLopt, pagmo2, yaml-cpp, nlohmann_json and zlib
# hidden, which the engine must not need).
cmake_minimum_required(VERSION 3.22)
project(msa_consumer LANGUAGES CXX)
option(MSA_CONSUMER_ENGINE_ONLY "find_package(msa COMPONENTS engine), link msa::engine" OFF)
if(MSA_CONSUMER_ENGINE_ONLY)
  find_package(msa 0.1 REQUIRED COMPONENTS engine)
  set(msa_target msa::engine)
else()
  find_package(msa 0.1 REQUIRED)
  set(msa_target msa::msa)
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ${msa_target})
