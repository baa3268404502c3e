find_package(CLI11 REQUIRED)
# The subcommands as a library: the program and the command-line fuzzer (fuzz/) share it.
add_library(msa_cli STATIC
  command_line.cpp
  cli_common.cpp
  progress.cpp
  stiffness_command.cpp
  deflection_command.cpp
  ik_command.cpp
  fk_command.cpp
  link_command.cpp
  batch_command.cpp
  fea_command.cpp
  map_command.cpp
  draw_command.cpp
  study_commands.cpp
  compare_command.cpp
  mechanism_commands.cpp
  mechanism_command.cpp
  nonlinear_report.cpp
  robots.cpp
  spherical_commands.cpp
  planar_commands.cpp
  parallel_commands.cpp
  python_package.cpp
)
target_include_directories(msa_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(msa_cli PUBLIC msa::msa CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE msa_warnings)
# The Python package the program runs for pictures: the build tree's (MSA_PYTHON_DIR) for the
# program in the build tree's bin/, the installed one, found from the program's folder, otherwise.
if(IS_ABSOLUTE "${MSA_PYTHON_INSTALL_DIR}")
  set(msa_installed_python "${MSA_PYTHON_INSTALL_DIR}")
else()
  file(RELATIVE_PATH msa_installed_python /prefix/${CMAKE_INSTALL_BINDIR}
       /prefix/${MSA_PYTHON_INSTALL_DIR})
endif()
target_compile_definitions(msa_cli PRIVATE MSA_PYTHON_DIR="${MSA_PYTHON_DIR}"
                                           MSA_BUILD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                                           MSA_INSTALLED_PYTHON_DIR="${msa_installed_python}")
# Every subcommand parses CLI11, nlohmann-json and Eigen: parsed once (a quarter of the build).
target_precompile_headers(msa_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense>)

add_executable(msa-stiffness main.cpp)
target_link_libraries(msa-stiffness PRIVATE msa_cli msa_warnings)
install(TARGETS msa-stiffness RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})


