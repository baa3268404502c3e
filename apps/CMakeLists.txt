find_package(CLI11 REQUIRED)
add_executable(msa-stiffness
  main.cpp
  cli_common.cpp
  stiffness_command.cpp
  deflection_command.cpp
  ik_command.cpp
  fk_command.cpp
  link_command.cpp
  batch_command.cpp
  fea_command.cpp
  map_command.cpp
  draw_command.cpp
)
target_link_libraries(msa-stiffness PRIVATE msa::msa CLI11::CLI11 nlohmann_json::nlohmann_json
                                            msa_warnings)
install(TARGETS msa-stiffness RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

target_compile_definitions(msa-stiffness PRIVATE MSA_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
