# The Python package msa_stiffness: a pybind11 extension (_core) and a thin Python layer, laid out
# in build/python so that PYTHONPATH=build/python /usr/bin/python3 -c "import msa_stiffness" works.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian's Python for the bindings")
endif()
find_package(pybind11 REQUIRED)
set(MSA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/msa_stiffness)
# The module is defined in module.cpp; the bindings by area in expose_*.cpp and by robot family in
# <robot>_bindings.cpp (expose.hpp).
pybind11_add_module(
  _core module.cpp expose_design.cpp expose_kinematics.cpp expose_stiffness.cpp expose_batch.cpp
  expose_studies.cpp spherical_arguments.cpp planar_bindings.cpp parallel_bindings.cpp
  bindings_support.cpp pose_batch.cpp)
target_link_libraries(_core PRIVATE msa::msa)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MSA_PYTHON_DIR})
foreach(file __init__.py _checks.py plot.py draw.py study.py study_plot.py load_curve.py)
  configure_file(msa_stiffness/${file} ${MSA_PYTHON_DIR}/${file} COPYONLY)
endforeach()
# `cmake --install`: the package where the installed program looks for it (MSA_PYTHON_INSTALL_DIR,
# apps/python_package.cpp): the module and the Python files laid out above.
install(TARGETS _core LIBRARY DESTINATION ${MSA_PYTHON_INSTALL_DIR}/msa_stiffness)
install(DIRECTORY ${MSA_PYTHON_DIR}/ DESTINATION ${MSA_PYTHON_INSTALL_DIR}/msa_stiffness
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
