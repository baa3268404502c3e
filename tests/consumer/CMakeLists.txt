# A separate project that uses an installed msa through find_package(msa).
cmake_minimum_required(VERSION 3.22)
project(msa_consumer LANGUAGES CXX)
find_package(msa 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE msa::msa)
