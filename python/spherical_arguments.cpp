// The spherical robot's argument conversions that several binding areas share (expose.hpp).
#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/sys/text.hpp"

namespace msa::python {

std::array<double, 3> zyx_of(py::handle value) {
  const char* const what = "three finite angles Z, Y, X in deg, each within +-1e5";
  const std::array<double, 3> zyx = three_numbers("orientation", value, what);
  require_finite_within("orientation", zyx.data(), 3, io::kMaxAngleDegrees, what);
  return zyx;
}

Matrix3d orientation(const std::array<double, 3>& zyx_deg) {
  return spm::orientation_from_zyx(zyx_deg[0] * kDegree, zyx_deg[1] * kDegree,
                                   zyx_deg[2] * kDegree);
}

Vector3d point_of(const spm::Design& design, py::handle value) {
  const std::string point = text_arg("point", value, "centre or tool");
  if (point != "centre" && point != "center" && point != "tool") {
    throw InvalidInput("point", "centre or tool", sys::quoted(point));
  }
  return point == "tool" ? design.tool_point : Vector3d::Zero();
}

spm::WorkingMode mode_of(const spm::Design& design, py::handle value) {
  return spm::working_mode_for(design, text_arg("mode", value, "one + or - per leg"));
}

}  // namespace msa::python
