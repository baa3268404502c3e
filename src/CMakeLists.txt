find_package(Threads REQUIRED)

# Layer 1: the general MSA engine (spatial algebra, sections, elements, assembly, solvers).
# It knows nothing about spherical manipulators.
add_library(msa_engine
  errors.cpp
  sys/text.cpp
  spatial.cpp
  section.cpp
  material.cpp
  elements/curved_beam.cpp
  elements/straight_beam.cpp
  elements/flexible_link.cpp
  elements/joint.cpp
  elements/corotational.cpp
  elements/joint_constraints.cpp
  engine/model.cpp
  engine/dense_solver.cpp
  engine/chain_solver.cpp
  engine/stiffness.cpp
  engine/structure.cpp
  engine/nonlinear_model.cpp
  engine/nonlinear_newton.cpp
  engine/nonlinear_stability.cpp
  engine/klu_factorization.cpp
  engine/stiffness_matrix.cpp
)
target_include_directories(msa_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# SuiteSparse (Debian's libsuitesparse-dev): KLU, the nonlinear solver's sparse LU, which keeps
# its pivots from one Newton iterate to the next (M45a), and AMD, the ordering of the sparse
# LDL^T factorisations (M31, M46). Private: no engine header includes them.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
target_include_directories(msa_engine SYSTEM PRIVATE ${KLU_INCLUDE_DIR})
target_link_libraries(msa_engine PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE ${KLU_LIBRARY} ${AMD_LIBRARY} $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_engine PROPERTIES EXPORT_NAME engine POSITION_INDEPENDENT_CODE ON)
add_library(msa::engine ALIAS msa_engine)

# The robot layer (msa::robot), between the engine and the robot families: the vocabulary every
# parallel manipulator shares (a pose of 1..6 coordinates, a pose's result and the request, the
# index table, pose grids, the workspace reduction, Unreachable). The engine knows none of it.
add_library(msa_robot robot/pose_result.cpp robot/pose_indices.cpp robot/pose_grid.cpp
                      robot/workspace_reduction.cpp robot/large_displacement.cpp)
target_link_libraries(msa_robot PUBLIC msa_engine PRIVATE $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_robot PROPERTIES EXPORT_NAME robot POSITION_INDEPENDENT_CODE ON)
add_library(msa::robot ALIAS msa_robot)

# The operating-system boundary: output files that appear atomically, child processes without a
# shell, cleanup on signals, escaping of echoed input (docs/reliability.md). No mechanics.
add_library(msa_sys sys/cleanup.cpp sys/directory_lock.cpp sys/output_files.cpp sys/process.cpp)
target_include_directories(msa_sys PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(msa_sys PUBLIC msa_engine PRIVATE $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_sys PROPERTIES EXPORT_NAME sys POSITION_INDEPENDENT_CODE ON)
add_library(msa::sys ALIAS msa_sys)

# Input and output files that are no one robot's (msa::io), below the robot families: bounded
# reading and located errors (input_file), quantities with units, .npy and pose CSV files, the
# validating YAML reader's schema parts, mechanism files and structures written as them, the
# YAML writer every robot's writer uses, the expressions of design files. Each robot's design-file
# reader and writer is in its own library (msa_spm, msa_planar_io, msa_parallel_io), on this one.
# Its internal headers (yaml_reader.hpp, schema_parts.hpp, ..., src/io) are visible to the
# project's own libraries (study/ reads study files with them) but neither installed nor exported.
add_library(msa_io io/input_file.cpp io/quantity.cpp io/npy.cpp io/poses_csv.cpp
                   io/schema_parts.cpp io/structure_parts.cpp io/mechanism_yaml.cpp
                   io/structure_writer.cpp io/yaml_writer.cpp io/expression.cpp)
find_package(ZLIB REQUIRED)
target_include_directories(msa_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io>)
target_link_libraries(msa_io PUBLIC msa_engine msa_robot
                             PRIVATE yaml-cpp nlohmann_json::nlohmann_json ZLIB::ZLIB
                                     $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)
add_library(msa::io ALIAS msa_io)

# Layer 2: the 3-RRR spherical manipulator, built only on the engine, and design-file input.
add_library(msa_spm
  spm/design.cpp
  spm/kinematics.cpp
  spm/forward_kinematics.cpp
  spm/stiffness.cpp
  spm/batch_plan.cpp
  spm/batch_kernel.cpp
  spm/batch_measures.cpp
  spm/batch_unpack.cpp
  spm/batch_threads.cpp
  spm/vjm.cpp
  spm/map.cpp
  spm/clearance.cpp
  spm/robot_structure.cpp
  io/design_yaml.cpp
  io/design_writer.cpp
)
target_link_libraries(msa_spm PUBLIC msa_engine msa_robot msa_sys msa_io Threads::Threads
                              PRIVATE yaml-cpp nlohmann_json::nlohmann_json
                                      $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_spm PROPERTIES EXPORT_NAME spm POSITION_INDEPENDENT_CODE ON)
add_library(msa::spm ALIAS msa_spm)

# Layer 2: the planar 3-RRR manipulator (docs/planar-3rrr.md), built only on the engine.
add_library(msa_planar planar/design.cpp planar/kinematics.cpp planar/forward_kinematics.cpp
                       planar/stiffness.cpp planar/batch.cpp)
target_link_libraries(msa_planar PUBLIC msa_engine msa_robot PRIVATE $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_planar PROPERTIES EXPORT_NAME planar POSITION_INDEPENDENT_CODE ON)
add_library(msa::planar ALIAS msa_planar)
# Its design-file reader and writer, on the shared io library (not on the spherical robot).
add_library(msa_planar_io io/planar_design_yaml.cpp io/planar_design_writer.cpp)
target_link_libraries(msa_planar_io PUBLIC msa_planar msa_io
                                    PRIVATE yaml-cpp nlohmann_json::nlohmann_json
                                            $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_planar_io PROPERTIES EXPORT_NAME planar_io POSITION_INDEPENDENT_CODE ON)
add_library(msa::planar_io ALIAS msa_planar_io)

# Layer 2: the generic parallel robot (robot: parallel, docs/parallel-robot.md): its kinematic
# model, inverse and forward kinematics and the robot's structure at a pose, on the engine only.
add_library(msa_parallel parallel/design.cpp parallel/kinematic_model.cpp
                         parallel/kinematic_equations.cpp parallel/kinematics.cpp
                         parallel/structure_at.cpp parallel/batch.cpp)
target_link_libraries(msa_parallel PUBLIC msa_engine msa_robot PRIVATE $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_parallel PROPERTIES EXPORT_NAME parallel POSITION_INDEPENDENT_CODE ON)
add_library(msa::parallel ALIAS msa_parallel)
# Its design-file reader (robot: parallel files), on the shared io library (the YAML reader, the
# element builders of mechanism files, the expressions).
add_library(msa_parallel_io io/parallel_design_yaml.cpp)
target_link_libraries(msa_parallel_io PUBLIC msa_parallel msa_io PRIVATE yaml-cpp
                                      $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_parallel_io PROPERTIES EXPORT_NAME parallel_io
                                                 POSITION_INDEPENDENT_CODE ON)
add_library(msa::parallel_io ALIAS msa_parallel_io)

# Layer 3: validation models (CalculiX decks), built on the robot layer.
add_library(msa_fea fea/calculix.cpp fea/deck_writer.cpp fea/planar_calculix.cpp)
target_link_libraries(msa_fea PUBLIC msa_spm msa_planar msa_sys PRIVATE $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_fea PROPERTIES EXPORT_NAME fea POSITION_INDEPENDENT_CODE ON)
add_library(msa::fea ALIAS msa_fea)

# Layer 3: design studies (sweeps, optimisation), on the robot layer; NLopt and pagmo2 from
# Debian.
find_package(NLopt REQUIRED)
find_package(pagmo REQUIRED)
add_library(msa_study study/design_keys.cpp study/evaluate.cpp study/sweep.cpp study/report.cpp
                      study/optimize.cpp study/study_yaml.cpp study/robot.cpp
                      study/spherical_robot.cpp study/planar_robot.cpp
                      study/parallel_robot.cpp study/workspace_summary.cpp)
target_link_libraries(msa_study PUBLIC msa_spm msa_planar msa_planar_io msa_parallel_io nlohmann_json::nlohmann_json PRIVATE yaml-cpp NLopt::nlopt Pagmo::pagmo
                                                       $<BUILD_INTERFACE:msa_warnings>)
set_target_properties(msa_study PROPERTIES EXPORT_NAME study POSITION_INDEPENDENT_CODE ON)
add_library(msa::study ALIAS msa_study)

# The whole library.
add_library(msa INTERFACE)
target_link_libraries(msa INTERFACE msa_engine msa_robot msa_sys msa_io msa_spm msa_fea msa_study msa_planar
                                    msa_planar_io
                                    msa_parallel msa_parallel_io)
set_target_properties(msa PROPERTIES EXPORT_NAME msa)
add_library(msa::msa ALIAS msa)
