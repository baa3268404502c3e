#include "python_package.hpp"

#include <filesystem>
#include <system_error>

#include "msa/sys/process.hpp"

namespace msa::cli {

std::string python_package_dir() {
  const std::string here = sys::executable_directory();
  std::error_code error;
  // (A build tree's program is run from build/bin, or through a symlink to it.)
  if (here.empty() || std::filesystem::equivalent(here, MSA_BUILD_BIN_DIR, error)) {
    return MSA_PYTHON_DIR;
  }
  const std::filesystem::path installed(MSA_INSTALLED_PYTHON_DIR);
  return installed.is_absolute()
             ? installed.string()
             : (std::filesystem::path(here) / installed).lexically_normal().string();
}

}  // namespace msa::cli
