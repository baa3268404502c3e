find_package(GTest REQUIRED)
include(GoogleTest)

# Test-only support: matchers and an independent straight-element frame FEM.
add_library(msa_test_support STATIC support/frame_fem.cpp support/quadrature.cpp support/matchers.cpp
  support/cli_runner.cpp
  support/mechanism_frame_model.cpp
  support/examples.cpp
  support/random_chain.cpp)
target_include_directories(msa_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(msa_test_support PRIVATE MSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    MSA_CLI_PATH="$<TARGET_FILE:msa-stiffness>")
target_link_libraries(msa_test_support PUBLIC msa::msa GTest::gtest PRIVATE msa_warnings)

add_executable(msa_tests
  support/matchers_test.cpp
  spatial_test.cpp
  section_test.cpp
  material_test.cpp
  elements/curved_beam_test.cpp
  elements/straight_beam_test.cpp
  elements/joint_test.cpp
  elements/corotational_test.cpp
  elements/joint_constraints_test.cpp
  engine/stiffness_test.cpp
  engine/structure_test.cpp
  engine/nonlinear_test.cpp
  engine/klu_factorization_test.cpp
  engine/stiffness_matrix_test.cpp
  robot/pose_result_test.cpp
  robot/pose_test.cpp
  spm/stiffness_test.cpp
  spm/kinematics_test.cpp
  spm/batch_test.cpp
  spm/clearance_test.cpp
  spm/robot_structure_test.cpp
  spm/robot_nonlinear_test.cpp
  planar/kinematics_test.cpp
  planar/stiffness_test.cpp
  planar/design_yaml_test.cpp
  planar/batch_test.cpp
  spm/elastic_platform_test.cpp
  spm/conditioning_test.cpp
  spm/vjm_test.cpp
  fea/calculix_test.cpp
  io/design_yaml_test.cpp
  io/mechanism_yaml_test.cpp
  io/parallel_design_yaml_test.cpp
  io/structure_writer_test.cpp
  io/fuzz_corpus_test.cpp
  apps/cli_test.cpp
  apps/robot_commands_test.cpp
  apps/nonlinear_commands_test.cpp
  apps/load_curve_test.cpp
  apps/budget_nonlinear_test.cpp
  apps/batch_command_test.cpp
  apps/map_command_test.cpp
  apps/reliability_test.cpp
  apps/reliability_outputs_test.cpp
  apps/cli_property_test.cpp
  apps/designer_test.cpp
  study/study_test.cpp
  study/planar_study_test.cpp
  study/parallel_study_test.cpp
  study/workspace_summary_test.cpp
  apps/study_commands_test.cpp
  apps/study_reliability_test.cpp
  apps/budget_test.cpp
  apps/mechanism_commands_test.cpp
  apps/planar_commands_test.cpp
  apps/parallel_commands_test.cpp
  parallel/kinematics_test.cpp
  parallel/families_test.cpp
  parallel/batch_test.cpp
)
target_link_libraries(msa_tests PRIVATE msa_test_support msa_parallel msa_parallel_io GTest::gtest_main msa_warnings
                                        nlohmann_json::nlohmann_json)
# The private closed-form kinematics of src/elements, which the tests differentiate twice as the
# oracle of the analytic derivatives.
target_include_directories(msa_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_precompile_headers(msa_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp>)

# The threaded tests alone (ThreadSanitizer, make sanitize): the batch kernel's thread pool and
# the commands that run it, the engine's split of poses over threads and the planar batch.
add_executable(msa_threaded_tests spm/batch_test.cpp study/study_test.cpp apps/batch_command_test.cpp
                                  apps/map_command_test.cpp planar/batch_test.cpp
                                  robot/pose_result_test.cpp)
target_link_libraries(msa_threaded_tests PRIVATE msa_test_support GTest::gtest_main msa_warnings
                                                 nlohmann_json::nlohmann_json)
target_compile_definitions(msa_threaded_tests PRIVATE
  MSA_CLI_PATH="$<TARGET_FILE:msa-stiffness>"
  MSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(msa_threaded_tests msa-stiffness)
target_compile_definitions(msa_tests PRIVATE
  MSA_CLI_PATH="$<TARGET_FILE:msa-stiffness>"
  MSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(msa_tests msa-stiffness)
gtest_discover_tests(msa_tests DISCOVERY_TIMEOUT 60)


# find_package(msa) from a separate consumer project against an installed copy.
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)

# The validation report generator (make validate); a quick run is part of the tests.
add_executable(msa_validate validate_main.cpp)
target_link_libraries(msa_validate PRIVATE msa_test_support msa::fea msa_planar_io msa_warnings)
target_compile_definitions(msa_validate PRIVATE MSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME validate_quick COMMAND msa_validate --quick)

# The Python package's tests (pytest with Debian's Python), on the package in build/python.
if(MSA_BUILD_PYTHON)
  add_test(NAME python_tests
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MSA_CLI=$<TARGET_FILE:msa-stiffness>")
endif()
