// Bindings, design and I/O: the spherical robot's design class Design (read, write, its keys).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings_support.hpp"
#include "expose.hpp"
#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"

namespace msa::python {

// Design: the spherical robot's design class.
void expose_design(py::module_& m) {
  py::class_<spm::Design>(m, "Design", "A validated design (SI inside; see interface.md).")
      .def_static(
          "from_yaml",
          [](const py::object& path) { return io::load_design(path_arg("path", path)); },
          py::arg("path"), "Reads and validates a design file (YAML, SI, angles in deg).")
      .def_static(
          "from_text",
          [](const py::object& text, const py::object& source) {
            return io::parse_design(text_arg("text", text), text_arg("source", source));
          },
          py::arg("text"), py::arg("source") = "<text>",
          "Parses design text (YAML or JSON); `source` names it in error messages.")
      .def_property_readonly("name", [](const spm::Design& d) { return d.name; })
      .def_property_readonly("legs", [](const spm::Design& d) { return d.legs; })
      .def_property_readonly(
          "mode", [](const spm::Design& d) { return spm::to_string(spm::default_mode(d)); },
          "The design's working mode (design key `mode`, else all '+'): the default `mode`.")
      .def_property_readonly("angles_deg",
                             [](const spm::Design& d) {
                               return std::map<std::string, double>{{"alpha1", d.alpha1 / kDegree},
                                                                    {"alpha2", d.alpha2 / kDegree},
                                                                    {"beta1", d.beta1 / kDegree},
                                                                    {"beta2", d.beta2 / kDegree}};
                             })
      .def_property_readonly("radii",
                             [](const spm::Design& d) {
                               return std::pair<double, double>(d.proximal.radius, d.distal.radius);
                             })
      .def_property_readonly(
          "tool_point",
          [](const spm::Design& d) {
            return std::array<double, 3>{d.tool_point(0), d.tool_point(1), d.tool_point(2)};
          },
          "The tool point in the platform frame, m (design key tool.point; O by default).")
      .def(
          "to_yaml", [](const spm::Design& d) { return io::design_to_yaml(d); },
          "The design as a design file (YAML) that reads back to the same design, exactly.")
      .def(
          "_to_json", [](const spm::Design& d) { return io::design_to_json(d); },
          "The design's keys as JSON text (Design.to_dict parses it).");
}

}  // namespace msa::python
