#pragma once
// Where the program finds the Python package msa_stiffness that draws its pictures.
#include <string>

namespace msa::cli {

/// The folder to put on PYTHONPATH: the build tree's python/ (MSA_PYTHON_DIR) when this is the
/// build tree's program, else the installed package's folder relative to the program's own
/// (PREFIX/bin/../lib/python3/dist-packages by default, MSA_PYTHON_INSTALL_DIR), so that an
/// installed program runs the installed package, even after the build tree is gone.
std::string python_package_dir();

}  // namespace msa::cli
