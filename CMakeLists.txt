cmake_minimum_required(VERSION 3.22)
project(msa VERSION 0.1.0 DESCRIPTION "Matrix structural analysis stiffness models of parallel manipulators"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MSA_BUILD_APPS "Build the msa-stiffness command-line program" ON)
option(MSA_BUILD_TESTS "Build the tests" ON)
option(MSA_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(MSA_BUILD_PYTHON "Build the Python package (pybind11)" ON)
option(MSA_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
set(MSA_PYTHON_DIR "${PROJECT_BINARY_DIR}/python" CACHE PATH
    "The Python package the build tree's program runs for pictures (make sanitize: the ordinary \
build's)")
# Where `cmake --install` puts the Python package msa_stiffness (relative to the prefix): Debian's
# python3 reads /usr/lib/python3/dist-packages, so a /usr install imports it without PYTHONPATH.
# The installed program finds it relative to itself (apps/python_package.cpp), not in the build.
set(MSA_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "The installed Python package's folder, relative to the prefix (or absolute)")
set(MSA_SANITIZE "" CACHE STRING
    "Sanitizers for the whole build, e.g. address,undefined or thread (make sanitize)")

# Sanitized builds (make sanitize, make fuzz): every target, tests and the program alike; any
# report is fatal (-fno-sanitize-recover), so a test that triggers one fails.
if(MSA_SANITIZE)
  # GCC's flow analysis sees the sanitizers' instrumentation and reports -Wmaybe-uninitialized
  # inside libstdc++ (std::regex, std::function): false positives there, so that warning only is
  # off in GCC's sanitized builds (clang has no such warning); the ordinary build keeps it.
  add_compile_options(-fsanitize=${MSA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=${MSA_SANITIZE})
endif()
if(MSA_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Warnings as errors on our own code only (never exported to consumers).
add_library(msa_warnings INTERFACE)
target_compile_options(msa_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror -Wshadow
                                              -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)

add_subdirectory(src)
if(MSA_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MSA_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(MSA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MSA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MSA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Install and export so that find_package(msa) works for consumers.
include(CMakePackageConfigHelpers)
install(DIRECTORY include/msa DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS msa_engine msa_robot msa_sys msa_io msa_spm msa_fea msa_study msa_planar msa_planar_io msa_parallel msa_parallel_io msa EXPORT msaTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT msaTargets NAMESPACE msa:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/msa)
# find_package(msa COMPONENTS ...): what each component needs found (MSA_PACKAGE_COMPONENT_TABLE).
include(cmake/msaPackageComponents.cmake)
configure_package_config_file(cmake/msaConfig.cmake.in ${PROJECT_BINARY_DIR}/msaConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/msa)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/msaConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/msaConfig.cmake ${PROJECT_BINARY_DIR}/msaConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/msa)
